// SPDX-License-Identifier: GPL-3.0-or-later
// Configuration backups against the simulated hand on a virtual clock: the file format, the
// diff, and the restore through the bus controller, with an ID and a baud change and a fault
// part-way.
#include "dextra/sim/simtransport.h"
#include "dextra/bus/configbackup.h"
#include "dextra/bus/configrestore.h"
#include "dextra/bus/stsprotocol.h"
#include "wrappedtransport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <functional>

using namespace dextra;
using namespace dextra::sts;

namespace {

const Register &reg(const char *name)
{
    const Register *r = findRegister(QString::fromLatin1(name));
    EXPECT_TRUE(r) << name;
    return *r;
}

/// Swallows WRITE packets to `address` (the servo never sees them, so no ack comes), and
/// the first `swallowLocks` lock-closing writes after the first one swallowed.
class SwallowingTransport : public WrappedTransport
{
public:
    using WrappedTransport::WrappedTransport;
    Status write(const QByteArray &b) override
    {
        const bool isWrite = b.size() > 6 && std::uint8_t(b[4]) == std::uint8_t(Instruction::Write);
        if (isWrite && std::uint8_t(b[5]) == address) {
            ++swallowed;
            return Ok{};
        }
        if (isWrite && swallowed > 0 && std::uint8_t(b[5]) == RegLock && b[6] == 1 && swallowLocks > 0) {
            --swallowLocks;
            ++swallowed;
            return Ok{};
        }
        return m_inner.write(b);
    }
    int address = -1;
    int swallowLocks = 0;
    int swallowed = 0;
};

struct Bench
{
    SimTransport sim;
    SwallowingTransport wire{sim};
    BusController bus{wire};
    Bench() { EXPECT_TRUE(wire.open()); }
    sim::SimulatedHand &hand() { return *sim.simulator(); }
    ConfigBackup backup()
    {
        auto b = readConfigBackup(bus, {1, 2}, QStringLiteral("sim"));
        EXPECT_TRUE(b) << b.errorString().toStdString();
        return b ? *b : ConfigBackup{};
    }
    void set(int id, const char *name, int value)
    {
        const Status s = bus.writeRegister(id, reg(name), value);
        ASSERT_TRUE(s) << s.errorString().toStdString();
    }
};

std::vector<std::string> differingNames(const std::vector<RegisterDifference> &diff)
{
    std::vector<std::string> names;
    for (const RegisterDifference &d : diff)
        names.push_back(std::to_string(d.id) + ":" + d.reg->name);
    return names;
}

std::vector<std::string> writtenNames(const RestoreReport &r)
{
    std::vector<std::string> names;
    for (const RestoredRegister &w : r.written)
        names.push_back(std::to_string(w.liveId) + ":" + w.reg->name);
    return names;
}

} // namespace

TEST(ConfigBackup, HoldsEveryRegisterOfEveryServoAsTheServoReportsIt)
{
    Bench b;
    b.set(1, "max_temperature", 64);
    b.set(2, "position_offset", -300);
    const ConfigBackup backup = b.backup();
    ASSERT_EQ(backup.servos.size(), 2u);
    EXPECT_TRUE(backup.date.endsWith(QLatin1Char('Z')));
    for (int motor = 0; motor < 2; ++motor) {
        const ServoBackup &s = backup.servos[std::size_t(motor)];
        EXPECT_EQ(s.id, motor + 1);
        EXPECT_EQ(s.model, kSt3025Model);
        EXPECT_EQ(s.firmwareMajor, 3);
        EXPECT_EQ(s.firmwareMinor, 20);
        ASSERT_EQ(s.registers.size(), controlTable().size());
        const sim::SimServo &servo = b.hand().servo(motor);
        for (const BackedUpRegister &r : s.registers) {
            if (r.reg->area == Area::Ram && !r.reg->writable())
                continue; // measurements move on
            const int raw = r.reg->size == 2 ? servo.regWord(r.reg->address) : servo.reg(r.reg->address);
            EXPECT_EQ(r.value, r.reg->decode(std::uint16_t(raw))) << r.reg->name;
        }
    }
    EXPECT_EQ(backup.servos[0].value(RegMaxTemperature), 64);
    EXPECT_EQ(backup.servos[1].value(RegOffset), -300);
}

