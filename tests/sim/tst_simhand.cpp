// SPDX-License-Identifier: GPL-3.0-or-later
// The simulated hand against the protocol (byte-exact replies, control-table semantics) and
// against the paper's figures (docs/model.md §8).
#include "dextra/bus/controltable.h"
#include "dextra/sim/simhand.h"
#include "dextra/design/loadprediction.h"
#include "dextra/design/stroke.h"
#include "dextra/bus/stsprotocol.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;
using namespace dextra::sts;
using namespace dextra::sim;

namespace {

/// Sends a request at the hand's current time and returns everything that arrives within
/// `window` seconds.
QByteArray transact(SimulatedHand &hand, const QByteArray &request, double window = 0.002)
{
    const double t = hand.now();
    hand.receive(request, t);
    return hand.takeOutput(t + window);
}

void goTo(SimulatedHand &hand, int id, int step)
{
    transact(hand, writePacket(std::uint8_t(id), RegGoalPosition, word(std::uint16_t(step))));
}

void torqueOn(SimulatedHand &hand, int id)
{
    // Safe start (docs/protocol.md §5.4): goal = present first, then torque.
    const QByteArray r = transact(hand, readPacket(std::uint8_t(id), RegPresentPosition, 2));
    goTo(hand, id, wordAt(r, 5));
    transact(hand, writePacket(std::uint8_t(id), RegTorqueEnable, QByteArray(1, 1)));
}

int present(SimulatedHand &hand, int id)
{
    return wordAt(transact(hand, readPacket(std::uint8_t(id), RegPresentPosition, 2)), 5);
}

} // namespace

TEST(SimHand, AnswersPingAndReadByteExact)
{
    SimulatedHand hand;
    EXPECT_EQ(spaced(transact(hand, hex("FF FF 01 02 01 FB"))), "FF FF 01 02 00 FC");
    EXPECT_EQ(spaced(transact(hand, pingPacket(2))), "FF FF 02 02 00 FB");
    EXPECT_TRUE(transact(hand, pingPacket(3)).isEmpty());
    // Model number 6410 = 0x190A and firmware 3.20.
    EXPECT_EQ(spaced(transact(hand, readPacket(1, 3, 2))), spaced(statusPacket(1, 0, hex("0A 19"))));
    EXPECT_EQ(spaced(transact(hand, readPacket(1, 0, 2))), spaced(statusPacket(1, 0, hex("03 14"))));
    // Resting at the firmware's extension positions.
    EXPECT_EQ(present(hand, 1), firmwarePositions(0).extension);
    EXPECT_EQ(present(hand, 2), firmwarePositions(1).extension);
    // Broadcast writes get no reply; bad checksums are ignored and counted.
    EXPECT_TRUE(transact(hand, writePacket(kBroadcastId, RegAcceleration, QByteArray(1, 0))).isEmpty());
    QByteArray bad = pingPacket(1);
    bad[5] = char(bad[5] + 1);
    EXPECT_TRUE(transact(hand, bad).isEmpty());
    EXPECT_EQ(hand.requestCounters().badChecksum, 1u);
}

TEST(SimHand, SyncReadRepliesBackToBackInRequestOrder)
{
    SimulatedHand hand;
    const QByteArray r = transact(hand, syncReadPacket(56, 2, {2, 1}));
    const int p2 = firmwarePositions(1).extension;
    const int p1 = firmwarePositions(0).extension;
    EXPECT_EQ(spaced(r), spaced(statusPacket(2, 0, word(std::uint16_t(p2))) + statusPacket(1, 0, word(std::uint16_t(p1)))));
    // A missing ID is skipped; the others still answer.
    EXPECT_EQ(transact(hand, syncReadPacket(56, 2, {1, 7, 2})).size(), 16);
}

