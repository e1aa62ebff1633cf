// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/formats/columns.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QFile>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <optional>

/**
 * The Play latency log (Play ▸ Latency log, `dextra-cli play --log`): `# dextra play latency
 * log`, '#' comment lines, the column line, then one line per throw. Times in ms, an empty field
 * where a figure does not exist. docs/formats.md §5 describes it for users.
 */
namespace dextra {

inline constexpr char kLatencyLogMagic[] = "# dextra play latency log";

/// One throw as the log holds it (the game's symbols and outcome by name).
struct LatencyRecord
{
    std::uint64_t throwIndex = 0;
    QString human, hand, outcome;
    double confidence = 1;
    std::optional<double> senderTime; ///< ms, the sender's clock
    double received = 0;              ///< s, the host's monotonic clock
    bool sent = false;
    double toCommand = 0;             ///< s
    std::optional<double> toArrival;  ///< s
    std::optional<double> total;      ///< s
    bool stalled = false;
    bool superseded = false;
    bool timedOut = false;
    bool noMotion = false;
    QString output;
    QString error;
};

/// The column line (newline included).
QByteArray latencyLogColumnLine();
/// One throw's line (newline included); never "nan".
QByteArray latencyLogRow(const LatencyRecord &record);

/**
 * Writes the log incrementally: each throw's line is complete and flushed at once, so a crash
 * or unplug loses nothing but the throw in flight.
 */
class LatencyLogWriter
{
public:
    ~LatencyLogWriter();
    /// Truncates and writes the header; `comments` become '# ' lines.
    Status open(const QString &path, const QStringList &comments = {});
    bool isOpen() const { return m_file.isOpen(); }
    Status write(const LatencyRecord &record);
    void close();
    QString path() const { return m_file.fileName(); }

private:
    QFile m_file;
};

/**
 * A latency log as a ColumnTable to draw: to_command_ms, to_arrival_ms, total_ms and
 * confidence over time_s = received_s, each throw an event ("throw N: human → hand,
 * outcome"). Refused with the line and the reason.
 */
Result<ColumnTable> parseLatencyLog(QByteArrayView bytes, const QString &name);

} // namespace dextra
