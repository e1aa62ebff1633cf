// SPDX-License-Identifier: GPL-3.0-or-later
// Relative moves start from the goal the servo holds, and the simulated servos protect
// themselves from overload and heat as the control table says (virtual clock).
#include "dextra/sim/simtransport.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/controltable.h"
#include "dextra/sim/simhand.h"
#include "dextra/bus/servohealth.h"
#include "dextra/bus/stsprotocol.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

using namespace dextra;
using namespace dextra::sts;

namespace {

struct Hand
{
    SimTransport sim;
    std::unique_ptr<BusController> bus;
    Hand()
    {
        EXPECT_TRUE(sim.open());
        reconnect();
    }
    /// A new controller on the same servos: nothing it knew survives (as after a reconnect).
    void reconnect()
    {
        bus = std::make_unique<BusController>(sim);
        bus->setCalibrations({MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)});
    }
    sim::SimServo &servo(int motor) { return sim.simulator()->servo(motor); }
    int present(int motor) { return servo(motor).regWord(RegPresentPosition); }
    void wait(double seconds) { sim.waitUntil(sim.now() + seconds); }
    /// Waits until the position has not changed for 50 ms (at most 2 s).
    void settle(int motor)
    {
        int last = present(motor);
        double still = 0;
        for (double t = 0; t < 2 && still < 0.05; t += 0.01) {
            wait(0.01);
            const int now = present(motor);
            still = now == last ? still + 0.01 : 0;
            last = now;
        }
    }
};

} // namespace

// The reported sequence: extension, torque off, flexion (nothing moves), torque on, +1.
TEST(Jog, AfterAGoalSentWithTorqueOffStartsFromThePresentPosition)
{
    Hand h;
    const FirmwarePositions fw = firmwarePositions(0);
    ASSERT_TRUE(h.bus->setTorque(1, true));
    ASSERT_TRUE(h.bus->setGoal(1, fw.extension));
    h.settle(0);
    ASSERT_TRUE(h.bus->setTorque(1, false));
    ASSERT_TRUE(h.bus->setGoal(1, fw.flexion)); // the register takes it; nothing moves
    h.settle(0);
    const int before = h.present(0);
    EXPECT_NEAR(before, fw.extension, 2);
    ASSERT_TRUE(h.bus->setTorque(1, true));
    auto held = h.bus->heldGoal(1);
    ASSERT_TRUE(held);
    EXPECT_TRUE(held->torqueOn);
    EXPECT_EQ(held->step, before);
    auto j = h.bus->jog(1, 1);
    ASSERT_TRUE(j) << j.errorString().toStdString();
    EXPECT_EQ(j->from, before);
    EXPECT_EQ(j->goal, before + 1);
    h.settle(0);
    EXPECT_LE(std::abs(h.present(0) - before), 2);
}

TEST(Jog, WithTorqueOffNothingIsSentAndTheErrorSaysWhy)
{
    Hand h;
    const auto r = h.bus->jog(1, 10);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.errorString().contains(QStringLiteral("torque is off"))) << r.errorString().toStdString();
    ASSERT_TRUE(h.bus->emergencyStop());
    EXPECT_TRUE(h.bus->jog(1, 10).errorString().contains(QStringLiteral("emergency stop")));
}

// Random sequences of everything that can make a remembered goal stale — torque off and on,
// goals sent with torque off, refused goals, failed commands, the emergency stop and Resume,
// reconnects, waits — with jogs in between: no jog moves the lever more than its step.
TEST(Jog, RandomSequencesNeverMoveMoreThanTheStep)
{
    std::mt19937 rng(20261215);
    const int deltas[] = {-100, -10, -1, 1, 10, 100};
    int jogs = 0;
    for (int sequence = 0; sequence < 40; ++sequence) {
        Hand h;
        const int motor = sequence % 2;
        const int id = motor + 1;
        const MotorCalibration c = MotorCalibration::defaultFor(motor);
        const FirmwarePositions fw = firmwarePositions(motor);
        for (int op = 0; op < 12; ++op) {
            switch (std::uniform_int_distribution<int>(0, 8)(rng)) {
            case 0: (void)h.bus->setTorque(id, true); break;
            case 1: (void)h.bus->setTorque(id, false); break;
            case 2: (void)h.bus->setGoal(id, fw.flexion); break;
            case 3: (void)h.bus->setGoal(id, fw.extension); break;
            case 4: (void)h.bus->setGoal(id, c.maxStep + 50); break; // refused
            case 5: // a failed command: nothing gets through
                h.sim.simulator()->faults().dropRate = 1.0;
                (void)h.bus->setGoal(id, (fw.extension + fw.flexion) / 2);
                h.sim.simulator()->faults().dropRate = 0;
                break;
            case 6:
                (void)h.bus->emergencyStop();
                h.bus->clearEmergencyStop();
                break;
            case 7: h.reconnect(); break;
            default: h.wait(std::uniform_real_distribution<double>(0, 0.3)(rng)); break;
            }
            h.settle(motor);
            const int delta = deltas[std::uniform_int_distribution<int>(0, 5)(rng)];
            const int before = h.present(motor);
            const auto j = h.bus->jog(id, delta);
            h.settle(motor);
            if (j)
                ++jogs;
            EXPECT_LE(std::abs(h.present(motor) - before), std::abs(delta) + 2)
                << "sequence " << sequence << " op " << op << ": jog " << delta << " from " << before
                << (j ? "" : " (refused: " + j.errorString().toStdString() + ")");
        }
    }
    EXPECT_GT(jogs, 100); // most of them were sent, not refused
}