TEST(ConfigBackup, FileRoundTripsAndIsWrittenAtomically)
{
    Bench b;
    b.set(2, "position_offset", -1022);
    const ConfigBackup backup = b.backup();
    const QByteArray bytes = serializeConfigBackup(backup);
    auto parsed = parseConfigBackup(bytes);
    ASSERT_TRUE(parsed) << parsed.errorString().toStdString();
    EXPECT_EQ(*parsed, backup);
    EXPECT_EQ(serializeConfigBackup(*parsed), bytes);
    const QJsonObject root = QJsonDocument::fromJson(bytes).object();
    EXPECT_EQ(root.value(QStringLiteral("format")).toString(), QLatin1String(kConfigBackupFormatName));
    EXPECT_EQ(root.value(QStringLiteral("version")).toInt(), 1);
    const QJsonObject first = root.value(QStringLiteral("servos")).toArray().at(0).toObject();
    EXPECT_EQ(first.value(QStringLiteral("firmware")).toString(), QStringLiteral("3.20"));
    EXPECT_EQ(first.value(QStringLiteral("registers")).toArray().at(4).toObject().value(QStringLiteral("name")).toString(),
              QStringLiteral("id"));

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("hand.backup.json"));
    ASSERT_TRUE(saveConfigBackup(backup, path));
    auto loaded = loadConfigBackup(path);
    ASSERT_TRUE(loaded) << loaded.errorString().toStdString();
    EXPECT_EQ(*loaded, backup);
    // A directory that does not exist: an error naming it, and nothing half-written.
    const QString bad = dir.filePath(QStringLiteral("missing/hand.backup.json"));
    const Status s = saveConfigBackup(backup, bad);
    ASSERT_FALSE(s);
    EXPECT_TRUE(s.errorString().contains(QStringLiteral("missing"))) << s.errorString().toStdString();
    EXPECT_FALSE(QFile::exists(bad));
}

