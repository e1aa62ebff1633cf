// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/common/servounits.h"
#include "dextra/design/designfile.h"
#include "dextra/design/sweep.h"

#include <optional>
#include <vector>

/**
 * The operating point of the hand: the one answer to "where does the stroke start, how far does
 * it turn, and which steps does each motor go to". The exports (the firmware header), Play, the
 * Control workspace and its wizard, the design workspace and every command of dextra-cli take it
 * from here, so a start angle chosen on the canvas is the one the hand calibrates at, plays at and
 * is exported with.
 */
namespace dextra {

/// The over-flex beyond Δθ_A that the published firmware drives, so the finger presses on the
/// palm (its 280 steps ≈ 0.43 rad against Δθ_A 0.28 rad), rad.
inline constexpr double kDefaultOverFlex = 0.15;

/// One motor's two poses in its own steps: the finger extended, and flexed onto the palm.
struct MotorPoses
{
    int id = 1;
    int extension = 0; ///< the goal at θ_A0
    int flexion = 0;   ///< the goal at θ_A0 + Δθ_A + over-flex
};

/// What a caller chooses on top of the design file (a command-line option, a dialog).
struct OperatingPointOverrides
{
    std::optional<double> thetaA0; ///< this start angle instead of the file's (and of the optimum), rad
    std::optional<Solver> solver;  ///< roll the stroke out with this solver instead of the design's
    double overFlex = kDefaultOverFlex; ///< rad, in [0, 1]
};

struct OperatingPoint
{
    Stroke stroke;                        ///< feasible
    bool optimum = true;                  ///< no start angle was chosen: the sweep's optimum
    double overFlex = kDefaultOverFlex;
    std::vector<MotorCalibration> motors; ///< the hand's two motors (handMotors())
    std::vector<MotorPoses> poses;        ///< per motor, inside its soft limits
};

/// The calibrations of the hand's two motors: the document's `motors`, completed with the built
/// hand's defaults (IDs 1 and 2, directions +1 and −1); always exactly two.
std::vector<MotorCalibration> handMotors(const DesignDocument &doc);

/**
 * The stroke of the operating point: at the chosen start angle (the override's, else the file's
 * `theta_a0`) with the chosen solver, whether feasible or not (its reason says why not); without
 * a chosen angle, the sweep's optimum (`sweep`: the design's sweep when the caller has it). Error
 * when the design is invalid, or no angle is chosen and no start angle is feasible.
 */
Result<Stroke> operatingStroke(const DesignDocument &doc, const OperatingPointOverrides &overrides = {},
                               const SweepResult *sweep = nullptr);

/**
 * The poses of a motor for `stroke`: extension at θ_A0, flexion at θ_A0 + Δθ_A + `overFlex`,
 * mapped through `c`. An error names the pose, the step and the limits when one falls outside the
 * motor's soft limits, so such a pose never gets as far as the bus. The one copy of the pose
 * formula.
 */
Result<MotorPoses> motorPoses(const MotorCalibration &c, const Stroke &stroke, double overFlex);

/// The operating point on `stroke` (already chosen by operatingStroke()): both motors' poses.
/// Error when the stroke is infeasible or a pose is outside its motor's limits.
Result<OperatingPoint> operatingPointAt(const DesignDocument &doc, const Stroke &stroke, bool optimum,
                                        double overFlex = kDefaultOverFlex);

/// operatingStroke() and operatingPointAt() in one.
Result<OperatingPoint> operatingPoint(const DesignDocument &doc, const OperatingPointOverrides &overrides = {},
                                      const SweepResult *sweep = nullptr);

} // namespace dextra
