// SPDX-License-Identifier: GPL-3.0-or-later
// The result tables Dextra Studio writes besides its logs, read back to be drawn like one.
#include "dextra/recording/recording.h"

#include <QCoreApplication>
#include <QStringList>

#include <cmath>
#include <limits>

namespace dextra {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const QByteArray kSpeedTestMagic = "# dextra speed test";
const QByteArray kLatencyMagic = "# dextra play latency log";

QString tr(const char *text)
{
    return QCoreApplication::translate("dextra", text);
}

Error lineError(const QString &name, int line, const QString &what)
{
    return Error{tr("%1: line %2: %3").arg(name).arg(line).arg(what)};
}

/// One CSV line's fields; a quoted field may hold commas and doubled quotes.
QStringList csvFields(const QString &line)
{
    QStringList fields;
    QString field;
    bool quoted = false;
    for (qsizetype i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == QLatin1Char('"') && i + 1 < line.size() && line[i + 1] == QLatin1Char('"')) {
                field += c;
                ++i;
            } else if (c == QLatin1Char('"')) {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == QLatin1Char('"')) {
            quoted = true;
        } else if (c == QLatin1Char(',')) {
            fields << field;
            field.clear();
        } else {
            field += c;
        }
    }
    fields << field;
    return fields;
}

/// A field as a number; an empty field is "no value" (NaN), anything else must parse.
std::optional<double> numberOrEmpty(const QString &field)
{
    if (field.isEmpty())
        return kNaN;
    bool ok = false;
    const double v = field.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return v;
}

struct Table
{
    QStringList header;
    QList<QStringList> rows;
    QList<int> lines;
};

/// Reads `header`'s rows from lines[from…] until an empty line or the end.
Result<Table> readTable(const QStringList &lines, int &at, const QStringList &expected, const QString &name)
{
    Table t;
    while (at < lines.size() && (lines[at].startsWith(QLatin1Char('#')) || lines[at].isEmpty()))
        ++at;
    if (at >= lines.size())
        return Error{tr("%1: no '%2' table").arg(name, expected.join(QLatin1Char(',')))};
    t.header = csvFields(lines[at]);
    for (const QString &column : expected)
        if (!t.header.contains(column))
            return lineError(name, at + 1, tr("missing column '%1'").arg(column));
    for (++at; at < lines.size() && !lines[at].isEmpty(); ++at) {
        const QStringList fields = csvFields(lines[at]);
        if (fields.size() != t.header.size())
            return lineError(name, at + 1, tr("expected %1 fields, got %2").arg(t.header.size()).arg(fields.size()));
        t.rows << fields;
        t.lines << at + 1;
    }
    return t;
}

Result<Recording> speedTestTable(const QStringList &lines, const QString &name)
{
    Recording rec;
    rec.path = name;
    rec.format = Recording::Format::SpeedTest;
    rec.version = 1;
    int at = 0;
    for (; at < lines.size() && lines[at].startsWith(QLatin1Char('#')); ++at)
        if (lines[at].startsWith(QLatin1String("# outliers: ")))
            rec.header.insert(QStringLiteral("outliers"), lines[at].sliced(12));
    const QStringList trialColumns{QStringLiteral("trial"), QStringLiteral("latency_ms"), QStringLiteral("flexion_ms"),
                                   QStringLiteral("extension_ms")};
    Result<Table> trials = readTable(lines, at, trialColumns, name);
    if (!trials)
        return trials.error();
    int trialCount = 0;
    for (qsizetype r = 0; r < trials->rows.size(); ++r) {
        const QStringList &row = trials->rows[r];
        const bool stat = row[0] == QLatin1String("mean") || row[0] == QLatin1String("std");
        bool isTrial = false;
        row[0].toInt(&isTrial);
        if (!stat && !isTrial)
            return lineError(name, trials->lines[r], tr("'%1' is neither a trial number nor mean/std").arg(row[0]));
        trialCount += isTrial ? 1 : 0;
        if (!stat)
            continue;
        // mean and std of every timing become header lines: "latency_ms: 18.012 ± 0.312".
        for (qsizetype c = 1; c < trials->header.size(); ++c) {
            if (!trials->header[c].endsWith(QLatin1String("_ms")) || row[c].isEmpty())
                continue;
            if (!numberOrEmpty(row[c]))
                return lineError(name, trials->lines[r], tr("column %1: '%2' is not a number").arg(trials->header[c], row[c]));
            const QString key = trials->header[c];
            rec.header.insert(key, row[0] == QLatin1String("mean") ? row[c] : rec.header.value(key) + QStringLiteral(" ± ") + row[c]);
        }
    }
    rec.header.insert(QStringLiteral("trials"), QString::number(trialCount));
    const QStringList bandColumns{QStringLiteral("time_ms"), QStringLiteral("flexion_mean"), QStringLiteral("flexion_std"),
                                  QStringLiteral("extension_mean"), QStringLiteral("extension_std")};
    Result<Table> band = readTable(lines, at, bandColumns, name);
    if (!band)
        return band.error();
    rec.columns.push_back({QStringLiteral("time_s"), {}, {}});
    for (qsizetype c = 1; c < bandColumns.size(); ++c)
        rec.columns.push_back({bandColumns[c], {}, {}});
    for (qsizetype r = 0; r < band->rows.size(); ++r) {
        for (qsizetype c = 0; c < bandColumns.size(); ++c) {
            const QString &field = band->rows[r][band->header.indexOf(bandColumns[c])];
            const std::optional<double> v = numberOrEmpty(field);
            if (!v || (c == 0 && !std::isfinite(*v)))
                return lineError(name, band->lines[r], tr("column %1: '%2' is not a number").arg(bandColumns[c], field));
            rec.columns[std::size_t(c)].values.push_back(c == 0 ? *v / 1000 : *v);
        }
        const ColumnValues &time = rec.columns.front().values;
        if (time.size() > 1 && !(time.back() > time[time.size() - 2]))
            return lineError(name, band->lines[r], tr("time does not increase"));
    }
    rec.rows = rec.columns.front().values.size();
    if (rec.rows == 0)
        return Error{tr("%1: the speed test has no band rows").arg(name)};
    rec.summary.insert(QStringLiteral("rows"), QString::number(rec.rows)); // a complete table
    return rec;
}

