// SPDX-License-Identifier: GPL-3.0-or-later
// Design objectives besides J and the Pareto front of stroke time against force
// margin.
#include "dextra/design/pareto.h"
#include "dextra/design/sweep.h"
#include "dextra/design/tolerance.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <random>

using namespace dextra;

namespace {

/// R_A and H varied around Table III: the lever length is the trade-off between speed and force.
DesignOptimizationSpec leverSpec()
{
    const Design d;
    DesignOptimizationSpec spec = DesignOptimizationSpec::around(d.geometry, {DesignVariable::RA, DesignVariable::H});
    spec.variables[size_t(DesignVariable::RA)].lower = 0.05;
    spec.variables[size_t(DesignVariable::RA)].upper = 0.15;
    spec.maxStroke = 1.2;
    spec.maxEvaluations = 150;
    return spec;
}

} // namespace

TEST(DesignObjectives, NamesRoundTripAndUnknownNamesAreRefused)
{
    EXPECT_EQ(designObjectives(), (QStringList{QStringLiteral("J"), QStringLiteral("time"), QStringLiteral("force"),
                                               QStringLiteral("footprint"), QStringLiteral("robust-time")}));
    for (const QString &name : designObjectives())
        EXPECT_EQ(objectiveName(*objectiveFromName(name)), name);
    EXPECT_FALSE(objectiveFromName(QStringLiteral("speed")).has_value());
    EXPECT_EQ(DesignOptimizationSpec{}.objective, DesignObjective::J); // J stays the default
}

TEST(DesignObjectives, FootprintIsTheBoundingBoxOfTheSweptSectorAndThePulley)
{
    Geometry g;
    g.rA = 0.1;
    g.rB = 0.01;
    g.l = 0.0;
    g.h = 0.12;
    // Lever from 90° to 180°: the sector spans x ∈ [−0.1, 0], y ∈ [0, 0.1]; the pulley
    // x ∈ [−0.01, 0.01], y ∈ [0.11, 0.13]. Box: 0.11 × 0.13.
    EXPECT_NEAR(footprintArea(g, std::numbers::pi / 2, std::numbers::pi / 2), 0.11 * 0.13, 1e-15);
    // From 100° to 170°: the arc passes no axis; its ends decide the box.
    const double a = 100 * std::numbers::pi / 180, b = 170 * std::numbers::pi / 180;
    const double xLo = g.rA * std::cos(b), yHi = std::max(g.h + g.rB, g.rA * std::sin(a));
    EXPECT_NEAR(footprintArea(g, a, b - a), (0.01 - xLo) * (yHi - 0), 1e-15);
    // Sampled check on random sectors: the box of 20 000 points of the sector never exceeds
    // the closed form and comes within the sampling error of it.
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), span(0.05, 3.0);
    for (int trial = 0; trial < 50; ++trial) {
        const double t0 = angle(rng), dt = span(rng);
        double xl = std::min(0.0, g.l - g.rB), xh = std::max(0.0, g.l + g.rB);
        double yl = std::min(0.0, g.h - g.rB), yh = std::max(0.0, g.h + g.rB);
        for (int i = 0; i <= 20000; ++i) {
            const double t = t0 + dt * i / 20000.0;
            xl = std::min(xl, g.rA * std::cos(t));
            xh = std::max(xh, g.rA * std::cos(t));
            yl = std::min(yl, g.rA * std::sin(t));
            yh = std::max(yh, g.rA * std::sin(t));
        }
        const double exact = footprintArea(g, t0, dt);
        EXPECT_GE(exact, (xh - xl) * (yh - yl) - 1e-15) << trial;
        EXPECT_NEAR(exact, (xh - xl) * (yh - yl), 1e-7) << trial;
    }
}

TEST(DesignObjectives, JStaysTheDefaultAndGivesTheSameRunAsBefore)
{
    // The J run is the one it always was: no load constraint joins COBYLA's, so the same
    // evaluations give the same optimum whether the objective is named or left at its default.
    const Design d;
    DesignOptimizationSpec spec = DesignOptimizationSpec::around(d.geometry, {DesignVariable::H, DesignVariable::L});
    spec.maxEvaluations = 80;
    auto byDefault = optimizeDesign(d, spec);
    spec.objective = DesignObjective::J;
    auto named = optimizeDesign(d, spec);
    ASSERT_TRUE(byDefault.ok() && named.ok());
    EXPECT_EQ(byDefault->evaluations, named->evaluations);
    EXPECT_EQ(byDefault->optimized, named->optimized);
    EXPECT_DOUBLE_EQ(named->objectiveValue, named->stroke.costJ);
    EXPECT_LE(named->objectiveValue, named->initialObjectiveValue + 1e-12);
}

