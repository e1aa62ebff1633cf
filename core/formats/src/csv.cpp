// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/csv.h"

#include <QCoreApplication>

#include <cmath>
#include <limits>

namespace dextra::csv {

QByteArray fixed(double v, int decimals)
{
    return std::isfinite(v) ? QByteArray::number(v, 'f', decimals) : QByteArray();
}

QByteArray general(double v, int digits)
{
    return std::isfinite(v) ? QByteArray::number(v, 'g', digits) : QByteArray();
}

QByteArray quoted(const QString &text)
{
    QByteArray q = text.toUtf8();
    q.replace('"', "\"\"");
    return '"' + q + '"';
}

QStringList fields(const QString &line)
{
    QStringList out;
    QString field;
    bool inQuotes = false;
    for (qsizetype i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (inQuotes) {
            if (c == QLatin1Char('"') && i + 1 < line.size() && line[i + 1] == QLatin1Char('"')) {
                field += c;
                ++i;
            } else if (c == QLatin1Char('"')) {
                inQuotes = false;
            } else {
                field += c;
            }
        } else if (c == QLatin1Char('"')) {
            inQuotes = true;
        } else if (c == QLatin1Char(',')) {
            out << field;
            field.clear();
        } else {
            field += c;
        }
    }
    out << field;
    return out;
}

std::optional<double> numberOrEmpty(const QString &field)
{
    if (field.isEmpty())
        return std::numeric_limits<double>::quiet_NaN();
    bool ok = false;
    const double v = field.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return v;
}

Result<QStringList> textLines(QByteArrayView bytes, const QString &name)
{
    if (bytes.contains('\0'))
        return Error{QCoreApplication::translate("dextra", "%1: not a Dextra log: it holds binary data").arg(name)};
    QStringList lines = QString::fromUtf8(bytes).split(QLatin1Char('\n'));
    for (QString &l : lines)
        if (l.endsWith(QLatin1Char('\r')))
            l.chop(1);
    while (!lines.isEmpty() && lines.back().isEmpty())
        lines.removeLast();
    return lines;
}

Error lineError(const QString &name, qsizetype line, const QString &what)
{
    return Error{QCoreApplication::translate("dextra", "%1: line %2: %3").arg(name).arg(line).arg(what)};
}

Result<Table> readTable(const QStringList &lines, int &at, const QStringList &expected, const QString &name)
{
    Table t;
    while (at < lines.size() && (lines[at].startsWith(QLatin1Char('#')) || lines[at].isEmpty()))
        ++at;
    if (at >= lines.size())
        return Error{QCoreApplication::translate("dextra", "%1: no '%2' table").arg(name, expected.join(QLatin1Char(',')))};
    t.header = fields(lines[at]);
    for (const QString &column : expected)
        if (!t.header.contains(column))
            return lineError(name, at + 1, QCoreApplication::translate("dextra", "missing column '%1'").arg(column));
    for (++at; at < lines.size() && !lines[at].isEmpty(); ++at) {
        const QStringList row = fields(lines[at]);
        if (row.size() != t.header.size())
            return lineError(name, at + 1, QCoreApplication::translate("dextra", "expected %1 fields, got %2")
                                               .arg(t.header.size()).arg(row.size()));
        t.rows << row;
        t.lines << at + 1;
    }
    return t;
}

} // namespace dextra::csv
