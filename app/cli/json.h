// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <optional>

namespace dextra {
struct AnalyticOptimum;
struct BusCounters;
struct BusFrame;
struct FlexFit;
struct Geometry;
struct LoadPrediction;
struct MeanStd;
struct Provenance;
struct SpeedTestResult;
struct Spread;
struct Stroke;
namespace play {
struct InputCounters;
class LatencyStats;
} // namespace play
} // namespace dextra

/**
 * The JSON of core types, as every command prints them: the keys are an interface scripts read
 * (docs/cli.md), so each type has its one function here. A value that does not exist is null,
 * never NaN and never a made-up 0.
 */
namespace dextra::cli {

/// Every double that reaches output goes through here: non-finite values are a bug.
QJsonValue number(double v);
/// `v` or null.
QJsonValue optionalNumber(const std::optional<double> &v);
/// Seconds as ms, null when not finite.
QJsonValue msOrNull(double seconds);

QJsonObject geometryJson(const Geometry &g);
QJsonObject strokeJson(const Stroke &s);
/// The closed-form optimum next to the sweep's, so a script can see both and why they differ.
QJsonObject analyticJson(const AnalyticOptimum &a);
/// The load-aware prediction's keys, the same in every command that prints one.
void addLoadPrediction(QJsonObject &o, const LoadPrediction &load);
QJsonObject spreadJson(const Spread &s);
QJsonObject provenanceJson(const Provenance &p);

/// The bus's fault counters as every hand command prints them under "bus".
QJsonObject busCountersJson(const BusCounters &counters);
QJsonObject frameJson(const BusFrame &f);
QJsonObject meanStdJson(const MeanStd &m);
/// The speed test's per-trial timings, summary, outlier rule and thresholds as `speedtest`
/// prints them; `analyze --speedtest` prints the same object.
QJsonObject speedTestJson(const SpeedTestResult &result, double low, double high);
QJsonObject flexFitJson(const FlexFit &f);

QJsonObject latencyStatsJson(const play::LatencyStats &s);
QJsonObject inputCountersJson(const play::InputCounters &c);

} // namespace dextra::cli
