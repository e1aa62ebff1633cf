// SPDX-License-Identifier: GPL-3.0-or-later
// The speed test's table and the Play latency log: written by their writer, read back by their
// reader to be drawn, refused with the line and the reason when damaged.
#include "dextra/formats/columns.h"
#include "dextra/formats/latencylog.h"
#include "dextra/formats/speedtesttable.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace dextra;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SpeedTestResult twoTrials()
{
    SpeedTestResult r;
    TrialTimings a;
    a.latency = 0.018;
    a.extensionLatency = 0.017;
    a.motorFlexion = 0.05;
    a.motorExtension = 0.052;
    a.hasFlex = true;
    a.flexion = 0.054;
    a.extension = 0.06;
    a.backlash = 0.004;
    TrialTimings b = a;
    b.latency = 0.02;
    b.motorExtension = 0; // not timed: an empty field
    b.excludedBecause = QStringLiteral("latency \"far\" out, 9σ");
    r.trials = {a, b};
    r.latency = {0.018, kNaN};
    r.hasFlex = true;
    r.excludedTrials = 1;
    r.bandTime = {0, 0.001, 0.002};
    r.flexionBand = {{0, 0}, {0.5, 0.01}, {1, 0}};
    r.extensionBand = {{1, 0}, {0.4, 0.02}, {0, 0}};
    return r;
}

} // namespace

TEST(SpeedTestTable, WrittenThenReadAsTheBandWithTheTimingsInItsHeader)
{
    const QByteArray table = speedTestTable(twoTrials(), QStringLiteral("3.5 robust σ"));
    EXPECT_TRUE(table.startsWith(kSpeedTestMagic));
    EXPECT_FALSE(table.contains("nan"));
    EXPECT_TRUE(table.contains("rule: 3.5 robust σ"));
    EXPECT_TRUE(table.contains("2,20.000,17.000,54.000,60.000,4.000,50.000,,1,\"latency \"\"far\"\" out, 9σ\"\n"))
        << table.toStdString();
    Result<ColumnTable> back = parseSpeedTestTable(table, QStringLiteral("s.csv"));
    ASSERT_TRUE(back) << back.errorString().toStdString();
    EXPECT_EQ(back->rows, 3u);
    EXPECT_DOUBLE_EQ(back->time()[2], 0.002);
    const int mean = back->columnIndex(QStringLiteral("flexion_mean"));
    ASSERT_GE(mean, 0);
    EXPECT_DOUBLE_EQ(back->columns[std::size_t(mean)].values[1], 0.5);
    EXPECT_EQ(back->header.value(QStringLiteral("trials")), QStringLiteral("2"));
    // The std of the latency does not exist (NaN): an empty field, so only the mean is shown.
    EXPECT_EQ(back->header.value(QStringLiteral("latency_ms")), QStringLiteral("18.000"));
    EXPECT_TRUE(back->header.value(QStringLiteral("outliers")).startsWith(QStringLiteral("1 of 2")));
}

TEST(SpeedTestTable, DamagedTablesAreRefusedWithTheLine)
{
    QByteArray table = speedTestTable(twoTrials(), QStringLiteral("rule"));
    const auto error = [](const QByteArray &bytes) { return parseSpeedTestTable(bytes, QStringLiteral("s.csv")).errorString(); };
    EXPECT_TRUE(error("# dextra-log 1\n").contains(QStringLiteral("not a speed test")));
    QByteArray badTrial = table;
    badTrial.replace("\n2,", "\nx,");
    EXPECT_TRUE(error(badTrial).contains(QStringLiteral("line 5"))) << error(badTrial).toStdString();
    QByteArray badBand = table;
    badBand.replace("\n1.000,", "\nsoon,");
    EXPECT_TRUE(error(badBand).contains(QStringLiteral("'soon' is not a number"))) << error(badBand).toStdString();
    const QByteArray noBand = table.left(table.indexOf("\ntime_ms"));
    EXPECT_TRUE(error(noBand).contains(QStringLiteral("no 'time_ms"))) << error(noBand).toStdString();
}

