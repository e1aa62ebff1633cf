// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"

#include <numbers>

/**
 * The servo's units as every domain sees them: encoder steps, the step ↔ lever-angle mapping
 * with its soft limits, and the rated figures of the built hand's ST3025. The bus checks goals
 * in these terms without knowing the design; the design maps its angles through them.
 */
namespace dextra {

/// ST3025 encoder: 4096 steps per turn, centre 2048.
constexpr int kStepsPerTurn = 4096;
constexpr int kCentreStep = 2048;
constexpr double kRadPerStep = 2 * std::numbers::pi / kStepsPerTurn;

/**
 * The ST3025's datasheet figures at its rated 12 V (docs/model.md §6.3): the one copy, read by
 * the design's servo library and by the bus's plausibility checks of what a servo reports.
 */
namespace st3025 {
constexpr double kRatedVoltage = 12.0;       ///< V
constexpr double kSecondsPer60Degrees = 0.12; ///< s for 60° at no load
constexpr double kStallKgCm = 40.0;          ///< kg·cm
constexpr double kNoLoadSpeed = (std::numbers::pi / 3) / kSecondsPer60Degrees; ///< rad/s
} // namespace st3025

/**
 * Per-motor relation between encoder steps and the lever angle θ_A of the design:
 * θ_A = thetaRef + direction·(step − stepRef)·2π/4096, and the soft limits no goal may leave.
 * Default (an assumption, docs/model.md §5.2): step 2048 ↔ θ_A = π/2, motor 1 direction +1.
 */
struct MotorCalibration
{
    int id = 1;                 ///< servo bus ID
    int stepRef = kCentreStep;
    double thetaRef = std::numbers::pi / 2;
    int direction = 1;          ///< +1 or −1 (the two motors are mirrored)
    int minStep = 0;            ///< soft limit, inclusive
    int maxStep = kStepsPerTurn - 1; ///< soft limit, inclusive

    double stepToTheta(double step) const;
    /// Nearest step for θ_A (not clamped; check with withinLimits()).
    int thetaToStep(double thetaA) const;
    bool withinLimits(int step) const { return step >= minStep && step <= maxStep; }
    /// Range checks of the fields themselves (direction ±1, 0 ≤ min ≤ max ≤ 4095, finite angle).
    Status validate() const;

    bool operator==(const MotorCalibration &) const = default;

    /// The default calibrations of the two motors of the built hand (IDs 1 and 2, dir +1 / −1).
    static MotorCalibration defaultFor(int motorIndex);
};

/// The extension and flexion goals of one motor in the published firmware (rps_demo_nano.ino).
struct FirmwarePositions
{
    int extension = 0;
    int flexion = 0;
};
/// The published firmware's goals of motor `motorIndex` (0 or 1) of the built hand, in its
/// steps (docs/model.md §5.3): motor 1 extends at 2047 + 2047·(0.11 + 0.0662 + 0.035)/π and
/// flexes 280 steps further, motor 2 at 2047 − 2047·(0.11 + 0.0662)/π and 260 steps back.
FirmwarePositions firmwarePositions(int motorIndex);

} // namespace dextra
