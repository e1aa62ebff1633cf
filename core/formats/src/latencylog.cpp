// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/latencylog.h"

#include "dextra/formats/csv.h"

#include <QCoreApplication>

#include <cmath>

namespace dextra {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("dextra", text);
}

QByteArray ms(std::optional<double> seconds)
{
    return seconds ? csv::fixed(*seconds * 1e3, 3) : QByteArray();
}

QByteArray flag(bool b)
{
    return b ? "1" : "0";
}

} // namespace

QByteArray latencyLogColumnLine()
{
    return "throw,human,hand,outcome,confidence,sender_t_ms,received_s,sent,to_command_ms,"
           "to_arrival_ms,total_ms,stalled,superseded,timed_out,no_motion,output,error\n";
}

QByteArray latencyLogRow(const LatencyRecord &l)
{
    QByteArray row;
    row += QByteArray::number(qulonglong(l.throwIndex)) + ',';
    row += l.human.toUtf8() + ',' + l.hand.toUtf8() + ',' + l.outcome.toUtf8() + ',';
    row += csv::fixed(l.confidence, 4) + ',';
    row += (l.senderTime ? csv::fixed(*l.senderTime, 3) : QByteArray()) + ',';
    row += csv::fixed(l.received, 6) + ',';
    row += flag(l.sent) + ',';
    row += (l.sent ? ms(l.toCommand) : QByteArray()) + ',';
    row += ms(l.toArrival) + ',' + ms(l.total) + ',';
    row += flag(l.stalled) + ',' + flag(l.superseded) + ',' + flag(l.timedOut) + ',' + flag(l.noMotion) + ',';
    QString error = l.error;
    error.replace(QLatin1Char('\n'), QLatin1Char(' '));
    row += l.output.toUtf8() + ',' + (error.isEmpty() ? QByteArray() : csv::quoted(error)) + '\n';
    return row;
}

LatencyLogWriter::~LatencyLogWriter()
{
    close();
}

Status LatencyLogWriter::open(const QString &path, const QStringList &comments)
{
    close();
    m_file.setFileName(path);
    if (!m_file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text))
        return Error{QCoreApplication::translate("dextra", "%1: cannot write the latency log (%2)").arg(path, m_file.errorString())};
    QByteArray head = kLatencyLogMagic + QByteArray("; times in ms; to_arrival on the output's clock\n");
    for (const QString &c : comments)
        head += "# " + c.toUtf8() + '\n';
    head += latencyLogColumnLine();
    if (m_file.write(head) != head.size() || !m_file.flush())
        return Error{QCoreApplication::translate("dextra", "%1: write failed (%2)").arg(path, m_file.errorString())};
    return Ok{};
}

Status LatencyLogWriter::write(const LatencyRecord &l)
{
    if (!m_file.isOpen())
        return Error{QCoreApplication::translate("dextra", "latency log: not open")};
    const QByteArray row = latencyLogRow(l);
    if (m_file.write(row) != row.size() || !m_file.flush())
        return Error{QCoreApplication::translate("dextra", "%1: write failed (%2)").arg(m_file.fileName(), m_file.errorString())};
    return Ok{};
}

void LatencyLogWriter::close()
{
    if (m_file.isOpen()) {
        m_file.flush();
        m_file.close();
    }
}

Result<ColumnTable> parseLatencyLog(QByteArrayView bytes, const QString &name)
{
    if (!bytes.startsWith(kLatencyLogMagic))
        return Error{tr("%1: not a Play latency log").arg(name)};
    Result<QStringList> text = csv::textLines(bytes, name);
    if (!text)
        return text.error();
    const QStringList &lines = *text;
    ColumnTable rec;
    rec.path = name;
    rec.version = 1;
    int at = 1;
    QStringList comments;
    for (; at < lines.size() && lines[at].startsWith(QLatin1Char('#')); ++at)
        comments << lines[at].sliced(1).trimmed();
    if (!comments.isEmpty())
        rec.header.insert(QStringLiteral("comments"), comments.join(QStringLiteral("; ")));
    const QStringList numeric{QStringLiteral("to_command_ms"), QStringLiteral("to_arrival_ms"), QStringLiteral("total_ms"),
                              QStringLiteral("confidence")};
    Result<csv::Table> table = csv::readTable(lines, at,
                                              QStringList{QStringLiteral("throw"), QStringLiteral("human"), QStringLiteral("hand"),
                                                          QStringLiteral("outcome"), QStringLiteral("received_s"),
                                                          QStringLiteral("error")} + numeric,
                                              name);
    if (!table)
        return table.error();
    if (at < lines.size())
        return csv::lineError(name, at + 1, tr("an empty line inside the latency log"));
    rec.columns.push_back({QStringLiteral("time_s"), {}});
    for (const QString &c : numeric)
        rec.columns.push_back({c, {}});
    const auto col = [&table](const char *n) { return table->header.indexOf(QLatin1String(n)); };
    for (qsizetype r = 0; r < table->rows.size(); ++r) {
        const QStringList &row = table->rows[r];
        const QString &received = row[col("received_s")];
        const std::optional<double> t = csv::numberOrEmpty(received);
        if (!t || !std::isfinite(*t))
            return csv::lineError(name, table->lines[r], tr("column received_s: '%1' is not a number").arg(received));
        const ColumnValues &time = rec.columns.front().values;
        if (!time.empty() && !(*t > time.back()))
            return csv::lineError(name, table->lines[r], tr("time does not increase"));
        rec.columns.front().values.push_back(*t);
        for (qsizetype c = 0; c < numeric.size(); ++c) {
            const QString &field = row[table->header.indexOf(numeric[c])];
            const std::optional<double> v = csv::numberOrEmpty(field);
            if (!v)
                return csv::lineError(name, table->lines[r], tr("column %1: '%2' is not a number").arg(numeric[c], field));
            rec.columns[std::size_t(c) + 1].values.push_back(*v);
        }
        QString event = QStringLiteral("throw %1: %2 → %3, %4")
                            .arg(row[col("throw")], row[col("human")], row[col("hand")], row[col("outcome")]);
        if (!row[col("error")].isEmpty())
            event += QStringLiteral(" (") + row[col("error")] + QLatin1Char(')');
        rec.events.push_back({std::size_t(r), *t, event});
    }
    rec.rows = rec.columns.front().values.size();
    if (rec.rows == 0)
        return Error{tr("%1: the latency log has no throws").arg(name)};
    rec.summary.insert(QStringLiteral("rows"), QString::number(rec.rows));
    return rec;
}

} // namespace dextra
