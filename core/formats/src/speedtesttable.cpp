// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/speedtesttable.h"

#include "dextra/formats/csv.h"

#include <QCoreApplication>

#include <cmath>

namespace dextra {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("dextra", text);
}

} // namespace

QByteArray speedTestTable(const SpeedTestResult &r, const QString &outlierRule)
{
    // An empty field, never "nan", for a value there is none of (no trial left, travel not timed).
    const auto ms = [](double s) { return csv::fixed(s * 1000, 3); };
    const auto travel = [&ms](double s) { return s > 0 ? ms(s) : QByteArray(); };
    QByteArray out = kSpeedTestMagic + QByteArray(" (Fig. 9); times in ms; thresholds 5 % / 95 % of the flex signal\n");
    out += "# outliers: " + QByteArray::number(r.excludedTrials) + " of " + QByteArray::number(qulonglong(r.trials.size()))
           + " trials excluded from mean, std and the band; rule: " + outlierRule.toUtf8() + '\n';
    out += "trial,latency_ms,extension_latency_ms,flexion_ms,extension_ms,backlash_ms,motor_flexion_ms,motor_extension_ms,"
           "excluded,excluded_reason\n";
    for (std::size_t i = 0; i < r.trials.size(); ++i) {
        const TrialTimings &t = r.trials[i];
        out += QByteArray::number(qulonglong(i + 1)) + ',' + ms(t.latency) + ',' + ms(t.extensionLatency) + ','
               + (t.hasFlex ? ms(t.flexion) + ',' + ms(t.extension) + ',' + ms(t.backlash) : QByteArray(",,")) + ','
               + travel(t.motorFlexion) + ',' + travel(t.motorExtension) + ','
               + (t.excluded() ? "1," + csv::quoted(t.excludedBecause) : "0,") + '\n';
    }
    const auto stat = [&](const char *name, double(MeanStd::*field)) {
        QByteArray line = name;
        line += ',' + ms(r.latency.*field) + ',' + ms(r.extensionLatency.*field) + ',';
        line += r.hasFlex ? ms(r.flexion.*field) + ',' + ms(r.extension.*field) + ',' + ms(r.backlash.*field) : QByteArray(",,");
        line += ',' + ms(r.motorFlexion.*field) + ',' + ms(r.motorExtension.*field) + ",,\n";
        return line;
    };
    out += stat("mean", &MeanStd::mean);
    out += stat("std", &MeanStd::std);
    out += "\ntime_ms,flexion_mean,flexion_std,extension_mean,extension_std\n";
    const auto fraction = [](double v) { return csv::fixed(v, 5); };
    for (std::size_t i = 0; i < r.bandTime.size() && i < r.flexionBand.size() && i < r.extensionBand.size(); ++i)
        out += ms(r.bandTime[i]) + ',' + fraction(r.flexionBand[i].mean) + ',' + fraction(r.flexionBand[i].std) + ','
               + fraction(r.extensionBand[i].mean) + ',' + fraction(r.extensionBand[i].std) + '\n';
    return out;
}

Result<ColumnTable> parseSpeedTestTable(QByteArrayView bytes, const QString &name)
{
    if (!bytes.startsWith(kSpeedTestMagic))
        return Error{tr("%1: not a speed test table").arg(name)};
    Result<QStringList> text = csv::textLines(bytes, name);
    if (!text)
        return text.error();
    const QStringList &lines = *text;
    ColumnTable rec;
    rec.path = name;
    rec.version = 1;
    int at = 0;
    for (; at < lines.size() && lines[at].startsWith(QLatin1Char('#')); ++at)
        if (lines[at].startsWith(QLatin1String("# outliers: ")))
            rec.header.insert(QStringLiteral("outliers"), lines[at].sliced(12));
    const QStringList trialColumns{QStringLiteral("trial"), QStringLiteral("latency_ms"), QStringLiteral("flexion_ms"),
                                   QStringLiteral("extension_ms")};
    Result<csv::Table> trials = csv::readTable(lines, at, trialColumns, name);
    if (!trials)
        return trials.error();
    int trialCount = 0;
    for (qsizetype r = 0; r < trials->rows.size(); ++r) {
        const QStringList &row = trials->rows[r];
        const bool stat = row[0] == QLatin1String("mean") || row[0] == QLatin1String("std");
        bool isTrial = false;
        row[0].toInt(&isTrial);
        if (!stat && !isTrial)
            return csv::lineError(name, trials->lines[r], tr("'%1' is neither a trial number nor mean/std").arg(row[0]));
        trialCount += isTrial ? 1 : 0;
        if (!stat)
            continue;
        // mean and std of every timing become header lines: "latency_ms: 18.012 ± 0.312".
        for (qsizetype c = 1; c < trials->header.size(); ++c) {
            if (!trials->header[c].endsWith(QLatin1String("_ms")) || row[c].isEmpty())
                continue;
            if (!csv::numberOrEmpty(row[c]))
                return csv::lineError(name, trials->lines[r],
                                      tr("column %1: '%2' is not a number").arg(trials->header[c], row[c]));
            const QString key = trials->header[c];
            rec.header.insert(key, row[0] == QLatin1String("mean") ? row[c] : rec.header.value(key) + QStringLiteral(" ± ") + row[c]);
        }
    }
    rec.header.insert(QStringLiteral("trials"), QString::number(trialCount));
    const QStringList bandColumns{QStringLiteral("time_ms"), QStringLiteral("flexion_mean"), QStringLiteral("flexion_std"),
                                  QStringLiteral("extension_mean"), QStringLiteral("extension_std")};
    Result<csv::Table> band = csv::readTable(lines, at, bandColumns, name);
    if (!band)
        return band.error();
    rec.columns.push_back({QStringLiteral("time_s"), {}});
    for (qsizetype c = 1; c < bandColumns.size(); ++c)
        rec.columns.push_back({bandColumns[c], {}});
    for (qsizetype r = 0; r < band->rows.size(); ++r) {
        for (qsizetype c = 0; c < bandColumns.size(); ++c) {
            const QString &field = band->rows[r][band->header.indexOf(bandColumns[c])];
            const std::optional<double> v = csv::numberOrEmpty(field);
            if (!v || (c == 0 && !std::isfinite(*v)))
                return csv::lineError(name, band->lines[r], tr("column %1: '%2' is not a number").arg(bandColumns[c], field));
            rec.columns[std::size_t(c)].values.push_back(c == 0 ? *v / 1000 : *v);
        }
        const ColumnValues &time = rec.columns.front().values;
        if (time.size() > 1 && !(time.back() > time[time.size() - 2]))
            return csv::lineError(name, band->lines[r], tr("time does not increase"));
    }
    rec.rows = rec.columns.front().values.size();
    if (rec.rows == 0)
        return Error{tr("%1: the speed test has no band rows").arg(name)};
    rec.summary.insert(QStringLiteral("rows"), QString::number(rec.rows)); // a complete table
    return rec;
}

} // namespace dextra
