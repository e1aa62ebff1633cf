// SPDX-License-Identifier: GPL-3.0-or-later
// bench_design: speed of the design core. Not a test; run by hand, e.g.
//   build/dev/tests/design/bench_design --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include "dextra/design/analyticoptimum.h"
#include "dextra/design/designoptimizer.h"
#include "dextra/design/loadprediction.h"
#include "dextra/design/pareto.h"
#include "dextra/design/papersolver.h"
#include "dextra/design/stroke.h"
#include "dextra/design/sweep.h"

#include <benchmark/benchmark.h>

#include <numbers>

using namespace dextra;

namespace {

void BM_Pose(benchmark::State &state)
{
    const Geometry g;
    double theta = std::numbers::pi / 2;
    for (auto _ : state) {
        benchmark::DoNotOptimize(evaluatePose(g, theta));
        theta += 1e-9;
    }
}
BENCHMARK(BM_Pose);

void BM_ExactStroke(benchmark::State &state)
{
    const Design d;
    for (auto _ : state)
        benchmark::DoNotOptimize(evaluateStroke(d, 1.7));
}
BENCHMARK(BM_ExactStroke);

// The closed form costs one confirming exact stroke: next to BM_ExactStroke and the sweeps below.
void BM_AnalyticOptimum(benchmark::State &state)
{
    const Design d;
    for (auto _ : state)
        benchmark::DoNotOptimize(analyticOptimum(d));
}
BENCHMARK(BM_AnalyticOptimum);

// The default sweep (100 candidates, refined from the closed form) against the refinement from
// the grid pick alone.
void BM_Sweep100(benchmark::State &state)
{
    const Design d;
    const SweepOptions options{.curveSamples = 0, .refine = true, .analyticStart = state.range(0) != 0};
    int evaluations = 0;
    for (auto _ : state) {
        auto r = sweep(d, options);
        evaluations = r.ok() ? r->refineEvaluations : 0;
        benchmark::DoNotOptimize(r);
    }
    state.counters["refine_evaluations"] = evaluations;
}
BENCHMARK(BM_Sweep100)->Arg(0)->Arg(1)->ArgName("analytic_start")->Unit(benchmark::kMicrosecond);
// Issue #13: the load-aware prediction per candidate costs at most 3× the exact stroke (above).
void BM_PredictLoad(benchmark::State &state)
{
    const Design d;
    const Stroke s = evaluateStroke(d, 1.7);
    for (auto _ : state)
        benchmark::DoNotOptimize(predictLoad(d, s));
}
BENCHMARK(BM_PredictLoad);

// What an optimiser pays per candidate for the load-aware stroke time: the stroke and its prediction.
void BM_ExactStrokeWithLoad(benchmark::State &state)
{
    const Design d;
    for (auto _ : state)
        benchmark::DoNotOptimize(predictLoad(d, evaluateStroke(d, 1.7)));
}
BENCHMARK(BM_ExactStrokeWithLoad);

// The yardstick: 1000 exact candidates on Table III, ≤ 2 ms on one core.
void BM_ExactSweep1000(benchmark::State &state)
{
    Design d;
    d.candidates = 1000;
    const SweepOptions options{.curveSamples = 0, .refine = state.range(0) != 0};
    for (auto _ : state)
        benchmark::DoNotOptimize(sweep(d, options));
    state.SetItemsProcessed(state.iterations() * d.candidates);
}
BENCHMARK(BM_ExactSweep1000)->Arg(0)->Arg(1)->ArgName("refine")->Unit(benchmark::kMillisecond);

// What the GUI asks for on every drag: 100 candidates with 64-sample curves for the Fig. 5 plot.
void BM_GuiSweep100WithCurves(benchmark::State &state)
{
    Design d;
    d.candidates = 100;
    for (auto _ : state)
        benchmark::DoNotOptimize(sweep(d, SweepOptions{.curveSamples = 64}));
}
BENCHMARK(BM_GuiSweep100WithCurves)->Unit(benchmark::kMicrosecond);

void BM_PaperStroke(benchmark::State &state)
{
    Design d;
    d.step = 1.0 / double(state.range(0));
    for (auto _ : state)
        benchmark::DoNotOptimize(evaluatePaperStroke(d, 1.7));
}
BENCHMARK(BM_PaperStroke)->Arg(200)->Arg(1000)->ArgName("steps_per_rad")->Unit(benchmark::kMicrosecond);

void BM_DesignOptimization4(benchmark::State &state)
{
    const Design d;
    DesignOptimizationSpec spec = DesignOptimizationSpec::around(
        d.geometry, {DesignVariable::RA, DesignVariable::RB, DesignVariable::H, DesignVariable::L});
    spec.maxEvaluations = 400;
    int evaluations = 0;
    for (auto _ : state) {
        auto r = optimizeDesign(d, spec);
        evaluations = r.ok() ? r->evaluations : 0;
        benchmark::DoNotOptimize(r);
    }
    state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_DesignOptimization4)->Unit(benchmark::kMillisecond);

// One Pareto front of stroke time against force margin over R_A and H: the
// points of ε-constraint COBYLA runs, as the Pareto dialog and `dextra-cli pareto` trace it.
void BM_ParetoFront2(benchmark::State &state)
{
    const Design d;
    ParetoSpec spec;
    spec.base = DesignOptimizationSpec::around(d.geometry, {DesignVariable::RA, DesignVariable::H});
    spec.base.variables[size_t(DesignVariable::RA)] = {true, 0.05, 0.15};
    spec.base.maxStroke = 1.2;
    spec.base.maxEvaluations = 150;
    spec.points = int(state.range(0));
    int evaluations = 0, points = 0;
    for (auto _ : state) {
        auto f = paretoFront(d, spec);
        evaluations = f.ok() ? f->evaluations : 0;
        points = f.ok() ? int(f->points.size()) : 0;
        benchmark::DoNotOptimize(f);
    }
    state.counters["evaluations"] = evaluations;
    state.counters["front_points"] = points;
}
BENCHMARK(BM_ParetoFront2)->Arg(9)->ArgName("points")->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
