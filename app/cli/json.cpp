// SPDX-License-Identifier: GPL-3.0-or-later
#include "json.h"

#include "dextra/bus/buscontroller.h"
#include "dextra/bus/speedtest.h"
#include "dextra/design/analyticoptimum.h"
#include "dextra/design/geometry.h"
#include "dextra/design/loadprediction.h"
#include "dextra/design/provenance.h"
#include "dextra/design/stroke.h"
#include "dextra/design/tolerance.h"
#include "dextra/formats/capture.h"
#include "dextra/play/latency.h"
#include "dextra/play/predictioninput.h"
#include "dextra/recording/analysis.h"

#include <QJsonArray>

#include <cmath>

namespace dextra::cli {

QJsonValue number(double v)
{
    Q_ASSERT(std::isfinite(v));
    // Release builds: a non-finite value would print as null, never as "nan".
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

QJsonObject busCountersJson(const BusCounters &c)
{
    return {{QStringLiteral("transactions"), number(double(c.transactions))},
            {QStringLiteral("timeouts"), number(double(c.timeouts))},
            {QStringLiteral("scan_silent"), number(double(c.scanSilent))},
            {QStringLiteral("drained_bytes"), number(double(c.drainedBytes))},
            {QStringLiteral("stale"), number(double(c.stale))},
            {QStringLiteral("unconfirmed"), number(double(c.unconfirmed))},
            {QStringLiteral("overlap"), number(double(c.parser.overlap))},
            {QStringLiteral("retries"), number(double(c.retries))},
            {QStringLiteral("stalls"), number(double(c.stalls))},
            {QStringLiteral("late_replies"), number(double(c.lateReplies))},
            {QStringLiteral("wrong_id"), number(double(c.wrongId))},
            {QStringLiteral("implausible"), number(double(c.implausible))},
            {QStringLiteral("refused"), number(double(c.refused))},
            {QStringLiteral("bad_checksum"), number(double(c.parser.badChecksum))},
            {QStringLiteral("bad_header"), number(double(c.parser.badHeader))},
            {QStringLiteral("bad_length"), number(double(c.parser.badLength))},
            {QStringLiteral("garbage_bytes"), number(double(c.parser.garbageBytes))}};
}

/// null when there is no value (every trial excluded), never a made-up 0.
QJsonValue msOrNull(double seconds)
{
    return std::isfinite(seconds) ? number(seconds * 1e3) : QJsonValue();
}

QJsonObject meanStdJson(const MeanStd &m)
{
    return {{QStringLiteral("mean_ms"), msOrNull(m.mean)}, {QStringLiteral("std_ms"), msOrNull(m.std)}};
}

QJsonObject strokeJson(const Stroke &s)
{
    QJsonObject o{{QStringLiteral("theta_a0"), number(s.thetaA0)},
                  {QStringLiteral("delta_theta_a"), number(s.deltaThetaA)},
                  {QStringLiteral("cos_phi0"), number(s.cosPhi0)},
                  {QStringLiteral("cos_phi_end"), number(s.cosPhiEnd)},
                  {QStringLiteral("cos_phi_min"), number(s.cosPhiMin)},
                  {QStringLiteral("cost_j"), number(s.costJ)},
                  {QStringLiteral("pull_length"), number(s.pullLength)},
                  {QStringLiteral("theta_b0"), number(s.thetaB0)},
                  {QStringLiteral("theta_b_end"), number(s.thetaBEnd)},
                  {QStringLiteral("min_clearance"), number(s.minClearance)},
                  {QStringLiteral("feasible"), s.feasible}};
    if (!s.feasible)
        o.insert(QStringLiteral("reason"), s.reason);
    return o;
}

QJsonObject analyticJson(const AnalyticOptimum &a)
{
    QJsonObject o{{QStringLiteral("applies"), a.applies},
                  {QStringLiteral("binding"), bindingName(a.binding)},
                  {QStringLiteral("theta_a0"), number(a.thetaA0)},
                  {QStringLiteral("delta_theta_a"), number(a.deltaThetaA)},
                  {QStringLiteral("cos_phi"), number(a.cosPhi)},
                  {QStringLiteral("cost_j"), number(a.costJ)},
                  {QStringLiteral("theta_b"), number(a.thetaB)}};
    if (a.binding == AnalyticOptimum::Binding::StartAngleRange)
        o.insert(QStringLiteral("bound_theta_a0"), number(a.boundThetaA0));
    if (!a.applies)
        o.insert(QStringLiteral("reason"), a.reason);
    return o;
}

QJsonObject geometryJson(const Geometry &g)
{
    return {{QStringLiteral("R_A"), number(g.rA)},
            {QStringLiteral("R_B"), number(g.rB)},
            {QStringLiteral("H"), number(g.h)},
            {QStringLiteral("L"), number(g.l)}};
}

void addLoadPrediction(QJsonObject &o, const LoadPrediction &load)
{
    o.insert(QStringLiteral("stroke_time_s"), number(load.strokeTime));
    o.insert(QStringLiteral("flexion_time_s"), number(load.flexionTime));
    o.insert(QStringLiteral("force_margin_min"), number(load.forceMarginMin));
    o.insert(QStringLiteral("closes"), load.closes);
    if (!load.closes)
        o.insert(QStringLiteral("load_reason"), load.reason);
}

QJsonObject spreadJson(const Spread &s)
{
    return {{QStringLiteral("count"), s.count},   {QStringLiteral("mean"), number(s.mean)},
            {QStringLiteral("std"), number(s.std)}, {QStringLiteral("min"), number(s.min)},
            {QStringLiteral("max"), number(s.max)}, {QStringLiteral("q05"), number(s.q05)},
            {QStringLiteral("q95"), number(s.q95)}};
}

QJsonObject provenanceJson(const Provenance &p)
{
    return {{QStringLiteral("design"), p.designName},
            {QStringLiteral("parameters"), p.parameterHash},
            {QStringLiteral("version"), p.version},
            {QStringLiteral("date"), p.date.toString(Qt::ISODate)}};
}

QJsonObject frameJson(const BusFrame &f)
{
    QJsonObject o{{QStringLiteral("time_us"), number(double(std::llround(f.time * 1e6)))},
                  {QStringLiteral("dir"), f.direction == BusFrame::Direction::Request ? QStringLiteral("tx") : QStringLiteral("rx")},
                  {QStringLiteral("verdict"), f.verdict == BusFrame::Verdict::Ok ? QStringLiteral("ok") : f.reason},
                  {QStringLiteral("source"), f.source},
                  {QStringLiteral("decoded"), f.decoded},
                  {QStringLiteral("bytes"), hexBytes(f.raw)}};
    if (f.id >= 0)
        o.insert(QStringLiteral("id"), f.id);
    if (f.code >= 0)
        o.insert(QStringLiteral("code"), f.code);
    if (f.roundTrip >= 0)
        o.insert(QStringLiteral("rtt_us"), number(double(std::llround(f.roundTrip * 1e6))));
    return o;
}

QJsonValue optionalNumber(const std::optional<double> &v)
{
    return v ? number(*v) : QJsonValue(QJsonValue::Null);
}

QJsonObject flexFitJson(const FlexFit &f)
{
    QJsonArray points;
    for (const FlexFit::Point &p : f.points)
        points.append(QJsonObject{{QStringLiteral("pulled_length_m"), number(p.pulledLength)},
                                  {QStringLiteral("flex_mv"), number(p.reading)},
                                  {QStringLiteral("flexion"), number(p.flexion)}});
    return {{QStringLiteral("column"), f.channel == 0 ? QStringLiteral("flex1_mv") : QStringLiteral("flex2_mv")},
            {QStringLiteral("samples"), qint64(f.samples)},
            {QStringLiteral("direction"), f.increasing ? QStringLiteral("increasing") : QStringLiteral("decreasing")},
            {QStringLiteral("reading_extended_mv"), number(f.readingExtended)},
            {QStringLiteral("reading_flexed_mv"), number(f.readingFlexed)},
            {QStringLiteral("designed_pull_m"), number(f.designedPull)},
            {QStringLiteral("onset_pull_m"), number(f.onsetPull)},
            {QStringLiteral("full_pull_m"), number(f.fullPull)},
            {QStringLiteral("slack_m"), number(f.slack)},
            {QStringLiteral("stretch_m"), number(f.stretch)},
            {QStringLiteral("flexion_at_designed_pull"), optionalNumber(f.flexionAtDesignedPull)},
            {QStringLiteral("points"), points}};
}

QJsonObject latencyStatsJson(const play::LatencyStats &s)
{
    QJsonObject o{{QStringLiteral("count"), number(double(s.count()))}};
    if (s.count() == 0)
        return o;
    o.insert(QStringLiteral("mean_ms"), number(s.mean() * 1e3));
    o.insert(QStringLiteral("std_ms"), number(s.stddev() * 1e3));
    o.insert(QStringLiteral("min_ms"), number(s.min() * 1e3));
    o.insert(QStringLiteral("p50_ms"), number(s.percentile(50) * 1e3));
    o.insert(QStringLiteral("p95_ms"), number(s.percentile(95) * 1e3));
    o.insert(QStringLiteral("max_ms"), number(s.max() * 1e3));
    return o;
}

QJsonObject inputCountersJson(const play::InputCounters &c)
{
    return {{QStringLiteral("received"), number(double(c.received))},
            {QStringLiteral("valid"), number(double(c.valid))},
            {QStringLiteral("no_symbol"), number(double(c.noSymbol))},
            {QStringLiteral("unknown_symbol"), number(double(c.unknownSymbol))},
            {QStringLiteral("malformed"), number(double(c.malformed))},
            {QStringLiteral("deferred_turns"), number(double(c.deferredTurns))},
            {QStringLiteral("max_per_turn"), c.maxPerTurn},
            {QStringLiteral("kernel_drops"), c.kernelDrops < 0 ? QJsonValue() : number(double(c.kernelDrops))},
            {QStringLiteral("receive_buffer_bytes"), c.receiveBuffer}};
}

QJsonObject speedTestJson(const SpeedTestResult &r, double low, double high)
{
    QJsonArray trials;
    for (const TrialTimings &t : r.trials) {
        QJsonObject o2{{QStringLiteral("latency_ms"), number(t.latency * 1e3)},
                       {QStringLiteral("extension_latency_ms"), number(t.extensionLatency * 1e3)},
                       // 0 = not timed (the servo did not settle in the window): null, not 0 ms
                       {QStringLiteral("motor_flexion_ms"), t.motorFlexion > 0 ? number(t.motorFlexion * 1e3) : QJsonValue()},
                       {QStringLiteral("motor_extension_ms"), t.motorExtension > 0 ? number(t.motorExtension * 1e3) : QJsonValue()},
                       {QStringLiteral("excluded"), t.excluded()}};
        if (t.excluded())
            o2.insert(QStringLiteral("excluded_reason"), t.excludedBecause);
        if (t.hasFlex) {
            o2.insert(QStringLiteral("flexion_ms"), number(t.flexion * 1e3));
            o2.insert(QStringLiteral("extension_ms"), number(t.extension * 1e3));
            o2.insert(QStringLiteral("backlash_ms"), number(t.backlash * 1e3));
        }
        trials.append(o2);
    }
    QJsonObject summary{{QStringLiteral("latency"), meanStdJson(r.latency)},
                        {QStringLiteral("extension_latency"), meanStdJson(r.extensionLatency)},
                        {QStringLiteral("motor_flexion"), meanStdJson(r.motorFlexion)},
                        {QStringLiteral("motor_extension"), meanStdJson(r.motorExtension)}};
    if (r.hasFlex) {
        summary.insert(QStringLiteral("flexion"), meanStdJson(r.flexion));
        summary.insert(QStringLiteral("extension"), meanStdJson(r.extension));
        summary.insert(QStringLiteral("backlash"), meanStdJson(r.backlash));
        summary.insert(QStringLiteral("flexion_with_latency"),
                       QJsonObject{{QStringLiteral("mean_ms"), msOrNull(r.latency.mean + r.flexion.mean)}});
        summary.insert(QStringLiteral("extension_with_latency"),
                       QJsonObject{{QStringLiteral("mean_ms"),
                                    number((r.extensionLatency.mean + r.backlash.mean + r.extension.mean) * 1e3)}});
    }
    return QJsonObject{{QStringLiteral("trials"), trials},
                       {QStringLiteral("summary"), summary},
                       {QStringLiteral("excluded_trials"), r.excludedTrials},
                       {QStringLiteral("included_trials"), int(r.trials.size()) - r.excludedTrials},
                       {QStringLiteral("outlier_rule"), outlierRuleText(r.timingResolution)},
                       {QStringLiteral("flex_sensor"), r.hasFlex},
                       {QStringLiteral("thresholds"), QJsonObject{{QStringLiteral("low"), number(low)}, {QStringLiteral("high"), number(high)}}},
                       {QStringLiteral("lost_samples"), number(double(r.lostSamples))}};
}

} // namespace dextra::cli
