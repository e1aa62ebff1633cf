// SPDX-License-Identifier: GPL-3.0-or-later
// The hand-control subcommands of dextra-cli: ports, scan, jog, log, speedtest.
// `--port sim` is the built-in simulated hand on a virtual clock (fast, deterministic).
#include "cli.h"
#include "json.h"
#include "options.h"
#include "guardoptions.h"

#include "dextra/bus/arrival.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/busmonitor.h"
#include "dextra/bus/controltable.h"
#include "dextra/bus/datalogger.h"
#include "dextra/bus/flexinput.h"
#include "dextra/bus/speedtest.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/bus/transport.h"
#include "dextra/design/operatingpoint.h"
#include "dextra/sim/link.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <cmath>

namespace dextra::cli {

namespace {

const QString kPort = QStringLiteral("port");
const QString kBaud = QStringLiteral("baud");
const QString kDesign = QStringLiteral("design");
const QString kEcho = QStringLiteral("echo");
const QString kTimeout = QStringLiteral("timeout");
const QString kCapture = QStringLiteral("capture");
const QString kFlex = QStringLiteral("flex");
const QString kFlexBaud = QStringLiteral("flex-baud");
const QString kFlexColumns = QStringLiteral("flex-columns");
const QString kFlexScale = QStringLiteral("flex-scale");

/// The flex-sensor options of `log` and `speedtest`: a second serial port streaming text lines.
void addFlexOptions(QCommandLineParser &p)
{
    p.addOption({kFlex, QStringLiteral("Serial port streaming flex-sensor lines (e.g. an Arduino's micros(),analogRead())."), QStringLiteral("PORT")});
    p.addOption({kFlexBaud, QStringLiteral("Baud rate of the flex port (default 115200)."), QStringLiteral("BAUD")});
    p.addOption({kFlexColumns, QStringLiteral("Time column and value column(s), 0-based; time -1 = arrival time (default 0,1)."), QStringLiteral("T,V[,V2]")});
    p.addOption({kFlexScale, QStringLiteral("Multiplier from the printed value to mV (default 1; 10-bit ADC at 5 V: 4.8876)."), QStringLiteral("K")});
}

/// The flex sensor of --flex, opened (input is null without --flex).
struct FlexPort
{
    std::unique_ptr<FlexSerialInput> input;
    QString port;
    QString columns = QStringLiteral("0,1");
    bool twoValues = false; ///< --flex-columns names a second value (motor 2's sensor)
};

/// Parses the flex options and opens --flex. Exit code on a usage error (2) or a port that
/// cannot be opened (1). The built-in `--port sim` runs on a virtual clock that a real-time
/// port cannot be mapped onto (and carries its own flex sensors), so --flex is refused there.
std::optional<int> openFlexPort(const QCommandLineParser &p, FlexPort &f)
{
    if (!p.isSet(kFlex)) {
        for (const QString &name : {kFlexBaud, kFlexColumns, kFlexScale})
            if (p.isSet(name))
                return fail(ExitUsage, QStringLiteral("--%1 needs --flex PORT").arg(name));
        return std::nullopt;
    }
    f.port = p.value(kFlex);
    if (p.value(kPort) == QLatin1String("sim"))
        return fail(ExitUsage, QStringLiteral("--flex %1: not with --port sim, whose virtual clock a real-time port cannot follow "
                                              "(it has its own flex sensors; for a real-time simulated hand use dextra-sim --flex)")
                                   .arg(f.port));
    FlexLineFormat format;
    if (p.isSet(kFlexColumns)) {
        f.columns = p.value(kFlexColumns);
        const QStringList cols = f.columns.split(QLatin1Char(','));
        bool ok = cols.size() >= 2 && cols.size() <= 3;
        std::vector<int> v;
        for (const QString &c : cols) {
            bool good = false;
            v.push_back(c.trimmed().toInt(&good));
            ok = ok && good && v.back() >= -1 && v.back() < 64;
        }
        if (!ok || v[1] < 0 || (v.size() == 3 && v[2] < 0))
            return fail(ExitUsage, QStringLiteral("--flex-columns: expected T,V[,V2] (0-based, T may be -1), got '%1'").arg(f.columns));
        format.timeColumn = v[0];
        format.valueColumns[0] = v[1];
        format.valueColumns[1] = v.size() == 3 ? v[2] : -1;
        f.twoValues = v.size() == 3;
    }
    if (p.isSet(kFlexScale)) {
        auto k = doubleOption(p, kFlexScale);
        if (!k)
            return ExitUsage;
        if (*k == 0)
            return fail(ExitUsage, QStringLiteral("--flex-scale: must not be 0"));
        format.valueScale = *k;
    }
    int flexBaud = 115200;
    if (p.isSet(kFlexBaud)) {
        auto b = intOption(p, kFlexBaud, 1200, 4000000);
        if (!b)
            return ExitUsage;
        flexBaud = *b;
    }
    f.input = std::make_unique<FlexSerialInput>(std::make_unique<SerialTransport>(PortSettings{f.port, flexBaud}), format);
    if (Status st = f.input->open(); !st)
        return fail(ExitInvalid, QStringLiteral("--flex: %1").arg(st.errorString()));
    return std::nullopt;
}

/// Waits up to `timeout` s for the flex port to deliver samples that fit the format (they are
/// dropped; the port's clock mapping keeps what it learnt). Exit code 1 with the reason if not.
std::optional<int> waitForFlexSamples(FlexPort &f, const Transport &clock, double timeout)
{
    Transport &port = f.input->transport();
    const double end = port.now() + timeout;
    std::size_t good = 0;
    while (good < 3 && port.now() < end) {
        good += f.input->poll(&clock).size();
        port.waitUntil(port.now() + 0.01);
    }
    if (good >= 3)
        return std::nullopt;
    if (f.input->lines() == 0)
        return fail(ExitInvalid, QStringLiteral("--flex %1: no flex-sensor lines within %2 s (is it streaming? right port and --flex-baud?)")
                                     .arg(f.port)
                                     .arg(timeout));
    return fail(ExitInvalid, QStringLiteral("--flex %1: %2 lines within %3 s, %4 not matching --flex-columns %5 (last: '%6')")
                                 .arg(f.port)
                                 .arg(f.input->lines())
                                 .arg(timeout)
                                 .arg(f.input->badLines())
                                 .arg(f.columns, QString::fromLatin1(f.input->lastBadLine())));
}

std::optional<std::vector<int>> parseIds(const QString &text)
{
    std::vector<int> ids;
    for (const QString &part : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const int id = part.trimmed().toInt(&ok);
        if (!ok || id < 0 || id > sts::kMaxId)
            return std::nullopt;
        ids.push_back(id);
    }
    if (ids.empty())
        return std::nullopt;
    return ids;
}

// ---- ports ---------------------------------------------------------------------------------

int runPorts(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("List the serial ports of this machine."));
    if (auto exit = parseOrExit(p, args, {}))
        return *exit;
    QJsonArray ports;
    for (const PortInfo &i : availablePorts()) {
        QJsonObject o{{QStringLiteral("name"), i.name},
                      {QStringLiteral("port"), i.location},
                      {QStringLiteral("description"), i.description},
                      {QStringLiteral("manufacturer"), i.manufacturer}};
        if (i.vendorId >= 0)
            o.insert(QStringLiteral("vid"), QStringLiteral("%1").arg(i.vendorId, 4, 16, QLatin1Char('0')));
        if (i.productId >= 0)
            o.insert(QStringLiteral("pid"), QStringLiteral("%1").arg(i.productId, 4, 16, QLatin1Char('0')));
        if (!i.advice.isEmpty())
            o.insert(QStringLiteral("advice"), i.advice);
        ports.append(o);
    }
    printJson({{QStringLiteral("ports"), ports}});
    return ExitOk;
}

// ---- scan ----------------------------------------------------------------------------------

int runScan(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Ping IDs on the bus; list each servo with id, model and firmware."));
    addHandPortOptions(p);
    p.addOption({QStringLiteral("first"), QStringLiteral("First ID (default 0)."), QStringLiteral("ID")});
    p.addOption({QStringLiteral("last"), QStringLiteral("Last ID (default 253)."), QStringLiteral("ID")});
    p.addOption({QStringLiteral("all-bauds"), QStringLiteral("Try every Feetech baud rate (1M … 38400).")});
    if (auto exit = parseOrExit(p, args, {}))
        return *exit;
    int first = 0, last = sts::kMaxId;
    if (p.isSet(QStringLiteral("first"))) {
        auto v = intOption(p, QStringLiteral("first"), 0, sts::kMaxId);
        if (!v)
            return ExitUsage;
        first = *v;
    }
    if (p.isSet(QStringLiteral("last"))) {
        auto v = intOption(p, QStringLiteral("last"), 0, sts::kMaxId);
        if (!v)
            return ExitUsage;
        last = *v;
    }
    if (first > last)
        return fail(ExitUsage, QStringLiteral("--first %1 is after --last %2").arg(first).arg(last));

    HandSession s;
    if (auto exit = openHandSession(p, s))
        return *exit;
    std::vector<int> bauds{s.baud};
    if (p.isSet(QStringLiteral("all-bauds"))) {
        bauds.clear();
        for (int i = 0; i < sts::kBaudIndexCount; ++i)
            bauds.push_back(sts::baudForIndex(i));
    }
    QJsonArray servos;
    for (int baud : bauds) {
        if (baud != s.baud) {
            if (Status st = s.bus().transport().setBaud(baud); !st)
                return fail(ExitInvalid, st.errorString());
            s.baud = baud;
        }
        for (const ServoInfo &info : s.bus().scan(first, last, 0.003)) {
            servos.append(QJsonObject{
                {QStringLiteral("id"), info.id},
                {QStringLiteral("model"), info.model},
                {QStringLiteral("firmware"), QStringLiteral("%1.%2").arg(info.firmwareMajor).arg(info.firmwareMinor)},
                {QStringLiteral("baud"), baud},
                {QStringLiteral("st3025"), info.model == sts::kSt3025Model}});
        }
        if (s.bus().linkLost())
            return fail(ExitInvalid, QStringLiteral("%1: the link failed during the scan").arg(s.port));
    }
    printJson({{QStringLiteral("port"), s.port},
               {QStringLiteral("first"), first},
               {QStringLiteral("last"), last},
               {QStringLiteral("servos"), servos},
               {QStringLiteral("bus"), busCountersJson(s.bus().counters())}});
    return ExitOk;
}

// ---- jog -----------------------------------------------------------------------------------

int runJog(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Drive one servo to a step (torque on with goal = present first), or by a number of steps from "
        "the goal it holds (--by, read from the servo). The goal is refused if it is outside the servo's "
        "soft limits (from --design, else the encoder range 0…4095)."));
    addHandPortOptions(p);
    p.addOption({QStringLiteral("id"), QStringLiteral("Servo ID."), QStringLiteral("N")});
    p.addOption({QStringLiteral("to"), QStringLiteral("Goal step (0…4095)."), QStringLiteral("STEP")});
    p.addOption({QStringLiteral("by"), QStringLiteral("Relative move: steps from the goal the servo holds (its present "
                                                      "position when torque is off)."),
                 QStringLiteral("STEPS")});
    p.addOption({QStringLiteral("speed"), QStringLiteral("Goal speed, steps/s (0 = maximum)."), QStringLiteral("S")});
    p.addOption({QStringLiteral("acc"), QStringLiteral("Acceleration register (100 steps/s² per count, 0 = maximum)."), QStringLiteral("A")});
    p.addOption({QStringLiteral("wait"), QStringLiteral("Seconds to wait for the servo to arrive (default 2)."), QStringLiteral("S")});
    p.addOption({QStringLiteral("release"), QStringLiteral("Switch torque off after the move.")});
    addGuardOptions(p);
    if (auto exit = parseOrExit(p, args, {}))
        return *exit;
    ServoGuard guard;
    if (auto exit = guardFromOptions(p, guard))
        return *exit;
    const bool relative = p.isSet(QStringLiteral("by"));
    if (!p.isSet(QStringLiteral("id")) || p.isSet(QStringLiteral("to")) == relative)
        return fail(ExitUsage, QStringLiteral("jog needs --id N and either --to STEP or --by STEPS"));
    auto id = intOption(p, QStringLiteral("id"), 0, sts::kMaxId);
    if (!id)
        return ExitUsage;
    auto to = relative ? intOption(p, QStringLiteral("by"), -4095, 4095) : intOption(p, QStringLiteral("to"), -32767, 32767);
    if (!to)
        return ExitUsage;
    int speed = 0, acc = 0;
    double wait = 2;
    if (p.isSet(QStringLiteral("speed"))) {
        auto v = intOption(p, QStringLiteral("speed"), 0, 32767);
        if (!v)
            return ExitUsage;
        speed = *v;
    }
    if (p.isSet(QStringLiteral("acc"))) {
        auto v = intOption(p, QStringLiteral("acc"), 0, 254);
        if (!v)
            return ExitUsage;
        acc = *v;
    }
    if (p.isSet(QStringLiteral("wait"))) {
        auto v = doubleOption(p, QStringLiteral("wait"));
        if (!v)
            return ExitUsage;
        if (*v < 0 || *v > 60)
            return fail(ExitUsage, QStringLiteral("--wait: must be in [0, 60] s, got %1").arg(*v));
        wait = *v;
    }
    HandSession s;
    if (auto exit = openHandSession(p, s))
        return *exit;
    BusSession &session = *s.session;
    GuardReport guarding;
    session.setObserver(&guarding);
    session.setGuard(guard.thresholds(), guard.protection());
    BusController &bus = s.bus();
    if (Status st = relative ? Status(Ok{}) : bus.checkGoal(*id, *to); !st)
        return fail(ExitInvalid, st.errorString());
    auto before = bus.read(*id, sts::RegPresentPosition, 2);
    if (!before)
        return fail(ExitInvalid, before.errorString());
    const int from = sts::wordAt(*before, 0);
    // A servo already holding a goal keeps it (torque-on would make the present position the goal).
    auto torqueOn = bus.torqueEnabled(*id);
    if (!torqueOn)
        return fail(ExitInvalid, torqueOn.errorString());
    if (!*torqueOn || !relative)
        if (Status st = session.setTorque(*id, true); !st)
            return fail(ExitInvalid, st.errorString());
    const double start = session.busTime();
    if (relative) {
        auto jogged = session.jog(*id, *to, speed, acc);
        if (!jogged)
            return fail(ExitInvalid, jogged.errorString());
        to = jogged->goal;
    } else if (Status st = session.setGoal(*id, *to, speed, acc); !st) {
        return fail(ExitInvalid, st.errorString());
    }
    // Arrived, stalled (e.g. the finger on the palm) or still moving when --wait is over: the
    // same test as a throw's in Play. The guard watches the whole feedback block meanwhile.
    ArrivalOptions arrivalOptions;
    arrivalOptions.timeout = wait;
    ArrivalTracker arrival(arrivalOptions);
    arrival.start({*to}, start);
    int position = from;
    bool reached = false;
    while (session.busTime() - start < wait) {
        session.wait(0.01);
        auto row = session.readAndGuard({*id});
        if (!row) {
            if (session.isConnected())
                (void)session.emergencyStop();
            return fail(ExitInvalid, row.errorString());
        }
        if (session.guard().tripped(*id))
            break; // protection acted: the move is over
        const ServoSample &sample = row->servos.front();
        std::vector<int> positions;
        if (sample.ok) {
            position = sample.position;
            positions.push_back(position);
        }
        if (const auto a = arrival.observe(session.busTime(), sample.ok ? &positions : nullptr)) {
            reached = !a->stalled && !a->timedOut && std::abs(position - *to) <= arrivalOptions.tolerance;
            break;
        }
    }
    const double elapsed = session.busTime() - start;
    if (p.isSet(QStringLiteral("release")))
        (void)session.setTorque(*id, false);
    const auto cal = bus.calibration(*id);
    QJsonObject out{{QStringLiteral("port"), s.port},
                    {QStringLiteral("id"), *id},
                    {QStringLiteral("from"), from},
                    {QStringLiteral("to"), *to},
                    {QStringLiteral("position"), position},
                    {QStringLiteral("reached"), reached},
                    {QStringLiteral("time_s"), number(elapsed)},
                    {QStringLiteral("torque"), !p.isSet(QStringLiteral("release"))
                                                   && !(session.guard().tripped(*id)
                                                        && session.guard().protection().action == ProtectionAction::TorqueOff)},
                    {QStringLiteral("alarms"), guarding.alarms()},
                    {QStringLiteral("protection"), guarding.actions()}};
    if (cal)
        out.insert(QStringLiteral("theta_a"), number(cal->stepToTheta(position)));
    printJson(out);
    return ExitOk;
}

