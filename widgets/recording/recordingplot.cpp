// SPDX-License-Identifier: GPL-3.0-or-later
#include "recording/recordingplot.h"

#include "dextra/recording/decimation.h"

#include <QKeyEvent>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace dextra {

namespace {

constexpr double kMinSpan = 1e-6; // s

/// Ticks on 1, 2, 5 × 10^k steps, about `count` of them over [lo, hi].
std::vector<double> niceTicks(double lo, double hi, int count)
{
    std::vector<double> ticks;
    if (!(hi > lo) || count < 1)
        return ticks;
    const double raw = (hi - lo) / count;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        step = m * magnitude;
        if (step >= raw)
            break;
    }
    for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step)
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    return ticks;
}

} // namespace

RecordingPlot::RecordingPlot(QWidget *parent)
    : QWidget(parent)
{
    setMouseTracking(true);
    setMinimumSize(240, 140);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void RecordingPlot::setAxisTitles(const QString &x, const QString &y)
{
    m_xTitle = x;
    m_yTitle = y;
    update();
}

void RecordingPlot::setData(std::vector<Series> series, std::vector<Marker> markers)
{
    m_series = std::move(series);
    m_markers = std::move(markers);
    m_annotations.clear(); // cursors and notes are times of other data
    m_cursorA.reset();
    m_cursorB.reset();
    m_liveSpan = 0;
    takeDataRange();
    resetView();
}

void RecordingPlot::setLiveData(std::vector<Series> series, std::vector<Marker> markers, double span, bool follow)
{
    m_series = std::move(series);
    m_markers = std::move(markers);
    const bool first = m_liveSpan <= 0;
    m_liveSpan = std::max(span, kMinSpan);
    takeDataRange();
    if (first)
        m_following = true;
    if (follow && m_following)
        setView(m_dataT1 - m_liveSpan, m_dataT1);
    else if (first)
        resetView();
    else
        setView(m_t0, m_t1); // kept inside the data that is left
}

void RecordingPlot::takeDataRange()
{
    m_dataT0 = std::numeric_limits<double>::infinity();
    m_dataT1 = -std::numeric_limits<double>::infinity();
    for (const Series &s : m_series) {
        if (s.time.empty())
            continue;
        m_dataT0 = std::min(m_dataT0, s.time.front());
        m_dataT1 = std::max(m_dataT1, s.time.back());
    }
    if (!(m_dataT1 > m_dataT0)) {
        m_dataT0 = std::isfinite(m_dataT0) ? m_dataT0 : 0;
        m_dataT1 = m_dataT0 + 1;
    }
}

void RecordingPlot::setAnnotations(std::vector<Marker> annotations)
{
    m_annotations = std::move(annotations);
    update();
}

std::optional<int> RecordingPlot::annotationNear(double x) const
{
    std::optional<int> best;
    double bestDistance = 6; // px
    for (std::size_t i = 0; i < m_annotations.size(); ++i) {
        const double d = std::abs(xAt(m_annotations[i].time) - x);
        if (d <= bestDistance) {
            bestDistance = d;
            best = int(i);
        }
    }
    return best;
}

void RecordingPlot::resetView()
{
    if (m_liveSpan > 0) {
        m_following = true;
        setView(m_dataT1 - m_liveSpan, m_dataT1);
        return;
    }
    setView(m_dataT0, m_dataT1);
}

void RecordingPlot::setView(double t0, double t1)
{
    if (!std::isfinite(t0) || !std::isfinite(t1))
        return;
    if (t1 < t0)
        std::swap(t0, t1);
    const double full = m_dataT1 - m_dataT0;
    double span = std::clamp(t1 - t0, kMinSpan, full);
    // Keep the view inside the data: zooming out past it or panning beyond its ends stops there.
    // At the full span, m_dataT1 − span can round to just below m_dataT0 (0.7 − (0.7 − 0.1) <
    // 0.1), and std::clamp needs its bounds in order (found by _GLIBCXX_ASSERTIONS under ASan).
    t0 = std::clamp(t0, m_dataT0, std::max(m_dataT0, m_dataT1 - span));
    t1 = t0 + span;
    if (t0 == m_t0 && t1 == m_t1)
        return;
    m_t0 = t0;
    m_t1 = t1;
    if (m_hoverX)
        updateReadout(*m_hoverX);
    update();
    Q_EMIT viewChanged(m_t0, m_t1);
}

QRectF RecordingPlot::plotArea() const
{
    return QRectF(QPointF(68, 24), QPointF(width() - 12, height() - 38));
}

double RecordingPlot::timeAt(double x) const
{
    const QRectF a = plotArea();
    return m_t0 + (x - a.left()) / std::max(a.width(), 1.0) * (m_t1 - m_t0);
}

double RecordingPlot::xAt(double t) const
{
    const QRectF a = plotArea();
    return a.left() + (t - m_t0) / (m_t1 - m_t0) * a.width();
}

std::vector<std::vector<MinMaxBucket>> RecordingPlot::decimateView() const
{
    std::vector<std::vector<MinMaxBucket>> out;
    const int buckets = std::max(1, int(plotArea().width()));
    for (const Series &s : m_series)
        out.push_back(decimateMinMax(s.time, s.values, m_t0, std::nextafter(m_t1, HUGE_VAL), buckets, s.blocks));
    return out;
}

std::pair<double, double> RecordingPlot::yRange() const
{
    return yRangeOf(decimateView());
}

std::pair<double, double> RecordingPlot::yRangeOf(const std::vector<std::vector<MinMaxBucket>> &decimated)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const std::vector<MinMaxBucket> &series : decimated)
        for (const MinMaxBucket &b : series)
            if (b.count > 0) {
                lo = std::min(lo, b.min);
                hi = std::max(hi, b.max);
            }
    if (!std::isfinite(lo))
        return {0, 1};
    const double margin = hi > lo ? (hi - lo) * 0.05 : std::max(std::abs(hi) * 0.05, 0.5);
    return {lo - margin, hi + margin};
}