TEST(SimHand, AServoAtAnotherBaudRateIsDeafUntilTheLineMatches)
{
    SimulatedHand hand;
    // Servo 2 to 115200 baud (register 6 = 4): the ack still leaves at the old rate.
    EXPECT_FALSE(transact(hand, writePacket(2, RegBaudRate, QByteArray(1, 4))).isEmpty());
    EXPECT_TRUE(transact(hand, pingPacket(2)).isEmpty());
    EXPECT_EQ(transact(hand, syncReadPacket(56, 2, {1, 2})).size(), 8); // only servo 1
    hand.setLineBaud(115200);
    EXPECT_EQ(spaced(transact(hand, pingPacket(2), 0.005)), "FF FF 02 02 00 FB");
    EXPECT_TRUE(transact(hand, pingPacket(1), 0.005).isEmpty());
    // Bytes take 10 bits at the new rate: a 6-byte ping plus a 6-byte reply ≈ 1.04 ms.
    const double t = hand.now();
    hand.receive(pingPacket(2), t);
    ASSERT_TRUE(hand.nextOutputTime().has_value());
    EXPECT_GT(*hand.nextOutputTime() - t, 12 * 10 / 115200.0);
    EXPECT_LT(*hand.nextOutputTime() - t, 12 * 10 / 115200.0 + 0.0005);
}

TEST(SimHand, ReplyTimingFollowsTheWire)
{
    SimulatedHand hand;
    const double t0 = hand.now();
    hand.receive(syncReadPacket(56, 2, {1, 2}), t0);
    const auto first = hand.nextOutputTime();
    ASSERT_TRUE(first);
    // 10 request bytes + turnaround + 8 reply bytes at 10 µs each.
    EXPECT_NEAR(*first - t0, 100e-6 + 70e-6 + 80e-6, 1e-9);
    const QByteArray all = hand.takeOutput(t0 + 1);
    EXPECT_EQ(all.size(), 16);
    // Return delay adds 2 µs per count.
    transact(hand, writePacket(1, RegReturnDelay, QByteArray(1, 50)));
    const double t1 = hand.now();
    hand.receive(pingPacket(1), t1);
    EXPECT_NEAR(*hand.nextOutputTime() - t1, 60e-6 + 70e-6 + 100e-6 + 60e-6, 1e-9);
}

TEST(SimHand, EepromLockSemantics)
{
    SimulatedHand hand;
    SimServo &s = hand.servo(0);
    EXPECT_EQ(s.reg(RegLock), 1); // ST3025: locked after power-up
    // Locked: the write takes effect at once but is lost at power cycle.
    transact(hand, writePacket(1, RegReturnDelay, QByteArray(1, 9)));
    EXPECT_EQ(s.reg(RegReturnDelay), 9);
    s.powerCycle();
    EXPECT_EQ(s.reg(RegReturnDelay), 0);
    // Unlocked: it persists, and the ack comes late (EEPROM write).
    transact(hand, writePacket(1, RegLock, QByteArray(1, 0)));
    const double t = hand.now();
    hand.receive(writePacket(1, RegReturnDelay, QByteArray(1, 9)), t);
    EXPECT_GT(*hand.nextOutputTime() - t, 0.003);
    hand.takeOutput(t + 0.01);
    transact(hand, writePacket(1, RegLock, QByteArray(1, 1)));
    s.powerCycle();
    EXPECT_EQ(s.reg(RegReturnDelay), 9);
    EXPECT_EQ(s.reg(RegLock), 1);
    // Read-only registers ignore writes.
    transact(hand, writePacket(1, RegModelLow, QByteArray(1, 1)));
    EXPECT_EQ(s.reg(RegModelLow), 0x0A);
}

