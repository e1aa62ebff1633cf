// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/common/servounits.h"
#include "dextra/formats/columns.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QFile>
#include <QString>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

/**
 * The Dextra log (`# dextra-log 1`), written by Control ▸ Record, `dextra-cli log` and the
 * speed test, read by Recordings and `dextra-cli analyse`: '#' header lines (the format and
 * version, start time, transport, rate, scheduling, units, each servo's calibration, the design
 * as compact JSON), one column line, one line per row, and a `# stopped:` / `# summary:`
 * trailer. A lost sample is a row with `ok` 0 and empty fields: never a stale or made-up
 * value. docs/formats.md §3 describes it for users.
 */
namespace dextra {

inline constexpr char kLogMagic[] = "# dextra-log ";
inline constexpr int kLogVersion = 1;

/// What each row holds per servo: which of the feedback registers were read.
enum class LogBlock {
    Position, ///< position (and θ_A from it)
    Motion,   ///< + speed and load (default)
    Full,     ///< + voltage, temperature, status
};

/// One servo in one row. `ok` false: the frame did not arrive intact (the fields are unset).
struct ServoSample
{
    int id = 0;
    bool ok = false;
    int position = 0;
    int speed = 0;
    int load = 0;
    double voltage = 0;
    int temperature = 0;
    int status = 0;    ///< register 65 with the Full block, else the reply's status byte (the same bits)
    double current = 0; ///< A (Full block only; not written to the log)
    bool full = false; ///< voltage, temperature and current were read (the Full block)
    double theta = 0;  ///< lever angle from the calibration (rad); valid with ok
};

struct LogRow
{
    double time = 0;       ///< s since the start of the log, monotonic, on the transport clock
    std::vector<ServoSample> servos;
    bool hasFlex = false;
    double flexTime = 0;   ///< time of the newest flex sample merged into this row
    double flexMv[2] = {0, 0};
    QString event;         ///< a command sent just before this row, e.g. "goal 1 2465"
};

/// A servo's calibration as the header records it; `isDefault`: the bus had none for it.
struct LogCalibration
{
    MotorCalibration calibration;
    bool isDefault = true;
};

/// What the header lines say.
struct LogHeader
{
    QString transport;
    double rate = 0;  ///< Hz
    QString scheduling;
    std::vector<int> ids;
    LogBlock block = LogBlock::Motion;
    std::vector<LogCalibration> calibrations; ///< one per id
    QByteArray designJson; ///< the open design file as compact JSON; empty: none
};

/// The `# summary:` trailer: the recording's counts.
struct LogTotals
{
    std::uint64_t rows = 0;
    std::uint64_t lost = 0;
    std::uint64_t lateTicks = 0;
    std::uint64_t caughtUpTicks = 0;
    std::uint64_t timeouts = 0;
    std::uint64_t stalls = 0;
    std::uint64_t lateReplies = 0;
    std::uint64_t badChecksum = 0;
    std::uint64_t implausible = 0;
    std::uint64_t unconfirmed = 0;
};

/// The column line for these servos and block (newline included).
QByteArray logColumnLine(const std::vector<int> &ids, LogBlock block);
/// One row's line (newline included); a lost sample's fields empty, commas in the event become ';'.
QByteArray logRowLine(const LogRow &row, LogBlock block);
/// `value` as a log holds it: written with `decimals` and read back (time 6, theta 6, flex mV 1).
/// Who analyses live what a log will hold works on these values, so reading the log back
/// gives the same numbers, not nearly the same.
double asLogged(double value, int decimals);

/**
 * Writes a log incrementally: complete lines only, buffered until flush(), so a caller that
 * flushes every few tens of ms loses at most that much to an unplug or a crash and never
 * leaves a half-written line.
 */
class LogWriter
{
public:
    ~LogWriter();
    /// Opens `path` (truncating) and writes the header, flushed.
    Status open(const QString &path, const LogHeader &header);
    bool isOpen() const { return m_file.isOpen(); }
    /// Buffers a row (nothing when not open).
    void append(const LogRow &row);
    /// Writes the buffered rows.
    void flush();
    /// Writes `# stopped: reason` (when there is one) and the summary, and closes (idempotent).
    void close(const QString &stopReason, const LogTotals &totals);

private:
    QFile m_file;
    LogBlock m_block = LogBlock::Motion;
    QByteArray m_pending;
};

/// Where one servo's fields are among a log's columns (−1: not logged with this block), and its
/// calibration as the header recorded it.
struct LoggedServo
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

/// A log as read: its columns (8 bytes a value, no per-sample objects), the servos among them,
/// and the design line still as JSON (its reader is the design's).
struct LogFile : ColumnTable
{
    /// The `# design:` line's JSON; none for `# design: none` or no such line.
    std::optional<QByteArray> designJson;
    std::size_t designLine = 0; ///< its line number, for a message about it
    std::vector<LoggedServo> servos;
    int flexTime = -1, flex1 = -1, flex2 = -1; ///< column indices, −1 when absent
};

struct LogReadOptions
{
    const std::atomic<bool> *cancel = nullptr;     ///< polled while reading; a cancelled read is an error
    std::function<void(double fraction)> progress; ///< 0…1, called a few hundred times at most
    /// Threads that parse the rows, each a contiguous run of lines; 0: one below 8 MiB of rows,
    /// else one per core (at most 8). The result never depends on it (the fuzzer checks that).
    unsigned threads = 0;
};

/// The threads parseLog() uses for `bytes` bytes.
unsigned logReadThreads(const LogReadOptions &options, std::size_t bytes);

/**
 * Reads a log held in memory; `name` stands for the path in messages. A foreign or damaged
 * file is refused with a one-line reason that names the line (and the column): an empty or
 * binary file, an unknown version, a missing time or event column, a field that is not a
 * number, a row with the wrong number of fields, time that does not increase. A last line
 * without its newline is dropped and `truncated` set.
 */
Result<LogFile> parseLog(QByteArrayView bytes, const QString &name, const LogReadOptions &options = {});

} // namespace dextra