// ---- log -----------------------------------------------------------------------------------

int runLog(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Sync-read the servos at a fixed rate and write CSV (header with units, design and calibration; "
        "flushed every 50 ms)."));
    addHandPortOptions(p);
    p.addOption({QStringLiteral("rate"), QStringLiteral("Sync reads per second (default 500)."), QStringLiteral("HZ")});
    p.addOption({QStringLiteral("duration"), QStringLiteral("Seconds to log."), QStringLiteral("S")});
    p.addOption({QStringLiteral("out"), QStringLiteral("CSV file to write."), QStringLiteral("FILE.csv")});
    p.addOption({QStringLiteral("ids"), QStringLiteral("Servo IDs (default 1,2)."), QStringLiteral("LIST")});
    p.addOption({QStringLiteral("block"), QStringLiteral("position, motion (default: + speed, load) or full."), QStringLiteral("WHAT")});
    addFlexOptions(p);
    addGuardOptions(p);
    if (auto exit = parseOrExit(p, args, {}))
        return *exit;
    ServoGuard guard;
    if (auto exit = guardFromOptions(p, guard))
        return *exit;
    if (!p.isSet(QStringLiteral("duration")) || !p.isSet(QStringLiteral("out")))
        return fail(ExitUsage, QStringLiteral("log needs --duration S and --out FILE.csv"));
    LogOptions o;
    if (auto exit = positiveOption(p, QStringLiteral("rate"), 5000, QStringLiteral("Hz"), o.rate))
        return *exit;
    if (auto exit = positiveOption(p, QStringLiteral("duration"), 86400, QStringLiteral("s"), o.duration))
        return *exit;
    if (p.isSet(QStringLiteral("ids"))) {
        auto ids = parseIds(p.value(QStringLiteral("ids")));
        if (!ids)
            return fail(ExitUsage, QStringLiteral("--ids: expected IDs 0…253 separated by commas, got '%1'").arg(p.value(QStringLiteral("ids"))));
        o.ids = *ids;
    }
    if (p.isSet(QStringLiteral("block"))) {
        const QString b = p.value(QStringLiteral("block"));
        if (b == QLatin1String("position"))
            o.block = LogBlock::Position;
        else if (b == QLatin1String("motion"))
            o.block = LogBlock::Motion;
        else if (b == QLatin1String("full"))
            o.block = LogBlock::Full;
        else
            return fail(ExitUsage, QStringLiteral("--block: expected position, motion or full, got '%1'").arg(b));
    }
    FlexPort flex;
    if (auto exit = openFlexPort(p, flex))
        return *exit;
    HandSession s;
    if (auto exit = openHandSession(p, s))
        return *exit;
    BusSession &session = *s.session;
    GuardReport guarding;
    session.setObserver(&guarding);
    session.setGuard(guard.thresholds(), guard.protection());
    if (s.doc)
        session.setDesignJson(compactDesignJson(*s.doc));
    if (flex.input) {
        flex.input->setClock(&s.bus().transport());
        session.setFlexSource(flex.input.get());
    }
    if (Status st = session.startPolling(o, p.value(QStringLiteral("out"))); !st)
        return fail(ExitInvalid, st.errorString());
    const QString scheduling = session.loggingScheduling();
    while (session.polling())
        (void)session.step();
    const LogSummary sum = session.lastLogSummary().value_or(LogSummary{});
    const QJsonObject out{{QStringLiteral("port"), s.port},
                          {QStringLiteral("out"), p.value(QStringLiteral("out"))},
                          {QStringLiteral("rate_hz"), number(o.rate)},
                          {QStringLiteral("rows"), number(double(sum.rows))},
                          {QStringLiteral("samples"), number(double(sum.samples))},
                          {QStringLiteral("lost"), number(double(sum.lost))},
                          {QStringLiteral("late_ticks"), number(double(sum.lateTicks))},
                          {QStringLiteral("caught_up_ticks"), number(double(sum.caughtUpTicks))},
                          {QStringLiteral("duration_s"), number(sum.duration)},
                          {QStringLiteral("achieved_rate_hz"), number(sum.achievedRate)},
                          {QStringLiteral("max_interval_s"), number(sum.maxInterval)},
                          {QStringLiteral("scheduling"), scheduling},
                          {QStringLiteral("bus"), busCountersJson(sum.bus)},
                          {QStringLiteral("flex_lines"), number(flex.input ? double(flex.input->lines()) : 0.0)},
                          {QStringLiteral("flex_bad_lines"), number(flex.input ? double(flex.input->badLines()) : 0.0)},
                          {QStringLiteral("alarms"), guarding.alarms()},
                          {QStringLiteral("protection"), guarding.actions()}};
    if (!sum.stopReason.isEmpty()) {
        printJson(out);
        return fail(ExitInvalid, QStringLiteral("log stopped early: %1 (the CSV is complete up to there)").arg(sum.stopReason));
    }
    session.disconnectBus(); // torque off
    printJson(out);
    return ExitOk;
}

