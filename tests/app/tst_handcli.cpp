// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli's hand commands as a user runs them: JSON on stdout, exit codes, one stderr line.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QFile>

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "clirun.h"
#include "simprocess.h"

namespace {

using dextra::test::CliRun;

CliRun cli(const QStringList &args)
{
    return dextra::test::runCli(args);
}

double msOf(const QJsonObject &summary, const char *name)
{
    return summary.value(QLatin1String(name)).toObject().value(QStringLiteral("mean_ms")).toDouble(-1);
}

/// The second stdout line of `dextra-sim --flex`: the flex-sensor pty.
QString flexPtyOf(SimProcess &sim)
{
    while (!sim.process().canReadLine() && sim.process().waitForReadyRead(5000)) {
    }
    return QString::fromLocal8Bit(sim.process().readLine()).trimmed();
}

/// A failed command as the README promises: no JSON, one stderr line naming the problem.
void expectOneLineError(const CliRun &r, int exitCode, const char *names)
{
    EXPECT_EQ(r.exitCode, exitCode) << r.err.toStdString();
    EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();
    EXPECT_EQ(r.err.count('\n'), 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(names)) << r.err.toStdString();
}

} // namespace

TEST(HandCli, ScanListsBothSimulatedServos)
{
    const CliRun r = cli({QStringLiteral("scan"), QStringLiteral("--port"), QStringLiteral("sim")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray servos = r.json().value(QStringLiteral("servos")).toArray();
    ASSERT_EQ(servos.size(), 2);
    EXPECT_EQ(servos[0].toObject().value(QStringLiteral("model")).toInt(), 6410);
    EXPECT_EQ(servos[1].toObject().value(QStringLiteral("firmware")).toString(), QStringLiteral("3.20"));
}

TEST(HandCli, JogMovesAndRefusesOutsideTheLimits)
{
    CliRun r = cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"),
                 QStringLiteral("1"), QStringLiteral("--to"), QStringLiteral("2300")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.json().value(QStringLiteral("reached")).toBool());
    EXPECT_NEAR(r.json().value(QStringLiteral("position")).toInt(), 2300, 2);

    r = cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"),
             QStringLiteral("1"), QStringLiteral("--to"), QStringLiteral("5000")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.out.isEmpty());
    EXPECT_EQ(r.err.count('\n'), 1);
    EXPECT_TRUE(r.err.contains("soft limits 0…4095"));

    r = cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim")});
    EXPECT_EQ(r.exitCode, 2);
    r = cli({QStringLiteral("jog"), QStringLiteral("--id"), QStringLiteral("1"), QStringLiteral("--to"), QStringLiteral("2000")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("--port"));
    r = cli({QStringLiteral("scan"), QStringLiteral("--port"), QStringLiteral("/dev/no-such-port")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("/dev/no-such-port"));
}

TEST(HandCli, LogWritesTheCsvAndASummary)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("log.csv"));
    const CliRun r = cli({QStringLiteral("log"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--rate"),
                       QStringLiteral("500"), QStringLiteral("--duration"), QStringLiteral("2"), QStringLiteral("--out"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json().value(QStringLiteral("rows")).toInt(), 1000);
    EXPECT_EQ(r.json().value(QStringLiteral("lost")).toInt(), 0);
    EXPECT_FALSE(r.out.contains("nan"));
    QFile f(out);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_TRUE(f.readAll().contains("time_s,id1_ok,id1_position"));
    const CliRun bad = cli({QStringLiteral("log"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--rate"),
                         QStringLiteral("nan"), QStringLiteral("--duration"), QStringLiteral("1"), QStringLiteral("--out"), out});
    EXPECT_EQ(bad.exitCode, 2);
}

/// The CSV's event column, one entry per row that has one.
QStringList eventsOf(const QString &csvPath)
{
    QFile f(csvPath);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    QStringList events;
    for (const QByteArray &line : f.readAll().split('\n')) {
        if (line.isEmpty() || line.startsWith('#') || line.startsWith("time_s"))
            continue;
        const QByteArray event = line.split(',').last();
        if (!event.isEmpty())
            events << QString::fromUtf8(event);
    }
    return events;
}

// The simulated servos sit at 27 °C and 12.3 V: thresholds set past them must raise the
// alarms and the protection, on stderr, in the JSON and as events in the log (read by the
// guard itself, every 0.2 s: the default motion block has no temperature).
TEST(HandCli, LogReportsAlarmsAndProtectionOnStderrInTheJsonAndAsEvents)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("log.csv"));
    const CliRun r = cli({QStringLiteral("log"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--duration"),
                          QStringLiteral("1"), QStringLiteral("--out"), out, QStringLiteral("--alarm-temperature"),
                          QStringLiteral("20"), QStringLiteral("--min-voltage"), QStringLiteral("12.5"),
                          QStringLiteral("--max-temperature"), QStringLiteral("25"), QStringLiteral("--protection-action"),
                          QStringLiteral("torque-off")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("dextra-cli: alarm: servo 1: temperature 27 °C, at or above the alarm threshold 20 °C"))
        << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("dextra-cli: alarm: servo 2: supply 12.3 V, outside 12.5…13.0 V")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("dextra-cli: protection: servo 2: temperature 27 °C reached the protection limit 25 °C; "
                               "protection switched its torque off"))
        << r.err.toStdString();
    int temperatureAlarms = 0;
    for (const QJsonValue &a : r.json().value(QStringLiteral("alarms")).toArray())
        temperatureAlarms += a.toObject().value(QStringLiteral("kind")).toString() == QLatin1String("temperature") ? 1 : 0;
    EXPECT_EQ(temperatureAlarms, 2) << "one per servo, raised once";
    EXPECT_EQ(r.json().value(QStringLiteral("protection")).toArray().size(), 2);
    const QString events = eventsOf(out).join(QLatin1Char('|'));
    for (const char *e : {"alarm 1 temperature 27", "alarm 2 voltage 12.3", "protect 1 torque-off", "protect 2 torque-off"})
        EXPECT_TRUE(events.contains(QLatin1String(e))) << e << " in " << events.toStdString();
    EXPECT_EQ(r.json().value(QStringLiteral("lost")).toInt(), 0);

    // Off: the alarms remain, nothing acts.
    const CliRun off = cli({QStringLiteral("log"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--duration"),
                            QStringLiteral("0.5"), QStringLiteral("--out"), out, QStringLiteral("--block"), QStringLiteral("full"),
                            QStringLiteral("--max-temperature"), QStringLiteral("25"), QStringLiteral("--alarm-temperature"),
                            QStringLiteral("20"), QStringLiteral("--no-protection")});
    ASSERT_EQ(off.exitCode, 0) << off.err.toStdString();
    EXPECT_TRUE(off.json().value(QStringLiteral("protection")).toArray().isEmpty());
    EXPECT_EQ(off.json().value(QStringLiteral("alarms")).toArray().size(), 2);
    EXPECT_FALSE(eventsOf(out).join(QLatin1Char('|')).contains(QLatin1String("protect")));
}

TEST(HandCli, BadGuardSettingsAreRefusedWithOneLineNamingTheFieldValueAndLimit)
{
    CliRun r = cli({QStringLiteral("log"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--duration"),
                    QStringLiteral("1"), QStringLiteral("--out"), QStringLiteral("/tmp/never.csv"), QStringLiteral("--max-temperature"),
                    QStringLiteral("150")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.trimmed(), QByteArray("dextra-cli: --max-temperature: 150 °C is outside 20…100 °C"));
    EXPECT_TRUE(r.out.isEmpty());
    r = cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"), QStringLiteral("1"),
             QStringLiteral("--to"), QStringLiteral("2200"), QStringLiteral("--protection-action"), QStringLiteral("sideways")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("--protection-action: expected hold or torque-off, got 'sideways'")) << r.err.toStdString();
    r = cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"), QStringLiteral("1"),
             QStringLiteral("--to"), QStringLiteral("2200"), QStringLiteral("--holding-torque"), QStringLiteral("120")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("--holding-torque: 120 % is outside 0…100 %")) << r.err.toStdString();
}

TEST(HandCli, JogStopsAtTheGuardAndSaysWhy)
{
    const CliRun r = cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"),
                          QStringLiteral("1"), QStringLiteral("--to"), QStringLiteral("2400"), QStringLiteral("--max-temperature"),
                          QStringLiteral("20"), QStringLiteral("--protection-action"), QStringLiteral("torque-off")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_FALSE(o.value(QStringLiteral("reached")).toBool());
    EXPECT_FALSE(o.value(QStringLiteral("torque")).toBool()) << "the guard switched it off";
    const QJsonArray acted = o.value(QStringLiteral("protection")).toArray();
    ASSERT_EQ(acted.size(), 1);
    EXPECT_EQ(acted[0].toObject().value(QStringLiteral("event")).toString(), QStringLiteral("protect 1 torque-off"));
    EXPECT_TRUE(r.err.contains("dextra-cli: protection: servo 1: temperature 27 °C reached the protection limit 20 °C"));
}

TEST(HandCli, SpeedTestPrintsPerTrialAndMeanStd)
{
    const CliRun r = cli({QStringLiteral("speedtest"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--trials"),
                       QStringLiteral("5")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o.value(QStringLiteral("trials")).toArray().size(), 5);
    const QJsonObject s = o.value(QStringLiteral("summary")).toObject();
    EXPECT_NEAR(s.value(QStringLiteral("latency")).toObject().value(QStringLiteral("mean_ms")).toDouble(), 18, 2);
    EXPECT_NEAR(s.value(QStringLiteral("flexion")).toObject().value(QStringLiteral("mean_ms")).toDouble(), 54, 4);
    EXPECT_NEAR(s.value(QStringLiteral("extension")).toObject().value(QStringLiteral("mean_ms")).toDouble(), 97, 4);
    EXPECT_FALSE(r.out.contains("nan"));
}

TEST(HandCli, SpeedTestSaysWhichTrialsTheOutlierRuleExcluded)
{
    const CliRun r = cli({QStringLiteral("speedtest"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--trials"),
                          QStringLiteral("4")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    // The simulator's trials are all ordinary: none excluded, and every trial says so.
    EXPECT_EQ(o.value(QStringLiteral("excluded_trials")).toInt(-1), 0);
    EXPECT_EQ(o.value(QStringLiteral("included_trials")).toInt(-1), 4);
    EXPECT_TRUE(o.value(QStringLiteral("outlier_rule")).toString().contains(QStringLiteral("median")));
    const QJsonArray trials = o.value(QStringLiteral("trials")).toArray();
    ASSERT_EQ(trials.size(), 4);
    for (const QJsonValue &t : trials) {
        ASSERT_TRUE(t.toObject().value(QStringLiteral("excluded")).isBool());
        EXPECT_FALSE(t.toObject().value(QStringLiteral("excluded")).toBool());
        EXPECT_FALSE(t.toObject().contains(QStringLiteral("excluded_reason")));
    }
}

TEST(HandCli, SpeedTestRecoversTheSimulatorsTruthWithin2ms)
{
    // Measured against the simulator's own ground truth for the same strokes (not the paper's
    // numbers), so a 2 ms error in the analysis fails here.
    const CliRun r = cli({QStringLiteral("speedtest"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--trials"),
                          QStringLiteral("5")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    const QJsonObject s = o.value(QStringLiteral("summary")).toObject();
    const QJsonObject truth = o.value(QStringLiteral("simulator")).toObject();
    for (const char *name : {"latency", "flexion", "extension", "backlash"}) {
        const double t = truth.value(QLatin1String(name) + QLatin1String("_ms")).toDouble(-1);
        ASSERT_GT(t, 0) << name;
        EXPECT_NEAR(msOf(s, name), t, 2.0) << name;
        EXPECT_TRUE(s.value(QLatin1String(name)).toObject().contains(QStringLiteral("std_ms"))) << name;
    }
    for (const QJsonValue &trial : o.value(QStringLiteral("trials")).toArray())
        for (const char *field : {"latency_ms", "flexion_ms", "extension_ms", "backlash_ms"})
            EXPECT_TRUE(trial.toObject().value(QLatin1String(field)).isDouble()) << field;
    EXPECT_FALSE(r.out.contains("null"));
}

TEST(HandCli, SpeedTestTimesFlexionFromAFlexSensorPort)
{
    // The real-hand set-up: servos on one serial port, the flex sensor streaming text lines on
    // another (here both are dextra-sim's ptys, in real time).
    SimProcess sim({QStringLiteral("--flex")});
    ASSERT_FALSE(sim.path().isEmpty());
    const QString flexPty = flexPtyOf(sim);
    ASSERT_TRUE(flexPty.startsWith(QStringLiteral("/dev/pts/"))) << flexPty.toStdString();
    const CliRun r = cli({QStringLiteral("speedtest"), QStringLiteral("--port"), sim.path(), QStringLiteral("--timeout"),
                          QStringLiteral("50"), QStringLiteral("--trials"), QStringLiteral("3"), QStringLiteral("--flex"), flexPty,
                          QStringLiteral("--flex-columns"), QStringLiteral("0,1,2")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_TRUE(o.value(QStringLiteral("flex_sensor")).toBool());
    EXPECT_EQ(o.value(QStringLiteral("flex_port")).toString(), flexPty);
    EXPECT_GT(o.value(QStringLiteral("flex_lines")).toInt(), 1000); // ~1 kHz for ~3.5 s
    EXPECT_EQ(o.value(QStringLiteral("trials")).toArray().size(), 3);
    // Real time over two ptys: a loaded machine adds jitter, and one stalled transaction can
    // delay one trial's first encoder sample, so the medians of the trials are checked (the
    // virtual-clock test holds every trial to 2 ms).
    const QJsonArray trials = o.value(QStringLiteral("trials")).toArray();
    const auto median = [&trials](const char *field) {
        std::vector<double> v;
        for (const QJsonValue &t : trials)
            v.push_back(t.toObject().value(QLatin1String(field)).toDouble(-1));
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
#ifndef DEXTRA_SANITIZED
    // Figures of two real-time processes over ptys: with both under ASan they measure its
    // overhead (latency 24–34 ms), not the servo model, which the virtual-clock test above
    // holds to 2 ms in every build.
    EXPECT_NEAR(median("latency_ms"), 18, 4);
    EXPECT_NEAR(median("flexion_ms"), 54, 8);
    EXPECT_NEAR(median("extension_ms"), 97, 8);
    EXPECT_NEAR(median("backlash_ms"), 9, 5);
#endif
    for (const QJsonValue &t : trials)
        for (const char *field : {"latency_ms", "flexion_ms", "extension_ms"})
            EXPECT_GT(t.toObject().value(QLatin1String(field)).toDouble(-1), 0) << field;
    EXPECT_FALSE(r.out.contains("nan"));
    EXPECT_FALSE(r.out.contains("null"));
}

TEST(HandCli, SpeedTestFlexErrorsAreOneLineWithTheCliExitCodes)
{
    SimProcess sim({QStringLiteral("--flex")});
    ASSERT_FALSE(sim.path().isEmpty());
    const QString flexPty = flexPtyOf(sim);
    SimProcess silent; // a pty that never sends a flex line
    ASSERT_FALSE(silent.path().isEmpty());
    const auto speedtest = [&](QStringList extra, const QString &port) {
        QStringList args{QStringLiteral("speedtest"), QStringLiteral("--port"), port, QStringLiteral("--timeout"), QStringLiteral("50"),
                         QStringLiteral("--trials"), QStringLiteral("2")};
        return cli(args + extra);
    };
    // Usage errors (2).
    expectOneLineError(speedtest({QStringLiteral("--flex"), flexPty}, QStringLiteral("sim")), 2, "--port sim");
    expectOneLineError(speedtest({QStringLiteral("--flex"), flexPty, QStringLiteral("--flex-columns"), QStringLiteral("0,x")}, sim.path()),
                       2, "--flex-columns");
    expectOneLineError(speedtest({QStringLiteral("--flex"), flexPty, QStringLiteral("--flex-columns"), QStringLiteral("1")}, sim.path()),
                       2, "--flex-columns");
    expectOneLineError(speedtest({QStringLiteral("--flex-baud"), QStringLiteral("9600")}, sim.path()), 2, "--flex-baud needs --flex");
    expectOneLineError(speedtest({QStringLiteral("--flex"), flexPty, QStringLiteral("--flex-scale"), QStringLiteral("nan")}, sim.path()),
                       2, "--flex-scale");
    expectOneLineError(speedtest({QStringLiteral("--flex"), flexPty, QStringLiteral("--flex-timeout"), QStringLiteral("0")}, sim.path()),
                       2, "--flex-timeout");
    // Runtime errors (1): a port that does not exist, one that is silent, lines that do not fit.
    expectOneLineError(speedtest({QStringLiteral("--flex"), QStringLiteral("/dev/no-such-flex")}, sim.path()), 1, "/dev/no-such-flex");
    expectOneLineError(speedtest({QStringLiteral("--flex"), silent.path(), QStringLiteral("--flex-timeout"), QStringLiteral("0.5")}, sim.path()),
                       1, "no flex-sensor lines within 0.5 s");
    const CliRun wrong = speedtest({QStringLiteral("--flex"), flexPty, QStringLiteral("--flex-columns"), QStringLiteral("0,7"),
                                    QStringLiteral("--flex-timeout"), QStringLiteral("0.5")},
                                   sim.path());
    expectOneLineError(wrong, 1, "not matching --flex-columns 0,7");
    EXPECT_TRUE(wrong.err.contains(flexPty.toUtf8()));
    // A column that parses but is motor 2's sensor while motor 1 moves: no flex timings is an error.
    expectOneLineError(speedtest({QStringLiteral("--flex"), flexPty, QStringLiteral("--flex-columns"), QStringLiteral("0,2")}, sim.path()),
                       1, "did not go");
}

TEST(HandCli, JogByMovesFromTheGoalTheServoHolds)
{
    const int ext = 2185; // the simulated hand rests at the firmware's extension
    CliRun r = cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"),
                    QStringLiteral("1"), QStringLiteral("--by"), QStringLiteral("-10")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json().value(QStringLiteral("from")).toInt(), ext);
    EXPECT_EQ(r.json().value(QStringLiteral("to")).toInt(), ext - 10);
    EXPECT_NEAR(r.json().value(QStringLiteral("position")).toInt(), ext - 10, 2);

    r = cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"),
             QStringLiteral("1"), QStringLiteral("--by"), QStringLiteral("5000")});
    EXPECT_EQ(r.exitCode, 2); // outside −4095…4095
    r = cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"),
             QStringLiteral("1"), QStringLiteral("--by"), QStringLiteral("1"), QStringLiteral("--to"), QStringLiteral("2000")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("either --to STEP or --by STEPS"));
}

TEST(HandCli, CaptureRecordsEveryFrameAndMonitorShowsItWithTheMonitorsFilters)
{
    QTemporaryDir dir;
    const QString capture = dir.filePath(QStringLiteral("jog.capture"));
    CliRun r = cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"),
                    QStringLiteral("1"), QStringLiteral("--to"), QStringLiteral("2300"), QStringLiteral("--capture"), capture});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const qint64 transactions = qint64(r.json().value(QStringLiteral("bus")).toObject().value(QStringLiteral("transactions")).toDouble());

    r = cli({QStringLiteral("monitor"), capture, QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray all = r.json().value(QStringLiteral("items")).toArray();
    int requests = 0;
    bool goalSent = false;
    for (const QJsonValue &v : all) {
        const QJsonObject f = v.toObject();
        EXPECT_EQ(f.value(QStringLiteral("verdict")).toString(), QStringLiteral("ok")) << f.value(QStringLiteral("bytes")).toString().toStdString();
        EXPECT_EQ(f.value(QStringLiteral("source")).toString(), QStringLiteral("dextra-cli_jog"));
        if (f.value(QStringLiteral("dir")).toString() == QLatin1String("tx")) {
            ++requests;
            goalSent = goalSent || f.value(QStringLiteral("decoded")).toString().contains(QStringLiteral("goal_position=2300"));
        }
    }
    EXPECT_GE(requests, transactions); // every transaction sent at least one request
    EXPECT_TRUE(goalSent);
    EXPECT_EQ(r.json().value(QStringLiteral("rejected")).toInt(), 0);
    EXPECT_EQ(r.json().value(QStringLiteral("shown")).toInt(), all.size());

    // Only WRITE requests and their replies: the goal write is among them, no READ is.
    r = cli({QStringLiteral("monitor"), capture, QStringLiteral("--json"), QStringLiteral("--instruction"), QStringLiteral("write")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray writes = r.json().value(QStringLiteral("items")).toArray();
    ASSERT_FALSE(writes.isEmpty());
    EXPECT_LT(writes.size(), all.size());
    for (const QJsonValue &v : writes) {
        const QJsonObject f = v.toObject();
        if (f.value(QStringLiteral("dir")).toString() == QLatin1String("tx")) {
            EXPECT_EQ(f.value(QStringLiteral("code")).toInt(), 3);
        }
    }
    // A clean bus has no errors; the text table ends with the counts.
    r = cli({QStringLiteral("monitor"), capture, QStringLiteral("--errors")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("0 of %1 frames shown, 0 rejected").arg(all.size()).toUtf8())) << r.out.toStdString();
    r = cli({QStringLiteral("monitor"), capture, QStringLiteral("--id"), QStringLiteral("2"), QStringLiteral("--json")});
    EXPECT_EQ(r.json().value(QStringLiteral("shown")).toInt(), 0); // jog spoke to servo 1 only

    // Bad input: one line naming what is wrong.
    expectOneLineError(cli({QStringLiteral("monitor"), capture, QStringLiteral("--instruction"), QStringLiteral("JUMP")}), 2, "JUMP");
    expectOneLineError(cli({QStringLiteral("monitor"), capture, QStringLiteral("--id"), QStringLiteral("300")}), 2, "--id");
    QFile cut(dir.filePath(QStringLiteral("cut.capture")));
    ASSERT_TRUE(cut.open(QIODevice::WriteOnly));
    cut.write("# dextra-bus-capture 1\n12 tx 1 1 ok - x FF FF 01 02 01 F\n");
    cut.close();
    expectOneLineError(cli({QStringLiteral("monitor"), cut.fileName()}), 1, "line 2");
    expectOneLineError(cli({QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"), QStringLiteral("1"),
                            QStringLiteral("--to"), QStringLiteral("2300"), QStringLiteral("--capture"), dir.filePath(QStringLiteral("no/such/dir/x"))}),
                       1, "--capture");
}
