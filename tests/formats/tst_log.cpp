// SPDX-License-Identifier: GPL-3.0-or-later
// The Dextra log: what LogWriter writes, parseLog reads back as written, and a damaged file is
// refused with its line and column.
#include "dextra/formats/log.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

namespace {

LogHeader twoServos(LogBlock block)
{
    LogHeader h;
    h.transport = QStringLiteral("test transport");
    h.rate = 250;
    h.scheduling = QStringLiteral("normal");
    h.ids = {1, 2};
    h.block = block;
    MotorCalibration one;
    one.id = 1;
    one.stepRef = 2100;
    one.thetaRef = 0.25;
    one.direction = -1;
    one.minStep = 1000;
    one.maxStep = 3000;
    MotorCalibration two;
    two.id = 2;
    h.calibrations = {{one, false}, {two, true}};
    h.designJson = R"({"format":"dextra-design","version":1})";
    return h;
}

ServoSample intact(int id, int position, double theta)
{
    ServoSample s;
    s.id = id;
    s.ok = true;
    s.position = position;
    s.speed = -40;
    s.load = 12;
    s.voltage = 7.4;
    s.temperature = 31;
    s.status = 0;
    s.theta = theta;
    return s;
}

QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

TEST(Log, WhatTheWriterWritesTheReaderReadsBackAsWritten)
{
    for (const LogBlock block : {LogBlock::Position, LogBlock::Motion, LogBlock::Full}) {
        SCOPED_TRACE(int(block));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("run.csv"));
        {
            LogWriter w;
            ASSERT_TRUE(w.open(path, twoServos(block)));
            LogRow first;
            first.time = 0.001234;
            first.servos = {intact(1, 2048, 0.5), ServoSample{2}};
            first.event = QStringLiteral("goal 1 2465, then\nmore");
            w.append(first);
            LogRow second;
            second.time = 0.005;
            second.servos = {intact(1, 2050, 0.51), intact(2, 1990, -0.125)};
            second.hasFlex = true;
            second.flexTime = 0.0049;
            second.flexMv[0] = 812.34;
            second.flexMv[1] = 90;
            w.append(second);
            w.close(QStringLiteral("unplugged"), LogTotals{2, 1, 3, 4, 5, 6, 7, 8, 9, 10});
        }
        const QByteArray bytes = fileBytes(path);
        EXPECT_FALSE(bytes.contains("nan"));
        Result<LogFile> log = parseLog(bytes, path);
        ASSERT_TRUE(log) << log.errorString().toStdString();
        EXPECT_EQ(log->version, kLogVersion);
        EXPECT_EQ(log->header.value(QStringLiteral("transport")), QStringLiteral("test transport"));
        EXPECT_EQ(log->header.value(QStringLiteral("rate_hz")), QStringLiteral("250"));
        ASSERT_TRUE(log->designJson);
        EXPECT_EQ(*log->designJson, twoServos(block).designJson);
        ASSERT_EQ(log->rows, 2u);
        EXPECT_DOUBLE_EQ(log->time()[0], 0.001234);
        ASSERT_EQ(log->servos.size(), 2u);
        const LoggedServo &one = log->servos[0];
        EXPECT_FALSE(one.defaultCalibration);
        EXPECT_EQ(one.calibration.stepRef, 2100);
        EXPECT_EQ(one.calibration.direction, -1);
        EXPECT_EQ(one.calibration.maxStep, 3000);
        EXPECT_TRUE(log->servos[1].defaultCalibration);
        EXPECT_EQ(one.speed >= 0, block != LogBlock::Position);
        EXPECT_EQ(one.temperature >= 0, block == LogBlock::Full);
        const auto value = [&](int column, std::size_t row) { return log->columns[std::size_t(column)].values[row]; };
        EXPECT_EQ(value(one.position, 1), 2050);
        EXPECT_DOUBLE_EQ(value(one.theta, 1), 0.51);
        // The lost sample: ok 0 and every field empty, read as NaN, never as a value.
        const LoggedServo &two = log->servos[1];
        EXPECT_EQ(value(two.ok, 0), 0);
        EXPECT_TRUE(std::isnan(value(two.position, 0)));
        EXPECT_EQ(value(two.position, 1), 1990);
        if (block == LogBlock::Full) {
            EXPECT_DOUBLE_EQ(value(one.voltage, 0), 7.4);
        }
        // No flex sample in the first row: empty, not 0.
        EXPECT_TRUE(std::isnan(value(log->flex1, 0)));
        EXPECT_DOUBLE_EQ(value(log->flex1, 1), asLogged(812.34, 1));
        ASSERT_EQ(log->events.size(), 1u);
        EXPECT_EQ(log->events[0].text, QStringLiteral("goal 1 2465; then more"));
        EXPECT_EQ(log->stopped, QStringLiteral("unplugged"));
        EXPECT_TRUE(log->finished());
        EXPECT_EQ(log->summary.value(QStringLiteral("lost")), QStringLiteral("1"));
        EXPECT_EQ(log->summary.value(QStringLiteral("unconfirmed")), QStringLiteral("10"));
        EXPECT_FALSE(log->truncated);
    }
}

