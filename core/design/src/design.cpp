// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/design/design.h"
#include "dextra/design/servolibrary.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace dextra {

QString solverName(Solver s)
{
    return s == Solver::Paper ? QStringLiteral("paper") : QStringLiteral("exact");
}

std::optional<Solver> solverFromName(const QString &name)
{
    if (name == QLatin1String("exact"))
        return Solver::Exact;
    if (name == QLatin1String("paper"))
        return Solver::Paper;
    return std::nullopt;
}

namespace {

QString num(double v)
{
    return QString::number(v, 'g', 10);
}

Error fieldError(const char *field, const QString &problem)
{
    return Error{QStringLiteral("%1: %2").arg(QLatin1String(field), problem)};
}

std::optional<Error> checkLength(const char *field, double v)
{
    if (!std::isfinite(v))
        return fieldError(field, QCoreApplication::translate("dextra", "must be a finite number, got %1").arg(num(v)));
    if (!(v > 0))
        return fieldError(field, QCoreApplication::translate("dextra", "must be > 0 m, got %1").arg(num(v)));
    if (v > DesignLimits::maxLength)
        return fieldError(field, QCoreApplication::translate("dextra", "must be at most %1 m, got %2")
                                     .arg(num(DesignLimits::maxLength), num(v)));
    return std::nullopt;
}

std::optional<Error> checkFinite(const char *field, double v)
{
    if (!std::isfinite(v))
        return fieldError(field, QCoreApplication::translate("dextra", "must be a finite number, got %1").arg(num(v)));
    return std::nullopt;
}

/// The largest tip–rim clearance for θ_A in [a, b] (b − a ≤ 2π): the clearance grows with the
/// angular distance from the polar angle ψ of O_B up to ψ + π, so it lies at an end or there.
double maxClearanceOver(const Geometry &g, double a, double b)
{
    const auto at = [&g](double theta) { return minClearanceOver(g, theta, theta); };
    const double psi = std::atan2(g.h, g.l);
    const double twoPi = 2 * std::numbers::pi;
    const double far = psi + std::numbers::pi + twoPi * std::ceil((a - psi - std::numbers::pi) / twoPi);
    double best = std::max(at(a), at(b));
    if (far <= b)
        best = std::max(best, at(far));
    return best;
}

} // namespace

Status validateDesign(const Design &d)
{
    const Geometry &g = d.geometry;
    for (auto [field, value] : {std::pair{"R_A", g.rA}, {"R_B", g.rB}, {"target_pull", d.targetPull}})
        if (auto e = checkLength(field, value))
            return *e;
    // H and L are offsets: any finite value is a geometry (the pulley may sit left of the axis).
    for (auto [field, value] : {std::pair{"H", g.h}, {"L", g.l}, {"theta_min", d.thetaMin}, {"theta_max", d.thetaMax}})
        if (auto e = checkFinite(field, value))
            return *e;
    if (std::abs(g.h) > DesignLimits::maxLength || std::abs(g.l) > DesignLimits::maxLength)
        return fieldError(std::abs(g.h) > DesignLimits::maxLength ? "H" : "L",
                          QCoreApplication::translate("dextra", "must be within ±%1 m").arg(num(DesignLimits::maxLength)));
    if (!(d.thetaMax >= d.thetaMin))
        return Error{QCoreApplication::translate("dextra", "theta_min..theta_max: empty start-angle range (%1 > %2)")
                         .arg(num(d.thetaMin), num(d.thetaMax))};
    if (d.thetaMax - d.thetaMin > 2 * std::numbers::pi)
        return Error{QCoreApplication::translate("dextra", "theta_min..theta_max: range wider than one turn (%1 rad)")
                         .arg(num(d.thetaMax - d.thetaMin))};
    if (!std::isfinite(d.gamma) || d.gamma < 0 || d.gamma > DesignLimits::maxGamma)
        return fieldError("gamma", QCoreApplication::translate("dextra", "must be in [0, %1], got %2")
                                       .arg(num(DesignLimits::maxGamma), num(d.gamma)));
    if (d.candidates < DesignLimits::minCandidates || d.candidates > DesignLimits::maxCandidates)
        return fieldError("candidates", QCoreApplication::translate("dextra", "must be in [%1, %2], got %3")
                                            .arg(DesignLimits::minCandidates).arg(DesignLimits::maxCandidates)
                                            .arg(d.candidates));
    if (!std::isfinite(d.step) || d.step < DesignLimits::minStep || d.step > DesignLimits::maxStep)
        return fieldError("step", QCoreApplication::translate("dextra", "must be in [%1, %2] rad, got %3")
                                      .arg(num(DesignLimits::minStep), num(DesignLimits::maxStep), num(d.step)));
    if (!std::isfinite(d.maxStroke) || !(d.maxStroke > 0) || d.maxStroke > 2 * std::numbers::pi)
        return fieldError("max_stroke", QCoreApplication::translate("dextra", "must be in (0, 2π] rad, got %1")
                                            .arg(num(d.maxStroke)));
    if (!std::isfinite(d.minClearance) || d.minClearance < 0 || d.minClearance > DesignLimits::maxLength)
        return fieldError("min_clearance", QCoreApplication::translate("dextra", "must be ≥ 0 m, got %1")
                                               .arg(num(d.minClearance)));
    // The load model's inputs: the messages name the field, the value and the range.
    if (const auto servo = servoSpec(d.servoModel, d.supplyVoltage); !servo)
        return servo.error();
    if (Status load = d.load.validate(); !load)
        return load;

    // A tip that enters the pulley at some start angles makes those candidates infeasible
    // (evaluateStroke() says so); only a range in which every start angle does is no design.
    const double clearance = maxClearanceOver(g, d.thetaMin, d.thetaMax);
    if (!(clearance > 0))
        return Error{QCoreApplication::translate(
                         "dextra", "lever tip inside the pulley over the whole start-angle range θ_A0 ∈ [%1, %2] rad "
                                   "(tip at least %3 m inside the pulley rim, R_B = %4 m): move the pulley or change R_A")
                         .arg(num(d.thetaMin), num(d.thetaMax), num(-clearance), num(g.rB))};
    return Ok{};
}

} // namespace dextra
