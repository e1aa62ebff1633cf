// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/design.h"
#include "dextra/common/result.h"

#include <QString>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace dextra {

/// How each printed dimension is drawn within ±tolerance.
enum class ToleranceDistribution {
    Uniform, ///< every value in [−t, t] equally likely (the printer's spec, nothing more known)
    Normal,  ///< σ = t/3, redrawn outside ±t: most parts near nominal, none beyond the spec
};

QString distributionName(ToleranceDistribution d); ///< "uniform" / "normal"
std::optional<ToleranceDistribution> distributionFromName(const QString &name);

/**
 * A Monte-Carlo tolerance band: what the printer may do to one design. Each sample draws,
 * independently within ±tolerance:
 *  - the anchor hole on the lever: radially (R_A) and along the arm's arc (its angle about the
 *    motor axis, an offset of θ_A of δ/R_A);
 *  - the pulley guide's axle hole on the plate: O_B = (L, H) *is* that hole's position;
 *  - the groove radius R_B.
 * The hand is then driven as built: the commanded start angle is the nominal design's (its
 * optimal θ_A0, or `thetaA0` when given), so a sample's lever starts at θ_A0 plus its anchor
 * offset, and its stroke Δθ_A is what that hand needs to pull ΔL.
 */
struct ToleranceSpec
{
    double tolerance = 0.0002; ///< m, ± band of every printed dimension (default ±0.2 mm)
    ToleranceDistribution distribution = ToleranceDistribution::Uniform;
    int samples = 10000;
    std::uint64_t seed = 1;    ///< samples 64k…64k+63 draw from an mt19937_64 seeded from (seed, k): thread-count free
    int threads = 0;           ///< worker threads, the calling one included (0: every core, machineThreads())
    int bandPoints = 16;       ///< cos φ band resolution along the nominal stroke (0: no band)
    bool load = true;          ///< also predict stroke time and force margin per sample (predictLoad)
    std::optional<double> thetaA0; ///< commanded start angle; nullopt: the nominal optimum (sweep)
};

/// Limits enforced by computeToleranceBand(); the GUI's spin boxes use them too.
struct ToleranceLimits
{
    static constexpr double maxTolerance = 0.005; ///< m: beyond ±5 mm it is not a print any more
    static constexpr int maxSamples = 10000000;
    static constexpr int maxThreads = 256;
    static constexpr int maxBandPoints = 1000;
};

/// One printed hand of the band.
struct ToleranceSample
{
    double dRA = 0, dRB = 0, dH = 0, dL = 0; ///< m, drawn offsets
    double dTip = 0;          ///< m, the anchor hole's offset along the arm's arc
    double deltaThetaA = 0;   ///< rad, the stroke this hand needs (0 when infeasible)
    double cosPhi0 = 0;
    double costJ = 0;
    double strokeTime = 0;    ///< s, load-aware (0 unless spec.load and feasible)
    double forceMargin = 0;   ///< min available/required tension (0 unless spec.load and feasible)
    bool feasible = false;    ///< the stroke from the commanded angle is feasible
    bool closes = false;      ///< feasible and the servo pulls all of ΔL against the load
};

/// The spread of one number over the feasible samples (all 0 when none is feasible).
struct Spread
{
    int count = 0;
    double mean = 0, std = 0, min = 0, max = 0;
    double q05 = 0, q95 = 0;
};

/// The cos φ band: at each Δθ_A of the nominal stroke, quantiles over the feasible samples.
struct CosPhiBand
{
    std::vector<double> deltaThetaA; ///< rad, bandPoints values in [0, nominal Δθ_A]
    std::vector<double> nominal;     ///< the nominal design's cos φ there
    std::vector<double> q05, median, q95, min, max;
};

struct ToleranceBand
{
    ToleranceSpec spec;
    Stroke nominal;              ///< the nominal design's stroke from the commanded θ_A0
    double nominalStrokeTime = 0; ///< s (spec.load)
    double nominalForceMargin = 0;
    std::vector<ToleranceSample> samples;
    Spread deltaThetaA, cosPhi0, costJ, strokeTime, forceMargin;
    double feasibleProbability = 0; ///< share of samples whose stroke is feasible
    double closesProbability = 0;   ///< share that is feasible and closes (spec.load)
    CosPhiBand band;
    int completed = 0;              ///< samples computed (< spec.samples when cancelled)
    bool cancelled = false;
};

/// The spec's own checks (see computeToleranceBand()): an Error naming the field, value and limit.
Status validateToleranceSpec(const ToleranceSpec &spec);

/// Progress of a band: samples done of the total. Called on the calling thread only; return
/// false to cancel.
using ToleranceProgress = std::function<bool(int done, int total)>;

/**
 * Validates the spec (a tolerance ≤ 0 or non-finite or above the limit, samples < 1 or above
 * the limit, bad thread or band counts: an Error naming the field, the value and the limit) and
 * the design, finds the commanded start angle (the nominal optimum unless given; no feasible
 * stroke is an Error), then draws the samples on `threads` threads (the calling one included;
 * the result does not depend on the thread count). `cancel` is polled between chunks of
 * samples; a cancelled band holds the samples done so far and `cancelled`.
 * About 3 µs per sample without the load, on one core.
 */
Result<ToleranceBand> computeToleranceBand(const Design &d, const ToleranceSpec &spec,
                                           const std::atomic_bool *cancel = nullptr,
                                           const ToleranceProgress &progress = {});

/// Which number a robust objective looks at over the band.
enum class RobustMetric { CostJ, StrokeTime };

/**
 * Robust objective: the `quantile` (1 = the worst case) of J or of the load-aware stroke time
 * over the band, counting every infeasible sample (and, for the time, every sample that does
 * not close) as `infeasiblePenalty`. Lower is better, as for J.
 */
struct RobustSpec
{
    RobustMetric metric = RobustMetric::CostJ;
    double quantile = 1.0;
    double infeasiblePenalty = 100; ///< J (rad) or s: far above any real design's value
    ToleranceSpec tolerance = {.samples = 256, .threads = 1, .bandPoints = 0, .thetaA0 = std::nullopt};
};

/// The robust statistic of an already computed band (what robustObjective() returns).
double robustValue(const ToleranceBand &band, const RobustSpec &spec);

/**
 * For design optimisation (e.g. a robust Pareto objective): the band of `d` with spec's
 * tolerance, reduced by robustValue(). An invalid design or spec, or a design without a
 * feasible nominal stroke, returns spec.infeasiblePenalty. Always finite.
 */
double robustObjective(const Design &d, const RobustSpec &spec = {});

/// Linear-interpolated quantile (q in [0, 1]) of `values`, which it reorders. Empty: 0.
double quantile(std::vector<double> &values, double q);

} // namespace dextra
