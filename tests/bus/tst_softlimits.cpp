// SPDX-License-Identifier: GPL-3.0-or-later
// The soft limits hold at the shaft, not only in the goal register: writes that change what a
// goal means (offset, ID, mode, phase, resolution, midpoint calibration) are refused or carry
// the calibration along, checked against the simulator's physical shaft position.
#include "dextra/sim/simtransport.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/controltable.h"
#include "dextra/bus/stsprotocol.h"
#include "wrappedtransport.h"

#include <gtest/gtest.h>

#include <deque>
#include <random>
#include <string>

using namespace dextra;
using namespace dextra::sts;

namespace {

/// The built hand's soft limits (Table III design file); the hand rests at 2185 and 1932.
std::vector<MotorCalibration> builtHandLimits()
{
    MotorCalibration m1 = MotorCalibration::defaultFor(0);
    m1.minStep = 1800;
    m1.maxStep = 2900;
    MotorCalibration m2 = MotorCalibration::defaultFor(1);
    m2.minStep = 1200;
    m2.maxStep = 2300;
    return {m1, m2};
}

struct Hand
{
    SimTransport sim;
    RecordingTransport wire{sim};
    BusController bus;
    explicit Hand(const sim::HandConfig &config = sim::HandConfig::builtHand(), BusOptions options = {})
        : sim(config)
        , bus(wire, options)
    {
        EXPECT_TRUE(wire.open());
        bus.setCalibrations(builtHandLimits());
    }
    const sim::SimServo &servo(int motor) { return sim.simulator()->servo(motor); }
    void settle(double seconds = 0.4) { sim.waitUntil(sim.now() + seconds); }
};

} // namespace

TEST(SoftLimits, OffsetWriteThatWouldMoveTheLimitsOffTheEncoderIsRefused)
{
    Hand h;
    // The audit's repro: offset −1500, then goal 2900 (inside 1800…2900) drove the shaft to 1541.
    const Status s = h.bus.writeRegister(1, *findRegister(RegOffset), -1500);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.errorString().toStdString(),
              "servo 1: moving the offset by -1500 steps would move its soft limits to 3300…4400, outside the encoder "
              "range 0…4095; refused (re-centre the travel, then calibrate again)");
    EXPECT_EQ(h.servo(0).offset(), 0);
    ASSERT_TRUE(h.bus.setTorque(1, true));
    ASSERT_TRUE(h.bus.setGoal(1, 1800));
    h.settle();
    EXPECT_NEAR(h.servo(0).rawPosition(), 1800, 1);
}

TEST(SoftLimits, OffsetWriteShiftsTheCalibrationSoTheShaftKeepsItsLimits)
{
    Hand h;
    ASSERT_TRUE(h.bus.writeRegister(1, *findRegister(RegOffset), -300));
    EXPECT_EQ(h.servo(0).offset(), -300);
    const auto c = h.bus.calibration(1);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->minStep, 2100);
    EXPECT_EQ(c->maxStep, 3200);
    EXPECT_EQ(c->stepRef, kCentreStep + 300);
    const auto carried = h.bus.takeCarriedCalibrations();
    ASSERT_EQ(carried.size(), 1u);
    EXPECT_EQ(carried[0].previousId, 1);
    EXPECT_EQ(carried[0].calibration, *c);
    EXPECT_TRUE(h.bus.takeCarriedCalibrations().empty());
    // The old lower limit would land 300 steps past the shaft's: refused; the new one is the shaft's.
    ASSERT_TRUE(h.bus.setTorque(1, true));
    EXPECT_FALSE(h.bus.setGoal(1, 1800));
    ASSERT_TRUE(h.bus.setGoal(1, 2100));
    h.settle();
    EXPECT_NEAR(h.servo(0).rawPosition(), 1800, 1);
    // θ_A of the shaft is unchanged by the shift.
    EXPECT_NEAR(c->stepToTheta(h.servo(0).regWord(RegPresentPosition)), builtHandLimits()[0].stepToTheta(1800), 1e-9);
}

