// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/design/designfile.h"
#include "dextra/design/geometry.h"
#include "dextra/design/stroke.h"
#include "dextra/bus/speedtest.h"
#include "dextra/recording/recording.h"

#include <optional>
#include <vector>

namespace dextra {

/// What one servo did in a recording (intact samples only).
struct RecordedServoSummary
{
    int id = 0;
    std::size_t samples = 0; ///< rows
    std::size_t lost = 0;    ///< rows whose frame did not arrive intact
    std::optional<double> positionMin, positionMax; ///< steps; none when every sample was lost
    std::optional<double> thetaMin, thetaMax;       ///< rad, through the recorded calibration
};

struct RecordingSummary
{
    std::size_t rows = 0;
    double duration = 0;     ///< s, first row to last
    double achievedRate = 0; ///< Hz, (rows − 1) / duration
    std::size_t lostSamples = 0;
    std::vector<RecordedServoSummary> servos;
    std::size_t events = 0;
    /// The file ended inside a row, or without its summary trailer: the recording was cut.
    bool cut = false;
};

RecordingSummary summarize(const Recording &recording);

/// The lever angle of every row for one servo (rad, NaN for lost samples): the recorded θ
/// column, or the recorded calibration applied to the position when the log has none.
std::vector<double> leverAngles(const Recording &recording, const LoggedServo &servo);

/**
 * A flex sensor's reading fitted to the finger's flexion, against the tendon length the lever
 * pulled. Each intact sample pairs a distinct flex sample with the lever angle of its row; the
 * pulled length is the design's tendon length ℓ(θ_A) (evaluatePose) minus ℓ at the measured
 * extension. The reading is fitted to the pulled length by isotonic regression
 * (pool-adjacent-violators, least squares, non-decreasing or non-increasing as the reading's
 * covariance with the pull says), so the fit is monotone whatever the noise. Flexion is the fit
 * scaled so its value at the least pull is 0 (extended) and at the most pull 1 (flexed): the
 * log must go from full extension to full flexion (a speed test, a gesture) for that to hold.
 * The design expects flexion = pull / ΔL (ΔL its pull length). From the fit:
 * - onset pull: the least pull at which the fitted flexion reaches 5 %;
 * - full pull: the least pull at which it reaches 95 %;
 * - slack = onset pull − 5 % of ΔL (positive: the finger starts late, a slack tendon);
 * - stretch = (full pull − onset pull) − 90 % of ΔL (positive: more pull than designed for the
 *   same flexion, a tendon that stretches or a finger that needs more travel);
 * - flexion at the designed pull: the fit at ΔL (none when the log never pulled that far).
 */
struct FlexFit
{
    int channel = 0;            ///< 0: flex1_mv, 1: flex2_mv
    std::size_t samples = 0;    ///< fitted samples
    bool increasing = true;     ///< the reading grows with the pull
    double readingExtended = 0; ///< mV, the fit at the least pull
    double readingFlexed = 0;   ///< mV, the fit at the most pull
    double designedPull = 0;    ///< ΔL, m
    double onsetPull = 0, fullPull = 0; ///< m
    double slack = 0, stretch = 0;      ///< m
    std::optional<double> flexionAtDesignedPull;
    struct Point
    {
        double pulledLength = 0; ///< m
        double reading = 0;      ///< mV, the fit there
        double flexion = 0;      ///< 0…1
    };
    /// The fit at kFlexFitPoints pulled lengths evenly over the measured pull.
    std::vector<Point> points;
};
constexpr int kFlexFitPoints = 41;
constexpr std::size_t kFlexFitMinSamples = 10;

/**
 * Least-squares isotonic regression by pool-adjacent-violators: the non-decreasing sequence
 * closest to `values` (in their order) in the sum of weight × squared difference; no weights:
 * all 1. O(n).
 */
std::vector<double> isotonicFit(const std::vector<double> &values, const std::vector<double> &weights = {});

/// One motor's measured lever travel in a recording (intact samples only).
struct MeasuredTravel
{
    int id = 0;
    std::size_t samples = 0;
    double extension = 0, flexion = 0;      ///< the smallest and largest measured θ_A, rad
    int extensionStep = 0, flexionStep = 0; ///< their steps
    /// Within kStallSteps of the flexion step with |load| ≥ kStallLoad (none: position-only log).
    std::optional<double> stalledSeconds;
};

/**
 * As built vs as designed, per motor: the measured lever travel against the design's stroke
 * θ_A0 … θ_A0 + Δθ_A (+ the firmware's over-flex).
 * - extension / flexion: the smallest and largest measured θ_A;
 * - start offset = measured extension − θ_A0 (positive: the built lever starts later);
 * - stroke shortfall = Δθ_A − (flexion − extension) (positive: the finger travels less than
 *   designed; negative: more);
 * - over-flex used = measured flexion − (θ_A0 + Δθ_A);
 * - stalled on the palm: the time spent within kStallSteps of the flexion position with the
 *   load magnitude at least kStallLoad (a motion or full log; none with a position-only log);
 * - suggested calibration: the one calibrationFromRecord() makes from the measured extension
 *   and flexion steps with θ_A0 as the reference angle, i.e. what maps the measured extension
 *   onto the design's start angle;
 * - the flex fit where the motor's flex sensor was logged (FlexFit).
 */
struct AsBuiltMotor
{
    int id = 0;
    std::size_t samples = 0;
    double extension = 0, flexion = 0;        ///< measured θ_A, rad
    int extensionStep = 0, flexionStep = 0;   ///< measured steps
    double designedStart = 0, designedEnd = 0; ///< θ_A0 and θ_A0 + Δθ_A, rad
    double startOffset = 0;
    double strokeShortfall = 0;
    double overFlexUsed = 0;
    std::optional<double> stalledSeconds;
    std::optional<MotorCalibration> suggestedCalibration;
    QString suggestionError; ///< why there is no suggestion (e.g. too little travel)
    std::optional<FlexFit> flexFit;
    QString flexFitError; ///< why a logged flex sensor gave no fit (empty when none was logged)
};

struct AsBuiltReport
{
    Stroke designed;            ///< the design's optimal stroke
    std::vector<AsBuiltMotor> motors;
};

constexpr int kStallSteps = 3;
constexpr double kStallLoad = 500; ///< 0.1 % duty: half the servo's torque

/**
 * The speed test's analysis (analyseSpeedTest(), the live test's own code) on a recorded log.
 * Trials are the log's goal events of servo `options.id`: a goal to the flexion step followed
 * by a goal to the extension step. The steps are the options' (−1: the two steps the goals go
 * to, flexion the one with the larger θ through the recorded calibration). A trial's samples
 * run from the row of the goal before its flexion command to the row before the goal after its
 * extension command (the live test's trial: rest at extension, flexion, extension); flex
 * samples are the rows' flex_time_s/flexN_mv, each distinct sample once. A command's time is
 * its event's `wire_end_s` (a speed test's log: the same as the live test used), else its row's
 * time (the first sample after the command: the latencies then read up to one period short).
 * The outlier rule's resolution is one period of the header's rate_hz.
 */
Result<SpeedTestResult> speedTestFromRecording(const Recording &recording, const SpeedTestOptions &options);

/**
 * Overlays aligned at an event (the paper's Fig. 9): every occurrence of `event` in the
 * recordings, one trace each of `column` on a grid from −before to +after s around the
 * event's time (a goal's `wire_end_s` when it has one), linearly interpolated between the
 * samples like the speed test's band; NaN where a neighbouring sample was lost or the grid
 * leaves the recording, never a made-up value. The band is the mean ± std over the traces'
 * finite values at each grid point (NaN where none is).
 * An event matches when its text is `event`, or both are goals of the same servo and step
 * (so "goal 1 2465" matches a speed test's "goal 1 2465 wire_end_s=…").
 */
struct AlignedOverlay
{
    std::vector<double> time; ///< s relative to the event
    struct Trace
    {
        QString label;        ///< "run.csv @ 1.234 s"
        std::vector<double> values;
    };
    std::vector<Trace> traces;
    std::vector<double> mean, lower, upper; ///< mean, mean − std, mean + std
};
/// The key overlays group events by: the text without a goal's wire time.
QString eventKey(const QString &eventText);
/// Errors: a bad window or grid, a recording without the column, no matching event.
Result<AlignedOverlay> alignAtEvent(const std::vector<const Recording *> &recordings, const QString &column,
                                    const QString &event, double before, double after, double grid);

/// Each servo's measured travel (servos without an intact sample are left out).
std::vector<MeasuredTravel> measureTravel(const Recording &recording);
/// The report of measured travel against a stroke (no flex fit: that needs the samples).
AsBuiltReport compareTravel(const std::vector<MeasuredTravel> &travel, const Stroke &designed);
/**
 * The flex sensor of servo `travel.id` (flex1_mv for servo 1, flex2_mv for servo 2) fitted
 * against the pull of `geometry` (FlexFit). Errors: no such column, fewer than
 * kFlexFitMinSamples samples, a reading that never changes or a lever that never moves.
 */
Result<FlexFit> fitFlexToPull(const Recording &recording, const MeasuredTravel &travel, const Geometry &geometry,
                              double designedPull);

/// measureTravel() against the design's optimal stroke, with the flex fits where a flex
/// sensor was logged. Errors: the design has no feasible stroke, or no servo of the log has an
/// intact sample.
Result<AsBuiltReport> compareWithDesign(const Recording &recording, const DesignDocument &design);

} // namespace dextra
