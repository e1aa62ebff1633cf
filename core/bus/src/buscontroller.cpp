// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/buscontroller.h"

#include "calibrationtracker.h"
#include "feedbackcheck.h"
#include "safetygate.h"
#include "transactor.h"

#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace dextra {

using namespace dextra::sts;

namespace {

/// While alive, the gate lets the writes pass that carry a calibration along (ID, offset,
/// midpoint): the controller moves the calibration with them.
class CarryScope
{
public:
    explicit CarryScope(detail::SafetyGate &gate) : m_gate(gate) { m_gate.setCarrying(true); }
    ~CarryScope() { m_gate.setCarrying(false); }
    CarryScope(const CarryScope &) = delete;
    CarryScope &operator=(const CarryScope &) = delete;

private:
    detail::SafetyGate &m_gate;
};

} // namespace

BusController::BusController(Transport &transport, BusOptions options)
    : m_transport(transport)
    , m_options(options)
    , m_calibrations(std::make_unique<detail::CalibrationTracker>())
    , m_gate(std::make_unique<detail::SafetyGate>(*m_calibrations))
    , m_link(std::make_unique<detail::Transactor>(transport, m_options, *m_gate))
{
}

BusController::~BusController() = default;

void BusController::setCalibrations(const std::vector<MotorCalibration> &calibrations)
{
    m_calibrations->set(calibrations);
}

std::optional<MotorCalibration> BusController::calibration(int id) const
{
    return m_calibrations->get(id);
}

bool BusController::calibrationActive(int id) const
{
    return m_calibrations->active(id);
}

std::vector<CalibrationCarried> BusController::takeCarriedCalibrations()
{
    return m_calibrations->takeCarried();
}

Status BusController::checkGoal(int id, int step) const
{
    return m_gate->checkGoal(id, step);
}

bool BusController::emergencyStopped() const
{
    return m_gate->stopped();
}

void BusController::clearEmergencyStop()
{
    m_gate->clearStop();
}

const BusCounters &BusController::counters() const
{
    return m_link->counters();
}

void BusController::resetCounters()
{
    m_link->resetCounters();
}

const std::vector<int> &BusController::knownIds() const
{
    return m_link->knownIds();
}

bool BusController::linkLost() const
{
    return m_link->linkLost();
}

Result<std::vector<SyncReadItem>> BusController::syncRead(int address, int length, const std::vector<int> &ids)
{
    return m_link->syncRead(address, length, ids);
}

void BusController::refuse()
{
    ++m_link->counters().refused;
}

Status BusController::ping(int id)
{
    auto r = m_link->request(pingPacket(std::uint8_t(id)), id, 0);
    if (!r)
        return r.error();
    return Ok{};
}

Result<QByteArray> BusController::read(int id, int address, int length)
{
    if (id < 0 || id > kMaxId)
        return Error{QCoreApplication::translate("dextra", "id: %1 outside 0…253").arg(id)};
    if (length < 1 || length > 128 || address < 0 || address + length > 256)
        return Error{QCoreApplication::translate("dextra", "read of %1 bytes at %2: outside the control table").arg(length).arg(address)};
    auto r = m_link->request(readPacket(std::uint8_t(id), std::uint8_t(address), std::uint8_t(length)), id, length);
    if (!r)
        return r.error();
    if (auto why = FeedbackCheck::outOfRange(address, r->params)) {
        m_link->noteImplausible();
        return Error{QCoreApplication::translate("dextra", "servo %1 reported %2").arg(id).arg(*why)};
    }
    if (!m_link->acceptFeedback(id, address, r->params))
        return Error{QCoreApplication::translate("dextra", "servo %1: on a noisy bus its reply disagreed with the previous one; "
                                                           "not taken").arg(id)};
    return r->params;
}

Status BusController::write(int id, int address, const QByteArray &data, bool expectAck, double timeout)
{
    const QByteArray packet = writePacket(std::uint8_t(id), std::uint8_t(address), data);
    if (id == kBroadcastId || !expectAck) {
        auto r = m_link->exchange(packet, {}, 0, timeout);
        if (!r)
            return r.error();
        return Ok{};
    }
    auto r = m_link->request(packet, id, 0, timeout);
    if (!r)
        return r.error();
    return Ok{};
}

