// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/formats/columns.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <cstdint>
#include <vector>

/**
 * A speed test's result table (Control ▸ Speed test ▸ Export CSV): `# dextra speed test`, the
 * outlier line, the per-trial table with its mean and std rows, an empty line, then the Fig. 9
 * band over the time since the command. What it holds is SpeedTestResult; docs/formats.md §4
 * describes it for users.
 */
namespace dextra {

inline constexpr char kSpeedTestMagic[] = "# dextra speed test";

struct TrialTimings
{
    double flexionCommand = 0;   ///< command times on the bus clock, s
    double extensionCommand = 0;
    double latency = 0;          ///< flexion command → motion start, s
    double extensionLatency = 0; ///< extension command → motion start, s
    double motorFlexion = 0;     ///< motion start → at the flexion goal (or stalled), s
    double motorExtension = 0;
    bool hasFlex = false;
    double flexion = 0;          ///< flex signal low → high, s
    double extension = 0;        ///< flex signal high → low, s
    double backlash = 0;         ///< extension motion start → flex signal leaves high, s
    /// Why the outlier rule excludes this trial from the summary; empty: included.
    QString excludedBecause;
    bool excluded() const { return !excludedBecause.isEmpty(); }
};

struct MeanStd
{
    double mean = 0;
    double std = 0; ///< sample standard deviation (0 for one trial)
};

struct SpeedTestResult
{
    std::vector<TrialTimings> trials;
    /// Over the included trials; NaN when every trial was excluded.
    MeanStd latency, extensionLatency, motorFlexion, motorExtension, flexion, extension, backlash;
    int excludedTrials = 0;      ///< trials the outlier rule left out of the summary and the band
    double timingResolution = 0; ///< s, the quantum the outlier rule was applied with
    bool hasFlex = false;
    /// Fig. 9 band: time since the command (s) and, per grid point, the mean and std over the
    /// trials of the normalised flex signal (or of the normalised encoder position without a
    /// flex sensor), for flexion and for extension.
    std::vector<double> bandTime;
    std::vector<MeanStd> flexionBand, extensionBand;
    std::uint64_t lostSamples = 0;
};

/// The table of `result`; `outlierRule` is the rule in words for its header.
QByteArray speedTestTable(const SpeedTestResult &result, const QString &outlierRule);

/**
 * A speed test's table as a ColumnTable to draw: the band's columns over time_s = time_ms /
 * 1000; the outliers line, the trial count and each timing's "mean ± std" as header entries.
 * Refused with the line and the reason.
 */
Result<ColumnTable> parseSpeedTestTable(QByteArrayView bytes, const QString &name);

} // namespace dextra
