// SPDX-License-Identifier: GPL-3.0-or-later
// Sync-read polling of both servos against dextra-sim over a pseudo-terminal, through the
// real QSerialPort path. Not a test: the figures depend on the machine.
//   bench_syncread [--seconds S] [--rate HZ] [--block position|motion|full] [--phase burst|logger|both|shared]
// --phase shared: the GUI's path instead, one HandConnection (the bus thread) logging at the
// rate, first alone, then while Play throws rock / paper every 300 ms through the same link
// (ConnectionHandOutput in a PlaySession-like loop: show, then encoder polls until arrival),
// then the same with the bus monitor recording every frame. The protection guard runs as in
// the GUI (with a block that lacks temperature, it adds a health read every 0.2 s);
// --no-protection turns it off, to measure what it costs.
#include "percentile.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/datalogger.h"
#include "dextra/bus/handconnection.h"
#include "dextra/bus/realtime.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/play/game.h"
#include "dextra/play/handoutput.h"
#include "simlinks.h"
#include "simprocess.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace dextra;

namespace {

/// The logger on the shared connection for `seconds`, with Play throwing every 300 ms if `throws`.
bool g_protection = true;

int sharedRun(const QString &pty, double rate, double seconds, LogBlock block, bool throws, bool monitored)
{
    test::SimLinks links;
    HandConnection hand(links.factory());
    if (!g_protection) {
        ProtectionOptions off;
        off.enabled = false;
        hand.submit(BusPriority::Safety, [off](BusSession &w) { w.setGuard({}, off); });
    }
    std::shared_ptr<BusMonitor> monitor;
    if (monitored)
        monitor = hand.startMonitor();
    if (Status s = hand.connectAndWait(pty, 1000000, 10); !s) {
        std::fprintf(stderr, "bench_syncread: %s\n", qPrintable(s.errorString()));
        return 1;
    }
    const std::vector<MotorCalibration> cals = handMotors(DesignDocument{});
    hand.submit(BusPriority::Safety, [cals](BusSession &w) { w.setCalibrations(cals); });
    std::uint64_t rows = 0, samples = 0, lost = 0;
    double first = -1, last = 0;
    QObject::connect(hand.worker(), &BusWorker::samples, [&](const QList<LogRow> &batch) {
        for (const LogRow &r : batch) {
            if (first < 0)
                first = r.time;
            last = r.time;
            ++rows;
            for (const ServoSample &s : r.servos) {
                ++samples;
                lost += s.ok ? 0 : 1;
            }
        }
    });
    LogOptions logging;
    logging.rate = rate;
    logging.block = block;
    hand.submit(BusPriority::Logging, [logging](BusSession &w) { (void)w.startPolling(logging); });

    auto positions = operatingPoint(DesignDocument{});
    play::ConnectionHandOutput out(hand, *positions);
    std::vector<double> toCommand, toArrival;
    int shown = 0, arrived = 0, timedOut = 0, errors = 0;
    bool inFlight = false;
    QTimer thrower, poller;
    if (throws) {
        if (Status s = out.open(); !s) {
            std::fprintf(stderr, "bench_syncread: %s\n", qPrintable(s.errorString()));
            return 1;
        }
        QObject::connect(&thrower, &QTimer::timeout, [&] {
            if (inFlight)
                ++timedOut; // superseded before it arrived
            if (Status s = out.show(shown++ % 2 ? play::Symbol::Paper : play::Symbol::Rock); !s) {
                ++errors;
                return;
            }
            inFlight = true;
            poller.start(1);
        });
        QObject::connect(&poller, &QTimer::timeout, [&] {
            auto r = out.poll();
            if (!r) {
                ++errors;
                inFlight = false;
                poller.stop();
                return;
            }
            if (!*r)
                return;
            inFlight = false;
            poller.stop();
            if (const auto d = out.commandDelay())
                toCommand.push_back(*d);
            if ((*r)->timedOut) {
                ++timedOut;
            } else if (!(*r)->noMotion) {
                ++arrived;
                toArrival.push_back((*r)->time - out.lastCommandTime());
            }
        });
        thrower.start(300);
    }
    QEventLoop loop;
    QTimer::singleShot(int(seconds * 1000), &loop, &QEventLoop::quit);
    loop.exec();
    thrower.stop();
    poller.stop();
    out.close();
    hand.call(BusPriority::Logging, [](BusSession &w) { w.stopPolling(); }, 10);
    QCoreApplication::processEvents(); // the last batch of samples
    const double span = last - first;
    const double expected = span * rate;
    if (monitor)
        std::printf("bus monitor: %llu frames seen, %zu in its ring\n", (unsigned long long)monitor->seen(),
                    monitor->framesAfter(0).size());
    std::printf("shared connection%s, logger at %.0f Hz for %.1f s%s: %llu rows (%.1f Hz, %.2f %% of the ticks), "
                "%llu of %llu samples lost (%.3f %%)\n",
                monitored ? " with the bus monitor on" : "", rate, span, throws ? " with Play throwing every 300 ms" : " alone", (unsigned long long)rows,
                span > 0 ? double(rows) / span : 0.0, expected > 0 ? 100.0 * double(rows) / (expected + 1) : 0.0,
                (unsigned long long)lost, (unsigned long long)samples,
                samples ? 100.0 * double(lost) / double(samples) : 0.0);
    if (throws)
        std::printf("  Play: %d throws, %d arrived, %d timed out or superseded, %d errors; show -> goals on the bus "
                    "p50 %.2f ms, p95 %.2f ms, max %.2f ms; command -> at target p50 %.1f ms, p95 %.1f ms\n",
                    shown, arrived, timedOut, errors, percentile(toCommand, 0.5) * 1e3, percentile(toCommand, 0.95) * 1e3,
                    percentile(toCommand, 1.0) * 1e3, percentile(toArrival, 0.5) * 1e3, percentile(toArrival, 0.95) * 1e3);
    return 0;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser p;
    p.addHelpOption();
    p.addOption({QStringLiteral("seconds"), QStringLiteral("Duration of each phase (default 10)."), QStringLiteral("S"), QStringLiteral("10")});
    p.addOption({QStringLiteral("rate"), QStringLiteral("Fixed logger rate (default 1000)."), QStringLiteral("HZ"), QStringLiteral("1000")});
    p.addOption({QStringLiteral("phase"), QStringLiteral("burst, logger, both (default) or shared."), QStringLiteral("WHICH"), QStringLiteral("both")});
    p.addOption({QStringLiteral("block"), QStringLiteral("position (default), motion or full."), QStringLiteral("WHAT"), QStringLiteral("position")});
    p.addOption({QStringLiteral("no-protection"), QStringLiteral("--phase shared: the protection guard off (no health reads).")});
    p.process(app);
    g_protection = !p.isSet(QStringLiteral("no-protection"));
    const double seconds = p.value(QStringLiteral("seconds")).toDouble();
    const double rate = p.value(QStringLiteral("rate")).toDouble();
    const QString blockName = p.value(QStringLiteral("block"));
    const LogBlock block = blockName == QLatin1String("full") ? LogBlock::Full
                           : blockName == QLatin1String("motion") ? LogBlock::Motion : LogBlock::Position;
    const int length = block == LogBlock::Full ? 15 : block == LogBlock::Motion ? 6 : 2;

    // Wire time at 1 Mbaud: request FF FF FE 06 82 addr len 1 2 chk = 10 bytes, two replies
    // of len + 6 bytes each; 10 µs per byte. Turnaround ≈ 70 µs per servo (docs/protocol.md §7.1).
    const int bytes = 10 + 2 * (length + 6);
    const double wire = sts::wireTimeMicros(bytes);
    std::printf("wire time of one 2-servo sync read of %d bytes/servo: %d bytes = %.0f us -> %.0f Hz; "
                "with 2 x 70 us turnaround %.0f us -> %.0f Hz\n",
                length, bytes, wire, 1e6 / wire, wire + 140, 1e6 / (wire + 140));

    const Status realtime = RealtimeScheduling::request();
    std::printf("scheduling: %s\n", realtime ? qPrintable(RealtimeScheduling::describe()) : qPrintable(realtime.errorString()));
    SimProcess sim;
    if (sim.path().isEmpty()) {
        std::fprintf(stderr, "bench_syncread: dextra-sim did not start\n");
        return 1;
    }
    const QString phase = p.value(QStringLiteral("phase"));
    if (phase == QLatin1String("shared")) {
        if (int r = sharedRun(sim.path(), rate, seconds, block, false, false))
            return r;
        if (int r = sharedRun(sim.path(), rate, seconds, block, true, false))
            return r;
        return sharedRun(sim.path(), rate, seconds, block, true, true);
    }
    SerialTransport port(PortSettings{sim.path(), 1000000});
    if (Status s = port.open(); !s) {
        std::fprintf(stderr, "bench_syncread: %s\n", qPrintable(s.errorString()));
        return 1;
    }
    BusOptions options;
    options.timeout = 0.005;
    BusController bus(port, options);

    // Phase 1: back to back, as fast as the path allows.
    std::vector<double> latency;
    std::uint64_t lost = 0;
    const double start = port.now();
    while (phase != QLatin1String("logger") && port.now() - start < seconds) {
        const double t0 = port.now();
        auto r = bus.syncRead(sts::kFeedbackAddress, length, {1, 2});
        if (!r) {
            std::fprintf(stderr, "bench_syncread: %s\n", qPrintable(r.errorString()));
            return 1;
        }
        latency.push_back(port.now() - t0);
        for (const SyncReadItem &i : *r)
            lost += i.ok ? 0 : 1;
    }
    const double elapsed = port.now() - start;
    std::sort(latency.begin(), latency.end());
    const auto pct = [&](double q) { return latency[std::size_t(q * double(latency.size() - 1))] * 1e3; };
    if (!latency.empty())
        std::printf("back-to-back: %zu sync reads in %.2f s = %.0f Hz; lost samples %llu; round trip p50 %.3f ms, "
                "p99 %.3f ms, max %.3f ms\n",
                latency.size(), elapsed, double(latency.size()) / elapsed, (unsigned long long)lost, pct(0.5),
                pct(0.99), latency.back() * 1e3);

    if (phase == QLatin1String("burst"))
        return 0;
    // Phase 2: the logger at a fixed rate (no CSV).
    bus.resetCounters();
    LogOptions o;
    o.rate = rate;
    o.duration = seconds;
    o.block = block;
    DataLogger logger(bus, o);
    const LogSummary s = logger.run();
    std::printf("logger at %.0f Hz for %.1f s: %llu rows, %llu lost samples, %llu skipped ticks, %llu caught up, "
                "achieved %.1f Hz, max interval %.3f ms; bus stalls %llu, late replies %llu, timeouts %llu%s%s\n",
                rate, s.duration, (unsigned long long)s.rows, (unsigned long long)s.lost,
                (unsigned long long)s.lateTicks, (unsigned long long)s.caughtUpTicks, s.achievedRate,
                s.maxInterval * 1e3, (unsigned long long)bus.counters().stalls,
                (unsigned long long)bus.counters().lateReplies,
                (unsigned long long)bus.counters().timeouts,
                s.stopReason.isEmpty() ? "" : ", stopped: ", qPrintable(s.stopReason));
    return 0;
}
