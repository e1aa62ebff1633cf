// SPDX-License-Identifier: GPL-3.0-or-later
// The bus controller against the simulated hand on a virtual clock.
#include "dextra/sim/simtransport.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/stsprotocol.h"
#include "testutil.h"
#include "wrappedtransport.h"

#include <gtest/gtest.h>

using namespace dextra;
using namespace dextra::sts;

namespace {

/// Every goal position carried by any WRITE/REG_WRITE/SYNC_WRITE in the recorded bytes.
std::vector<int> goalsOnTheWire(const QByteArray &wire)
{
    PacketParser p(PacketParser::Mode::Instruction);
    p.feed(wire);
    std::vector<int> goals;
    while (auto pk = p.next()) {
        const auto code = Instruction(pk->code);
        const auto block = [&](int address, const QByteArray &data) {
            if (address <= RegGoalPosition && address + data.size() >= RegGoalPosition + 2)
                goals.push_back(decodeSignMagnitude(wordAt(data, RegGoalPosition - address), 15));
        };
        if (code == Instruction::Write || code == Instruction::RegWrite)
            block(std::uint8_t(pk->params[0]), pk->params.mid(1));
        if (code == Instruction::SyncWrite) {
            const int len = std::uint8_t(pk->params[1]);
            for (qsizetype k = 2; k < pk->params.size(); k += len + 1)
                block(std::uint8_t(pk->params[0]), pk->params.mid(k + 1, len));
        }
    }
    return goals;
}

struct Bench
{
    SimTransport sim;
    RecordingTransport wire{sim};
    BusController bus{wire};
    Bench()
    {
        EXPECT_TRUE(wire.open());
        MotorCalibration m1 = MotorCalibration::defaultFor(0);
        m1.minStep = 2100;
        m1.maxStep = 2500;
        MotorCalibration m2 = MotorCalibration::defaultFor(1);
        m2.minStep = 1600;
        m2.maxStep = 2000;
        bus.setCalibrations({m1, m2});
    }
    sim::SimulatedHand &hand() { return *sim.simulator(); }
};

} // namespace

TEST(BusController, ScanFindsBothServosWithModelAndFirmware)
{
    Bench b;
    const auto found = b.bus.scan(0, 20);
    ASSERT_EQ(found.size(), 2u);
    EXPECT_EQ(found[0].id, 1);
    EXPECT_EQ(found[1].id, 2);
    EXPECT_EQ(found[0].model, 6410);
    EXPECT_EQ(found[0].firmwareMajor, 3);
    EXPECT_EQ(found[0].firmwareMinor, 20);
    // 19 absent IDs cost one 3 ms timeout each (+ drain), never a retry. They are the scan's
    // answer, not faults of the link: counted apart from the timeouts.
    EXPECT_EQ(b.bus.counters().retries, 0u);
    EXPECT_EQ(b.bus.counters().scanSilent, 19u);
    EXPECT_EQ(b.bus.counters().timeouts, 0u);
    EXPECT_LT(b.sim.now(), 19 * 0.0055 + 0.05);
}

TEST(BusController, GoalOutsideSoftLimitsIsRefusedAndNeverReachesTheBus)
{
    Bench b;
    ASSERT_TRUE(b.bus.setTorque(1, true));
    const Status s = b.bus.setGoal(1, 2600);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.errorString().toStdString(), "goal 2600 for servo 1 outside its soft limits 2100…2500 (calibration); not sent");
    // Every other path to the goal register is inspected too.
    EXPECT_FALSE(b.bus.write(1, RegGoalPosition, word(4000)));
    EXPECT_FALSE(b.bus.write(1, RegAcceleration, *posExRecord(50, 0, 0)));
    EXPECT_FALSE(b.bus.write(1, RegGoalPosition, QByteArray(1, 0))); // half a goal
    EXPECT_FALSE(b.bus.regWrite(2, RegGoalPosition, word(2100)));     // servo 2: 1600…2000
    EXPECT_FALSE(b.bus.write(kBroadcastId, RegGoalPosition, word(2200)));
    EXPECT_FALSE(b.bus.setGoals({{1, 2200}, {2, 2500}}));             // refused as a whole
    EXPECT_FALSE(b.bus.syncWrite(41, 7, {{1, *posExRecord(2200, 0, 0)}, {2, *posExRecord(100, 0, 0)}}));
    EXPECT_FALSE(b.bus.setGoal(7, 5000)); // unknown servo: the encoder range
    EXPECT_EQ(b.bus.counters().refused, 9u);
    for (int g : goalsOnTheWire(b.wire.written)) {
        EXPECT_GE(g, 1600);
        EXPECT_LE(g, 2500);
    }
    // Goals inside the limits go out and move the servo.
    ASSERT_TRUE(b.bus.setGoal(1, 2300)); // before the palm (a goal past it stalls there)
    b.sim.waitUntil(b.sim.now() + 0.3);
    EXPECT_NEAR(b.hand().servo(0).regWord(RegPresentPosition), 2300, 2);
    EXPECT_EQ(goalsOnTheWire(b.wire.written).back(), 2300);
}

