// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/units.h"

#include "dextra/design/geometry.h"

#include <QColor>
#include <QList>
#include <QPainterPath>
#include <QPointF>
#include <QString>

#include <vector>

namespace dextra {

class PlotWidget;

/**
 * A stroke measured on the built hand: the range of lever angles one motor actually swept in a
 * recording held against the design (its steps through the recorded calibration, compare-log's
 * measured extension … flexion). Drawn on the cos φ plot and on the canvas beside the designed
 * θ_A0 … θ_A0 + Δθ_A.
 */
struct MeasuredStroke
{
    QString label; ///< e.g. "ID 1, run.csv"
    double from = 0, to = 0; ///< measured extension and flexion θ_A, rad

    bool operator==(const MeasuredStroke &) const = default;
};

/// At most this many measured strokes are drawn (the hand's two motors).
constexpr int kMaxMeasuredStrokes = 2;
/// The colour of measured stroke `index` (the live twin's purple for the first).
QColor measuredStrokeColour(int index);

/**
 * cos φ of the design's geometry along a measured stroke, `samples` poses from the core's
 * evaluatePose(), x = θ_A − θ_A0 (the shown start) in `unit` like the family plot's other
 * curves. Angles where the lever tip is inside the pulley are left out.
 */
QList<QPointF> measuredCosPhiCurve(const Geometry &g, double thetaA0, const MeasuredStroke &m, AngleUnit unit,
                                   int samples = 48);

/**
 * Fills the family plot's measured-stroke series (`series[i]` for stroke i, up to
 * kMaxMeasuredStrokes) with their cos φ curves and names, and hides the unused ones (all of
 * them without a geometry, i.e. an invalid design).
 */
void showMeasuredStrokes(PlotWidget &plot, const int *series, const std::vector<MeasuredStroke> &strokes,
                         const Geometry *g, double thetaA0, AngleUnit unit);

/**
 * The measured sweep on the canvas (scene millimetres): an arc just outside the lever tip's
 * circle from the measured extension to the flexion, with a tick at each end, stroke `index`
 * a little further out than the one before so two motors stay apart.
 */
QPainterPath measuredSweepPath(const Geometry &g, const MeasuredStroke &m, int index);

} // namespace dextra