TEST(ConfigBackup, DamagedFilesAreRefusedNamingFieldValueAndLimit)
{
    Bench b;
    const QByteArray good = serializeConfigBackup(b.backup());
    const QJsonObject root = QJsonDocument::fromJson(good).object();
    const auto mutated = [&](const std::function<void(QJsonObject &)> &change) {
        QJsonObject r = root;
        change(r);
        return QJsonDocument(r).toJson();
    };
    const auto onRegisters = [&](const std::function<void(QJsonArray &)> &change) {
        return mutated([&](QJsonObject &r) {
            QJsonArray servos = r.value(QStringLiteral("servos")).toArray();
            QJsonObject s = servos[0].toObject();
            QJsonArray regs = s.value(QStringLiteral("registers")).toArray();
            change(regs);
            s.insert(QStringLiteral("registers"), regs);
            servos[0] = s;
            r.insert(QStringLiteral("servos"), servos);
        });
    };
    const auto onRegister = [&](int index, const char *key, const QJsonValue &v) {
        return onRegisters([&](QJsonArray &regs) {
            QJsonObject entry = regs[index].toObject();
            if (v.isUndefined())
                entry.remove(QLatin1String(key));
            else
                entry.insert(QLatin1String(key), v);
            regs[index] = entry;
        });
    };
    const auto onServo = [&](const char *key, const QJsonValue &v) {
        return mutated([&](QJsonObject &r) {
            QJsonArray servos = r.value(QStringLiteral("servos")).toArray();
            QJsonObject s = servos[1].toObject();
            s.insert(QLatin1String(key), v);
            servos[1] = s;
            r.insert(QStringLiteral("servos"), servos);
        });
    };
    struct Case
    {
        QByteArray json;
        std::vector<const char *> says;
    };
    const std::vector<Case> cases = {
        {good.left(good.size() / 2), {"not JSON"}},
        {QByteArray("[]"), {"document", "an object"}},
        {mutated([](QJsonObject &r) { r.insert(QStringLiteral("format"), QStringLiteral("dextra-design")); }),
         {"format", "dextra-servo-backup", "dextra-design"}},
        {mutated([](QJsonObject &r) { r.insert(QStringLiteral("version"), 2); }), {"version", "2", "1"}},
        {mutated([](QJsonObject &r) { r.insert(QStringLiteral("version"), 1.5); }), {"version", "1.5", "integer"}},
        {mutated([](QJsonObject &r) { r.insert(QStringLiteral("date"), QStringLiteral("yesterday")); }), {"date", "yesterday"}},
        {mutated([](QJsonObject &r) { r.remove(QStringLiteral("servos")); }), {"servos", "missing"}},
        {mutated([](QJsonObject &r) { r.insert(QStringLiteral("servos"), QJsonArray()); }), {"servos", "empty"}},
        // Table order: 0 firmware_major, 1 firmware_minor, 2 model_low, 3 model_high, 4 id, …, 25 position_offset.
        {onRegister(4, "value", 300), {"servos[0].registers[4].value", "id", "300", "0…255"}},
        {onRegister(4, "value", 7), {"servos[0].id", "7", "1"}},
        {onRegister(25, "value", -5000), {"servos[0].registers[25].value", "position_offset", "-5000", "-2047…2047"}},
        {onRegister(2, "name", QStringLiteral("max_torque")), {"servos[0].registers[2].name", "model_low", "max_torque"}},
        {onRegister(3, "address", 2), {"servos[0].registers[3].address", "2", "no register"}},
        {onRegister(3, "address", 5), {"servos[0].registers[3].name", "id", "model_high"}},
        {onRegister(9, "value", QJsonValue(QJsonValue::Undefined)), {"servos[0].registers[9].value", "missing"}},
        {onRegister(9, "value", QJsonValue(QJsonValue::Null)), {"servos[0].registers[9].value", "integer", "null"}},
        {onRegister(9, "value", QStringLiteral("4095")), {"servos[0].registers[9].value", "integer", "4095"}},
        {onRegisters([](QJsonArray &regs) { regs.append(regs[0]); }), {"firmware_major (0)", "twice"}},
        {onRegisters([](QJsonArray &regs) { regs.removeAt(13); }), {"servos[0].registers", "max_torque (16)", "missing"}},
        {onServo("firmware", QStringLiteral("3.x")), {"servos[1].firmware", "3.x", "0…255"}},
        {onServo("model", 777), {"servos[1].model", "777", "6410"}},
        {onServo("id", 1), {"servos[1].id", "2", "1"}},
    };
    for (const Case &c : cases) {
        auto r = parseConfigBackup(c.json);
        ASSERT_FALSE(r) << c.says[0];
        for (const char *part : c.says)
            EXPECT_TRUE(r.errorString().contains(QString::fromUtf8(part))) << r.errorString().toStdString() << " lacks " << part;
        EXPECT_FALSE(r.errorString().contains(QLatin1Char('\n')));
    }
}