TEST(BusController, TorqueOnWritesGoalEqualPresentFirst)
{
    Bench b;
    const int present = b.hand().servo(0).regWord(RegPresentPosition);
    ASSERT_TRUE(b.bus.setTorque(1, true));
    EXPECT_TRUE(b.hand().servo(0).torqueOn());
    EXPECT_EQ(b.hand().servo(0).regWord(RegGoalPosition), present);
    b.sim.waitUntil(b.sim.now() + 0.2);
    EXPECT_EQ(b.hand().servo(0).regWord(RegPresentPosition), present);
}

TEST(BusController, EmergencyStopTurnsTorqueOffAndLatches)
{
    Bench b;
    ASSERT_TRUE(b.bus.setTorque(1, true));
    ASSERT_TRUE(b.bus.setTorque(2, true));
    ASSERT_TRUE(b.bus.setGoals({{1, 2450}, {2, 1700}}));
    b.sim.waitUntil(b.sim.now() + 0.03); // mid-stroke
    ASSERT_TRUE(b.bus.emergencyStop());
    EXPECT_FALSE(b.hand().servo(0).torqueOn());
    EXPECT_FALSE(b.hand().servo(1).torqueOn());
    const auto stoppedAt = b.hand().servo(0).rawPosition();
    b.sim.waitUntil(b.sim.now() + 0.2);
    EXPECT_NEAR(b.hand().servo(0).rawPosition(), stoppedAt, 1.0); // no further motion
    const std::size_t before = b.wire.packets.size();
    EXPECT_FALSE(b.bus.setGoal(1, 2200));
    EXPECT_FALSE(b.bus.setTorque(1, true));
    EXPECT_FALSE(b.bus.write(1, RegTorqueEnable, QByteArray(1, 1)));
    EXPECT_EQ(b.wire.packets.size(), before);
    b.bus.clearEmergencyStop();
    EXPECT_TRUE(b.bus.setTorque(1, true));
}

TEST(BusController, MissingServoTimesOutWithRetriesAndAMessage)
{
    Bench b;
    const Status s = b.bus.ping(9);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.errorString().toStdString(), "servo 9 did not answer within 5.0 ms (3 attempts)");
    EXPECT_EQ(b.bus.counters().retries, 2u);
    EXPECT_EQ(b.bus.counters().timeouts, 3u);
    // A sync read with one silent servo still returns the other.
    auto r = b.bus.syncRead(56, 2, {1, 9, 2});
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->at(0).ok);
    EXPECT_FALSE(r->at(1).ok);
    EXPECT_TRUE(r->at(2).ok);
}

TEST(BusController, FailedGoalSwitchesTorqueOff)
{
    Bench b;
    ASSERT_TRUE(b.bus.setTorque(1, true));
    ASSERT_TRUE(b.bus.setTorque(2, true));
    b.hand().faults().dropRate = 1.0; // nothing gets through
    EXPECT_FALSE(b.bus.setGoal(1, 2300));
    b.hand().faults().dropRate = 0;
    // The fail-safe broadcast is in the recorded bytes after the failed goal.
    const QByteArray off = writePacket(kBroadcastId, RegTorqueEnable, QByteArray(1, 0));
    EXPECT_TRUE(b.wire.written.contains(off));
}

