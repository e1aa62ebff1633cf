// SPDX-License-Identifier: GPL-3.0-or-later
// The design-space map: every cell the optimum of its own design, computed
// coarse-to-fine, the same on any thread count, and unchanged while the design moves on it.
#include "dextra/design/designmap.h"

#include "dextra/design/loadprediction.h"
#include "dextra/design/sweep.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

namespace {

DesignMapSpec smallSpec(MapResult result, int size = 12)
{
    DesignMapSpec spec;
    spec.x = {DesignVariable::RA, 0.06, 0.14, size};
    spec.y = {DesignVariable::H, 0.10, 0.15, size};
    spec.result = result;
    return spec;
}

} // namespace

TEST(DesignMap, EveryCellIsTheOptimumOfItsDesign)
{
    const Design d;
    const DesignMapSpec spec = smallSpec(MapResult::CostJ, 9);
    auto map = computeDesignMap(d, spec);
    ASSERT_TRUE(map.ok()) << map.errorString().toStdString();
    ASSERT_TRUE(map->complete());
    int feasible = 0;
    for (int iy = 0; iy < 9; iy += 2) {
        for (int ix = 0; ix < 9; ix += 2) {
            Design cell = mapCellDesign(d, spec, ix, iy);
            EXPECT_NEAR(cell.geometry.rA, 0.06 + 0.01 * ix, 1e-15);
            EXPECT_NEAR(cell.geometry.h, 0.10 + 0.05 * iy / 8, 1e-15);
            EXPECT_EQ(cell.geometry.rB, d.geometry.rB);
            cell.candidates = spec.candidates;
            auto r = sweep(cell);
            ASSERT_TRUE(r.ok());
            const int i = map->index(ix, iy);
            ASSERT_EQ(map->states[size_t(i)] == CellState::Feasible, r->feasible()) << ix << "," << iy;
            if (r->feasible()) {
                EXPECT_DOUBLE_EQ(map->values[size_t(i)], r->best.costJ);
                ++feasible;
            }
        }
    }
    EXPECT_GT(feasible, 10);
}

TEST(DesignMap, OptimalCostDependsOnTheLeverAloneNotOnH)
{
    // Issue #13: at its optimum J = (1+γ)·2·asin(ΔL/2R_A) − ΔL/R_A wherever the tangent optimum is
    // feasible, whatever H is. The map shows it: columns of equal R_A have equal J, and J falls
    // as R_A grows.
    const Design d;
    const DesignMapSpec spec = smallSpec(MapResult::CostJ, 10);
    auto map = computeDesignMap(d, spec);
    ASSERT_TRUE(map.ok());
    int checked = 0;
    for (int ix = 0; ix < spec.x.size; ++ix) {
        const double rA = spec.x.valueAt(ix);
        const double delta = 2 * std::asin(d.targetPull / (2 * rA));
        const double analytic = (1 + d.gamma) * delta - d.targetPull / rA;
        for (int iy = 0; iy < spec.y.size; ++iy) {
            const int i = map->index(ix, iy);
            if (map->states[size_t(i)] != CellState::Feasible)
                continue;
            // A cell whose optimum lies on a bound (start-angle range, exit point) is worse, never better.
            EXPECT_GE(map->values[size_t(i)], analytic - 1e-9) << ix << "," << iy;
            checked += std::abs(map->values[size_t(i)] - analytic) < 1e-8 ? 1 : 0;
        }
    }
    EXPECT_GT(checked, spec.x.size * spec.y.size / 2) << "most cells sit at the tangent optimum";
}

TEST(DesignMap, CoarseToFineGivesTheSameMapOnAnyThreadCount)
{
    const Design d;
    DesignMapSpec spec = smallSpec(MapResult::StrokeTime, 17);
    std::vector<int> strides;
    DesignMapOptions options;
    options.threads = 2;
    options.level = [&](const DesignMap &m) {
        strides.push_back(m.stride);
        // Each level is complete on its own grid.
        for (int iy = 0; iy < m.spec.y.size; iy += m.stride)
            for (int ix = 0; ix < m.spec.x.size; ix += m.stride)
                EXPECT_NE(m.states[size_t(m.index(ix, iy))], CellState::Pending);
    };
    auto progressive = computeDesignMap(d, spec, options);
    ASSERT_TRUE(progressive.ok());
    EXPECT_EQ(strides, (std::vector<int>{8, 4, 2, 1}));

    DesignMapOptions plain;
    plain.threads = 1;
    plain.coarsestStride = 1;
    auto direct = computeDesignMap(d, spec, plain);
    ASSERT_TRUE(direct.ok());
    EXPECT_EQ(progressive->values, direct->values);
    EXPECT_EQ(progressive->states, direct->states);
    for (CellState s : direct->states)
        EXPECT_NE(s, CellState::Pending);

    // A time cell is the load-aware prediction of that cell's optimal stroke.
    const int i = direct->index(10, 6);
    ASSERT_EQ(direct->states[size_t(i)], CellState::Feasible);
    Design cell = mapCellDesign(d, spec, 10, 6);
    cell.candidates = spec.candidates;
    EXPECT_DOUBLE_EQ(direct->values[size_t(i)], predictLoad(cell, sweep(cell)->best).strokeTime);
}

