// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QList>
#include <QPointF>
#include <QWidget>

#include <memory>
#include <utility>

namespace dextra {

namespace detail {
struct PlotWidgetPrivate;
}

/**
 * The one wrapper over Qt Charts (deprecated from Qt 6.10 in favour of Qt Graphs): a 2-D line
 * plot with a fixed set of series created up front and updated in place (QXYSeries::replace,
 * no clear + append), so plots can follow a drag without stutter. Nothing outside
 * plotwidget.cpp includes a Qt Charts header. GUI thread only.
 */
class PlotWidget : public QWidget
{
    Q_OBJECT

public:
    enum class Style {
        Thin,      ///< one of a family of curves
        Bold,      ///< the optimum
        Dashed,    ///< the reference design / the current (manual) stroke
        Threshold, ///< a horizontal limit line
        Marker,    ///< points only (the optimum marked on a curve)
        Solid,     ///< a medium solid line, e.g. a mean drawn over its band (Bold would hide a narrow band)
    };

    explicit PlotWidget(QWidget *parent = nullptr);
    ~PlotWidget() override;

    void setTitle(const QString &title);
    void setAxisTitles(const QString &x, const QString &y);
    /// Adds a series; returns its index. `inLegend` false hides it from the legend.
    int addSeries(const QString &name, const QColor &colour, Style style, bool inLegend = true);
    void setSeriesName(int series, const QString &name);
    /// Replaces the points of a series (non-finite points are dropped).
    void setSeriesData(int series, const QList<QPointF> &points);
    void setSeriesVisible(int series, bool visible);
    int seriesCount() const;
    QList<QPointF> seriesData(int series) const;

    /**
     * Adds a shaded band (e.g. mean ± std): the area between a lower and an upper curve,
     * filled with `colour` made translucent, with a legend entry unless `inLegend` is false.
     * Bands share the axes with the series and take part in fitRanges() and the PNG export.
     * Add bands before the lines that go on top of them (later items are drawn above).
     * Returns the band's index (bands are numbered apart from series).
     */
    int addBand(const QString &name, const QColor &colour, bool inLegend = true);
    /**
     * Replaces a band's curves. `lower[i]` and `upper[i]` are taken as pairs; extra points of
     * the longer list are ignored, and a pair with a non-finite coordinate is dropped, so the
     * two curves always have the same number of points. Where lower lies above upper the two
     * are swapped.
     */
    void setBandData(int band, const QList<QPointF> &lower, const QList<QPointF> &upper);
    void setBandVisible(int band, bool visible);
    int bandCount() const;
    QList<QPointF> bandLower(int band) const;
    QList<QPointF> bandUpper(int band) const;
    /// The band's fill colour (the colour given to addBand() with its translucency).
    QColor bandFill(int band) const;

    void setXRange(double lo, double hi);
    void setYRange(double lo, double hi);
    std::pair<double, double> xRange() const;
    std::pair<double, double> yRange() const;
    /// The distance between two ticks: a nice step (1, 2 or 5 × 10^k) unless setYTicks() set one.
    double xTickInterval() const;
    double yTickInterval() const;

    /// How fitRanges() treats the range it shows.
    enum class Fit {
        Stable, ///< keep it while the data stays inside and fills half of it (a drag: no relayout per move)
        Tight,  ///< always fit the data anew (an edit is done: no axes stretched by an earlier state)
    };
    /// Ranges that fit every visible series (with a margin) on nice steps; with no data the
    /// axes are hidden (say why with setMessage()).
    void fitRanges(double yMargin = 0.05, Fit fit = Fit::Stable);
    /// fitRanges() never shows y above this (cos φ plots: 1).
    void setYCeiling(double ceiling);
    /**
     * Text and grid lines keep pixmaps of themselves (on by default), which makes a chart that
     * repaints often (a drag, the live plot) cheap to repaint while its curves change. The
     * Health trends repaint twice a second and gain little from them, and there Qt 6.4 failed
     * to paint into them, for a reason not found: hundreds of "QPainter::begin: Paint device
     * returned engine == 0" a refresh, and under Xvfb once a window that stayed black.
     */
    void setItemPixmaps(bool on);
    /// y ticks at anchor + k·interval whatever the range (e.g. 0, 0.25, … on a 0–1 scale);
    /// interval ≤ 0 goes back to ticks on nice steps of the range.
    void setYTicks(double anchor, double interval);

    /// A sentence shown over the plot instead of its axes (e.g. why there is nothing to plot);
    /// empty shows the plot again.
    void setMessage(const QString &text);
    QString message() const;
    bool axesVisible() const;

    /// The widget that receives the plot's mouse events (the chart's viewport).
    QWidget *plotArea() const;
    /// Where the value (x, y) is drawn, in plotArea() coordinates (needs one series added).
    QPoint valueToPlotArea(const QPointF &value) const;

    QImage toImage(double scale = 2.0) const;
    /**
     * The chart alone (no widget around it) laid out at `pixels` / `scale` and drawn `scale`
     * times as fine; an empty size takes the plot's size on screen. Written atomically.
     */
    bool savePng(const QString &path, QSize pixels = {}, double scale = 2.0) const;
    /// The chart alone as SVG at its size on screen (vector lines and text). Written atomically.
    bool saveSvg(const QString &path) const;

Q_SIGNALS:
    /// A left-button press in the plot area: the value (x, y) under it and where it was, in
    /// plotArea() coordinates (so a listener can pick the nearest point in pixels).
    void clicked(const QPointF &value, const QPoint &plotAreaPos);

private:
    std::unique_ptr<detail::PlotWidgetPrivate> d;
};

} // namespace dextra
