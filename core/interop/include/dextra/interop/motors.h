// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/operatingpoint.h"

#include <utility>
#include <vector>

namespace dextra::interop {

/// θ_A at a motor's soft limits, ascending.
std::pair<double, double> softLimitAngles(const MotorCalibration &c);

} // namespace dextra::interop