TEST(SoftLimits, RawWritesThatMoveTheMappingAreRefusedOnEveryPath)
{
    Hand h;
    const QByteArray offset = word(*encodeSignMagnitude(-1500, kOffsetSignBit));
    EXPECT_FALSE(h.bus.write(1, RegOffset, offset));
    EXPECT_FALSE(h.bus.regWrite(1, RegOffset, offset));
    EXPECT_FALSE(h.bus.write(kBroadcastId, RegOffset, offset));
    EXPECT_FALSE(h.bus.syncWrite(RegOffset, 2, {{2, offset}}));
    EXPECT_FALSE(h.bus.write(1, RegAngularResolution, QByteArray(3, 0))); // a wide block over 30…32
    EXPECT_FALSE(h.bus.write(1, RegId, QByteArray(1, 7)));
    EXPECT_FALSE(h.bus.write(1, RegTorqueEnable, QByteArray(1, char(kTorqueCalibrate))));
    EXPECT_FALSE(h.bus.write(1, RegPhase, QByteArray(1, char(0x80))));
    const Status mode = h.bus.write(2, RegMode, QByteArray(1, char(ModeWheel)));
    ASSERT_FALSE(mode);
    EXPECT_EQ(mode.errorString().toStdString(),
              "operating_mode (33) = 1 for servo 2 refused: outside position mode (0) goals are no positions and the "
              "soft limits of the active calibration would mean nothing");
    EXPECT_EQ(h.bus.counters().refused, 9u);
    h.settle(0.05);
    EXPECT_EQ(h.servo(0).offset(), 0);
    EXPECT_EQ(h.servo(1).offset(), 0);
    EXPECT_EQ(h.servo(0).id(), 1);
    EXPECT_EQ(h.servo(1).reg(RegMode), ModePosition);
    // Named writes refuse the same, before the EEPROM is unlocked; position mode itself is fine.
    const std::size_t before = h.wire.packets.size();
    EXPECT_FALSE(h.bus.writeRegister(1, *findRegister(RegMode), ModeWheel));
    EXPECT_FALSE(h.bus.writeRegister(1, *findRegister(RegPhase), 0x80));
    EXPECT_EQ(h.servo(0).reg(RegLock), 1);
    EXPECT_LE(h.wire.packets.size(), before + 2); // at most the reads of the current values
    EXPECT_TRUE(h.bus.writeRegister(1, *findRegister(RegMode), ModePosition));
    EXPECT_TRUE(h.bus.write(1, RegMode, QByteArray(1, char(ModePosition))));
}

TEST(SoftLimits, WithoutSoftLimitsTheModeMayChangeAndTheWheelTurns)
{
    Hand h;
    h.bus.setCalibrations({MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)}); // the whole encoder
    EXPECT_FALSE(h.bus.calibrationActive(1));
    ASSERT_TRUE(h.bus.writeRegister(1, *findRegister(RegMode), ModeWheel));
    EXPECT_EQ(h.servo(0).reg(RegMode), ModeWheel);
    ASSERT_TRUE(h.bus.writeRegister(1, *findRegister(RegGoalSpeed), 500));
    ASSERT_TRUE(h.bus.write(1, RegTorqueEnable, QByteArray(1, 1)));
    const double start = h.servo(0).rawPosition();
    h.settle(0.4);
    EXPECT_GT(h.servo(0).rawPosition() - start, 100); // the finger's tendon slows it; no goal stops it
}

TEST(SoftLimits, IdChangeCarriesTheCalibrationToTheNewId)
{
    Hand h;
    EXPECT_FALSE(h.bus.write(1, RegId, QByteArray(1, 7)));
    ASSERT_TRUE(h.bus.changeId(1, 7));
    EXPECT_EQ(h.servo(0).id(), 7);
    EXPECT_FALSE(h.bus.calibration(1));
    const auto c = h.bus.calibration(7);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->id, 7);
    EXPECT_EQ(c->minStep, 1800);
    EXPECT_EQ(c->maxStep, 2900);
    const auto carried = h.bus.takeCarriedCalibrations();
    ASSERT_EQ(carried.size(), 1u);
    EXPECT_EQ(carried[0].previousId, 1);
    EXPECT_EQ(carried[0].text.toStdString(), "servo 1 is now ID 7; its calibration (soft limits 1800…2900) moved with it");
    // The audit's repro: goal 4000 to the new ID was sent because ID 7 had no calibration.
    ASSERT_TRUE(h.bus.setTorque(7, true));
    EXPECT_FALSE(h.bus.setGoal(7, 4000));
    EXPECT_FALSE(h.bus.write(7, RegMode, QByteArray(1, char(ModeWheel))));
    h.settle();
    EXPECT_NEAR(h.servo(0).rawPosition(), 2185, 1);
    // Given the ID of a motor that has a calibration of its own (its servo absent), the servo
    // takes on that motor's: it is being assigned to it (the wizard's ID step).
    MotorCalibration spare = MotorCalibration::defaultFor(0);
    spare.id = 9;
    spare.minStep = 1000;
    spare.maxStep = 2000;
    h.bus.setCalibrations({*h.bus.calibration(7), *h.bus.calibration(2), spare});
    ASSERT_TRUE(h.bus.changeId(2, 9));
    EXPECT_EQ(h.bus.calibration(9), spare);
    EXPECT_EQ(h.bus.calibration(2)->minStep, 1200);
    EXPECT_TRUE(h.bus.takeCarriedCalibrations().empty());
}

