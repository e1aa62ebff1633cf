// SPDX-License-Identifier: GPL-3.0-or-later
// The load model: servo library, finger load, load-aware prediction.
#include "dextra/design/fingerload.h"
#include "dextra/design/loadprediction.h"
#include "dextra/design/servolibrary.h"
#include "dextra/design/stroke.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

using namespace dextra;

namespace {

// The published firmware's motor-1 extension (docs/model.md §5.3): where the paper's strokes start.
constexpr double kFirmwareExtension = 1.782;

Design withLoad(const FingerLoad &load)
{
    Design d;
    d.load = load;
    return d;
}

LoadPrediction predictAtFirmwareStart(const Design &d, const LoadOptions &o = {})
{
    const Stroke s = evaluateStroke(d, kFirmwareExtension);
    EXPECT_TRUE(s.feasible) << s.reason.toStdString();
    return predictLoad(d, s, o);
}

/// The same model integrated in time with 20 µs Euler steps: the audit of the phase-plane step.
double flexionTimeByTimeStepping(const Design &d, double thetaA0)
{
    const ServoSpec servo = *designServo(d);
    const double rest = evaluatePose(d.geometry, thetaA0).length;
    const double dt = 2e-5;
    double theta = thetaA0, omega = 0, t = 0, tLow = -1;
    while (t < 1.0) {
        const Pose p = evaluatePose(d.geometry, theta);
        const double pulled = p.length - rest;
        if (tLow < 0 && pulled >= 0.05 * d.targetPull)
            tLow = t;
        if (pulled >= 0.95 * d.targetPull)
            return t - tLow;
        omega = std::max(0.0, omega + dt * torqueLimitedAcceleration(servo, d.load, d.geometry.rA, omega, pulled, p));
        theta += omega * dt;
        t += dt;
    }
    return -1;
}

} // namespace

TEST(ServoLibrary, St3025MatchesThePaper)
{
    const auto s = servoSpec(QStringLiteral("ST3025"), 12.0);
    ASSERT_TRUE(s.ok()) << s.errorString().toStdString();
    EXPECT_NEAR(s->noLoadSpeed, (std::numbers::pi / 3) / 0.12, 1e-12);
    EXPECT_NEAR(s->stallTorque, 40 * 0.0980665, 1e-12);
    EXPECT_DOUBLE_EQ(s->latency, 0.018);
    EXPECT_EQ(s->stepsPerTurn, 4096);
    EXPECT_GT(s->inertia, 0);
}

TEST(ServoLibrary, EveryModelIsKnownAtItsRatedVoltageAndTheLineIsStraight)
{
    const std::map<QString, double> rated{{QStringLiteral("ST3025"), 12.0}, {QStringLiteral("STS3215-7.4V"), 7.4},
                                          {QStringLiteral("STS3215-12V"), 12.0}, {QStringLiteral("STS3032"), 6.0},
                                          {QStringLiteral("SCS0009"), 6.0}, {QStringLiteral("custom"), 12.0}};
    ASSERT_EQ(servoModels().size(), int(rated.size()));
    for (const QString &m : servoModels()) {
        ASSERT_TRUE(rated.count(m)) << m.toStdString();
        const auto s = servoSpec(m, rated.at(m));
        ASSERT_TRUE(s.ok()) << m.toStdString() << ": " << s.errorString().toStdString();
        EXPECT_GT(s->noLoadSpeed, 0);
        EXPECT_GT(s->stallTorque, 0);
        EXPECT_GT(s->inertia, 0);
        EXPECT_DOUBLE_EQ(s->torqueAt(0), s->stallTorque);
        EXPECT_NEAR(s->torqueAt(0.5 * s->noLoadSpeed), 0.5 * s->stallTorque, 1e-12);
        EXPECT_EQ(s->torqueAt(s->noLoadSpeed), 0);
        EXPECT_EQ(s->torqueAt(2 * s->noLoadSpeed), 0);
    }
}