// ---- speedtest -----------------------------------------------------------------------------

/// The simulator's ground truth for the strokes the test commanded (matched by command time),
/// as means in ms: what the measured timings should recover.
QJsonObject simulatorTruthJson(const sim::SimulatedHand &hand, const std::vector<TrialTimings> &trials)
{
    const auto strokeAt = [&hand](double command) -> const sim::StrokeTruth * {
        for (const sim::StrokeTruth &st : hand.strokes())
            if (std::abs(st.commandTime - command) < 0.0005)
                return &st;
        return nullptr;
    };
    std::vector<double> latency, flexion, extension, backlash;
    for (const TrialTimings &t : trials) {
        const sim::StrokeTruth *f = strokeAt(t.flexionCommand);
        const sim::StrokeTruth *e = strokeAt(t.extensionCommand);
        if (f && f->motionStart >= 0)
            latency.push_back(f->motionStart - f->commandTime);
        if (f && f->fingerLeave >= 0 && f->fingerArrive >= 0)
            flexion.push_back(f->fingerArrive - f->fingerLeave);
        if (e && e->fingerLeave >= 0 && e->fingerArrive >= 0)
            extension.push_back(e->fingerArrive - e->fingerLeave);
        if (e && e->fingerLeave >= 0 && e->motionStart >= 0)
            backlash.push_back(e->fingerLeave - e->motionStart);
    }
    QJsonObject o;
    const auto put = [&o](const char *name, const std::vector<double> &v) {
        if (!v.empty())
            o.insert(QLatin1String(name), number(meanStd(v).mean * 1e3));
    };
    put("latency_ms", latency);
    put("flexion_ms", flexion);
    put("extension_ms", extension);
    put("backlash_ms", backlash);
    return o;
}

} // namespace

