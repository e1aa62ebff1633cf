// SPDX-License-Identifier: GPL-3.0-or-later
#include "common/plotwidget.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QGraphicsLineItem>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QGraphicsLayout>
#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <QMouseEvent>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QSaveFile>
#include <QScatterSeries>
#include <QSvgGenerator>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace dextra {

namespace detail {

/// A shaded band: a QAreaSeries between two line series that it owns (as QObject children).
struct Band
{
    QAreaSeries *area = nullptr;
    QLineSeries *lower = nullptr;
    QLineSeries *upper = nullptr;
    bool inLegend = true;
};

/// Calls a function before every paint event of the object it filters.
class BeforePaint : public QObject
{
public:
    explicit BeforePaint(std::function<void()> fn, QObject *parent)
        : QObject(parent)
        , m_fn(std::move(fn))
    {
    }
    bool eventFilter(QObject *, QEvent *event) override
    {
        if (event->type() == QEvent::Paint)
            m_fn();
        return false;
    }

private:
    std::function<void()> m_fn;
};

/// Calls a function on every left-button press of the object it filters.
class OnLeftPress : public QObject
{
public:
    explicit OnLeftPress(std::function<void(QPoint)> fn, QObject *parent)
        : QObject(parent)
        , m_fn(std::move(fn))
    {
    }
    bool eventFilter(QObject *, QEvent *event) override
    {
        if (event->type() == QEvent::MouseButtonPress) {
            const auto *e = static_cast<QMouseEvent *>(event);
            if (e->button() == Qt::LeftButton)
                m_fn(e->position().toPoint());
        }
        return false;
    }

private:
    std::function<void(QPoint)> m_fn;
};

struct PlotWidgetPrivate
{
    QChart *chart = nullptr;
    QChartView *view = nullptr;
    QValueAxis *x = nullptr;
    QValueAxis *y = nullptr;
    std::vector<QXYSeries *> series;
    std::vector<bool> inLegend;
    std::vector<Band> bands;
    QLabel *message = nullptr;
    double xLo = 0, xHi = 1, yLo = 0, yHi = 1;
    double xStep = 0.2, yStep = 0.2;
    bool customYTicks = false;
    bool hasData = true;
    double yCeiling = std::numeric_limits<double>::infinity();
    bool exporting = false; ///< draws without the item pixmaps (cacheStaticItems())
    bool itemPixmaps = true; ///< setItemPixmaps()

    /**
     * Text and straight lines (tick labels, titles, legend entries, grid lines) keep a pixmap of
     * themselves: they stay put while a drag changes the curves, and laying out and drawing
     * the text again was the costliest part of a chart's repaint. Qt Charts creates such items
     * whenever the axes or the legend change, so this runs before every repaint and only touches
     * the new ones. Text is cached in item coordinates (with DeviceCoordinateCache, Qt 6.4 left
     * some charts' labels blank); it lands on whole pixels, a sub-pixel shift of the shading.
     * Exports draw without the pixmaps (vector text and lines in SVG).
     */
    void cacheStaticItems(bool on)
    {
        const auto items = view->scene()->items();
        for (QGraphicsItem *item : items) {
            const int type = item->type();
            const bool text = type == QGraphicsTextItem::Type || type == QGraphicsSimpleTextItem::Type;
            const QGraphicsItem::CacheMode mode = !on ? QGraphicsItem::NoCache
                                                  : text ? QGraphicsItem::ItemCoordinateCache
                                                         : QGraphicsItem::DeviceCoordinateCache;
            if ((text || type == QGraphicsLineItem::Type) && item->cacheMode() != mode)
                item->setCacheMode(mode);
        }
    }

    void updateAxesVisible()
    {
        const bool show = hasData && message->text().isEmpty();
        if (x->isVisible() != show) {
            x->setVisible(show);
            y->setVisible(show);
        }
    }
};

} // namespace detail

