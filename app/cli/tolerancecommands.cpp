// SPDX-License-Identifier: GPL-3.0-or-later
// The design-robustness subcommands of dextra-cli: tolerance (the Monte-Carlo printing band)
// and map (a result over two design variables).
#include "cli.h"
#include "json.h"
#include "options.h"

#include "dextra/design/designmap.h"
#include "dextra/design/tolerance.h"

#include <cmath>

namespace dextra::cli {

namespace {

const QString kThreads = QStringLiteral("threads");

/// Loads the one positional design file and validates it.
std::optional<DesignDocument> loadDesign(const QCommandLineParser &p, int *exitCode)
{
    std::optional<DesignDocument> doc = loadPositionalDesign(p, exitCode);
    if (!doc)
        return std::nullopt;
    if (Status valid = validateDesign(doc->design); !valid) {
        *exitCode = fail(ExitInvalid, valid.errorString());
        return std::nullopt;
    }
    return doc;
}

int runTolerance(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Monte-Carlo printing tolerance band: R_A, R_B, H, L and the lever's anchor-hole position drawn within "
        "±tolerance; spread of Δθ_A, cos φ0, stroke time and force margin, and how often the print still works."));
    p.addOption({QStringLiteral("tolerance-mm"), QStringLiteral("± band of every printed dimension (mm, default 0.2)."),
                 QStringLiteral("MM"), QStringLiteral("0.2")});
    p.addOption({QStringLiteral("samples"), QStringLiteral("Monte-Carlo samples (default 10000)."), QStringLiteral("N"),
                 QStringLiteral("10000")});
    p.addOption({QStringLiteral("seed"), QStringLiteral("Random seed; the same seed gives the same band (default 1)."),
                 QStringLiteral("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("distribution"), QStringLiteral("uniform (default) or normal (σ = tolerance/3, truncated)."),
                 QStringLiteral("NAME"), QStringLiteral("uniform")});
    p.addOption({QStringLiteral("theta0"), QStringLiteral("Commanded start angle (rad); default: the nominal optimum."),
                 QStringLiteral("X")});
    p.addOption({QStringLiteral("band-points"), QStringLiteral("Points of the cos φ band along the stroke (default 16, 0: none)."),
                 QStringLiteral("N"), QStringLiteral("16")});
    p.addOption({kThreads, QStringLiteral("Worker threads (default 2, 0: all cores)."), QStringLiteral("N"),
                 QStringLiteral("2")});
    if (auto code = parseOrExit(p, args, QStringLiteral("FILE.json")))
        return *code;

    ToleranceSpec spec;
    const auto toleranceMm = doubleOption(p, QStringLiteral("tolerance-mm"));
    if (!toleranceMm)
        return ExitUsage;
    spec.tolerance = *toleranceMm / 1000;
    const auto samples = intOption(p, QStringLiteral("samples"), 1, ToleranceLimits::maxSamples);
    const auto bandPoints = intOption(p, QStringLiteral("band-points"), 0, ToleranceLimits::maxBandPoints);
    const auto threads = intOption(p, kThreads, 0, ToleranceLimits::maxThreads);
    if (!samples || !bandPoints || !threads)
        return ExitUsage;
    spec.samples = *samples;
    spec.bandPoints = *bandPoints;
    spec.threads = *threads;
    bool seedOk = false;
    spec.seed = p.value(QStringLiteral("seed")).toULongLong(&seedOk);
    if (!seedOk)
        return fail(ExitUsage, QStringLiteral("--seed: expected an integer in [0, 18446744073709551615], got '%1'")
                                   .arg(p.value(QStringLiteral("seed"))));
    const auto distribution = distributionFromName(p.value(QStringLiteral("distribution")));
    if (!distribution)
        return fail(ExitUsage, QStringLiteral("--distribution: expected uniform or normal, got '%1'")
                                   .arg(p.value(QStringLiteral("distribution"))));
    spec.distribution = *distribution;
    if (p.isSet(QStringLiteral("theta0"))) {
        const auto theta0 = doubleOption(p, QStringLiteral("theta0"));
        if (!theta0)
            return ExitUsage;
        spec.thetaA0 = *theta0;
    }

    if (Status ok = validateToleranceSpec(spec); !ok)
        return fail(ExitUsage, ok.errorString());
    int code = ExitOk;
    auto doc = loadDesign(p, &code);
    if (!doc)
        return code;
    Result<ToleranceBand> band = computeToleranceBand(doc->design, spec);
    if (!band)
        return fail(ExitInvalid, band.errorString());
    const ToleranceBand &b = *band;

    QJsonObject nominal{{QStringLiteral("theta_a0"), number(b.nominal.thetaA0)},
                        {QStringLiteral("delta_theta_a"), number(b.nominal.deltaThetaA)},
                        {QStringLiteral("cos_phi0"), number(b.nominal.cosPhi0)},
                        {QStringLiteral("cost_j"), number(b.nominal.costJ)},
                        {QStringLiteral("stroke_time_s"), number(b.nominalStrokeTime)},
                        {QStringLiteral("force_margin_min"), number(b.nominalForceMargin)}};
    RobustSpec robust;
    QJsonObject robustJson;
    for (const auto &[metric, key] : {std::pair{RobustMetric::CostJ, "cost_j"}, std::pair{RobustMetric::StrokeTime, "stroke_time_s"}}) {
        robust.metric = metric;
        robust.quantile = 1.0;
        robustJson.insert(QStringLiteral("worst_%1").arg(QLatin1String(key)), number(robustValue(b, robust)));
        robust.quantile = 0.95;
        robustJson.insert(QStringLiteral("q95_%1").arg(QLatin1String(key)), number(robustValue(b, robust)));
    }
    robustJson.insert(QStringLiteral("infeasible_penalty"), number(robust.infeasiblePenalty));
    QJsonArray bandJson;
    for (size_t j = 0; j < b.band.deltaThetaA.size(); ++j)
        bandJson.append(QJsonObject{{QStringLiteral("delta_theta_a"), number(b.band.deltaThetaA[j])},
                                    {QStringLiteral("nominal"), number(b.band.nominal[j])},
                                    {QStringLiteral("min"), number(b.band.min[j])},
                                    {QStringLiteral("q05"), number(b.band.q05[j])},
                                    {QStringLiteral("median"), number(b.band.median[j])},
                                    {QStringLiteral("q95"), number(b.band.q95[j])},
                                    {QStringLiteral("max"), number(b.band.max[j])}});
    printJson({{QStringLiteral("tolerance_mm"), number(spec.tolerance * 1000)},
               {QStringLiteral("distribution"), distributionName(spec.distribution)},
               {QStringLiteral("samples"), spec.samples},
               {QStringLiteral("seed"), QString::number(spec.seed)},
               {QStringLiteral("nominal"), nominal},
               {QStringLiteral("delta_theta_a"), spreadJson(b.deltaThetaA)},
               {QStringLiteral("cos_phi0"), spreadJson(b.cosPhi0)},
               {QStringLiteral("cost_j"), spreadJson(b.costJ)},
               {QStringLiteral("stroke_time_s"), spreadJson(b.strokeTime)},
               {QStringLiteral("force_margin_min"), spreadJson(b.forceMargin)},
               {QStringLiteral("feasible_probability"), number(b.feasibleProbability)},
               {QStringLiteral("closes_probability"), number(b.closesProbability)},
               {QStringLiteral("robust"), robustJson},
               {QStringLiteral("cos_phi_band"), bandJson}});
    return ExitOk;
}

/// Parses NAME:LOWER:UPPER (metres) into `axis`; the exit code after a usage error.
std::optional<int> parseAxis(const QCommandLineParser &p, const QString &option, MapAxis &axis)
{
    const QString text = p.value(option);
    const QStringList parts = text.split(QLatin1Char(':'));
    bool okLo = false, okHi = false;
    const auto variable = parts.size() == 3 ? variableFromName(parts.at(0)) : std::nullopt;
    const double lo = parts.size() == 3 ? parts.at(1).toDouble(&okLo) : 0;
    const double hi = parts.size() == 3 ? parts.at(2).toDouble(&okHi) : 0;
    if (!variable || !okLo || !okHi || !std::isfinite(lo) || !std::isfinite(hi))
        return fail(ExitUsage, QStringLiteral("--%1: expected NAME:LOWER:UPPER with NAME one of R_A, R_B, H, L (metres), "
                                              "got '%2'").arg(option, text));
    axis.variable = *variable;
    axis.lower = lo;
    axis.upper = hi;
    return std::nullopt;
}

int runMap(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Design-space map: a result of each design's optimal stroke over two design variables."));
    p.addOption({QStringLiteral("x"), QStringLiteral("Horizontal axis, metres (default R_A:0.05:0.15)."),
                 QStringLiteral("NAME:LO:HI"), QStringLiteral("R_A:0.05:0.15")});
    p.addOption({QStringLiteral("y"), QStringLiteral("Vertical axis, metres (default H:0.08:0.16)."),
                 QStringLiteral("NAME:LO:HI"), QStringLiteral("H:0.08:0.16")});
    p.addOption({QStringLiteral("size"), QStringLiteral("Cells per axis (default 50)."), QStringLiteral("N"),
                 QStringLiteral("50")});
    p.addOption({QStringLiteral("result"), QStringLiteral("%1 (default time).").arg(mapResultNames().join(QStringLiteral(", "))),
                 QStringLiteral("NAME"), QStringLiteral("time")});
    p.addOption({QStringLiteral("candidates"), QStringLiteral("Start-angle candidates per cell before refining (default 12)."),
                 QStringLiteral("K"), QStringLiteral("12")});
    p.addOption({kThreads, QStringLiteral("Worker threads (default 2, 0: all cores)."), QStringLiteral("N"),
                 QStringLiteral("2")});
    p.addOption({QStringLiteral("csv"), QStringLiteral("Print one CSV row per cell instead of JSON.")});
    if (auto code = parseOrExit(p, args, QStringLiteral("FILE.json")))
        return *code;

    DesignMapSpec spec;
    if (auto c = parseAxis(p, QStringLiteral("x"), spec.x))
        return *c;
    if (auto c = parseAxis(p, QStringLiteral("y"), spec.y))
        return *c;
    const auto size = intOption(p, QStringLiteral("size"), 2, DesignMapLimits::maxSize);
    const auto candidates = intOption(p, QStringLiteral("candidates"), DesignMapLimits::minCandidates,
                                      DesignMapLimits::maxCandidates);
    const auto threads = intOption(p, kThreads, 0, DesignMapLimits::maxThreads);
    if (!size || !candidates || !threads)
        return ExitUsage;
    spec.x.size = spec.y.size = *size;
    spec.candidates = *candidates;
    const auto result = mapResultFromName(p.value(QStringLiteral("result")));
    if (!result)
        return fail(ExitUsage, QStringLiteral("--result: expected one of %1, got '%2'")
                                   .arg(mapResultNames().join(QStringLiteral(", ")), p.value(QStringLiteral("result"))));
    spec.result = *result;

    if (Status ok = validateDesignMapSpec(spec); !ok)
        return fail(ExitUsage, ok.errorString());
    int code = ExitOk;
    auto doc = loadDesign(p, &code);
    if (!doc)
        return code;
    DesignMapOptions options;
    options.threads = *threads;
    options.coarsestStride = 1; // no one watches the coarse levels of a script's map
    Result<DesignMap> map = computeDesignMap(doc->design, spec, options);
    if (!map)
        return fail(ExitInvalid, map.errorString());
    if (p.isSet(QStringLiteral("csv"))) {
        printText(designMapCsv(*map));
        return ExitOk;
    }
    const auto axisJson = [](const MapAxis &a) {
        QJsonArray values;
        for (int i = 0; i < a.size; ++i)
            values.append(number(a.valueAt(i)));
        return QJsonObject{{QStringLiteral("variable"), variableName(a.variable)},
                           {QStringLiteral("lower"), number(a.lower)},
                           {QStringLiteral("upper"), number(a.upper)},
                           {QStringLiteral("size"), a.size},
                           {QStringLiteral("values"), values}};
    };
    QJsonArray rows;
    int valid = 0;
    for (int iy = 0; iy < spec.y.size; ++iy) {
        QJsonArray row;
        for (int ix = 0; ix < spec.x.size; ++ix) {
            const int i = map->index(ix, iy);
            const bool has = map->states[size_t(i)] == CellState::Feasible;
            valid += has ? 1 : 0;
            row.append(has ? number(map->values[size_t(i)]) : QJsonValue());
        }
        rows.append(row);
    }
    const auto [lo, hi] = map->range();
    const Geometry &g = doc->design.geometry;
    printJson({{QStringLiteral("result"), mapResultName(spec.result)},
               {QStringLiteral("x"), axisJson(spec.x)},
               {QStringLiteral("y"), axisJson(spec.y)},
               {QStringLiteral("valid_cells"), valid},
               {QStringLiteral("min"), number(lo)},
               {QStringLiteral("max"), number(hi)},
               {QStringLiteral("current"),
                QJsonObject{{QStringLiteral("x"), number(variableValue(g, spec.x.variable))},
                            {QStringLiteral("y"), number(variableValue(g, spec.y.variable))},
                            {QStringLiteral("ix"), spec.x.indexOf(variableValue(g, spec.x.variable))},
                            {QStringLiteral("iy"), spec.y.indexOf(variableValue(g, spec.y.variable))}}},
               {QStringLiteral("cells"), rows}});
    return ExitOk;
}

} // namespace

std::vector<Command> toleranceCommands()
{
    return {
        {QStringLiteral("tolerance"), QStringLiteral("Monte-Carlo printing tolerance band of a design"), runTolerance},
        {QStringLiteral("map"), QStringLiteral("A result over two design variables (heat map)"), runMap},
    };
}

} // namespace dextra::cli
