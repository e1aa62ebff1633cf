// SPDX-License-Identifier: GPL-3.0-or-later
// Bus integrity under injected faults, in-process on the virtual clock (deterministic per
// seed). Not a test: long counts. Two measurements:
//  1. wrong values: sync-read a static simulated hand N times per seed and block size and
//     compare every accepted frame with the simulator's registers at that moment;
//  2. log rate: the DataLogger at --rate for --seconds, rows and intact samples against what
//     the channel's own losses allow (a sample needs its request and its reply intact).
//   bench_busfaults [--reads N] [--seeds 1,2,3] [--blocks 2,6,15] [--corrupt P] [--drop P]
//                   [--rate HZ] [--seconds S]
#include "dextra/sim/simtransport.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/controltable.h"
#include "dextra/bus/datalogger.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/bus/transport.h"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <cmath>
#include <cstdio>

using namespace dextra;

namespace {

std::vector<int> intList(const QString &text)
{
    std::vector<int> out;
    for (const QString &s : text.split(QLatin1Char(','), Qt::SkipEmptyParts))
        out.push_back(s.toInt());
    return out;
}

SimTransport makeSim(std::uint32_t seed, double corrupt, double drop)
{
    sim::HandConfig config = sim::HandConfig::builtHand();
    config.seed = seed;
    config.faults.corruptRate = corrupt;
    config.faults.dropRate = drop;
    return SimTransport(config);
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser p;
    p.addHelpOption();
    p.addOption({QStringLiteral("reads"), QStringLiteral("Sync reads per seed and block (default 1000000)."), QStringLiteral("N"), QStringLiteral("1000000")});
    p.addOption({QStringLiteral("seeds"), QStringLiteral("Simulator seeds (default 1,2,3)."), QStringLiteral("LIST"), QStringLiteral("1,2,3")});
    p.addOption({QStringLiteral("blocks"), QStringLiteral("Block sizes in bytes at 56 (default 2,6,15)."), QStringLiteral("LIST"), QStringLiteral("2,6,15")});
    p.addOption({QStringLiteral("corrupt"), QStringLiteral("Byte corruption probability (default 0.01)."), QStringLiteral("P"), QStringLiteral("0.01")});
    p.addOption({QStringLiteral("drop"), QStringLiteral("Byte loss probability (default 0.01)."), QStringLiteral("P"), QStringLiteral("0.01")});
    p.addOption({QStringLiteral("rate"), QStringLiteral("Logger rate for the rate figure (default 500; 0 skips it)."), QStringLiteral("HZ"), QStringLiteral("500")});
    p.addOption({QStringLiteral("seconds"), QStringLiteral("Logger duration per seed (default 60)."), QStringLiteral("S"), QStringLiteral("60")});
    p.addOption({QStringLiteral("histogram"), QStringLiteral("Print the bus time per read.")});
    p.addOption({QStringLiteral("verbose"), QStringLiteral("Print every wrong frame accepted.")});
    p.process(app);
    const long reads = p.value(QStringLiteral("reads")).toLong();
    const std::vector<int> seeds = intList(p.value(QStringLiteral("seeds")));
    const std::vector<int> blocks = intList(p.value(QStringLiteral("blocks")));
    const double corrupt = p.value(QStringLiteral("corrupt")).toDouble();
    const double drop = p.value(QStringLiteral("drop")).toDouble();
    const double rate = p.value(QStringLiteral("rate")).toDouble();
    const double seconds = p.value(QStringLiteral("seconds")).toDouble();
    const std::vector<int> ids{1, 2};

    std::printf("faults: %.4f corrupted + %.4f dropped bytes, both directions\n", corrupt, drop);
    std::printf("block | seed | reads | accepted | lost | wrong position | wrong other bytes | implausible | unconfirmed | overlap\n");
    std::uint64_t totalWrong = 0;
    for (int length : blocks) {
        for (int seed : seeds) {
            SimTransport sim = makeSim(std::uint32_t(seed), corrupt, drop);
            (void)sim.open();
            BusController bus(sim);
            sim::SimulatedHand &hand = *sim.simulator();
            std::uint64_t accepted = 0, lost = 0, wrongPosition = 0, wrongOther = 0;
            std::vector<int> histogram(12, 0); // per read, by 0.5 ms of bus time
            for (long i = 0; i < reads; ++i) {
                const double t0 = sim.now();
                auto r = bus.syncRead(sts::kFeedbackAddress, length, ids);
                if (!r) {
                    std::fprintf(stderr, "bench_busfaults: %s\n", qPrintable(r.errorString()));
                    return 1;
                }
                ++histogram[std::min<std::size_t>(11, std::size_t((sim.now() - t0) / 0.0005))];
                for (const SyncReadItem &item : *r) {
                    if (!item.ok) {
                        ++lost;
                        continue;
                    }
                    ++accepted;
                    const QByteArray truth = hand.servoById(item.id)->read(sts::kFeedbackAddress, length);
                    if (item.data.left(2) != truth.left(2))
                        ++wrongPosition;
                    else if (item.data != truth)
                        ++wrongOther;
                    if (item.data != truth && p.isSet(QStringLiteral("verbose")))
                        std::printf("      read %ld servo %d: got %s, true %s\n", i, item.id, item.data.toHex(' ').constData(),
                                    truth.toHex(' ').constData());
                }
            }
            const BusCounters &c = bus.counters();
            totalWrong += wrongPosition + wrongOther;
            std::printf("%5d | %4d | %ld | %llu | %llu | %llu | %llu | %llu | %llu | %llu\n", length, seed, reads,
                        (unsigned long long)accepted, (unsigned long long)lost, (unsigned long long)wrongPosition,
                        (unsigned long long)wrongOther, (unsigned long long)c.implausible,
                        (unsigned long long)c.unconfirmed, (unsigned long long)c.parser.overlap);
            if (p.isSet(QStringLiteral("histogram"))) {
                std::printf("      time per read (0.5 ms bins):");
                for (int n : histogram)
                    std::printf(" %d", n);
                std::printf("; mean %.3f ms\n", sim.now() / double(reads) * 1e3);
            }
            std::fflush(stdout);
        }
    }
    std::printf("wrong values accepted in all: %llu\n", (unsigned long long)totalWrong);

    if (rate <= 0)
        return totalWrong == 0 ? 0 : 2;
    // A sample needs its share of the request (all of it) and its own reply intact.
    const int requestBytes = 8 + int(ids.size());
    const int replyBytes = 6 + 6; // the logger's default motion block
    const double byteIntact = (1 - corrupt) * (1 - drop);
    const double sampleIntact = std::pow(byteIntact, requestBytes + replyBytes);
    std::printf("\nlogger at %.0f Hz, motion block, %.0f s per seed; the channel lets %.1f %% of samples through intact\n",
                rate, seconds, 100 * sampleIntact);
    std::printf("seed | rows/s | intact samples/s per servo | allowed | ratio | timeouts | late replies | late ticks\n");
    for (int seed : seeds) {
        SimTransport sim = makeSim(std::uint32_t(seed), corrupt, drop);
        (void)sim.open();
        BusController bus(sim);
        LogOptions o;
        o.rate = rate;
        o.duration = seconds;
        DataLogger logger(bus, o);
        logger.setFlexSource(&sim.flexSource());
        const LogSummary s = logger.run();
        const double rowsPerSecond = double(s.rows) / seconds;
        const double intactPerServo = double(s.samples - s.lost) / double(ids.size()) / seconds;
        const double allowed = rate * sampleIntact;
        std::printf("%4d | %.1f | %.1f | %.1f | %.3f | %llu | %llu | %llu\n", seed, rowsPerSecond, intactPerServo, allowed,
                    intactPerServo / allowed, (unsigned long long)s.bus.timeouts, (unsigned long long)s.bus.lateReplies,
                    (unsigned long long)s.lateTicks);
    }
    return totalWrong == 0 ? 0 : 2;
}
