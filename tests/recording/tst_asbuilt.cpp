// SPDX-License-Identifier: GPL-3.0-or-later
// As built vs as designed on a log whose motion is known: the lever starts 0.05 rad late,
// goes 0.2 rad past the designed stroke and rests on the palm under load for 0.3 s.
#include "dextra/design/geometry.h"
#include "dextra/design/sweep.h"
#include "dextra/recording/analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

using namespace dextra;

namespace {

struct KnownMotion
{
    QByteArray log;
    Stroke stroke;
    MotorCalibration calibration;
};

KnownMotion knownMotion(const DesignDocument &doc)
{
    KnownMotion k;
    Result<SweepResult> swept = sweep(doc.design);
    EXPECT_TRUE(swept.ok() && swept->feasible());
    k.stroke = swept->best;
    k.calibration = MotorCalibration::defaultFor(0);
    const MotorCalibration &c = k.calibration;
    QByteArray log = "# dextra-log 1\n# rate_hz: 500\n";
    log += "# calibration id=1 step_ref=" + QByteArray::number(c.stepRef) + " theta_ref="
           + QByteArray::number(c.thetaRef, 'f', 6) + " direction=" + QByteArray::number(c.direction)
           + " min_step=" + QByteArray::number(c.minStep) + " max_step=" + QByteArray::number(c.maxStep) + "\n";
    log += "# design: none\ntime_s,id1_ok,id1_position,id1_theta_rad,id1_speed,id1_load,flex_time_s,flex1_mv,flex2_mv,event\n";
    const double from = k.stroke.thetaA0 + 0.05, to = k.stroke.thetaA0 + k.stroke.deltaThetaA + 0.2;
    const int rows = 1000; // 2 s at 500 Hz: 0.5 s rest, 0.2 s flexion, 0.3 s on the palm under load, rest
    for (int i = 0; i < rows; ++i) {
        const double t = i * 0.002;
        const double q = t < 0.5 ? 0 : t < 0.7 ? (t - 0.5) / 0.2 : t < 1.0 ? 1 : 0;
        const int step = c.thetaToStep(from + q * (to - from));
        const int load = t >= 0.7 && t < 1.0 ? 900 : 100;
        log += QByteArray::number(t, 'f', 6) + ",1," + QByteArray::number(step) + ","
               + QByteArray::number(c.stepToTheta(step), 'f', 6) + ",0," + QByteArray::number(load) + ",,,,"
               + (i == 250 ? "goal 1 flex" : "") + "\n";
    }
    log += "# summary: rows=1000 lost=0\n";
    k.log = log;
    return k;
}

} // namespace

