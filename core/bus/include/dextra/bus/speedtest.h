// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/buscontroller.h"
#include "dextra/bus/flexsource.h"
#include "dextra/common/result.h"
#include "dextra/formats/speedtesttable.h"

#include <QString>

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace dextra {

/// The flex-signal thresholds of a limit-to-limit timing (normalised 0 = extended, 1 = flexed):
/// the speed test's defaults, and the simulator's ground truth on its finger's flexion.
constexpr double kFlexLow = 0.05;
constexpr double kFlexHigh = 0.95;

/**
 * The speed test of the paper's Sec. IV / Fig. 9: N trials of flexion then extension of one
 * motor, polling its encoder (and the flex sensor when the link carries one).
 *
 * Definitions (all times from the same monotonic clock as the bus):
 * - command time: the goal write's last byte on the wire (send time + wire time);
 * - motion start: extrapolated from the encoder. During the acceleration ramp the
 *   displacement is d = a/2·(t − t0)², so √d is a straight line in t whose zero is t0; it is
 *   fitted to the samples with 1.5 ≤ d ≤ rampSteps (the first sample with d ≥ 1 if fewer
 *   than three such samples exist). Latency = motion start − command time.
 * - motor travel: motion start → first sample within 2 steps of the final position;
 * - flex signal normalised per trial: 0 at the mean of the 50 ms before the flexion
 *   command, 1 at the mean of the 50 ms before the extension command;
 * - flexion (limit-to-limit) = time from the signal crossing `low` upward to crossing `high`
 *   upward; extension = from crossing `high` downward to crossing `low` downward (crossings
 *   interpolated linearly between samples);
 * - backlash latency = extension's `high` crossing − extension motion start;
 * - a trial has flex timings only if the signal's step (extended → flexed level) is more than
 *   10× its standard deviation at rest, so a sensor that does not follow this finger (wrong
 *   column or motor) gives none instead of noise crossings.
 *
 * Outliers (flagOutliers(), the one rule for the GUI, the CLI and the CSV): a trial is
 * excluded from the summary (mean ± std and the Fig. 9 band) but kept, with its reason, in the
 * per-trial results when
 * - its motor travel was not timed (the servo was not within 2 steps of its final position
 *   before the window ended; motorFlexion or motorExtension is then 0), or
 * - one of its timings lies further from that timing's median over the other timed trials than
 *   kOutlierScale robust standard deviations: |x − median| > 3.5 · max(1.4826 · MAD, resolution)
 *   (the modified z-score of Iglewicz and Hoaglin; MAD = median absolute deviation). The
 *   resolution (one poll period, at least 1 ms) keeps trials that differ by less than the clock
 *   resolves from being called outliers when the spread is tiny (the simulator's). It needs at
 *   least kOutlierMinTrials timed trials.
 */
struct SpeedTestOptions
{
    int id = 1;
    int extensionStep = -1;  ///< −1: the published firmware's position for this motor
    int flexionStep = -1;
    int trials = 20;
    double pollRate = 1000;  ///< Hz
    double settle = 0.3;     ///< s at extension before each trial
    double window = 0.4;     ///< s recorded after each command
    double low = kFlexLow;
    double high = kFlexHigh;
    double rampSteps = 12;   ///< displacement range used for the √d fit
    int speed = 0;           ///< goal speed register (0 = maximum)
    int acceleration = 0;    ///< register 41 (0 = the servo's maximum)
    /// Flex samples on the bus clock (a FlexSerialInput, the simulated hand's sensors); null: none.
    FlexSource *flexSource = nullptr;
    /// Which of a sample's two values is this finger's sensor; −1: the motor's own (motor 1 →
    /// 0, motor 2 → 1). A sensor port with one value column is channel 0 for either motor.
    int flexChannel = -1;
    /// A flex sensor was given for this test: a trial without flex samples, or whose signal
    /// does not go low → high → low, is an error instead of a trial without flex timings.
    bool requireFlex = false;
    /// Also records the test to this Dextra log (one row per poll, Position block, the flex
    /// sample newest at each poll, every goal as an event; the trial commands carry their
    /// wire time as `wire_end_s=…`), so analyseSpeedTest() on it gives the same numbers; a flex
    /// sensor delivering several samples in one poll loses all but the newest to the log.
    QString logPath;
};

/// One polled time series, for analysis tests.
struct Series
{
    std::vector<double> t;
    std::vector<double> v;
};

/**
 * One trial's samples, what the analysis takes: polled live, or read back from a log of the
 * test. Times on one clock, s (the live test: since its start, as a log of it holds them).
 */
struct SpeedTrialSamples
{
    double flexionCommand = 0;   ///< the goal's last byte on the wire
    double extensionCommand = 0;
    Series position;             ///< steps, from the rest at extension to the end of the trial
    Series flex;                 ///< this finger's flex sensor, mV; empty without one
};

/// One trial analysed: its timings and its normalised signal on the band's grid.
struct AnalysedTrial
{
    TrialTimings timings;
    std::vector<double> flexionBand, extensionBand;
};

/// The band's grid: every ms from the command to the end of the window.
std::vector<double> speedTestBandTime(const SpeedTestOptions &options);
/// The definitions above on one trial (`trialNumber` for messages; uses id, low, high,
/// rampSteps, window and requireFlex of the options).
Result<AnalysedTrial> analyseSpeedTrial(SpeedTrialSamples samples, const SpeedTestOptions &options, int trialNumber);
/// Outliers flagged at `resolution` (s), the summary and the band over the included trials.
SpeedTestResult combineSpeedTrials(const std::vector<AnalysedTrial> &trials, const SpeedTestOptions &options,
                                   double resolution);
/// The whole analysis on recorded trials: what the live test computes, on the same samples.
Result<SpeedTestResult> analyseSpeedTest(const std::vector<SpeedTrialSamples> &trials, const SpeedTestOptions &options,
                                         double resolution);

/// The event a speed test log marks its trial commands with, and its parse (nullopt: another event).
struct GoalEvent
{
    int id = 0;
    int step = 0;
    std::optional<double> wireEnd; ///< s on the log's clock; none for a plain "goal ID STEP"
};
QString goalEventText(int id, int step, std::optional<double> wireEnd = std::nullopt);
std::optional<GoalEvent> parseGoalEvent(const QString &text);

/// Runs the test. `cancel` (may be null) is polled between samples; `progress(trial)` after
/// each trial. Torque is switched on with the safe start and left on at extension.
Result<SpeedTestResult> runSpeedTest(BusController &bus, const SpeedTestOptions &options,
                                     const std::atomic<bool> *cancel = nullptr,
                                     const std::function<void(int)> &progress = {});

/// Motion start by the √d fit described above; nullopt if the series never moves.
std::optional<double> motionStart(const Series &position, double commandTime, double rampSteps = 12);
/// First linear-interpolated crossing of `level` after `from`, upward or downward.
std::optional<double> crossing(const Series &s, double level, bool upward, double from);
MeanStd meanStd(const std::vector<double> &values);
/// Linear interpolation of a time-sorted series at t (the end values beyond its ends); how
/// the band samples each trial on its grid.
double interpolateAt(const Series &s, double t);

/// The outlier rule's threshold in robust standard deviations, and the fewest timed trials
/// it compares (with fewer, only untimed motor travel excludes a trial).
constexpr double kOutlierScale = 3.5;
constexpr int kOutlierMinTrials = 3;
/// Sets each trial's excludedBecause by the outlier rule above (`resolution` in s: the
/// timings' quantum, e.g. the poll period) and returns how many trials are excluded.
int flagOutliers(std::vector<TrialTimings> &trials, double resolution);
/// The means ± std, hasFlex and excludedTrials of `result` from its trials' flags.
void summarise(SpeedTestResult &result);
/// The rule in one line, for the CSV header and the CLI's JSON.
QString outlierRuleText(double resolution);

} // namespace dextra
