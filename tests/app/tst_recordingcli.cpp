// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli analyze and compare-log on a log that dextra-cli log just recorded.
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

#include "clirun.h"

using dextra::test::CliRun;
using dextra::test::runCli;

namespace {

const QString kTable3 = QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json");

QString recordLog(const QTemporaryDir &dir)
{
    const QString out = dir.filePath(QStringLiteral("run.csv"));
    const CliRun r = runCli({QStringLiteral("log"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--rate"),
                             QStringLiteral("500"), QStringLiteral("--duration"), QStringLiteral("1"), QStringLiteral("--out"),
                             out, QStringLiteral("--design"), kTable3});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    return out;
}

} // namespace

TEST(RecordingCli, AnalyzeSummarisesARecordedLog)
{
    QTemporaryDir dir;
    const QString log = recordLog(dir);
    const CliRun r = runCli({QStringLiteral("analyze"), log});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o.value(QStringLiteral("format")).toString(), QStringLiteral("dextra-log"));
    EXPECT_EQ(o.value(QStringLiteral("rows")).toInt(), 500);
    EXPECT_NEAR(o.value(QStringLiteral("achieved_rate_hz")).toDouble(), 500, 5);
    EXPECT_EQ(o.value(QStringLiteral("lost_samples")).toInt(), 0);
    EXPECT_FALSE(o.value(QStringLiteral("cut")).toBool());
    EXPECT_TRUE(o.value(QStringLiteral("has_design")).toBool());
    const QJsonArray servos = o.value(QStringLiteral("servos")).toArray();
    ASSERT_EQ(servos.size(), 2);
    EXPECT_EQ(servos[0].toObject().value(QStringLiteral("id")).toInt(), 1);
    EXPECT_TRUE(servos[0].toObject().value(QStringLiteral("position_min")).isDouble());
    EXPECT_FALSE(r.out.contains("nan"));
}

TEST(RecordingCli, AnalyzeSaysTheFileWasCutAndRefusesForeignFiles)
{
    QTemporaryDir dir;
    const QString log = recordLog(dir);
    QFile f(log);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QByteArray bytes = f.readAll();
    f.close();
    bytes.truncate(bytes.size() / 2); // an unplug mid-row
    const QString cut = dir.filePath(QStringLiteral("cut.csv"));
    QFile c(cut);
    ASSERT_TRUE(c.open(QIODevice::WriteOnly));
    c.write(bytes);
    c.close();
    const CliRun r = runCli({QStringLiteral("analyze"), cut});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.json().value(QStringLiteral("cut")).toBool());
    EXPECT_TRUE(r.json().value(QStringLiteral("truncated_last_line")).toBool());

    const CliRun foreign = runCli({QStringLiteral("analyze"), kTable3});
    EXPECT_EQ(foreign.exitCode, 1);
    EXPECT_TRUE(foreign.err.contains("line 1: not a Dextra log")) << foreign.err.toStdString();
    EXPECT_EQ(foreign.err.count('\n'), 1);
    EXPECT_EQ(runCli({QStringLiteral("analyze")}).exitCode, 2);
}

TEST(RecordingCli, CompareLogReportsPerMotorAgainstTheDesign)
{
    QTemporaryDir dir;
    const QString log = recordLog(dir);
    const CliRun r = runCli({QStringLiteral("compare-log"), log, kTable3});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_GT(o.value(QStringLiteral("delta_theta_a")).toDouble(), 0.2);
    const QJsonArray motors = o.value(QStringLiteral("motors")).toArray();
    ASSERT_EQ(motors.size(), 2);
    for (const QJsonValue &v : motors) {
        const QJsonObject m = v.toObject();
        for (const char *key : {"start_offset", "stroke_shortfall", "over_flex_used", "extension_theta", "flexion_theta"})
            EXPECT_TRUE(m.value(QLatin1String(key)).isDouble()) << key;
        EXPECT_TRUE(m.contains(QStringLiteral("stalled_s")));
    }
    EXPECT_EQ(runCli({QStringLiteral("compare-log"), log}).exitCode, 2);
}