TEST(BusController, DisconnectIsALinkError)
{
    Bench b;
    ASSERT_TRUE(b.bus.ping(1));
    b.hand().setConnected(false);
    const Status s = b.bus.ping(1);
    ASSERT_FALSE(s);
    EXPECT_TRUE(s.errorString().contains(QStringLiteral("disconnected")));
    EXPECT_TRUE(b.bus.linkLost());
}

TEST(BusController, EepromWriteUnlocksWritesLocksAndReadsBack)
{
    Bench b;
    ASSERT_TRUE(b.bus.writeRegister(1, *findRegister(RegReturnDelay), 0)); // already 0: no write
    ASSERT_TRUE(b.bus.writeRegister(1, *findRegister(RegReturnDelay), 3));
    EXPECT_EQ(b.hand().servo(0).reg(RegLock), 1);
    b.hand().servo(0).powerCycle();
    EXPECT_EQ(b.hand().servo(0).reg(RegReturnDelay), 3);
    const Status bad = b.bus.writeRegister(1, *findRegister(RegMaxAngle), 5000);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.errorString().toStdString(), "max_angle_limit (11): 5000 outside 1…4095");
    EXPECT_FALSE(b.bus.writeRegister(1, *findRegister(RegPresentPosition), 1));
}

TEST(BusController, ChangeIdRefusesDuplicatesAndPersists)
{
    Bench b;
    const Status dup = b.bus.changeId(1, 2);
    ASSERT_FALSE(dup);
    EXPECT_TRUE(dup.errorString().contains(QStringLiteral("already used")));
    ASSERT_TRUE(b.bus.changeId(2, 7));
    b.hand().servo(1).powerCycle();
    EXPECT_EQ(b.hand().servo(1).id(), 7);
    EXPECT_TRUE(b.bus.ping(7));
    EXPECT_FALSE(b.bus.changeId(7, 254));
}

TEST(BusController, MidpointCalibrationMakesPresent2048)
{
    Bench b;
    ASSERT_TRUE(b.bus.calibrateMidpoint(1));
    auto pos = b.bus.read(1, RegPresentPosition, 2);
    ASSERT_TRUE(pos);
    EXPECT_EQ(wordAt(*pos, 0), 2048);
    b.hand().servo(0).powerCycle(); // done unlocked: the offset persists
    EXPECT_EQ(b.hand().servo(0).offset(), firmwarePositions(0).extension - 2048);
}

TEST(BusController, EchoCancelOnAnEchoingAdapter)
{
    Bench b;
    b.hand().faults().echo = true;
    BusOptions o;
    o.echo = true;
    b.bus.setOptions(o);
    for (int i = 0; i < 50; ++i) {
        auto r = b.bus.syncRead(56, 2, {1, 2});
        ASSERT_TRUE(r);
        ASSERT_TRUE(r->at(0).ok && r->at(1).ok);
    }
    EXPECT_TRUE(b.bus.setTorque(1, true));
    EXPECT_EQ(b.bus.counters().parser.echoMismatch, 0u);
    EXPECT_GT(b.bus.counters().parser.echoBytes, 500u);
}

TEST(BusController, OnePercentCorruptionIsCountedAndNoWrongPositionIsGood)
{
    Bench b;
    b.hand().faults().corruptRate = 0.01;
    const int true1 = b.hand().servo(0).regWord(RegPresentPosition);
    const int true2 = b.hand().servo(1).regWord(RegPresentPosition);
    int good = 0;
    int bad = 0;
    const int reads = 20000;
    for (int i = 0; i < reads; ++i) {
        auto r = b.bus.syncRead(56, 2, {1, 2});
        ASSERT_TRUE(r);
        for (const SyncReadItem &item : *r) {
            if (!item.ok) {
                ++bad;
                continue;
            }
            ++good;
            ASSERT_EQ(wordAt(item.data, 0), item.id == 1 ? true1 : true2) << "read " << i;
        }
    }
    const BusCounters &c = b.bus.counters();
    EXPECT_EQ(std::uint64_t(bad), c.timeouts + c.implausible);
    EXPECT_GT(c.parser.badChecksum + c.parser.badHeader + c.parser.badLength, 500u);
    EXPECT_GT(good, reads * 2 * 80 / 100);
    std::printf("1%% corruption: %d good, %d lost of %d; checksum %llu, header %llu, length %llu, wrong id %llu\n",
                good, bad, 2 * reads, (unsigned long long)c.parser.badChecksum, (unsigned long long)c.parser.badHeader,
                (unsigned long long)c.parser.badLength, (unsigned long long)c.wrongId);
}

