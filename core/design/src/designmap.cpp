// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/design/designmap.h"

#include "dextra/design/loadprediction.h"
#include "dextra/design/sweep.h"

#include "dextra/common/parallel.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace dextra {

namespace {

struct ResultName
{
    MapResult result;
    const char *name;
};

constexpr ResultName kResultNames[] = {
    {MapResult::CostJ, "J"},
    {MapResult::DeltaThetaA, "delta_theta_a"},
    {MapResult::StrokeTime, "time"},
    {MapResult::ForceMargin, "force"},
    {MapResult::Feasibility, "feasible"},
};

QString num(double v)
{
    return QString::number(v, 'g', 6);
}

Status validateAxis(const MapAxis &a, const char *which)
{
    const QString axis = QLatin1String(which);
    if (!std::isfinite(a.lower) || !std::isfinite(a.upper) || !(a.upper > a.lower))
        return Error{QCoreApplication::translate("dextra", "%1 range: need finite lower < upper, got %2:%3 m")
                         .arg(axis, num(a.lower), num(a.upper))};
    if ((a.variable == DesignVariable::RA || a.variable == DesignVariable::RB) && !(a.lower > 0))
        return Error{QCoreApplication::translate("dextra", "%1 range: %2 must stay > 0 m, got lower %3 m")
                         .arg(axis, variableName(a.variable), num(a.lower))};
    if (std::abs(a.lower) > DesignLimits::maxLength || std::abs(a.upper) > DesignLimits::maxLength)
        return Error{QCoreApplication::translate("dextra", "%1 range: must stay within ±%2 m, got %3:%4 m")
                         .arg(axis, num(DesignLimits::maxLength), num(a.lower), num(a.upper))};
    if (a.size < 2 || a.size > DesignMapLimits::maxSize)
        return Error{QCoreApplication::translate("dextra", "%1 size: must be in [2, %2] cells, got %3")
                         .arg(axis).arg(DesignMapLimits::maxSize).arg(a.size)};
    return Ok{};
}

constexpr int kChunk = 16; // cells per grab: about 1 ms of work

} // namespace

QString mapResultName(MapResult r)
{
    for (const ResultName &n : kResultNames)
        if (n.result == r)
            return QLatin1String(n.name);
    return {};
}

std::optional<MapResult> mapResultFromName(const QString &name)
{
    for (const ResultName &n : kResultNames)
        if (name == QLatin1String(n.name))
            return n.result;
    return std::nullopt;
}

QStringList mapResultNames()
{
    QStringList names;
    for (const ResultName &n : kResultNames)
        names << QLatin1String(n.name);
    return names;
}

int MapAxis::indexOf(double value) const
{
    if (size <= 1 || !(upper > lower) || !std::isfinite(value))
        return 0;
    const double i = std::round((value - lower) / (upper - lower) * (size - 1));
    return int(std::clamp(i, 0.0, double(size - 1)));
}

int DesignMap::displayIndex(int ix, int iy) const
{
    const int i = index(ix, iy);
    if (states[size_t(i)] != CellState::Pending || stride <= 1)
        return i;
    return index(ix - ix % stride, iy - iy % stride);
}

std::pair<double, double> DesignMap::range() const
{
    bool any = false;
    double lo = 0, hi = 0;
    for (size_t i = 0; i < values.size(); ++i) {
        if (states[i] != CellState::Feasible)
            continue;
        lo = any ? std::min(lo, values[i]) : values[i];
        hi = any ? std::max(hi, values[i]) : values[i];
        any = true;
    }
    return {lo, hi};
}

Status validateDesignMapSpec(const DesignMapSpec &spec)
{
    if (Status ok = validateAxis(spec.x, "x"); !ok)
        return ok.error();
    if (Status ok = validateAxis(spec.y, "y"); !ok)
        return ok.error();
    if (spec.x.variable == spec.y.variable)
        return Error{QCoreApplication::translate("dextra", "y: must be another variable than x, both are %1")
                         .arg(variableName(spec.x.variable))};
    if (spec.candidates < DesignMapLimits::minCandidates || spec.candidates > DesignMapLimits::maxCandidates)
        return Error{QCoreApplication::translate("dextra", "candidates: must be in [%1, %2], got %3")
                         .arg(DesignMapLimits::minCandidates).arg(DesignMapLimits::maxCandidates).arg(spec.candidates)};
    return Ok{};
}

Design mapCellDesign(const Design &basis, const DesignMapSpec &spec, int ix, int iy)
{
    Design d = basis;
    variableRef(d.geometry, spec.x.variable) = spec.x.valueAt(ix);
    variableRef(d.geometry, spec.y.variable) = spec.y.valueAt(iy);
    return d;
}