TEST(AsBuilt, ReportsOffsetShortfallOverFlexAndStallOfAKnownMotion)
{
    Result<DesignDocument> doc = loadDesignDocument(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"));
    ASSERT_TRUE(doc.ok());
    const KnownMotion k = knownMotion(doc.value());
    Result<Recording> rec = parseRecording(k.log, QStringLiteral("known.csv"));
    ASSERT_TRUE(rec.ok()) << rec.errorString().toStdString();
    Result<AsBuiltReport> r = compareWithDesign(rec.value(), doc.value());
    ASSERT_TRUE(r.ok()) << r.errorString().toStdString();
    ASSERT_EQ(r->motors.size(), 1u);
    const AsBuiltMotor &m = r->motors[0];
    const double step = 2 * std::numbers::pi / 4096; // one encoder step of θ_A
    EXPECT_NEAR(m.designedStart, k.stroke.thetaA0, 1e-12);
    EXPECT_NEAR(m.startOffset, 0.05, step);
    EXPECT_NEAR(m.strokeShortfall, -0.15, 2 * step);
    EXPECT_NEAR(m.overFlexUsed, 0.2, step);
    ASSERT_TRUE(m.stalledSeconds.has_value());
    EXPECT_NEAR(*m.stalledSeconds, 0.3, 0.01);
    ASSERT_TRUE(m.suggestedCalibration.has_value()) << m.suggestionError.toStdString();
    // The suggestion maps the measured extension onto the design's θ_A0.
    EXPECT_NEAR(m.suggestedCalibration->stepToTheta(m.extensionStep), k.stroke.thetaA0, 1e-12);
    EXPECT_EQ(m.suggestedCalibration->direction, k.calibration.direction);
    EXPECT_TRUE(m.suggestedCalibration->withinLimits(m.flexionStep));
}

TEST(AsBuilt, SummaryCountsRowsRateEventsAndRanges)
{
    Result<DesignDocument> doc = loadDesignDocument(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"));
    ASSERT_TRUE(doc.ok());
    const KnownMotion k = knownMotion(doc.value());
    Result<Recording> rec = parseRecording(k.log, QStringLiteral("known.csv"));
    ASSERT_TRUE(rec.ok());
    const RecordingSummary s = summarize(rec.value());
    EXPECT_EQ(s.rows, 1000u);
    EXPECT_NEAR(s.duration, 1.998, 1e-9);
    EXPECT_NEAR(s.achievedRate, 500, 1e-6);
    EXPECT_EQ(s.events, 1u);
    EXPECT_FALSE(s.cut);
    ASSERT_EQ(s.servos.size(), 1u);
    EXPECT_EQ(*s.servos[0].positionMin, k.calibration.thetaToStep(k.stroke.thetaA0 + 0.05));
}

TEST(AsBuilt, ALogWithNoIntactSampleIsRefused)
{
    const QByteArray log = "# dextra-log 1\ntime_s,id1_ok,id1_position,id1_theta_rad,event\n0,0,,,\n0.002,0,,,\n";
    Result<Recording> rec = parseRecording(log, QStringLiteral("lost.csv"));
    ASSERT_TRUE(rec.ok()) << rec.errorString().toStdString();
    EXPECT_TRUE(summarize(rec.value()).cut); // no summary trailer
    Result<DesignDocument> doc = loadDesignDocument(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"));
    ASSERT_TRUE(doc.ok());
    Result<AsBuiltReport> r = compareWithDesign(rec.value(), doc.value());
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(r.errorString().contains(QStringLiteral("no servo")));
}

namespace {

/// The isotonic regression's closed form, O(n³): fit[i] = max over j ≤ i of min over k ≥ i of
/// the mean of values[j..k].
std::vector<double> bruteForceIsotonic(const std::vector<double> &v)
{
    std::vector<double> fit(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
        double best = -HUGE_VAL;
        for (std::size_t j = 0; j <= i; ++j) {
            double least = HUGE_VAL, sum = 0;
            for (std::size_t k = j; k < v.size(); ++k) {
                sum += v[k];
                if (k >= i)
                    least = std::min(least, sum / double(k - j + 1));
            }
            best = std::max(best, least);
        }
        fit[i] = best;
    }
    return fit;
}

/// A finger on a flex sensor: the lever sweeps from the designed start to past the stroke
/// and back, twice; the reading is `extended` mV plus `span` mV × the finger's flexion,
/// flexion = (pull − slack) / (ΔL × stretch) clipped to 0…1, the pull the design's own.
QByteArray fingerLog(const DesignDocument &doc, double slack, double stretch, double extended, double span)
{
    Result<SweepResult> swept = sweep(doc.design);
    EXPECT_TRUE(swept.ok() && swept->feasible());
    const Stroke stroke = swept->best;
    const MotorCalibration c = MotorCalibration::defaultFor(0);
    const Geometry &g = doc.design.geometry;
    const double length0 = evaluatePose(g, c.stepToTheta(c.thetaToStep(stroke.thetaA0))).length;
    QByteArray log = "# dextra-log 1\n# rate_hz: 500\n# calibration id=1 step_ref=" + QByteArray::number(c.stepRef)
                     + " theta_ref=" + QByteArray::number(c.thetaRef, 'f', 6) + " direction="
                     + QByteArray::number(c.direction) + " min_step=" + QByteArray::number(c.minStep)
                     + " max_step=" + QByteArray::number(c.maxStep) + "\n";
    log += "# design: none\ntime_s,id1_ok,id1_position,id1_theta_rad,flex_time_s,flex1_mv,event\n";
    const double from = stroke.thetaA0, to = stroke.thetaA0 + stroke.deltaThetaA * 1.5;
    for (int i = 0; i < 2000; ++i) {
        const double t = i * 0.002;
        const double phase = std::fmod(t, 2.0) / 2.0; // 0 → 1 → 0 over 2 s
        const double q = phase < 0.5 ? 2 * phase : 2 - 2 * phase;
        const int step = c.thetaToStep(from + q * (to - from));
        const double theta = c.stepToTheta(step);
        const double pull = evaluatePose(g, theta).length - length0;
        const double flexion = std::clamp((pull - slack) / (stroke.pullLength * stretch), 0.0, 1.0);
        const double noise = 3 * std::sin(i * 12.9898); // ±3 mV, deterministic
        log += QByteArray::number(t, 'f', 6) + ",1," + QByteArray::number(step) + "," + QByteArray::number(theta, 'f', 6)
               + "," + QByteArray::number(t, 'f', 6) + "," + QByteArray::number(extended + span * flexion + noise, 'f', 1)
               + ",\n";
    }
    log += "# summary: rows=2000 lost=0\n";
    return log;
}

} // namespace

TEST(AsBuilt, IsotonicFitIsTheClosestMonotoneSequence)
{
    EXPECT_EQ(isotonicFit({1, 3, 2, 4}), (std::vector<double>{1, 2.5, 2.5, 4}));
    EXPECT_EQ(isotonicFit({3, 2, 1}), (std::vector<double>{2, 2, 2}));
    EXPECT_TRUE(isotonicFit({}).empty());
    EXPECT_EQ(isotonicFit({3, 1}, {1, 3}), (std::vector<double>{1.5, 1.5})); // weighted mean of a pooled block
    std::uint32_t seed = 7;
    const auto next = [&seed] { return (seed = seed * 1664525u + 1013904223u) >> 8; };
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<double> v(1 + next() % 25);
        for (double &x : v)
            x = double(next() % 100) / 10 + 0.01 * double(&x - v.data()); // a trend with noise
        const std::vector<double> fit = isotonicFit(v), expected = bruteForceIsotonic(v);
        ASSERT_EQ(fit.size(), v.size());
        for (std::size_t i = 0; i < v.size(); ++i)
            ASSERT_NEAR(fit[i], expected[i], 1e-9) << "trial " << trial << ", value " << i;
    }
}

TEST(AsBuilt, FlexFitFindsTheSlackOfATendon)
{
    Result<DesignDocument> doc = loadDesignDocument(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"));
    ASSERT_TRUE(doc.ok());
    const double slack = 0.004; // 4 mm before the finger moves
    Result<Recording> rec = parseRecording(fingerLog(doc.value(), slack, 1.0, 1200, 1400), QStringLiteral("slack.csv"));
    ASSERT_TRUE(rec.ok()) << rec.errorString().toStdString();
    Result<AsBuiltReport> r = compareWithDesign(rec.value(), doc.value());
    ASSERT_TRUE(r.ok()) << r.errorString().toStdString();
    ASSERT_EQ(r->motors.size(), 1u);
    ASSERT_TRUE(r->motors[0].flexFit.has_value()) << r->motors[0].flexFitError.toStdString();
    const FlexFit &f = *r->motors[0].flexFit;
    const double deltaL = r->designed.pullLength;
    EXPECT_EQ(f.channel, 0);
    EXPECT_TRUE(f.increasing);
    EXPECT_GT(f.samples, 1900u);
    EXPECT_NEAR(f.readingExtended, 1200, 5);
    EXPECT_NEAR(f.readingFlexed, 2600, 5);
    EXPECT_NEAR(f.slack, slack, 0.0008);
    EXPECT_NEAR(f.stretch, 0, 0.0015);
    ASSERT_TRUE(f.flexionAtDesignedPull.has_value());
    // At ΔL the slack finger has ΔL − 4 mm of its ΔL.
    EXPECT_NEAR(*f.flexionAtDesignedPull, (deltaL - slack) / deltaL, 0.03);
    ASSERT_EQ(f.points.size(), std::size_t(kFlexFitPoints));
    for (std::size_t i = 1; i < f.points.size(); ++i) {
        EXPECT_GT(f.points[i].pulledLength, f.points[i - 1].pulledLength);
        EXPECT_GE(f.points[i].flexion, f.points[i - 1].flexion); // monotone, noise or not
    }
    EXPECT_NEAR(f.points.front().pulledLength, 0, 1e-12);
    EXPECT_NEAR(f.points.front().flexion, 0, 1e-12);
    EXPECT_NEAR(f.points.back().flexion, 1, 1e-12);
}

TEST(AsBuilt, FlexFitFindsAStretchingTendonWithAFallingReading)
{
    Result<DesignDocument> doc = loadDesignDocument(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"));
    ASSERT_TRUE(doc.ok());
    // 20 % more pull than designed for the same flexion; a sensor whose reading falls.
    Result<Recording> rec = parseRecording(fingerLog(doc.value(), 0, 1.2, 3000, -1500), QStringLiteral("stretch.csv"));
    ASSERT_TRUE(rec.ok()) << rec.errorString().toStdString();
    Result<AsBuiltReport> r = compareWithDesign(rec.value(), doc.value());
    ASSERT_TRUE(r.ok()) << r.errorString().toStdString();
    ASSERT_TRUE(r->motors[0].flexFit.has_value()) << r->motors[0].flexFitError.toStdString();
    const FlexFit &f = *r->motors[0].flexFit;
    const double deltaL = r->designed.pullLength;
    EXPECT_FALSE(f.increasing);
    EXPECT_NEAR(f.readingExtended, 3000, 5);
    EXPECT_NEAR(f.readingFlexed, 1500, 5);
    EXPECT_NEAR(f.slack, 0.05 * (1.2 - 1) * deltaL, 0.0008); // the 5 % point moves out too
    EXPECT_NEAR(f.stretch, 0.9 * 0.2 * deltaL, 0.0015);
    ASSERT_TRUE(f.flexionAtDesignedPull.has_value());
    EXPECT_NEAR(*f.flexionAtDesignedPull, 1 / 1.2, 0.03);
}

TEST(AsBuilt, AFlexSensorThatNeverChangesGivesAReasonNotAFit)
{
    Result<DesignDocument> doc = loadDesignDocument(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"));
    ASSERT_TRUE(doc.ok());
    // The log's ±3 mV of noise set to a constant reading.
    Result<Recording> constant = parseRecording(fingerLog(doc.value(), 0, 1, 1500, 0), QStringLiteral("flat.csv"));
    ASSERT_TRUE(constant.ok());
    Recording exact = constant.value();
    for (double &v : exact.columns[std::size_t(exact.flex1)].values)
        v = 1500;
    Result<AsBuiltReport> r = compareWithDesign(exact, doc.value());
    ASSERT_TRUE(r.ok()) << r.errorString().toStdString();
    EXPECT_FALSE(r->motors[0].flexFit.has_value());
    EXPECT_TRUE(r->motors[0].flexFitError.contains(QStringLiteral("flex1_mv"))) << r->motors[0].flexFitError.toStdString();
    // A log without a flex sensor has neither a fit nor a reason.
    const KnownMotion k = knownMotion(doc.value());
    Result<Recording> noFlex = parseRecording(k.log, QStringLiteral("known.csv"));
    ASSERT_TRUE(noFlex.ok());
    Result<AsBuiltReport> none = compareWithDesign(noFlex.value(), doc.value());
    ASSERT_TRUE(none.ok());
    EXPECT_FALSE(none->motors[0].flexFit.has_value());
}

TEST(AsBuilt, CompareTravelHoldsTheSameMeasurementAgainstAnotherStartAngle)
{
    Result<DesignDocument> doc = loadDesignDocument(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"));
    ASSERT_TRUE(doc.ok());
    const KnownMotion k = knownMotion(doc.value());
    Result<Recording> rec = parseRecording(k.log, QStringLiteral("known.csv"));
    ASSERT_TRUE(rec.ok());
    const std::vector<MeasuredTravel> travel = measureTravel(rec.value());
    ASSERT_EQ(travel.size(), 1u);
    Stroke later = k.stroke;
    later.thetaA0 += 0.05; // the start the built lever really has
    const AsBuiltReport r = compareTravel(travel, later);
    ASSERT_EQ(r.motors.size(), 1u);
    const double step = 2 * std::numbers::pi / 4096;
    EXPECT_NEAR(r.motors[0].startOffset, 0, step);
    ASSERT_TRUE(r.motors[0].suggestedCalibration.has_value());
    EXPECT_NEAR(r.motors[0].suggestedCalibration->stepToTheta(travel[0].extensionStep), later.thetaA0, 1e-12);
}
