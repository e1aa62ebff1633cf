// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/speedtest.h"

#include "dextra/bus/datalogger.h"
#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace dextra {

using namespace dextra::sts;

MeanStd meanStd(const std::vector<double> &values)
{
    MeanStd m;
    if (values.empty())
        return m;
    m.mean = std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
    if (values.size() > 1) {
        double ss = 0;
        for (double v : values)
            ss += (v - m.mean) * (v - m.mean);
        m.std = std::sqrt(ss / double(values.size() - 1));
    }
    return m;
}

std::optional<double> motionStart(const Series &s, double commandTime, double rampSteps)
{
    // Reference: the last sample at or before the command.
    std::size_t first = 0;
    while (first < s.t.size() && s.t[first] <= commandTime)
        ++first;
    if (s.t.empty())
        return std::nullopt;
    const double p0 = s.v[first > 0 ? first - 1 : 0];
    std::vector<double> xs, ys;
    std::optional<double> firstMove;
    for (std::size_t i = first; i < s.t.size(); ++i) {
        const double d = std::abs(s.v[i] - p0);
        if (d >= 1 && !firstMove)
            firstMove = s.t[i];
        if (d > rampSteps)
            break;
        if (d >= 1.5) {
            xs.push_back(s.t[i]);
            ys.push_back(std::sqrt(d));
        }
    }
    if (!firstMove)
        return std::nullopt;
    if (xs.size() < 3)
        return firstMove;
    const MeanStd mx = meanStd(xs);
    const MeanStd my = meanStd(ys);
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        sxy += (xs[i] - mx.mean) * (ys[i] - my.mean);
        sxx += (xs[i] - mx.mean) * (xs[i] - mx.mean);
    }
    if (sxx <= 0 || sxy <= 0)
        return firstMove;
    const double slope = sxy / sxx;
    const double t0 = mx.mean - my.mean / slope;
    // The extrapolation cannot be before the command or after the first visible motion.
    return std::clamp(t0, commandTime, *firstMove);
}

std::optional<double> crossing(const Series &s, double level, bool upward, double from)
{
    for (std::size_t i = 1; i < s.t.size(); ++i) {
        if (s.t[i] < from)
            continue;
        const double a = s.v[i - 1];
        const double b = s.v[i];
        const bool crossed = upward ? (a < level && b >= level) : (a > level && b <= level);
        if (crossed)
            return s.t[i - 1] + (s.t[i] - s.t[i - 1]) * (level - a) / (b - a);
    }
    return std::nullopt;
}

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

QString ms(double seconds)
{
    return QString::number(seconds * 1e3, 'f', 1);
}

/// Robust SD per MAD unit for normally distributed data.
constexpr double kMadToSigma = 1.4826;

} // namespace

QString outlierRuleText(double resolution)
{
    return QCoreApplication::translate("dextra", "a trial whose motor travel was not timed, or with a timing more than "
                                                 "%1 × max(1.4826 · MAD, %2 ms) from the median of the timed trials, "
                                                 "is excluded from the summary")
        .arg(kOutlierScale)
        .arg(ms(std::max(resolution, 0.001)));
}