TEST(ServoLibrary, VoltageScalesSpeedAndTorqueLinearly)
{
    const auto rated = servoSpec(QStringLiteral("ST3025"), 12.0);
    const auto low = servoSpec(QStringLiteral("ST3025"), 9.0);
    ASSERT_TRUE(rated.ok() && low.ok());
    EXPECT_NEAR(low->noLoadSpeed / rated->noLoadSpeed, 0.75, 1e-12);
    EXPECT_NEAR(low->stallTorque / rated->stallTorque, 0.75, 1e-12);
    EXPECT_DOUBLE_EQ(low->voltage, 9.0);
}

TEST(ServoLibrary, BadModelOrVoltageIsAOneLineErrorNamingIt)
{
    const auto unknown = servoSpec(QStringLiteral("MG996"), 12);
    ASSERT_FALSE(unknown.ok());
    EXPECT_TRUE(unknown.errorString().contains(QStringLiteral("MG996")));
    EXPECT_TRUE(unknown.errorString().contains(QStringLiteral("ST3025")));
    for (double v : {5.0, 13.0, std::nan(""), -12.0}) {
        const auto bad = servoSpec(QStringLiteral("ST3025"), v);
        ASSERT_FALSE(bad.ok()) << v;
        EXPECT_TRUE(bad.errorString().contains(QStringLiteral("voltage")));
        EXPECT_TRUE(bad.errorString().contains(QStringLiteral("[9, 12.6]")));
        EXPECT_FALSE(bad.errorString().contains(QLatin1Char('\n')));
    }
}

TEST(FingerLoad, TensionIsPreloadPlusStiffnessAndTheCapstanMultipliesIt)
{
    FingerLoad load;
    load.fingers = {{QStringLiteral("a"), 2.0, 100.0, 0.01}, {QStringLiteral("b"), 1.0, 50.0, 0.02}};
    load.friction = 0.2;
    EXPECT_DOUBLE_EQ(load.fingerTension(0), 3.0);
    EXPECT_DOUBLE_EQ(load.fingerTension(0.01), 3.0 + 1.5);
    EXPECT_DOUBLE_EQ(load.totalMass(), 0.03);
    // Capstan: e^{μ·wrap}; half a turn of wrap at μ = 0.2 is e^{0.2π} ≈ 1.874.
    EXPECT_NEAR(load.motorTension(0.01, std::numbers::pi) / load.fingerTension(0.01), std::exp(0.2 * std::numbers::pi), 1e-12);
    EXPECT_DOUBLE_EQ(load.motorTension(0.01, 0), load.fingerTension(0.01));
}

TEST(FingerLoad, BuiltHandMotorsDriveTwoLongAndThreeShortFingers)
{
    EXPECT_EQ(FingerLoad::singleFinger().fingers.size(), 1u);
    const FingerLoad m1 = FingerLoad::builtHandMotor(0), m2 = FingerLoad::builtHandMotor(1);
    ASSERT_EQ(m1.fingers.size(), 2u);
    ASSERT_EQ(m2.fingers.size(), 3u);
    EXPECT_EQ(m1.fingers[0], FingerLoad::singleFinger().fingers[0]);
    EXPECT_LT(m2.fingers[0].stiffness, m1.fingers[0].stiffness);
    EXPECT_EQ(Design{}.load, FingerLoad::singleFinger()); // the documented default
}