TEST(RecordingCli, AnalyzeSpeedtestGivesTheLiveSpeedTestsNumbers)
{
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("speedtest.csv"));
    const CliRun live = runCli({QStringLiteral("speedtest"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--trials"),
                                QStringLiteral("4"), QStringLiteral("--log"), log});
    ASSERT_EQ(live.exitCode, 0) << live.err.toStdString();
    const CliRun offline = runCli({QStringLiteral("analyze"), log, QStringLiteral("--speedtest")});
    ASSERT_EQ(offline.exitCode, 0) << offline.err.toStdString();
    const QJsonObject a = live.json();
    const QJsonObject b = offline.json().value(QStringLiteral("speedtest")).toObject();
    ASSERT_EQ(a.value(QStringLiteral("trials")).toArray().size(), 4);
    for (const char *key : {"trials", "summary", "excluded_trials", "included_trials", "outlier_rule", "flex_sensor",
                            "thresholds", "lost_samples"})
        EXPECT_EQ(b.value(QLatin1String(key)), a.value(QLatin1String(key))) << key;
    EXPECT_TRUE(b.value(QStringLiteral("flex_sensor")).toBool());

    const CliRun half = runCli({QStringLiteral("analyze"), log, QStringLiteral("--speedtest"), QStringLiteral("--flexion"),
                                QStringLiteral("2465")});
    EXPECT_EQ(half.exitCode, 2);
    const CliRun other = runCli({QStringLiteral("analyze"), log, QStringLiteral("--speedtest"), QStringLiteral("--id"),
                                 QStringLiteral("2")});
    EXPECT_EQ(other.exitCode, 1);
    EXPECT_TRUE(other.err.contains("servo 2 is not in the log")) << other.err.toStdString();
}

TEST(RecordingCli, CompareLogFitsTheFlexSensorOfASpeedTestLog)
{
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("speedtest.csv"));
    const CliRun live = runCli({QStringLiteral("speedtest"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--trials"),
                                QStringLiteral("3"), QStringLiteral("--log"), log});
    ASSERT_EQ(live.exitCode, 0) << live.err.toStdString();
    const CliRun r = runCli({QStringLiteral("compare-log"), log, kTable3});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray motors = r.json().value(QStringLiteral("motors")).toArray();
    ASSERT_EQ(motors.size(), 1);
    const QJsonObject m = motors[0].toObject();
    EXPECT_TRUE(m.value(QStringLiteral("suggested_calibration")).isObject());
    const QJsonObject fit = m.value(QStringLiteral("flex_fit")).toObject();
    ASSERT_FALSE(fit.isEmpty()) << m.value(QStringLiteral("flex_fit_error")).toString().toStdString();
    EXPECT_EQ(fit.value(QStringLiteral("column")).toString(), QStringLiteral("flex1_mv"));
    for (const char *key : {"reading_extended_mv", "reading_flexed_mv", "designed_pull_m", "onset_pull_m", "full_pull_m",
                            "slack_m", "stretch_m"})
        EXPECT_TRUE(fit.value(QLatin1String(key)).isDouble()) << key;
    EXPECT_GT(fit.value(QStringLiteral("samples")).toInt(), 100);
    // The simulated finger follows the design's pull (flexion = pull / ΔL): no slack to speak of.
    EXPECT_LT(std::abs(fit.value(QStringLiteral("slack_m")).toDouble()), 0.003) << r.out.toStdString();
    const QJsonArray points = fit.value(QStringLiteral("points")).toArray();
    ASSERT_EQ(points.size(), 41);
    for (qsizetype i = 1; i < points.size(); ++i)
        EXPECT_GE(points[i].toObject().value(QStringLiteral("flexion")).toDouble(),
                  points[i - 1].toObject().value(QStringLiteral("flexion")).toDouble());
    EXPECT_DOUBLE_EQ(points.last().toObject().value(QStringLiteral("flexion")).toDouble(), 1.0);
    EXPECT_FALSE(r.out.contains("nan"));
}