int flagOutliers(std::vector<TrialTimings> &trials, double resolution)
{
    const double quantum = std::max(resolution, 0.001);
    for (TrialTimings &t : trials) {
        QStringList untimed;
        if (!(t.motorFlexion > 0))
            untimed << QCoreApplication::translate("dextra", "motor flexion not timed");
        if (!(t.motorExtension > 0))
            untimed << QCoreApplication::translate("dextra", "motor extension not timed");
        t.excludedBecause = untimed.isEmpty()
            ? QString()
            : QCoreApplication::translate("dextra", "%1 (the servo did not settle at its goal within the window)")
                  .arg(untimed.join(QStringLiteral(", ")));
    }
    const struct { double TrialTimings::*field; const char *name; bool flex; } timings[] = {
        {&TrialTimings::latency, QT_TRANSLATE_NOOP("dextra", "latency"), false},
        {&TrialTimings::extensionLatency, QT_TRANSLATE_NOOP("dextra", "extension latency"), false},
        {&TrialTimings::motorFlexion, QT_TRANSLATE_NOOP("dextra", "motor flexion"), false},
        {&TrialTimings::motorExtension, QT_TRANSLATE_NOOP("dextra", "motor extension"), false},
        {&TrialTimings::flexion, QT_TRANSLATE_NOOP("dextra", "flexion"), true},
        {&TrialTimings::extension, QT_TRANSLATE_NOOP("dextra", "extension"), true},
        {&TrialTimings::backlash, QT_TRANSLATE_NOOP("dextra", "backlash"), true},
    };
    // Every timing is judged against the same set, the timed trials, before any is flagged
    // by another timing: one bad timing does not move the others' median.
    std::vector<QStringList> reasons(trials.size());
    for (const auto &timing : timings) {
        std::vector<std::size_t> members;
        std::vector<double> values;
        for (std::size_t i = 0; i < trials.size(); ++i)
            if (!trials[i].excluded() && (!timing.flex || trials[i].hasFlex)) {
                members.push_back(i);
                values.push_back(trials[i].*timing.field);
            }
        if (int(values.size()) < kOutlierMinTrials)
            continue;
        const double centre = median(values);
        std::vector<double> deviations;
        for (double v : values)
            deviations.push_back(std::abs(v - centre));
        const double limit = kOutlierScale * std::max(kMadToSigma * median(deviations), quantum);
        for (std::size_t k = 0; k < members.size(); ++k) {
            const double off = std::abs(values[k] - centre);
            if (off > limit)
                reasons[members[k]] << QCoreApplication::translate("dextra", "%1 %2 ms is %3 ms from the median %4 ms (limit %5 ms)")
                                           .arg(QCoreApplication::translate("dextra", timing.name), ms(values[k]), ms(off),
                                                ms(centre), ms(limit));
        }
    }
    int excluded = 0;
    for (std::size_t i = 0; i < trials.size(); ++i) {
        if (!reasons[i].isEmpty())
            trials[i].excludedBecause = reasons[i].join(QStringLiteral("; "));
        excluded += trials[i].excluded() ? 1 : 0;
    }
    return excluded;
}

void summarise(SpeedTestResult &r)
{
    std::vector<const TrialTimings *> included;
    for (const TrialTimings &t : r.trials)
        if (!t.excluded())
            included.push_back(&t);
    r.excludedTrials = int(r.trials.size() - included.size());
    const auto collect = [&](double TrialTimings::*member, bool flexOnly) {
        if (included.empty())
            return MeanStd{std::nan(""), std::nan("")};
        std::vector<double> v;
        for (const TrialTimings *t : included)
            if (!flexOnly || t->hasFlex)
                v.push_back(t->*member);
        return meanStd(v);
    };
    r.hasFlex = !included.empty() && std::all_of(included.begin(), included.end(), [](const TrialTimings *t) { return t->hasFlex; });
    r.latency = collect(&TrialTimings::latency, false);
    r.extensionLatency = collect(&TrialTimings::extensionLatency, false);
    r.motorFlexion = collect(&TrialTimings::motorFlexion, false);
    r.motorExtension = collect(&TrialTimings::motorExtension, false);
    r.flexion = collect(&TrialTimings::flexion, true);
    r.extension = collect(&TrialTimings::extension, true);
    r.backlash = collect(&TrialTimings::backlash, true);
}

namespace {

double meanOver(const Series &s, double from, double to, double fallback)
{
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < s.t.size(); ++i)
        if (s.t[i] >= from && s.t[i] <= to) {
            sum += s.v[i];
            ++n;
        }
    return n > 0 ? sum / n : fallback;
}

/// The flex signal's extended → flexed step must be this many times the noise at rest.
constexpr double kMinFlexStepOverNoise = 10;