TEST(DesignMap, PendingCellsShowTheirCoarseCell)
{
    const Design d;
    DesignMapSpec spec = smallSpec(MapResult::DeltaThetaA, 10);
    DesignMap first;
    DesignMapOptions options;
    options.level = [&](const DesignMap &m) {
        if (m.stride == 8)
            first = m;
    };
    ASSERT_TRUE(computeDesignMap(d, spec, options).ok());
    ASSERT_EQ(first.stride, 8);
    EXPECT_EQ(first.displayIndex(3, 5), first.index(0, 0));
    EXPECT_EQ(first.displayIndex(9, 9), first.index(8, 8));
    EXPECT_EQ(first.displayIndex(8, 0), first.index(8, 0));
    EXPECT_EQ(first.states[size_t(first.index(3, 5))], CellState::Pending);
}

TEST(DesignMap, MovingTheDesignAlongItsAxesKeepsTheMap)
{
    const Design d;
    const DesignMapSpec spec = smallSpec(MapResult::CostJ);
    Design moved = d;
    moved.geometry.rA = 0.09;
    moved.geometry.h = 0.13;
    EXPECT_TRUE(sameMapBasis(d, moved, spec));
    moved.geometry.rB = 0.01; // not an axis: every cell changes
    EXPECT_FALSE(sameMapBasis(d, moved, spec));
    moved = d;
    moved.load.friction = 0.3;
    EXPECT_FALSE(sameMapBasis(d, moved, spec));
}

TEST(DesignMap, FeasibilityMapTellsStrokesTheServoCannotFinish)
{
    Design d;
    d.load.fingers.front().preload = 500; // N: far more than 40 kg·cm can hold at any lever of the map
    auto map = computeDesignMap(d, smallSpec(MapResult::Feasibility, 6));
    ASSERT_TRUE(map.ok());
    for (size_t i = 0; i < map->values.size(); ++i) {
        EXPECT_EQ(map->states[i], CellState::Feasible);
        EXPECT_TRUE(map->values[i] == 0 || map->values[i] == 0.5) << map->values[i];
    }
    auto time = computeDesignMap(d, smallSpec(MapResult::StrokeTime, 6));
    ASSERT_TRUE(time.ok());
    for (CellState s : time->states)
        EXPECT_EQ(s, CellState::Infeasible); // no time for a finger that never closes
}

TEST(DesignMap, CancelStopsIt)
{
    const Design d;
    std::atomic_bool stop{true};
    DesignMapOptions options;
    options.cancel = &stop;
    auto map = computeDesignMap(d, smallSpec(MapResult::CostJ, 40), options);
    ASSERT_TRUE(map.ok());
    EXPECT_TRUE(map->cancelled);
    EXPECT_FALSE(map->complete());

    int calls = 0;
    options.cancel = nullptr;
    options.progress = [&](int done, int total) {
        EXPECT_LE(done, total);
        EXPECT_EQ(total, 1600);
        return ++calls < 4;
    };
    map = computeDesignMap(d, smallSpec(MapResult::CostJ, 40), options);
    ASSERT_TRUE(map.ok());
    EXPECT_TRUE(map->cancelled);
}

TEST(DesignMap, BadSpecsNameTheField)
{
    const Design d;
    const auto errorOf = [&](DesignMapSpec spec) {
        auto r = computeDesignMap(d, spec);
        return r.ok() ? std::string() : r.errorString().toStdString();
    };
    DesignMapSpec spec = smallSpec(MapResult::CostJ);
    spec.y.variable = DesignVariable::RA;
    EXPECT_NE(errorOf(spec).find("y: must be another variable than x, both are R_A"), std::string::npos) << errorOf(spec);
    spec = smallSpec(MapResult::CostJ);
    spec.x.upper = spec.x.lower;
    EXPECT_NE(errorOf(spec).find("x range"), std::string::npos);
    spec = smallSpec(MapResult::CostJ);
    spec.x.lower = 0;
    EXPECT_NE(errorOf(spec).find("R_A must stay > 0 m"), std::string::npos) << errorOf(spec);
    spec = smallSpec(MapResult::CostJ);
    spec.y.size = 1;
    EXPECT_NE(errorOf(spec).find("y size: must be in [2, 1000] cells, got 1"), std::string::npos) << errorOf(spec);
    spec = smallSpec(MapResult::CostJ);
    spec.candidates = 1;
    EXPECT_NE(errorOf(spec).find("candidates"), std::string::npos);
    EXPECT_EQ(mapResultFromName(QStringLiteral("time")), MapResult::StrokeTime);
    EXPECT_FALSE(mapResultFromName(QStringLiteral("speed")));
}

TEST(DesignMap, CsvHasOneRowPerCell)
{
    const Design d;
    auto map = computeDesignMap(d, smallSpec(MapResult::CostJ, 4));
    ASSERT_TRUE(map.ok());
    const QList<QByteArray> lines = designMapCsv(*map).trimmed().split('\n');
    ASSERT_EQ(lines.size(), 17);
    EXPECT_EQ(lines.front(), "x_R_A_m,y_H_m,J,valid");
    EXPECT_TRUE(lines.at(1).startsWith("0.06,0.1,")) << lines.at(1).toStdString();
}