void RecordingPlot::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const QRectF area = plotArea();
    if (area.width() < 4 || area.height() < 4)
        return;
    // One decimation per series and frame, for the y range and the lines alike.
    const std::vector<std::vector<MinMaxBucket>> decimated = decimateView();
    const auto [y0, y1] = yRangeOf(decimated);
    const auto yAt = [&, y0 = y0, y1 = y1](double v) { return area.bottom() - (v - y0) / (y1 - y0) * area.height(); };
    const QLocale locale;
    const QColor grid = palette().color(QPalette::Mid);

    // Axes, ticks and titles (numbers in the interface's locale).
    p.setPen(grid);
    p.drawRect(area);
    const QFontMetrics fm(font());
    for (double t : niceTicks(m_t0, m_t1, std::max(2, int(area.width() / 90)))) {
        const double x = xAt(t);
        p.setPen(QPen(grid, 0, Qt::DotLine));
        p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        p.setPen(palette().color(QPalette::Text));
        const QString label = locale.toString(t, 'g', 8);
        p.drawText(QPointF(x - fm.horizontalAdvance(label) / 2.0, area.bottom() + fm.ascent() + 2), label);
    }
    for (double v : niceTicks(y0, y1, std::max(2, int(area.height() / 40)))) {
        const double y = yAt(v);
        p.setPen(QPen(grid, 0, Qt::DotLine));
        p.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
        p.setPen(palette().color(QPalette::Text));
        const QString label = locale.toString(v, 'g', 6);
        p.drawText(QPointF(area.left() - 4 - fm.horizontalAdvance(label), y + fm.ascent() / 2.0 - 1), label);
    }
    p.drawText(QRectF(area.left(), height() - fm.height() - 2, area.width(), fm.height()), Qt::AlignHCenter, m_xTitle);
    p.save();
    p.translate(fm.height() / 2.0 + 2, area.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-area.height() / 2, -fm.height() / 2.0, area.height(), fm.height()), Qt::AlignHCenter, m_yTitle);
    p.restore();

    // Markers: the log's events, one line per pixel column and a text only where the one
    // before it has ended (a log with a command every 0.3 s has 33 000 of them in 10⁷ rows).
    p.setClipRect(area.adjusted(0, -area.top(), 0, 0));
    QVector<QLineF> markerLines;
    std::vector<std::pair<double, QString>> markerTexts;
    double lastColumn = -HUGE_VAL, textFree = -HUGE_VAL;
    for (const Marker &m : m_markers) {
        if (m.time < m_t0 || m.time > m_t1)
            continue;
        const double x = xAt(m.time);
        if (std::floor(x) != lastColumn) {
            lastColumn = std::floor(x);
            markerLines.append(QLineF(QPointF(x, area.top()), QPointF(x, area.bottom())));
        }
        if (x + 2 >= textFree) {
            QString text = fm.elidedText(m.text, Qt::ElideRight, 160);
            textFree = x + 2 + fm.horizontalAdvance(text) + 6;
            markerTexts.emplace_back(x + 2, std::move(text));
        }
    }
    p.setPen(QPen(QColor(150, 150, 150), 0, Qt::DashLine));
    p.drawLines(markerLines);
    p.setPen(palette().color(QPalette::Text));
    for (const auto &[x, text] : markerTexts)
        p.drawText(QPointF(x, area.top() - 4), text);
    m_markersDrawn = int(markerLines.size());
    m_markerTextsDrawn = int(markerTexts.size());

    // The user's annotations: solid, their text at the bottom (the events' is at the top).
    const QColor note(0, 140, 90);
    for (const Marker &m : m_annotations) {
        if (m.time < m_t0 || m.time > m_t1)
            continue;
        const double x = xAt(m.time);
        p.setPen(QPen(note, 1.5));
        p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        p.drawText(QPointF(x + 3, area.bottom() - fm.height() - 6), fm.elidedText(m.text, Qt::ElideRight, 200));
    }

    // Series: per pixel column the extremes, in the order they happened; a lost sample is a gap.
    p.setClipRect(area);
    p.setRenderHint(QPainter::Antialiasing, false);
    for (std::size_t k = 0; k < m_series.size(); ++k) {
        const Series &s = m_series[k];
        QPainterPath path;
        bool open = false;
        const std::vector<MinMaxBucket> &bs = decimated[k];
        for (std::size_t i = 0; i < bs.size(); ++i) {
            const MinMaxBucket &b = bs[i];
            if (b.count == 0) {
                // A column without samples (zoomed in past the sample spacing) is bridged;
                // only a lost sample breaks the line.
                open = open && b.lost == 0;
                continue;
            }
            const double x = area.left() + double(i) + 0.5;
            const double first = b.tMin <= b.tMax ? b.min : b.max;
            const double second = b.tMin <= b.tMax ? b.max : b.min;
            if (open)
                path.lineTo(x, yAt(first));
            else
                path.moveTo(x, yAt(first));
            path.lineTo(x, yAt(second));
            open = true;
        }
        // Cosmetic: a pen of at most one pixel takes the raster engine's line path; a wider
        // one is stroked into polygons, which for a 10⁷-row log seen whole took 0.5 s a frame.
        QPen pen(s.colour, s.width, s.style);
        pen.setCosmetic(true);
        p.setPen(pen);
        p.drawPath(path);
    }

    // The two cursors and what differs between them.
    const struct { const std::optional<double> &t; const char *label; QColor colour; } cursors[] = {
        {m_cursorA, "A", QColor(230, 120, 0)}, {m_cursorB, "B", QColor(140, 60, 170)}};
    for (const auto &c : cursors) {
        if (!c.t || *c.t < m_t0 || *c.t > m_t1)
            continue;
        const double x = xAt(*c.t);
        p.setPen(QPen(c.colour, 1.5));
        p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        p.drawText(QPointF(x + 3, area.bottom() - 4), QLatin1String(c.label));
    }
    p.setClipping(false);
    if (const QString delta = cursorReadout(); !delta.isEmpty()) {
        const QRectF box = fm.boundingRect(QRect(0, 0, int(area.width()) - 8, 200), Qt::TextWordWrap, delta);
        const QRectF at(area.left() + 4, area.bottom() - box.height() - 8, box.width() + 8, box.height() + 4);
        p.fillRect(at, QColor(255, 245, 225, 230));
        p.setPen(Qt::black);
        p.drawText(at.adjusted(4, 2, -4, -2), Qt::TextWordWrap, delta);
    }

    // The box of a Shift+drag zoom, the hover cursor and its read-out.
    if (m_boxZoom && m_press && m_dragX) {
        p.fillRect(QRectF(QPointF(std::min(m_press->x(), *m_dragX), area.top()),
                          QPointF(std::max(m_press->x(), *m_dragX), area.bottom())),
                   QColor(70, 130, 220, 50));
    }
    if (m_hoverX && area.contains(QPointF(*m_hoverX, area.center().y()))) {
        p.setPen(QPen(palette().color(QPalette::Highlight), 0));
        p.drawLine(QPointF(*m_hoverX, area.top()), QPointF(*m_hoverX, area.bottom()));
        const QRectF box = fm.boundingRect(QRect(0, 0, int(area.width()) - 8, 200), Qt::TextWordWrap, m_readout);
        const QRectF at(area.left() + 4, area.top() + 4, box.width() + 8, box.height() + 4);
        p.fillRect(at, QColor(255, 255, 255, 220));
        p.setPen(Qt::black);
        p.drawText(at.adjusted(4, 2, -4, -2), Qt::TextWordWrap, m_readout);
    }
}

