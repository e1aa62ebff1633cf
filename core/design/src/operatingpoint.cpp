// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/design/operatingpoint.h"

#include "dextra/design/papersolver.h"
#include "dextra/design/stroke.h"

#include <QCoreApplication>

#include <cmath>

namespace dextra {

std::vector<MotorCalibration> handMotors(const DesignDocument &doc)
{
    std::vector<MotorCalibration> motors(doc.motors.begin(), doc.motors.begin() + std::min<std::size_t>(2, doc.motors.size()));
    for (int i = int(motors.size()); i < 2; ++i)
        motors.push_back(MotorCalibration::defaultFor(i));
    return motors;
}

Result<Stroke> operatingStroke(const DesignDocument &doc, const OperatingPointOverrides &overrides, const SweepResult *swept)
{
    Design d = doc.design;
    if (overrides.solver)
        d.solver = *overrides.solver;
    if (Status s = validateDesign(d); !s)
        return s.error();
    if (const std::optional<double> chosen = overrides.thetaA0 ? overrides.thetaA0 : doc.thetaA0) {
        if (!std::isfinite(*chosen))
            return Error{QCoreApplication::translate("dextra", "theta_a0: must be finite")};
        return d.solver == Solver::Paper ? evaluatePaperStroke(d, *chosen).stroke : evaluateStroke(d, *chosen);
    }
    std::optional<SweepResult> own;
    if (!swept || (overrides.solver && *overrides.solver != doc.design.solver)) {
        Result<SweepResult> r = sweep(d);
        if (!r)
            return r.error();
        own = std::move(r).value();
        swept = &*own;
    }
    if (!swept->feasible())
        return Error{QCoreApplication::translate("dextra", "no feasible start angle: %1").arg(swept->reason)};
    return swept->best;
}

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

Result<OperatingPoint> operatingPointAt(const DesignDocument &doc, const Stroke &stroke, bool optimum, double overFlex)
{
    OperatingPoint op;
    op.stroke = stroke;
    op.optimum = optimum;
    op.overFlex = overFlex;
    op.motors = handMotors(doc);
    if (op.motors[0].id == op.motors[1].id)
        return Error{QCoreApplication::translate("dextra", "motors: both use servo ID %1").arg(op.motors[0].id)};
    for (const MotorCalibration &c : op.motors) {
        if (Status s = c.validate(); !s)
            return s.error();
        auto pose = motorPoses(c, stroke, overFlex);
        if (!pose)
            return pose.error();
        op.poses.push_back(*pose);
    }
    return op;
}

Result<OperatingPoint> operatingPoint(const DesignDocument &doc, const OperatingPointOverrides &overrides,
                                      const SweepResult *sweep)
{
    auto stroke = operatingStroke(doc, overrides, sweep);
    if (!stroke)
        return stroke.error();
    return operatingPointAt(doc, *stroke, !overrides.thetaA0 && !doc.thetaA0, overrides.overFlex);
}

} // namespace dextra