TEST(SimHand, IdChangeAcksFromOldIdAndPersistsWhenUnlocked)
{
    SimulatedHand hand;
    transact(hand, writePacket(2, RegLock, QByteArray(1, 0)));
    const QByteArray ack = transact(hand, writePacket(2, RegId, QByteArray(1, 5)), 0.02);
    EXPECT_EQ(spaced(ack), "FF FF 02 02 00 FB"); // from the old ID
    EXPECT_EQ(spaced(transact(hand, writePacket(5, RegLock, QByteArray(1, 1)))), "FF FF 05 02 00 F8");
    EXPECT_TRUE(transact(hand, pingPacket(2)).isEmpty());
    hand.servo(1).powerCycle();
    EXPECT_EQ(hand.servo(1).id(), 5);
    // Two servos on one ID talk over each other: the reply is garbage, never a clean frame.
    transact(hand, writePacket(5, RegLock, QByteArray(1, 0)));
    transact(hand, writePacket(5, RegId, QByteArray(1, 1)), 0.02);
    const QByteArray clash = transact(hand, readPacket(1, RegPresentPosition, 2));
    PacketParser p;
    p.feed(clash);
    EXPECT_FALSE(p.next());
}

TEST(SimHand, TorqueEnableDrivesToGoalAndMidpointCalibration)
{
    SimulatedHand hand;
    const int start = present(hand, 1);
    // Torque on with goal 0 (power-up) would swing the arm: the safe start writes goal first.
    torqueOn(hand, 1);
    hand.advanceTo(hand.now() + 0.5);
    EXPECT_NEAR(present(hand, 1), start, 1);
    goTo(hand, 1, start + 100);
    hand.advanceTo(hand.now() + 0.5);
    EXPECT_NEAR(present(hand, 1), start + 100, 1);
    // A mode write clears torque.
    transact(hand, writePacket(1, RegMode, QByteArray(1, 0)));
    EXPECT_EQ(hand.servo(0).reg(RegTorqueEnable), 0);
    // 128: the present position becomes 2048, offset = old + (present − 2048), reg 40 reads 0.
    const int before = present(hand, 1);
    transact(hand, writePacket(1, RegTorqueEnable, QByteArray(1, char(128))));
    EXPECT_EQ(present(hand, 1), 2048);
    EXPECT_EQ(hand.servo(0).offset(), before - 2048);
    EXPECT_EQ(hand.servo(0).reg(RegTorqueEnable), 0);
    // The physical shaft did not move.
    EXPECT_NEAR(hand.servo(0).rawPosition(), before, 0.5);
}

TEST(SimHand, RegWriteWaitsForAction)
{
    SimulatedHand hand;
    torqueOn(hand, 1);
    torqueOn(hand, 2);
    const int p1 = present(hand, 1);
    transact(hand, regWritePacket(1, RegGoalPosition, word(std::uint16_t(p1 + 50))));
    EXPECT_EQ(hand.servo(0).reg(RegAsyncFlag), 1);
    hand.advanceTo(hand.now() + 0.2);
    EXPECT_NEAR(present(hand, 1), p1, 1);
    EXPECT_TRUE(transact(hand, actionPacket()).isEmpty());
    hand.advanceTo(hand.now() + 0.2);
    EXPECT_NEAR(present(hand, 1), p1 + 50, 1);
    EXPECT_EQ(hand.servo(0).reg(RegAsyncFlag), 0);
}

TEST(SimHand, SyncWriteMovesBothServos)
{
    SimulatedHand hand;
    torqueOn(hand, 1);
    torqueOn(hand, 2);
    transact(hand, syncWritePacket(41, 7, {{1, *posExRecord(2200, 0, 0)}, {2, *posExRecord(1900, 0, 0)}}));
    hand.advanceTo(hand.now() + 0.3);
    EXPECT_NEAR(present(hand, 1), 2200, 1);
    EXPECT_NEAR(present(hand, 2), 1900, 1);
}

TEST(SimHand, AngleLimitsClampTheGoal)
{
    SimulatedHand hand;
    transact(hand, writePacket(1, RegMinAngle, word(2100) + word(2300)));
    torqueOn(hand, 1);
    goTo(hand, 1, 3000);
    hand.advanceTo(hand.now() + 0.5);
    EXPECT_NEAR(present(hand, 1), 2300, 1);
}

