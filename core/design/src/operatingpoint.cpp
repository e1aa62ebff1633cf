// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/design/operatingpoint.h"

#include <QCoreApplication>

#include <cmath>

namespace dextra {

Result<MotorPoses> motorPoses(const MotorCalibration &c, const Stroke &stroke, double overFlex)
{
    if (!stroke.feasible)
        return Error{QCoreApplication::translate("dextra", "the design's stroke is infeasible: %1").arg(stroke.reason)};
    if (!std::isfinite(overFlex) || overFlex < 0 || overFlex > 1)
        return Error{QCoreApplication::translate("dextra", "over-flex: must be in [0, 1] rad, got %1").arg(overFlex)};
    MotorPoses pose;
    pose.id = c.id;
    pose.extension = c.thetaToStep(stroke.thetaA0);
    pose.flexion = c.thetaToStep(stroke.thetaA0 + stroke.deltaThetaA + overFlex);
    for (const auto &[name, step] : {std::pair{QStringLiteral("extension"), pose.extension},
                                     std::pair{QStringLiteral("flexion"), pose.flexion}}) {
        if (!c.withinLimits(step))
            return Error{QCoreApplication::translate("dextra", "%1 goal %2 for servo %3 outside its soft limits %4…%5")
                             .arg(name).arg(step).arg(c.id).arg(c.minStep).arg(c.maxStep)};
    }
    return pose;
}

} // namespace dextra
