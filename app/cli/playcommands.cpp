// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli play: the rock-paper-scissors demonstrator as a headless kiosk.
// Predictions from UDP, the keyboard (stdin) or a replayed log drive the hand (the servo bus,
// the simulated hand, or the published gesture firmware); a JSON summary goes to stdout.
#include "cli.h"
#include "json.h"
#include "options.h"
#include "guardoptions.h"

#include "dextra/bus/handconnection.h"
#include "dextra/sim/link.h"
#include "dextra/bus/transport.h"
#include "dextra/play/keyinput.h"
#include "dextra/play/playsession.h"
#include "dextra/play/predictionrecorder.h"
#include "dextra/play/replayinput.h"
#include "dextra/play/udpinput.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QSocketNotifier>
#include <QTimer>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <unistd.h>

namespace dextra::cli {

namespace {

using namespace dextra::play;

std::atomic_bool s_interrupted{false};

extern "C" void onSignal(int)
{
    s_interrupted = true;
}

int runPlay(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Play rock-paper-scissors: predictions in, the hand's answer out (paper Fig. 2: majority vote "
        "over the last predictions, then tie or beat). Prints a JSON summary (throws, score, latency) at "
        "the end: after --duration, at the end of a replay or of stdin (keys), or on SIGINT/SIGTERM.\n"
        "UDP message: {\"symbol\":\"rock\",\"confidence\":0.93,\"t\":12345} or \"rock 0.93 12345\".\n"
        "Replay log: one '<time_ms> <message>' per line, '#' comments."));
    p.addOption({QStringLiteral("input"), QStringLiteral("udp:PORT, keys (R/P/S on stdin, q quits) or replay:FILE."), QStringLiteral("SRC")});
    p.addOption({QStringLiteral("output"), QStringLiteral("sim, a servo-bus serial port, or gesture:PORT (the ESP32 firmware, 115200 baud)."), QStringLiteral("DST")});
    p.addOption({QStringLiteral("design"), QStringLiteral("Design file: stroke and motor calibrations (soft limits) for the bus/sim."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("theta0"), QStringLiteral("Start angle θ_A0 of the stroke (rad; default: the design's theta_a0, else its optimum)."), QStringLiteral("RAD")});
    p.addOption({QStringLiteral("duration"), QStringLiteral("Seconds to run (default: until the input ends or a signal)."), QStringLiteral("S")});
    p.addOption({QStringLiteral("log"), QStringLiteral("Latency CSV, one line per throw, flushed as it goes."), QStringLiteral("FILE.csv")});
    p.addOption({QStringLiteral("record"), QStringLiteral("Write every valid prediction to a replay log (for --input replay:FILE later)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("policy"), QStringLiteral("beat, tie, tie-or-beat (default) or random."), QStringLiteral("P")});
    p.addOption({QStringLiteral("beat-probability"), QStringLiteral("tie-or-beat: probability of beating (default 0.5)."), QStringLiteral("X")});
    p.addOption({QStringLiteral("window"), QStringLiteral("Vote window length (default 5)."), QStringLiteral("N")});
    p.addOption({QStringLiteral("rule"), QStringLiteral("plurality (default; ties go to the latest) or absolute (> half)."), QStringLiteral("R")});
    p.addOption({QStringLiteral("hold-off"), QStringLiteral("Minimum time between throws, ms (default 250)."), QStringLiteral("MS")});
    p.addOption({QStringLiteral("min-confidence"), QStringLiteral("Ignore predictions below this confidence (default 0)."), QStringLiteral("X")});
    p.addOption({QStringLiteral("seed"), QStringLiteral("Policy RNG seed (default 1)."), QStringLiteral("N")});
    p.addOption({QStringLiteral("bind"), QStringLiteral("UDP address to listen on (default 0.0.0.0)."), QStringLiteral("ADDR")});
    p.addOption({QStringLiteral("replay-speed"), QStringLiteral("Replay speed factor (default 1; 0 = as fast as possible)."), QStringLiteral("X")});
    p.addOption({QStringLiteral("baud"), QStringLiteral("Servo-bus baud rate (default 1000000)."), QStringLiteral("BAUD")});
    addGuardOptions(p);
    if (auto exit = parseOrExit(p, args, {}))
        return *exit;
    if (!p.isSet(QStringLiteral("input")) || !p.isSet(QStringLiteral("output")))
        return fail(ExitUsage, QStringLiteral("play needs --input udp:PORT|keys|replay:FILE and --output sim|PORT|gesture:PORT"));
    ServoGuard guard; // the settings; the bus thread runs its own copy
    if (auto exit = guardFromOptions(p, guard))
        return *exit;

    // ---- game options --------------------------------------------------------------------
    GameOptions game;
    if (p.isSet(QStringLiteral("policy"))) {
        auto v = policyFromName(p.value(QStringLiteral("policy")));
        if (!v)
            return fail(ExitUsage, QStringLiteral("--policy: expected beat, tie, tie-or-beat or random, got '%1'").arg(p.value(QStringLiteral("policy"))));
        game.policy = *v;
    }
    if (p.isSet(QStringLiteral("rule"))) {
        auto v = majorityRuleFromName(p.value(QStringLiteral("rule")));
        if (!v)
            return fail(ExitUsage, QStringLiteral("--rule: expected plurality or absolute, got '%1'").arg(p.value(QStringLiteral("rule"))));
        game.rule = *v;
    }
    if (p.isSet(QStringLiteral("window"))) {
        auto v = intOption(p, QStringLiteral("window"), VoteWindow::kMinLength, VoteWindow::kMaxLength);
        if (!v)
            return ExitUsage;
        game.window = *v;
    }
    if (p.isSet(QStringLiteral("seed"))) {
        auto v = intOption(p, QStringLiteral("seed"), 0, 2147483647);
        if (!v)
            return ExitUsage;
        game.seed = std::uint32_t(*v);
    }
    const auto rangeOption = [&p](const QString &name, double lo, double hi, double *field, double scale = 1.0) -> std::optional<int> {
        if (!p.isSet(name))
            return std::nullopt;
        auto v = doubleOption(p, name);
        if (!v)
            return ExitUsage;
        if (*v < lo || *v > hi)
            return fail(ExitUsage, QStringLiteral("--%1: must be in [%2, %3], got %4").arg(name).arg(lo).arg(hi).arg(*v));
        *field = *v * scale;
        return std::nullopt;
    };
    if (auto e = rangeOption(QStringLiteral("beat-probability"), 0, 1, &game.beatProbability))
        return *e;
    if (auto e = rangeOption(QStringLiteral("hold-off"), 0, 10000, &game.holdOff, 1e-3))
        return *e;
    if (auto e = rangeOption(QStringLiteral("min-confidence"), 0, 1, &game.minConfidence))
        return *e;
    double duration = 0;
    if (auto e = rangeOption(QStringLiteral("duration"), 0.001, 7 * 86400, &duration))
        return *e;
    double replaySpeed = 1;
    if (auto e = rangeOption(QStringLiteral("replay-speed"), 0, 1000, &replaySpeed))
        return *e;
    std::optional<double> theta0;
    if (p.isSet(QStringLiteral("theta0"))) {
        auto v = doubleOption(p, QStringLiteral("theta0"));
        if (!v)
            return ExitUsage;
        theta0 = *v;
    }
    int baud = 1000000;
    if (p.isSet(QStringLiteral("baud"))) {
        auto v = intOption(p, QStringLiteral("baud"), 1200, 4000000);
        if (!v)
            return ExitUsage;
        baud = *v;
    }

    // ---- input -----------------------------------------------------------------------------
    const QString input = p.value(QStringLiteral("input"));
    std::unique_ptr<PredictionInput> in;
    KeyPredictionInput *keys = nullptr;
    if (input.startsWith(QLatin1String("udp:"))) {
        bool ok = false;
        const int port = input.mid(4).toInt(&ok);
        if (!ok || port < 0 || port > 65535)
            return fail(ExitUsage, QStringLiteral("--input udp:PORT: PORT must be in [0, 65535], got '%1'").arg(input.mid(4)));
        QHostAddress address(QHostAddress::Any);
        if (p.isSet(QStringLiteral("bind")) && !address.setAddress(p.value(QStringLiteral("bind"))))
            return fail(ExitUsage, QStringLiteral("--bind: '%1' is not an IP address").arg(p.value(QStringLiteral("bind"))));
        in = std::make_unique<UdpPredictionInput>(quint16(port), address);
    } else if (input == QLatin1String("keys")) {
        auto k = std::make_unique<KeyPredictionInput>();
        k->setBurst(game.window);
        keys = k.get();
        in = std::move(k);
    } else if (input.startsWith(QLatin1String("replay:"))) {
        auto log = loadReplayLog(input.mid(7));
        if (!log)
            return fail(ExitInvalid, log.errorString());
        auto r = std::make_unique<ReplayPredictionInput>(std::move(log).value(), input.mid(7));
        r->setSpeed(replaySpeed);
        in = std::move(r);
    } else {
        return fail(ExitUsage, QStringLiteral("--input: expected udp:PORT, keys or replay:FILE, got '%1'").arg(input));
    }

    // ---- output ----------------------------------------------------------------------------
    const QString output = p.value(QStringLiteral("output"));
    GuardReport guarding; // what the guard raised and did (filled in the main thread)
    std::unique_ptr<HandConnection> connection; // outlives the session and its output (declared first)
    std::unique_ptr<HandOutput> out;
    std::optional<OperatingPoint> positions;
    if (output.startsWith(QLatin1String("gesture:"))) {
        if (output.size() <= 8)
            return fail(ExitUsage, QStringLiteral("--output gesture:PORT: the port is missing"));
        out = std::make_unique<GestureOutput>(output.mid(8));
    } else {
        if (output.isEmpty())
            return fail(ExitUsage, QStringLiteral("--output: expected sim, a serial port or gesture:PORT"));
        DesignDocument doc;
        if (p.isSet(QStringLiteral("design"))) {
            int code = 0;
            auto d = loadOrFail(p.value(QStringLiteral("design")), &code);
            if (!d)
                return code;
            doc = *d;
        }
        OperatingPointOverrides overrides;
        overrides.thetaA0 = theta0;
        auto pos = operatingPoint(doc, overrides);
        if (!pos)
            return fail(ExitInvalid, pos.errorString());
        positions = *pos;
        // The kiosk owns the hand through the same connection object as the GUI (the bus in
        // its own thread); its simulated hand runs in real time, like the hardware.
        connection = std::make_unique<HandConnection>(sim::linkFactory(SimTransport::Clock::RealTime));
        if (Status s = connection->connectAndWait(output, baud, 10.0); !s)
            return fail(ExitInvalid, s.errorString());
        const std::vector<MotorCalibration> limits = positions->motors;
        auto silent = std::make_shared<QString>();
        std::vector<int> ids;
        for (const MotorPoses &m : positions->poses)
            ids.push_back(m.id);
        const QString where = connection->description();
        // The soft limits go to the bus first; then every motor must answer.
        const bool answered = connection->call(BusPriority::Safety, [limits, ids, silent, where](BusSession &w) {
            w.setCalibrations(limits);
            for (int id : ids)
                if (Status s = w.transact([id](BusController &bus) { return bus.ping(id); }); !s) {
                    *silent = QStringLiteral("%1: servo %2 does not answer (%3)").arg(where).arg(id).arg(s.errorString());
                    return;
                }
        }, 10.0);
        if (!answered || !silent->isEmpty())
            return fail(ExitInvalid, answered ? *silent : QStringLiteral("%1: the bus did not answer").arg(where));
        // Unattended for hours: the same guard as the GUI's, on a health read every 0.2 s (the
        // kiosk does not log), its alarms and actions on stderr and in the summary.
        const HealthThresholds thresholds = guard.thresholds();
        const ProtectionOptions protection = guard.protection();
        const std::vector<int> watched = ids;
        connection->submit(BusPriority::Safety, [thresholds, protection, watched](BusSession &w) {
            w.setGuard(thresholds, protection);
            w.watchHealth(watched, 0.2);
        }, QStringLiteral("play"));
        QObject::connect(connection->worker(), &BusWorker::alarmRaised, connection.get(),
                         [&guarding](const Alarm &a) { guarding.alarm(a); });
        QObject::connect(connection->worker(), &BusWorker::guardActed, connection.get(),
                         [&guarding](const dextra::GuardReport &r) { guarding.action(r); });
        out = std::make_unique<ConnectionHandOutput>(*connection, *positions, BusOutputOptions{}, /*reconnect=*/true);
    }

    PlaySession session;
    if (Status s = session.setGameOptions(game); !s)
        return fail(ExitUsage, s.errorString());
    session.setOutput(std::move(out));
    session.addInput(in.get());
    if (p.isSet(QStringLiteral("log"))) {
        const QStringList comments{QStringLiteral("input: %1").arg(input), QStringLiteral("output: %1").arg(output),
                                   QStringLiteral("policy: %1, window %2 (%3), hold-off %4 ms")
                                       .arg(policyName(game.policy)).arg(game.window)
                                       .arg(majorityRuleName(game.rule)).arg(game.holdOff * 1e3)};
        if (Status s = session.openLatencyLog(p.value(QStringLiteral("log")), comments); !s)
            return fail(ExitInvalid, s.errorString());
    }
    PredictionRecorder recorder;
    if (p.isSet(QStringLiteral("record"))) {
        if (Status s = recorder.open(p.value(QStringLiteral("record"))); !s)
            return fail(ExitInvalid, s.errorString());
        QObject::connect(&session, &PlaySession::predictionAccepted, [&recorder](const Prediction &pr) {
            if (!recorder.isOpen())
                return;
            if (Status s = recorder.record(pr); !s) {
                warn(s.errorString());
                recorder.close();
            }
        });
    }
    QObject::connect(&session, &PlaySession::errorOccurred, [](const QString &m) {
        warn(m);
    });
    if (Status s = session.start(); !s) {
        session.stop();
        return fail(ExitInvalid, s.errorString());
    }

    // ---- run -------------------------------------------------------------------------------
    QEventLoop loop;
    bool inputEnded = false;
    QElapsedTimer clock;
    clock.start();
    QTimer watchdog;
    const auto finishWhenIdle = [&] {
        // The input is done: let a deferred throw happen and the last throw arrive (bounded by
        // the hold-off and the output's arrival timeout).
        if (!session.throwInFlight() && !session.engine().holdOffEnds())
            loop.quit();
    };
    QObject::connect(&watchdog, &QTimer::timeout, [&] {
        if (s_interrupted || (duration > 0 && clock.nsecsElapsed() * 1e-9 >= duration))
            loop.quit();
        else if (inputEnded)
            finishWhenIdle();
    });
    watchdog.start(10);
    QObject::connect(in.get(), &PredictionInput::finished, [&](const QString &) { inputEnded = true; });
    std::unique_ptr<QSocketNotifier> stdinNotifier;
    if (keys) {
        stdinNotifier = std::make_unique<QSocketNotifier>(STDIN_FILENO, QSocketNotifier::Read);
        QObject::connect(stdinNotifier.get(), &QSocketNotifier::activated, [&] {
            char buffer[256];
            const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof buffer);
            if (n <= 0) {
                stdinNotifier->setEnabled(false);
                inputEnded = true;
                return;
            }
            for (ssize_t i = 0; i < n; ++i) {
                const char c = buffer[i];
                if (c == 'q' || c == 'Q') {
                    inputEnded = true;
                    stdinNotifier->setEnabled(false);
                    return;
                }
                if (c == '\n' || c == '\r' || c == ' ')
                    continue;
                keys->press(QLatin1Char(c));
            }
        });
    }
    s_interrupted = false;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    loop.exec();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    const double elapsed = clock.nsecsElapsed() * 1e-9;
    const QString inputDescription = in->description();
    const QString outputDescription = session.output() ? session.output()->description() : QString();
    const QString outputKind = session.output() ? session.output()->kind() : QString();
    session.stop();

    // ---- summary ---------------------------------------------------------------------------
    const GameEngine &g = session.engine();
    QJsonArray history;
    for (const ThrowLatency &l : session.latencies()) {
        QJsonObject o{{QStringLiteral("throw"), number(double(l.throwIndex))},
                      {QStringLiteral("human"), symbolName(l.human)},
                      {QStringLiteral("hand"), symbolName(l.hand)},
                      {QStringLiteral("outcome"), outcomeName(l.outcome)},
                      {QStringLiteral("sent"), l.sent}};
        if (l.sent)
            o.insert(QStringLiteral("to_command_ms"), number(l.toCommand * 1e3));
        if (l.toArrival)
            o.insert(QStringLiteral("to_arrival_ms"), number(*l.toArrival * 1e3));
        if (!l.error.isEmpty())
            o.insert(QStringLiteral("error"), l.error);
        history.append(o);
        if (history.size() >= 200)
            break;
    }
    QJsonArray hist;
    for (int c : histogram(session.totalLatency().samples(), 0.005, 60))
        hist.append(c);
    InputCounters ic = in->counters();
    QJsonObject predictions = inputCountersJson(ic);
    predictions.insert(QStringLiteral("low_confidence"), number(double(g.counters().lowConfidence)));
    predictions.insert(QStringLiteral("held_off"), number(double(g.counters().heldOff)));
    QJsonObject summary{
        {QStringLiteral("input"), inputDescription},
        {QStringLiteral("output"), outputDescription},
        {QStringLiteral("output_kind"), outputKind},
        {QStringLiteral("duration_s"), number(elapsed)},
        {QStringLiteral("policy"), policyName(game.policy)},
        {QStringLiteral("window"), game.window},
        {QStringLiteral("rule"), majorityRuleName(game.rule)},
        {QStringLiteral("hold_off_ms"), number(game.holdOff * 1e3)},
        {QStringLiteral("throws"), g.score().throws()},
        {QStringLiteral("score"), QJsonObject{{QStringLiteral("hand"), g.score().handWins},
                                              {QStringLiteral("tie"), g.score().ties},
                                              {QStringLiteral("human"), g.score().humanWins}}},
        {QStringLiteral("predictions"), predictions},
        {QStringLiteral("latency"), QJsonObject{{QStringLiteral("to_command"), latencyStatsJson(session.commandLatency())},
                                                {QStringLiteral("to_arrival"), latencyStatsJson(session.arrivalLatency())},
                                                {QStringLiteral("total"), latencyStatsJson(session.totalLatency())}}},
        {QStringLiteral("histogram"), QJsonObject{{QStringLiteral("of"), QStringLiteral("total")},
                                                  {QStringLiteral("bin_ms"), 5},
                                                  {QStringLiteral("counts"), hist}}},
        {QStringLiteral("output_errors"), number(double(session.outputErrors()))},
        {QStringLiteral("reconnects"), number(double(session.reconnects()))},
        {QStringLiteral("history"), history}};
    if (connection) {
        summary.insert(QStringLiteral("alarms"), guarding.alarms());
        summary.insert(QStringLiteral("protection"), guarding.actions());
    }
    if (positions) {
        QJsonArray motors;
        for (const MotorPoses &m : positions->poses)
            motors.append(QJsonObject{{QStringLiteral("id"), m.id},
                                      {QStringLiteral("extension"), m.extension},
                                      {QStringLiteral("flexion"), m.flexion}});
        summary.insert(QStringLiteral("positions"),
                       QJsonObject{{QStringLiteral("theta_a0"), number(positions->stroke.thetaA0)},
                                   {QStringLiteral("delta_theta_a"), number(positions->stroke.deltaThetaA)},
                                   {QStringLiteral("over_flex"), number(positions->overFlex)},
                                   {QStringLiteral("optimum"), positions->optimum},
                                   {QStringLiteral("motors"), motors}});
    }
    if (p.isSet(QStringLiteral("record")))
        summary.insert(QStringLiteral("recorded"), number(double(recorder.lines())));
    if (p.isSet(QStringLiteral("log")))
        summary.insert(QStringLiteral("log"), p.value(QStringLiteral("log")));
    printJson(summary);
    return ExitOk;
}

} // namespace

std::vector<Command> playCommands()
{
    return {{QStringLiteral("play"), QStringLiteral("Rock-paper-scissors kiosk: predictions in, the hand's answer out"), runPlay}};
}

} // namespace dextra::cli