namespace {

struct StallBench
{
    SimTransport sim;
    StallingTransport wire{sim};
    BusController bus;
    explicit StallBench(BusOptions options = {}) : bus(wire, options) { EXPECT_TRUE(wire.open()); }
};

} // namespace

TEST(BusController, AStallOfThisProcessDoesNotLoseTheReply)
{
    StallBench b;
    b.wire.stallAtRead = 2; // read 1 drains stale bytes before the request; 2 waits for the replies
    b.wire.stall = 0.05;    // ten times the timeout
    auto r = b.bus.syncRead(kFeedbackAddress, 2, {1, 2});
    ASSERT_TRUE(r);
    ASSERT_EQ(r->size(), 2u);
    EXPECT_TRUE(r->at(0).ok);
    EXPECT_TRUE(r->at(1).ok);
    EXPECT_EQ(b.bus.counters().timeouts, 0u);
    EXPECT_EQ(b.bus.counters().stalls, 1u);
}

TEST(BusController, WithoutStallToleranceTheSameStallLosesTheReply)
{
    // The control experiment for the test above: the stall really is long enough to lose it.
    BusOptions o;
    o.stallTolerance = 1.0;
    StallBench b(o);
    b.wire.stallAtRead = 2;
    b.wire.stall = 0.05;
    auto r = b.bus.syncRead(kFeedbackAddress, 2, {1, 2});
    ASSERT_TRUE(r);
    EXPECT_FALSE(r->at(0).ok);
    EXPECT_EQ(b.bus.counters().stalls, 0u);
    EXPECT_GE(b.bus.counters().timeouts, 1u);
}

TEST(BusController, ASilentServoStillTimesOutOnTime)
{
    // Stall tolerance must not stretch an honest timeout: no stall, no extension.
    StallBench b;
    const double t0 = b.wire.now();
    auto r = b.bus.syncRead(kFeedbackAddress, 2, {1, 9});
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->at(0).ok);
    EXPECT_FALSE(r->at(1).ok);
    const double spent = b.wire.now() - t0;
    const BusOptions defaults;
    EXPECT_LT(spent, defaults.timeout + defaults.drainTime + 0.001);
    EXPECT_GT(spent, defaults.timeout);
    EXPECT_EQ(b.bus.counters().stalls, 0u);
}

TEST(BusController, ALateReplyFromAServoThatAnsweredLastTimeIsWaitedFor)
{
    StallBench b;
    ASSERT_TRUE(b.bus.syncRead(kFeedbackAddress, 2, {1, 2}));
    b.sim.simulator()->faults().extraDelay = 0.03; // six times the timeout
    auto r = b.bus.syncRead(kFeedbackAddress, 2, {1, 2});
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->at(0).ok);
    EXPECT_TRUE(r->at(1).ok);
    EXPECT_EQ(b.bus.counters().timeouts, 0u);
    EXPECT_EQ(b.bus.counters().lateReplies, 1u);
}