Status BusController::regWrite(int id, int address, const QByteArray &data)
{
    const QByteArray packet = regWritePacket(std::uint8_t(id), std::uint8_t(address), data);
    if (id == kBroadcastId) {
        auto r = m_link->exchange(packet, {}, 0, 0);
        return r ? Status(Ok{}) : Status(r.error());
    }
    auto r = m_link->request(packet, id, 0);
    return r ? Status(Ok{}) : Status(r.error());
}

Status BusController::action()
{
    auto r = m_link->exchange(actionPacket(), {}, 0, 0);
    return r ? Status(Ok{}) : Status(r.error());
}

Status BusController::syncWrite(int address, int length, const std::vector<std::pair<std::uint8_t, QByteArray>> &records)
{
    const QByteArray packet = syncWritePacket(std::uint8_t(address), std::uint8_t(length), records);
    if (packet.isEmpty())
        return Error{QCoreApplication::translate("dextra", "sync write: every record must hold %1 bytes and the frame ≤ 250").arg(length)};
    auto r = m_link->exchange(packet, {}, 0, 0);
    return r ? Status(Ok{}) : Status(r.error());
}

Result<ServoInfo> BusController::identify(int id)
{
    if (Status s = ping(id); !s)
        return s.error();
    auto model = read(id, RegModelLow, 2);
    if (!model)
        return model.error();
    auto fw = read(id, RegFirmwareMajor, 2);
    if (!fw)
        return fw.error();
    ServoInfo info;
    info.id = id;
    info.model = wordAt(*model, 0);
    info.firmwareMajor = std::uint8_t(fw->at(0));
    info.firmwareMinor = std::uint8_t(fw->at(1));
    return info;
}

std::vector<ServoInfo> BusController::scan(int first, int last, double timeout)
{
    std::vector<ServoInfo> found;
    // What answers now replaces what answered before in the range scanned.
    m_link->forgetIds(first, last);
    for (int id = std::max(0, first); id <= std::min(last, int(kMaxId)); ++id) {
        auto r = m_link->exchange(pingPacket(std::uint8_t(id)), {id}, 0, timeout, true);
        if (!r)
            break; // the link is gone
        if (!r.value()[0])
            continue;
        if (auto info = identify(id))
            found.push_back(*info);
    }
    return found;
}

Result<int> BusController::readRegister(int id, const Register &reg)
{
    auto r = read(id, reg.address, reg.size);
    if (!r)
        return r.error();
    const std::uint16_t raw = reg.size == 2 ? wordAt(*r, 0) : std::uint8_t(r->at(0));
    return reg.decode(raw);
}

Status BusController::writeRegister(int id, const Register &reg, int value)
{
    if (auto why = checkWrite(reg, value))
        return Error{*why};
    if (reg.address == RegId)
        return changeId(id, value);
    if (reg.address == RegBaudRate) {
        auto b = changeBaud(id, value);
        return b ? Status(Ok{}) : Status(b.error());
    }
    const auto raw = reg.encode(value);
    if (!raw)
        return Error{QCoreApplication::translate("dextra", "%1: %2 cannot be encoded").arg(QLatin1String(reg.name)).arg(value)};
    const QByteArray bytes = reg.size == 2 ? word(*raw) : QByteArray(1, char(*raw));
    if (auto why = m_gate->mappingChange(id, reg.address, bytes); why && reg.address != RegOffset)
        return Error{*why}; // before the EEPROM unlock: nothing is written
    if (reg.area == Area::Ram)
        return write(id, reg.address, bytes);
    if (reg.address == RegOffset && calibrationActive(id))
        return writeOffset(id, reg, value);
    // EEPROM: write only when it differs (wear), unlock → write → lock, then read back.
    auto current = readRegister(id, reg);
    if (!current)
        return current.error();
    if (*current == value)
        return Ok{};
    return writeEeprom(id, reg, bytes, value);
}

