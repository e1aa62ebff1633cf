// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/recording/analysis.h"

#include "dextra/design/sweep.h"
#include "dextra/bus/calibration.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <limits>

namespace dextra {

namespace {

bool intact(const Recording &r, const LoggedServo &s, std::size_t row)
{
    return r.columns[std::size_t(s.ok)].values[row] == 1.0;
}

} // namespace

std::vector<double> leverAngles(const Recording &recording, const LoggedServo &servo)
{
    if (servo.theta >= 0) {
        const ColumnValues &theta = recording.columns[std::size_t(servo.theta)].values;
        return {theta.begin(), theta.end()};
    }
    const ColumnValues &position = recording.columns[std::size_t(servo.position)].values;
    std::vector<double> theta(position.size());
    std::transform(position.begin(), position.end(), theta.begin(), [&servo](double p) {
        return std::isfinite(p) ? servo.calibration.stepToTheta(p) : std::numeric_limits<double>::quiet_NaN();
    });
    return theta;
}

RecordingSummary summarize(const Recording &recording)
{
    RecordingSummary s;
    s.rows = recording.rows;
    if (recording.rows > 1) {
        s.duration = recording.time().back() - recording.time().front();
        s.achievedRate = s.duration > 0 ? double(recording.rows - 1) / s.duration : 0;
    }
    s.events = recording.events.size();
    s.cut = recording.truncated || !recording.finished();
    for (const LoggedServo &servo : recording.servos) {
        RecordedServoSummary out;
        out.id = servo.id;
        out.samples = recording.rows;
        const ColumnValues &position = recording.columns[std::size_t(servo.position)].values;
        const std::vector<double> theta = leverAngles(recording, servo);
        for (std::size_t i = 0; i < recording.rows; ++i) {
            if (!intact(recording, servo, i)) {
                ++out.lost;
                continue;
            }
            out.positionMin = std::min(out.positionMin.value_or(position[i]), position[i]);
            out.positionMax = std::max(out.positionMax.value_or(position[i]), position[i]);
            out.thetaMin = std::min(out.thetaMin.value_or(theta[i]), theta[i]);
            out.thetaMax = std::max(out.thetaMax.value_or(theta[i]), theta[i]);
        }
        s.lostSamples += out.lost;
        s.servos.push_back(out);
    }
    return s;
}

Result<SpeedTestResult> speedTestFromRecording(const Recording &recording, const SpeedTestOptions &o)
{
    const auto servo = std::find_if(recording.servos.begin(), recording.servos.end(),
                                    [&o](const LoggedServo &s) { return s.id == o.id; });
    if (servo == recording.servos.end()) {
        QStringList ids;
        for (const LoggedServo &s : recording.servos)
            ids << QString::number(s.id);
        return Error{QCoreApplication::translate("dextra", "id: servo %1 is not in the log (it has %2)")
                         .arg(o.id)
                         .arg(ids.isEmpty() ? QStringLiteral("none") : ids.join(QStringLiteral(", ")))};
    }
    struct Goal
    {
        std::size_t row;
        int step;
        double commandTime;
    };
    std::vector<Goal> goals;
    std::vector<int> steps;
    for (const DataEvent &e : recording.events) {
        const std::optional<GoalEvent> g = parseGoalEvent(e.text);
        if (!g || g->id != o.id)
            continue;
        goals.push_back({e.row, g->step, g->wireEnd.value_or(e.time)});
        if (std::find(steps.begin(), steps.end(), g->step) == steps.end())
            steps.push_back(g->step);
    }
    int extension = o.extensionStep, flexion = o.flexionStep;
    if (extension < 0 || flexion < 0) {
        if (steps.size() != 2) {
            QStringList found;
            for (int s : steps)
                found << QString::number(s);
            return Error{QCoreApplication::translate("dextra", "the log's goals for servo %1 go to %2 different steps (%3), "
                                                               "not 2: give the flexion and extension steps")
                             .arg(o.id)
                             .arg(steps.size())
                             .arg(found.join(QStringLiteral(", ")))};
        }
        const bool firstFlexes = servo->calibration.stepToTheta(steps[0]) > servo->calibration.stepToTheta(steps[1]);
        flexion = firstFlexes ? steps[0] : steps[1];
        extension = firstFlexes ? steps[1] : steps[0];
    }

    const ColumnValues &time = recording.time();
    const ColumnValues &ok = recording.columns[std::size_t(servo->ok)].values;
    const ColumnValues &position = recording.columns[std::size_t(servo->position)].values;
    const int channel = o.flexChannel >= 0 ? o.flexChannel : (o.id == 2 ? 1 : 0);
    const int flexColumn = channel == 0 ? recording.flex1 : recording.flex2;
    const bool hasFlex = recording.flexTime >= 0 && flexColumn >= 0;
    std::vector<SpeedTrialSamples> trials;
    std::uint64_t lost = 0;
    for (std::size_t i = 0; i + 1 < goals.size(); ++i) {
        if (goals[i].step != flexion || goals[i + 1].step != extension)
            continue;
        const std::size_t from = i > 0 ? goals[i - 1].row : 0;
        const std::size_t to = i + 2 < goals.size() ? goals[i + 2].row : recording.rows;
        SpeedTrialSamples trial;
        trial.flexionCommand = goals[i].commandTime;
        trial.extensionCommand = goals[i + 1].commandTime;
        // The sample the row before the trial held is not the trial's.
        double heldFlex = std::numeric_limits<double>::quiet_NaN();
        if (hasFlex && from > 0)
            heldFlex = recording.columns[std::size_t(recording.flexTime)].values[from - 1];
        for (std::size_t row = from; row < to; ++row) {
            if (ok[row] == 1.0) {
                trial.position.t.push_back(time[row]);
                trial.position.v.push_back(position[row]);
            } else {
                ++lost;
            }
            if (!hasFlex)
                continue;
            const double flexTime = recording.columns[std::size_t(recording.flexTime)].values[row];
            const double mv = recording.columns[std::size_t(flexColumn)].values[row];
            if (!std::isfinite(flexTime) || !std::isfinite(mv) || flexTime == heldFlex)
                continue;
            heldFlex = flexTime;
            trial.flex.t.push_back(flexTime);
            trial.flex.v.push_back(mv);
        }
        trials.push_back(std::move(trial));
    }
    if (trials.empty())
        return Error{QCoreApplication::translate("dextra", "no trial: the log has no goal of servo %1 to step %2 "
                                                           "followed by one to step %3")
                         .arg(o.id)
                         .arg(flexion)
                         .arg(extension)};
    bool rateOk = false;
    const double rate = recording.header.value(QStringLiteral("rate_hz")).toDouble(&rateOk);
    if (!rateOk || !(rate > 0))
        return Error{QCoreApplication::translate("dextra", "rate_hz: the header gives no sample rate ('%1')")
                         .arg(recording.header.value(QStringLiteral("rate_hz")))};
    Result<SpeedTestResult> result = analyseSpeedTest(trials, o, 1.0 / rate);
    if (result)
        result.value().lostSamples = lost;
    return result;
}

QString eventKey(const QString &text)
{
    const std::optional<GoalEvent> goal = parseGoalEvent(text);
    return goal ? goalEventText(goal->id, goal->step) : text;
}

Result<AlignedOverlay> alignAtEvent(const std::vector<const Recording *> &recordings, const QString &column,
                                    const QString &event, double before, double after, double grid)
{
    if (!(before >= 0 && after > 0 && std::isfinite(before) && std::isfinite(after)) || before + after > 3600)
        return Error{QCoreApplication::translate("dextra", "window: need 0 ≤ before, 0 < after and before + after ≤ 3600 s, got %1 and %2")
                         .arg(before)
                         .arg(after)};
    if (!(grid > 0) || (before + after) / grid > 100000)
        return Error{QCoreApplication::translate("dextra", "grid: must be > 0 s with at most 100000 points, got %1").arg(grid)};
    AlignedOverlay out;
    for (double t = -before; t <= after + grid * 1e-9; t += grid)
        out.time.push_back(std::abs(t) < grid * 1e-9 ? 0.0 : t);
    const QString key = eventKey(event);
    std::vector<std::vector<double>> columnsAt(out.time.size());
    for (const Recording *r : recordings) {
        const int c = r->columnIndex(column);
        if (c < 0)
            return Error{QCoreApplication::translate("dextra", "%1: no column '%2'").arg(r->path, column)};
        const ColumnValues &time = r->time();
        const ColumnValues &values = r->columns[std::size_t(c)].values;
        for (const DataEvent &e : r->events) {
            if (eventKey(e.text) != key)
                continue;
            const std::optional<GoalEvent> goal = parseGoalEvent(e.text);
            const double at = goal && goal->wireEnd ? *goal->wireEnd : e.time;
            // Only the rows around the window, one more on each side for the interpolation.
            const auto first = std::lower_bound(time.begin(), time.end(), at - before);
            const auto last = std::upper_bound(first, time.end(), at + after);
            const std::size_t from = std::size_t(first - time.begin()) - (first != time.begin() ? 1 : 0);
            const std::size_t to = std::min(std::size_t(last - time.begin()) + 1, r->rows);
            Series slice;
            slice.t.assign(time.begin() + qsizetype(from), time.begin() + qsizetype(to));
            slice.v.assign(values.begin() + qsizetype(from), values.begin() + qsizetype(to));
            AlignedOverlay::Trace trace;
            trace.label = QStringLiteral("%1 @ %2 s").arg(QFileInfo(r->path).fileName()).arg(at, 0, 'f', 3);
            for (double g : out.time) {
                const double t = at + g;
                const bool inside = !slice.t.empty() && t >= time.front() && t <= time.back();
                trace.values.push_back(inside ? interpolateAt(slice, t) : std::numeric_limits<double>::quiet_NaN());
            }
            out.traces.push_back(std::move(trace));
        }
    }
    if (out.traces.empty())
        return Error{QCoreApplication::translate("dextra", "no event '%1' in the recordings").arg(key)};
    for (std::size_t k = 0; k < out.time.size(); ++k) {
        std::vector<double> at;
        for (const AlignedOverlay::Trace &trace : out.traces)
            if (std::isfinite(trace.values[k]))
                at.push_back(trace.values[k]);
        const MeanStd m = at.empty() ? MeanStd{std::nan(""), std::nan("")} : meanStd(at);
        out.mean.push_back(m.mean);
        out.lower.push_back(m.mean - m.std);
        out.upper.push_back(m.mean + m.std);
    }
    return out;
}

std::vector<MeasuredTravel> measureTravel(const Recording &recording)
{
    std::vector<MeasuredTravel> out;
    const ColumnValues &time = recording.time();
    for (const LoggedServo &servo : recording.servos) {
        const ColumnValues &position = recording.columns[std::size_t(servo.position)].values;
        // leverAngles() without a copy of the column: this runs on every log opened.
        const ColumnValues *thetaColumn = servo.theta >= 0 ? &recording.columns[std::size_t(servo.theta)].values : nullptr;
        const auto thetaAt = [&](std::size_t i) {
            return thetaColumn ? (*thetaColumn)[i] : servo.calibration.stepToTheta(position[i]);
        };
        MeasuredTravel m;
        m.id = servo.id;
        std::optional<std::size_t> lo, hi;
        double thetaLo = 0, thetaHi = 0;
        for (std::size_t i = 0; i < recording.rows; ++i) {
            if (!intact(recording, servo, i))
                continue;
            ++m.samples;
            const double theta = thetaAt(i);
            if (!lo || theta < thetaLo) {
                lo = i;
                thetaLo = theta;
            }
            if (!hi || theta > thetaHi) {
                hi = i;
                thetaHi = theta;
            }
        }
        if (!lo)
            continue;
        m.extension = thetaLo;
        m.flexion = thetaHi;
        m.extensionStep = int(position[*lo]);
        m.flexionStep = int(position[*hi]);
        if (servo.load >= 0) {
            const ColumnValues &load = recording.columns[std::size_t(servo.load)].values;
            double stalled = 0;
            for (std::size_t i = 1; i < recording.rows; ++i) {
                if (!intact(recording, servo, i) || !intact(recording, servo, i - 1))
                    continue;
                if (std::abs(position[i] - m.flexionStep) <= kStallSteps && std::abs(load[i]) >= kStallLoad)
                    stalled += time[i] - time[i - 1];
            }
            m.stalledSeconds = stalled;
        }
        out.push_back(m);
    }
    return out;
}

AsBuiltReport compareTravel(const std::vector<MeasuredTravel> &travel, const Stroke &designed)
{
    AsBuiltReport report;
    report.designed = designed;
    const double start = designed.thetaA0;
    const double end = start + designed.deltaThetaA;
    for (const MeasuredTravel &t : travel) {
        AsBuiltMotor m;
        m.id = t.id;
        m.samples = t.samples;
        m.extension = t.extension;
        m.flexion = t.flexion;
        m.extensionStep = t.extensionStep;
        m.flexionStep = t.flexionStep;
        m.designedStart = start;
        m.designedEnd = end;
        m.startOffset = m.extension - start;
        m.strokeShortfall = designed.deltaThetaA - (m.flexion - m.extension);
        m.overFlexUsed = m.flexion - end;
        m.stalledSeconds = t.stalledSeconds;
        CalibrationRecord record;
        record.id = t.id;
        record.extensionStep = m.extensionStep;
        record.flexionStep = m.flexionStep;
        record.referenceTheta = start;
        Result<MotorCalibration> suggestion = calibrationFromRecord(record);
        if (suggestion)
            m.suggestedCalibration = suggestion.value();
        else
            m.suggestionError = suggestion.errorString();
        report.motors.push_back(m);
    }
    return report;
}

std::vector<double> isotonicFit(const std::vector<double> &values, const std::vector<double> &weights)
{
    // Blocks of pooled neighbours, each with its weighted sum, weight and size; a block whose
    // mean falls below its predecessor's merges into it until the means increase again.
    struct Block
    {
        double sum;
        double weight;
        std::size_t size;
        double mean() const { return sum / weight; }
    };
    std::vector<Block> blocks;
    blocks.reserve(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double w = weights.empty() ? 1.0 : weights[i];
        blocks.push_back({w * values[i], w, 1});
        while (blocks.size() > 1 && blocks[blocks.size() - 2].mean() > blocks.back().mean()) {
            const Block last = blocks.back();
            blocks.pop_back();
            blocks.back().sum += last.sum;
            blocks.back().weight += last.weight;
            blocks.back().size += last.size;
        }
    }
    std::vector<double> fit;
    fit.reserve(values.size());
    for (const Block &b : blocks)
        fit.insert(fit.end(), b.size, b.mean());
    return fit;
}

Result<FlexFit> fitFlexToPull(const Recording &recording, const MeasuredTravel &travel, const Geometry &geometry,
                              double designedPull)
{
    FlexFit out;
    out.channel = travel.id == 2 ? 1 : 0;
    const int column = out.channel == 0 ? recording.flex1 : recording.flex2;
    const QString columnName = out.channel == 0 ? QStringLiteral("flex1_mv") : QStringLiteral("flex2_mv");
    if (column < 0)
        return Error{QCoreApplication::translate("dextra", "%1: not in the log").arg(columnName)};
    const auto servo = std::find_if(recording.servos.begin(), recording.servos.end(),
                                    [&travel](const LoggedServo &s) { return s.id == travel.id; });
    if (servo == recording.servos.end())
        return Error{QCoreApplication::translate("dextra", "id: servo %1 is not in the log").arg(travel.id)};
    const Pose extended = evaluatePose(geometry, travel.extension);
    if (!extended.valid)
        return Error{QCoreApplication::translate("dextra", "the measured extension θ_A %1 rad puts the lever tip inside "
                                                           "the design's pulley")
                         .arg(travel.extension)};
    const std::vector<double> theta = leverAngles(recording, *servo);
    const ColumnValues &mv = recording.columns[std::size_t(column)].values;
    const ColumnValues *flexTime = recording.flexTime >= 0 ? &recording.columns[std::size_t(recording.flexTime)].values : nullptr;
    // (θ_A, reading) of each distinct flex sample whose row has an intact servo sample.
    std::vector<std::pair<double, double>> samples;
    double held = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < recording.rows; ++i) {
        if (flexTime) {
            const double t = (*flexTime)[i];
            if (!std::isfinite(t) || t == held)
                continue;
            held = t;
        }
        if (std::isfinite(mv[i]) && intact(recording, *servo, i) && std::isfinite(theta[i]))
            samples.emplace_back(theta[i], mv[i]);
    }
    // The pull of each distinct angle once (evaluatePose is the costly part), in order of θ_A.
    std::sort(samples.begin(), samples.end());
    std::vector<std::pair<double, double>> pulled; // (pulled length, reading)
    pulled.reserve(samples.size());
    double lastTheta = std::numeric_limits<double>::quiet_NaN(), lastPull = 0;
    bool lastValid = false;
    for (const auto &[t, reading] : samples) {
        if (t != lastTheta) {
            const Pose p = evaluatePose(geometry, t);
            lastTheta = t;
            lastValid = p.valid;
            lastPull = p.length - extended.length;
        }
        if (lastValid) // no tendon length with the tip inside the pulley: not a sample to fit
            pulled.emplace_back(lastPull, reading);
    }
    if (pulled.size() < kFlexFitMinSamples)
        return Error{QCoreApplication::translate("dextra", "%1: %2 samples with an intact lever angle, at least %3 needed")
                         .arg(columnName)
                         .arg(pulled.size())
                         .arg(kFlexFitMinSamples)};
    std::sort(pulled.begin(), pulled.end());
    const std::size_t sampleCount = pulled.size();
    const double n = double(pulled.size());
    double meanX = 0, meanY = 0;
    for (const auto &[x, y] : pulled) {
        meanX += x / n;
        meanY += y / n;
    }
    double covariance = 0;
    for (const auto &[x, y] : pulled)
        covariance += (x - meanX) * (y - meanY);
    if (!(pulled.back().first > pulled.front().first))
        return Error{QCoreApplication::translate("dextra", "id %1: the lever never moved while %2 was logged").arg(travel.id).arg(columnName)};
    out.increasing = covariance >= 0;
    const double sign = out.increasing ? 1.0 : -1.0;
    // Samples at the same pull are one point, their mean weighted by their number: the fit is
    // a function of the pull.
    std::vector<std::pair<double, double>> points; // (pull, mean reading)
    std::vector<double> ys, weights;
    for (std::size_t i = 0; i < pulled.size();) {
        std::size_t j = i;
        double sum = 0;
        for (; j < pulled.size() && pulled[j].first == pulled[i].first; ++j)
            sum += pulled[j].second;
        points.emplace_back(pulled[i].first, sum / double(j - i));
        ys.push_back(sign * sum / double(j - i));
        weights.push_back(double(j - i));
        i = j;
    }
    pulled = std::move(points);
    std::vector<double> fit = isotonicFit(ys, weights);
    for (double &v : fit)
        v *= sign;
    out.samples = sampleCount;
    out.readingExtended = fit.front();
    out.readingFlexed = fit.back();
    out.designedPull = designedPull;
    if (out.readingFlexed == out.readingExtended)
        return Error{QCoreApplication::translate("dextra", "%1: the fitted reading stays at %2 mV over the whole pull")
                         .arg(columnName)
                         .arg(out.readingExtended)};
    const auto flexionOf = [&out](double reading) {
        return (reading - out.readingExtended) / (out.readingFlexed - out.readingExtended);
    };
    // The fit is a step function of the pull: at x, the value of the last sample with pull ≤ x.
    const auto fitAt = [&](double x) {
        const auto it = std::upper_bound(pulled.begin(), pulled.end(), x,
                                         [](double v, const std::pair<double, double> &p) { return v < p.first; });
        return fit[std::size_t(std::max<std::ptrdiff_t>(it - pulled.begin() - 1, 0))];
    };
    const auto firstReaching = [&](double flexion) {
        for (std::size_t i = 0; i < fit.size(); ++i)
            if (flexionOf(fit[i]) >= flexion)
                return pulled[i].first;
        return pulled.back().first;
    };
    out.onsetPull = firstReaching(0.05);
    out.fullPull = firstReaching(0.95);
    out.slack = out.onsetPull - 0.05 * designedPull;
    out.stretch = (out.fullPull - out.onsetPull) - 0.9 * designedPull;
    if (designedPull <= pulled.back().first)
        out.flexionAtDesignedPull = flexionOf(fitAt(designedPull));
    const double x0 = pulled.front().first, x1 = pulled.back().first;
    for (int k = 0; k < kFlexFitPoints; ++k) {
        const double x = k == kFlexFitPoints - 1 ? x1 : x0 + (x1 - x0) * k / (kFlexFitPoints - 1);
        const double reading = fitAt(x);
        out.points.push_back({x, reading, flexionOf(reading)});
    }
    return out;
}

Result<AsBuiltReport> compareWithDesign(const Recording &recording, const DesignDocument &design)
{
    Result<SweepResult> swept = sweep(design.design);
    if (!swept)
        return swept.error();
    if (!swept->feasible())
        return Error{QCoreApplication::translate("dextra", "the design has no feasible stroke: %1").arg(swept->reason)};
    const std::vector<MeasuredTravel> travel = measureTravel(recording);
    if (travel.empty())
        return Error{QCoreApplication::translate("dextra", "no servo of the recording has an intact sample")};
    AsBuiltReport report = compareTravel(travel, swept->best);
    for (std::size_t i = 0; i < travel.size(); ++i) {
        const int column = travel[i].id == 2 ? recording.flex2 : recording.flex1;
        if (column < 0)
            continue;
        Result<FlexFit> fit = fitFlexToPull(recording, travel[i], design.design.geometry, swept->best.pullLength);
        if (fit)
            report.motors[i].flexFit = fit.value();
        else
            report.motors[i].flexFitError = fit.errorString();
    }
    return report;
}

} // namespace dextra
