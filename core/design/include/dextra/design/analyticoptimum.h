// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/design.h"
#include "dextra/design/geometry.h"

#include <QString>

namespace dextra {

/**
 * The start-angle optimum of J in closed form (docs/model.md §3.5).
 *
 * The tendon length ℓ is the length of a taut string from the lever tip around the pulley, so
 * it can grow by at most the tip's displacement: ΔL ≤ |P_A(θ0+Δ) − P_A(θ0)| = 2 R_A sin(Δ/2).
 * Hence Δθ_A ≥ 2·asin(ΔL / 2R_A) for every start angle, with equality exactly when both tip
 * positions lie on one tangent of the pulley (the tip moves straight along the tendon: tangent
 * point and wrap unchanged, the pull is the chord). There cos φ = cos(Δ/2) at both ends (the
 * angle between a chord and the arc's tangent is half the arc). Since J = (1+γ)Δθ_A − ΔL/R_A,
 * that configuration is the global optimum whenever it is feasible.
 *
 * θ_A0* in closed form: the chord's line has normal n = (cos θ_m, sin θ_m), θ_m = θ_A0 + Δ/2,
 * and lies R_A cos(Δ/2) from O_A. The tendon runs along −(chord direction), so the pulley centre
 * is on the +n side: L cos θ_m + H sin θ_m = R_A cos(Δ/2) + R_B, i.e. with |O_B| = ρ and ψ its
 * polar angle, θ_m = ψ + acos((R_A cos(Δ/2) + R_B)/ρ) (the other root, ψ − acos(…), is the
 * left-hand tangent, along which the tip would move towards the pulley). The exit point is
 * P_B = O_B − R_B n, θ_B = θ_m − π at both ends.
 *
 * The bound ΔL ≤ chord needs the chord to miss the pulley, which holds when the lever's tip
 * circle stays inside the pulley distance (R_A < |O_B| − R_B, every hand-like layout). A
 * lever reaching past the pulley is reported as not covered.
 */
struct AnalyticOptimum
{
    /// Why the closed form is not the constrained optimum (None: it is).
    enum class Binding {
        None,
        Infeasible,             ///< invalid design, or the exact stroke does not confirm it
        PullBeyondChord,        ///< ΔL ≥ 2R_A: no chord of the lever's arc is that long
        StrokeLimit,            ///< Δθ_A* > max_stroke
        LeverReachesPastPulley, ///< R_A ≥ |O_B| − R_B: the chord bound is not guaranteed
        StartAngleRange,        ///< θ_A0* outside [θ_min, θ_max]: the optimum is on a range end
        ExitPointRange,         ///< θ_B* = θ_m − π outside [−π/2, 0]
        Clearance,              ///< the tip comes within min_clearance of the pulley rim
    };

    bool applies = false;    ///< the closed form is the sweep's optimum for this design
    Binding binding = Binding::Infeasible;
    /// The closed-form numbers wherever they can be computed (also when !applies, for the
    /// reason); all 0 when they cannot. Always finite.
    double thetaA0 = 0;      ///< θ_A0*, rad
    double deltaThetaA = 0;  ///< Δθ_A* = 2 asin(ΔL / 2R_A), rad
    double cosPhi = 0;       ///< cos φ* = cos(Δθ_A*/2), at both ends of the stroke
    double costJ = 0;        ///< (1+γ)Δθ_A* − ΔL/R_A
    double thetaB = 0;       ///< exit-point angle θ_m − π, the same at both ends, rad
    double clearance = 0;    ///< smallest tip–pulley-rim clearance along that stroke, m
    /// The chord for drawing: the tip at θ_A0* and at θ_A0* + Δθ_A*, and the exit point P_B on
    /// the same line (metres, the core's frame).
    Eigen::Vector2d tipStart{0, 0};
    Eigen::Vector2d tipEnd{0, 0};
    Eigen::Vector2d exit{0, 0};
    /// Which end of [θ_min, θ_max] the constrained optimum takes when StartAngleRange binds.
    double boundThetaA0 = 0;
    QString reason;          ///< why it does not apply, in words (empty when it applies)
};

QString bindingName(AnalyticOptimum::Binding b); ///< "none", "start_angle_range", … (CLI/JSON)

/// The closed form for `d` (exact model; the solver setting does not matter). A few µs: one
/// evaluateStroke() to confirm the configuration is feasible and cos φ is equal at both ends.
AnalyticOptimum analyticOptimum(const Design &d);

} // namespace dextra