PlotWidget::PlotWidget(QWidget *parent)
    : QWidget(parent)
    , d(std::make_unique<detail::PlotWidgetPrivate>())
{
    d->chart = new QChart;
    d->chart->setAnimationOptions(QChart::NoAnimation);
    d->chart->legend()->setAlignment(Qt::AlignBottom);
    d->chart->layout()->setContentsMargins(0, 0, 0, 0);
    d->chart->setMargins(QMargins(4, 4, 4, 4));
    d->chart->setBackgroundRoundness(0);
    // Tick labels in the language's number format ("0,9" in German), like every field.
    d->chart->setLocalizeNumbers(true);
    d->chart->setLocale(QLocale());
    QFont legendFont = font();
    legendFont.setPointSizeF(legendFont.pointSizeF() * 0.85);
    d->chart->legend()->setFont(legendFont);
    d->x = new QValueAxis;
    d->y = new QValueAxis;
    d->x->setLabelFormat(QStringLiteral("%.4g"));
    d->y->setLabelFormat(QStringLiteral("%.4g"));
    d->x->setLabelsFont(legendFont);
    d->y->setLabelsFont(legendFont);
    d->chart->addAxis(d->x, Qt::AlignBottom);
    d->chart->addAxis(d->y, Qt::AlignLeft);
    d->view = new QChartView(d->chart, this);
    d->view->setRenderHint(QPainter::Antialiasing);
    // A chart's items change on every update, so the scene's bookkeeping only costs: its BSP
    // index is rebuilt, and the default minimal-region updates spent 3–30 ms a frame working
    // out what two overlapping moving curves exposed (the Control workspace's live plot;
    // bench_controlframes). Repainting the whole chart is cheaper than that.
    d->view->scene()->setItemIndexMethod(QGraphicsScene::NoIndex);
    d->view->setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
    // The chart's background covers the whole view: the viewport's own fill would be painted over.
    d->view->viewport()->setAutoFillBackground(false);
    d->view->viewport()->setAttribute(Qt::WA_OpaquePaintEvent);
    d->view->setMinimumSize(260, 180);
    d->view->viewport()->installEventFilter(new detail::BeforePaint(
        [p = d.get()] {
            if (!p->exporting && p->itemPixmaps)
                p->cacheStaticItems(true);
        },
        this));
    d->view->viewport()->installEventFilter(new detail::OnLeftPress(
        [this](QPoint pos) {
            const QPointF inChart = d->chart->mapFromScene(d->view->mapToScene(pos));
            if (d->series.empty() || !d->chart->plotArea().contains(inChart))
                return;
            Q_EMIT clicked(d->chart->mapToValue(inChart, d->series.front()), pos);
        },
        this));
    d->message = new QLabel(this);
    d->message->setObjectName(QStringLiteral("plotMessage"));
    d->message->setWordWrap(true);
    d->message->setAlignment(Qt::AlignCenter);
    d->message->setTextFormat(Qt::PlainText);
    d->message->setContentsMargins(24, 24, 24, 24);
    d->message->hide();
    auto *layout = new QGridLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(d->view, 0, 0);
    layout->addWidget(d->message, 0, 0); // over the chart, in the same cell
}

PlotWidget::~PlotWidget() = default;

void PlotWidget::setTitle(const QString &title)
{
    QFont f = font();
    f.setBold(true);
    d->chart->setTitleFont(f);
    d->chart->setTitle(title);
}

void PlotWidget::setAxisTitles(const QString &x, const QString &y)
{
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    d->x->setTitleFont(f);
    d->y->setTitleFont(f);
    d->x->setTitleText(x);
    d->y->setTitleText(y);
}

int PlotWidget::addSeries(const QString &name, const QColor &colour, Style style, bool inLegend)
{
    QXYSeries *s = nullptr;
    if (style == Style::Marker) {
        auto *scatter = new QScatterSeries;
        scatter->setMarkerSize(11);
        scatter->setColor(colour);
        scatter->setBorderColor(Qt::white);
        s = scatter;
    } else {
        auto *line = new QLineSeries;
        QPen pen(colour);
        pen.setWidthF(style == Style::Bold ? 3.2 : style == Style::Thin ? 1.2 : style == Style::Solid ? 2.0 : 1.8);
        if (style == Style::Dashed)
            pen.setStyle(Qt::DashLine);
        if (style == Style::Threshold)
            pen.setStyle(Qt::DotLine);
        line->setPen(pen);
        s = line;
    }
    s->setName(name);
    d->chart->addSeries(s);
    s->attachAxis(d->x);
    s->attachAxis(d->y);
    const auto markers = d->chart->legend()->markers(s);
    for (QLegendMarker *m : markers)
        m->setVisible(inLegend);
    d->series.push_back(s);
    d->inLegend.push_back(inLegend);
    return int(d->series.size()) - 1;
}

void PlotWidget::setSeriesName(int series, const QString &name)
{
    d->series.at(size_t(series))->setName(name);
}

