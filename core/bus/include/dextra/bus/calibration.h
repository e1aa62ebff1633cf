// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/common/servounits.h"

#include <utility>

namespace dextra {

/**
 * What the calibration wizard records for one motor: the encoder steps at extension and at
 * flexion (reached by jogging), and the lever angle θ_A of the reference pose, taken at
 * extension (e.g. the design's θ_A0 when the arm was set up to match it).
 */
struct CalibrationRecord
{
    int id = 1;
    int extensionStep = 0;
    int flexionStep = 0;
    double referenceTheta = 0; ///< θ_A at extensionStep, rad
    int marginSteps = 20;      ///< soft limits extend this far beyond the recorded travel
};

/**
 * The motor's calibration from a record: direction from the sign of flexion − extension
 * (θ_A grows during flexion), (stepRef, θ_ref) = (extension step, reference angle), soft limits
 * = the recorded travel plus the margin. Refused when the travel is shorter than 10 steps or
 * the limits would cross the encoder's 0/4095 wrap (re-centre with the midpoint calibration).
 */
Result<MotorCalibration> calibrationFromRecord(const CalibrationRecord &record);


} // namespace dextra
