// SPDX-License-Identifier: GPL-3.0-or-later
// The recording subcommands of dextra-cli: analyze a log, compare it with its design.
#include "cli.h"
#include "json.h"
#include "options.h"

#include "dextra/recording/analysis.h"
#include "dextra/recording/recording.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>

namespace dextra::cli {

namespace {

/// Parses the command line and reads its first positional, a log; nullopt with *exitCode set.
std::optional<Recording> parseAndRead(QCommandLineParser &p, const QStringList &args, const QString &syntax,
                                      qsizetype positionals, int *exitCode)
{
    if (auto code = parseOrExit(p, args, syntax)) {
        *exitCode = *code;
        return std::nullopt;
    }
    if (p.positionalArguments().size() != positionals) {
        *exitCode = fail(ExitUsage, QStringLiteral("expected %1, got %2 arguments").arg(syntax).arg(p.positionalArguments().size()));
        return std::nullopt;
    }
    Result<Recording> r = readRecording(p.positionalArguments().constFirst());
    if (!r) {
        *exitCode = fail(ExitInvalid, r.errorString());
        return std::nullopt;
    }
    return std::move(r.value());
}

int runAnalyze(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Summary of a recording (a Dextra log CSV) as JSON: rows, duration, achieved rate, lost samples, "
        "per-servo ranges, events, and whether the file was cut. --speedtest adds the speed test's numbers "
        "from the log's flexion/extension goals, computed by the live test's own analysis."));
    p.addOption({QStringLiteral("speedtest"), QStringLiteral("Add the speed-test analysis (latency, flexion, extension, backlash, band).")});
    p.addOption({QStringLiteral("id"), QStringLiteral("Servo ID of the speed test (default 1)."), QStringLiteral("N")});
    p.addOption({QStringLiteral("extension"), QStringLiteral("Extension step (default: the lesser-θ of the two steps the goals go to)."), QStringLiteral("STEP")});
    p.addOption({QStringLiteral("flexion"), QStringLiteral("Flexion step (default: the greater-θ of the two steps the goals go to)."), QStringLiteral("STEP")});
    int code = ExitOk;
    const std::optional<Recording> rec = parseAndRead(p, args, QStringLiteral("LOG.csv"), 1, &code);
    if (!rec)
        return code;
    SpeedTestOptions speedTest;
    if (auto exit = speedTestTargetOptions(p, speedTest))
        return *exit;
    if ((speedTest.extensionStep < 0) != (speedTest.flexionStep < 0))
        return fail(ExitUsage, QStringLiteral("--extension and --flexion: give both or neither"));
    const RecordingSummary s = summarize(*rec);
    QJsonArray servos;
    for (const RecordedServoSummary &servo : s.servos)
        servos.append(QJsonObject{{QStringLiteral("id"), servo.id},
                                  {QStringLiteral("samples"), qint64(servo.samples)},
                                  {QStringLiteral("lost"), qint64(servo.lost)},
                                  {QStringLiteral("position_min"), optionalNumber(servo.positionMin)},
                                  {QStringLiteral("position_max"), optionalNumber(servo.positionMax)},
                                  {QStringLiteral("theta_min"), optionalNumber(servo.thetaMin)},
                                  {QStringLiteral("theta_max"), optionalNumber(servo.thetaMax)}});
    QJsonArray events;
    for (const DataEvent &e : rec->events)
        events.append(QJsonObject{{QStringLiteral("time_s"), number(e.time)}, {QStringLiteral("text"), e.text}});
    QJsonObject header;
    for (auto it = rec->header.cbegin(); it != rec->header.cend(); ++it)
        header.insert(it.key(), it.value());
    QJsonObject out{{QStringLiteral("format"), QStringLiteral("dextra-log")},
                    {QStringLiteral("version"), rec->version},
                    {QStringLiteral("rows"), qint64(s.rows)},
                    {QStringLiteral("duration_s"), number(s.duration)},
                    {QStringLiteral("achieved_rate_hz"), number(s.achievedRate)},
                    {QStringLiteral("lost_samples"), qint64(s.lostSamples)},
                    {QStringLiteral("servos"), servos},
                    {QStringLiteral("events"), events},
                    {QStringLiteral("cut"), s.cut},
                    {QStringLiteral("truncated_last_line"), rec->truncated},
                    {QStringLiteral("header"), header},
                    {QStringLiteral("has_design"), rec->design.has_value()}};
    if (!rec->stopped.isEmpty())
        out.insert(QStringLiteral("stopped"), rec->stopped);
    if (p.isSet(QStringLiteral("speedtest"))) {
        Result<SpeedTestResult> r = speedTestFromRecording(*rec, speedTest);
        if (!r)
            return fail(ExitInvalid, QStringLiteral("--speedtest: %1").arg(r.errorString()));
        QJsonObject speed = speedTestJson(*r, speedTest.low, speedTest.high);
        speed.insert(QStringLiteral("id"), speedTest.id);
        out.insert(QStringLiteral("speedtest"), speed);
    }
    printJson(out);
    return ExitOk;
}