TEST(SimHand, NoLoadTopSpeedAndLatencyMatchTheDatasheet)
{
    HandConfig config = HandConfig::builtHand();
    for (MotorSetup &m : config.motors) { // unload the motor: no finger tension
        m.finger.load.fingers.clear();
        m.finger.palmStiffness = 0;
        m.finger.palmDamping = 0;
    }
    SimulatedHand hand(config);
    torqueOn(hand, 1);
    const int start = present(hand, 1);
    const double t0 = hand.now();
    goTo(hand, 1, start + 1000); // 88°
    // Nothing moves during the latency.
    hand.advanceTo(t0 + 0.017);
    EXPECT_EQ(present(hand, 1), start);
    // Top speed: 60° in 0.12 s = 682.7 steps per 0.12 s. The motor approaches it through its
    // reflected inertia (time constant J·ω₀/τ_s ≈ 27 ms, loadprediction.h): > 97 % of it 100 ms
    // after the first motion.
    hand.advanceTo(t0 + 0.120);
    const int a = present(hand, 1);
    hand.advanceTo(t0 + 0.150);
    const int b = present(hand, 1);
    const double speed = (b - a) / 0.030 * kRadPerStep;
    EXPECT_NEAR(speed, (std::numbers::pi / 3) / 0.12, 0.15);
    ASSERT_FALSE(hand.strokes().empty());
    EXPECT_NEAR(hand.strokes().back().motionStart - hand.strokes().back().commandTime, 0.018, 1e-9);
    // The present speed register agrees (steps/s, sign bit 15).
    const QByteArray r = transact(hand, readPacket(1, RegPresentSpeed, 2));
    EXPECT_NEAR(decodeSignMagnitude(wordAt(r, 5), 15) * kRadPerStep, 8.73, 0.2);
}

namespace {

struct Figures
{
    double flexion = 0, extension = 0, backlash = 0, latency = 0;
};

/// Firmware flexion then extension on motor `m` (0/1); returns the true timings.
Figures runStroke(SimulatedHand &hand, int m)
{
    const int id = m + 1;
    const FirmwarePositions fw = firmwarePositions(m);
    torqueOn(hand, id);
    goTo(hand, id, fw.flexion);
    hand.advanceTo(hand.now() + 0.4);
    goTo(hand, id, fw.extension);
    hand.advanceTo(hand.now() + 0.5);
    const auto &s = hand.strokes();
    EXPECT_GE(s.size(), 2u);
    const StrokeTruth &f = s[s.size() - 2];
    const StrokeTruth &e = s.back();
    EXPECT_TRUE(f.flexion);
    EXPECT_FALSE(e.flexion);
    Figures out;
    out.latency = f.motionStart - f.commandTime;
    out.flexion = f.fingerArrive - f.fingerLeave;
    out.extension = e.fingerArrive - e.fingerLeave;
    out.backlash = e.fingerLeave - e.motionStart;
    return out;
}

} // namespace

TEST(SimHand, ReproducesThePapersSpeedFigures)
{
    // Sec. IV: latency 18 ms, flexion 54 ms, extension 97 ms (72 / 125 ms with the latency).
    for (int m = 0; m < 2; ++m) {
        SimulatedHand hand;
        const Figures f = runStroke(hand, m);
        std::printf("motor %d: latency %.1f ms, flexion %.1f ms, extension %.1f ms, backlash %.1f ms\n", m + 1,
                    f.latency * 1e3, f.flexion * 1e3, f.extension * 1e3, f.backlash * 1e3);
        EXPECT_NEAR(f.latency, 0.018, 0.0005);
        EXPECT_NEAR(f.flexion, 0.054, 0.004);
        EXPECT_NEAR(f.extension, 0.097, 0.004);
        EXPECT_NEAR(f.latency + f.backlash + f.extension, 0.125, 0.008);
        // The finger ends back at rest, the motor at its goal.
        EXPECT_LT(hand.flexion(m), 0.01);
    }
}

TEST(SimHand, MoreFingersOnAMotorSlowFlexion)
{
    SimulatedHand base;
    const double plain = runStroke(base, 0).flexion;
    HandConfig loaded = HandConfig::builtHand();
    loaded.motors[0].finger.load = FingerLoad::builtHandMotor(0); // index + middle
    SimulatedHand hand(loaded);
    const double heavy = runStroke(hand, 0).flexion;
    EXPECT_GT(heavy, plain + 0.002);
}

