// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/datalogger.h"

#include "dextra/bus/realtime.h"
#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>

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

Status DataLogger::openCsv(const QString &path)
{
    if (m_options.rate <= 0 || !std::isfinite(m_options.rate) || m_options.rate > 10000)
        return Error{QCoreApplication::translate("dextra", "rate: must be in (0, 10000] Hz, got %1").arg(m_options.rate)};
    if (!(m_options.maxCatchUp >= 0) || m_options.maxCatchUp > 10)
        return Error{QCoreApplication::translate("dextra", "catch-up: must be in [0, 10] s, got %1").arg(m_options.maxCatchUp)};
    LogHeader header;
    header.transport = m_bus.transport().description();
    header.rate = m_options.rate;
    header.scheduling = RealtimeScheduling::describe();
    header.ids = m_options.ids;
    header.block = m_options.block;
    header.designJson = m_designJson;
    for (int id : m_options.ids) {
        const auto c = m_bus.calibration(id);
        LogCalibration logged{c ? *c : MotorCalibration{}, !c};
        logged.calibration.id = id;
        header.calibrations.push_back(logged);
    }
    m_lastFlush = m_bus.transport().now();
    return m_writer.open(path, header);
}

void DataLogger::flushIfDue(bool now)
{
    const double t = m_bus.transport().now();
    if (now || t - m_lastFlush >= m_options.flushInterval) {
        m_writer.flush();
        m_lastFlush = t;
    }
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
    m_writer.append(row);
    flushIfDue(!row.event.isEmpty());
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
    const BusCounters &c = m_summary.bus;
    m_writer.close(reason, LogTotals{m_summary.rows, m_summary.lost, m_summary.lateTicks, m_summary.caughtUpTicks,
                                     c.timeouts, c.stalls, c.lateReplies, c.parser.badChecksum, c.implausible,
                                     c.unconfirmed});
}

} // namespace dextra