Status BusController::angleLimitsFit(int id, const MotorCalibration &shifted)
{
    for (const int reg : {int(RegMinAngle), int(RegMaxAngle)}) {
        auto value = readRegister(id, *findRegister(reg));
        if (!value)
            return value.error();
        if (detail::angleLimitClamps(reg, *value, shifted))
            return Error{QCoreApplication::translate("dextra", "servo %1: after the offset change its %2 (%3) would clamp goals "
                                                               "inside its soft limits %4…%5 to it; refused")
                             .arg(id).arg(QLatin1String(findRegister(reg)->name)).arg(*value).arg(shifted.minStep).arg(shifted.maxStep)};
    }
    return Ok{};
}

void BusController::followOffset(int id, int before, const QString &why)
{
    auto after = readRegister(id, *findRegister(RegOffset));
    if (after && *after == before)
        return;
    m_calibrations->followOffset(id, after ? m_calibrations->shifted(id, *after - before) : Result<MotorCalibration>(after.error()),
                                 why);
}

void BusController::followId(int oldId, int newId)
{
    if (m_calibrations->followId(oldId, newId))
        m_gate->followId(oldId, newId);
}

Status BusController::writeOffset(int id, const Register &reg, int value)
{
    auto current = readRegister(id, reg);
    if (!current)
        return current.error();
    if (*current == value)
        return Ok{};
    auto shifted = m_calibrations->shifted(id, value - *current);
    if (!shifted)
        return shifted.error();
    if (Status s = angleLimitsFit(id, *shifted); !s)
        return s;
    // With torque on the servo would at once drive to its goal in the new frame (torque off
    // before the offset changes, docs/protocol.md §5.1); torque-on afterwards starts from the
    // present position.
    if (Status s = setTorque(id, false); !s)
        return s;
    Status written = Ok{};
    {
        const CarryScope carrying(*m_gate);
        written = writeEeprom(id, reg, word(*reg.encode(value)), value);
    }
    followOffset(id, *current,
                 QCoreApplication::translate("dextra", "position_offset (31) of servo %1 changed from %2 to %3")
                     .arg(id).arg(*current).arg(value));
    return written;
}

BusController::EepromOutcome BusController::withEepromUnlocked(int id, int lockId, const std::function<Status()> &change)
{
    EepromOutcome out;
    out.unlocked = write(id, RegLock, QByteArray(1, 0), true, m_options.slowTimeout);
    if (!out.unlocked)
        return out;
    out.written = change();
    // Locked even when the change failed: the EEPROM must not stay open where the bus answers.
    out.locked = lockEeprom(lockId);
    return out;
}

Status BusController::lockEeprom(int id)
{
    return write(id, RegLock, QByteArray(1, 1), true, m_options.slowTimeout);
}

Status BusController::writeEeprom(int id, const Register &reg, const QByteArray &bytes, int value)
{
    const EepromOutcome o = withEepromUnlocked(id, id, [&] { return write(id, reg.address, bytes, true, m_options.slowTimeout); });
    if (!o.unlocked)
        return o.unlocked;
    if (!o.written)
        return o.written;
    if (!o.locked)
        return Error{QCoreApplication::translate("dextra", "servo %1: %2 written but the EEPROM lock failed: %3")
                         .arg(id).arg(QLatin1String(reg.name)).arg(o.locked.errorString())};
    return verifyRegister(id, reg, value);
}

Status BusController::verifyRegister(int id, const Register &reg, int value)
{
    auto back = readRegister(id, reg);
    if (!back)
        return back.error();
    if (*back != value)
        return Error{QCoreApplication::translate("dextra", "servo %1: %2 reads back %3 after writing %4")
                         .arg(id).arg(QLatin1String(reg.name)).arg(*back).arg(value)};
    return Ok{};
}