void PlotWidget::setSeriesData(int series, const QList<QPointF> &points)
{
    QList<QPointF> finite;
    finite.reserve(points.size());
    for (const QPointF &p : points) {
        if (std::isfinite(p.x()) && std::isfinite(p.y()))
            finite.append(p);
    }
    // Replacing points makes Qt Charts rebuild the curve's path and outline: not for the same points.
    QXYSeries *s = d->series.at(size_t(series));
    if (s->points() != finite)
        s->replace(finite);
}

void PlotWidget::setSeriesVisible(int series, bool visible)
{
    QXYSeries *s = d->series.at(size_t(series));
    if (s->isVisible() == visible)
        return;
    s->setVisible(visible);
    // The legend marker follows the series' visibility: keep the unlisted ones hidden.
    const auto markers = d->chart->legend()->markers(s);
    for (QLegendMarker *m : markers)
        m->setVisible(visible && d->inLegend.at(size_t(series)));
}

int PlotWidget::seriesCount() const
{
    return int(d->series.size());
}

QList<QPointF> PlotWidget::seriesData(int series) const
{
    return d->series.at(size_t(series))->points();
}

namespace {

/// Translucency of a band's fill and of its edges (0–255).
constexpr int kBandFillAlpha = 70;
constexpr int kBandEdgeAlpha = 120;

} // namespace

int PlotWidget::addBand(const QString &name, const QColor &colour, bool inLegend)
{
    detail::Band b;
    b.area = new QAreaSeries;
    b.lower = new QLineSeries(b.area);
    b.upper = new QLineSeries(b.area);
    b.area->setLowerSeries(b.lower);
    b.area->setUpperSeries(b.upper);
    QColor fill = colour;
    fill.setAlpha(kBandFillAlpha);
    QColor edge = colour;
    edge.setAlpha(kBandEdgeAlpha);
    b.area->setBrush(fill);
    QPen pen(edge);
    pen.setWidthF(0.8);
    b.area->setPen(pen);
    b.area->setName(name);
    b.inLegend = inLegend;
    d->chart->addSeries(b.area);
    b.area->attachAxis(d->x);
    b.area->attachAxis(d->y);
    const auto markers = d->chart->legend()->markers(b.area);
    for (QLegendMarker *m : markers)
        m->setVisible(inLegend);
    d->bands.push_back(b);
    return int(d->bands.size()) - 1;
}

void PlotWidget::setBandData(int band, const QList<QPointF> &lower, const QList<QPointF> &upper)
{
    const detail::Band &b = d->bands.at(size_t(band));
    const qsizetype n = std::min(lower.size(), upper.size());
    QList<QPointF> lo, hi;
    lo.reserve(n);
    hi.reserve(n);
    const auto finite = [](const QPointF &p) { return std::isfinite(p.x()) && std::isfinite(p.y()); };
    for (qsizetype i = 0; i < n; ++i) {
        QPointF l = lower[i];
        QPointF u = upper[i];
        if (!finite(l) || !finite(u))
            continue;
        if (l.y() > u.y())
            std::swap(l, u);
        lo.append(l);
        hi.append(u);
    }
    b.lower->replace(lo);
    b.upper->replace(hi);
}

void PlotWidget::setBandVisible(int band, bool visible)
{
    const detail::Band &b = d->bands.at(size_t(band));
    if (b.area->isVisible() == visible)
        return;
    b.area->setVisible(visible);
    const auto markers = d->chart->legend()->markers(b.area);
    for (QLegendMarker *m : markers)
        m->setVisible(visible && b.inLegend);
}

int PlotWidget::bandCount() const
{
    return int(d->bands.size());
}

QList<QPointF> PlotWidget::bandLower(int band) const
{
    return d->bands.at(size_t(band)).lower->points();
}

QList<QPointF> PlotWidget::bandUpper(int band) const
{
    return d->bands.at(size_t(band)).upper->points();
}

QColor PlotWidget::bandFill(int band) const
{
    return d->bands.at(size_t(band)).area->brush().color();
}

namespace {

/// A "nice" step (1, 2 or 5 × 10^k) for about `ticks` intervals over `span`.
double niceStep(double span, int ticks)
{
    const double raw = span / ticks;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (m * magnitude >= raw)
            return m * magnitude;
    }
    return 10 * magnitude;
}