TEST(SimHand, MeasuredFlexionAgreesWithTheDesignsPredictionWithinFivePercent)
{
    // One finger-load model: the simulated motor moves with the core's
    // servoAcceleration() against the core's FingerLoad, and predictLoad() integrates the same
    // model along the design's stroke. Both start from the firmware's extension position.
    const FingerLoad loads[] = {FingerLoad::singleFinger(), FingerLoad::builtHandMotor(0), FingerLoad::builtHandMotor(1)};
    for (int m = 0; m < 2; ++m) {
        for (const FingerLoad &load : loads) {
            HandConfig config = HandConfig::builtHand();
            config.motors[std::size_t(m)].finger.load = load;
            SimulatedHand hand(config);
            const double measured = runStroke(hand, m).flexion;

            Design d;
            d.geometry = config.motors[std::size_t(m)].finger.geometry;
            d.targetPull = config.motors[std::size_t(m)].finger.palmPull;
            d.load = load;
            const double start = config.motors[std::size_t(m)].physical.stepToTheta(config.motors[std::size_t(m)].initialStep);
            const Stroke stroke = evaluateStroke(d, start);
            ASSERT_TRUE(stroke.feasible) << stroke.reason.toStdString();
            const LoadPrediction predicted = predictLoad(d, stroke);
            ASSERT_TRUE(predicted.closes) << predicted.reason.toStdString();
            std::printf("motor %d, %zu fingers: simulated %.1f ms, predicted %.1f ms\n", m + 1, load.fingers.size(),
                        measured * 1e3, predicted.flexionTime * 1e3);
            EXPECT_NEAR(measured, predicted.flexionTime, 0.05 * predicted.flexionTime);
        }
    }
}

TEST(SimHand, FeedbackIsPlausible)
{
    SimulatedHand hand;
    torqueOn(hand, 1);
    goTo(hand, 1, firmwarePositions(0).flexion);
    hand.advanceTo(hand.now() + 0.4);
    const auto block = transact(hand, readPacket(1, kFeedbackAddress, kFeedbackLength));
    ASSERT_EQ(block.size(), kFeedbackLength + 6);
    const auto f = decodeFeedback(block.mid(5, kFeedbackLength));
    ASSERT_TRUE(f);
    EXPECT_GT(std::abs(f->load), 100);  // pressing the finger on the palm
    EXPECT_LE(std::abs(f->load), 1000);
    EXPECT_GT(f->voltage, 11.0);
    EXPECT_LT(f->voltage, 12.4);
    EXPECT_GE(f->temperature, 27);
    EXPECT_GT(hand.flexion(0), 0.99);
}

TEST(SimHand, FlexSensorStreamIsMonotoneInFlexionWithNoise)
{
    SimulatedHand hand;
    hand.advanceTo(0.1);
    auto rest = hand.takeFlexSamples();
    ASSERT_NEAR(double(rest.size()), 100, 1);
    torqueOn(hand, 1);
    goTo(hand, 1, firmwarePositions(0).flexion);
    hand.advanceTo(hand.now() + 0.4);
    hand.takeFlexSamples();
    hand.advanceTo(hand.now() + 0.05);
    auto flexed = hand.takeFlexSamples();
    double restMean = 0, flexMean = 0;
    for (const auto &s : rest)
        restMean += s.mv[0] / double(rest.size());
    for (const auto &s : flexed)
        flexMean += s.mv[0] / double(flexed.size());
    EXPECT_NEAR(restMean, 1200, 3);
    EXPECT_NEAR(flexMean, 2600, 3);
    EXPECT_NE(rest[0].mv[0], rest[1].mv[0]); // noise
}

