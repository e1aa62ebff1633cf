// SPDX-License-Identifier: GPL-3.0-or-later
// Servo health: alarms and their thresholds, acknowledge, the bounded trends, and the
// protection guard on the simulated hand's stall and heating (virtual clock).
#include "dextra/sim/simtransport.h"
#include "dextra/bus/datalogger.h"
#include "dextra/bus/servohealth.h"
#include "dextra/sim/simhand.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/bus/transport.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

namespace {

ServoSample full(int id, double temperature, double voltage, int status = 0, int load = 0, int speed = 0)
{
    ServoSample s;
    s.id = id;
    s.ok = true;
    s.full = true;
    s.temperature = int(temperature);
    s.voltage = voltage;
    s.status = status;
    s.load = load;
    s.speed = speed;
    s.position = 2048;
    return s;
}

LogRow rowAt(double t, std::vector<ServoSample> servos)
{
    LogRow r;
    r.time = t;
    r.servos = std::move(servos);
    return r;
}

bool has(const std::vector<Alarm> &alarms, int id, AlarmKind kind)
{
    for (const Alarm &a : alarms)
        if (a.id == id && a.kind == kind)
            return true;
    return false;
}

/// The simulated hand on a virtual clock, logged at `rate` with the Full block, every row
/// through `guard` and its actions carried out, like BusWorker and `dextra-cli log` do.
struct GuardedHand
{
    SimTransport sim;
    BusController bus{sim};
    std::vector<LogRow> rows;
    std::vector<GuardReport> reports;
    std::vector<double> reportTimes; ///< the row time each report was made at
    std::vector<Alarm> raised;

    GuardedHand() { EXPECT_TRUE(sim.open()); }
    sim::SimServo &servo(int motor) { return sim.simulator()->servo(motor); }

    /// Torque on and flexion for motor 1 (ID 1): its goal lies past the palm, so it stalls there.
    void flexMotor1()
    {
        ASSERT_TRUE(bus.setTorque(1, true));
        ASSERT_TRUE(bus.setGoal(1, firmwarePositions(0).flexion));
    }

    /// Logs for `seconds` (virtual time); stops early when `until` holds for the last row.
    void run(ServoGuard &guard, double seconds, const std::function<bool(const LogRow &)> &until = {}, double rate = 100)
    {
        LogOptions o;
        o.rate = rate;
        o.duration = seconds;
        o.ids = {1, 2};
        o.block = LogBlock::Full;
        DataLogger logger(bus, o);
        logger.setFlexSource(&sim.flexSource());
        logger.run([&](const LogRow &row) {
            rows.push_back(row);
            const HealthUpdate u = guard.update(row);
            raised.insert(raised.end(), u.raised.begin(), u.raised.end());
            auto done = guard.apply(bus, u.actions);
            EXPECT_TRUE(done) << done.errorString().toStdString();
            if (done)
                for (const GuardReport &r : *done) {
                    reports.push_back(r);
                    reportTimes.push_back(row.time);
                }
            return !(until && until(row));
        });
    }

    const GuardReport *firstReport(GuardAction::Kind kind, double *at = nullptr) const
    {
        for (std::size_t i = 0; i < reports.size(); ++i)
            if (reports[i].action.kind == kind) {
                if (at)
                    *at = reportTimes[i];
                return &reports[i];
            }
        return nullptr;
    }
};

const ServoSample &motor1(const LogRow &r)
{
    return r.servos.front();
}

} // namespace

TEST(ServoHealth, ATemperatureAlarmRisesAtItsThresholdAndClearsBelowItsHysteresis)
{
    ServoGuard guard; // alarm at 60 °C, clears below 58 °C
    EXPECT_TRUE(guard.update(rowAt(0, {full(1, 59, 12.3)})).raised.empty());
    const HealthUpdate hot = guard.update(rowAt(1, {full(1, 60, 12.3)}));
    ASSERT_EQ(hot.raised.size(), 1u);
    EXPECT_EQ(hot.raised[0].kind, AlarmKind::Temperature);
    EXPECT_EQ(hot.raised[0].value, 60);
    EXPECT_TRUE(hot.raised[0].text.contains(QStringLiteral("60 °C"))) << hot.raised[0].text.toStdString();
    EXPECT_TRUE(guard.update(rowAt(2, {full(1, 61, 12.3)})).raised.empty()) << "raised once, not per sample";
    guard.update(rowAt(3, {full(1, 59, 12.3)}));
    ASSERT_TRUE(guard.alarm(1, AlarmKind::Temperature));
    EXPECT_TRUE(guard.alarm(1, AlarmKind::Temperature)->active) << "59 °C is inside the 2 K hysteresis";
    guard.update(rowAt(4, {full(1, 57, 12.3)}));
    ASSERT_TRUE(guard.alarm(1, AlarmKind::Temperature)) << "a cleared alarm stays listed until acknowledged";
    EXPECT_FALSE(guard.alarm(1, AlarmKind::Temperature)->active);
    EXPECT_TRUE(guard.acknowledge(1, AlarmKind::Temperature));
    EXPECT_FALSE(guard.alarm(1, AlarmKind::Temperature));
    EXPECT_FALSE(guard.acknowledge(1, AlarmKind::Temperature)) << "nothing left to acknowledge";
}