/// Sample standard deviation of s over [from, to] (0 with fewer than two samples).
double stdOver(const Series &s, double from, double to)
{
    std::vector<double> v;
    for (std::size_t i = 0; i < s.t.size(); ++i)
        if (s.t[i] >= from && s.t[i] <= to)
            v.push_back(s.v[i]);
    return meanStd(v).std;
}

/// Sorts a series by time (stable). A serial flex sensor's samples can arrive slightly out of
/// order when its clock mapping improves; the analysis needs them in order.
void sortByTime(Series &s)
{
    if (std::is_sorted(s.t.begin(), s.t.end()))
        return;
    std::vector<std::size_t> order(s.t.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&s](std::size_t a, std::size_t b) { return s.t[a] < s.t[b]; });
    Series sorted;
    sorted.t.reserve(order.size());
    sorted.v.reserve(order.size());
    for (std::size_t i : order) {
        sorted.t.push_back(s.t[i]);
        sorted.v.push_back(s.v[i]);
    }
    s = std::move(sorted);
}

} // namespace

double interpolateAt(const Series &s, double t)
{
    if (s.t.empty())
        return 0;
    if (t <= s.t.front())
        return s.v.front();
    const auto it = std::lower_bound(s.t.begin(), s.t.end(), t);
    if (it == s.t.end())
        return s.v.back();
    const std::size_t i = std::size_t(it - s.t.begin());
    const double f = (t - s.t[i - 1]) / (s.t[i] - s.t[i - 1]);
    return s.v[i - 1] + f * (s.v[i] - s.v[i - 1]);
}

namespace {

} // namespace

std::vector<double> speedTestBandTime(const SpeedTestOptions &o)
{
    const double grid = 0.001;
    std::vector<double> time;
    for (int k = 0; k < int(o.window / grid); ++k)
        time.push_back(k * grid);
    return time;
}

Result<AnalysedTrial> analyseSpeedTrial(SpeedTrialSamples s, const SpeedTestOptions &o, int trialNumber)
{
    if (s.position.t.empty())
        return Error{QCoreApplication::translate("dextra", "trial %1: no intact position sample").arg(trialNumber)};
    AnalysedTrial out;
    TrialTimings &tt = out.timings;
    tt.flexionCommand = s.flexionCommand;
    tt.extensionCommand = s.extensionCommand;
    const auto startUp = motionStart(s.position, s.flexionCommand, o.rampSteps);
    const auto startDown = motionStart(s.position, s.extensionCommand, o.rampSteps);
    if (!startUp || !startDown)
        return Error{QCoreApplication::translate("dextra", "servo %1 did not move during trial %2 (torque, limits or wiring?)").arg(o.id).arg(trialNumber)};
    tt.latency = *startUp - s.flexionCommand;
    tt.extensionLatency = *startDown - s.extensionCommand;
    const auto arrival = [](const Series &series, double from, double to) -> std::optional<double> {
        const double final = interpolateAt(series, to);
        for (std::size_t i = 0; i < series.t.size(); ++i)
            if (series.t[i] >= from && series.t[i] <= to && std::abs(series.v[i] - final) <= 2)
                return series.t[i];
        return std::nullopt;
    };
    const auto arriveUp = arrival(s.position, *startUp, s.extensionCommand);
    const auto arriveDown = arrival(s.position, *startDown, s.position.t.back());
    tt.motorFlexion = arriveUp ? *arriveUp - *startUp : 0;
    tt.motorExtension = arriveDown ? *arriveDown - *startDown : 0;

    // Normalised flex signal (or normalised position without a sensor) for the band.
    sortByTime(s.flex);
    const bool hasFlex = !s.flex.t.empty();
    if (o.requireFlex
        && std::none_of(s.flex.t.begin(), s.flex.t.end(), [&](double ft) { return ft >= s.flexionCommand; }))
        return Error{QCoreApplication::translate("dextra", "no flex samples during trial %1 (did the flex sensor stop streaming?)")
                         .arg(trialNumber)};
    const Series &raw = hasFlex ? s.flex : s.position;
    const double lo = meanOver(raw, s.flexionCommand - 0.05, s.flexionCommand, raw.v.front());
    const double hi = meanOver(raw, s.extensionCommand - 0.05, s.extensionCommand, lo + 1);
    Series norm;
    norm.t = raw.t;
    for (double v : raw.v)
        norm.v.push_back(hi != lo ? (v - lo) / (hi - lo) : 0.0);
    // A sensor that does not follow this finger (wrong column or motor) only shows noise;
    // normalised, noise crosses any threshold. Timings need a step well above the noise.
    const bool flexFollows = hasFlex && std::abs(hi - lo) > kMinFlexStepOverNoise * stdOver(raw, s.flexionCommand - 0.05, s.flexionCommand);
    if (flexFollows) {
        const auto l1 = crossing(norm, o.low, true, s.flexionCommand);
        const auto h1 = l1 ? crossing(norm, o.high, true, *l1) : std::nullopt;
        const auto h2 = crossing(norm, o.high, false, s.extensionCommand);
        const auto l2 = h2 ? crossing(norm, o.low, false, *h2) : std::nullopt;
        if (l1 && h1 && h2 && l2) {
            tt.hasFlex = true;
            tt.flexion = *h1 - *l1;
            tt.extension = *l2 - *h2;
            tt.backlash = *h2 - *startDown;
        }
    }
    if (o.requireFlex && !tt.hasFlex)
        return Error{QCoreApplication::translate("dextra", "trial %1: the flex signal did not go %2 % → %3 % → %2 % "
                                                           "(is the sensor on motor %4's finger, and the right column?)")
                         .arg(trialNumber)
                         .arg(o.low * 100)
                         .arg(o.high * 100)
                         .arg(o.id)};
    for (double g : speedTestBandTime(o)) {
        out.flexionBand.push_back(interpolateAt(norm, s.flexionCommand + g));
        out.extensionBand.push_back(interpolateAt(norm, s.extensionCommand + g));
    }
    return out;
}

