// SPDX-License-Identifier: GPL-3.0-or-later
// The closed-form start-angle optimum against the sweep and refinement.
#include "dextra/design/analyticoptimum.h"
#include "dextra/design/stroke.h"
#include "dextra/design/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

using namespace dextra;
using Binding = AnalyticOptimum::Binding;

namespace {

constexpr double kPi = std::numbers::pi;

double uniform(std::mt19937 &rng, double lo, double hi)
{
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A layout like the built hand: pulley above the motor axis, the lever's tip circle inside
/// the pulley distance (R_A < |O_B| − R_B), a pull well below the lever's diameter.
Design handLike(std::mt19937 &rng)
{
    Design d;
    Geometry &g = d.geometry;
    g.rA = uniform(rng, 0.04, 0.15);
    g.rB = uniform(rng, 0.003, 0.015);
    const double rho = g.rA + g.rB + uniform(rng, 0.002, 0.04);
    const double psi = uniform(rng, kPi / 2 - 0.15, kPi / 2 + 0.3);
    g.l = rho * std::cos(psi);
    g.h = rho * std::sin(psi);
    d.targetPull = uniform(rng, 0.1, 0.6) * g.rA;
    d.thetaMin = 0.9;
    d.thetaMax = 3.0;
    d.gamma = uniform(rng, 0, 0.05);
    return d;
}

void expectFinite(const AnalyticOptimum &o)
{
    for (double v : {o.thetaA0, o.deltaThetaA, o.cosPhi, o.costJ, o.thetaB, o.boundThetaA0})
        EXPECT_TRUE(std::isfinite(v));
}

/// Sweep with the refinement started from the grid pick only: the check that does not lean on
/// the closed form.
SweepResult gridSweep(const Design &d)
{
    auto r = sweep(d, SweepOptions{.curveSamples = 0, .refine = true, .analyticStart = false});
    EXPECT_TRUE(r.ok()) << r.errorString().toStdString();
    return r.ok() ? r.value() : SweepResult{};
}

} // namespace

TEST(AnalyticOptimum, TableIIIIsTheChordOnAPulleyTangent)
{
    const Design d;
    const AnalyticOptimum o = analyticOptimum(d);
    ASSERT_TRUE(o.applies) << o.reason.toStdString();
    EXPECT_EQ(o.binding, Binding::None);
    EXPECT_TRUE(o.reason.isEmpty());
    EXPECT_NEAR(o.deltaThetaA, 2 * std::asin(0.03131 / (2 * 0.1126)), 1e-15);
    EXPECT_NEAR(o.deltaThetaA, 0.2789677, 1e-7); // docs/model.md §3.5, dextra-cli optimize
    EXPECT_NEAR(o.cosPhi, 0.99029, 1e-5);
    EXPECT_NEAR(o.thetaA0, 1.6302, 1e-4); // README: the refined sweep of Table III
    EXPECT_NEAR(o.costJ, 1.01 * o.deltaThetaA - 0.03131 / 0.1126, 1e-15);

    // Both tip positions lie on the tangent at the exit point, which does not move.
    const Pose start = evaluatePose(d.geometry, o.thetaA0);
    const Pose end = evaluatePose(d.geometry, o.thetaA0 + o.deltaThetaA);
    EXPECT_NEAR(start.thetaB, o.thetaB, 1e-12);
    EXPECT_NEAR(end.thetaB, o.thetaB, 1e-12);
    EXPECT_NEAR((end.tip - start.tip).norm(), d.targetPull, 1e-13);
    const Eigen::Vector2d along = (end.tip - start.tip).normalized();
    EXPECT_NEAR(std::abs(along.dot((start.exit - start.tip).normalized())), 1.0, 1e-12);
    // The chord the canvas draws is the core's: these tips and this exit point.
    EXPECT_NEAR((o.tipStart - start.tip).norm(), 0, 1e-15);
    EXPECT_NEAR((o.tipEnd - end.tip).norm(), 0, 1e-15);
    EXPECT_NEAR((o.exit - start.exit).norm(), 0, 1e-12);

    const SweepResult grid = gridSweep(d);
    ASSERT_TRUE(grid.feasible());
    EXPECT_NEAR(grid.best.thetaA0, o.thetaA0, 1e-9);
    EXPECT_NEAR(grid.best.deltaThetaA, o.deltaThetaA, 1e-9);
    EXPECT_FALSE(grid.refinedFromAnalytic);
    EXPECT_TRUE(grid.analytic.applies);
}

TEST(AnalyticOptimum, SweepAgreesOnRandomHandLikeDesigns)
{
    std::mt19937 rng(13);
    int agreeing = 0, draws = 0, notApplying = 0;
    double worstTheta = 0, worstDelta = 0;
    while (agreeing < 250 && draws < 5000) {
        ++draws;
        const Design d = handLike(rng);
        const AnalyticOptimum o = analyticOptimum(d);
        expectFinite(o);
        if (!o.applies) {
            ++notApplying;
            EXPECT_NE(o.binding, Binding::None);
            EXPECT_FALSE(o.reason.isEmpty());
            continue;
        }
        const SweepResult grid = gridSweep(d);
        ASSERT_TRUE(grid.feasible()) << "draw " << draws;
        worstTheta = std::max(worstTheta, std::abs(grid.best.thetaA0 - o.thetaA0));
        worstDelta = std::max(worstDelta, std::abs(grid.best.deltaThetaA - o.deltaThetaA));
        EXPECT_NEAR(grid.best.thetaA0, o.thetaA0, 1e-9) << "draw " << draws;
        EXPECT_NEAR(grid.best.deltaThetaA, o.deltaThetaA, 1e-9) << "draw " << draws;
        EXPECT_NEAR(grid.best.cosPhi0, o.cosPhi, 1e-9);
        EXPECT_NEAR(grid.best.cosPhiEnd, o.cosPhi, 1e-9);

        // Started at the closed form, the refinement stays there.
        auto seeded = sweep(d);
        ASSERT_TRUE(seeded.ok());
        EXPECT_TRUE(seeded->refinedFromAnalytic);
        EXPECT_NEAR(seeded->best.thetaA0, o.thetaA0, 1e-9);
        EXPECT_NEAR(seeded->best.deltaThetaA, o.deltaThetaA, 1e-9);
        EXPECT_LE(seeded->best.costJ, grid.best.costJ + 1e-12);
        ++agreeing;
    }
    EXPECT_GE(agreeing, 250) << "of " << draws << " draws";
    std::cout << "[          ] " << agreeing << " designs agree (" << notApplying << " drawn where a bound binds), "
              << "worst |Δθ_A0| " << worstTheta << " rad, worst |ΔΔθ_A| " << worstDelta << " rad\n";
}

TEST(AnalyticOptimum, NoStartAngleStrokesShorterThanTheChord)
{
    // The bound behind the closed form: the tendon grows by at most the tip's displacement.
    std::mt19937 rng(7);
    int feasible = 0;
    for (int i = 0; i < 400; ++i) {
        Design d = handLike(rng);
        const AnalyticOptimum o = analyticOptimum(d);
        ASSERT_GT(o.deltaThetaA, 0);
        for (int j = 0; j < 10; ++j) {
            const Stroke s = evaluateStroke(d, uniform(rng, 0.5, 3.0));
            if (!s.feasible)
                continue;
            ++feasible;
            EXPECT_GE(s.deltaThetaA, o.deltaThetaA - 1e-12);
        }
    }
    EXPECT_GT(feasible, 1000);
}

TEST(AnalyticOptimum, StartAngleRangeBindsAtTheNearerEnd)
{
    std::mt19937 rng(21);
    int checked = 0;
    for (int i = 0; i < 600 && checked < 200; ++i) {
        Design d = handLike(rng);
        const AnalyticOptimum free = analyticOptimum(d);
        if (!free.applies)
            continue;
        const bool above = (i % 2) == 0;
        const double gap = uniform(rng, 0.01, 0.2);
        d.thetaMin = above ? free.thetaA0 + gap : free.thetaA0 - gap - 0.6;
        d.thetaMax = above ? free.thetaA0 + gap + 0.6 : free.thetaA0 - gap;
        const AnalyticOptimum o = analyticOptimum(d);
        expectFinite(o);
        ASSERT_FALSE(o.applies);
        ASSERT_EQ(o.binding, Binding::StartAngleRange) << o.reason.toStdString();
        EXPECT_EQ(o.boundThetaA0, above ? d.thetaMin : d.thetaMax);
        EXPECT_TRUE(o.reason.contains(above ? QStringLiteral("θ_min") : QStringLiteral("θ_max")));
        const SweepResult r = gridSweep(d);
        if (!r.feasible())
            continue; // the whole shifted range may be infeasible: then there is no optimum to place
        EXPECT_NEAR(r.best.thetaA0, o.boundThetaA0, 1e-9) << "draw " << i;
        EXPECT_GT(r.best.deltaThetaA, o.deltaThetaA);
        EXPECT_FALSE(r.refinedFromAnalytic);
        ++checked;
    }
    EXPECT_GE(checked, 150);
}

TEST(AnalyticOptimum, ExitPointBelowThePulleyBinds)
{
    // Pulley to the right of the axis: the tangent configuration's exit point lies below
    // θ_B = −π/2, so the tendon would have to leave the pulley on its underside.
    std::mt19937 rng(5);
    int checked = 0, belowAtTheEnds = 0;
    for (int i = 0; i < 300; ++i) {
        Design d = handLike(rng);
        Geometry &g = d.geometry;
        const double rho = std::hypot(g.l, g.h);
        const double psi = uniform(rng, 0.3, 1.1);
        g.l = rho * std::cos(psi);
        g.h = rho * std::sin(psi);
        d.thetaMin = -1.0;
        d.thetaMax = 3.0;
        const AnalyticOptimum o = analyticOptimum(d);
        expectFinite(o);
        if (o.binding != Binding::ExitPointRange)
            continue;
        EXPECT_FALSE(o.applies);
        EXPECT_TRUE(o.reason.contains(QStringLiteral("θ_B")));
        if (o.thetaB >= -kPi / 2) // in range at both ends, the tip's arc takes it below on the way
            EXPECT_EQ(evaluateStroke(d, o.thetaA0).code, Infeasibility::ExitPointOutOfRange);
        else
            ++belowAtTheEnds;
        const SweepResult r = gridSweep(d);
        if (r.feasible()) {
            EXPECT_GT(r.best.deltaThetaA, o.deltaThetaA + 1e-9);
            EXPECT_FALSE(r.refinedFromAnalytic);
        }
        ++checked;
    }
    EXPECT_GE(checked, 100);
    EXPECT_GE(belowAtTheEnds, 50);
}

TEST(AnalyticOptimum, ClearanceBinds)
{
    Design d;
    const AnalyticOptimum free = analyticOptimum(d);
    ASSERT_TRUE(free.applies);
    const double clearance = minClearanceOver(d.geometry, free.thetaA0, free.thetaA0 + free.deltaThetaA);
    EXPECT_DOUBLE_EQ(free.clearance, clearance);
    d.minClearance = clearance + 0.0005;
    const AnalyticOptimum o = analyticOptimum(d);
    expectFinite(o);
    EXPECT_FALSE(o.applies);
    EXPECT_EQ(o.binding, Binding::Clearance);
    EXPECT_TRUE(o.reason.contains(QStringLiteral("min_clearance"))) << o.reason.toStdString();
    const SweepResult r = gridSweep(d);
    if (r.feasible()) {
        EXPECT_GT(r.best.deltaThetaA, o.deltaThetaA);
        EXPECT_GT(r.best.minClearance, d.minClearance);
    }
}

TEST(AnalyticOptimum, PullBeyondTheLeverDiameterIsInfeasible)
{
    for (double factor : {1.0, 1.5, 40.0}) {
        Design d;
        d.targetPull = factor * 2 * d.geometry.rA;
        const AnalyticOptimum o = analyticOptimum(d);
        expectFinite(o);
        EXPECT_FALSE(o.applies);
        EXPECT_EQ(o.binding, Binding::PullBeyondChord);
        EXPECT_EQ(o.deltaThetaA, 0);
        EXPECT_TRUE(o.reason.contains(QStringLiteral("2·R_A"))) << o.reason.toStdString();
        auto r = sweep(d);
        ASSERT_TRUE(r.ok());
        EXPECT_FALSE(r->feasible());
    }
}

TEST(AnalyticOptimum, StrokeLimitBinds)
{
    Design d;
    d.maxStroke = 0.2;
    const AnalyticOptimum o = analyticOptimum(d);
    EXPECT_FALSE(o.applies);
    EXPECT_EQ(o.binding, Binding::StrokeLimit);
    EXPECT_TRUE(o.reason.contains(QStringLiteral("max_stroke")));
}

TEST(AnalyticOptimum, LeverReachingPastThePulleyIsNotCovered)
{
    Design d;
    d.geometry.rA = 0.2;
    d.thetaMin = 0.5;
    const AnalyticOptimum o = analyticOptimum(d);
    expectFinite(o);
    EXPECT_FALSE(o.applies);
    EXPECT_EQ(o.binding, Binding::LeverReachesPastPulley);
    EXPECT_TRUE(o.reason.contains(QStringLiteral("R_A")));
}

TEST(AnalyticOptimum, InvalidDesignNamesTheField)
{
    Design d;
    d.geometry.rB = -0.001;
    const AnalyticOptimum o = analyticOptimum(d);
    EXPECT_FALSE(o.applies);
    EXPECT_EQ(o.binding, Binding::Infeasible);
    EXPECT_TRUE(o.reason.startsWith(QStringLiteral("R_B"))) << o.reason.toStdString();
}

TEST(AnalyticOptimum, NeverNaNOnArbitraryDesigns)
{
    std::mt19937 rng(99);
    int applies = 0;
    for (int i = 0; i < 3000; ++i) {
        Design d;
        Geometry &g = d.geometry;
        g.rA = uniform(rng, 0.005, 0.3);
        g.rB = uniform(rng, 0.001, 0.05);
        g.h = uniform(rng, -0.3, 0.3);
        g.l = uniform(rng, -0.3, 0.3);
        d.targetPull = uniform(rng, 0.001, 0.2);
        d.thetaMin = uniform(rng, -3, 3);
        d.thetaMax = d.thetaMin + uniform(rng, 0, 2 * kPi);
        d.minClearance = uniform(rng, 0, 0.01);
        const AnalyticOptimum o = analyticOptimum(d);
        expectFinite(o);
        EXPECT_EQ(o.applies, o.binding == Binding::None);
        EXPECT_EQ(o.applies, o.reason.isEmpty());
        if (o.applies) {
            ++applies;
            const Stroke s = evaluateStroke(d, o.thetaA0);
            EXPECT_TRUE(s.feasible);
            EXPECT_GE(o.thetaA0, d.thetaMin);
            EXPECT_LE(o.thetaA0, d.thetaMax);
        }
    }
    EXPECT_GT(applies, 50);
}

TEST(AnalyticOptimum, BindingNamesAreStable)
{
    EXPECT_EQ(bindingName(Binding::None), QStringLiteral("none"));
    EXPECT_EQ(bindingName(Binding::StartAngleRange), QStringLiteral("start_angle_range"));
    EXPECT_EQ(bindingName(Binding::ExitPointRange), QStringLiteral("exit_point_range"));
    EXPECT_EQ(bindingName(Binding::Clearance), QStringLiteral("clearance"));
    EXPECT_EQ(bindingName(Binding::LeverReachesPastPulley), QStringLiteral("lever_reaches_past_pulley"));
    EXPECT_EQ(bindingName(Binding::Infeasible), QStringLiteral("infeasible"));
    EXPECT_EQ(bindingName(Binding::PullBeyondChord), QStringLiteral("pull_beyond_chord"));
    EXPECT_EQ(bindingName(Binding::StrokeLimit), QStringLiteral("stroke_limit"));
}

TEST(AnalyticOptimum, PastThePulleyTheChordIsNoLongerTheOptimum)
{
    // Why LeverReachesPastPulley is not covered: once the tip circle reaches past the pulley the
    // chord's line can cross it, and the sweep's optimum differs from 2·asin(ΔL/2R_A) (measured:
    // in every feasible draw, by up to 0.69 rad, always longer than the chord's stroke).
    std::mt19937 rng(17);
    int feasible = 0, differing = 0, shorter = 0;
    double largest = 0;
    for (int i = 0; i < 400; ++i) {
        Design d;
        Geometry &g = d.geometry;
        g.rB = uniform(rng, 0.003, 0.015);
        const double rho = uniform(rng, 0.05, 0.12);
        g.rA = rho - g.rB + uniform(rng, 0.0, 0.06); // R_A ≥ |O_B| − R_B
        const double psi = uniform(rng, kPi / 2 - 0.3, kPi / 2 + 0.3);
        g.l = rho * std::cos(psi);
        g.h = rho * std::sin(psi);
        d.targetPull = uniform(rng, 0.1, 0.5) * g.rA;
        d.thetaMin = -1.0;
        d.thetaMax = 3.5;
        const AnalyticOptimum o = analyticOptimum(d);
        expectFinite(o);
        ASSERT_EQ(o.binding, Binding::LeverReachesPastPulley);
        const SweepResult r = gridSweep(d);
        if (!r.feasible())
            continue;
        ++feasible;
        EXPECT_FALSE(r.refinedFromAnalytic);
        const double gap = std::abs(r.best.deltaThetaA - o.deltaThetaA);
        largest = std::max(largest, gap);
        shorter += r.best.deltaThetaA < o.deltaThetaA - 1e-6 ? 1 : 0;
        differing += gap > 1e-6 ? 1 : 0;
    }
    std::cout << "[          ] " << differing << " of " << feasible << " feasible designs past the pulley differ, by up to "
              << largest << " rad (" << shorter << " with a stroke shorter than the chord's)\n";
    EXPECT_GT(feasible, 50);
    EXPECT_GT(differing, 0);
}
