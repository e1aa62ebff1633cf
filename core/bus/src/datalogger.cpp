// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/datalogger.h"

#include "dextra/bus/realtime.h"
#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>

namespace dextra {

using namespace dextra::sts;

namespace {

int blockLength(LogBlock b)
{
    switch (b) {
    case LogBlock::Position: return 2;
    case LogBlock::Motion: return 6;
    case LogBlock::Full: return kFeedbackLength;
    }
    return 2;
}

QByteArray num(double v, int decimals)
{
    return std::isfinite(v) ? QByteArray::number(v, 'f', decimals) : QByteArray();
}

} // namespace

ServoSample sampleFromSyncRead(const SyncReadItem &item, int length, const BusController &bus)
{
    ServoSample s;
    s.id = item.id;
    s.ok = item.ok && item.data.size() == length;
    if (!s.ok)
        return s;
    s.status = item.status;
    if (length >= kFeedbackLength) {
        const auto f = sts::decodeFeedback(item.data.left(kFeedbackLength));
        s.position = f->position;
        s.speed = f->speed;
        s.load = f->load;
        s.voltage = f->voltage;
        s.temperature = f->temperature;
        s.status = f->status;
        s.current = f->current * kCurrentAmpsPerCount;
        s.full = true;
    } else {
        s.position = decodeSignMagnitude(wordAt(item.data, 0), kPositionSignBit);
        if (length >= 6) {
            s.speed = decodeSignMagnitude(wordAt(item.data, 2), kSpeedSignBit);
            s.load = decodeSignMagnitude(wordAt(item.data, 4), kLoadSignBit);
        }
    }
    const auto c = bus.calibration(item.id);
    s.theta = (c ? *c : MotorCalibration{}).stepToTheta(s.position);
    return s;
}

DataLogger::DataLogger(BusController &bus, LogOptions options)
    : m_bus(bus)
    , m_options(std::move(options))
    , m_countersAtStart(bus.counters())
{
}

DataLogger::~DataLogger()
{
    finish();
}

QByteArray DataLogger::columnHeader(const LogOptions &options)
{
    QByteArray h = "time_s";
    for (int id : options.ids) {
        const QByteArray p = "id" + QByteArray::number(id) + '_';
        h += ',' + p + "ok," + p + "position," + p + "theta_rad";
        if (options.block != LogBlock::Position)
            h += ',' + p + "speed," + p + "load";
        if (options.block == LogBlock::Full)
            h += ',' + p + "voltage," + p + "temperature," + p + "status";
    }
    h += ",flex_time_s,flex1_mv,flex2_mv,event\n";
    return h;
}

Status DataLogger::openCsv(const QString &path)
{
    if (m_options.rate <= 0 || !std::isfinite(m_options.rate) || m_options.rate > 10000)
        return Error{QCoreApplication::translate("dextra", "rate: must be in (0, 10000] Hz, got %1").arg(m_options.rate)};
    if (!(m_options.maxCatchUp >= 0) || m_options.maxCatchUp > 10)
        return Error{QCoreApplication::translate("dextra", "catch-up: must be in [0, 10] s, got %1").arg(m_options.maxCatchUp)};
    m_file.setFileName(path);
    if (!m_file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text))
        return Error{QCoreApplication::translate("dextra", "%1: cannot write: %2").arg(path, m_file.errorString())};
    QByteArray h;
    h += "# dextra-log 1\n";
    h += "# started_utc: " + QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toUtf8() + '\n';
    h += "# transport: " + m_bus.transport().description().toUtf8() + '\n';
    h += "# rate_hz: " + QByteArray::number(m_options.rate) + '\n';
    h += "# scheduling: " + RealtimeScheduling::describe().toUtf8() + '\n';
    h += "# units: time_s s since start (monotonic, time the servos sampled); position steps (0-4095); "
         "theta_rad lever angle from the calibration; speed steps/s; load 0.1 % duty (signed); voltage V; "
         "temperature degC; flex mV; ok 1 = frame intact, 0 = lost (fields empty)\n";
    for (int id : m_options.ids) {
        const auto c = m_bus.calibration(id);
        const MotorCalibration cal = c ? *c : MotorCalibration{};
        h += "# calibration id=" + QByteArray::number(id) + (c ? "" : " (default)") + " step_ref="
             + QByteArray::number(cal.stepRef) + " theta_ref=" + QByteArray::number(cal.thetaRef, 'f', 6)
             + " direction=" + QByteArray::number(cal.direction) + " min_step=" + QByteArray::number(cal.minStep)
             + " max_step=" + QByteArray::number(cal.maxStep) + '\n';
    }
    if (!m_designJson.isEmpty())
        h += "# design: " + m_designJson + '\n';
    else
        h += "# design: none\n";
    h += columnHeader(m_options);
    writeLines(h, true);
    if (m_file.error() != QFileDevice::NoError)
        return Error{QCoreApplication::translate("dextra", "%1: write failed: %2").arg(path, m_file.errorString())};
    return Ok{};
}

