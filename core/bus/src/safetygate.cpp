// SPDX-License-Identifier: GPL-3.0-or-later
#include "safetygate.h"

#include "dextra/bus/controltable.h"
#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>

namespace dextra::detail {

using namespace dextra::sts;

bool angleLimitClamps(int reg, int value, const MotorCalibration &c)
{
    return reg == RegMinAngle ? value > c.maxStep : (value < c.minStep && value != 0);
}

Status SafetyGate::checkGoal(int id, int step) const
{
    if (m_stopped)
        return Error{QCoreApplication::translate("dextra", "goal %1 for servo %2 refused: emergency stop is active").arg(step).arg(id)};
    if (const auto invalid = m_calibrations.invalid(id))
        return Error{QCoreApplication::translate("dextra", "goal %1 for servo %2 refused: its position offset changed and its calibration no longer "
                        "fits the encoder range; calibrate it again").arg(step).arg(*invalid)};
    if (id == kBroadcastId) {
        if (m_calibrations.all().empty() && (step < 0 || step > 4095))
            return Error{QCoreApplication::translate("dextra", "broadcast goal %1 outside the encoder range 0…4095; not sent").arg(step)};
        for (const auto &[cid, c] : m_calibrations.all())
            if (!c.withinLimits(step))
                return Error{QCoreApplication::translate("dextra", "broadcast goal %1 outside servo %2's soft limits %3…%4; not sent")
                                 .arg(step).arg(cid).arg(c.minStep).arg(c.maxStep)};
        return Ok{};
    }
    const auto c = m_calibrations.get(id);
    const int lo = c ? c->minStep : 0;
    const int hi = c ? c->maxStep : 4095;
    if (step < lo || step > hi)
        return Error{QCoreApplication::translate("dextra", "goal %1 for servo %2 outside its soft limits %3…%4 (%5); not sent")
                         .arg(step).arg(id).arg(lo).arg(hi)
                         .arg(c ? QStringLiteral("calibration") : QStringLiteral("encoder range, no calibration"))};
    return Ok{};
}

Result<std::vector<SafetyGate::WriteBlock>> SafetyGate::writeBlocks(const QByteArray &packet)
{
    if (packet.size() < 6)
        return Error{QCoreApplication::translate("dextra", "malformed packet (%1 bytes); not sent").arg(packet.size())};
    const int id = std::uint8_t(packet[2]);
    const auto instr = Instruction(std::uint8_t(packet[4]));
    const QByteArray params = packet.mid(5, packet.size() - 6);
    std::vector<WriteBlock> blocks;
    if (instr == Instruction::Write || instr == Instruction::RegWrite) {
        if (params.isEmpty())
            return Error{QCoreApplication::translate("dextra", "write without address; not sent")};
        blocks.push_back({id, std::uint8_t(params[0]), params.mid(1)});
    }
    if (instr == Instruction::SyncWrite) {
        if (params.size() < 2)
            return Error{QCoreApplication::translate("dextra", "sync write without address; not sent")};
        const int address = std::uint8_t(params[0]);
        const int length = std::uint8_t(params[1]);
        if (length == 0 || (params.size() - 2) % (length + 1) != 0)
            return Error{QCoreApplication::translate("dextra", "sync write with ragged records; not sent")};
        for (qsizetype k = 2; k < params.size(); k += length + 1)
            blocks.push_back({std::uint8_t(params[k]), address, params.mid(k + 1, length)});
    }
    return blocks;
}

Status SafetyGate::checkBlock(const WriteBlock &block) const
{
    const int target = block.target;
    const int address = block.address;
    const QByteArray &data = block.data;
    const int end = address + int(data.size());
    const bool touchesGoal = address <= RegGoalPosition + 1 && end > RegGoalPosition;
    if (touchesGoal) {
        if (address > RegGoalPosition || end < RegGoalPosition + 2)
            return Error{QCoreApplication::translate("dextra", "write of half the goal-position register for servo %1; not sent").arg(target)};
        const int goal = decodeSignMagnitude(wordAt(data, RegGoalPosition - address), kPositionSignBit);
        if (Status s = checkGoal(target, goal); !s)
            return s;
    }
    const bool touchesTorque = address <= RegTorqueEnable && end > RegTorqueEnable;
    if (touchesTorque && m_stopped && data[RegTorqueEnable - address] != 0)
        return Error{QCoreApplication::translate("dextra", "torque on for servo %1 refused: emergency stop is active").arg(target)};
    // Torque on drives to whatever the goal register holds: it must be a goal inside today's limits.
    if (touchesTorque && data[RegTorqueEnable - address] == 1 && !touchesGoal && m_calibrations.active(target)) {
        const auto held = m_heldGoals.find(target);
        if (target == kBroadcastId || held == m_heldGoals.end())
            return Error{QCoreApplication::translate("dextra", "torque on for servo %1 refused: what its goal register holds is "
                                                               "not known; switch torque on with the safe start (goal := present position)")
                             .arg(target)};
        if (Status s = checkGoal(target, held->second); !s)
            return Error{QCoreApplication::translate("dextra", "torque on for servo %1 refused: its goal register holds %2")
                             .arg(target).arg(s.errorString())};
    }
    if (auto why = mappingChange(target, address, data))
        return Error{*why};
    return Ok{};
}

Status SafetyGate::check(const QByteArray &packet) const
{
    auto blocks = writeBlocks(packet);
    if (!blocks)
        return blocks.error();
    // ACTION applies what REG_WRITE left waiting, under the limits (and offsets) of now.
    if (Instruction(std::uint8_t(packet[4])) == Instruction::Action)
        for (const auto &[target, pending] : m_pendingRegWrites)
            if (Status s = checkBlock(pending); !s)
                return Error{QCoreApplication::translate("dextra", "ACTION refused: the waiting REG_WRITE: %1").arg(s.errorString())};
    for (const WriteBlock &b : *blocks)
        if (Status s = checkBlock(b); !s)
            return s;
    return Ok{};
}

void SafetyGate::recordWritten(const QByteArray &packet)
{
    auto parsed = writeBlocks(packet);
    if (!parsed)
        return;
    std::vector<WriteBlock> blocks = *parsed;
    const auto instr = Instruction(std::uint8_t(packet[4]));
    if (instr == Instruction::RegWrite) {
        for (const WriteBlock &b : blocks)
            m_pendingRegWrites[b.target] = b; // each servo keeps one; a broadcast one under its ID
        return;
    }
    if (instr == Instruction::Action) {
        for (const auto &[target, pending] : m_pendingRegWrites)
            blocks.push_back(pending);
        m_pendingRegWrites.clear();
    }
    for (const WriteBlock &b : blocks) {
        if (b.address > RegGoalPosition || b.address + b.data.size() < RegGoalPosition + 2)
            continue;
        const int goal = decodeSignMagnitude(wordAt(b.data, RegGoalPosition - b.address), kPositionSignBit);
        if (b.target != kBroadcastId) {
            m_heldGoals[b.target] = goal;
            continue;
        }
        for (auto &[id, held] : m_heldGoals)
            held = goal;
        for (const auto &[id, c] : m_calibrations.all())
            m_heldGoals[id] = goal;
    }
}

std::optional<QString> SafetyGate::mappingChange(int target, int address, const QByteArray &data) const
{
    if (!m_calibrations.active(target))
        return std::nullopt;
    const auto touches = [&](int reg) { return address <= reg && reg < address + int(data.size()); };
    const auto byteAt = [&](int reg) { return int(std::uint8_t(data[reg - address])); };
    const QString who = target == kBroadcastId ? QCoreApplication::translate("dextra", "every servo") : QCoreApplication::translate("dextra", "servo %1").arg(target);
    if (touches(RegMode) && byteAt(RegMode) != ModePosition)
        return QCoreApplication::translate("dextra", "operating_mode (33) = %1 for %2 refused: outside position mode (0) goals are no positions and "
                  "the soft limits of the active calibration would mean nothing").arg(byteAt(RegMode)).arg(who);
    // The servo clamps every goal into its angle limits: a limit beyond the far soft limit
    // would pull a goal inside the soft limits out of them.
    for (const int reg : {int(RegMinAngle), int(RegMaxAngle)}) {
        if (!touches(reg) && !touches(reg + 1))
            continue;
        if (!touches(reg) || !touches(reg + 1))
            return QCoreApplication::translate("dextra", "%1 (%2) for %3 refused: half the register written while a calibration is active")
                .arg(QLatin1String(findRegister(reg)->name)).arg(reg).arg(who);
        const int value = wordAt(data, reg - address);
        if (auto why = angleLimitOutside(target, reg, value))
            return why;
    }
    for (const int reg : {int(RegPhase), int(RegAngularResolution)})
        if (touches(reg))
            return QCoreApplication::translate("dextra", "%1 (%2) for %3 refused: it changes how encoder steps map to the shaft while a calibration is active")
                .arg(QLatin1String(findRegister(reg)->name)).arg(reg).arg(who);
    if (m_carrying)
        return std::nullopt;
    if (touches(RegId))
        return QCoreApplication::translate("dextra", "id (5) for %1 refused as a raw write: the calibration would stay behind; change the ID with "
                  "Change ID, which carries the calibration along").arg(who);
    if (touches(RegOffset) || touches(RegOffset + 1))
        return QCoreApplication::translate("dextra", "position_offset (31) for %1 refused as a raw write: it moves where goals land; write the "
                  "register by name (the control table), which shifts the calibration with it").arg(who);
    if (touches(RegTorqueEnable) && byteAt(RegTorqueEnable) == kTorqueCalibrate)
        return QCoreApplication::translate("dextra", "torque_enable (40) = 128 for %1 refused as a raw write: the midpoint calibration moves the offset; "
                  "use the mid-point calibration, which shifts the calibration with it").arg(who);
    return std::nullopt;
}

std::optional<QString> SafetyGate::angleLimitOutside(int target, int reg, int value) const
{
    for (const auto &[id, c] : m_calibrations.all()) {
        if ((target != kBroadcastId && id != target) || !narrowerThanEncoder(c))
            continue;
        if (angleLimitClamps(reg, value, c))
            return QCoreApplication::translate("dextra", "%1 (%2) = %3 for servo %4 refused: the servo would clamp goals inside "
                                                         "its soft limits %5…%6 to it")
                .arg(QLatin1String(findRegister(reg)->name)).arg(reg).arg(value).arg(id).arg(c.minStep).arg(c.maxStep);
    }
    return std::nullopt;
}

void SafetyGate::followId(int oldId, int newId)
{
    if (const auto held = m_heldGoals.find(oldId); held != m_heldGoals.end()) {
        m_heldGoals[newId] = held->second;
        m_heldGoals.erase(oldId);
    }
    if (const auto pending = m_pendingRegWrites.find(oldId); pending != m_pendingRegWrites.end()) {
        WriteBlock b = pending->second;
        b.target = newId;
        m_pendingRegWrites.erase(oldId);
        m_pendingRegWrites[newId] = b;
    }
}

} // namespace dextra::detail