TEST(ServoHealth, AnAcknowledgedActiveAlarmStaysUntilItClearsAndARepeatIsANewAlarm)
{
    ServoGuard guard;
    guard.update(rowAt(0, {full(2, 25, 9.8)}));
    ASSERT_TRUE(guard.alarm(2, AlarmKind::Voltage));
    EXPECT_TRUE(guard.alarm(2, AlarmKind::Voltage)->text.contains(QStringLiteral("9.8 V")));
    EXPECT_TRUE(guard.acknowledge(2, AlarmKind::Voltage));
    ASSERT_TRUE(guard.alarm(2, AlarmKind::Voltage));
    EXPECT_TRUE(guard.alarm(2, AlarmKind::Voltage)->acknowledged);
    EXPECT_TRUE(guard.update(rowAt(1, {full(2, 25, 9.9)})).raised.empty());
    guard.update(rowAt(2, {full(2, 25, 10.6)})); // back, but inside the 0.2 V hysteresis
    EXPECT_TRUE(guard.alarm(2, AlarmKind::Voltage));
    guard.update(rowAt(3, {full(2, 25, 12.0)}));
    EXPECT_FALSE(guard.alarm(2, AlarmKind::Voltage)) << "acknowledged and cleared: gone";
    const HealthUpdate again = guard.update(rowAt(4, {full(2, 25, 13.4)}));
    ASSERT_EQ(again.raised.size(), 1u) << "too high is out of range too";
    EXPECT_FALSE(again.raised[0].acknowledged);
}

TEST(ServoHealth, AnyStatusBitRaisesAnAlarmNamingTheBits)
{
    ServoGuard guard;
    EXPECT_TRUE(guard.update(rowAt(0, {full(1, 30, 12.3, 0)})).raised.empty());
    const HealthUpdate u = guard.update(rowAt(0.1, {full(1, 30, 12.3, sts::StatusOverload | sts::StatusOverheat)}));
    ASSERT_EQ(u.raised.size(), 1u);
    EXPECT_EQ(u.raised[0].kind, AlarmKind::StatusBits);
    EXPECT_TRUE(u.raised[0].text.contains(QStringLiteral("overload"))) << u.raised[0].text.toStdString();
    EXPECT_TRUE(u.raised[0].text.contains(QStringLiteral("overheat")));
    EXPECT_EQ(alarmEvent(u.raised[0]), QStringLiteral("alarm 1 status 0x24"));
    // The status byte of every reply carries the bits, so a motion-block sample counts too.
    ServoGuard motion;
    ServoSample s;
    s.id = 2;
    s.ok = true;
    s.status = sts::StatusVoltage;
    EXPECT_EQ(motion.update(rowAt(0, {s})).raised.size(), 1u);
    // Without the Full block nothing is known of temperature or voltage: no alarm for a 0 V.
    EXPECT_FALSE(motion.alarm(2, AlarmKind::Voltage));
}

TEST(ServoHealth, ASustainedStallRaisesItsAlarmAfterTheStallTimeAndALostSampleDoesNotEndIt)
{
    ServoGuard guard; // stall: 75 % load, under 20 steps/s, 1.0 s
    ProtectionOptions off;
    off.enabled = false;
    guard.setProtection(off);
    guard.update(rowAt(0.0, {full(1, 30, 12.3, 0, 900, 0)}));
    guard.update(rowAt(0.5, {full(1, 30, 12.3, 0, 900, 40)})); // nudged, still pushing
    LogRow lost = rowAt(0.7, {full(1, 30, 12.3)});
    lost.servos[0].ok = false;
    guard.update(lost);
    EXPECT_TRUE(guard.update(rowAt(0.99, {full(1, 30, 12.3, 0, 900, 0)})).raised.empty());
    const HealthUpdate u = guard.update(rowAt(1.0, {full(1, 30, 12.3, 0, 900, 0)}));
    ASSERT_EQ(u.raised.size(), 1u);
    EXPECT_EQ(u.raised[0].kind, AlarmKind::Stall);
    EXPECT_TRUE(u.actions.empty()) << "protection is off: alarms only";
    guard.update(rowAt(1.1, {full(1, 30, 12.3, 0, 500, 0)}));
    EXPECT_FALSE(guard.alarm(1, AlarmKind::Stall)->active) << "the load eased";
}