TEST(ConfigBackup, DiffShowsChangedRegistersAndARestoreEmptiesIt)
{
    Bench b;
    const ConfigBackup before = b.backup();
    b.set(1, "max_temperature", 60);
    b.set(1, "p_coefficient", 40);
    b.set(2, "return_delay", 10);
    b.set(2, "goal_speed", 500);
    auto live = b.backup();
    EXPECT_EQ(differingNames(diffConfigBackups(before, live)),
              (std::vector<std::string>{"1:max_temperature", "1:p_coefficient", "2:return_delay", "2:goal_speed"}));
    const std::vector<RegisterDifference> d = diffConfigBackups(before, live);
    EXPECT_EQ(d[0].left, 70);
    EXPECT_EQ(d[0].right, 60);

    // --only: just the one register.
    RestoreOptions only;
    only.only = {QStringLiteral("max_temperature")};
    RestoreReport r = restoreConfigBackup(b.bus, before, only);
    ASSERT_TRUE(r.ok) << r.summary().toStdString();
    EXPECT_EQ(writtenNames(r), (std::vector<std::string>{"1:max_temperature"}));
    EXPECT_EQ(differingNames(diffConfigBackups(before, b.backup())),
              (std::vector<std::string>{"1:p_coefficient", "2:return_delay", "2:goal_speed"}));

    // A selection per servo (the GUI's ticked rows): servo 2's return_delay, nothing of servo 1.
    RestoreOptions ticked;
    ticked.selection = {{2, {QStringLiteral("return_delay")}}};
    r = restoreConfigBackup(b.bus, before, ticked);
    ASSERT_TRUE(r.ok) << r.summary().toStdString();
    EXPECT_EQ(writtenNames(r), (std::vector<std::string>{"2:return_delay"}));
    EXPECT_FALSE(r.eepromLocked.count(1));
    b.set(2, "return_delay", 10);

    int lastDone = 0, lastTotal = 0;
    RestoreOptions all;
    all.progress = [&](int done, int total) {
        EXPECT_GT(done, lastDone);
        lastDone = done;
        lastTotal = total;
    };
    r = restoreConfigBackup(b.bus, before, all);
    ASSERT_TRUE(r.ok) << r.summary().toStdString();
    EXPECT_EQ(writtenNames(r), (std::vector<std::string>{"1:p_coefficient", "2:return_delay", "2:goal_speed"}));
    EXPECT_EQ(r.written[1].before, 10);
    EXPECT_EQ(r.written[1].value, 0);
    EXPECT_EQ(lastDone, lastTotal);
    EXPECT_GT(lastTotal, 50);
    EXPECT_TRUE(r.eepromLocked.at(1) && r.eepromLocked.at(2));
    EXPECT_TRUE(diffConfigBackups(before, b.backup()).empty());
    // The EEPROM writes persisted: they were made unlocked and the lock closed after.
    b.hand().servo(0).powerCycle();
    b.hand().servo(1).powerCycle();
    EXPECT_EQ(b.hand().servo(0).reg(RegMaxTemperature), 70);
    EXPECT_EQ(b.hand().servo(0).reg(RegPGain), 32);
    EXPECT_EQ(b.hand().servo(1).reg(RegReturnDelay), 0);
    EXPECT_EQ(b.hand().servo(1).reg(RegLock), 1);
    // Nothing left to do: nothing is written.
    r = restoreConfigBackup(b.bus, before, {});
    EXPECT_TRUE(r.ok);
    EXPECT_TRUE(r.written.empty());
}

TEST(ConfigBackup, RestoreChangesIdAndBaudLastAndTheLinkSurvives)
{
    Bench b;
    const ConfigBackup before = b.backup();
    // The servos were renumbered and moved to 500 kbaud since the backup.
    ASSERT_TRUE(b.bus.changeId(1, 3));
    ASSERT_TRUE(b.bus.changeBaud(3, 1)); // the link follows servo 3 to 500 kbaud
    ASSERT_TRUE(b.wire.setBaud(1000000));
    ASSERT_TRUE(b.bus.changeBaud(2, 1));
    b.set(3, "max_temperature", 55);
    ASSERT_TRUE(b.bus.ping(3) && b.bus.ping(2));

    RestoreOptions o;
    o.liveIds = {{1, 3}};
    o.linkBaud = 500000;
    const RestoreReport r = restoreConfigBackup(b.bus, before, o);
    ASSERT_TRUE(r.ok) << r.summary().toStdString();
    EXPECT_EQ(writtenNames(r), (std::vector<std::string>{"3:max_temperature", "3:id", "1:baud_rate", "2:baud_rate"}));
    EXPECT_EQ(r.linkBaud, 1000000);
    EXPECT_TRUE(r.eepromLocked.at(1) && r.eepromLocked.at(2));
    EXPECT_FALSE(r.eepromLocked.count(3));
    // Both answer at their old ID and 1 Mbaud, and hold what the backup holds.
    EXPECT_TRUE(b.bus.ping(1));
    EXPECT_TRUE(b.bus.ping(2));
    EXPECT_FALSE(b.bus.ping(3));
    EXPECT_TRUE(diffConfigBackups(before, b.backup()).empty());
    EXPECT_TRUE(r.summary().contains(QStringLiteral("1000000"))) << r.summary().toStdString();
}