Result<bool> BusController::changeBaud(int id, int index)
{
    const int baud = baudForIndex(index);
    if (baud <= 0)
        return Error{QCoreApplication::translate("dextra", "baud index: %1 outside 0…7").arg(index)};
    const Register *reg = findRegister(RegBaudRate);
    auto current = readRegister(id, *reg);
    if (!current)
        return current.error();
    if (*current == index)
        return false;
    // The ack may already come at the new rate, or not at all: the lock tells.
    const EepromOutcome o = withEepromUnlocked(id, id, [&] {
        (void)write(id, RegBaudRate, QByteArray(1, char(index)), true, m_options.slowTimeout);
        return Status(Ok{});
    });
    if (!o.unlocked)
        return o.unlocked.error();
    Status locked = o.locked;
    bool switched = false;
    if (!locked) {
        if (Status s = m_transport.setBaud(baud); !s)
            return Error{QCoreApplication::translate("dextra", "servo %1 switched to %2 baud, but the link cannot follow: %3")
                             .arg(id).arg(baud).arg(s.errorString())};
        switched = true;
        locked = lockEeprom(id);
        if (!locked)
            return Error{QCoreApplication::translate("dextra", "servo %1 answers neither at the old rate nor at %2 baud "
                                                               "after the baud change: scan with every baud rate")
                             .arg(id).arg(baud)};
    }
    if (Status s = verifyRegister(id, *reg, index); !s)
        return s.error();
    return switched;
}

Status BusController::setGoal(int id, int step, int speed, int acceleration)
{
    if (Status s = checkGoal(id, step); !s) {
        refuse();
        return s;
    }
    const auto record = posExRecord(step, speed, acceleration);
    if (!record)
        return Error{QCoreApplication::translate("dextra", "speed %1 (0…32767) or acceleration %2 (0…254) out of range").arg(speed).arg(acceleration)};
    Status s = write(id, RegAcceleration, *record);
    if (!s && !m_link->linkLost())
        failSafe();
    return s;
}

Status BusController::setGoals(const std::vector<GoalCommand> &goals, int speed, int acceleration)
{
    std::vector<std::pair<std::uint8_t, QByteArray>> records;
    for (const GoalCommand &g : goals) {
        if (Status s = checkGoal(g.id, g.step); !s) {
            refuse();
            return s;
        }
        const auto record = posExRecord(g.step, speed, acceleration);
        if (!record)
            return Error{QCoreApplication::translate("dextra", "speed %1 or acceleration %2 out of range").arg(speed).arg(acceleration)};
        records.emplace_back(std::uint8_t(g.id), *record);
    }
    return syncWrite(RegAcceleration, 7, records);
}

Status BusController::setTorque(int id, bool on)
{
    if (!on)
        return write(id, RegTorqueEnable, QByteArray(1, 0));
    if (m_gate->stopped()) {
        refuse();
        return Error{QCoreApplication::translate("dextra", "torque on for servo %1 refused: emergency stop is active").arg(id)};
    }
    // Safe start: the goal register may hold anything (0 after power-up); make it the
    // present position so torque-on does not move the arm.
    auto pos = read(id, RegPresentPosition, 2);
    if (!pos)
        return pos.error();
    const int present = decodeSignMagnitude(wordAt(*pos, 0), kPositionSignBit);
    if (Status s = checkGoal(id, present); !s) {
        refuse();
        return Error{QCoreApplication::translate("dextra", "torque on refused: servo %1 is at step %2, %3")
                         .arg(id).arg(present).arg(s.errorString())};
    }
    if (Status s = write(id, RegGoalPosition, word(std::uint16_t(present))); !s)
        return s;
    return write(id, RegTorqueEnable, QByteArray(1, 1));
}

Result<bool> BusController::torqueEnabled(int id)
{
    auto r = read(id, RegTorqueEnable, 1);
    if (!r)
        return r.error();
    return r->at(0) == 1;
}

Result<HeldGoal> BusController::heldGoal(int id)
{
    // Torque enable (40) through present position (56–57) in one read.
    constexpr int length = RegPresentPosition + 2 - RegTorqueEnable;
    auto r = read(id, RegTorqueEnable, length);
    if (!r)
        return r.error();
    HeldGoal held;
    held.torqueOn = r->at(0) == 1;
    const int reg = held.torqueOn ? RegGoalPosition : RegPresentPosition;
    held.step = decodeSignMagnitude(wordAt(*r, reg - RegTorqueEnable), kPositionSignBit);
    return held;
}