TEST(ServoHealth, AServoThatFallsSilentRaisesAnAlarmAndIsSwitchedOff)
{
    ServoGuard guard; // silent after 0.5 s without an intact reply
    guard.update(rowAt(0, {full(1, 30, 12.3), full(2, 30, 12.3)}));
    HealthUpdate u;
    for (double t = 0.1; t < 0.75; t += 0.1) {
        LogRow r = rowAt(t, {full(1, 30, 12.3), full(2, 30, 12.3)});
        r.servos[1].ok = false;
        const HealthUpdate step = guard.update(r);
        u.raised.insert(u.raised.end(), step.raised.begin(), step.raised.end());
        u.actions.insert(u.actions.end(), step.actions.begin(), step.actions.end());
    }
    EXPECT_TRUE(has(u.raised, 2, AlarmKind::Silent));
    EXPECT_FALSE(has(u.raised, 1, AlarmKind::Silent));
    ASSERT_EQ(u.actions.size(), 1u);
    EXPECT_EQ(u.actions[0].id, 2);
    EXPECT_EQ(u.actions[0].kind, GuardAction::Kind::TorqueOff) << "torque off even when the user chose a holding torque";
    EXPECT_TRUE(guard.tripped(2));
}

TEST(ServoHealth, BadThresholdsAreRefusedNamingTheFieldTheValueAndTheLimit)
{
    ProtectionOptions p;
    p.maxTemperature = 150;
    const Status s = p.validate();
    ASSERT_FALSE(s);
    EXPECT_EQ(s.errorString(), QStringLiteral("max-temperature: 150 °C is outside 20…100 °C"));
    p = {};
    p.stallTime = std::nan("");
    EXPECT_FALSE(p.validate());
    HealthThresholds h;
    h.minVoltage = 13;
    h.maxVoltage = 12;
    EXPECT_EQ(h.validate().errorString(), QStringLiteral("min-voltage: 13 V must be below max-voltage 12 V"));
    EXPECT_TRUE(HealthThresholds{}.validate());
    EXPECT_TRUE(ProtectionOptions{}.validate());
}

TEST(HealthTrend, MinutesOfSamplesKeepABoundedNumberOfBucketsWithTheirExtremes)
{
    HealthTrend trend(600, 600); // 10 min in 1 s buckets
    // 20 min at 500 Hz: a slow ramp with a one-sample spike every 10 s.
    for (int i = 0; i < 20 * 60 * 500; ++i) {
        const double t = i / 500.0;
        const bool spike = i % 5000 == 0;
        trend.add(t, spike ? 99.0 : 30 + t / 60);
    }
    const auto &points = trend.points();
    EXPECT_LE(points.size(), 600u);
    EXPECT_GE(points.size(), 599u);
    EXPECT_NEAR(points.back().time, 1199, 1e-9);
    EXPECT_GT(points.front().time, 1199 - 600);
    int spikes = 0;
    for (const HealthTrend::Point &p : points) {
        EXPECT_LE(p.count, 500);
        spikes += p.max == 99.0 ? 1 : 0;
        EXPECT_NEAR(p.min, 30 + p.time / 60, 1.0 / 500 / 60 + 1e-9); // its first sample, or the next after a spike
    }
    EXPECT_EQ(spikes, 60) << "one sample in 5000 survives as its bucket's maximum";
    const HealthTrend::Point &last = points.back();
    EXPECT_NEAR(last.mean, 30 + (last.time + 0.499) / 60, 0.01);
    trend.add(5, 40); // time ran back: a new recording starts a new trend
    EXPECT_EQ(trend.points().size(), 1u);
}

