// SPDX-License-Identifier: GPL-3.0-or-later
// UDP input on 127.0.0.1: valid, malformed and flooding traffic (bounded, counted, no crash).
#include "dextra/play/udpinput.h"
#include "waitfor.h"

#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QUdpSocket>

#include <gtest/gtest.h>

using namespace dextra::play;

namespace {

constexpr int kBoundMs = 20000; // only reached when something is broken (ASan, a loaded machine)

struct Loopback
{
    UdpPredictionInput input{0, QHostAddress::LocalHost};
    QUdpSocket sender;

    Loopback() { EXPECT_TRUE(input.start()); }
    void send(const QByteArray &bytes)
    {
        ASSERT_EQ(sender.writeDatagram(bytes, QHostAddress::LocalHost, input.boundPort()), bytes.size());
    }
    /// Waits (bounded) until `n` messages were looked at.
    bool waitReceived(std::uint64_t n)
    {
        return waitFor([&] { return input.counters().received >= n; }, kBoundMs);
    }
    /// Waits (bounded) until each of the `sent` datagrams was either read or dropped by the
    /// kernel for want of buffer (Linux counts those: SO_MEMINFO).
    bool waitAllAccountedFor(std::uint64_t sent)
    {
        return waitFor([&] {
            const InputCounters c = input.counters();
            return c.kernelDrops >= 0 && c.received + std::uint64_t(c.kernelDrops) >= sent;
        }, kBoundMs);
    }
};

} // namespace

TEST(UdpInput, ValidDatagramsBecomePredictions)
{
    Loopback l;
    ASSERT_NE(l.input.boundPort(), 0);
    QSignalSpy spy(&l.input, &PredictionInput::predictionReceived);
    const double before = monotonicSeconds();
    l.send(R"({"symbol":"paper","confidence":0.8,"t":500})");
    l.send("scissors 0.7 501");
    ASSERT_TRUE(l.waitReceived(2));
    ASSERT_EQ(spy.count(), 2);
    const auto p0 = spy.at(0).at(0).value<Prediction>();
    const auto p1 = spy.at(1).at(0).value<Prediction>();
    EXPECT_EQ(p0.symbol, Symbol::Paper);
    EXPECT_DOUBLE_EQ(p0.confidence, 0.8);
    EXPECT_EQ(p0.senderTime, 500.0);
    EXPECT_EQ(p1.symbol, Symbol::Scissors);
    EXPECT_EQ(p0.sequence, 1u);
    EXPECT_EQ(p1.sequence, 2u);
    EXPECT_GE(p0.receivedAt, before);
    EXPECT_LE(p0.receivedAt, p1.receivedAt);
    EXPECT_EQ(l.input.counters().valid, 2u);
}

TEST(UdpInput, MalformedAndUnknownAreCountedNeverEmitted)
{
    Loopback l;
    QSignalSpy predictions(&l.input, &PredictionInput::predictionReceived);
    QSignalSpy rejected(&l.input, &PredictionInput::rejected);
    const QList<QByteArray> bad{"{\"symbol\":", "rock 7", QByteArray(2000, 'x'), "lizard", "", "none",
                                QByteArray("\x00\x01\x02", 3), "{\"symbol\":\"rock\",\"confidence\":null}"};
    for (const QByteArray &b : bad)
        l.send(b);
    l.send("rock");
    ASSERT_TRUE(l.waitReceived(std::uint64_t(bad.size()) + 1));
    const InputCounters c = l.input.counters();
    EXPECT_EQ(c.valid, 1u);
    EXPECT_EQ(c.unknownSymbol, 1u);
    EXPECT_EQ(c.noSymbol, 1u);
    EXPECT_EQ(c.malformed, 6u);
    EXPECT_EQ(c.received, c.valid + c.unknownSymbol + c.noSymbol + c.malformed);
    ASSERT_EQ(predictions.count(), 1);
    EXPECT_EQ(predictions.at(0).at(0).value<Prediction>().symbol, Symbol::Rock);
    EXPECT_EQ(rejected.count(), 7); // malformed + unknown; "none" is quiet
}

TEST(UdpInput, FloodIsBoundedPerTurnAndTheLoopKeepsTurning)
{
#ifndef Q_OS_LINUX
    GTEST_SKIP() << "the flood is over once every datagram is read or dropped, and only Linux counts the drops";
#endif
    Loopback l;
    l.input.setBudget(16);
    int ticks = 0;
    QTimer ticker;
    QObject::connect(&ticker, &QTimer::timeout, [&] { ++ticks; });
    ticker.start(0);
    // 3000 datagrams, a third of them garbage, faster than the loop reads them.
    const int n = 3000;
    for (int i = 0; i < n; ++i)
        l.send(i % 3 == 0 ? QByteArray("garbage!") : QByteArray("rock 0.9 ") + QByteArray::number(i));
    // The kernel may drop what overflows its buffer; everything that arrived is counted.
    EXPECT_TRUE(l.waitAllAccountedFor(std::uint64_t(n)))
        << "received " << l.input.counters().received << " dropped " << l.input.counters().kernelDrops;
    ticker.stop();
    const InputCounters c = l.input.counters();
    EXPECT_GT(c.received, 100u);
    EXPECT_LE(c.received, std::uint64_t(n));
    EXPECT_EQ(c.received, c.valid + c.malformed);
    EXPECT_LE(c.maxPerTurn, 16);
    EXPECT_GT(c.deferredTurns, 0u);
    EXPECT_GT(ticks, 0);
    // Still alive and correct after the flood.
    QSignalSpy spy(&l.input, &PredictionInput::predictionReceived);
    l.send("scissors");
    ASSERT_TRUE(waitForSignals(spy, 1, kBoundMs)) << "received " << l.input.counters().received << " valid " << l.input.counters().valid
                                << " pending " << l.input.isRunning();
    EXPECT_EQ(spy.last().at(0).value<Prediction>().symbol, Symbol::Scissors);
}

TEST(UdpInput, BindConflictIsAnError)
{
    Loopback a;
    UdpPredictionInput b(a.input.boundPort(), QHostAddress::LocalHost);
    auto s = b.start();
    ASSERT_FALSE(s);
    EXPECT_TRUE(s.errorString().contains(QString::number(a.input.boundPort()))) << s.errorString().toStdString();
    EXPECT_FALSE(b.isRunning());
}

TEST(UdpInput, TheReceiveBufferIsEnlargedAndKernelDropsAreCounted)
{
    QUdpSocket plain;
    ASSERT_TRUE(plain.bind(QHostAddress::LocalHost, 0));
    const int defaultBuffer = plain.socketOption(QAbstractSocket::ReceiveBufferSizeSocketOption).toInt();
    Loopback l;
    EXPECT_GT(l.input.counters().receiveBuffer, defaultBuffer);
#ifdef Q_OS_LINUX
    // Without the event loop nothing is read: what exceeds the buffer the kernel drops, and
    // says so. On loopback every datagram is either received or counted as dropped.
    const int n = 20000;
    for (int i = 0; i < n; ++i)
        l.send(QByteArray("rock 0.9 ") + QByteArray::number(i));
    EXPECT_TRUE(l.waitAllAccountedFor(std::uint64_t(n)));
    const InputCounters c = l.input.counters();
    ASSERT_GE(c.kernelDrops, 0);
    EXPECT_GT(c.kernelDrops, 0);
    EXPECT_EQ(c.received + std::uint64_t(c.kernelDrops), std::uint64_t(n));
#endif
}
