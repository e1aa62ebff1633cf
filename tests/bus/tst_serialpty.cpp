// SPDX-License-Identifier: GPL-3.0-or-later
// The real QSerialPort path against dextra-sim on a pseudo-terminal. Real time, but short;
// timeouts are generous so a loaded machine does not make the tests flaky.
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/datalogger.h"
#include "dextra/bus/stsprotocol.h"
#include "simprocess.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QThread>

#include <gtest/gtest.h>

#include <chrono>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

using namespace dextra;
using namespace dextra::sts;

namespace {

BusOptions relaxed()
{
    BusOptions o;
    o.timeout = 0.05;
    return o;
}

/// A client as a third-party tool writes it: plain POSIX calls on the pty, no QSerialPort.
class RawClient
{
public:
    explicit RawClient(const QString &path) : m_fd(::open(QFile::encodeName(path).constData(), O_RDWR | O_NOCTTY))
    {
        if (m_fd < 0)
            return;
        termios t{};
        tcgetattr(m_fd, &t);
        cfmakeraw(&t);
        tcsetattr(m_fd, TCSANOW, &t);
    }
    ~RawClient()
    {
        if (m_fd >= 0)
            ::close(m_fd);
    }
    bool isOpen() const { return m_fd >= 0; }

    struct Split
    {
        QByteArray reply;
        double gapMs = 0; ///< between the two writes, as this process saw it
    };
    /// Writes servo 1's ping as header and body `pauseMs` apart (or in one write when
    /// `pauseMs` < 0); what comes back within 2 s.
    Split ping(int pauseMs)
    {
        const QByteArray ping = pingPacket(1);
        const qsizetype head = pauseMs < 0 ? ping.size() : 3;
        Split r;
        EXPECT_EQ(::write(m_fd, ping.constData(), std::size_t(head)), head);
        const auto first = std::chrono::steady_clock::now();
        // The pause is the scenario (a client that writes header and body apart, against the
        // sim's frame gap), not a wait for an event: nothing here is waited for.
        if (pauseMs >= 0)
            QThread::msleep(pauseMs);
        const auto second = std::chrono::steady_clock::now();
        if (head < ping.size()) {
            EXPECT_EQ(::write(m_fd, ping.constData() + head, std::size_t(ping.size() - head)), ping.size() - head);
        }
        r.gapMs = std::chrono::duration<double, std::milli>(second - first).count();
        const auto deadline = second + std::chrono::seconds(2);
        char buffer[64];
        while (r.reply.size() < 6 && std::chrono::steady_clock::now() < deadline) {
            pollfd p{m_fd, POLLIN, 0};
            if (::poll(&p, 1, 50) > 0) {
                const ssize_t n = ::read(m_fd, buffer, sizeof buffer);
                if (n > 0)
                    r.reply.append(buffer, int(n));
            }
        }
        return r;
    }

private:
    int m_fd = -1;
};

} // namespace

TEST(SerialPty, ARequestWrittenInTwoPartsIsAnswered)
{
    // A client may write a request's header and body separately; on a pty the host puts
    // milliseconds between them, which the servo's 0.5 ms idle reset would take for a broken frame.
    SimProcess sim;
    ASSERT_FALSE(sim.path().isEmpty());
    RawClient client(sim.path());
    ASSERT_TRUE(client.isOpen());
    const QByteArray expected = QByteArray::fromHex("ffff010200fc");
    // dextra-sim's default frame gap is 100 ms; a host so loaded that this process slept
    // through it tries again (the reply is then rightly missing), so the test cannot flake.
    bool answered = false;
    for (int attempt = 0; attempt < 5 && !answered; ++attempt) {
        const RawClient::Split r = client.ping(50);
        answered = r.reply == expected;
        if (!answered && r.gapMs < 90)
            ADD_FAILURE() << "no answer to a ping split " << r.gapMs << " ms apart: got " << r.reply.toHex(' ').toStdString();
    }
    EXPECT_TRUE(answered);
}

TEST(SerialPty, FrameGapIsConfigurable)
{
    // --frame-gap 1: a wire-like reset; a 50 ms pause drops the request (its body alone is no
    // frame), and the next request, in one write, is answered as usual.
    SimProcess sim({QStringLiteral("--frame-gap"), QStringLiteral("1")});
    ASSERT_FALSE(sim.path().isEmpty());
    RawClient client(sim.path());
    ASSERT_TRUE(client.isOpen());
    EXPECT_TRUE(client.ping(50).reply.isEmpty());
    EXPECT_EQ(client.ping(-1).reply, QByteArray::fromHex("ffff010200fc"));

    for (const char *bad : {"0", "-5", "abc", "20000"}) {
        QProcess p;
        p.start(QStringLiteral(DEXTRA_SIM_PATH), {QStringLiteral("--frame-gap"), QLatin1String(bad)});
        ASSERT_TRUE(p.waitForFinished(10000)) << bad;
        EXPECT_EQ(p.exitCode(), 2) << bad;
        EXPECT_TRUE(p.readAllStandardError().contains("--frame-gap takes 0.1…10000 ms")) << bad;
    }
}