std::optional<double> RecordingPlot::valueAt(const Series &s, double t)
{
    // The newest sample at or before t: what the hand reported then.
    const auto it = std::upper_bound(s.time.begin(), s.time.end(), t);
    if (it == s.time.begin())
        return std::nullopt;
    return s.values[std::size_t(it - s.time.begin()) - 1];
}

void RecordingPlot::updateReadout(double x)
{
    const double t = timeAt(x);
    const QLocale locale;
    QStringList parts{tr("t %1 s").arg(locale.toString(t, 'f', 4))};
    for (const Series &s : m_series) {
        const std::optional<double> v = valueAt(s, t);
        if (!v)
            continue;
        parts << (std::isfinite(*v) ? QStringLiteral("%1 %2").arg(s.name, locale.toString(*v, 'g', 6)) : tr("%1 lost").arg(s.name));
    }
    m_readout = parts.join(QStringLiteral(" · "));
}

QString RecordingPlot::cursorReadout() const
{
    if (!m_cursorA || !m_cursorB)
        return {};
    const QLocale locale;
    QStringList parts{tr("Δt %1 s").arg(locale.toString(*m_cursorB - *m_cursorA, 'f', 4))};
    for (const Series &s : m_series) {
        const std::optional<double> a = valueAt(s, *m_cursorA), b = valueAt(s, *m_cursorB);
        if (!a || !b)
            continue;
        // A lost sample at either cursor gives no difference, never one against a guess.
        parts << (std::isfinite(*a) && std::isfinite(*b) ? tr("%1 Δ %2").arg(s.name, locale.toString(*b - *a, 'g', 6))
                                                         : tr("%1 Δ lost").arg(s.name));
    }
    return parts.join(QStringLiteral(" · "));
}

