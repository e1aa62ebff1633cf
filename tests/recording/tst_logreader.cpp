// SPDX-License-Identifier: GPL-3.0-or-later
// The log reader on logs DataLogger wrote against the simulated hand, and on damaged ones.
#include "dextra/sim/simtransport.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/datalogger.h"
#include "dextra/bus/transport.h"
#include "dextra/recording/recording.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace dextra;

namespace {

/// Logs `seconds` of the simulated hand (virtual clock) with `block`; returns the rows the
/// logger produced, the file in `path`.
std::vector<LogRow> writeLog(const QString &path, double seconds, LogBlock block, double corruptRate = 0)
{
    SimTransport sim;
    EXPECT_TRUE(sim.open());
    sim.simulator()->faults().corruptRate = corruptRate;
    BusController bus(sim);
    LogOptions o;
    o.rate = 500;
    o.block = block;
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    EXPECT_TRUE(logger.openCsv(path));
    std::vector<LogRow> rows;
    const int n = int(seconds * o.rate);
    for (int i = 0; i < n; ++i) {
        if (i == n / 2)
            logger.addEvent(QStringLiteral("goal 1 2465"));
        auto row = logger.step();
        EXPECT_TRUE(row.ok());
        if (row)
            rows.push_back(*row);
    }
    logger.finish();
    return rows;
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return f.readAll();
}

} // namespace

TEST(LogReader, ReadsBackEveryValueTheLoggerWrote)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("log.csv"));
    for (LogBlock block : {LogBlock::Position, LogBlock::Motion, LogBlock::Full}) {
        const std::vector<LogRow> rows = writeLog(path, 0.4, block);
        Result<Recording> r = readRecording(path);
        ASSERT_TRUE(r.ok()) << r.errorString().toStdString();
        const Recording &rec = r.value();
        EXPECT_EQ(rec.version, 1);
        EXPECT_TRUE(rec.finished());
        EXPECT_FALSE(rec.truncated);
        ASSERT_EQ(rec.rows, rows.size());
        ASSERT_EQ(rec.servos.size(), 2u);
        EXPECT_EQ(rec.header.value(QStringLiteral("rate_hz")), QStringLiteral("500"));
        EXPECT_EQ(rec.summary.value(QStringLiteral("rows")).toULongLong(), rows.size());
        ASSERT_EQ(rec.events.size(), 1u);
        EXPECT_EQ(rec.events[0].text, QStringLiteral("goal 1 2465"));
        EXPECT_EQ(rec.events[0].row, rows.size() / 2);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            EXPECT_NEAR(rec.time()[i], rows[i].time, 1e-6);
            for (std::size_t s = 0; s < 2; ++s) {
                const LoggedServo &servo = rec.servos[s];
                EXPECT_EQ(servo.id, rows[i].servos[s].id);
                EXPECT_EQ(rec.columns[std::size_t(servo.position)].values[i], rows[i].servos[s].position);
                EXPECT_NEAR(rec.columns[std::size_t(servo.theta)].values[i], rows[i].servos[s].theta, 1e-6);
                EXPECT_EQ(servo.speed >= 0, block != LogBlock::Position);
                EXPECT_EQ(servo.temperature >= 0, block == LogBlock::Full);
                if (block == LogBlock::Full) {
                    EXPECT_EQ(rec.columns[std::size_t(servo.temperature)].values[i], rows[i].servos[s].temperature);
                }
            }
        }
    }
}

TEST(LogReader, ALostSampleIsAGapNeverAValue)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("log.csv"));
    const std::vector<LogRow> rows = writeLog(path, 0.2, LogBlock::Motion, 0.01);
    Result<Recording> r = readRecording(path);
    ASSERT_TRUE(r.ok()) << r.errorString().toStdString();
    std::size_t lost = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        for (std::size_t s = 0; s < 2; ++s) {
            const LoggedServo &servo = r->servos[s];
            const bool ok = rows[i].servos[s].ok;
            EXPECT_EQ(r->columns[std::size_t(servo.ok)].values[i], ok ? 1.0 : 0.0);
            EXPECT_EQ(std::isnan(r->columns[std::size_t(servo.position)].values[i]), !ok);
            EXPECT_EQ(std::isnan(r->columns[std::size_t(servo.load)].values[i]), !ok);
            lost += ok ? 0 : 1;
        }
    }
    EXPECT_GT(lost, 0u);
}