TEST(SerialPty, SimPrintsItsPtyAndLinkAndStopsOnSigterm)
{
    QTemporaryDir dir;
    const QString link = dir.filePath(QStringLiteral("hand"));
    int code = 0;
    {
        SimProcess sim({QStringLiteral("--link"), link});
        ASSERT_TRUE(sim.path().startsWith(QStringLiteral("/dev/pts/"))) << sim.path().toStdString();
        EXPECT_EQ(QFileInfo(link).symLinkTarget(), sim.path());
        code = sim.stop();
    }
    EXPECT_EQ(code, 0);
    EXPECT_FALSE(QFileInfo(link).isSymLink()); // removed on exit
}

TEST(SerialPty, QSerialPortTalksToTheSimulatedHand)
{
    SimProcess sim;
    ASSERT_FALSE(sim.path().isEmpty());
    SerialTransport port(PortSettings{sim.path(), 1000000});
    ASSERT_TRUE(port.open()) << port.description().toStdString();
    BusController bus(port, relaxed());
    const auto found = bus.scan(0, 4, 0.02);
    ASSERT_EQ(found.size(), 2u);
    EXPECT_EQ(found[0].model, kSt3025Model);
    // Byte-exact reply to the manual's ping, straight through the serial port.
    ASSERT_TRUE(port.write(pingPacket(1)));
    QByteArray reply;
    for (int i = 0; i < 50 && reply.size() < 6; ++i)
        reply += port.read(0.05).value();
    EXPECT_EQ(reply.toHex(' '), QByteArray("ff ff 01 02 00 fc"));
    // Sync reads and a move.
    for (int i = 0; i < 100; ++i) {
        auto r = bus.syncRead(56, 2, {1, 2});
        ASSERT_TRUE(r);
        EXPECT_TRUE(r->at(0).ok && r->at(1).ok);
    }
    ASSERT_TRUE(bus.setTorque(1, true));
    ASSERT_TRUE(bus.setGoal(1, 2300));
    int position = 0;
    for (int i = 0; i < 100 && std::abs(position - 2300) > 2; ++i) {
        port.waitUntil(port.now() + 0.01);
        position = wordAt(bus.read(1, RegPresentPosition, 2).value(), 0);
    }
    EXPECT_NEAR(position, 2300, 2);
    // Soft limits hold on this path too.
    MotorCalibration c = MotorCalibration::defaultFor(0);
    c.maxStep = 2400;
    bus.setCalibrations({c});
    EXPECT_FALSE(bus.setGoal(1, 2500));
    ASSERT_TRUE(bus.emergencyStop());
    auto torque = bus.read(1, RegTorqueEnable, 1);
    ASSERT_TRUE(torque);
    EXPECT_EQ(torque->at(0), 0);
}

TEST(SerialPty, LoggerOverThePtyAt500Hz)
{
    SimProcess sim;
    SerialTransport port(PortSettings{sim.path(), 1000000});
    ASSERT_TRUE(port.open());
    BusController bus(port, relaxed());
    QTemporaryDir dir;
    LogOptions o;
    o.rate = 500;
    o.duration = 0.5;
    DataLogger logger(bus, o);
    ASSERT_TRUE(logger.openCsv(dir.filePath(QStringLiteral("pty.csv"))));
    const LogSummary s = logger.run();
    EXPECT_TRUE(s.stopReason.isEmpty()) << s.stopReason.toStdString();
    // The duration is clock time: a loaded machine skips ticks (counted), never logs garbage
    // rows, and every tick of the 0.5 s is either a row or a counted skip.
    EXPECT_NEAR(double(s.rows + s.lateTicks), 250, 1);
    EXPECT_GT(s.rows, 0u);
    EXPECT_EQ(s.lost, 0u);
}

TEST(SerialPty, ClosedPortIsALinkError)
{
    SimProcess sim;
    SerialTransport port(PortSettings{sim.path(), 1000000});
    ASSERT_TRUE(port.open());
    BusController bus(port, relaxed());
    ASSERT_TRUE(bus.ping(1));
    port.close();
    EXPECT_FALSE(bus.ping(1));
    EXPECT_TRUE(bus.linkLost());
    SerialTransport missing(PortSettings{QStringLiteral("/dev/does-not-exist"), 1000000});
    const Status s = missing.open();
    ASSERT_FALSE(s);
    EXPECT_TRUE(s.errorString().startsWith(QStringLiteral("/dev/does-not-exist: cannot open")));
}

TEST(SerialPty, ASimulatorThatStopsMidLogIsReportedAsTheDeviceGoingAway)
{
    SimProcess sim;
    SerialTransport port(PortSettings{sim.path(), 1000000});
    ASSERT_TRUE(port.open());
    BusController bus(port, relaxed());
    LogOptions o;
    o.rate = 200;
    DataLogger logger(bus, o);
    int rows = 0;
    const LogSummary s = logger.run([&](const LogRow &) {
        if (++rows == 20)
            sim.stop();
        return rows < 2000; // 10 s: the bound if the loss went unnoticed
    });
    EXPECT_LT(rows, 2000);
    EXPECT_TRUE(s.stopReason.contains(QStringLiteral("the device went away"))) << s.stopReason.toStdString();
}