/**
 * The axis range to show for data in [lo, hi], given the current one. Changing an axis makes
 * Qt Charts lay the whole chart out again (the costly part of a repaint), so the range only
 * changes when the data leaves it or shrinks to less than half of it; then it is rounded
 * outwards to nice steps.
 */
std::pair<double, double> stableRange(double lo, double hi, double curLo, double curHi)
{
    if (hi - lo < 1e-12) {
        const double pad = std::max(std::abs(lo) * 0.05, 1e-3);
        lo -= pad;
        hi += pad;
    }
    const double curSpan = curHi - curLo;
    if (lo >= curLo && hi <= curHi && (hi - lo) >= 0.5 * curSpan)
        return {curLo, curHi};
    const double step = niceStep(hi - lo, 5);
    return {std::floor(lo / step) * step, std::ceil(hi / step) * step};
}

} // namespace

namespace {

/// Ticks on multiples of a nice step of the range (0, 0.05, 0.1 …, never 0.01, 0.04, 0.07).
void setNiceTicks(QValueAxis *axis, double lo, double hi, double *step)
{
    const double interval = niceStep(hi - lo, 5);
    if (interval == *step && axis->tickType() == QValueAxis::TicksDynamic)
        return;
    *step = interval;
    axis->setTickAnchor(0);
    axis->setTickInterval(interval);
    axis->setTickType(QValueAxis::TicksDynamic);
}

/// Sets the range and its nice ticks (with `niceTicks`). Qt Charts lays out a label for every
/// tick of the range and interval it holds, even for a moment: a range grown from 0.015 to 10
/// before its interval followed left 2000 labels smeared along the Health tab's time axes. So a
/// coarser interval goes in before the wider range, a finer one after the narrower.
void setRangeWithTicks(QValueAxis *axis, double lo, double hi, double *step, bool niceTicks)
{
    const bool coarser = niceTicks && niceStep(hi - lo, 5) > *step;
    if (coarser)
        setNiceTicks(axis, lo, hi, step);
    axis->setRange(lo, hi);
    if (niceTicks && !coarser)
        setNiceTicks(axis, lo, hi, step);
}

} // namespace

void PlotWidget::setXRange(double lo, double hi)
{
    if (!(std::isfinite(lo) && std::isfinite(hi)) || !(hi > lo))
        return;
    if (lo == d->xLo && hi == d->xHi)
        return;
    d->xLo = lo;
    d->xHi = hi;
    setRangeWithTicks(d->x, lo, hi, &d->xStep, true);
}

void PlotWidget::setYRange(double lo, double hi)
{
    if (!(std::isfinite(lo) && std::isfinite(hi)) || !(hi > lo))
        return;
    if (lo == d->yLo && hi == d->yHi)
        return;
    d->yLo = lo;
    d->yHi = hi;
    setRangeWithTicks(d->y, lo, hi, &d->yStep, !d->customYTicks);
}

std::pair<double, double> PlotWidget::xRange() const
{
    return {d->xLo, d->xHi};
}

std::pair<double, double> PlotWidget::yRange() const
{
    return {d->yLo, d->yHi};
}

double PlotWidget::xTickInterval() const
{
    return d->x->tickInterval();
}

double PlotWidget::yTickInterval() const
{
    return d->y->tickInterval();
}

void PlotWidget::fitRanges(double yMargin, Fit fit)
{
    double xLo = std::numeric_limits<double>::infinity(), xHi = -xLo, yLo = xLo, yHi = -xLo;
    const auto include = [&](const QXYSeries *s) {
        const auto pts = s->points();
        for (const QPointF &p : pts) {
            xLo = std::min(xLo, p.x());
            xHi = std::max(xHi, p.x());
            yLo = std::min(yLo, p.y());
            yHi = std::max(yHi, p.y());
        }
    };
    for (QXYSeries *s : d->series) {
        if (s->isVisible())
            include(s);
    }
    for (const detail::Band &b : d->bands) {
        if (b.area->isVisible()) {
            include(b.lower);
            include(b.upper);
        }
    }
    d->hasData = xHi >= xLo && yHi >= yLo;
    d->updateAxesVisible();
    if (!d->hasData)
        return;
    const double pad = (yHi - yLo) * yMargin;
    const bool tight = fit == Fit::Tight;
    const auto [x0, x1] = stableRange(xLo, xHi, tight ? 0.0 : d->xLo, tight ? 0.0 : d->xHi);
    const auto [y0, y1] = stableRange(yLo - pad, std::min(yHi + pad, d->yCeiling), tight ? 0.0 : d->yLo,
                                      tight ? 0.0 : d->yHi);
    setXRange(x0, x1);
    setYRange(y0, std::min(y1, d->yCeiling));
}

