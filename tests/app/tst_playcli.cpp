// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli play, run as a kiosk script would: exit codes, the JSON summary, the CSV, the
// gesture firmware's bytes on a pty, keys on stdin and UDP on loopback.
#include <QByteArray>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QUdpSocket>

#include <gtest/gtest.h>

#include "clirun.h"

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

namespace {

using dextra::test::CliRun;
using dextra::test::writeFile;

/// dextra-cli play with `args`.
CliRun runCli(const QStringList &args, const QByteArray &stdinData = {}, int timeoutMs = 20000)
{
    return dextra::test::runCli(QStringList{QStringLiteral("play")} + args, stdinData, timeoutMs);
}

QByteArray threeThrowLog()
{
    return "# three symbols, five frames each, 0.3 s apart\n"
           "0 rock 0.9 0\n10 rock\n20 rock\n30 rock\n40 rock\n"
           "300 paper\n310 paper\n320 paper\n330 paper\n340 paper\n"
           "600 lizard\n610 {\"symbol\":\"scissors\",\"confidence\":0.8,\"t\":610}\n"
           "620 s\n630 s\n640 s\n650 s\n";
}


} // namespace

// The kiosk runs the GUI's guard on its own health reads: a protection limit below the
// simulated servos' 27 °C acts at once and is reported on stderr and in the summary.
TEST(PlayCli, TheKioskRunsTheProtectionGuardAndReportsWhatItDid)
{
    QTemporaryDir dir;
    const QString log = writeFile(dir, QStringLiteral("run.log"), threeThrowLog());
    const CliRun r = runCli({QStringLiteral("--input"), QStringLiteral("replay:") + log, QStringLiteral("--output"),
                             QStringLiteral("sim"), QStringLiteral("--max-temperature"), QStringLiteral("20")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    QStringList events;
    for (const QJsonValue &a : o.value(QStringLiteral("protection")).toArray())
        events << a.toObject().value(QStringLiteral("event")).toString();
    EXPECT_TRUE(events.contains(QStringLiteral("protect 1 torque-limit 300"))) << events.join(QLatin1Char('|')).toStdString();
    EXPECT_TRUE(events.contains(QStringLiteral("protect 2 torque-limit 300"))) << events.join(QLatin1Char('|')).toStdString();
    EXPECT_TRUE(r.err.contains("dextra-cli: protection: servo 1: temperature 27 °C reached the protection limit 20 °C"))
        << r.err.toStdString();
    // Without the option nothing is wrong with the simulated hand: no alarm at all.
    const CliRun calm = runCli({QStringLiteral("--input"), QStringLiteral("replay:") + log, QStringLiteral("--output"),
                                QStringLiteral("sim")});
    ASSERT_EQ(calm.exitCode, 0) << calm.err.toStdString();
    EXPECT_TRUE(calm.json().value(QStringLiteral("alarms")).toArray().isEmpty()) << calm.out.toStdString();
    for (const QJsonValue &a : calm.json().value(QStringLiteral("protection")).toArray())
        EXPECT_TRUE(a.toObject().value(QStringLiteral("event")).toString().startsWith(QLatin1String("hold ")))
            << "only the palm hold of a flexed finger";
}

TEST(PlayCli, ReplayOnTheSimulatorReportsScoreAndLatency)
{
    QTemporaryDir dir;
    const QString log = writeFile(dir, QStringLiteral("run.log"), threeThrowLog());
    const QString csv = dir.filePath(QStringLiteral("lat.csv"));
    const CliRun r = runCli({QStringLiteral("--input"), QStringLiteral("replay:") + log, QStringLiteral("--output"),
                          QStringLiteral("sim"), QStringLiteral("--policy"), QStringLiteral("beat"),
                          QStringLiteral("--log"), csv, QStringLiteral("--replay-speed"), QStringLiteral("1")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_FALSE(r.out.contains("nan")) << r.out.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o.value(QStringLiteral("throws")).toInt(), 3);
    EXPECT_EQ(o.value(QStringLiteral("score")).toObject().value(QStringLiteral("hand")).toInt(), 3);
    EXPECT_EQ(o.value(QStringLiteral("output_kind")).toString(), QStringLiteral("sim"));
    const QJsonObject pred = o.value(QStringLiteral("predictions")).toObject();
    EXPECT_EQ(pred.value(QStringLiteral("valid")).toInt(), 15);
    EXPECT_EQ(pred.value(QStringLiteral("unknown_symbol")).toInt(), 1);
    const QJsonObject lat = o.value(QStringLiteral("latency")).toObject();
    const QJsonObject arrival = lat.value(QStringLiteral("to_arrival")).toObject();
    EXPECT_EQ(arrival.value(QStringLiteral("count")).toInt(), 3) << r.out.toStdString();
    // The simulated finger cannot arrive faster than it moves; how slow a loaded machine makes
    // the rest is for the benchmarks, so the upper bounds only say "finite and ordered".
    EXPECT_GT(arrival.value(QStringLiteral("min_ms")).toDouble(), 18.0);
    EXPECT_LT(arrival.value(QStringLiteral("max_ms")).toDouble(), 5000.0);
    const double commandMax = lat.value(QStringLiteral("to_command")).toObject().value(QStringLiteral("max_ms")).toDouble();
    EXPECT_GE(commandMax, 0.0);
    EXPECT_LT(commandMax, arrival.value(QStringLiteral("max_ms")).toDouble());
    int histogramTotal = 0;
    for (const QJsonValue &v : o.value(QStringLiteral("histogram")).toObject().value(QStringLiteral("counts")).toArray())
        histogramTotal += v.toInt();
    EXPECT_EQ(histogramTotal, 3);
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    int rows = 0;
    for (const QByteArray &line : f.readAll().split('\n'))
        if (!line.isEmpty() && !line.startsWith('#') && !line.startsWith("throw,"))
            ++rows;
    EXPECT_EQ(rows, 3);
}

TEST(PlayCli, UsageErrorsExitTwoWithOneLine)
{
    const QStringList base{QStringLiteral("--input"), QStringLiteral("keys"), QStringLiteral("--output"), QStringLiteral("sim")};
    for (const QStringList &args : {QStringList{QStringLiteral("--input"), QStringLiteral("keys")},
                                    QStringList{QStringLiteral("--input"), QStringLiteral("camera"), QStringLiteral("--output"), QStringLiteral("sim")},
                                    QStringList{QStringLiteral("--input"), QStringLiteral("udp:70000"), QStringLiteral("--output"), QStringLiteral("sim")},
                                    base + QStringList{QStringLiteral("--window"), QStringLiteral("0")},
                                    base + QStringList{QStringLiteral("--policy"), QStringLiteral("cheat")},
                                    base + QStringList{QStringLiteral("--hold-off"), QStringLiteral("nan")},
                                    base + QStringList{QStringLiteral("--beat-probability"), QStringLiteral("2")},
                                    base + QStringList{QStringLiteral("--rule"), QStringLiteral("most")}}) {
        const CliRun r = runCli(args, QByteArray(""));
        EXPECT_EQ(r.exitCode, 2) << args.join(QLatin1Char(' ')).toStdString();
        EXPECT_EQ(r.err.count('\n'), 1) << r.err.toStdString();
        EXPECT_TRUE(r.err.startsWith("dextra-cli: ")) << r.err.toStdString();
        EXPECT_TRUE(r.out.isEmpty());
    }
}

TEST(PlayCli, InvalidInputsExitOneNamingTheProblem)
{
    QTemporaryDir dir;
    CliRun r = runCli({QStringLiteral("--input"), QStringLiteral("replay:/nonexistent/run.log"), QStringLiteral("--output"), QStringLiteral("sim")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("/nonexistent/run.log")) << r.err.toStdString();

    // Soft limits that the design's flexion would leave: refused before any port is opened.
    const QString design = writeFile(dir, QStringLiteral("tight.json"), R"({"format":"dextra-design","version":1,
        "R_A":0.1126,"R_B":0.008,"H":0.1233,"L":0.0069,"target_pull":0.03131,"theta_min":1.5707963267948966,
        "theta_max":2.6,"gamma":0.01,
        "motors":[{"id":1,"step_ref":2048,"theta_ref":1.5707963267948966,"direction":1,"min_step":1900,"max_step":2200},
                  {"id":2,"step_ref":2048,"theta_ref":1.5707963267948966,"direction":-1,"min_step":0,"max_step":4095}]})");
    r = runCli({QStringLiteral("--input"), QStringLiteral("keys"), QStringLiteral("--output"), QStringLiteral("sim"),
                QStringLiteral("--design"), design}, QByteArray(""));
    EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("soft limits") && r.err.contains("2200")) << r.err.toStdString();

    r = runCli({QStringLiteral("--input"), QStringLiteral("keys"), QStringLiteral("--output"), QStringLiteral("/dev/nonexistent-port")}, QByteArray(""));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("nonexistent-port")) << r.err.toStdString();
}

TEST(PlayCli, KeysOnStdinPlayUntilEndOfInput)
{
    const CliRun r = runCli({QStringLiteral("--input"), QStringLiteral("keys"), QStringLiteral("--output"), QStringLiteral("sim"),
                          QStringLiteral("--hold-off"), QStringLiteral("0"), QStringLiteral("--policy"), QStringLiteral("tie")},
                         QByteArray("r\np\nx\ns\n"));
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o.value(QStringLiteral("throws")).toInt(), 3);
    EXPECT_EQ(o.value(QStringLiteral("score")).toObject().value(QStringLiteral("tie")).toInt(), 3);
    EXPECT_EQ(o.value(QStringLiteral("predictions")).toObject().value(QStringLiteral("unknown_symbol")).toInt(), 1);
}