SpeedTestResult combineSpeedTrials(const std::vector<AnalysedTrial> &trials, const SpeedTestOptions &o, double resolution)
{
    SpeedTestResult result;
    result.bandTime = speedTestBandTime(o);
    for (const AnalysedTrial &a : trials)
        result.trials.push_back(a.timings);
    // The outlier rule at the timings' quantum; the summary and the band leave the excluded
    // trials out.
    result.timingResolution = resolution;
    flagOutliers(result.trials, resolution);
    summarise(result);
    for (std::size_t k = 0; k < result.bandTime.size(); ++k) {
        std::vector<double> f, e;
        for (std::size_t i = 0; i < trials.size(); ++i) {
            if (result.trials[i].excluded())
                continue;
            f.push_back(trials[i].flexionBand[k]);
            e.push_back(trials[i].extensionBand[k]);
        }
        // No trial left: no band (NaN is never drawn), rather than a made-up flat zero.
        const MeanStd none{std::nan(""), std::nan("")};
        result.flexionBand.push_back(f.empty() ? none : meanStd(f));
        result.extensionBand.push_back(e.empty() ? none : meanStd(e));
    }
    return result;
}

Result<SpeedTestResult> analyseSpeedTest(const std::vector<SpeedTrialSamples> &trials, const SpeedTestOptions &o,
                                         double resolution)
{
    if (trials.empty())
        return Error{QCoreApplication::translate("dextra", "no trial: no flexion command followed by an extension command")};
    std::vector<AnalysedTrial> analysed;
    for (std::size_t i = 0; i < trials.size(); ++i) {
        Result<AnalysedTrial> a = analyseSpeedTrial(trials[i], o, int(i) + 1);
        if (!a)
            return a.error();
        analysed.push_back(std::move(a.value()));
    }
    return combineSpeedTrials(analysed, o, resolution);
}