int runCompareLog(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "As built vs as designed: each motor's measured lever travel against the design's stroke, with "
        "the start-angle offset, stroke shortfall, over-flex used, time stalled on the palm and the "
        "calibration that would make the measured motion match the design."));
    int code = ExitOk;
    const std::optional<Recording> rec = parseAndRead(p, args, QStringLiteral("LOG.csv DESIGN.json"), 2, &code);
    if (!rec)
        return code;
    const std::optional<DesignDocument> doc = loadOrFail(p.positionalArguments().at(1), &code);
    if (!doc)
        return code;
    Result<AsBuiltReport> r = compareWithDesign(*rec, *doc);
    if (!r)
        return fail(ExitInvalid, r.errorString());
    QJsonArray motors;
    for (const AsBuiltMotor &m : r->motors) {
        QJsonObject o{{QStringLiteral("id"), m.id},
                      {QStringLiteral("samples"), qint64(m.samples)},
                      {QStringLiteral("extension_theta"), number(m.extension)},
                      {QStringLiteral("flexion_theta"), number(m.flexion)},
                      {QStringLiteral("extension_step"), m.extensionStep},
                      {QStringLiteral("flexion_step"), m.flexionStep},
                      {QStringLiteral("designed_theta_a0"), number(m.designedStart)},
                      {QStringLiteral("designed_theta_end"), number(m.designedEnd)},
                      {QStringLiteral("start_offset"), number(m.startOffset)},
                      {QStringLiteral("stroke_shortfall"), number(m.strokeShortfall)},
                      {QStringLiteral("over_flex_used"), number(m.overFlexUsed)},
                      {QStringLiteral("stalled_s"), optionalNumber(m.stalledSeconds)}};
        if (m.suggestedCalibration) {
            const MotorCalibration &c = *m.suggestedCalibration;
            o.insert(QStringLiteral("suggested_calibration"),
                     QJsonObject{{QStringLiteral("id"), c.id},
                                 {QStringLiteral("step_ref"), c.stepRef},
                                 {QStringLiteral("theta_ref"), number(c.thetaRef)},
                                 {QStringLiteral("direction"), c.direction},
                                 {QStringLiteral("min_step"), c.minStep},
                                 {QStringLiteral("max_step"), c.maxStep}});
        } else {
            o.insert(QStringLiteral("suggestion_error"), m.suggestionError);
        }
        o.insert(QStringLiteral("flex_fit"), m.flexFit ? flexFitJson(*m.flexFit) : QJsonValue(QJsonValue::Null));
        if (!m.flexFitError.isEmpty())
            o.insert(QStringLiteral("flex_fit_error"), m.flexFitError);
        motors.append(o);
    }
    printJson({{QStringLiteral("design"), p.positionalArguments().at(1)},
               {QStringLiteral("theta_a0"), number(r->designed.thetaA0)},
               {QStringLiteral("delta_theta_a"), number(r->designed.deltaThetaA)},
               {QStringLiteral("motors"), motors}});
    return ExitOk;
}

} // namespace

std::vector<Command> recordingCommands()
{
    return {
        {QStringLiteral("analyze"), QStringLiteral("Summarise a recording (log CSV) as JSON"), runAnalyze},
        {QStringLiteral("compare-log"), QStringLiteral("Measured motion of a log vs its design (as built vs designed)"),
         runCompareLog},
    };
}

} // namespace dextra::cli
