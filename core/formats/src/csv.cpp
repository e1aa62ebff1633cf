// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/csv.h"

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

} // namespace dextra::csv
