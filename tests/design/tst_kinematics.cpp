// SPDX-License-Identifier: GPL-3.0-or-later
// The exact lever/pulley kinematics against the paper (Table IV) and its own identities.
#include "dextra/design/stroke.h"
#include "dextra/design/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace dextra;

namespace {

Design tableIII()
{
    return Design{}; // the defaults are the built hand (Table III) and the target pull ΔL of docs/model.md §1.3
}

} // namespace

TEST(Kinematics, TableIVFirstRowAtHalfPi)
{
    const Stroke s = evaluateStroke(tableIII(), std::numbers::pi / 2);
    ASSERT_TRUE(s.feasible) << s.reason.toStdString();
    EXPECT_NEAR(s.cosPhi0, 0.9497, 0.005);
    EXPECT_NEAR(s.deltaThetaA, 0.2800, 0.005);
    EXPECT_NEAR(s.pullLength, 0.03131, 1e-12);
}

TEST(Kinematics, TableIVSecondRowShortLever)
{
    // The prediction of Table IV: R_A = 0.0586 m at the start angle where cos φ0 = 0.96.
    Design d = tableIII();
    d.geometry.rA = 0.0586;
    const Stroke s = evaluateStroke(d, 2.2547);
    ASSERT_TRUE(s.feasible) << s.reason.toStdString();
    EXPECT_NEAR(s.cosPhi0, 0.9600, 0.005);
    EXPECT_NEAR(s.deltaThetaA, 0.5409, 0.005);
}

TEST(Kinematics, PoseAtHalfPiMatchesHandComputation)
{
    // P_A = (0, R_A); the tangent from below-left touches the pulley on its lower right.
    const Pose p = evaluatePose(Geometry{}, std::numbers::pi / 2);
    ASSERT_TRUE(p.valid);
    EXPECT_NEAR(p.tip.x(), 0.0, 1e-15);
    EXPECT_NEAR(p.tip.y(), 0.1126, 1e-15);
    // The exit point is on the pulley and the segment is tangent there.
    const Eigen::Vector2d radial = p.exit - Geometry{}.pulleyCentre();
    EXPECT_NEAR(radial.norm(), 0.008, 1e-15);
    EXPECT_NEAR(radial.dot(p.exit - p.tip), 0.0, 1e-15);
    EXPECT_GT(p.thetaB, -std::numbers::pi / 2);
    EXPECT_LT(p.thetaB, 0.0);
    EXPECT_NEAR(p.length, p.tangentLength + 0.008 * -p.thetaB, 1e-15);
}

TEST(Kinematics, LengthDerivativeIsRACosPhiAtRandomDesigns)
{
    // dℓ/dθ_A = R_A cos φ exactly: the wrap term cancels the tangent point's motion.
    std::mt19937 rng(20240826);
    std::uniform_real_distribution<double> rA(0.02, 0.2), rB(0.002, 0.02), h(0.03, 0.2), l(-0.03, 0.05),
        theta(0.5, 3.5);
    int checked = 0;
    for (int i = 0; i < 2000; ++i) {
        const Geometry g{rA(rng), rB(rng), h(rng), l(rng)};
        const double th = theta(rng);
        const double e = 1e-6;
        const Pose a = evaluatePose(g, th - e), b = evaluatePose(g, th + e), p = evaluatePose(g, th);
        // Stay away from the tip-in-pulley region and from the θ_B unwrap cut.
        if (!a.valid || !b.valid || p.clearance < 1e-3 || std::abs(a.thetaB - b.thetaB) > 0.1)
            continue;
        const double numeric = (b.length - a.length) / (2 * e);
        EXPECT_NEAR(numeric, g.rA * p.cosPhi, 1e-7 * std::max(1.0, g.rA))
            << "R_A=" << g.rA << " R_B=" << g.rB << " H=" << g.h << " L=" << g.l << " θ=" << th;
        ++checked;
    }
    EXPECT_GT(checked, 1000); // most random designs are usable; the test must really test
}

TEST(Kinematics, ClosedFormCostEqualsQuadrature)
{
    const Design d = tableIII();
    for (double th0 : {1.5708, 1.7, 1.9, 2.2, 2.5}) {
        const Stroke s = evaluateStroke(d, th0);
        ASSERT_TRUE(s.feasible);
        EXPECT_NEAR(s.costJ, costByQuadrature(d, th0, s.deltaThetaA), 1e-9) << "θ_A0=" << th0;
    }
}