namespace {

int runSpeedTestCommand(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Fig. 9 speed test: N trials of flexion then extension; per trial the response latency, motor "
        "travel times and (with a flex sensor) limit-to-limit flexion/extension and backlash latency."));
    addHandPortOptions(p);
    p.addOption({QStringLiteral("trials"), QStringLiteral("Number of trials (default 20)."), QStringLiteral("N")});
    p.addOption({QStringLiteral("id"), QStringLiteral("Servo ID (default 1)."), QStringLiteral("N")});
    p.addOption({QStringLiteral("extension"), QStringLiteral("Extension step (default: the firmware's)."), QStringLiteral("STEP")});
    p.addOption({QStringLiteral("flexion"), QStringLiteral("Flexion step (default: the firmware's)."), QStringLiteral("STEP")});
    p.addOption({QStringLiteral("poll-rate"), QStringLiteral("Encoder polls per second (default 1000)."), QStringLiteral("HZ")});
    addFlexOptions(p);
    p.addOption({QStringLiteral("flex-timeout"), QStringLiteral("Seconds to wait for the first flex samples (default 2)."), QStringLiteral("S")});
    p.addOption({QStringLiteral("log"), QStringLiteral("Also record the test to this Dextra log (`analyze LOG --speedtest` gives the same numbers)."), QStringLiteral("FILE")});
    if (auto exit = parseOrExit(p, args, {}))
        return *exit;
    SpeedTestOptions o;
    o.logPath = p.value(QStringLiteral("log"));
    double flexTimeout = 2;
    if (auto exit = positiveOption(p, QStringLiteral("flex-timeout"), 60, QStringLiteral("s"), flexTimeout))
        return *exit;
    if (p.isSet(QStringLiteral("trials"))) {
        auto v = intOption(p, QStringLiteral("trials"), 1, 1000);
        if (!v)
            return ExitUsage;
        o.trials = *v;
    }
    if (auto exit = speedTestTargetOptions(p, o))
        return *exit;
    if (auto exit = positiveOption(p, QStringLiteral("poll-rate"), 5000, QStringLiteral("Hz"), o.pollRate))
        return *exit;
    FlexPort flex;
    if (auto exit = openFlexPort(p, flex))
        return *exit;
    HandSession s;
    if (auto exit = openHandSession(p, s))
        return *exit;
    if (flex.input) {
        // The flexion/extension times come from this sensor: it must be streaming before the
        // hand moves, and every trial must see it (requireFlex).
        if (auto exit = waitForFlexSamples(flex, s.bus().transport(), flexTimeout))
            return *exit;
        flex.input->setClock(&s.bus().transport());
        o.flexSource = flex.input.get();
        o.requireFlex = true;
        o.flexChannel = flex.twoValues ? -1 : 0;
    }
    auto r = s.session->runSpeedTest(o);
    if (!r) {
        if (s.session->isConnected())
            (void)s.session->emergencyStop();
        return fail(ExitInvalid, flex.input ? QStringLiteral("--flex %1: %2").arg(flex.port, r.errorString()) : r.errorString());
    }
    QJsonObject out = speedTestJson(*r, o.low, o.high);
    out.insert(QStringLiteral("port"), s.port);
    out.insert(QStringLiteral("id"), o.id);
    out.insert(QStringLiteral("bus"), busCountersJson(s.bus().counters()));
    if (flex.input) {
        out.insert(QStringLiteral("flex_port"), flex.port);
        out.insert(QStringLiteral("flex_lines"), number(double(flex.input->lines())));
        out.insert(QStringLiteral("flex_bad_lines"), number(double(flex.input->badLines())));
    }
    if (const sim::SimulatedHand *hand = s.simulator) {
        out.insert(QStringLiteral("simulator_latency_ms"), number(hand->trueLatency() * 1e3));
        out.insert(QStringLiteral("simulator"), simulatorTruthJson(*hand, r->trials));
    }
    printJson(out);
    return ExitOk;
}

} // namespace