TEST(BusController, ThePatienceIsOnlyForServosThatAnsweredLastTime)
{
    StallBench b;
    b.sim.simulator()->faults().extraDelay = 0.03;
    // Never heard from: the plain timeout, the reply is lost.
    auto first = b.bus.syncRead(kFeedbackAddress, 2, {1, 2});
    ASSERT_TRUE(first);
    EXPECT_FALSE(first->at(0).ok);
    EXPECT_EQ(b.bus.counters().lateReplies, 0u);
    // Both answer now; then servo 2 goes silent: the first miss costs the grace once, the
    // next one only the timeout.
    b.sim.simulator()->faults().extraDelay = 0;
    b.wire.waitUntil(b.wire.now() + 0.1); // the late frames arrive; the next request drops them as stale
    ASSERT_TRUE(b.bus.syncRead(kFeedbackAddress, 2, {1, 2})->at(1).ok);
    b.sim.simulator()->servo(1).write(RegBaudRate, QByteArray(1, 4), b.wire.now()); // deaf at 1 Mbaud
    const BusOptions o;
    double t0 = b.wire.now();
    EXPECT_FALSE(b.bus.syncRead(kFeedbackAddress, 2, {1, 2})->at(1).ok);
    EXPECT_GT(b.wire.now() - t0, o.lateReplyGrace); // the (adaptive) timeout and the grace
    t0 = b.wire.now();
    EXPECT_FALSE(b.bus.syncRead(kFeedbackAddress, 2, {1, 2})->at(1).ok);
    EXPECT_LT(b.wire.now() - t0, o.timeout + o.drainTime + 0.001);
}

TEST(BusController, ABaudChangeLocksAtTheNewRateAndTheLinkFollows)
{
    Bench b;
    const Register *baud = findRegister(RegBaudRate);
    ASSERT_TRUE(baud);
    ASSERT_TRUE(b.bus.writeRegister(1, *baud, 4)); // 115200
    // The simulated servo switched with the write: the lock and the read-back came at 115200.
    EXPECT_TRUE(b.bus.ping(1));
    EXPECT_FALSE(b.bus.ping(2)); // still at 1 Mbaud
    auto back = b.bus.readRegister(1, *baud);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, 4);
    // Persisted: the lock closed after the write, so a power cycle keeps 115200.
    b.hand().servo(0).powerCycle();
    EXPECT_EQ(b.hand().servo(0).reg(RegBaudRate), 4);
    EXPECT_EQ(b.hand().servo(0).reg(RegLock), 1);
    // Unchanged value: nothing is written and the link stays.
    auto again = b.bus.changeBaud(1, 4);
    ASSERT_TRUE(again);
    EXPECT_FALSE(*again);
}

namespace {

/// Sync-reads a static simulated hand under 1 % corrupted + 1 % dropped bytes and compares
/// every accepted frame with the simulator's registers. Returns the wrong frames accepted.
int wrongFramesAccepted(int length, std::uint32_t seed, int reads, int *accepted)
{
    sim::HandConfig config = sim::HandConfig::builtHand();
    config.seed = seed;
    config.faults.corruptRate = 0.01;
    config.faults.dropRate = 0.01;
    SimTransport sim(config);
    EXPECT_TRUE(sim.open());
    BusController bus(sim);
    int wrong = 0;
    for (int i = 0; i < reads; ++i) {
        auto r = bus.syncRead(kFeedbackAddress, length, {1, 2});
        EXPECT_TRUE(r);
        for (const SyncReadItem &item : *r) {
            if (!item.ok)
                continue;
            ++*accepted;
            if (item.data != sim.simulator()->servoById(item.id)->read(kFeedbackAddress, length))
                ++wrong;
        }
    }
    return wrong;
}

} // namespace

TEST(BusController, NoWrongValueIsAcceptedUnderCorruptionAndDropsAtAnyBlockSize)
{
    // The long count (10^6 reads per seed and block) is bench_busfaults; this is its short form.
    for (const int length : {2, 6, 15}) {
        for (const std::uint32_t seed : {11u, 12u}) {
            int accepted = 0;
            EXPECT_EQ(wrongFramesAccepted(length, seed, 15000, &accepted), 0) << length << " bytes, seed " << seed;
            EXPECT_GT(accepted, 15000 * 2 * 40 / 100) << length << " bytes, seed " << seed; // samples still come
        }
    }
}