TEST(SimProtection, AStallOnThePalmTripsTheOverloadProtection)
{
    Hand h;
    const FirmwarePositions fw = firmwarePositions(1);
    ASSERT_TRUE(h.bus->setTorque(2, true));
    ASSERT_TRUE(h.bus->setGoal(2, fw.flexion)); // Scissors: motor 2 on the palm
    h.wait(1.0);
    auto load = h.bus->readRegister(2, *findRegister(RegPresentLoad));
    ASSERT_TRUE(load);
    EXPECT_GE(std::abs(*load), 800); // stalled at full torque, not yet protected
    EXPECT_EQ(*h.bus->readRegister(2, *findRegister(RegStatus)), 0);
    h.wait(1.5); // past the protection time (register 35: 2 s)
    // At stall the current (register 28: 3.25 A) trips first, the torque (80 %) right after.
    const int status = *h.bus->readRegister(2, *findRegister(RegStatus));
    EXPECT_TRUE(status & (StatusOverCurrent | StatusOverload)) << status;
    EXPECT_TRUE(h.servo(1).protectionActive());
    // The output is held to the protective torque (register 34: 20 %), and the heat with it.
    h.wait(3.0);
    load = h.bus->readRegister(2, *findRegister(RegPresentLoad));
    EXPECT_LE(std::abs(*load), 205);
    const double t0 = h.servo(1).temperature();
    h.wait(10.0);
    EXPECT_LT(h.servo(1).temperature() - t0, 3.0); // full stall would add ~25 K in 10 s
    EXPECT_GT(h.bus->counters().servoErrors, 0u);  // the replies carry the bit too
    // Extension relieves the load and ends the protection.
    ASSERT_TRUE(h.bus->setGoal(2, fw.extension));
    h.wait(1.0);
    EXPECT_FALSE(h.servo(1).protectionActive());
    EXPECT_EQ(*h.bus->readRegister(2, *findRegister(RegStatus)), 0);
}

TEST(SimProtection, OverTemperatureSwitchesTorqueOffAndSaysSo)
{
    Hand h;
    ASSERT_TRUE(h.bus->setTorque(1, true));
    h.servo(0).setTemperature(75); // register 13: 70 °C
    h.wait(0.01);
    EXPECT_FALSE(h.servo(0).torqueOn());
    EXPECT_FALSE(*h.bus->torqueEnabled(1));
    auto f = h.bus->feedback(1);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->temperature, 75);
    EXPECT_TRUE(f->status & StatusOverheat) << f->status;
    // Without the unloading condition's bit the servo only reports it.
    ASSERT_TRUE(h.bus->writeRegister(1, *findRegister(RegUnloadCondition), 0));
    ASSERT_TRUE(h.bus->setTorque(1, true));
    h.wait(0.01);
    EXPECT_TRUE(h.servo(0).torqueOn());
    EXPECT_TRUE(h.bus->feedback(1)->status & StatusOverheat);
}

TEST(SimProtection, AVoltageOutsideItsLimitsIsReported)
{
    Hand h;
    // The supply gives 12.3 V: a minimum of 12.5 V puts it outside.
    ASSERT_TRUE(h.bus->writeRegister(1, *findRegister(RegMinVoltage), 125));
    h.wait(0.01);
    EXPECT_TRUE(h.bus->feedback(1)->status & StatusVoltage);
    EXPECT_FALSE(h.bus->feedback(2)->status & StatusVoltage);
}

TEST(ServoGuard, ThePalmHoldBacksOffAServoThatPushesAtStallWithoutMovingForTheHoldTime)
{
    ServoGuard guard; // the palm hold: 75 % load, under 20 steps/s, for 0.3 s: 5 steps back
    const auto hold = [&guard](const LogRow &r) {
        std::vector<GuardAction> backOffs;
        for (const GuardAction &a : guard.update(r).actions)
            if (a.kind == GuardAction::Kind::BackOff)
                backOffs.push_back(a);
        return backOffs;
    };
    const auto row = [](double t, int load, int speed, int position) {
        LogRow r;
        r.time = t;
        ServoSample s;
        s.id = 2;
        s.ok = true;
        s.load = load;
        s.speed = speed;
        s.position = position;
        r.servos.push_back(s);
        return r;
    };
    EXPECT_TRUE(hold(row(0.0, -1000, 0, 1700)).empty());
    EXPECT_TRUE(hold(row(0.2, -1000, 0, 1700)).empty());
    EXPECT_TRUE(hold(row(0.25, -600, 0, 1700)).empty()); // the load eased: start again
    EXPECT_TRUE(hold(row(0.3, -1000, 5, 1700)).empty());
    EXPECT_TRUE(hold(row(0.5, -1000, 300, 1690)).empty()); // moving
    EXPECT_TRUE(hold(row(0.6, -1000, 0, 1699)).empty());
    LogRow lost = row(0.8, 0, 0, 0);
    lost.servos[0].ok = false;
    EXPECT_TRUE(hold(lost).empty()); // a lost sample neither starts nor ends it
    const auto goals = hold(row(0.9, -995, 0, 1699));
    ASSERT_EQ(goals.size(), 1u);
    EXPECT_EQ(goals[0].id, 2);
    EXPECT_EQ(goals[0].value, 1704); // back against the load (it drives towards lower steps)
    EXPECT_TRUE(hold(row(0.95, -995, 0, 1699)).empty());
    // Still pressing after the next hold time: back off again; a positive load the other way.
    hold(row(1.0, 800, 0, 1200));
    const auto again = hold(row(1.3, 800, 0, 1200));
    ASSERT_EQ(again.size(), 1u);
    EXPECT_EQ(again[0].value, 1195);
}