void DataLogger::writeLines(const QByteArray &bytes, bool forceFlush)
{
    m_pending += bytes;
    if (!m_file.isOpen())
        return;
    const double t = m_bus.transport().now();
    if (forceFlush || t - m_lastFlush >= m_options.flushInterval) {
        m_file.write(m_pending);
        m_file.flush();
        m_pending.clear();
        m_lastFlush = t;
    }
}

QByteArray DataLogger::formatRow(const LogRow &row) const
{
    QByteArray line = num(row.time, 6);
    for (const ServoSample &s : row.servos) {
        line += ',' + QByteArray(s.ok ? "1" : "0");
        if (s.ok) {
            line += ',' + QByteArray::number(s.position) + ',' + num(s.theta, 6);
            if (m_options.block != LogBlock::Position)
                line += ',' + QByteArray::number(s.speed) + ',' + QByteArray::number(s.load);
            if (m_options.block == LogBlock::Full)
                line += ',' + num(s.voltage, 1) + ',' + QByteArray::number(s.temperature) + ','
                        + QByteArray::number(s.status);
        } else {
            line += ",,";
            if (m_options.block != LogBlock::Position)
                line += ",,";
            if (m_options.block == LogBlock::Full)
                line += ",,,";
        }
    }
    if (row.hasFlex)
        line += ',' + num(row.flexTime, 6) + ',' + num(row.flexMv[0], 1) + ',' + num(row.flexMv[1], 1);
    else
        line += ",,,";
    QString event = row.event;
    event.replace(QLatin1Char(','), QLatin1Char(';')).replace(QLatin1Char('\n'), QLatin1Char(' '));
    line += ',' + event.toUtf8() + '\n';
    return line;
}

Result<LogRow> DataLogger::step()
{
    Transport &t = m_bus.transport();
    const double period = 1.0 / m_options.rate;
    if (m_start < 0) {
        m_start = t.now();
        m_lastFlush = m_start;
        m_countersAtStart = m_bus.counters();
    } else {
        ++m_tick;
        double due = tickTime(m_tick);
        // Fell behind (the process was descheduled): take the missed ticks back to back so
        // the log keeps its rate, each row with its true time; a backlog older than
        // maxCatchUp is skipped instead, so a long stall cannot turn into a long burst.
        const double behind = t.now() - due;
        if (behind > m_options.maxCatchUp) {
            const auto skipped = std::uint64_t((behind - m_options.maxCatchUp) / period) + 1;
            m_summary.lateTicks += skipped;
            m_tick += skipped;
            due = tickTime(m_tick);
        }
        if (t.now() > due + period)
            ++m_summary.caughtUpTicks;
        t.waitUntil(due);
    }
    const int length = blockLength(m_options.block);
    // The servos sample when the request has arrived: stamp the row with that time.
    const double sampled = t.now() + wireTimeMicros(8 + int(m_options.ids.size())) * 1e-6 - m_start;
    auto items = m_bus.syncRead(kFeedbackAddress, length, m_options.ids);
    if (!items) {
        finish(items.errorString());
        return items.error();
    }
    LogRow row;
    row.time = sampled;
    for (const SyncReadItem &item : *items)
        row.servos.push_back(sampleFromSyncRead(item, length, m_bus));
    for (const FlexSample &f : m_flexSource ? m_flexSource->takeFlexSamples() : std::vector<FlexSample>{}) {
        m_lastFlex = f;
        m_hasLastFlex = true;
    }
    if (m_hasLastFlex) {
        row.hasFlex = true;
        row.flexTime = m_lastFlex.time - m_start;
        row.flexMv[0] = m_lastFlex.mv[0];
        row.flexMv[1] = m_lastFlex.mv[1];
    }
    row.event = std::exchange(m_pendingEvent, QString());
    record(row);
    return row;
}