TEST(Kinematics, TipInsidePulleyIsReportedNotNaN)
{
    Geometry g;
    g.rA = std::hypot(g.l, g.h); // the tip passes through the pulley centre
    const double atCentre = std::atan2(g.h, g.l);
    const Pose p = evaluatePose(g, atCentre);
    EXPECT_FALSE(p.valid);
    EXPECT_LT(p.clearance, 0);
    EXPECT_EQ(p.cosPhi, 0);
    EXPECT_EQ(p.length, 0);

    Design d;
    d.geometry = g;
    const Stroke s = evaluateStroke(d, atCentre);
    EXPECT_FALSE(s.feasible);
    EXPECT_EQ(s.code, Infeasibility::TipInsidePulley);
    EXPECT_TRUE(std::isfinite(s.deltaThetaA) && std::isfinite(s.costJ) && std::isfinite(s.cosPhi0));
    EXPECT_FALSE(s.reason.isEmpty());
}

TEST(Kinematics, NonFiniteStartAngleIsInfeasibleAndFinite)
{
    for (double bad : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
        const Stroke s = evaluateStroke(tableIII(), bad);
        EXPECT_FALSE(s.feasible);
        EXPECT_EQ(s.code, Infeasibility::InvalidDesign);
        EXPECT_TRUE(std::isfinite(s.thetaA0) && std::isfinite(s.minClearance) && std::isfinite(s.costJ));
        EXPECT_FALSE(s.reason.contains(QStringLiteral("nan")));
    }
}

TEST(Kinematics, UnreachablePullIsInfeasibleWithReason)
{
    Design d = tableIII();
    d.targetPull = 1.0; // a metre of tendon from an 11 cm lever
    const Stroke s = evaluateStroke(d, std::numbers::pi / 2);
    EXPECT_FALSE(s.feasible);
    EXPECT_EQ(s.code, Infeasibility::PullUnreachable);
    EXPECT_GT(s.pullLength, 0.1); // it reports how far it got: about 2 R_A
    EXPECT_LT(s.pullLength, 1.0);
    EXPECT_TRUE(s.reason.contains(QStringLiteral("unreachable")));
}

TEST(Kinematics, MaxStrokeLimitsTheSearch)
{
    Design d = tableIII();
    d.maxStroke = 0.2; // the Table III stroke needs 0.28 rad
    const Stroke s = evaluateStroke(d, std::numbers::pi / 2);
    EXPECT_FALSE(s.feasible);
    EXPECT_EQ(s.code, Infeasibility::PullUnreachable);
    d.maxStroke = 0.3;
    EXPECT_TRUE(evaluateStroke(d, std::numbers::pi / 2).feasible);
}

TEST(Kinematics, MinCosPhiAlongStrokeIsTheTrueMinimum)
{
    const Design d = tableIII();
    for (double th0 : {1.5708, 1.65, 1.73, 2.0, 2.4}) {
        const Stroke s = evaluateStroke(d, th0);
        ASSERT_TRUE(s.feasible);
        double dense = 2;
        for (int i = 0; i <= 10000; ++i)
            dense = std::min(dense, evaluatePose(d.geometry, th0 + s.deltaThetaA * i / 10000).cosPhi);
        EXPECT_NEAR(s.cosPhiMin, dense, 1e-6) << "θ_A0=" << th0;
        EXPECT_LE(s.cosPhiMin, std::min(s.cosPhi0, s.cosPhiEnd) + 1e-15);
    }
}

TEST(Kinematics, ClearanceMinimumIsClosedForm)
{
    const Geometry g;
    double where = 0;
    const double psi = std::atan2(g.h, g.l);
    const double c = minClearanceOver(g, 1.0, 2.0, &where);
    EXPECT_NEAR(where, psi, 1e-15); // the lever points at the pulley inside [1, 2]
    EXPECT_NEAR(c, std::abs(std::hypot(g.h, g.l) - g.rA) - g.rB, 1e-15);
    // A range that misses ψ: the minimum is at the nearer end.
    const double c2 = minClearanceOver(g, 2.0, 3.0, &where);
    EXPECT_DOUBLE_EQ(where, 2.0);
    EXPECT_DOUBLE_EQ(c2, evaluatePose(g, 2.0).clearance);
}