TEST(PlayCli, RecordedPredictionsReplayToTheSameGame)
{
    QTemporaryDir dir;
    const QString rec = dir.filePath(QStringLiteral("rec.log"));
    const CliRun first = runCli({QStringLiteral("--input"), QStringLiteral("keys"), QStringLiteral("--output"), QStringLiteral("sim"),
                                 QStringLiteral("--hold-off"), QStringLiteral("0"), QStringLiteral("--policy"), QStringLiteral("beat"),
                                 QStringLiteral("--record"), rec},
                                QByteArray("rps"));
    ASSERT_EQ(first.exitCode, 0) << first.err.toStdString();
    EXPECT_EQ(first.json().value(QStringLiteral("recorded")).toInt(), 15);
    const CliRun again = runCli({QStringLiteral("--input"), QStringLiteral("replay:") + rec, QStringLiteral("--output"),
                                 QStringLiteral("sim"), QStringLiteral("--hold-off"), QStringLiteral("0"),
                                 QStringLiteral("--policy"), QStringLiteral("beat"), QStringLiteral("--replay-speed"), QStringLiteral("0")});
    ASSERT_EQ(again.exitCode, 0) << again.err.toStdString();
    EXPECT_EQ(again.json().value(QStringLiteral("throws")).toInt(), 3);
    EXPECT_EQ(again.json().value(QStringLiteral("predictions")).toObject().value(QStringLiteral("malformed")).toInt(), 0);
}

