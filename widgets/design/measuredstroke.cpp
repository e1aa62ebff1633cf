// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/measuredstroke.h"

#include "common/plotwidget.h"
#include "design/designcanvas.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dextra {

QColor measuredStrokeColour(int index)
{
    return index % 2 == 0 ? QColor(0x8e, 0x44, 0xad) : QColor(0x0c, 0x85, 0x99);
}

QList<QPointF> measuredCosPhiCurve(const Geometry &g, double thetaA0, const MeasuredStroke &m, AngleUnit unit, int samples)
{
    QList<QPointF> points;
    if (!std::isfinite(m.from) || !std::isfinite(m.to) || samples < 2)
        return points;
    for (int i = 0; i < samples; ++i) {
        const double theta = m.from + (m.to - m.from) * i / (samples - 1);
        const Pose p = evaluatePose(g, theta);
        if (p.valid)
            points.append({units::toAngle(theta - thetaA0, unit), p.cosPhi});
    }
    return points;
}

void showMeasuredStrokes(PlotWidget &plot, const int *series, const std::vector<MeasuredStroke> &strokes,
                         const Geometry *g, double thetaA0, AngleUnit unit)
{
    for (int i = 0; i < kMaxMeasuredStrokes; ++i) {
        const bool shown = g && i < int(strokes.size());
        if (!shown && plot.seriesData(series[i]).isEmpty())
            continue; // nothing held: the Design workspace's refresh costs nothing more
        plot.setSeriesData(series[i], shown ? measuredCosPhiCurve(*g, thetaA0, strokes[std::size_t(i)], unit) : QList<QPointF>{});
        plot.setSeriesName(series[i], shown ? PlotWidget::tr("measured %1").arg(strokes[std::size_t(i)].label) : QString());
        plot.setSeriesVisible(series[i], shown);
    }
}

QPainterPath measuredSweepPath(const Geometry &g, const MeasuredStroke &m, int index)
{
    QPainterPath path;
    if (!std::isfinite(m.from) || !std::isfinite(m.to) || !(g.rA > 0))
        return path;
    const double radius = g.rA * (1.06 + 0.05 * index);
    const double tick = g.rA * 0.025;
    const auto at = [](double r, double theta) {
        return DesignCanvas::toScene(Eigen::Vector2d(r * std::cos(theta), r * std::sin(theta)));
    };
    const double r = units::toMm(radius);
    const double degrees = 180.0 / std::numbers::pi;
    path.moveTo(at(radius - tick, m.from));
    path.lineTo(at(radius + tick, m.from));
    path.moveTo(at(radius, m.from));
    // Scene y points down: Qt's arc angles run counter-clockwise on screen, as θ_A does.
    path.arcTo(QRectF(-r, -r, 2 * r, 2 * r), m.from * degrees, (m.to - m.from) * degrees);
    path.moveTo(at(radius - tick, m.to));
    path.lineTo(at(radius + tick, m.to));
    return path;
}

} // namespace dextra