TEST(FingerLoad, NegativeOrNonFiniteFieldsAreErrorsNamingTheField)
{
    const struct { const char *field; void (*spoil)(FingerLoad &); } cases[] = {
        {"load.friction", [](FingerLoad &l) { l.friction = -0.1; }},
        {"load.friction", [](FingerLoad &l) { l.friction = std::nan(""); }},
        {"preload_n", [](FingerLoad &l) { l.fingers[0].preload = -1; }},
        {"stiffness_n_per_m", [](FingerLoad &l) { l.fingers[0].stiffness = -200; }},
        {"mass_kg", [](FingerLoad &l) { l.fingers[0].mass = -0.01; }},
        {"mass_kg", [](FingerLoad &l) { l.fingers[0].mass = INFINITY; }},
    };
    for (const auto &c : cases) {
        FingerLoad l = FingerLoad::singleFinger();
        c.spoil(l);
        const Status st = l.validate();
        ASSERT_FALSE(st.ok()) << c.field;
        EXPECT_TRUE(st.errorString().contains(QLatin1String(c.field))) << st.errorString().toStdString();
    }
    EXPECT_TRUE(FingerLoad::singleFinger().validate().ok());
}

TEST(LoadPrediction, DefaultsReproduceThePapersFlexionTimes)
{
    // Sec. IV / Fig. 9: one finger 54 ms limit to limit; index + middle +13 ms, ring + little +
    // thumb +4 ms. The issue asks for ±15 % and the increases in the right direction and order.
    const LoadPrediction one = predictAtFirmwareStart(withLoad(FingerLoad::singleFinger()));
    const LoadPrediction two = predictAtFirmwareStart(withLoad(FingerLoad::builtHandMotor(0)));
    const LoadPrediction three = predictAtFirmwareStart(withLoad(FingerLoad::builtHandMotor(1)));
    std::printf("flexion: one %.1f ms, index+middle %.1f ms (+%.1f), ring+little+thumb %.1f ms (+%.1f); stroke %.1f ms; margin %.2f\n",
                one.flexionTime * 1e3, two.flexionTime * 1e3, (two.flexionTime - one.flexionTime) * 1e3,
                three.flexionTime * 1e3, (three.flexionTime - one.flexionTime) * 1e3, one.strokeTime * 1e3,
                one.forceMarginMin);
    EXPECT_NEAR(one.flexionTime, 0.054, 0.15 * 0.054);
    EXPECT_GT(two.flexionTime, three.flexionTime);
    EXPECT_GT(three.flexionTime, one.flexionTime);
    for (const LoadPrediction *p : {&one, &two, &three}) {
        EXPECT_TRUE(p->closes) << p->reason.toStdString();
        EXPECT_TRUE(p->reason.isEmpty());
        EXPECT_GT(p->forceMarginMin, 1);
        EXPECT_GT(p->strokeTime, p->flexionTime + 0.018); // latency and the first/last 5 %
    }
}

TEST(LoadPrediction, PhasePlaneStepAgreesWithFineTimeStepping)
{
    for (const FingerLoad &load : {FingerLoad::singleFinger(), FingerLoad::builtHandMotor(0), FingerLoad::builtHandMotor(1)}) {
        const Design d = withLoad(load);
        const double reference = flexionTimeByTimeStepping(d, kFirmwareExtension);
        ASSERT_GT(reference, 0);
        EXPECT_NEAR(predictAtFirmwareStart(d).flexionTime, reference, 0.005 * reference);
    }
}

TEST(LoadPrediction, ALowerSupplyIsSlowerAndHoldsProportionallyLess)
{
    Design full, low;
    low.supplyVoltage = 9.0;
    const LoadPrediction a = predictAtFirmwareStart(full);
    const LoadPrediction b = predictAtFirmwareStart(low);
    ASSERT_TRUE(a.closes && b.closes);
    // Same stroke, same load: the margin is the stall torque's, which scales with the voltage.
    EXPECT_NEAR(b.forceMarginMin / a.forceMarginMin, 0.75, 1e-9);
    EXPECT_GT(b.flexionTime, a.flexionTime);
    EXPECT_GT(b.strokeTime, a.strokeTime);
}

TEST(LoadPrediction, MoreFingersAreSlowerAndLeaveLessMargin)
{
    const LoadPrediction one = predictAtFirmwareStart(withLoad(FingerLoad::singleFinger()));
    const LoadPrediction two = predictAtFirmwareStart(withLoad(FingerLoad::builtHandMotor(0)));
    EXPECT_GT(two.strokeTime, one.strokeTime);
    EXPECT_NEAR(two.forceMarginMin, one.forceMarginMin / 2, 1e-9); // twice the same finger
}

