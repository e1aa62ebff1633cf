// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/calibration.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace dextra {

Result<MotorCalibration> calibrationFromRecord(const CalibrationRecord &r)
{
    if (r.id < 0 || r.id > 253)
        return Error{QCoreApplication::translate("dextra", "id: %1 outside 0…253").arg(r.id)};
    if (!std::isfinite(r.referenceTheta))
        return Error{QCoreApplication::translate("dextra", "reference angle: must be finite")};
    const int travel = r.flexionStep - r.extensionStep;
    if (std::abs(travel) < 10)
        return Error{QCoreApplication::translate("dextra", "flexion step %1 and extension step %2 are only %3 steps apart (at least 10 needed)")
                         .arg(r.flexionStep).arg(r.extensionStep).arg(std::abs(travel))};
    if (r.marginSteps < 0 || r.marginSteps > 1000)
        return Error{QCoreApplication::translate("dextra", "margin: %1 outside 0…1000 steps").arg(r.marginSteps)};
    const int lo = std::min(r.extensionStep, r.flexionStep) - r.marginSteps;
    const int hi = std::max(r.extensionStep, r.flexionStep) + r.marginSteps;
    if (lo < 0 || hi > kStepsPerTurn - 1)
        return Error{QCoreApplication::translate("dextra", "the travel %1…%2 (with the %3-step margin) crosses the encoder's 0/4095 wrap; "
                                    "re-centre the servo with the midpoint calibration first")
                         .arg(lo).arg(hi).arg(r.marginSteps)};
    MotorCalibration c;
    c.id = r.id;
    c.stepRef = r.extensionStep;
    c.thetaRef = r.referenceTheta;
    c.direction = travel > 0 ? 1 : -1;
    c.minStep = lo;
    c.maxStep = hi;
    if (Status s = c.validate(); !s)
        return s.error();
    return c;
}

} // namespace dextra