TEST(HealthTrends, KeepTemperatureVoltageLoadAndCurrentPerServoFromFullSamplesOnly)
{
    HealthTrends trends(60, 60);
    ServoSample s = full(1, 41, 12.1, 0, 680);
    s.current = 3.0;
    ServoSample motionOnly;
    motionOnly.id = 2;
    motionOnly.ok = true;
    motionOnly.load = -300;
    trends.add(rowAt(0.5, {s, motionOnly}));
    ASSERT_TRUE(trends.trend(1, HealthQuantity::Temperature));
    EXPECT_EQ(trends.trend(1, HealthQuantity::Temperature)->points().front().mean, 41);
    EXPECT_EQ(trends.trend(1, HealthQuantity::Load)->points().front().mean, 68);
    EXPECT_EQ(trends.trend(1, HealthQuantity::Current)->points().front().mean, 3.0);
    EXPECT_EQ(trends.trend(2, HealthQuantity::Load)->points().front().mean, -30);
    EXPECT_FALSE(trends.trend(2, HealthQuantity::Temperature));
    EXPECT_EQ(trends.ids(), (std::vector<int>{1, 2}));
}

// ---- on the simulated hand ----------------------------------------------------------------

TEST(SimulatedHandHeating, FollowsTheCurrentWithTheDocumentedFirstOrderTimeConstant)
{
    // A servo held against a constant external torque draws a constant current; its
    // temperature rises as T_amb + R_th · I²R (1 − e^(−t/τ)).
    const sim::ServoParams p;
    sim::SimServo servo(1, MotorCalibration::defaultFor(0), 2048, p);
    (void)servo.write(sts::RegTorqueEnable, QByteArray(1, 1), 0);
    const double torque = 0.4 * p.spec.stallTorque; // 40 % load: below every protection
    const double dt = 0.001;
    double t = 0;
    for (; t < p.thermalTimeConstant; t += dt)
        servo.step(t, dt, torque);
    const double current = p.idleCurrent + 0.4 * p.stallCurrent;
    const double rise = p.thermalResistance * current * current * p.windingResistance;
    EXPECT_NEAR(servo.temperature(), p.ambientTemperature + rise * (1 - std::exp(-1.0)), 0.3);
    EXPECT_NEAR(servo.regWord(sts::RegPresentCurrent) * sts::kCurrentAmpsPerCount, current, 0.007);
    // Torque off: the current falls to idle and it cools with the same time constant.
    (void)servo.write(sts::RegTorqueEnable, QByteArray(1, 0), t);
    const double hot = servo.temperature();
    const double idleSteady = p.ambientTemperature + p.thermalResistance * p.idleCurrent * p.idleCurrent * p.windingResistance;
    for (const double end = t + p.thermalTimeConstant; t < end; t += dt)
        servo.step(t, dt, torque);
    EXPECT_NEAR(servo.temperature(), idleSteady + (hot - idleSteady) * std::exp(-1.0), 0.3);
}

TEST(ServoGuardOnTheSimulator, ASustainedStallDropsToTheHoldingTorqueBeforeTheServosOwnProtection)
{
    GuardedHand hand;
    ProtectionOptions p; // stall 1.5 s → holding torque 30 %
    p.holdTime = 60;      // the palm hold would relieve it: here the finger stays blocked
    ServoGuard guard({}, p);
    hand.flexMotor1();
    hand.run(guard, 4.0);
    double actedAt = -1;
    const GuardReport *limit = hand.firstReport(GuardAction::Kind::LimitTorque, &actedAt);
    ASSERT_TRUE(limit);
    EXPECT_TRUE(limit->sent);
    EXPECT_EQ(limit->action.id, 1);
    EXPECT_EQ(limit->event, QStringLiteral("protect 1 torque-limit 300"));
    EXPECT_TRUE(limit->message.contains(QStringLiteral("stalled"))) << limit->message.toStdString();
    EXPECT_EQ(hand.servo(0).regWord(sts::RegTorqueLimit), 300);
    EXPECT_TRUE(has(hand.raised, 1, AlarmKind::Stall));
    EXPECT_TRUE(has(hand.raised, 1, AlarmKind::Protection));
    // When it stalled, when it acted, and that the servo's own overload (80 % for 2 s) never did.
    double stalledAt = -1;
    for (const LogRow &r : hand.rows) {
        const ServoSample &s = motor1(r);
        ASSERT_TRUE(s.ok);
        EXPECT_FALSE(s.status & sts::StatusOverload) << "at " << r.time;
        if (stalledAt < 0 && std::abs(s.load) >= 750 && std::abs(s.speed) < 20)
            stalledAt = r.time;
        if (r.time > actedAt + 0.015) {
            EXPECT_LE(std::abs(s.load), 300) << "held at the holding torque, at " << r.time;
        }
    }
    ASSERT_GE(stalledAt, 0);
    EXPECT_NEAR(actedAt - stalledAt, 1.5, 0.015);
    // Acknowledging re-arms it and gives the torque back.
    std::vector<GuardAction> restore;
    EXPECT_TRUE(guard.acknowledge(1, AlarmKind::Protection, &restore));
    ASSERT_EQ(restore.size(), 1u);
    auto done = guard.apply(hand.bus, restore);
    ASSERT_TRUE(done);
    EXPECT_EQ(done->front().event, QStringLiteral("restore 1 torque-limit 1000"));
    EXPECT_EQ(hand.servo(0).regWord(sts::RegTorqueLimit), 1000);
    EXPECT_FALSE(guard.tripped(1));
}