TEST(PlayCli, GestureFirmwareGetsExactlyItsBytesOnAPty)
{
    int master = -1, slave = -1;
    char name[256] = {};
    ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
    QTemporaryDir dir;
    const QString log = writeFile(dir, QStringLiteral("run.log"), threeThrowLog());
    const CliRun r = runCli({QStringLiteral("--input"), QStringLiteral("replay:") + log, QStringLiteral("--output"),
                          QStringLiteral("gesture:") + QString::fromLocal8Bit(name), QStringLiteral("--policy"),
                          QStringLiteral("beat"), QStringLiteral("--hold-off"), QStringLiteral("0"),
                          QStringLiteral("--replay-speed"), QStringLiteral("4")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    QByteArray got;
    char buf[256];
    for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0;)
        got.append(buf, qsizetype(n));
    ::close(slave);
    ::close(master);
    // Open hand on connect, paper/scissors/rock beating rock/paper/scissors, open hand on exit.
    EXPECT_EQ(got, QByteArray("11231")) << got.toHex(' ').toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o.value(QStringLiteral("output_kind")).toString(), QStringLiteral("gesture"));
    EXPECT_EQ(o.value(QStringLiteral("latency")).toObject().value(QStringLiteral("to_arrival")).toObject().value(QStringLiteral("count")).toInt(), 0);
}