TEST(LogReader, ALogCutMidRowLoadsUpToTheLastCompleteRowAndSaysSo)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("log.csv"));
    const std::vector<LogRow> rows = writeLog(path, 0.2, LogBlock::Motion);
    QByteArray bytes = readAll(path);
    // Cut inside the 50th row, as an unplug does (no trailer, no final newline).
    qsizetype at = 0;
    for (int newlines = 0; at < bytes.size(); ++at)
        if (bytes[at] == '\n' && ++newlines == 10 + 50)
            break;
    const QByteArray cut = bytes.left(at + 5);
    Result<Recording> r = parseRecording(cut, QStringLiteral("cut.csv"));
    ASSERT_TRUE(r.ok()) << r.errorString().toStdString();
    EXPECT_TRUE(r->truncated);
    EXPECT_FALSE(r->finished());
    EXPECT_GT(r->rows, 0u);
    EXPECT_LT(r->rows, rows.size());
    for (const DataColumn &c : r->columns)
        EXPECT_EQ(c.values.size(), r->rows);
}

TEST(LogReader, RefusesForeignAndDamagedFilesWithTheLineAndTheReason)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("log.csv"));
    writeLog(path, 0.05, LogBlock::Motion);
    const QByteArray good = readAll(path);
    const qsizetype columns = good.indexOf("\ntime_s,") + 1;
    const qsizetype firstRow = good.indexOf('\n', columns) + 1;
    const qsizetype secondRow = good.indexOf('\n', firstRow) + 1;
    const QByteArray row1 = good.mid(firstRow, secondRow - firstRow);
    ASSERT_GT(columns, 0);

    struct Case
    {
        const char *what;
        QByteArray bytes;
        const char *expected;
    };
    QByteArray reversed = good;
    reversed.insert(secondRow, row1); // the first row again: time goes back
    QByteArray missing = good;
    missing.replace("time_s,", "t,");
    QByteArray notNumber = good;
    notNumber.replace(firstRow, row1.indexOf(','), "abc");
    QByteArray fewer = good;
    fewer.replace(secondRow - 1, 1, "\n1,2\n");
    QByteArray lostWithValue = good;
    {
        // id1_ok is the second field: mark it lost but keep its values.
        const qsizetype comma = lostWithValue.indexOf(',', firstRow);
        lostWithValue[comma + 1] = '0';
    }
    const std::vector<Case> cases{
        {"empty", QByteArray(), "empty"},
        {"binary", QByteArray("\x7f" "ELF\x02\x01\x01\x00\x00", 9), "binary"},
        {"csv of another tool", QByteArray("time,value\n0,1\n"), "line 1: not a Dextra log"},
        {"newer version", QByteArray(good).replace("# dextra-log 1", "# dextra-log 7"), "line 1: dextra-log version 7"},
        {"header only", good.left(columns), "ends in its header"},
        {"missing time column", missing, "expected the column line"},
        {"time goes back", reversed, "does not come after"},
        {"not a number", notNumber, "column time_s: 'abc' is not a number"},
        {"too few fields", fewer, "expected 15 fields, got 2"},
        {"lost with a value", lostWithValue, "holds a value for a sample marked lost"},
    };
    for (const Case &c : cases) {
        Result<Recording> r = parseRecording(c.bytes, QStringLiteral("x.csv"));
        ASSERT_FALSE(r.ok()) << c.what;
        const QString message = r.errorString();
        EXPECT_TRUE(message.contains(QLatin1String(c.expected))) << c.what << ": " << message.toStdString();
        EXPECT_FALSE(message.contains(QLatin1Char('\n'))) << c.what;
        EXPECT_TRUE(message.startsWith(QStringLiteral("x.csv: "))) << c.what;
    }
}