TEST(ConfigBackup, ARestoreFailingPartWaySaysWhatWasWrittenAndLeavesEepromLocked)
{
    Bench b;
    const ConfigBackup before = b.backup();
    b.set(1, "return_delay", 20);
    b.set(1, "max_temperature", 60);
    b.set(1, "p_coefficient", 40);
    // max_temperature's write never reaches the servo, nor do the three lock attempts after it
    // (the write and its retries): the restore must close the lock itself.
    b.wire.address = RegMaxTemperature;
    b.wire.swallowLocks = 3;
    const RestoreReport r = restoreConfigBackup(b.bus, before, {});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(writtenNames(r), (std::vector<std::string>{"1:return_delay"}));
    EXPECT_TRUE(r.error.contains(QStringLiteral("max_temperature"))) << r.error.toStdString();
    EXPECT_EQ(b.wire.swallowLocks, 0);
    EXPECT_TRUE(r.eepromLocked.at(1));
    EXPECT_EQ(b.hand().servo(0).reg(RegLock), 1);
    const QString summary = r.summary();
    EXPECT_TRUE(summary.contains(QStringLiteral("return_delay 20→0"))) << summary.toStdString();
    EXPECT_TRUE(summary.contains(QStringLiteral("EEPROM locked"))) << summary.toStdString();
    // Stopped there: p_coefficient and servo 2 were not touched.
    EXPECT_EQ(b.hand().servo(0).reg(RegPGain), 40);
    EXPECT_EQ(b.hand().servo(0).reg(RegReturnDelay), 0);
    EXPECT_EQ(b.hand().servo(0).reg(RegMaxTemperature), 60);
}

TEST(ConfigBackup, RestoreGoesThroughTheCalibrationGuard)
{
    Bench b;
    const ConfigBackup before = b.backup();
    b.set(1, "position_offset", 100);
    MotorCalibration m1 = MotorCalibration::defaultFor(0);
    m1.minStep = 1900;
    m1.maxStep = 2300;
    b.bus.setCalibrations({m1});
    // The offset goes back from 100 to 0: the same shaft position reads 100 steps higher,
    // so the soft limits move with it.
    RestoreReport r = restoreConfigBackup(b.bus, before, {});
    ASSERT_TRUE(r.ok) << r.summary().toStdString();
    const std::vector<CalibrationCarried> carried = b.bus.takeCarriedCalibrations();
    ASSERT_EQ(carried.size(), 1u);
    EXPECT_EQ(carried[0].calibration.minStep, 2000);
    EXPECT_EQ(carried[0].calibration.maxStep, 2400);
    // A mode that makes goals no positions is refused under the active calibration, before
    // anything reaches the servo.
    ConfigBackup wheel = before;
    for (BackedUpRegister &reg : wheel.servos[0].registers)
        if (reg.reg->address == RegMode)
            reg.value = ModeWheel;
    r = restoreConfigBackup(b.bus, wheel, {});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.error.contains(QStringLiteral("operating_mode"))) << r.error.toStdString();
    EXPECT_EQ(b.hand().servo(0).reg(RegMode), ModePosition);
    EXPECT_TRUE(r.eepromLocked.at(1));
}

TEST(ConfigBackup, RestoreOptionsAreCheckedBeforeTheBus)
{
    Bench b;
    const ConfigBackup before = b.backup();
    const auto refused = [&](RestoreOptions o, const char *says) {
        const RestoreReport r = restoreConfigBackup(b.bus, before, o);
        EXPECT_FALSE(r.ok);
        EXPECT_TRUE(r.error.contains(QString::fromUtf8(says))) << r.error.toStdString();
        EXPECT_TRUE(r.written.empty());
    };
    RestoreOptions o;
    o.only = {QStringLiteral("torque_enable")};
    refused(o, "torque_enable (40)");
    o.only = {QStringLiteral("present_position")};
    refused(o, "read-only");
    o.only = {QStringLiteral("no_such")};
    refused(o, "no_such");
    o = {};
    o.ids = {5};
    refused(o, "servo 5");
    o = {};
    o.liveIds = {{1, 2}};
    refused(o, "two servos");
    o = {};
    o.linkBaud = 1234;
    refused(o, "1234");
    // A servo that does not answer: said with the rate, nothing written.
    o = {};
    o.liveIds = {{1, 9}};
    refused(o, "servo 9");
}