TEST(DesignObjectives, EachObjectiveImprovesOnTheStartAndKeepsTheConstraints)
{
    const Design d;
    for (DesignObjective o : {DesignObjective::Time, DesignObjective::Force, DesignObjective::Footprint}) {
        DesignOptimizationSpec spec = leverSpec();
        spec.objective = o;
        auto r = optimizeDesign(d, spec);
        ASSERT_TRUE(r.ok()) << objectiveName(o).toStdString() << ": " << r.errorString().toStdString();
        ASSERT_TRUE(r->feasible) << objectiveName(o).toStdString() << ": " << r->message.toStdString();
        EXPECT_TRUE(std::isfinite(r->objectiveValue));
        EXPECT_EQ(r->objective, o);
        EXPECT_DOUBLE_EQ(r->objectiveValue, objectiveValue(o, r->optimized, r->stroke, r->load));
        if (o == DesignObjective::Force)
            EXPECT_GE(r->objectiveValue, r->initialObjectiveValue - 1e-9);
        else
            EXPECT_LE(r->objectiveValue, r->initialObjectiveValue + 1e-9) << objectiveName(o).toStdString();
        EXPECT_GE(r->stroke.cosPhiMin, spec.minCosPhi - 1e-6);
        EXPECT_LE(r->stroke.deltaThetaA, spec.maxStroke + 1e-9);
        EXPECT_GE(r->stroke.minClearance, spec.minClearance - 1e-9);
        if (o == DesignObjective::Time) {
            EXPECT_TRUE(r->load.closes) << r->load.reason.toStdString();
        }
    }
}

TEST(DesignObjectives, TimeObjectiveNeverPicksAFingerThatDoesNotClose)
{
    // A load far beyond the servo's stall tension at any lever length in the bounds (ST3025:
    // about 3.9 N·m, so at most ~80 N at R_A = 50 mm): nothing closes, so there is no
    // feasible design (and no NaN, no "fast" stalled stroke).
    Design d;
    ASSERT_FALSE(d.load.fingers.empty());
    d.load.fingers.front().preload = 900;
    DesignOptimizationSpec spec = leverSpec();
    spec.objective = DesignObjective::Time;
    spec.maxEvaluations = 60;
    auto r = optimizeDesign(d, spec);
    ASSERT_TRUE(r.ok()) << r.errorString().toStdString();
    EXPECT_FALSE(r->feasible);
    EXPECT_FALSE(r->load.closes);
    EXPECT_TRUE(std::isfinite(r->objectiveValue));
}

TEST(DesignObjectives, BadObjectiveOrMarginBoundIsAnErrorNamingTheField)
{
    const Design d;
    DesignOptimizationSpec spec = leverSpec();
    spec.objective = static_cast<DesignObjective>(7);
    EXPECT_TRUE(optimizeDesign(d, spec).errorString().startsWith(QStringLiteral("objective:")));
    spec = leverSpec();
    spec.minForceMargin = std::nan("");
    EXPECT_TRUE(optimizeDesign(d, spec).errorString().startsWith(QStringLiteral("min_force_margin:")));
}

TEST(ParetoFront, IsMonotoneFeasibleAndEndsAtTheSingleObjectiveOptima)
{
    const Design d;
    ParetoSpec spec;
    spec.base = leverSpec();
    spec.points = 7;
    int calls = 0;
    auto f = paretoFront(d, spec, [&](const ParetoProgress &p) {
        ++calls;
        EXPECT_LE(p.run, spec.points);
        return true;
    });
    ASSERT_TRUE(f.ok()) << f.errorString().toStdString();
    ASSERT_TRUE(f->haveMinTime && f->haveMaxMargin) << f->message.toStdString();
    ASSERT_GE(f->points.size(), 3u) << f->message.toStdString();
    EXPECT_GT(calls, spec.points);
    EXPECT_FALSE(f->cancelled);

    // Monotone: a slower design on the front always has the larger margin.
    for (size_t i = 1; i < f->points.size(); ++i) {
        EXPECT_GT(f->points[i].strokeTime, f->points[i - 1].strokeTime) << i;
        EXPECT_GT(f->points[i].forceMargin, f->points[i - 1].forceMargin) << i;
    }
    // A trade-off, not a single point: the ends differ clearly.
    EXPECT_GT(f->points.back().forceMargin - f->points.front().forceMargin, 0.05);

    // Every point is a feasible, closing design, its numbers its own optimal stroke's.
    for (const ParetoPoint &p : f->points) {
        EXPECT_TRUE(p.load.closes);
        EXPECT_GE(p.stroke.cosPhiMin, spec.base.minCosPhi - 1e-6);
        EXPECT_LE(p.stroke.deltaThetaA, spec.base.maxStroke + 1e-9);
        EXPECT_GE(p.stroke.minClearance, spec.base.minClearance - 1e-9);
        for (int v = 0; v < kDesignVariableCount; ++v) {
            const VariableSpec &b = spec.base.variables[size_t(v)];
            const double x = variableValue(p.design.geometry, DesignVariable(v));
            if (b.vary) {
                EXPECT_GE(x, b.lower - 1e-12);
                EXPECT_LE(x, b.upper + 1e-12);
            } else {
                EXPECT_DOUBLE_EQ(x, variableValue(d.geometry, DesignVariable(v)));
            }
        }
        auto own = sweep(p.design);
        ASSERT_TRUE(own.ok() && own->feasible());
        const LoadPrediction load = predictLoad(p.design, own->best);
        EXPECT_NEAR(load.strokeTime, p.strokeTime, 1e-9);
        EXPECT_NEAR(load.forceMarginMin, p.forceMargin, 1e-9);
    }

    // The ends are the single-objective optima, run on their own (within COBYLA's tolerance).
    DesignOptimizationSpec timeSpec = spec.base;
    timeSpec.objective = DesignObjective::Time;
    auto fastest = optimizeDesign(d, timeSpec);
    DesignOptimizationSpec forceSpec = spec.base;
    forceSpec.objective = DesignObjective::Force;
    auto strongest = optimizeDesign(d, forceSpec);
    ASSERT_TRUE(fastest.ok() && strongest.ok());
    ASSERT_TRUE(fastest->feasible && strongest->feasible);
    EXPECT_NEAR(f->points.front().strokeTime, fastest->objectiveValue, 1e-3 * fastest->objectiveValue);
    EXPECT_NEAR(f->points.back().forceMargin, strongest->objectiveValue, 1e-3 * strongest->objectiveValue);
    // Nothing on the front beats either optimum at its own objective.
    for (const ParetoPoint &p : f->points) {
        EXPECT_GE(p.strokeTime, fastest->objectiveValue * (1 - 1e-3));
        EXPECT_LE(p.forceMargin, strongest->objectiveValue * (1 + 1e-3));
    }
}