double evaluateMapCell(const Design &design, MapResult result, int candidates, CellState *state)
{
    *state = CellState::Infeasible;
    Design d = design;
    d.candidates = candidates;
    d.solver = Solver::Exact; // the paper solver's stepping error is not what a map is for
    const Result<SweepResult> r = sweep(d);
    const bool feasible = r.ok() && r->feasible();
    if (result == MapResult::Feasibility) {
        *state = CellState::Feasible; // every cell has a feasibility
        if (!feasible)
            return 0;
        return predictLoad(d, r->best).closes ? 1.0 : 0.5;
    }
    if (!feasible)
        return 0;
    const Stroke &s = r->best;
    switch (result) {
    case MapResult::CostJ:
        *state = CellState::Feasible;
        return s.costJ;
    case MapResult::DeltaThetaA:
        *state = CellState::Feasible;
        return s.deltaThetaA;
    case MapResult::StrokeTime: {
        const LoadPrediction load = predictLoad(d, s);
        if (!load.closes)
            return 0; // no time for a stroke that never ends
        *state = CellState::Feasible;
        return load.strokeTime;
    }
    case MapResult::ForceMargin:
        *state = CellState::Feasible;
        return predictLoad(d, s).forceMarginMin;
    case MapResult::Feasibility:
        break;
    }
    return 0;
}

bool sameMapBasis(const Design &basis, const Design &design, const DesignMapSpec &spec)
{
    Design a = basis, b = design;
    for (DesignVariable v : {spec.x.variable, spec.y.variable})
        variableRef(a.geometry, v) = variableRef(b.geometry, v) = 0;
    return a == b;
}

Result<DesignMap> computeDesignMap(const Design &basis, const DesignMapSpec &spec, const DesignMapOptions &options)
{
    if (Status ok = validateDesignMapSpec(spec); !ok)
        return ok.error();
    if (options.threads < 0 || options.threads > DesignMapLimits::maxThreads)
        return Error{QCoreApplication::translate("dextra", "threads: must be in [0, %1] (0: all cores), got %2")
                         .arg(DesignMapLimits::maxThreads).arg(options.threads)};
    // Each cell's design is checked by its sweep (a cell can be infeasible); the basis's other
    // fields (ΔL, γ, ranges) hold for every cell, so a bad one is an error of the whole map.
    if (Status ok = validateDesign(basis); !ok)
        return ok.error();

    DesignMap map;
    map.spec = spec;
    map.basis = basis;
    const int cells = spec.x.size * spec.y.size;
    map.values.assign(size_t(cells), 0);
    map.states.assign(size_t(cells), CellState::Pending);

    int stride = 1;
    while (stride * 2 <= std::max(1, options.coarsestStride))
        stride *= 2;
    int done = 0;
    for (; stride >= 1; stride /= 2) {
        // The cells of this level that no coarser level computed.
        std::vector<int> level;
        for (int iy = 0; iy < spec.y.size; iy += stride)
            for (int ix = 0; ix < spec.x.size; ix += stride)
                if (map.states[size_t(map.index(ix, iy))] == CellState::Pending)
                    level.push_back(map.index(ix, iy));
        const auto progress = [&](int levelDone, int) {
            return !options.progress || options.progress(done + levelDone, cells);
        };
        const ParallelRun run = parallelFor(
            int(level.size()), options.threads, kChunk, options.cancel, progress, [&](int k) {
                const int i = level[size_t(k)];
                const Design d = mapCellDesign(basis, spec, i % spec.x.size, i / spec.x.size);
                CellState state = CellState::Infeasible;
                map.values[size_t(i)] = evaluateMapCell(d, spec.result, spec.candidates, &state);
                map.states[size_t(i)] = state;
            });
        done += run.completed;
        if (run.stopped && run.completed < int(level.size())) {
            map.cancelled = true;
            return map;
        }
        map.stride = stride;
        if (options.level)
            options.level(map);
    }
    return map;
}

QByteArray designMapCsv(const DesignMap &map)
{
    const DesignMapSpec &s = map.spec;
    QByteArray csv = QStringLiteral("x_%1_m,y_%2_m,%3,valid\n")
                         .arg(variableName(s.x.variable), variableName(s.y.variable), mapResultName(s.result))
                         .toUtf8();
    for (int iy = 0; iy < s.y.size; ++iy) {
        for (int ix = 0; ix < s.x.size; ++ix) {
            const int i = map.index(ix, iy);
            const bool valid = map.states[size_t(i)] == CellState::Feasible;
            csv += QStringLiteral("%1,%2,%3,%4\n")
                       .arg(s.x.valueAt(ix), 0, 'g', 10)
                       .arg(s.y.valueAt(iy), 0, 'g', 10)
                       .arg(valid ? QString::number(map.values[size_t(i)], 'g', 10) : QString())
                       .arg(valid ? 1 : 0)
                       .toUtf8();
        }
    }
    return csv;
}

} // namespace dextra