// A randomised harness (the libFuzzer target reads the same function): whatever the bytes,
// the reader returns a reason or a recording whose columns all hold `rows` values with time
// strictly increasing, and never crashes.
TEST(LogReader, MutatedLogsGiveAReasonOrAConsistentRecording)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("log.csv"));
    writeLog(path, 0.1, LogBlock::Full, 0.01);
    const QByteArray good = readAll(path);
    QRandomGenerator rng(20261215);
    int accepted = 0;
    for (int i = 0; i < 3000; ++i) {
        QByteArray b = good;
        const int edits = 1 + int(rng.bounded(4));
        for (int e = 0; e < edits && !b.isEmpty(); ++e) {
            const qsizetype at = qsizetype(rng.bounded(quint32(b.size())));
            switch (rng.bounded(4)) {
            case 0: b[at] = char(rng.bounded(256)); break;
            case 1: b.remove(at, 1 + qsizetype(rng.bounded(8))); break;
            case 2: b.insert(at, char(",0123456789.-e\n#"[rng.bounded(16)])); break;
            case 3: b.truncate(at); break;
            }
        }
        Result<Recording> r = parseRecording(b, QStringLiteral("m.csv"));
        if (!r) {
            EXPECT_FALSE(r.errorString().isEmpty());
            continue;
        }
        ++accepted;
        const Recording &rec = r.value();
        for (const DataColumn &c : rec.columns)
            ASSERT_EQ(c.values.size(), rec.rows);
        for (std::size_t k = 1; k < rec.rows; ++k)
            ASSERT_GT(rec.time()[k], rec.time()[k - 1]);
        for (const DataEvent &ev : rec.events)
            ASSERT_LT(ev.row, rec.rows);
    }
    EXPECT_GT(accepted, 0); // some mutations (e.g. a changed digit) still make a valid log
}

TEST(LogReader, ReportsProgressAndCancelStopsReadingWithAReason)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("log.csv"));
    writeLog(path, 300, LogBlock::Motion); // 150 000 rows, 12 MB: read in parallel chunks
    std::vector<double> fractions;
    LogReadOptions o;
    o.progress = [&](double f) { fractions.push_back(f); };
    Result<Recording> whole = readRecording(path, o);
    ASSERT_TRUE(whole.ok()) << whole.errorString().toStdString();
    EXPECT_EQ(whole->rows, 150000u);
    ASSERT_GE(fractions.size(), 2u);
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    EXPECT_EQ(fractions.back(), 1.0);

    std::atomic<bool> cancel{true};
    LogReadOptions c;
    c.cancel = &cancel;
    Result<Recording> r = readRecording(path, c);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(r.errorString().contains(QStringLiteral("cancelled")));
}

