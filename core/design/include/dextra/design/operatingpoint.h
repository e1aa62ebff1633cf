// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/common/servounits.h"
#include "dextra/design/design.h"

namespace dextra {

/// One motor's two poses in its own steps: the finger extended and flexed onto the palm.
struct MotorPoses
{
    int id = 1;
    int extension = 0; ///< the goal at θ_A0
    int flexion = 0;   ///< the goal at θ_A0 + Δθ_A + over-flex
};

/**
 * The poses of a motor for `stroke`: extension at θ_A0, flexion at θ_A0 + Δθ_A + `overFlex`
 * (the finger presses on the palm), mapped through `c`. An error names the pose, the step and
 * the limits when one falls outside the motor's soft limits, so such a pose never gets as far
 * as the bus. The one copy of the pose formula.
 */
Result<MotorPoses> motorPoses(const MotorCalibration &c, const Stroke &stroke, double overFlex);

} // namespace dextra