TEST(BusController, ANoisyBusGivesNoGraceToRepliesThatNeverCome)
{
    // A corrupted request leaves both servos silent, which looked like a late reply: on a
    // noisy bus each one cost the 100 ms grace. Bus time per read stays near the channel's.
    sim::HandConfig config = sim::HandConfig::builtHand();
    config.faults.corruptRate = 0.01;
    config.faults.dropRate = 0.01;
    SimTransport sim(config);
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    const int reads = 5000;
    for (int i = 0; i < reads; ++i)
        ASSERT_TRUE(bus.syncRead(kFeedbackAddress, 6, {1, 2}));
    const BusOptions o;
    // ~18 % of requests are corrupted (timeout + drain); the rest take < 0.5 ms.
    EXPECT_LT(sim.now() / reads, 0.3 * (o.timeout + o.drainTime) + 0.0005);
    EXPECT_EQ(bus.counters().lateReplies, 0u);
}

TEST(BusController, AGraceThatBringsNothingIsNotGrantedAgainSoon)
{
    // A servo that stops answering (deaf at another baud rate) costs the grace once; one that
    // comes back and goes again within the budget's refill time gets only the timeout.
    StallBench b;
    const BusOptions o;
    ASSERT_TRUE(b.bus.syncRead(kFeedbackAddress, 2, {1, 2})->at(1).ok);
    b.sim.simulator()->servo(1).write(RegBaudRate, QByteArray(1, 4), b.wire.now());
    double t0 = b.wire.now();
    EXPECT_FALSE(b.bus.syncRead(kFeedbackAddress, 2, {1, 2})->at(1).ok);
    EXPECT_GT(b.wire.now() - t0, o.lateReplyGrace); // the (adaptive) timeout and the grace
    b.sim.simulator()->servo(1).write(RegBaudRate, QByteArray(1, 0), b.wire.now());
    ASSERT_TRUE(b.bus.syncRead(kFeedbackAddress, 2, {1, 2})->at(1).ok);
    b.sim.simulator()->servo(1).write(RegBaudRate, QByteArray(1, 4), b.wire.now());
    t0 = b.wire.now();
    EXPECT_FALSE(b.bus.syncRead(kFeedbackAddress, 2, {1, 2})->at(1).ok);
    EXPECT_LT(b.wire.now() - t0, o.timeout + o.drainTime + 0.001);
}

TEST(BusController, ASyncReadWaitsWhatTheRepliesTakeAndBacksOffWhenTheyTakeLonger)
{
    // Replies take 0.5 ms on the simulated wire: a request the servos never saw (both deaf at
    // another baud rate) costs about the floor and the drain, not the 5 ms timeout. When the
    // replies then take 3 ms, the first reads are lost (never wrong) and the wait backs off
    // until they arrive again. Without adaptiveTimeout the whole timeout is spent.
    BusOptions o;
    o.lateReplyGrace = 0;
    const auto silentReadCost = [](BusOptions options) {
        SimTransport sim;
        EXPECT_TRUE(sim.open());
        BusController bus(sim, options);
        for (int i = 0; i < 20; ++i)
            EXPECT_TRUE(bus.syncRead(kFeedbackAddress, 6, {1, 2})->at(1).ok);
        for (int index : {0, 1})
            sim.simulator()->servo(index).write(RegBaudRate, QByteArray(1, 4), sim.now());
        const double t0 = sim.now();
        EXPECT_FALSE(bus.syncRead(kFeedbackAddress, 6, {1, 2})->at(0).ok);
        return sim.now() - t0;
    };
    const double adaptive = silentReadCost(o);
    EXPECT_LT(adaptive, o.adaptiveFloor + o.drainTime + 0.001);
    BusOptions fixed = o;
    fixed.adaptiveTimeout = false;
    EXPECT_GT(silentReadCost(fixed), fixed.timeout);

    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim, o);
    for (int i = 0; i < 20; ++i)
        ASSERT_TRUE(bus.syncRead(kFeedbackAddress, 2, {1, 2})->at(1).ok);
    const int true1 = sim.simulator()->servo(0).regWord(RegPresentPosition);
    const int true2 = sim.simulator()->servo(1).regWord(RegPresentPosition);
    sim.simulator()->faults().extraDelay = 0.003;
    int lost = 0;
    int read = 0;
    for (; read < 20; ++read) {
        auto r = bus.syncRead(kFeedbackAddress, 2, {1, 2});
        ASSERT_TRUE(r);
        for (const SyncReadItem &item : *r) {
            if (item.ok) {
                EXPECT_EQ(wordAt(item.data, 0), item.id == 1 ? true1 : true2);
            }
        }
        if (r->at(0).ok && r->at(1).ok)
            break;
        ++lost;
    }
    EXPECT_GE(lost, 1);  // the wait had been shorter than 3 ms
    EXPECT_LT(read, 10); // and grew back within a few reads
    for (int i = 0; i < 20; ++i) {
        auto r = bus.syncRead(kFeedbackAddress, 2, {1, 2});
        ASSERT_TRUE(r);
        EXPECT_TRUE(r->at(0).ok && r->at(1).ok) << "read " << i << " after the back-off";
    }
}

