// SPDX-License-Identifier: GPL-3.0-or-later
// Replay logs on arbitrary bytes: the entries kept have finite, non-negative, non-decreasing
// times and valid predictions, every other line is counted, and the entries written back
// as a log parse to the same entries.
#include "require.h"
#include "dextra/play/message.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

using dextra::fuzz::require;
using namespace dextra::play;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray text(reinterpret_cast<const char *>(data), qsizetype(size));
    const ReplayLog log = parseReplayLog(text);
    const qsizetype lines = text.count('\n') + 1;
    require(qsizetype(log.entries.size()) + log.malformed + log.unknownSymbol + log.noSymbol <= lines,
            "more entries and problems than lines");
    require(log.problems.size() <= 20, "more than 20 problems listed");
    double last = 0;
    QByteArray written;
    for (const ReplayEntry &e : log.entries) {
        require(std::isfinite(e.time) && e.time >= 0 && e.time >= last, "entry time negative, not finite or out of order");
        require(e.line >= 1 && e.line <= lines, "entry line number outside the file");
        require(std::isfinite(e.prediction.confidence) && e.prediction.confidence >= 0 && e.prediction.confidence <= 1,
                "confidence outside [0, 1]");
        last = e.time;
        written += formatReplayLine(e.time, e.prediction);
    }
    const ReplayLog again = parseReplayLog(written);
    require(again.entries.size() == log.entries.size() && again.malformed == 0, "its own log does not parse back");
    for (std::size_t i = 0; i < log.entries.size(); ++i) {
        require(again.entries[i].prediction.symbol == log.entries[i].prediction.symbol, "a symbol changed");
        require(std::abs(again.entries[i].time - log.entries[i].time) <= 1e-9 * log.entries[i].time + 1e-12,
                "a time changed");
    }
    return 0;
}