TEST(SimHand, FaultInjectionCorruptsAndDisconnects)
{
    SimulatedHand hand;
    hand.faults().corruptRate = 1.0;
    const QByteArray r = transact(hand, pingPacket(1));
    EXPECT_TRUE(r.isEmpty()); // the request itself was corrupted
    hand.faults().corruptRate = 0;
    hand.faults().echo = true;
    EXPECT_EQ(spaced(transact(hand, pingPacket(1))), spaced(pingPacket(1) + statusPacket(1, 0)));
    hand.faults().echo = false;
    hand.setConnected(false);
    EXPECT_TRUE(transact(hand, pingPacket(1)).isEmpty());
    hand.setConnected(true);
    hand.faults().extraDelay = 0.005;
    EXPECT_TRUE(transact(hand, pingPacket(1), 0.004).isEmpty());
    EXPECT_FALSE(hand.takeOutput(hand.now() + 0.01).isEmpty());
}

namespace {

HandConfig unloadedHand()
{
    HandConfig config = HandConfig::builtHand();
    for (MotorSetup &m : config.motors) { // no finger tension: the motor runs at its no-load speed
        m.finger.load.fingers.clear();
        m.finger.palmStiffness = 0;
        m.finger.palmDamping = 0;
    }
    return config;
}

} // namespace

TEST(SimHand, WheelModeTurnsAtTheGoalSpeedAndIgnoresGoalPositions)
{
    SimulatedHand hand(unloadedHand());
    transact(hand, writePacket(1, RegMode, QByteArray(1, char(ModeWheel))));
    transact(hand, writePacket(1, RegGoalSpeed, word(1000)));
    transact(hand, writePacket(1, RegTorqueEnable, QByteArray(1, 1)));
    const double start = hand.servo(0).rawPosition();
    hand.advanceTo(hand.now() + 0.5);
    // 1000 steps/s for 0.5 s, and no goal position stops it.
    EXPECT_NEAR(hand.servo(0).rawPosition() - start, 1000 * 0.5, 25);
    goTo(hand, 1, 2048);
    const double mid = hand.servo(0).rawPosition();
    hand.advanceTo(hand.now() + 0.5);
    EXPECT_NEAR(hand.servo(0).rawPosition() - mid, 500, 5);
    // The sign bit (15) turns it the other way; past a full turn the present position wraps.
    transact(hand, writePacket(1, RegGoalSpeed, word(std::uint16_t(0x8000 | 3000))));
    hand.advanceTo(hand.now() + 0.1); // the reversal through the motor's inertia (~35 steps lost)
    const double back = hand.servo(0).rawPosition();
    hand.advanceTo(hand.now() + 1.5);
    EXPECT_NEAR(hand.servo(0).rawPosition() - back, -4500, 30);
    const int raw = int(std::lround(hand.servo(0).rawPosition()));
    EXPECT_EQ(present(hand, 1), ((raw % 4096) + 4096) % 4096);
    // Torque off stops it; servo 2 stayed in position mode all along.
    transact(hand, writePacket(1, RegTorqueEnable, QByteArray(1, 0)));
    const double stopped = hand.servo(0).rawPosition();
    hand.advanceTo(hand.now() + 0.2);
    EXPECT_NEAR(hand.servo(0).rawPosition(), stopped, 0.5);
    EXPECT_EQ(hand.servo(1).reg(RegMode), ModePosition);
}

TEST(SimHand, StepModeMovesRelativeToTheShaft)
{
    SimulatedHand hand(unloadedHand());
    transact(hand, writePacket(1, RegMode, QByteArray(1, char(ModeStep))));
    transact(hand, writePacket(1, RegTorqueEnable, QByteArray(1, 1)));
    const double start = hand.servo(0).rawPosition();
    hand.advanceTo(hand.now() + 0.2);
    EXPECT_NEAR(hand.servo(0).rawPosition(), start, 0.5); // torque on holds
    goTo(hand, 1, 300);
    hand.advanceTo(hand.now() + 0.3);
    goTo(hand, 1, 300);
    hand.advanceTo(hand.now() + 0.3);
    EXPECT_NEAR(hand.servo(0).rawPosition(), start + 600, 1);
}