TEST(BusController, ALateReplyIsNeverTakenForTheNextTransaction)
{
    // Replies delayed to just before and past the timeout, up to the drain's idle time past
    // it (the guarantee; a reply later than that is indistinguishable from the next one when
    // it has the same ID and length); servo 2 answers 0.5 ms after servo 1 (return delay). Sync reads of the positions alternate with reads of the model
    // number, which have the same length: a late position frame taken for the model's reply,
    // or the other way round, would be a wrong value.
    // No grace: every late reply must be dealt with by the drain and the checks.
    BusOptions o;
    o.lateReplyGrace = 0;
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    struct
    {
        SimTransport &sim;
        BusController bus;
        sim::SimulatedHand &hand() { return *sim.simulator(); }
    } b{sim, BusController(sim, o)};
    b.hand().servo(1).write(RegReturnDelay, QByteArray(1, char(250)), b.sim.now());
    const int true1 = b.hand().servo(0).regWord(RegPresentPosition);
    const int true2 = b.hand().servo(1).regWord(RegPresentPosition);
    int values = 0;
    for (double delay = o.timeout - 0.001; delay < o.timeout + o.drainTime; delay += 0.00005) {
        b.hand().faults().extraDelay = delay;
        auto r = b.bus.syncRead(kFeedbackAddress, 2, {1, 2});
        ASSERT_TRUE(r);
        for (const SyncReadItem &item : *r) {
            if (!item.ok)
                continue;
            ++values;
            EXPECT_EQ(wordAt(item.data, 0), item.id == 1 ? true1 : true2) << "delay " << delay;
        }
        for (int id : {1, 2}) {
            if (auto model = b.bus.read(id, RegModelLow, 2)) {
                ++values;
                EXPECT_EQ(wordAt(*model, 0), 6410) << "servo " << id << ", delay " << delay;
            }
        }
    }
    EXPECT_GT(values, 20); // the replies before the timeout came
    EXPECT_GT(b.bus.counters().drainedBytes, 0u);
}

TEST(BusController, ALongReadAtALowBaudRateWaitsItsWireTimeOnTopOfTheTimeout)
{
    // At 38 400 baud a 64-register read's request and reply take 78 bytes × 260 µs = 20 ms on
    // the wire, four times the 5 ms timeout: the servo answers in time, the bytes are just slow.
    Bench b;
    b.hand().servo(0).write(RegBaudRate, QByteArray(1, 7), b.wire.now());
    b.hand().servo(1).write(RegBaudRate, QByteArray(1, 7), b.wire.now());
    ASSERT_TRUE(b.wire.setBaud(38400));
    ASSERT_EQ(b.wire.baud(), 38400);
    const double start = b.wire.now();
    auto table = b.bus.read(1, 0, 64);
    ASSERT_TRUE(table) << table.errorString().toStdString();
    EXPECT_EQ(table->size(), 64);
    EXPECT_EQ(b.bus.counters().timeouts, 0u);
    // A servo that does not answer still times out after the timeout plus that wire time only.
    auto silent = b.bus.read(9, 0, 64);
    EXPECT_FALSE(silent);
    const double wire = 78 * 10 / 38400.0;
    EXPECT_LT(b.wire.now() - start, 2 * wire + 4 * (b.bus.options().timeout + wire)); // retries included
}
