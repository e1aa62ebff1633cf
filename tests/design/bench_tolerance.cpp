// SPDX-License-Identifier: GPL-3.0-or-later
// bench_tolerance: the tolerance band and the design-space map. Not a test;
// run by hand, e.g.
//   build/dev/tests/design/bench_tolerance --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Targets on the 2-core machine: a 10 000-sample band ≤ 50 ms, a 100×100 stroke-time map ≤ 1 s
// (both on 2 threads). Wall time (UseRealTime): the work runs on threads the bench does not time.
#include "dextra/design/designmap.h"
#include "dextra/design/stroke.h"
#include "dextra/design/tolerance.h"

#include <benchmark/benchmark.h>

using namespace dextra;

namespace {

// The exact stroke at a fixed start angle: what one band sample costs without the load.
void BM_ExactStrokeAtFixedStart(benchmark::State &state)
{
    const Design d;
    for (auto _ : state)
        benchmark::DoNotOptimize(evaluateStroke(d, 1.7));
}
BENCHMARK(BM_ExactStrokeAtFixedStart);

void BM_ToleranceBand(benchmark::State &state)
{
    const Design d;
    ToleranceSpec spec;
    spec.samples = int(state.range(0));
    spec.threads = int(state.range(1));
    for (auto _ : state)
        benchmark::DoNotOptimize(computeToleranceBand(d, spec));
    state.SetItemsProcessed(state.iterations() * spec.samples);
}
BENCHMARK(BM_ToleranceBand)
    ->Args({10000, 1})
    ->Args({10000, 2})
    ->ArgNames({"samples", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_DesignMap(benchmark::State &state)
{
    const Design d;
    DesignMapSpec spec;
    spec.x = {DesignVariable::RA, 0.05, 0.15, int(state.range(0))};
    spec.y = {DesignVariable::H, 0.08, 0.16, int(state.range(0))};
    spec.result = MapResult::StrokeTime;
    DesignMapOptions options;
    options.threads = int(state.range(1));
    for (auto _ : state)
        benchmark::DoNotOptimize(computeDesignMap(d, spec, options));
    state.SetItemsProcessed(state.iterations() * spec.x.size * spec.y.size);
}
BENCHMARK(BM_DesignMap)
    ->Args({100, 2})
    ->Args({100, 1})
    ->ArgNames({"size", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