TEST(SoftLimits, MidpointCalibrationShiftsTheCalibrationWithTheOffset)
{
    Hand h;
    const double shaft = h.servo(0).rawPosition(); // 2185
    ASSERT_TRUE(h.bus.calibrateMidpoint(1));
    EXPECT_EQ(h.servo(0).regWord(RegPresentPosition), kCentreStep);
    const int moved = h.servo(0).offset();
    EXPECT_NEAR(moved, shaft - kCentreStep, 1);
    const auto c = h.bus.calibration(1);
    EXPECT_EQ(c->minStep, 1800 - moved);
    EXPECT_EQ(c->maxStep, 2900 - moved);
    EXPECT_EQ(h.bus.takeCarriedCalibrations().size(), 1u);
    ASSERT_TRUE(h.bus.setTorque(1, true));
    EXPECT_FALSE(h.bus.setGoal(1, c->minStep - 1));
    ASSERT_TRUE(h.bus.setGoal(1, c->minStep));
    h.settle();
    EXPECT_NEAR(h.servo(0).rawPosition(), 1800, 1);
}

namespace {

/// The shaft's limits in raw encoder steps (offset 0), fixed when the calibration is made.
struct ShaftLimits
{
    double lo = 0;
    double hi = 0;
};

/// One random command through one of the controller's public entry points. Each mirrors
/// the path of a front end: the control table (writeRegister, changeId, calibrateMidpoint),
/// the servo panels, CLI jog and the wizard (setGoal, setTorque), Play and the gestures
/// (setGoals), and raw packets (write, regWrite + action, syncWrite).
std::string randomCommand(BusController &bus, std::mt19937 &rng)
{
    static const int ids[] = {1, 2, 5, 7, kBroadcastId};
    const auto pick = [&](int n) { return int(rng() % unsigned(n)); };
    const int id = ids[pick(5)];
    const auto anyStep = [&] { return pick(4400) - 150; };
    const auto bytes = [&](int n) {
        QByteArray b;
        for (int i = 0; i < n; ++i)
            b.append(char(rng() & 0xFF));
        return b;
    };
    // Addresses the mapping depends on are picked often, the rest of the table too.
    static const int hot[] = {RegId, RegPhase, RegAngularResolution, RegOffset, RegOffset + 1, RegMode,
                              RegTorqueEnable, RegAcceleration, RegGoalPosition, RegGoalPosition + 1, RegMinAngle};
    const auto address = [&] { return pick(3) ? hot[pick(11)] : pick(70); };
    const auto outcome = [](const Status &s) { return s ? std::string(" ok") : " refused: " + s.errorString().toStdString(); };
    const auto hex = [](const QByteArray &b) { return b.toHex(' ').toStdString(); };
    const std::string to = " id " + std::to_string(id);
    switch (pick(12)) {
    case 0: {
        const int step = anyStep();
        return "setGoal" + to + " " + std::to_string(step) + outcome(bus.setGoal(id, step, pick(3000), pick(50)));
    }
    case 1: {
        const int a = anyStep(), b = anyStep();
        return "setGoals " + std::to_string(a) + " " + std::to_string(b) + outcome(bus.setGoals({{1, a}, {2, b}}));
    }
    case 2: {
        const bool on = pick(4) != 0;
        return "setTorque" + to + (on ? " on" : " off") + outcome(bus.setTorque(id, on));
    }
    case 3: {
        const auto &table = controlTable();
        const Register &reg = table[std::size_t(pick(int(table.size())))];
        if (reg.address == RegBaudRate || !reg.writable())
            return "-"; // the baud rate moves the link, not the shaft
        const int value = reg.minimum + pick(reg.maximum - reg.minimum + 3) - 1;
        return "writeRegister" + to + " " + reg.name + " " + std::to_string(value) + outcome(bus.writeRegister(id, reg, value));
    }
    case 4: {
        const int next = ids[pick(4)];
        return "changeId" + to + " -> " + std::to_string(next) + outcome(bus.changeId(id, next));
    }
    case 5: return "calibrateMidpoint" + to + outcome(bus.calibrateMidpoint(id));
    case 6:
    case 7: {
        const int a = address();
        const QByteArray b = bytes(1 + pick(std::min(8, 71 - a)));
        return "write" + to + " @" + std::to_string(a) + " " + hex(b) + outcome(bus.write(id, a, b));
    }
    case 8: {
        const int a = address();
        const QByteArray b = bytes(1 + pick(std::min(4, 71 - a)));
        std::string r = "regWrite" + to + " @" + std::to_string(a) + " " + hex(b) + outcome(bus.regWrite(id, a, b));
        return r + "; action" + outcome(bus.action());
    }
    case 9: {
        const int a = address();
        const int n = 1 + pick(std::min(7, 71 - a));
        const int other = ids[pick(4)];
        const QByteArray b1 = bytes(n), b2 = bytes(n);
        return "syncWrite @" + std::to_string(a) + " 1: " + hex(b1) + " " + std::to_string(other) + ": " + hex(b2)
               + outcome(bus.syncWrite(a, n, {{1, b1}, {std::uint8_t(other), b2}}));
    }
    case 10: {
        const int step = pick(2) ? 1800 + pick(1101) : 1200 + pick(1101); // inside some limits
        return "setGoal" + to + " " + std::to_string(step) + outcome(bus.setGoal(id, step));
    }
    default:
        if (pick(8) == 0) {
            std::string r = "emergencyStop" + outcome(bus.emergencyStop());
            bus.clearEmergencyStop();
            return r;
        }
        const int servo = pick(2) + 1;
        return "setTorque id " + std::to_string(servo) + " on" + outcome(bus.setTorque(servo, true));
    }
}

} // namespace

