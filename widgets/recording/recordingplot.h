// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QString>
#include <QWidget>

class QPainter;

#include <optional>
#include <span>
#include <vector>

namespace dextra {

struct MinMaxBucket;
struct MinMaxBlocks;

/**
 * A time plot for recordings of any length: every frame draws the min/max decimation of the
 * visible range at one bucket per pixel column, so 10⁷ samples draw as fast as 10³ and no spike
 * is lost at any zoom. Lost samples (NaN) are gaps.
 *
 * Mouse: the wheel zooms about the pointer, a drag pans, Shift+drag zooms to the box's time
 * span, a double-click shows everything; hovering reads every series at that time. A right
 * click places cursor A, the next cursor B, later ones move the nearer cursor; Escape removes
 * both. With two cursors the plot reads Δt and, per series, Δvalue (B − A) between them.
 * Ctrl+click asks for an annotation there (or, on an annotation, to edit it). The data
 * is not copied: the spans must outlive the plot's use of them (the workspace keeps the
 * recording alive). GUI thread only.
 */
class RecordingPlot : public QWidget
{
    Q_OBJECT

public:
    struct Series
    {
        QString name;
        QColor colour;
        std::span<const double> time;
        std::span<const double> values;
        Qt::PenStyle style = Qt::SolidLine;
        double width = 1.0;
        const MinMaxBlocks *blocks = nullptr; ///< summariseMinMax(values), if kept: faster, same picture
    };
    struct Marker
    {
        double time = 0;
        QString text;
    };

    explicit RecordingPlot(QWidget *parent = nullptr);

    void setAxisTitles(const QString &x, const QString &y);
    QString xTitle() const { return m_xTitle; }
    QString yTitle() const { return m_yTitle; }
    /// Replaces the series and markers and shows the whole time range.
    void setData(std::vector<Series> series, std::vector<Marker> markers = {});
    /**
     * Live data (the Control workspace's plot): replaces the series and markers but keeps the
     * cursors, and the view unless it follows. The view follows the newest `span` seconds from
     * the first call until the user zooms, pans or box-zooms, and again after a double-click
     * (resetView()); with `follow` false it stays where it is this time (a paused plot, or
     * data arriving between two frames: nothing is repainted then).
     */
    void setLiveData(std::vector<Series> series, std::vector<Marker> markers, double span, bool follow);
    bool isFollowing() const { return m_liveSpan > 0 && m_following; }
    const std::vector<Series> &series() const { return m_series; }
    /// The user's notes, drawn apart from the log's own events (the markers).
    void setAnnotations(std::vector<Marker> annotations);
    const std::vector<Marker> &annotations() const { return m_annotations; }
    /// The annotation drawn within a few pixels of x, if any.
    std::optional<int> annotationNear(double x) const;

    double viewStart() const { return m_t0; }
    double viewEnd() const { return m_t1; }
    /// The whole time span of the data.
    double dataStart() const { return m_dataT0; }
    double dataEnd() const { return m_dataT1; }
    /// The y range drawn: the extremes of the visible data with a margin.
    std::pair<double, double> yRange() const;
    /// What the hover read-out says (empty when the pointer is away).
    QString readout() const { return m_readout; }

    std::optional<double> cursorA() const { return m_cursorA; }
    std::optional<double> cursorB() const { return m_cursorB; }
    /// Δt and each series' Δvalue between the cursors (empty without both).
    QString cursorReadout() const;
    /// A series' value at t: its newest sample at or before t; nullopt before its first
    /// sample, NaN when that sample was lost.
    static std::optional<double> valueAt(const Series &series, double t);
    /// The event markers' lines and texts the last frame drew (at most one line per pixel
    /// column, texts that do not overlap).
    int markersDrawn() const { return m_markersDrawn; }
    int markerTextsDrawn() const { return m_markerTextsDrawn; }
    /// Renders the plot as it is on screen into `painter` at `target` (image export).
    void renderTo(QPainter &painter, const QRect &target);

public Q_SLOTS:
    /// Shows [t0, t1] (clamped to the data; a span of at least a microsecond).
    void setView(double t0, double t1);
    void resetView();
    /// Places (or with nullopt removes) the cursors; linked plots follow cursorsChanged.
    void setCursors(std::optional<double> a, std::optional<double> b);

Q_SIGNALS:
    /// The visible time range changed by the user or setView(): linked plots follow.
    void viewChanged(double t0, double t1);
    void cursorsChanged(std::optional<double> a, std::optional<double> b);
    /// Ctrl+click at time t: a new annotation (existing −1) or the one clicked on.
    void annotationRequested(double t, int existing);

protected:
    void paintEvent(QPaintEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    QRectF plotArea() const;
    double timeAt(double x) const;
    double xAt(double t) const;
    void updateReadout(double x);
    /// Each series' min/max buckets over the view, one per pixel column of the plot area.
    std::vector<std::vector<MinMaxBucket>> decimateView() const;
    static std::pair<double, double> yRangeOf(const std::vector<std::vector<MinMaxBucket>> &decimated);
    void takeDataRange();
    /// The user moved the view: live data stops moving it.
    void stopFollowing() { m_following = false; }

    QString m_xTitle;
    QString m_yTitle;
    std::vector<Series> m_series;
    std::vector<Marker> m_markers;
    std::vector<Marker> m_annotations;
    double m_dataT0 = 0, m_dataT1 = 1;
    double m_t0 = 0, m_t1 = 1;
    std::optional<QPointF> m_press;
    double m_pressT0 = 0, m_pressT1 = 1;
    bool m_boxZoom = false;
    std::optional<double> m_hoverX;
    std::optional<double> m_dragX;
    QString m_readout;
    std::optional<double> m_cursorA, m_cursorB;
    int m_markersDrawn = 0, m_markerTextsDrawn = 0;
    double m_liveSpan = 0; ///< s shown while following live data; 0: a recording
    bool m_following = true;
};

} // namespace dextra