TEST(ParetoFront, DominatedPointsAreDropped)
{
    const auto point = [](double t, double m) {
        ParetoPoint p;
        p.strokeTime = t;
        p.forceMargin = m;
        return p;
    };
    std::vector<ParetoPoint> points{point(0.3, 2.0), point(0.1, 1.0), point(0.2, 0.9), point(0.2, 1.5),
                                    point(0.4, 2.0), point(0.1, 0.5)};
    EXPECT_EQ(keepNonDominated(points), 3);
    ASSERT_EQ(points.size(), 3u);
    EXPECT_DOUBLE_EQ(points[0].strokeTime, 0.1);
    EXPECT_DOUBLE_EQ(points[0].forceMargin, 1.0);
    EXPECT_DOUBLE_EQ(points[1].strokeTime, 0.2);
    EXPECT_DOUBLE_EQ(points[1].forceMargin, 1.5);
    EXPECT_DOUBLE_EQ(points[2].strokeTime, 0.3);
    EXPECT_DOUBLE_EQ(points[2].forceMargin, 2.0);
}

TEST(ParetoFront, BadSpecsAreErrorsNamingTheField)
{
    const Design d;
    ParetoSpec nothing; // no variable varied
    EXPECT_TRUE(paretoFront(d, nothing).errorString().contains(QStringLiteral("variables")));
    ParetoSpec empty;
    empty.base = leverSpec();
    empty.base.variables[size_t(DesignVariable::H)].upper = empty.base.variables[size_t(DesignVariable::H)].lower;
    EXPECT_TRUE(paretoFront(d, empty).errorString().startsWith(QStringLiteral("H bounds")));
    ParetoSpec unknown;
    unknown.base = leverSpec();
    unknown.base.algorithm = QStringLiteral("gradient-descent");
    EXPECT_TRUE(paretoFront(d, unknown).errorString().startsWith(QStringLiteral("algorithm")));
    ParetoSpec onePoint;
    onePoint.base = leverSpec();
    onePoint.points = 1;
    EXPECT_TRUE(paretoFront(d, onePoint).errorString().startsWith(QStringLiteral("points:")));
}

TEST(ParetoFront, CancelStopsItWithWhatWasFound)
{
    const Design d;
    ParetoSpec spec;
    spec.base = leverSpec();
    spec.points = 50;
    std::atomic_int seen{0};
    auto f = paretoFront(d, spec, [&](const ParetoProgress &) { return ++seen < 30; });
    ASSERT_TRUE(f.ok());
    EXPECT_TRUE(f->cancelled);
    EXPECT_LE(f->runs, 2);
    EXPECT_LT(f->evaluations, 40);
}

TEST(DesignObjectives, RobustTimeOptimisesTheWorstPrintAndIsNeverFasterThanTheNominal)
{
    DesignOptimizationSpec spec = leverSpec();
    spec.objective = DesignObjective::RobustTime;
    spec.maxEvaluations = 60;
    const Design start;
    auto r = optimizeDesign(start, spec);
    ASSERT_TRUE(r) << r.errorString().toStdString();
    ASSERT_TRUE(r->feasible) << r->message.toStdString();
    EXPECT_TRUE(r->load.closes);
    // The value is the band's worst print at the optimised design's own commanded start angle,
    // so it is what robustObjective() gives there, and no print is faster than its worst one.
    RobustSpec robust;
    robust.metric = RobustMetric::StrokeTime;
    robust.tolerance.thetaA0 = r->stroke.thetaA0;
    EXPECT_DOUBLE_EQ(r->objectiveValue, robustObjective(r->optimized, robust));
    EXPECT_GE(r->objectiveValue, r->load.strokeTime);
    EXPECT_LT(r->objectiveValue, 1.0); // a real stroke time, not the 100 s of a print that fails
    EXPECT_LE(r->objectiveValue, r->initialObjectiveValue);
}