TEST(PlayCli, ServoBusOnARealSerialPortAgainstDextraSim)
{
    // The --output PORT path end to end: QSerialPort on a pty served by dextra-sim in real
    // time (the pattern of tests/support/simprocess.h).
    QProcess sim;
    sim.start(QStringLiteral(DEXTRA_SIM_PATH), QStringList{});
    ASSERT_TRUE(sim.waitForStarted(5000));
    while (!sim.canReadLine() && sim.waitForReadyRead(5000)) {
    }
    const QString pty = QString::fromLocal8Bit(sim.readLine()).trimmed();
    ASSERT_TRUE(pty.startsWith(QLatin1String("/dev/"))) << pty.toStdString();
    QTemporaryDir dir;
    const QString log = writeFile(dir, QStringLiteral("run.log"), threeThrowLog());
    const CliRun r = runCli({QStringLiteral("--input"), QStringLiteral("replay:") + log, QStringLiteral("--output"), pty,
                             QStringLiteral("--policy"), QStringLiteral("beat")});
    sim.terminate();
    sim.waitForFinished(5000);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o.value(QStringLiteral("output_kind")).toString(), QStringLiteral("bus"));
    EXPECT_EQ(o.value(QStringLiteral("throws")).toInt(), 3);
    EXPECT_EQ(o.value(QStringLiteral("output_errors")).toInt(), 0);
    const QJsonObject arrival = o.value(QStringLiteral("latency")).toObject().value(QStringLiteral("to_arrival")).toObject();
    EXPECT_EQ(arrival.value(QStringLiteral("count")).toInt(), 3) << r.out.toStdString();
    EXPECT_GT(arrival.value(QStringLiteral("min_ms")).toDouble(), 18.0);
}

TEST(PlayCli, UdpOnLoopbackCountsGoodAndBadDatagrams)
{
    quint16 port = 0;
    {
        QUdpSocket probe;
        ASSERT_TRUE(probe.bind(QHostAddress::LocalHost, 0));
        port = probe.localPort();
    }
    QProcess p;
    p.start(QStringLiteral(DEXTRA_CLI_PATH),
            {QStringLiteral("play"), QStringLiteral("--input"), QStringLiteral("udp:%1").arg(port), QStringLiteral("--bind"),
             QStringLiteral("127.0.0.1"), QStringLiteral("--output"), QStringLiteral("sim"), QStringLiteral("--duration"),
             QStringLiteral("1.5"), QStringLiteral("--policy"), QStringLiteral("beat")});
    ASSERT_TRUE(p.waitForStarted(5000));
    QUdpSocket sender;
    QElapsedTimer t;
    t.start();
    while (p.state() == QProcess::Running && t.elapsed() < 10000) {
        for (int i = 0; i < 5; ++i)
            sender.writeDatagram(R"({"symbol":"rock","confidence":0.9,"t":1})", QHostAddress::LocalHost, port);
        sender.writeDatagram("{\"symbol\":", QHostAddress::LocalHost, port);
        p.waitForFinished(100);
    }
    ASSERT_EQ(p.exitStatus(), QProcess::NormalExit);
    ASSERT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    const QJsonObject o = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
    const QJsonObject pred = o.value(QStringLiteral("predictions")).toObject();
    EXPECT_GT(pred.value(QStringLiteral("valid")).toInt(), 0);
    EXPECT_GT(pred.value(QStringLiteral("malformed")).toInt(), 0);
    EXPECT_EQ(o.value(QStringLiteral("throws")).toInt(), 1); // rock all along: one answer
    EXPECT_EQ(o.value(QStringLiteral("history")).toArray().at(0).toObject().value(QStringLiteral("hand")).toString(),
              QStringLiteral("paper"));
}
