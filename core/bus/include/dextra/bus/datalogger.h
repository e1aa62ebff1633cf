// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/buscontroller.h"
#include "dextra/bus/flexsource.h"
#include "dextra/common/result.h"
#include "dextra/formats/log.h"

#include <QByteArray>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace dextra {

struct LogOptions
{
    double rate = 500;            ///< Hz (sync reads per second)
    /// s of wall-clock (transport) time from the first sample; 0 = until stopped. Ticks
    /// skipped while the bus was slow do not extend it.
    double duration = 0;
    std::vector<int> ids{1, 2};
    LogBlock block = LogBlock::Motion;
    double flushInterval = 0.05;  ///< s of log time between flushes (the most an unplug can lose)
    /// s of missed ticks taken back to back after a stall; an older backlog is skipped
    double maxCatchUp = 0.1;
};

/// One servo's part of a sync read of `length` bytes at the feedback address, decoded (θ_A
/// from the bus's calibration); `ok` false unless its frame arrived intact and whole.
ServoSample sampleFromSyncRead(const SyncReadItem &item, int length, const BusController &bus);

struct LogSummary
{
    std::uint64_t rows = 0;
    std::uint64_t samples = 0;      ///< servo samples attempted (rows × ids)
    std::uint64_t lost = 0;         ///< servo samples that did not arrive intact
    std::uint64_t lateTicks = 0;    ///< ticks skipped: the loop fell behind by more than maxCatchUp
    std::uint64_t caughtUpTicks = 0; ///< ticks taken late, back to back, after a stall
    double duration = 0;            ///< s
    double achievedRate = 0;        ///< rows / duration, Hz
    double maxInterval = 0;         ///< largest gap between two rows, s
    QString stopReason;             ///< empty when the duration was reached
    BusCounters bus;                ///< the bus's counters for this recording only
};

/**
 * Sync-reads the servos at a fixed rate on the transport's clock and writes the rows to a
 * Dextra log (formats/log.h) incrementally, flushed at least every flushInterval, so an unplug
 * or crash loses at most that much and never leaves a half-written line. A lost sample is a
 * row with `ok` 0 and empty fields: never a stale or made-up value.
 *
 * Lives in the bus thread; step() is one cycle for timer-driven use, run() loops.
 */
class DataLogger
{
public:
    DataLogger(BusController &bus, LogOptions options);
    ~DataLogger();

    /// The open design for the CSV header, as its file's compact JSON (one line); empty: none.
    void setDesignJson(const QByteArray &json) { m_designJson = json; }
    /// Where flex samples come from (a FlexSerialInput, the simulated hand's sensors); null:
    /// none. Not owned; it must outlive the logger.
    void setFlexSource(FlexSource *source) { m_flexSource = source; }
    /// Opens the CSV (truncating) and writes the header. Without it, rows are only returned.
    Status openCsv(const QString &path);

    /// Waits for the next tick, sync-reads, merges flex samples, writes the row.
    /// Error when the link is lost (the CSV then ends with a '# stopped' line).
    Result<LogRow> step();
    /// When the next row is due, on the transport's clock (before the first row: now). A caller
    /// that steps from its own timer steps again while this is not in the future, so the log
    /// keeps its rate when the timer fires late or another job had the thread.
    double nextDue() const;
    /// Loops until the duration is reached, `keepGoing` returns false, or the link fails.
    LogSummary run(const std::function<bool(const LogRow &)> &keepGoing = {});
    /// The duration is over: no tick of it is left to take (false without a duration).
    bool durationReached() const;

    /// Writes a row another sampler took (the speed test polls the bus itself): its times are
    /// already relative to that sampler's start. Updates the summary like step().
    void record(const LogRow &row);

    /// Marks the next row with an event (command markers in the plots and the CSV); several
    /// before one row are joined with "; ".
    void addEvent(const QString &text)
    {
        m_pendingEvent = m_pendingEvent.isEmpty() ? text : m_pendingEvent + QStringLiteral("; ") + text;
    }
    /// An event waits for the next row.
    bool hasPendingEvent() const { return !m_pendingEvent.isEmpty(); }
    /// Ends the CSV with a '# stopped: reason' line and closes it (idempotent).
    void finish(const QString &reason = {});
    /// The duration is over: the ticks the loop was still behind on count as late ones, then
    /// finish().
    void finishAtDuration();
    bool finished() const { return m_finished; }
    const LogSummary &summary() const { return m_summary; }
    const LogOptions &options() const { return m_options; }

private:
    /// Writes the buffered rows when flushInterval has passed, or at once with `now`.
    void flushIfDue(bool now);
    /// When row `tick` is due, on the transport's clock (after the first row).
    double tickTime(std::uint64_t tick) const { return m_start + double(tick) / m_options.rate; }

    BusController &m_bus;
    LogOptions m_options;
    QByteArray m_designJson;
    FlexSource *m_flexSource = nullptr;
    LogWriter m_writer;
    double m_start = -1;
    double m_lastFlush = 0;
    double m_lastRow = -1;
    std::uint64_t m_tick = 0;
    QString m_pendingEvent;
    LogSummary m_summary;
    BusCounters m_countersAtStart;
    bool m_finished = false;
    bool m_hasLastFlex = false;
    FlexSample m_lastFlex;
};

} // namespace dextra
