// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/interop/motors.h"

#include <algorithm>

namespace dextra::interop {

std::pair<double, double> softLimitAngles(const MotorCalibration &c)
{
    const double a = c.stepToTheta(c.minStep);
    const double b = c.stepToTheta(c.maxStep);
    return {std::min(a, b), std::max(a, b)};
}

} // namespace dextra::interop