TEST(LoadPrediction, ALoadTheServoCannotMoveSaysWhereItStallsWithoutNaN)
{
    FingerLoad heavy = FingerLoad::singleFinger();
    heavy.fingers[0].preload = 30;   // 30 N at a ~0.1 m arm: ~3 N·m of the 3.92
    heavy.fingers[0].stiffness = 2000;
    const LoadPrediction p = predictAtFirmwareStart(withLoad(heavy), LoadOptions{50});
    EXPECT_FALSE(p.closes);
    EXPECT_TRUE(p.reason.contains(QStringLiteral("stalls"))) << p.reason.toStdString();
    EXPECT_LT(p.forceMarginMin, 1);
    EXPECT_TRUE(std::isfinite(p.strokeTime) && std::isfinite(p.flexionTime) && std::isfinite(p.forceMarginMin));
    ASSERT_EQ(p.samples.size(), 50u);
    for (const TensionSample &s : p.samples)
        EXPECT_TRUE(std::isfinite(s.required) && std::isfinite(s.available) && std::isfinite(s.speed));
    EXPECT_EQ(p.samples.back().speed, 0); // it never gets there

    FingerLoad immovable = FingerLoad::singleFinger();
    immovable.fingers[0].preload = 500;
    const LoadPrediction q = predictAtFirmwareStart(withLoad(immovable));
    EXPECT_FALSE(q.closes);
    EXPECT_EQ(q.flexionTime, 0);
    EXPECT_TRUE(std::isfinite(q.strokeTime));
    EXPECT_TRUE(q.reason.contains(QStringLiteral("Δθ_A = 0.000"))) << q.reason.toStdString();
}

TEST(LoadPrediction, NoLoadAndBadInputStayFinite)
{
    Design d;
    d.load.fingers.clear();
    const LoadPrediction free = predictAtFirmwareStart(d);
    EXPECT_TRUE(free.closes);
    EXPECT_EQ(free.forceMarginMin, kMaxForceMargin);

    d = Design{};
    d.servoModel = QStringLiteral("nonesuch");
    const LoadPrediction unknown = predictAtFirmwareStart(d);
    EXPECT_FALSE(unknown.closes);
    EXPECT_TRUE(unknown.reason.contains(QStringLiteral("nonesuch")));

    d = Design{};
    d.load.fingers[0].stiffness = -1;
    EXPECT_TRUE(predictAtFirmwareStart(d).reason.contains(QStringLiteral("stiffness_n_per_m")));

    d = Design{};
    const LoadPrediction infeasible = predictLoad(d, evaluateStroke(d, 0.2));
    EXPECT_FALSE(infeasible.closes);
    EXPECT_FALSE(infeasible.reason.isEmpty());
}

TEST(LoadPrediction, SamplesRunAlongTheStrokeWithRequiredBelowAvailable)
{
    const LoadPrediction p = predictAtFirmwareStart(Design{}, LoadOptions{20});
    ASSERT_EQ(p.samples.size(), 20u);
    EXPECT_EQ(p.samples.front().deltaThetaA, 0);
    EXPECT_EQ(p.samples.front().speed, 0);
    for (std::size_t i = 1; i < p.samples.size(); ++i) {
        EXPECT_GT(p.samples[i].deltaThetaA, p.samples[i - 1].deltaThetaA);
        EXPECT_GE(p.samples[i].required, p.samples[i - 1].required); // stiffness: grows with the pull
        EXPECT_GT(p.samples[i].speed, 0);
    }
    double minRatio = 1e9;
    for (const TensionSample &s : p.samples)
        minRatio = std::min(minRatio, s.available / s.required);
    EXPECT_NEAR(minRatio, p.forceMarginMin, 0.02 * p.forceMarginMin);
}