TEST(Log, ColumnLineNamesEveryFieldOfTheBlock)
{
    EXPECT_EQ(logColumnLine({3}, LogBlock::Position), "time_s,id3_ok,id3_position,id3_theta_rad,flex_time_s,flex1_mv,flex2_mv,event\n");
    EXPECT_EQ(logColumnLine({1}, LogBlock::Full),
              "time_s,id1_ok,id1_position,id1_theta_rad,id1_speed,id1_load,id1_voltage,id1_temperature,id1_status,"
              "flex_time_s,flex1_mv,flex2_mv,event\n");
}

TEST(Log, RowsUntilFlushedAreNotOnDiskAndACutLastRowIsDropped)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("cut.csv"));
    LogWriter w;
    ASSERT_TRUE(w.open(path, twoServos(LogBlock::Position)));
    const QByteArray headerOnly = fileBytes(path);
    LogRow row;
    row.time = 0.5;
    row.servos = {intact(1, 2000, 0.1), intact(2, 2001, 0.2)};
    w.append(row);
    EXPECT_EQ(fileBytes(path), headerOnly);
    w.flush();
    const QByteArray withRow = fileBytes(path);
    EXPECT_TRUE(withRow.endsWith(logRowLine(row, LogBlock::Position)));
    // The file ends inside a second row, as an unplug leaves it: that row is dropped, and the
    // missing trailer says the recording did not finish.
    const QByteArray cut = withRow + logRowLine(row, LogBlock::Position).left(7);
    Result<LogFile> log = parseLog(cut, path);
    ASSERT_TRUE(log) << log.errorString().toStdString();
    EXPECT_EQ(log->rows, 1u);
    EXPECT_TRUE(log->truncated);
    EXPECT_FALSE(log->finished());
}

TEST(Log, DamagedLogsAreRefusedWithTheLineAndTheColumn)
{
    const QByteArray head = "# dextra-log 1\n# design: none\ntime_s,id1_ok,id1_position,id1_theta_rad,flex_time_s,flex1_mv,flex2_mv,event\n";
    const auto error = [](const QByteArray &bytes) { return parseLog(bytes, QStringLiteral("l.csv")).errorString(); };
    EXPECT_TRUE(error("").contains(QStringLiteral("empty")));
    EXPECT_TRUE(error("# dextra-log 2\n").contains(QStringLiteral("version 2")));
    EXPECT_TRUE(error("time,x\n").contains(QStringLiteral("line 1")));
    const QString field = error(head + "0.1,1,abc,0.1,,,,\n");
    EXPECT_TRUE(field.contains(QStringLiteral("line 4")) && field.contains(QStringLiteral("id1_position"))) << field.toStdString();
    const QString lost = error(head + "0.1,0,2000,,,,,\n");
    EXPECT_TRUE(lost.contains(QStringLiteral("marked lost"))) << lost.toStdString();
    const QString back = error(head + "0.2,1,1,0,,,,\n0.1,1,1,0,,,,\n");
    EXPECT_TRUE(back.contains(QStringLiteral("line 5")) && back.contains(QStringLiteral("does not come after"))) << back.toStdString();
    EXPECT_TRUE(error(head + "0.1,1,1\n").contains(QStringLiteral("expected 8 fields, got 3")));
    EXPECT_TRUE(error(QByteArray("# dextra-log 1\n\0", 16)).contains(QStringLiteral("binary")));
}