void PlotWidget::setMessage(const QString &text)
{
    if (d->message->text() == text)
        return;
    d->message->setText(text);
    d->message->setVisible(!text.isEmpty());
    d->chart->legend()->setVisible(text.isEmpty());
    d->updateAxesVisible();
}

QString PlotWidget::message() const
{
    return d->message->text();
}

bool PlotWidget::axesVisible() const
{
    return d->x->isVisible() && d->y->isVisible();
}

void PlotWidget::setYCeiling(double ceiling)
{
    d->yCeiling = ceiling;
}

void PlotWidget::setItemPixmaps(bool on)
{
    d->itemPixmaps = on;
    if (!on)
        d->cacheStaticItems(false);
}

void PlotWidget::setYTicks(double anchor, double interval)
{
    if (!(std::isfinite(anchor) && std::isfinite(interval)) || interval <= 0) {
        d->customYTicks = false;
        d->yStep = 0;
        setNiceTicks(d->y, d->yLo, d->yHi, &d->yStep);
        return;
    }
    d->customYTicks = true;
    d->y->setTickAnchor(anchor);
    d->y->setTickInterval(interval);
    d->y->setTickType(QValueAxis::TicksDynamic);
}

namespace {

/// While it lives, the chart draws every item itself (an export: SVG keeps vector text).
class DrawWithoutItemPixmaps
{
public:
    explicit DrawWithoutItemPixmaps(detail::PlotWidgetPrivate *d)
        : m_d(d)
    {
        m_d->exporting = true;
        m_d->cacheStaticItems(false);
    }
    ~DrawWithoutItemPixmaps() { m_d->exporting = false; }
    DrawWithoutItemPixmaps(const DrawWithoutItemPixmaps &) = delete;
    DrawWithoutItemPixmaps &operator=(const DrawWithoutItemPixmaps &) = delete;

private:
    detail::PlotWidgetPrivate *m_d;
};

} // namespace

QWidget *PlotWidget::plotArea() const
{
    return d->view->viewport();
}

QPoint PlotWidget::valueToPlotArea(const QPointF &value) const
{
    if (d->series.empty())
        return {};
    const QPointF inChart = d->chart->mapToPosition(value, d->series.front());
    return d->view->mapFromScene(d->chart->mapToScene(inChart));
}

QImage PlotWidget::toImage(double scale) const
{
    const DrawWithoutItemPixmaps direct(d.get());
    QImage image(d->view->size() * scale, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    d->view->render(&painter, QRectF(image.rect()), d->view->rect());
    return image;
}

bool PlotWidget::savePng(const QString &path, QSize pixels, double scale) const
{
    if (!(scale > 0))
        return false;
    const QSize logical = pixels.isEmpty() ? d->view->size() : (QSizeF(pixels) / scale).toSize();
    if (logical.isEmpty())
        return false;
    QImage image(pixels.isEmpty() ? d->view->size() * scale : pixels, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
        const DrawWithoutItemPixmaps direct(d.get());
        // Laid out at the asked size (labels and legend where they belong there), then put back.
        const QSizeF onScreen = d->chart->size();
        d->chart->resize(logical);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.scale(double(image.width()) / logical.width(), double(image.height()) / logical.height());
        d->chart->scene()->render(&painter, QRectF(QPointF(0, 0), QSizeF(logical)),
                                  QRectF(d->chart->pos(), QSizeF(logical)));
        painter.end();
        d->chart->resize(onScreen);
    }
    // Atomic like every other export: an error never leaves half an image behind.
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return false;
    if (!image.save(&file, "PNG")) {
        file.cancelWriting();
        return false;
    }
    return file.commit();
}

bool PlotWidget::saveSvg(const QString &path) const
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return false;
    const QSize size = d->view->size();
    QSvgGenerator generator;
    generator.setOutputDevice(&file);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setTitle(d->chart->title());
    const DrawWithoutItemPixmaps direct(d.get());
    QPainter painter;
    if (!painter.begin(&generator)) {
        file.cancelWriting();
        return false;
    }
    d->chart->scene()->render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), QRectF(d->chart->pos(), QSizeF(size)));
    painter.end();
    return file.commit();
}

} // namespace dextra
