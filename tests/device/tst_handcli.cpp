// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli's hand commands as a user runs them: JSON on stdout, exit codes, one stderr line.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QFile>

#include <gtest/gtest.h>

#include "clirun.h"

namespace {

using dextra::test::CliRun;

CliRun cli(const QStringList &args)
{
    return dextra::test::runCli(args);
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