double DataLogger::nextDue() const
{
    if (m_start < 0)
        return m_bus.transport().now();
    return tickTime(m_tick + 1);
}

void DataLogger::record(const LogRow &row)
{
    if (m_start < 0) {
        // A sampler of its own: only the flush clock needs a start.
        m_start = m_bus.transport().now();
        m_lastFlush = m_start;
    }
    if (m_lastRow >= 0)
        m_summary.maxInterval = std::max(m_summary.maxInterval, row.time - m_lastRow);
    m_lastRow = row.time;
    for (const ServoSample &s : row.servos) {
        ++m_summary.samples;
        m_summary.lost += s.ok ? 0 : 1;
    }
    ++m_summary.rows;
    m_summary.duration = row.time;
    writeLines(formatRow(row), !row.event.isEmpty());
}

double DataLogger::asLogged(double value, int decimals)
{
    return std::isfinite(value) ? QByteArray::number(value, 'f', decimals).toDouble() : value;
}

LogSummary DataLogger::run(const std::function<bool(const LogRow &)> &keepGoing)
{
    for (;;) {
        auto row = step();
        if (!row)
            break;
        if (keepGoing && !keepGoing(*row)) {
            finish(QStringLiteral("stopped by the user"));
            break;
        }
        if (durationReached()) {
            finishAtDuration();
            break;
        }
    }
    return m_summary;
}

void DataLogger::finishAtDuration()
{
    // Ticks of the duration the loop was still behind on are skipped like late ones.
    const auto ticks = std::uint64_t(std::round(m_options.duration * m_options.rate));
    if (!m_finished && m_tick + 1 < ticks)
        m_summary.lateTicks += ticks - (m_tick + 1);
    finish();
}

bool DataLogger::durationReached() const
{
    if (m_options.duration <= 0 || m_start < 0)
        return false;
    // Ticks are due at start + k/rate for k < duration·rate: the duration is over once the
    // clock has passed the last one, however many were taken.
    const double lastTick = (std::round(m_options.duration * m_options.rate) - 1) / m_options.rate;
    return m_bus.transport().now() - m_start >= lastTick - 1e-9;
}

void DataLogger::finish(const QString &reason)
{
    if (m_finished)
        return;
    m_finished = true;
    m_summary.stopReason = reason;
    if (m_summary.duration > 0)
        m_summary.achievedRate = double(m_summary.rows - 1) / m_summary.duration;
    m_summary.bus = m_bus.counters().since(m_countersAtStart);
    if (!m_file.isOpen())
        return;
    QByteArray tail;
    if (!reason.isEmpty())
        tail += "# stopped: " + reason.toUtf8().replace('\n', ' ') + '\n';
    const BusCounters &c = m_summary.bus;
    tail += "# summary: rows=" + QByteArray::number(m_summary.rows) + " lost=" + QByteArray::number(m_summary.lost)
            + " late_ticks=" + QByteArray::number(m_summary.lateTicks) + " caught_up_ticks="
            + QByteArray::number(m_summary.caughtUpTicks) + " timeouts=" + QByteArray::number(c.timeouts)
            + " stalls=" + QByteArray::number(c.stalls) + " late_replies=" + QByteArray::number(c.lateReplies)
            + " bad_checksum=" + QByteArray::number(c.parser.badChecksum) + " implausible="
            + QByteArray::number(c.implausible) + " unconfirmed=" + QByteArray::number(c.unconfirmed) + '\n';
    writeLines(tail, true);
    m_file.close();
}

} // namespace dextra
