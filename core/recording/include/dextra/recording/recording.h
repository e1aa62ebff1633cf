// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/recording/decimation.h"
#include "dextra/design/designfile.h"
#include "dextra/common/servounits.h"

#include <QByteArrayView>
#include <QMap>
#include <QString>

#include <atomic>
#include <cstddef>
#include <functional>
#include <new>
#include <optional>
#include <utility>
#include <vector>

namespace dextra {

/**
 * Storage for the columns of large recordings: blocks of 2 MiB and more are aligned for and
 * advised to use transparent huge pages, so filling 10⁷ rows faults in a few hundred pages
 * instead of hundreds of thousands (a page fault is the dominant cost of loading otherwise).
 * Growing a vector leaves the new elements uninitialised: the reader writes every row it
 * keeps, so the pages are first touched, and zeroed by the kernel, in its parallel workers
 * rather than all at once in one thread's resize().
 */
template<class T>
struct LargeBlockAllocator
{
    using value_type = T;
    LargeBlockAllocator() = default;
    template<class U>
    LargeBlockAllocator(const LargeBlockAllocator<U> &) noexcept {}
    T *allocate(std::size_t n);
    void deallocate(T *p, std::size_t n) noexcept;
    template<class U, class... Args>
    void construct(U *p, Args &&...args)
    {
        if constexpr (sizeof...(Args) == 0)
            ::new (static_cast<void *>(p)) U; // default-initialised: no write
        else
            ::new (static_cast<void *>(p)) U(std::forward<Args>(args)...);
    }
    template<class U>
    bool operator==(const LargeBlockAllocator<U> &) const noexcept { return true; }
};
using ColumnValues = std::vector<double, LargeBlockAllocator<double>>;

/// One numeric column of a recording, one value per row; NaN where the row has none (a lost
/// servo sample, no flex sample yet). Never a value the file did not hold.
struct RecordingColumn
{
    QString name;
    ColumnValues values;
    MinMaxBlocks blocks; ///< the values' extremes per block, for drawing a long log whole
};

/// A command written into the log just before a row (e.g. "goal 1 2465").
struct RecordingEvent
{
    std::size_t row = 0;
    double time = 0; ///< s, the row's time
    QString text;
};

/// Where one servo's fields are among the columns (−1: not logged with this block), and its
/// calibration as the header recorded it.
struct RecordedServo
{
    int id = 0;
    int ok = -1;
    int position = -1;
    int theta = -1;
    int speed = -1;
    int load = -1;
    int voltage = -1;
    int temperature = -1;
    int status = -1;
    MotorCalibration calibration;
    bool defaultCalibration = true; ///< the header said "(default)" or had no calibration line
};

/**
 * A Dextra log (`# dextra-log 1`, written by DataLogger for Control ▸ Record and
 * `dextra-cli log`), held in columns: 8 bytes a value, no per-sample objects.
 */
struct Recording
{
    /// What the file is: a Dextra log, or a table of results drawn like one.
    enum class Format {
        Log,         ///< `# dextra-log 1`: time in s since the start
        SpeedTest,   ///< a speed test's result CSV: the Fig. 9 band over time since the command
                     ///< (s), the per-trial table and mean/std as header lines
        PlayLatency, ///< a Play latency log: one row per throw at its receive time (s)
    };
    QString path;
    Format format = Format::Log;
    int version = 0;
    /// The header's `# key: value` lines (started_utc, transport, rate_hz, scheduling, units, …).
    QMap<QString, QString> header;
    std::optional<DesignDocument> design; ///< from `# design: {…}`; none for `# design: none`
    std::vector<RecordedServo> servos;
    /// columns[0] is time_s (strictly increasing); the event column is kept in `events`.
    std::vector<RecordingColumn> columns;
    std::vector<RecordingEvent> events;
    std::size_t rows = 0;
    int flexTime = -1, flex1 = -1, flex2 = -1; ///< column indices, −1 when absent
    /// The `# summary:` trailer's key=value pairs; empty when the log was cut before it.
    QMap<QString, QString> summary;
    QString stopped; ///< the `# stopped:` reason, if any
    /// The file ended inside a row (an unplug or a crash): that partial row was dropped.
    bool truncated = false;
    /// No `# summary:` trailer: the recording did not finish (it may still be complete up to the cut).
    bool finished() const { return !summary.isEmpty(); }

    const ColumnValues &time() const { return columns.front().values; }
    int columnIndex(const QString &name) const;
};

struct ReadOptions
{
    const std::atomic<bool> *cancel = nullptr;     ///< polled while reading; a cancelled read is an error
    std::function<void(double fraction)> progress; ///< 0…1, called a few hundred times at most
    /// Threads that parse the rows, each a contiguous run of lines; 0: one below 8 MiB of rows,
    /// else one per core (at most 8). The result never depends on it (the fuzzer checks that).
    unsigned threads = 0;
};

/**
 * Reads a Dextra log. A foreign or damaged file is refused with a one-line reason that names
 * the line (and the column): an empty or binary file, an unknown version, a missing time or
 * event column, a field that is not a number, a row with the wrong number of fields, time that
 * does not increase. A last line without its newline is dropped and `truncated` set.
 */
Result<Recording> readRecording(const QString &path, const ReadOptions &options = {});
/// The same on bytes already in memory (tests, fuzzing); `name` stands for the path in messages.
Result<Recording> parseRecording(QByteArrayView bytes, const QString &name, const ReadOptions &options = {});

/**
 * A speed test's result CSV (Control ▸ Speed test ▸ Export CSV, first line `# dextra speed
 * test`) or a Play latency log (`# dextra play latency log`) as a Recording to draw: the
 * band's columns over time_s = its time_ms / 1000, or the throws' to_command_ms, to_arrival_ms,
 * total_ms and confidence over time_s = received_s, each throw an event ("throw N: human →
 * hand, outcome"). Refused like a log, with the line and the reason. readRecording() calls it
 * for files with these first lines.
 */
Result<Recording> parseResultTable(QByteArrayView bytes, const QString &name);
/// The bytes start like a file parseResultTable() reads.
bool isResultTable(QByteArrayView bytes);

} // namespace dextra
