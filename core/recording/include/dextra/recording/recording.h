// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/design/designfile.h"
#include "dextra/formats/log.h"
#include "dextra/recording/decimation.h"

#include <QByteArrayView>
#include <QString>

#include <optional>
#include <vector>

namespace dextra {

/**
 * A recording opened to be looked at: a Dextra log (`# dextra-log 1`, written by Control ▸
 * Record and `dextra-cli log`) or a table of results drawn like one, held in columns as
 * core/formats reads them, with its design read and each column's extremes per block.
 */
struct Recording : LogFile
{
    /// What the file is: a Dextra log, or a table of results drawn like one.
    enum class Format {
        Log,         ///< `# dextra-log 1`: time in s since the start
        SpeedTest,   ///< a speed test's result CSV: the Fig. 9 band over time since the command
                     ///< (s), the per-trial table and mean/std as header lines
        PlayLatency, ///< a Play latency log: one row per throw at its receive time (s)
    };
    Format format = Format::Log;
    std::optional<DesignDocument> design; ///< from `# design: {…}`; none for `# design: none`
    /// Per column, the values' extremes per block, for drawing a long log whole.
    std::vector<MinMaxBlocks> blocks;
};

/// Reads a Dextra log, a speed test's table or a Play latency log (by its first line), refused
/// like parseLog() refuses a file.
Result<Recording> readRecording(const QString &path, const LogReadOptions &options = {});
/// The same on bytes already in memory (tests, fuzzing); `name` stands for the path in messages.
Result<Recording> parseRecording(QByteArrayView bytes, const QString &name, const LogReadOptions &options = {});

} // namespace dextra