// 10⁵ random command sequences over every public entry point: the simulator's shaft never
// leaves the limits the calibration set, whatever was written in between.
TEST(SoftLimits, PropertyTheShaftNeverLeavesTheSoftLimits)
{
    constexpr int kSequences = 100000;
    constexpr int kSequencesPerHand = 2500;
    std::mt19937 rng(20261215);
    sim::HandConfig config = sim::HandConfig::builtHand();
    config.step = 0.001; // coarser physics: the positions, not the dynamics, are under test
    BusOptions options;
    options.timeout = 0.003;
    options.slowTimeout = 0.02;
    options.retries = 0;
    options.lateReplyGrace = 0;
    const std::vector<MotorCalibration> limits = builtHandLimits();
    const ShaftLimits shaft[2] = {{double(limits[0].minStep), double(limits[0].maxStep)},
                                  {double(limits[1].minStep), double(limits[1].maxStep)}};
    std::uint64_t refused = 0;
    for (int done = 0; done < kSequences;) {
        Hand h(config, options);
        std::deque<std::string> recent; // the commands that led there, for the failure message
        const auto check = [&](int sequence) {
            for (int m = 0; m < 2; ++m) {
                const double p = h.servo(m).rawPosition();
                // Two servos on one ID would share one calibration: an ID change must never allow it.
                const bool sharedId = h.servo(0).id() == h.servo(1).id();
                if (p >= shaft[m].lo - 0.5 && p <= shaft[m].hi + 0.5 && !sharedId)
                    continue;
                std::string trace;
                for (const std::string &c : recent)
                    trace += "\n  " + c;
                for (int k = 0; k < 2; ++k) {
                    const sim::SimServo &sv = h.servo(k);
                    const auto c = h.bus.calibration(sv.id());
                    trace += "\nservo " + std::to_string(k + 1) + ": id " + std::to_string(sv.id()) + ", offset "
                             + std::to_string(sv.offset()) + ", goal " + std::to_string(sv.regWord(RegGoalPosition))
                             + ", torque " + std::to_string(sv.reg(RegTorqueEnable)) + ", mode "
                             + std::to_string(sv.reg(RegMode)) + ", present " + std::to_string(sv.regWord(RegPresentPosition))
                             + ", limits " + (c ? std::to_string(c->minStep) + "…" + std::to_string(c->maxStep) : "none");
                }
                FAIL() << (sharedId ? "both servos have one ID; " : "") << "motor " << m + 1 << " at shaft step " << p << ", outside " << shaft[m].lo << "…"
                       << shaft[m].hi << ", after sequence " << sequence << "; the last commands:" << trace;
            }
        };
        for (int k = 0; k < kSequencesPerHand && done < kSequences; ++k, ++done) {
            const int commands = 1 + int(rng() % 4);
            for (int c = 0; c < commands; ++c) {
                std::string command = randomCommand(h.bus, rng);
                for (int m = 0; m < 2; ++m)
                    command += " | " + std::to_string(h.servo(m).id()) + "@" + std::to_string(int(h.servo(m).rawPosition()))
                               + "/" + std::to_string(h.servo(m).offset()) + "/" + std::to_string(h.servo(m).regWord(RegGoalPosition));
                recent.push_back(command);
                if (recent.size() > 40)
                    recent.pop_front();
                ASSERT_NO_FATAL_FAILURE(check(done));
            }
            h.sim.waitUntil(h.sim.now() + 0.001 * double(rng() % 40));
            ASSERT_NO_FATAL_FAILURE(check(done));
        }
        h.settle(0.5); // whatever is still under way arrives
        ASSERT_NO_FATAL_FAILURE(check(done));
        refused += h.bus.counters().refused;
    }
    EXPECT_GT(refused, std::uint64_t(kSequences / 10)); // the guard was exercised, not bypassed
    RecordProperty("refused", int(refused));
}