Result<JogResult> BusController::jog(int id, int delta, int speed, int acceleration)
{
    auto held = heldGoal(id);
    if (!held)
        return Error{QCoreApplication::translate("dextra", "jog of servo %1 not sent: its goal could not be read (%2)")
                         .arg(id).arg(held.errorString())};
    const JogResult out{held->step, held->step + delta};
    // The emergency stop and the soft limits first: they say why more precisely.
    if (Status s = checkGoal(id, out.goal); !s) {
        refuse();
        return s.error();
    }
    if (!held->torqueOn) {
        refuse();
        return Error{QCoreApplication::translate("dextra", "jog of servo %1 not sent: torque is off, nothing would move; "
                                                           "switch torque on first")
                         .arg(id)};
    }
    if (Status s = setGoal(id, out.goal, speed, acceleration); !s)
        return s.error();
    return out;
}

Result<Feedback> BusController::feedback(int id)
{
    auto r = read(id, kFeedbackAddress, kFeedbackLength);
    if (!r)
        return r.error();
    const auto f = decodeFeedback(*r);
    if (!f)
        return Error{QCoreApplication::translate("dextra", "servo %1: short feedback block").arg(id)};
    return *f;
}

Status BusController::changeId(int oldId, int newId)
{
    if (newId < 0 || newId > kMaxId)
        return Error{QCoreApplication::translate("dextra", "id: %1 outside 0…253").arg(newId)};
    if (newId == oldId)
        return Ok{};
    if (auto clash = m_link->exchange(pingPacket(std::uint8_t(newId)), {newId}, 0, m_options.timeout); clash && clash.value()[0])
        return Error{QCoreApplication::translate("dextra", "id %1 is already used by another servo on the bus; refused").arg(newId)};
    // A servo that answered before may only be deaf now (another baud rate, a loose cable):
    // two servos on one ID would share one calibration.
    if (std::count(m_link->knownIds().begin(), m_link->knownIds().end(), newId) != 0)
        return Error{QCoreApplication::translate("dextra", "id %1 answered on this bus before and may only be silent now; "
                                                           "refused (scan again once it is gone)").arg(newId)};
    if (Status s = ping(oldId); !s)
        return s;
    // The ack comes from the old ID, after the EEPROM write; the lock goes to the new one.
    const EepromOutcome o = withEepromUnlocked(oldId, newId, [&] {
        const CarryScope carrying(*m_gate);
        return write(oldId, RegId, QByteArray(1, char(newId)), true, m_options.slowTimeout);
    });
    if (!o.unlocked)
        return o.unlocked;
    if (!o.written) {
        // Without the ack the servo may answer at either ID: it must not be left uncalibrated at the new one.
        if (ping(newId))
            followId(oldId, newId);
        return o.written;
    }
    followId(oldId, newId);
    if (!o.locked)
        return Error{QCoreApplication::translate("dextra", "servo now at id %1 did not confirm the EEPROM lock: %2").arg(newId).arg(o.locked.errorString())};
    m_link->forgetIds(oldId, oldId);
    return ping(newId);
}

Status BusController::calibrateMidpoint(int id)
{
    if (Status s = setTorque(id, false); !s)
        return s;
    // Wait until the shaft is still: two reads 100 ms apart within one step.
    int previous = -1;
    for (int attempt = 0; attempt < 20; ++attempt) {
        auto pos = read(id, RegPresentPosition, 2);
        if (!pos)
            return pos.error();
        const int p = wordAt(*pos, 0);
        if (previous >= 0 && std::abs(p - previous) <= 1)
            break;
        if (attempt == 19)
            return Error{QCoreApplication::translate("dextra", "servo %1 kept moving; hold it still for the calibration").arg(id)};
        previous = p;
        m_transport.waitUntil(m_transport.now() + 0.1);
    }
    // Under an active calibration the offset moves by (present − 2048), wrapped to ±2047 like
    // the servo does: the limits must still fit after the shift, or nothing is written.
    const bool calibrated = calibrationActive(id);
    int offsetBefore = 0;
    if (calibrated) {
        auto offset = readRegister(id, *findRegister(RegOffset));
        if (!offset)
            return offset.error();
        offsetBefore = *offset;
        const int wrapped = ((offsetBefore + previous - kCentreStep + 2047) % kStepsPerTurn + kStepsPerTurn) % kStepsPerTurn - 2047;
        auto shifted = m_calibrations->shifted(id, wrapped - offsetBefore);
        if (!shifted)
            return shifted.error();
        if (Status s = angleLimitsFit(id, *shifted); !s)
            return s;
    }
    const EepromOutcome o = withEepromUnlocked(id, id, [&] {
        const CarryScope carrying(*m_gate);
        return write(id, RegTorqueEnable, QByteArray(1, char(kTorqueCalibrate)), true, m_options.slowTimeout);
    });
    if (!o.unlocked)
        return o.unlocked;
    if (calibrated)
        followOffset(id, offsetBefore, QCoreApplication::translate("dextra", "servo %1: midpoint calibration").arg(id));
    if (!o.written)
        return o.written;
    if (!o.locked)
        return o.locked;
    auto pos = read(id, RegPresentPosition, 2);
    if (!pos)
        return pos.error();
    const int p = wordAt(*pos, 0);
    if (std::abs(p - kCentreStep) > 3)
        return Error{QCoreApplication::translate("dextra", "servo %1 reads %2 after midpoint calibration, expected 2048 ± 3").arg(id).arg(p)};
    return Ok{};
}