QString goalEventText(int id, int step, std::optional<double> wireEnd)
{
    QString text = QStringLiteral("goal %1 %2").arg(id).arg(step);
    if (wireEnd)
        text += QStringLiteral(" wire_end_s=") + QString::number(*wireEnd, 'f', 6);
    return text;
}

std::optional<GoalEvent> parseGoalEvent(const QString &text)
{
    const QStringList words = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (words.size() < 3 || words.size() > 4 || words[0] != QLatin1String("goal"))
        return std::nullopt;
    GoalEvent e;
    bool idOk = false, stepOk = false;
    e.id = words[1].toInt(&idOk);
    e.step = words[2].toInt(&stepOk);
    if (!idOk || !stepOk)
        return std::nullopt;
    if (words.size() == 4) {
        static const QString key = QStringLiteral("wire_end_s=");
        if (!words[3].startsWith(key))
            return std::nullopt;
        bool ok = false;
        const double t = words[3].sliced(key.size()).toDouble(&ok);
        if (!ok || !std::isfinite(t))
            return std::nullopt;
        e.wireEnd = t;
    }
    return e;
}

Result<SpeedTestResult> runSpeedTest(BusController &bus, const SpeedTestOptions &o, const std::atomic<bool> *cancel,
                                     const std::function<void(int)> &progress)
{
    if (o.trials < 1 || o.trials > 1000)
        return Error{QCoreApplication::translate("dextra", "trials: must be 1…1000, got %1").arg(o.trials)};
    if (!(o.pollRate > 0 && o.pollRate <= 5000))
        return Error{QCoreApplication::translate("dextra", "poll rate: must be in (0, 5000] Hz, got %1").arg(o.pollRate)};
    if (!(o.window > 0.05 && o.window <= 5) || !(o.settle >= 0.05 && o.settle <= 10))
        return Error{QCoreApplication::translate("dextra", "window must be in (0.05, 5] s and settle in [0.05, 10] s")};
    const int motorIndex = o.id == 2 ? 1 : 0;
    if (o.flexChannel < -1 || o.flexChannel > 1)
        return Error{QCoreApplication::translate("dextra", "flex channel: must be 0, 1 or −1, got %1").arg(o.flexChannel)};
    const int flexChannel = o.flexChannel >= 0 ? o.flexChannel : motorIndex;
    const FirmwarePositions fw = firmwarePositions(motorIndex);
    const int ext = o.extensionStep >= 0 ? o.extensionStep : fw.extension;
    const int flex = o.flexionStep >= 0 ? o.flexionStep : fw.flexion;
    if (ext == flex)
        return Error{QCoreApplication::translate("dextra", "extension and flexion positions are both %1").arg(ext)};
    if (Status s = bus.checkGoal(o.id, ext); !s)
        return s.error();
    if (Status s = bus.checkGoal(o.id, flex); !s)
        return s.error();

    Transport &t = bus.transport();
    const double period = 1.0 / o.pollRate;
    std::optional<DataLogger> logger;
    if (!o.logPath.isEmpty()) {
        LogOptions lo;
        lo.rate = o.pollRate;
        lo.ids = {o.id};
        lo.block = LogBlock::Position;
        logger.emplace(bus, lo);
        if (Status s = logger->openCsv(o.logPath); !s)
            return s.error();
    }
    if (Status s = bus.setTorque(o.id, true); !s)
        return s.error();
    const double requestWire = wireTimeMicros(9) * 1e-6;
    const double goalWire = wireTimeMicros(14) * 1e-6;
    const auto cancelled = [cancel] { return cancel && cancel->load(); };
    // Every time and value is analysed as a log of the test holds it (times since the start
    // in µs, flex in 0.1 mV): the analysis of that log then gives these very numbers.
    const double origin = t.now();
    const auto logTime = [origin](double busTime) { return asLogged(busTime - origin, 6); };
    std::uint64_t lostSamples = 0;
    QString pendingEvent;
    std::optional<FlexSample> newestFlex;
    const auto stop = [&](const Error &e) -> Error {
        if (logger)
            logger->finish(e.message);
        return e;
    };

    // Polls for `seconds`, appending position and flex samples.
    const auto poll = [&](SpeedTrialSamples &rec, double seconds) -> Status {
        const double end = t.now() + seconds;
        double next = t.now();
        while (t.now() < end) {
            if (cancelled())
                return Error{QCoreApplication::translate("dextra", "speed test cancelled")};
            t.waitUntil(next);
            next += period;
            const double sampled = logTime(t.now() + requestWire);
            auto r = bus.syncRead(RegPresentPosition, 2, {o.id});
            if (!r)
                return r.error();
            LogRow row;
            row.time = sampled;
            ServoSample sample;
            sample.id = o.id;
            sample.ok = r->at(0).ok;
            if (sample.ok) {
                sample.position = wordAt(r->at(0).data, 0);
                const auto c = bus.calibration(o.id);
                sample.theta = (c ? *c : MotorCalibration{}).stepToTheta(sample.position);
                rec.position.t.push_back(sampled);
                rec.position.v.push_back(sample.position);
            } else {
                ++lostSamples;
            }
            row.servos.push_back(sample);
            const std::vector<FlexSample> fresh = o.flexSource ? o.flexSource->takeFlexSamples() : std::vector<FlexSample>{};
            for (const FlexSample &f : fresh) {
                rec.flex.t.push_back(logTime(f.time));
                rec.flex.v.push_back(asLogged(f.mv[flexChannel], 1));
            }
            if (!fresh.empty())
                newestFlex = fresh.back();
            if (logger) {
                // Like DataLogger: the newest flex sample so far, repeated until the next one.
                if (newestFlex) {
                    row.hasFlex = true;
                    row.flexTime = logTime(newestFlex->time);
                    row.flexMv[0] = newestFlex->mv[0];
                    row.flexMv[1] = newestFlex->mv[1];
                }
                row.event = std::exchange(pendingEvent, QString());
                logger->record(row);
            }
        }
        return Ok{};
    };
    const auto command = [&](int step, double *wireEnd) -> Status {
        const double sent = t.now();
        if (Status s = bus.setGoal(o.id, step, o.speed, o.acceleration); !s)
            return s;
        const std::optional<double> commandTime =
            wireEnd ? std::optional<double>(logTime(sent + goalWire)) : std::nullopt;
        if (wireEnd)
            *wireEnd = *commandTime;
        pendingEvent = goalEventText(o.id, step, commandTime);
        return Ok{};
    };

    std::vector<AnalysedTrial> analysed;
    for (int trial = 0; trial < o.trials; ++trial) {
        SpeedTrialSamples rec;
        // Extension and rest; the last 50 ms are the "extended" flex level.
        if (Status s = command(ext, nullptr); !s)
            return stop(s.error());
        if (Status s = poll(rec, o.settle); !s)
            return stop(s.error());
        if (Status s = command(flex, &rec.flexionCommand); !s)
            return stop(s.error());
        if (Status s = poll(rec, o.window); !s)
            return stop(s.error());
        if (Status s = command(ext, &rec.extensionCommand); !s)
            return stop(s.error());
        if (Status s = poll(rec, o.window); !s)
            return stop(s.error());
        Result<AnalysedTrial> a = analyseSpeedTrial(std::move(rec), o, trial + 1);
        if (!a)
            return stop(a.error());
        // The result's command times are on the bus clock, like the simulator's ground truth.
        AnalysedTrial &done = a.value();
        done.timings.flexionCommand += origin;
        done.timings.extensionCommand += origin;
        analysed.push_back(std::move(done));
        if (progress)
            progress(trial + 1);
    }
    // Leave the hand extended.
    (void)bus.setGoal(o.id, ext, o.speed, o.acceleration);
    if (logger)
        logger->finish();

    // The timings' quantum is one poll period.
    SpeedTestResult result = combineSpeedTrials(analysed, o, period);
    result.lostSamples = lostSamples;
    return result;
}

} // namespace dextra