TEST(LatencyLog, EachThrowIsOnDiskAtOnceAndReadBackAsAnEvent)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("latency.csv"));
    LatencyLogWriter log;
    ASSERT_TRUE(log.open(path, {QStringLiteral("output: sim")}));
    LatencyRecord a;
    a.throwIndex = 1;
    a.human = QStringLiteral("rock");
    a.hand = QStringLiteral("paper");
    a.outcome = QStringLiteral("win");
    a.received = 10.5;
    a.sent = true;
    a.toCommand = 0.004;
    a.toArrival = 0.120;
    a.total = 0.124;
    a.output = QStringLiteral("sim");
    ASSERT_TRUE(log.write(a));
    LatencyRecord b = a;
    b.throwIndex = 2;
    b.received = 12.25;
    b.sent = false;
    b.toArrival.reset();
    b.total.reset();
    b.confidence = kNaN;
    b.error = QStringLiteral("link down,\n\"bus\"");
    ASSERT_TRUE(log.write(b));
    // Not closed: both throws are already in the file.
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    EXPECT_FALSE(bytes.contains("nan"));
    EXPECT_TRUE(bytes.endsWith("2,rock,paper,win,,,12.250000,0,,,,0,0,0,0,sim,\"link down, \"\"bus\"\"\"\n")) << bytes.toStdString();
    Result<ColumnTable> back = parseLatencyLog(bytes, path);
    ASSERT_TRUE(back) << back.errorString().toStdString();
    ASSERT_EQ(back->rows, 2u);
    const int total = back->columnIndex(QStringLiteral("total_ms"));
    EXPECT_DOUBLE_EQ(back->columns[std::size_t(total)].values[0], 124.0);
    EXPECT_TRUE(std::isnan(back->columns[std::size_t(total)].values[1])); // not sent: no arrival, never 0
    ASSERT_EQ(back->events.size(), 2u);
    EXPECT_EQ(back->events[1].text, QStringLiteral("throw 2: rock → paper, win (link down, \"bus\")"));
    EXPECT_EQ(back->header.value(QStringLiteral("comments")), QStringLiteral("output: sim"));
}

TEST(LatencyLog, DamagedLogsAreRefusedWithTheLineAndTheColumn)
{
    const QByteArray head = QByteArray(kLatencyLogMagic) + "; times in ms\n" + latencyLogColumnLine();
    const auto error = [](const QByteArray &bytes) { return parseLatencyLog(bytes, QStringLiteral("l.csv")).errorString(); };
    const QString time = error(head + "1,rock,paper,win,1,,x,1,4,120,124,0,0,0,0,sim,\n");
    EXPECT_TRUE(time.contains(QStringLiteral("line 3")) && time.contains(QStringLiteral("received_s"))) << time.toStdString();
    const QString fields = error(head + "1,rock\n");
    EXPECT_TRUE(fields.contains(QStringLiteral("expected 17 fields, got 2"))) << fields.toStdString();
    EXPECT_TRUE(error(head).contains(QStringLiteral("no throws")));
    const QString order = error(head + "1,rock,paper,win,1,,2,1,4,120,124,0,0,0,0,sim,\n2,rock,paper,win,1,,1,1,4,120,124,0,0,0,0,sim,\n");
    EXPECT_TRUE(order.contains(QStringLiteral("line 4")) && order.contains(QStringLiteral("does not increase"))) << order.toStdString();
}

TEST(ColumnRangeCsv, TheChosenRowsWithEmptyFieldsForMissingValues)
{
    ColumnTable t;
    t.columns = {{QStringLiteral("time_s"), {}}, {QStringLiteral("id1_position"), {}}};
    for (double v : {0.0, 0.5, 1.0, 1.5}) {
        t.columns[0].values.push_back(v);
        t.columns[1].values.push_back(v == 1.0 ? kNaN : 2000 + v * 2);
    }
    t.rows = 4;
    EXPECT_EQ(columnRangeCsv(t, 1, 3, QStringLiteral("run.csv"), 0.4, 1.2),
              "# exported from run.csv, time 0.4 to 1.2 s\ntime_s,id1_position\n0.5,2001\n1,\n");
}
