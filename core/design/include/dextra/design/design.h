// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/fingerload.h"
#include "dextra/design/geometry.h"
#include "dextra/common/result.h"

#include <QString>

#include <numbers>

namespace dextra {

/// How a stroke is rolled out: the exact closed form, or the paper's stepwise Eq. 9.
enum class Solver { Exact, Paper };

QString solverName(Solver s);                   ///< "exact" / "paper"
std::optional<Solver> solverFromName(const QString &name);

/**
 * One design of one finger actuator: the mechanism plus what the optimisation needs.
 * SI units (m, rad). Defaults are the built hand (Table III) and the target pull that
 * reproduces Table IV (docs/model.md §1.3).
 */
struct Design
{
    Geometry geometry;
    double thetaMin = std::numbers::pi / 2; ///< start-angle range, lower end (rad)
    double thetaMax = 2.6;                  ///< start-angle range, upper end (rad)
    double targetPull = 0.03131;            ///< ΔL: tendon pull for full flexion (m)
    double gamma = 0.01;                    ///< weight of |Δθ_A| in J (1/rad·rad = 1)
    int candidates = 100;                   ///< start-angle candidates k of the grid
    Solver solver = Solver::Exact;
    double step = 0.005;                    ///< δθ_A of the paper solver (rad)
    double maxStroke = std::numbers::pi;    ///< largest Δθ_A a stroke may take (rad)
    double minClearance = 0.0;              ///< tip–pulley-rim clearance required (m)
    QString servoModel = QStringLiteral("ST3025");       ///< servoModels(): the motor's model (servolibrary.h)
    double supplyVoltage = 12.0;            ///< V the servo runs at
    FingerLoad load = FingerLoad::singleFinger(); ///< what the motor pulls against (fingerload.h)

    bool operator==(const Design &) const = default;
};

/// Limits enforced by validateDesign(); the GUI uses them for its spin boxes too.
struct DesignLimits
{
    static constexpr double maxLength = 10.0;     ///< m: nothing in a hand is 10 m long
    static constexpr int minCandidates = 1;
    static constexpr int maxCandidates = 1000000;
    static constexpr double minStep = 1e-6;       ///< rad
    static constexpr double maxStep = 0.5;        ///< rad
    static constexpr double maxGamma = 1e6;
};

/**
 * Checks one design for the cases that make it meaningless before any stroke is rolled out:
 * non-finite or non-positive lengths, an empty or non-finite start-angle range, bad counts
 * and steps, a lever tip that lies inside the pulley over the whole range (where it enters the
 * pulley at only some start angles, those candidates are infeasible strokes with that reason).
 * The message names the field, the value and the limit.
 * Whether ΔL is reachable is a property of strokes: see evaluateStroke() and sweep().
 */
Status validateDesign(const Design &d);

/// Why a single stroke cannot be used.
enum class Infeasibility {
    None,
    InvalidDesign,     ///< validateDesign() failed
    TipInsidePulley,   ///< the tip touches/enters the pulley (or the clearance margin) on the way
    PullUnreachable,   ///< ΔL not reached before cos φ falls to 0 or maxStroke is used up
    ExitPointOutOfRange, ///< θ_B leaves [−π/2, 0] (Eq. 4 / the paper's θ_B range)
    StartOutOfRange,   ///< θ_A0 outside [thetaMin, thetaMax] (Eq. 7)
    SolverFailed,      ///< the paper solver's NLopt step did not converge
};

/**
 * One stroke from θ_A0 until the tendon has been pulled by ΔL: the numbers of Table IV.
 * Always finite. When `feasible` is false, `reason` says why in words, and the numeric
 * fields hold what could be computed (0 otherwise).
 */
struct Stroke
{
    double thetaA0 = 0;
    double deltaThetaA = 0;  ///< Δθ_A, rad
    double cosPhi0 = 0;      ///< cos φ at the start
    double cosPhiEnd = 0;    ///< cos φ at the end
    double cosPhiMin = 0;    ///< minimum of cos φ along the whole stroke
    double costJ = 0;        ///< J (Eq. 1)
    double pullLength = 0;   ///< tendon pulled, m (= ΔL when feasible)
    double thetaB0 = 0;      ///< exit-point angle at the start
    double thetaBEnd = 0;    ///< exit-point angle at the end
    double minClearance = 0; ///< smallest tip–pulley-rim clearance along the stroke, m
    bool feasible = false;
    Infeasibility code = Infeasibility::InvalidDesign;
    QString reason;
};

} // namespace dextra