Result<Recording> latencyTable(const QStringList &lines, const QString &name)
{
    Recording rec;
    rec.path = name;
    rec.format = Recording::Format::PlayLatency;
    rec.version = 1;
    int at = 1;
    QStringList comments;
    for (; at < lines.size() && lines[at].startsWith(QLatin1Char('#')); ++at)
        comments << lines[at].sliced(1).trimmed();
    if (!comments.isEmpty())
        rec.header.insert(QStringLiteral("comments"), comments.join(QStringLiteral("; ")));
    const QStringList numeric{QStringLiteral("to_command_ms"), QStringLiteral("to_arrival_ms"), QStringLiteral("total_ms"),
                              QStringLiteral("confidence")};
    Result<Table> table = readTable(lines, at, QStringList{QStringLiteral("throw"), QStringLiteral("human"), QStringLiteral("hand"),
                                                           QStringLiteral("outcome"), QStringLiteral("received_s"),
                                                           QStringLiteral("error")} + numeric,
                                    name);
    if (!table)
        return table.error();
    if (at < lines.size())
        return lineError(name, at + 1, tr("an empty line inside the latency log"));
    rec.columns.push_back({QStringLiteral("time_s"), {}, {}});
    for (const QString &c : numeric)
        rec.columns.push_back({c, {}, {}});
    const auto col = [&table](const char *n) { return table->header.indexOf(QLatin1String(n)); };
    for (qsizetype r = 0; r < table->rows.size(); ++r) {
        const QStringList &row = table->rows[r];
        const QString &received = row[col("received_s")];
        const std::optional<double> t = numberOrEmpty(received);
        if (!t || !std::isfinite(*t))
            return lineError(name, table->lines[r], tr("column received_s: '%1' is not a number").arg(received));
        const ColumnValues &time = rec.columns.front().values;
        if (!time.empty() && !(*t > time.back()))
            return lineError(name, table->lines[r], tr("time does not increase"));
        rec.columns.front().values.push_back(*t);
        for (qsizetype c = 0; c < numeric.size(); ++c) {
            const QString &field = row[table->header.indexOf(numeric[c])];
            const std::optional<double> v = numberOrEmpty(field);
            if (!v)
                return lineError(name, table->lines[r], tr("column %1: '%2' is not a number").arg(numeric[c], field));
            rec.columns[std::size_t(c) + 1].values.push_back(*v);
        }
        QString text = QStringLiteral("throw %1: %2 → %3, %4")
                           .arg(row[col("throw")], row[col("human")], row[col("hand")], row[col("outcome")]);
        if (!row[col("error")].isEmpty())
            text += QStringLiteral(" (") + row[col("error")] + QLatin1Char(')');
        rec.events.push_back({std::size_t(r), *t, text});
    }
    rec.rows = rec.columns.front().values.size();
    if (rec.rows == 0)
        return Error{tr("%1: the latency log has no throws").arg(name)};
    rec.summary.insert(QStringLiteral("rows"), QString::number(rec.rows));
    return rec;
}

} // namespace

bool isResultTable(QByteArrayView bytes)
{
    return bytes.startsWith(kSpeedTestMagic) || bytes.startsWith(kLatencyMagic);
}

Result<Recording> parseResultTable(QByteArrayView bytes, const QString &name)
{
    if (!isResultTable(bytes))
        return Error{tr("%1: not a speed test or Play latency log").arg(name)};
    if (bytes.contains('\0'))
        return Error{tr("%1: not a Dextra log: it holds binary data").arg(name)};
    QStringList lines = QString::fromUtf8(bytes).split(QLatin1Char('\n'));
    for (QString &l : lines)
        if (l.endsWith(QLatin1Char('\r')))
            l.chop(1);
    while (!lines.isEmpty() && lines.back().isEmpty())
        lines.removeLast();
    return bytes.startsWith(kSpeedTestMagic) ? speedTestTable(lines, name) : latencyTable(lines, name);
}

} // namespace dextra