TEST(Kinematics, TrajectorySamplesCoverTheStrokeExactly)
{
    const Design d = tableIII();
    const Stroke s = evaluateStroke(d, std::numbers::pi / 2);
    auto samples = sampleTrajectory(d, s.thetaA0, s.deltaThetaA, 0.01);
    ASSERT_TRUE(samples.ok());
    ASSERT_EQ(samples->size(), 30u); // 0, 0.01, …, 0.28, then the end Δθ_A = 0.280013
    EXPECT_EQ(samples->front().pulled, 0.0);
    EXPECT_NEAR(samples->back().deltaThetaA, s.deltaThetaA, 0);
    EXPECT_NEAR(samples->back().pulled, d.targetPull, 1e-12);
    for (size_t i = 1; i < samples->size(); ++i)
        EXPECT_GT((*samples)[i].pulled, (*samples)[i - 1].pulled);
    EXPECT_FALSE(sampleTrajectory(d, s.thetaA0, s.deltaThetaA, 0).ok());
    EXPECT_FALSE(sampleTrajectory(d, s.thetaA0, s.deltaThetaA, std::nan("")).ok());
    EXPECT_FALSE(sampleTrajectory(d, s.thetaA0, s.deltaThetaA, 1e-9, 1000).ok());
}

TEST(Design, ValidationNamesTheField)
{
    const auto message = [](auto mutate) {
        Design d;
        mutate(d);
        const Status st = validateDesign(d);
        return st.ok() ? std::string("ok") : st.errorString().toStdString();
    };
    EXPECT_EQ(message([](Design &) {}), "ok");
    EXPECT_NE(message([](Design &d) { d.geometry.rA = -0.1; }).find("R_A"), std::string::npos);
    EXPECT_NE(message([](Design &d) { d.geometry.rB = 0; }).find("R_B"), std::string::npos);
    EXPECT_NE(message([](Design &d) { d.geometry.h = std::nan(""); }).find("H"), std::string::npos);
    EXPECT_NE(message([](Design &d) { d.geometry.l = INFINITY; }).find("L"), std::string::npos);
    EXPECT_NE(message([](Design &d) { d.targetPull = 0; }).find("target_pull"), std::string::npos);
    EXPECT_NE(message([](Design &d) { d.thetaMin = 2.7; }).find("empty start-angle range"), std::string::npos);
    EXPECT_NE(message([](Design &d) { d.candidates = 0; }).find("candidates"), std::string::npos);
    EXPECT_NE(message([](Design &d) { d.step = 0; }).find("step"), std::string::npos);
    EXPECT_NE(message([](Design &d) { d.gamma = -1; }).find("gamma"), std::string::npos);
    EXPECT_NE(message([](Design &d) { d.maxStroke = 0; }).find("max_stroke"), std::string::npos);
    // The tip lies inside the pulley at every start angle of the range: no design at all.
    EXPECT_NE(message([](Design &d) { d.geometry.rB = 0.3; }).find("inside the pulley"), std::string::npos);
    EXPECT_NE(message([](Design &d) {
                  d.geometry.rA = std::hypot(d.geometry.h, d.geometry.l);
                  d.thetaMin = d.thetaMax = std::atan2(d.geometry.h, d.geometry.l);
              }).find("inside the pulley"),
              std::string::npos);
}

TEST(Design, TipInThePulleyAtSomeStartAnglesMakesThoseCandidatesInfeasible)
{
    // The tip circle passes through the pulley inside the start-angle range: the candidates
    // near the pulley are infeasible with that reason, the others are still a design.
    Design d;
    d.geometry.rA = std::hypot(d.geometry.h, d.geometry.l);
    d.thetaMin = 1.0;
    ASSERT_TRUE(validateDesign(d).ok()) << validateDesign(d).errorString().toStdString();
    const Result<SweepResult> r = sweep(d);
    ASSERT_TRUE(r.ok());
    int inside = 0, usable = 0;
    for (const SweepCandidate &c : r->candidates) {
        if (c.stroke.code == Infeasibility::TipInsidePulley) {
            ++inside;
            EXPECT_NE(c.stroke.reason.indexOf(QStringLiteral("pulley")), -1);
        }
        if (c.stroke.feasible)
            ++usable;
    }
    EXPECT_GT(inside, 0);
    EXPECT_GT(usable, 0);
    EXPECT_TRUE(r->feasible());
}