Status BusController::emergencyStop()
{
    m_gate->stop();
    const QByteArray off = writePacket(kBroadcastId, RegTorqueEnable, QByteArray(1, 0));
    // Broadcast twice (no reply to wait for), then confirm each known servo.
    for (int i = 0; i < 2; ++i)
        if (Status s = m_link->send(off); !s)
            return Error{QCoreApplication::translate("dextra", "emergency stop could not be sent: %1").arg(s.errorString())};
    QStringList unconfirmed;
    for (int id : m_link->knownIds()) {
        auto r = m_link->request(writePacket(std::uint8_t(id), RegTorqueEnable, QByteArray(1, 0)), id, 0);
        if (!r)
            unconfirmed << QString::number(id);
    }
    if (!unconfirmed.isEmpty())
        return Error{QCoreApplication::translate("dextra", "emergency stop sent; servo(s) %1 did not confirm torque off", nullptr, int(unconfirmed.size())).arg(unconfirmed.join(QStringLiteral(", ")))};
    return Ok{};
}

void BusController::failSafe()
{
    if (!m_options.torqueOffOnError || m_inFailSafe || m_link->linkLost())
        return;
    m_inFailSafe = true;
    const QByteArray off = writePacket(kBroadcastId, RegTorqueEnable, QByteArray(1, 0));
    for (int i = 0; i < 2; ++i)
        (void)m_link->send(off);
    m_inFailSafe = false;
}

void BusController::shutdown()
{
    if (m_transport.isOpen() && !m_link->linkLost()) {
        const QByteArray off = writePacket(kBroadcastId, RegTorqueEnable, QByteArray(1, 0));
        for (int i = 0; i < 2; ++i)
            (void)m_link->send(off);
        for (int id : m_link->knownIds())
            (void)m_link->exchange(writePacket(std::uint8_t(id), RegTorqueEnable, QByteArray(1, 0)), {id}, 0, m_options.timeout);
    }
    m_transport.close();
}

BusCounters BusCounters::since(const BusCounters &start) const
{
    BusCounters d;
    d.transactions = transactions - start.transactions;
    d.timeouts = timeouts - start.timeouts;
    d.scanSilent = scanSilent - start.scanSilent;
    d.drainedBytes = drainedBytes - start.drainedBytes;
    d.retries = retries - start.retries;
    d.stalls = stalls - start.stalls;
    d.lateReplies = lateReplies - start.lateReplies;
    d.wrongId = wrongId - start.wrongId;
    d.implausible = implausible - start.implausible;
    d.unconfirmed = unconfirmed - start.unconfirmed;
    d.stale = stale - start.stale;
    d.refused = refused - start.refused;
    d.servoErrors = servoErrors - start.servoErrors;
    const sts::ParserCounters &p = parser;
    const sts::ParserCounters &q = start.parser;
    d.parser = {p.bytes - q.bytes, p.packets - q.packets, p.garbageBytes - q.garbageBytes, p.badHeader - q.badHeader,
                p.badChecksum - q.badChecksum, p.badLength - q.badLength, p.overlap - q.overlap,
                p.echoBytes - q.echoBytes, p.echoMismatch - q.echoMismatch};
    return d;
}

} // namespace dextra