void addHandPortOptions(QCommandLineParser &p)
{
    p.addOption({kPort, QStringLiteral("Serial port (e.g. /dev/ttyACM0, a dextra-sim pty) or 'sim'."), QStringLiteral("PORT")});
    p.addOption({kBaud, QStringLiteral("Baud rate (default 1000000)."), QStringLiteral("BAUD")});
    p.addOption({kEcho, QStringLiteral("The adapter echoes what it sends (echo cancel).")});
    p.addOption({kTimeout, QStringLiteral("Per-transaction timeout, ms (default 5)."), QStringLiteral("MS")});
    p.addOption({kDesign, QStringLiteral("Design file whose 'motors' calibrations give the soft limits."), QStringLiteral("FILE")});
    p.addOption({kCapture, QStringLiteral("Write every frame on the bus to this bus capture (`dextra-cli monitor FILE` shows it, "
                                          "`dextra-sim --replay FILE` replays it)."),
                 QStringLiteral("FILE")});
}

std::optional<int> openHandSession(const QCommandLineParser &p, HandSession &s, bool needDesignLimits)
{
    if (!p.isSet(kPort))
        return fail(ExitUsage, QStringLiteral("--port is required (a serial port, a dextra-sim pty, or 'sim')"));
    s.port = p.value(kPort);
    if (p.isSet(kBaud)) {
        auto b = intOption(p, kBaud, 1200, 4000000);
        if (!b)
            return ExitUsage;
        s.baud = *b;
    }
    BusOptions options;
    options.echo = p.isSet(kEcho);
    if (p.isSet(kTimeout)) {
        auto t = doubleOption(p, kTimeout);
        if (!t)
            return ExitUsage;
        if (*t < 0.5 || *t > 2000)
            return fail(ExitUsage, QStringLiteral("--timeout: must be in [0.5, 2000] ms, got %1").arg(*t));
        options.timeout = *t / 1000.0;
    }
    if (p.isSet(kDesign)) {
        int code = 0;
        s.doc = loadOrFail(p.value(kDesign), &code);
        if (!s.doc)
            return code;
    }
    // The command's one bus session; --port sim is the simulated hand on a virtual clock.
    s.session = std::make_unique<BusSession>([&s](const QString &port, int baud) -> BusLink {
        sim::MadeLink link = sim::makeLink(port, baud, SimTransport::Clock::Virtual);
        s.simulator = link.simulator;
        return BusLink{std::move(link.transport), link.flex};
    });
    s.session->setBusOptions(options);
    if (p.isSet(kCapture)) {
        s.monitor = std::make_shared<BusMonitor>(1024); // the file keeps every frame; the ring only the last
        if (Status st = s.monitor->startCapture(p.value(kCapture)); !st)
            return fail(ExitInvalid, QStringLiteral("--capture: %1").arg(st.errorString()));
        s.monitor->setEchoCancel(options.echo);
        s.session->setMonitor(s.monitor);
        // The subcommand sent the requests: "dextra-cli jog", "dextra-cli log", …
        s.session->setRequestSource(commandName());
    }
    if (needDesignLimits) // the hand's two motors: the design's, else the built hand's defaults
        s.session->setCalibrations(handMotors(s.doc.value_or(DesignDocument{})));
    if (Status st = s.session->connectBus(s.port, s.baud); !st)
        return fail(ExitInvalid, st.errorString());
    return std::nullopt;
}


std::vector<Command> handCommands()
{
    return {
        {QStringLiteral("ports"), QStringLiteral("List serial ports"), runPorts},
        {QStringLiteral("scan"), QStringLiteral("Find servos on the bus (id, model, firmware)"), runScan},
        {QStringLiteral("jog"), QStringLiteral("Drive one servo to a step within its soft limits"), runJog},
        {QStringLiteral("log"), QStringLiteral("Log encoder (and flex) data to CSV at a fixed rate"), runLog},
        {QStringLiteral("speedtest"), QStringLiteral("Fig. 9 speed test: latency, flexion, extension timings"), runSpeedTestCommand},
    };
}

} // namespace dextra::cli
