// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/design/tolerance.h"

#include "dextra/design/loadprediction.h"
#include "dextra/design/stroke.h"
#include "dextra/design/sweep.h"

#include "dextra/common/parallel.h"

#include <QCoreApplication>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>

namespace dextra {

QString distributionName(ToleranceDistribution d)
{
    return d == ToleranceDistribution::Normal ? QStringLiteral("normal") : QStringLiteral("uniform");
}

std::optional<ToleranceDistribution> distributionFromName(const QString &name)
{
    if (name == QLatin1String("uniform"))
        return ToleranceDistribution::Uniform;
    if (name == QLatin1String("normal"))
        return ToleranceDistribution::Normal;
    return std::nullopt;
}

double quantile(std::vector<double> &values, double q)
{
    if (values.empty())
        return 0;
    const double position = std::clamp(q, 0.0, 1.0) * double(values.size() - 1);
    const auto lower = static_cast<size_t>(std::floor(position));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(lower), values.end());
    const double a = values[lower];
    if (lower + 1 >= values.size())
        return a;
    // The next order statistic is the smallest of the part above `lower`.
    const double b = *std::min_element(values.begin() + std::ptrdiff_t(lower) + 1, values.end());
    return a + (position - double(lower)) * (b - a);
}

namespace {

QString num(double v)
{
    return QString::number(v, 'g', 6);
}

// SplitMix64 (Steele et al. 2014): decorrelates neighbouring seeds, so sample i's generator
// (seeded from seed and i) shares nothing visible with sample i + 1's.
std::uint64_t splitmix64(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

double draw(std::mt19937_64 &rng, const ToleranceSpec &spec)
{
    const double t = spec.tolerance;
    if (spec.distribution == ToleranceDistribution::Uniform)
        return std::uniform_real_distribution<double>(-t, t)(rng);
    std::normal_distribution<double> normal(0.0, t / 3);
    for (;;) { // truncated at ±t: 0.3 % of the draws are redrawn
        const double v = normal(rng);
        if (std::abs(v) <= t)
            return v;
    }
}

/// Everything a sample needs, read-only, and where it writes its own outputs.
struct Job
{
    const Design *design = nullptr;
    const ToleranceSpec *spec = nullptr;
    double thetaA0 = 0;
    double nominalStroke = 0;
    std::vector<ToleranceSample> *samples = nullptr;
    std::vector<double> *bandValues = nullptr; ///< bandPoints per sample, read only where feasible
};

// Samples per block. Each block has its own generator, seeded from (seed, block index): seeding
// and the first twist of an mt19937_64 cost about 2 µs, as much as a sample's stroke, so one
// generator per sample would double the band's time. Blocks are fixed, whatever the threads.
constexpr int kBlock = 64;

void computeSample(Job &job, int index, std::mt19937_64 &rng)
{
    const ToleranceSpec &spec = *job.spec;
    ToleranceSample &out = (*job.samples)[size_t(index)];
    out.dRA = draw(rng, spec);
    out.dRB = draw(rng, spec);
    out.dH = draw(rng, spec);
    out.dL = draw(rng, spec);
    out.dTip = draw(rng, spec);

    Design d = *job.design;
    Geometry &g = d.geometry;
    g.rA += out.dRA;
    g.rB += out.dRB;
    g.h += out.dH;
    g.l += out.dL;
    if (!(g.rA > 0) || !(g.rB > 0))
        return; // a tolerance larger than the part: not a hand
    const double start = job.thetaA0 + out.dTip / g.rA;
    const Stroke s = evaluateStroke(d, start);
    out.feasible = s.feasible;
    if (!s.feasible)
        return;
    out.deltaThetaA = s.deltaThetaA;
    out.cosPhi0 = s.cosPhi0;
    out.costJ = s.costJ;
    if (spec.load) {
        const LoadPrediction load = predictLoad(d, s);
        out.strokeTime = load.strokeTime;
        out.forceMargin = load.forceMarginMin;
        out.closes = load.closes;
    }
    if (spec.bandPoints > 1) {
        double *row = job.bandValues->data() + size_t(index) * size_t(spec.bandPoints);
        for (int j = 0; j < spec.bandPoints; ++j) {
            const Pose p = evaluatePose(g, start + job.nominalStroke * j / (spec.bandPoints - 1));
            row[j] = p.valid ? p.cosPhi : 0;
        }
    }
}

Spread spreadOf(std::vector<double> values)
{
    Spread s;
    s.count = int(values.size());
    if (values.empty())
        return s;
    double sum = 0;
    for (double v : values)
        sum += v;
    s.mean = sum / double(values.size());
    double squares = 0;
    for (double v : values)
        squares += (v - s.mean) * (v - s.mean);
    s.std = values.size() > 1 ? std::sqrt(squares / double(values.size() - 1)) : 0;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    s.min = *lo;
    s.max = *hi;
    s.q05 = quantile(values, 0.05);
    s.q95 = quantile(values, 0.95);
    return s;
}

} // namespace

Status validateToleranceSpec(const ToleranceSpec &spec)
{
    if (!std::isfinite(spec.tolerance) || !(spec.tolerance > 0) || spec.tolerance > ToleranceLimits::maxTolerance)
        return Error{QCoreApplication::translate("dextra", "tolerance: must be in (0, %1] mm, got %2 mm")
                         .arg(num(ToleranceLimits::maxTolerance * 1000), num(spec.tolerance * 1000))};
    if (spec.samples < 1 || spec.samples > ToleranceLimits::maxSamples)
        return Error{QCoreApplication::translate("dextra", "samples: must be in [1, %1], got %2").arg(ToleranceLimits::maxSamples).arg(spec.samples)};
    if (spec.threads < 0 || spec.threads > ToleranceLimits::maxThreads)
        return Error{QCoreApplication::translate("dextra", "threads: must be in [0, %1] (0: all cores), got %2")
                         .arg(ToleranceLimits::maxThreads).arg(spec.threads)};
    if (spec.bandPoints < 0 || spec.bandPoints == 1 || spec.bandPoints > ToleranceLimits::maxBandPoints)
        return Error{QCoreApplication::translate("dextra", "band_points: must be 0 or in [2, %1], got %2")
                         .arg(ToleranceLimits::maxBandPoints).arg(spec.bandPoints)};
    if (spec.thetaA0 && !std::isfinite(*spec.thetaA0))
        return Error{QCoreApplication::translate("dextra", "theta_a0: must be a finite angle, got %1").arg(num(*spec.thetaA0))};
    return Ok{};
}

Result<ToleranceBand> computeToleranceBand(const Design &d, const ToleranceSpec &spec, const std::atomic_bool *cancel,
                                           const ToleranceProgress &progress)
{
    if (Status ok = validateToleranceSpec(spec); !ok)
        return ok.error();
    if (Status ok = validateDesign(d); !ok)
        return ok.error();

    ToleranceBand band;
    band.spec = spec;
    if (spec.thetaA0) {
        band.nominal = evaluateStroke(d, *spec.thetaA0);
    } else {
        Result<SweepResult> optimum = sweep(d, SweepOptions{.cancel = cancel});
        if (!optimum)
            return optimum.error();
        if (optimum->cancelled) {
            band.cancelled = true;
            return band;
        }
        if (!optimum->feasible())
            return Error{QCoreApplication::translate("dextra", "design: no feasible stroke to hold the tolerances "
                                                               "against (%1)").arg(optimum->reason)};
        band.nominal = optimum->best;
    }
    if (!band.nominal.feasible)
        return Error{QCoreApplication::translate("dextra", "theta_a0: the nominal stroke from %1 rad is infeasible (%2)")
                         .arg(num(band.nominal.thetaA0), band.nominal.reason)};
    if (spec.load) {
        const LoadPrediction load = predictLoad(d, band.nominal);
        band.nominalStrokeTime = load.strokeTime;
        band.nominalForceMargin = load.forceMarginMin;
    }

    const int bandPoints = spec.bandPoints > 1 ? spec.bandPoints : 0;
    band.samples.resize(size_t(spec.samples));
    std::vector<double> bandValues(size_t(spec.samples) * size_t(bandPoints));
    Job job;
    job.design = &d;
    job.spec = &spec;
    job.thetaA0 = band.nominal.thetaA0;
    job.nominalStroke = band.nominal.deltaThetaA;
    job.samples = &band.samples;
    job.bandValues = &bandValues;
    const int blocks = (spec.samples + kBlock - 1) / kBlock;
    const auto blockProgress = [&](int doneBlocks, int) {
        return !progress || progress(std::min(spec.samples, doneBlocks * kBlock), spec.samples);
    };
    const ParallelRun run = parallelFor(
        blocks, spec.threads, 1, cancel, blockProgress, [&job, &spec](int block) {
            std::mt19937_64 rng(splitmix64(spec.seed ^ splitmix64(std::uint64_t(block))));
            const int last = std::min(spec.samples, (block + 1) * kBlock);
            for (int i = block * kBlock; i < last; ++i)
                computeSample(job, i, rng);
        });
    band.cancelled = run.stopped;
    band.completed = std::min(spec.samples, run.completed * kBlock);
    band.samples.resize(size_t(band.completed));

    std::vector<double> deltas, cosines, costs, times, margins;
    int feasible = 0, closes = 0;
    for (const ToleranceSample &s : band.samples) {
        if (!s.feasible)
            continue;
        ++feasible;
        deltas.push_back(s.deltaThetaA);
        cosines.push_back(s.cosPhi0);
        costs.push_back(s.costJ);
        if (spec.load) {
            times.push_back(s.strokeTime);
            margins.push_back(s.forceMargin);
            closes += s.closes ? 1 : 0;
        }
    }
    const double n = std::max(1, band.completed);
    band.feasibleProbability = band.completed > 0 ? feasible / n : 0;
    band.closesProbability = band.completed > 0 ? closes / n : 0;
    band.deltaThetaA = spreadOf(std::move(deltas));
    band.cosPhi0 = spreadOf(std::move(cosines));
    band.costJ = spreadOf(std::move(costs));
    band.strokeTime = spreadOf(std::move(times));
    band.forceMargin = spreadOf(std::move(margins));

    if (bandPoints > 0) {
        CosPhiBand &b = band.band;
        std::vector<double> column;
        column.reserve(size_t(feasible));
        for (int j = 0; j < bandPoints; ++j) {
            const double x = band.nominal.deltaThetaA * j / (bandPoints - 1);
            b.deltaThetaA.push_back(x);
            const Pose p = evaluatePose(d.geometry, band.nominal.thetaA0 + x);
            b.nominal.push_back(p.valid ? p.cosPhi : 0);
            column.clear();
            for (int i = 0; i < band.completed; ++i)
                if (band.samples[size_t(i)].feasible)
                    column.push_back(bandValues[size_t(i) * size_t(bandPoints) + size_t(j)]);
            if (column.empty()) {
                for (auto *v : {&b.q05, &b.median, &b.q95, &b.min, &b.max})
                    v->push_back(0);
                continue;
            }
            const auto [lo, hi] = std::minmax_element(column.begin(), column.end());
            b.min.push_back(*lo);
            b.max.push_back(*hi);
            b.q05.push_back(quantile(column, 0.05));
            b.median.push_back(quantile(column, 0.5));
            b.q95.push_back(quantile(column, 0.95));
        }
    }
    return band;
}

double robustValue(const ToleranceBand &band, const RobustSpec &spec)
{
    std::vector<double> values;
    values.reserve(band.samples.size());
    for (const ToleranceSample &s : band.samples) {
        if (spec.metric == RobustMetric::CostJ)
            values.push_back(s.feasible ? s.costJ : spec.infeasiblePenalty);
        else
            values.push_back(s.feasible && s.closes ? s.strokeTime : spec.infeasiblePenalty);
    }
    if (values.empty())
        return spec.infeasiblePenalty;
    return quantile(values, spec.quantile);
}

double robustObjective(const Design &d, const RobustSpec &spec)
{
    ToleranceSpec tolerance = spec.tolerance;
    tolerance.load = tolerance.load || spec.metric == RobustMetric::StrokeTime;
    Result<ToleranceBand> band = computeToleranceBand(d, tolerance);
    if (!band || band->cancelled)
        return spec.infeasiblePenalty;
    const double v = robustValue(*band, spec);
    return std::isfinite(v) ? v : spec.infeasiblePenalty;
}

} // namespace dextra