// Large files are read in parallel chunks: the result is the logger's rows, and an error in
// the second chunk, or right at the seam between chunks, names its own line.
TEST(LogReader, ALargeLogReadInChunksIsWholeAndItsErrorsNameTheirLine)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("log.csv"));
    const std::vector<LogRow> rows = writeLog(path, 300, LogBlock::Motion);
    const QByteArray good = readAll(path);
    ASSERT_GT(good.size(), 8 << 20); // above the size read in one piece
    Result<Recording> r = parseRecording(good, QStringLiteral("big.csv"));
    ASSERT_TRUE(r.ok()) << r.errorString().toStdString();
    ASSERT_EQ(r->rows, rows.size());
    EXPECT_TRUE(r->finished());
    for (std::size_t i = 0; i < rows.size(); i += 997) {
        EXPECT_NEAR(r->time()[i], rows[i].time, 1e-6);
        EXPECT_EQ(r->columns[std::size_t(r->servos[1].position)].values[i], rows[i].servos[1].position);
    }
    ASSERT_EQ(r->events.size(), 1u);
    EXPECT_EQ(r->events[0].row, rows.size() / 2);

    // Line numbers: the column line is the last header line.
    const qsizetype dataStart = good.indexOf('\n', good.indexOf("\ntime_s,") + 1) + 1;
    const int headerLines = int(good.left(dataStart).count('\n'));
    const auto lineStart = [&](qsizetype from) { return good.indexOf('\n', from) + 1; };
    const auto repeatPreviousTime = [&](qsizetype rowStart) {
        QByteArray bad = good;
        const qsizetype previous = good.lastIndexOf('\n', rowStart - 2) + 1;
        const QByteArray time = good.mid(previous, good.indexOf(',', previous) - previous);
        bad.replace(rowStart, good.indexOf(',', rowStart) - rowStart, time);
        return bad;
    };
    // Deep in the second half, and at the first row of the second chunk (where a 2-thread read cuts).
    for (qsizetype at : {lineStart(dataStart + (good.size() - dataStart) * 9 / 10),
                         lineStart(dataStart + (good.size() - dataStart) / 2)}) {
        const int line = int(good.left(at).count('\n')) + 1;
        Result<Recording> bad = parseRecording(repeatPreviousTime(at), QStringLiteral("big.csv"));
        ASSERT_FALSE(bad.ok());
        EXPECT_TRUE(bad.errorString().startsWith(QStringLiteral("big.csv: line %1: time ").arg(line)))
            << bad.errorString().toStdString() << " (header " << headerLines << " lines)";
    }
}

// However many threads split the rows, the error is the one a single reader meets first: a row
// after the summary, or a first row of a chunk out of time order, before a damaged row further
// on (found by fuzz_recording).
TEST(LogReader, TheFirstErrorInFileOrderWinsHoweverTheRowsAreSplit)
{
    const QByteArray head = "# dextra-log 1\ntime_s,id1_ok,id1_position,event\n";
    const struct
    {
        QByteArray log;
        const char *error;
    } cases[] = {
        {head + "1,1,100,\n# summary: rows=1\n3,1,100,\n4,1,100,\nx\n", "line 5: a row after the summary"},
        {head + "1,1,100,\n2,1,100,\n3,1,100,\n1.5,1,100,\n4,1,100,\nx\n", "line 6: time 1.5 s does not come after 3 s"},
    };
    for (const auto &c : cases)
        for (unsigned threads = 1; threads <= 8; ++threads) {
            LogReadOptions options;
            options.threads = threads;
            const Result<Recording> r = parseRecording(c.log, QStringLiteral("split.csv"), options);
            ASSERT_FALSE(r.ok()) << threads << " threads";
            EXPECT_EQ(r.errorString(), QStringLiteral("split.csv: ") + QLatin1String(c.error)) << threads << " threads";
        }
}

// A NUL makes a file binary wherever it is, also deep in the rows a second thread reads, and
// also when the header is wrong too.
TEST(LogReader, ANulAnywhereIsBinaryDataHoweverTheRowsAreSplit)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("log.csv"));
    writeLog(path, 300, LogBlock::Motion);
    const QByteArray good = readAll(path);
    ASSERT_GT(good.size(), 8 << 20);
    for (unsigned threads : {1u, 2u, 4u}) {
        LogReadOptions o;
        o.threads = threads;
        for (qsizetype at : {good.size() / 3, good.size() - 10}) {
            QByteArray bad = good;
            bad[at] = '\0';
            Result<Recording> r = parseRecording(bad, QStringLiteral("nul.csv"), o);
            ASSERT_FALSE(r.ok());
            EXPECT_EQ(r.errorString(), QStringLiteral("nul.csv: not a Dextra log: it holds binary data")) << threads;
            bad[0] = 'X'; // and a first line that is not a log's
            EXPECT_EQ(parseRecording(bad, QStringLiteral("nul.csv"), o).errorString(),
                      QStringLiteral("nul.csv: not a Dextra log: it holds binary data"));
        }
    }
}