void RecordingPlot::setCursors(std::optional<double> a, std::optional<double> b)
{
    if (a == m_cursorA && b == m_cursorB)
        return;
    m_cursorA = a;
    m_cursorB = b;
    update();
    Q_EMIT cursorsChanged(a, b);
}

void RecordingPlot::renderTo(QPainter &painter, const QRect &target)
{
    painter.save();
    painter.translate(target.topLeft());
    painter.scale(double(target.width()) / width(), double(target.height()) / height());
    render(&painter, QPoint(), QRegion(), QWidget::DrawChildren);
    painter.restore();
}

void RecordingPlot::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape && (m_cursorA || m_cursorB)) {
        setCursors(std::nullopt, std::nullopt);
        event->accept();
        return;
    }
    QWidget::keyPressEvent(event);
}

void RecordingPlot::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0)
        return;
    const double about = timeAt(event->position().x());
    const double factor = std::pow(0.8, steps);
    stopFollowing();
    setView(about - (about - m_t0) * factor, about + (m_t1 - about) * factor);
    event->accept();
}

void RecordingPlot::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::RightButton) {
        const double t = std::clamp(timeAt(event->position().x()), m_t0, m_t1);
        if (!m_cursorA)
            setCursors(t, m_cursorB);
        else if (!m_cursorB)
            setCursors(m_cursorA, t);
        else if (std::abs(t - *m_cursorA) <= std::abs(t - *m_cursorB))
            setCursors(t, m_cursorB);
        else
            setCursors(m_cursorA, t);
        event->accept();
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    if (event->modifiers().testFlag(Qt::ControlModifier)) {
        const double x = event->position().x();
        Q_EMIT annotationRequested(std::clamp(timeAt(x), m_t0, m_t1), annotationNear(x).value_or(-1));
        event->accept();
        return;
    }
    m_press = event->position();
    m_pressT0 = m_t0;
    m_pressT1 = m_t1;
    m_boxZoom = event->modifiers().testFlag(Qt::ShiftModifier);
    m_dragX = event->position().x();
}

void RecordingPlot::mouseMoveEvent(QMouseEvent *event)
{
    m_hoverX = event->position().x();
    if (m_press && (event->buttons() & Qt::LeftButton)) {
        m_dragX = event->position().x();
        if (!m_boxZoom) {
            stopFollowing();
            const double dt = (event->position().x() - m_press->x()) / std::max(plotArea().width(), 1.0)
                              * (m_pressT1 - m_pressT0);
            setView(m_pressT0 - dt, m_pressT1 - dt);
        }
    }
    updateReadout(event->position().x());
    update();
}

void RecordingPlot::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_press && m_boxZoom && std::abs(event->position().x() - m_press->x()) >= 3) {
        stopFollowing();
        setView(timeAt(m_press->x()), timeAt(event->position().x()));
    }
    m_press.reset();
    m_dragX.reset();
    m_boxZoom = false;
    update();
}

void RecordingPlot::mouseDoubleClickEvent(QMouseEvent *)
{
    resetView();
}

void RecordingPlot::leaveEvent(QEvent *)
{
    m_hoverX.reset();
    m_readout.clear();
    update();
}

} // namespace dextra