TEST(ServoGuardOnTheSimulator, AFingerHeldOnThePalmHeatsUntilProtectionSwitchesItsTorqueOff)
{
    GuardedHand hand;
    ProtectionOptions p; // the palm hold on, as by default; over 65 °C: torque off
    p.action = ProtectionAction::TorqueOff;
    ServoGuard guard({}, p);
    hand.flexMotor1();
    hand.run(guard, 120, [&](const LogRow &) { return guard.tripped(1); }, 50);
    ASSERT_TRUE(guard.tripped(1)) << "still " << motor1(hand.rows.back()).temperature << " °C after 120 s";
    const GuardReport *off = hand.firstReport(GuardAction::Kind::TorqueOff);
    ASSERT_TRUE(off);
    EXPECT_TRUE(off->sent);
    EXPECT_TRUE(off->message.contains(QStringLiteral("65 °C"))) << off->message.toStdString();
    EXPECT_FALSE(hand.servo(0).torqueOn());
    // The palm hold held it (no sustained stall), the alarm came first at 60 °C, and the
    // servo's own cut-off (70 °C) was never reached.
    EXPECT_TRUE(hand.firstReport(GuardAction::Kind::BackOff));
    EXPECT_FALSE(has(hand.raised, 1, AlarmKind::Stall));
    const auto temperatureAlarm = std::find_if(hand.raised.begin(), hand.raised.end(), [](const Alarm &a) {
        return a.id == 1 && a.kind == AlarmKind::Temperature;
    });
    ASSERT_NE(temperatureAlarm, hand.raised.end());
    EXPECT_LT(temperatureAlarm->raisedAt, hand.rows.back().time);
    for (const LogRow &r : hand.rows)
        EXPECT_FALSE(motor1(r).status & sts::StatusOverheat);
    // Torque off: it cools.
    const int tripped = motor1(hand.rows.back()).temperature;
    hand.run(guard, 30);
    EXPECT_LT(motor1(hand.rows.back()).temperature, tripped - 3);
    EXPECT_LT(hand.servo(0).temperature(), 70);
}

TEST(ServoGuardOnTheSimulator, AServoThatVanishesWhileInUseIsNamedAndTheOtherIsLeftAlone)
{
    GuardedHand hand;
    ServoGuard guard;
    ASSERT_TRUE(hand.bus.setTorque(1, true));
    ASSERT_TRUE(hand.bus.setTorque(2, true));
    hand.run(guard, 0.3);
    EXPECT_TRUE(guard.alarms().empty());
    // Servo 2 leaves the line's rate (as a servo whose cable or power goes): it stops answering.
    (void)hand.servo(1).write(sts::RegBaudRate, QByteArray(1, 4), hand.sim.now());
    hand.run(guard, 1.0);
    ASSERT_TRUE(guard.alarm(2, AlarmKind::Silent));
    EXPECT_TRUE(guard.alarm(2, AlarmKind::Silent)->text.contains(QStringLiteral("servo 2: no intact reply")));
    EXPECT_FALSE(guard.alarm(1, AlarmKind::Silent));
    double offAt = -1;
    const GuardReport *off = hand.firstReport(GuardAction::Kind::TorqueOff, &offAt);
    ASSERT_TRUE(off);
    EXPECT_EQ(off->action.id, 2);
    EXPECT_FALSE(off->sent) << "it does not answer";
    EXPECT_TRUE(off->message.contains(QStringLiteral("could not be sent"))) << off->message.toStdString();
    EXPECT_EQ(off->event, QStringLiteral("protect 2 torque-off unsent"));
    EXPECT_TRUE(hand.servo(0).torqueOn()) << "servo 1 still answers and keeps its torque";
    EXPECT_EQ(hand.reports.size(), 1u) << "acted once, not at every lost sample";
    // The samples of servo 2 are lost, never made up.
    for (const LogRow &r : hand.rows) {
        if (r.time > offAt) {
            EXPECT_FALSE(r.servos[1].ok);
        }
    }
}
