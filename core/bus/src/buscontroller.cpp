// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/buscontroller.h"

#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace dextra {

using namespace dextra::sts;

namespace {

/// Stalled waits given back per transaction (see exchange()).
constexpr int kMaxStallsPerTransaction = 3;

QString ms(double seconds)
{
    return QString::number(seconds * 1000, 'f', 1);
}

bool narrowerThanEncoder(const MotorCalibration &c)
{
    return c.minStep > 0 || c.maxStep < kStepsPerTurn - 1;
}

/// Raises a flag for the lifetime of a scope.
class FlagScope
{
public:
    explicit FlagScope(bool &flag) : m_flag(flag) { m_flag = true; }
    ~FlagScope() { m_flag = false; }
    FlagScope(const FlagScope &) = delete;
    FlagScope &operator=(const FlagScope &) = delete;

private:
    bool &m_flag;
};

} // namespace

BusController::BusController(Transport &transport, BusOptions options)
    : m_transport(transport)
    , m_options(options)
{
}

void BusController::setCalibrations(const std::vector<MotorCalibration> &calibrations)
{
    std::map<int, MotorCalibration> next;
    for (const MotorCalibration &c : calibrations)
        next[c.id] = c;
    // An invalidated calibration stays refused until a different one replaces it: sending
    // the same stale limits again (a design re-sync) must not revive them.
    std::erase_if(m_invalidCalibrations, [&](int id) {
        const auto before = m_calibrations.find(id);
        const auto after = next.find(id);
        return after == next.end() || before == m_calibrations.end() || !(before->second == after->second);
    });
    m_calibrations = std::move(next);
}

bool BusController::calibrationActive(int id) const
{
    if (id == kBroadcastId)
        return std::any_of(m_calibrations.begin(), m_calibrations.end(),
                           [](const auto &entry) { return narrowerThanEncoder(entry.second); });
    const auto c = calibration(id);
    return c && narrowerThanEncoder(*c);
}

std::vector<CalibrationCarried> BusController::takeCarriedCalibrations()
{
    return std::exchange(m_carried, {});
}

void BusController::carry(int previousId, const MotorCalibration &c, const QString &text)
{
    m_carried.push_back({previousId, c, text});
}

std::optional<MotorCalibration> BusController::calibration(int id) const
{
    const auto it = m_calibrations.find(id);
    if (it == m_calibrations.end())
        return std::nullopt;
    return it->second;
}

Status BusController::checkGoal(int id, int step) const
{
    if (m_stopped)
        return Error{QCoreApplication::translate("dextra", "goal %1 for servo %2 refused: emergency stop is active").arg(step).arg(id)};
    for (int invalid : m_invalidCalibrations)
        if (id == invalid || id == kBroadcastId)
            return Error{QCoreApplication::translate("dextra", "goal %1 for servo %2 refused: its position offset changed and its calibration no longer "
                            "fits the encoder range; calibrate it again").arg(step).arg(invalid)};
    if (id == kBroadcastId) {
        if (m_calibrations.empty() && (step < 0 || step > 4095))
            return Error{QCoreApplication::translate("dextra", "broadcast goal %1 outside the encoder range 0…4095; not sent").arg(step)};
        for (const auto &[cid, c] : m_calibrations)
            if (!c.withinLimits(step))
                return Error{QCoreApplication::translate("dextra", "broadcast goal %1 outside servo %2's soft limits %3…%4; not sent")
                                 .arg(step).arg(cid).arg(c.minStep).arg(c.maxStep)};
        return Ok{};
    }
    const auto c = calibration(id);
    const int lo = c ? c->minStep : 0;
    const int hi = c ? c->maxStep : 4095;
    if (step < lo || step > hi)
        return Error{QCoreApplication::translate("dextra", "goal %1 for servo %2 outside its soft limits %3…%4 (%5); not sent")
                         .arg(step).arg(id).arg(lo).arg(hi)
                         .arg(c ? QStringLiteral("calibration") : QStringLiteral("encoder range, no calibration"))};
    return Ok{};
}

Result<std::vector<BusController::WriteBlock>> BusController::writeBlocks(const QByteArray &packet)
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

Status BusController::checkBlock(const WriteBlock &block) const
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
    if (touchesTorque && data[RegTorqueEnable - address] == 1 && !touchesGoal && calibrationActive(target)) {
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

Status BusController::checkPacket(const QByteArray &packet) const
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

void BusController::recordWritten(const QByteArray &packet)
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
        for (const auto &[id, c] : m_calibrations)
            m_heldGoals[id] = goal;
    }
}

std::optional<QString> BusController::mappingChange(int target, int address, const QByteArray &data) const
{
    if (!calibrationActive(target))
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

std::optional<QString> BusController::angleLimitOutside(int target, int reg, int value) const
{
    for (const auto &[id, c] : m_calibrations) {
        if ((target != kBroadcastId && id != target) || !narrowerThanEncoder(c))
            continue;
        const bool outside = reg == RegMinAngle ? value > c.maxStep : (value < c.minStep && value != 0);
        if (outside)
            return QCoreApplication::translate("dextra", "%1 (%2) = %3 for servo %4 refused: the servo would clamp goals inside "
                                                         "its soft limits %5…%6 to it")
                .arg(QLatin1String(findRegister(reg)->name)).arg(reg).arg(value).arg(id).arg(c.minStep).arg(c.maxStep);
    }
    return std::nullopt;
}

Status BusController::angleLimitsFit(int id, const MotorCalibration &shifted)
{
    for (const int reg : {int(RegMinAngle), int(RegMaxAngle)}) {
        auto value = readRegister(id, *findRegister(reg));
        if (!value)
            return value.error();
        const bool outside = reg == RegMinAngle ? *value > shifted.maxStep : (*value < shifted.minStep && *value != 0);
        if (outside)
            return Error{QCoreApplication::translate("dextra", "servo %1: after the offset change its %2 (%3) would clamp goals "
                                                               "inside its soft limits %4…%5 to it; refused")
                             .arg(id).arg(QLatin1String(findRegister(reg)->name)).arg(*value).arg(shifted.minStep).arg(shifted.maxStep)};
    }
    return Ok{};
}

Result<MotorCalibration> BusController::shiftedCalibration(int id, int delta) const
{
    MotorCalibration c = *calibration(id);
    // present = shaft − offset: the same shaft position reads delta steps lower.
    c.stepRef -= delta;
    c.minStep -= delta;
    c.maxStep -= delta;
    if (c.minStep < 0 || c.maxStep > kStepsPerTurn - 1)
        return Error{QCoreApplication::translate("dextra", "servo %1: moving the offset by %2 steps would move its soft limits to %3…%4, outside the "
                        "encoder range 0…4095; refused (re-centre the travel, then calibrate again)")
                         .arg(id).arg(delta).arg(c.minStep).arg(c.maxStep)};
    return c;
}

Status BusController::send(const QByteArray &packet)
{
    if (Status s = checkPacket(packet); !s) {
        ++m_counters.refused;
        return s;
    }
    if (m_options.echo)
        m_parser.expectEcho(packet);
    if (Status s = m_transport.write(packet); !s)
        return linkError(s.error());
    recordWritten(packet);
    return Ok{};
}

Status BusController::linkError(const Error &e)
{
    m_linkLost = true;
    return e;
}

void BusController::drain()
{
    // Until the line has been silent for drainTime: a reply that comes just after the timeout
    // is read here, not taken for the next transaction's.
    const double limit = m_transport.now() + m_options.drainLimit;
    double quietFrom = m_transport.now();
    for (;;) {
        const double t = m_transport.now();
        const double left = std::min(quietFrom + m_options.drainTime, limit) - t;
        if (left <= 0)
            break;
        auto bytes = m_transport.read(left);
        if (!bytes)
            break;
        if (!bytes->isEmpty()) {
            m_counters.drainedBytes += std::uint64_t(bytes->size());
            quietFrom = m_transport.now();
        }
        m_parser.feed(*bytes);
    }
    while (m_parser.next(true))
        ++m_counters.wrongId; // a late frame: it belongs to no transaction any more
    m_parser.clear();
}

void BusController::rememberId(int id)
{
    if (std::find(m_known.begin(), m_known.end(), id) == m_known.end())
        m_known.push_back(id);
}

double BusController::wireTime(int bytes) const
{
    const int baud = m_transport.baud();
    return wireTimeMicros(bytes, baud > 0 ? baud : sts::kDefaultBaud) * 1e-6;
}

std::uint64_t BusController::damageCount() const
{
    const ParserCounters &pc = m_parser.counters();
    return pc.rejected() + pc.garbageBytes + pc.echoMismatch + m_counters.wrongId;
}

Result<std::vector<std::optional<Packet>>> BusController::exchange(const QByteArray &packet, const std::vector<int> &ids,
                                                                  int dataLength, double timeout, bool probe)
{
    // Stale bytes from an earlier transaction must not be taken for this one's reply.
    if (auto stale = m_transport.read(0); stale && !stale->isEmpty()) {
        m_counters.drainedBytes += std::uint64_t(stale->size());
        m_parser.feed(*stale);
        while (m_parser.next(true))
            ++m_counters.wrongId;
        m_parser.clear();
    }
    // The reply must match the request: its length byte (the register span), and below its
    // ID and its place in the order of the request.
    m_parser.setExpectedLengthByte(ids.empty() ? 0 : dataLength + 2);
    const std::uint64_t damageBefore = damageCount();
    const double sent = m_transport.now();
    if (Status s = send(packet); !s)
        return s.error();
    ++m_counters.transactions;
    // No byte of a reply can be here before the request and the reply's header have crossed
    // the wire: a frame complete earlier was sent before this request.
    const double earliestReply = sent + wireTime(int(packet.size()) + 6);
    const int expectedBytes = int(ids.size()) * (dataLength + 6);
    int receivedBytes = 0;
    std::vector<std::optional<Packet>> results(ids.size());
    double waitStart = m_transport.now();
    double asked = 0;
    int stalls = 0;
    bool graced = false;
    // The timeout is the servos' part: the bytes' own time on the wire at the link's rate (the
    // request, an adapter's echo of it, the replies) comes on top, or at 38 400 baud a backup's
    // 70-byte reply (18 ms) would never fit a 5 ms timeout.
    const int wireBytes = int(packet.size()) * (m_options.echo ? 2 : 1) + expectedBytes;
    double deadline = waitStart + (timeout > 0 ? timeout : m_options.timeout) + wireTime(wireBytes);
    std::size_t cursor = 0;
    bool spanComplete = false; // the replies are over (some damaged): nothing more will come
    for (;;) {
        while (auto p = m_parser.next(cursor + 1 >= ids.size())) {
            // Strict forward walk: a frame must come from an ID at or after the cursor.
            const auto it = std::find(ids.begin() + std::ptrdiff_t(cursor), ids.end(), int(p->id));
            if (it == ids.end()) {
                ++m_counters.wrongId;
                continue;
            }
            if (p->code != 0)
                ++m_counters.servoErrors;
            cursor = std::size_t(it - ids.begin());
            results[cursor] = *p;
            ++cursor;
        }
        const bool echoDone = !m_options.echo || !m_parser.echoPending();
        if (cursor >= ids.size() && echoDone) {
            spanComplete = true; // the last reply came: the ones before it were damaged
            break;
        }
        const bool damaged = damageCount() != damageBefore;
        // Damaged bytes and (all but a few dropped) the whole reply span are here: the frames
        // still missing were among the damaged ones, and nothing more is coming.
        if (damaged && !m_options.echo && receivedBytes >= expectedBytes - 3) {
            spanComplete = true;
            break;
        }
        // A wait that came back much later than asked means this process was not running
        // (descheduled, a VM pause), and the other end — a simulator on a pty, a USB adapter
        // on the same machine — most likely stood still as well. The timeout counts waiting
        // time: the whole stalled wait is given back (a few times at most per transaction,
        // so a clock that is always late cannot keep a transaction open).
        const double t = m_transport.now();
        if (t - waitStart - asked > m_options.stallTolerance && stalls < kMaxStallsPerTransaction) {
            deadline += t - waitStart;
            ++stalls;
            ++m_counters.stalls;
        }
        double left = deadline - t;
        if (left <= 0 && !graced && !probe && m_options.lateReplyGrace > 0 && cursor < ids.size()
            && lateReplyLikely(ids, results, damaged)) {
            graced = true;
            deadline += m_options.lateReplyGrace;
            left = deadline - t;
        }
        if (left <= 0)
            break;
        waitStart = t;
        asked = left;
        auto bytes = m_transport.read(left);
        if (!bytes)
            return linkError(bytes.error()).error();
        if (!bytes->isEmpty() && !m_options.echo && m_transport.now() < earliestReply) {
            // Too early to be this request's reply: the tail of an earlier one.
            m_counters.drainedBytes += std::uint64_t(bytes->size());
            ++m_counters.stale;
            continue;
        }
        receivedBytes += int(bytes->size());
        m_parser.feed(*bytes);
        if (!bytes->isEmpty()) { // bytes came: from here on the process is expected to run
            waitStart = m_transport.now();
            asked = 0;
        }
    }
    // A frame held for the bytes after it (its tail looked like a header) gets its verdict.
    if (cursor < ids.size())
        if (auto p = m_parser.next(true)) {
            const auto it = std::find(ids.begin() + std::ptrdiff_t(cursor), ids.end(), int(p->id));
            if (it != ids.end())
                results[std::size_t(it - ids.begin())] = *p;
            else
                ++m_counters.wrongId;
        }
    m_lastReplyBytes = receivedBytes;
    for (std::size_t i = 0; i < ids.size(); ++i)
        m_answeredLast[ids[i]] = results[i].has_value();
    const auto missing = std::count(results.begin(), results.end(), std::nullopt);
    if (graced) {
        if (missing == 0)
            ++m_counters.lateReplies;
        else
            m_graceBudget -= m_options.lateReplyGrace; // waited for nothing
    }
    if (damageCount() != damageBefore)
        noteNoise();
    if (missing > 0) {
        (probe ? m_counters.scanSilent : m_counters.timeouts) += std::uint64_t(missing);
        // A timeout leaves the missing replies possibly still on their way: wait them out.
        // With the whole span received there is nothing left to come.
        if (!spanComplete)
            drain();
    }
    return results;
}

bool BusController::lateReplyLikely(const std::vector<int> &ids, const std::vector<std::optional<Packet>> &results,
                                    bool damaged)
{
    // Nothing may suggest the reply came damaged: no rejected or garbage bytes and no partial
    // frame (a byte lost on the wire would leave one waiting for ever), and the bus has not
    // been noisy lately: on a noisy bus a silent reply is a corrupted request far more often
    // than a late answer ...
    if (damaged || m_parser.buffered() != 0 || noisy())
        return false;
    // ... every missing servo answered its previous transaction (see BusOptions) ...
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const auto it = m_answeredLast.find(ids[i]);
        if (!results[i] && (it == m_answeredLast.end() || !it->second))
            return false;
    }
    // ... and the budget of graces that brought nothing is not spent.
    const double t = m_transport.now();
    if (m_graceBudget < -0.5) // the first time: a full budget
        m_graceBudget = m_options.lateReplyGrace;
    else
        m_graceBudget = std::min(m_options.lateReplyGrace,
                                 m_graceBudget + (t - m_graceBudgetTime) * m_options.graceBudgetShare);
    m_graceBudgetTime = t;
    return m_graceBudget >= m_options.lateReplyGrace - 1e-9;
}

bool BusController::acceptFeedback(int id, int address, const QByteArray &data)
{
    if (address + data.size() <= RegPresentPosition || address > RegStatus)
        return true; // no feedback register in the span
    if (FeedbackCheck::outOfRange(address, data)) {
        ++m_counters.implausible;
        noteNoise();
        (void)m_feedback.agreesWithPrevious(id, address, data, m_transport.now());
        return false;
    }
    const bool agrees = m_feedback.agreesWithPrevious(id, address, data, m_transport.now());
    if (noisy() && !agrees) {
        ++m_counters.unconfirmed;
        return false;
    }
    return true;
}

Result<Packet> BusController::request(const QByteArray &packet, int id, int dataLength, double timeout)
{
    const double t = timeout > 0 ? timeout : m_options.timeout;
    const int attempts = 1 + std::max(0, m_options.retries);
    for (int a = 0; a < attempts; ++a) {
        if (a > 0)
            ++m_counters.retries;
        auto r = exchange(packet, {id}, dataLength, t);
        if (!r)
            return r.error();
        if (r.value()[0]) {
            rememberId(id);
            return *r.value()[0];
        }
    }
    return Error{QCoreApplication::translate("dextra", "servo %1 did not answer within %2 ms (%3 attempts)").arg(id).arg(ms(t)).arg(attempts)};
}

Status BusController::ping(int id)
{
    auto r = request(pingPacket(std::uint8_t(id)), id, 0);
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
    auto r = request(readPacket(std::uint8_t(id), std::uint8_t(address), std::uint8_t(length)), id, length);
    if (!r)
        return r.error();
    if (auto why = FeedbackCheck::outOfRange(address, r->params)) {
        ++m_counters.implausible;
        noteNoise();
        return Error{QCoreApplication::translate("dextra", "servo %1 reported %2").arg(id).arg(*why)};
    }
    if (!acceptFeedback(id, address, r->params))
        return Error{QCoreApplication::translate("dextra", "servo %1: on a noisy bus its reply disagreed with the previous one; "
                                                           "not taken").arg(id)};
    return r->params;
}

Status BusController::write(int id, int address, const QByteArray &data, bool expectAck, double timeout)
{
    const QByteArray packet = writePacket(std::uint8_t(id), std::uint8_t(address), data);
    if (id == kBroadcastId || !expectAck) {
        auto r = exchange(packet, {}, 0, timeout);
        if (!r)
            return r.error();
        return Ok{};
    }
    auto r = request(packet, id, 0, timeout);
    if (!r)
        return r.error();
    return Ok{};
}

Status BusController::regWrite(int id, int address, const QByteArray &data)
{
    const QByteArray packet = regWritePacket(std::uint8_t(id), std::uint8_t(address), data);
    if (id == kBroadcastId) {
        auto r = exchange(packet, {}, 0, 0);
        return r ? Status(Ok{}) : Status(r.error());
    }
    auto r = request(packet, id, 0);
    return r ? Status(Ok{}) : Status(r.error());
}

Status BusController::action()
{
    auto r = exchange(actionPacket(), {}, 0, 0);
    return r ? Status(Ok{}) : Status(r.error());
}

Status BusController::syncWrite(int address, int length, const std::vector<std::pair<std::uint8_t, QByteArray>> &records)
{
    const QByteArray packet = syncWritePacket(std::uint8_t(address), std::uint8_t(length), records);
    if (packet.isEmpty())
        return Error{QCoreApplication::translate("dextra", "sync write: every record must hold %1 bytes and the frame ≤ 250").arg(length)};
    auto r = exchange(packet, {}, 0, 0);
    return r ? Status(Ok{}) : Status(r.error());
}

Result<std::vector<SyncReadItem>> BusController::syncRead(int address, int length, const std::vector<int> &ids)
{
    if (ids.empty() || ids.size() > 30)
        return Error{QCoreApplication::translate("dextra", "sync read of %1 servos: 1…30 allowed").arg(ids.size())};
    std::vector<std::uint8_t> raw;
    for (int id : ids)
        raw.push_back(std::uint8_t(id));
    // The exchange waits the wire time of the request and all replies plus the usual timeout
    // as margin, or (adaptive) plus what this bus's replies have taken beyond their wire time.
    const double wire = wireTime(int(8 + ids.size()) + int(ids.size()) * (length + 6));
    double timeout = m_options.timeout;
    const auto known = m_turnaround.find(ids.size());
    if (m_options.adaptiveTimeout && known != m_turnaround.end())
        timeout = std::min(timeout, known->second.smoothed + std::max(m_options.adaptiveFloor, 4 * known->second.deviation));
    const double sent = m_transport.now();
    const std::uint64_t stallsBefore = m_counters.stalls;
    const std::uint64_t damageBefore = damageCount();
    auto r = exchange(syncReadPacket(std::uint8_t(address), std::uint8_t(length), raw), ids, length, timeout);
    if (!r)
        return r.error();
    // Only a clean, complete exchange measures the bus: a stall of this process or a damaged
    // reply says nothing about how long the servos take.
    const bool complete = std::all_of(r.value().begin(), r.value().end(), [](const auto &p) { return p.has_value(); });
    if (complete && m_counters.stalls == stallsBefore && damageCount() == damageBefore) {
        const double sample = std::max(0.0, m_transport.now() - sent - wire);
        const auto [it, first] = m_turnaround.try_emplace(ids.size(), Turnaround{sample, sample / 2});
        if (!first) { // RFC 6298 §2.3, with its gains 1/4 and 1/8
            it->second.deviation = 0.75 * it->second.deviation + 0.25 * std::abs(it->second.smoothed - sample);
            it->second.smoothed = 0.875 * it->second.smoothed + 0.125 * sample;
        }
    } else if (!complete && m_lastReplyBytes == 0 && known != m_turnaround.end()) {
        // Back off (RFC 6298 §5.5) after a read that brought nothing at all: if the replies now
        // take longer (a slower baud rate, a busier host) the wait grows back towards `timeout`
        // within a few such reads, and complete ones measure the bus again. Damaged bytes came
        // in time: they say nothing against the wait.
        known->second.deviation = std::clamp(2 * known->second.deviation, m_options.adaptiveFloor / 4, m_options.timeout / 4);
    }
    std::vector<SyncReadItem> out;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        SyncReadItem item;
        item.id = ids[i];
        if (const auto &p = r.value()[i]) {
            if (acceptFeedback(ids[i], address, p->params)) {
                item.ok = true;
                item.status = p->code;
                item.data = p->params;
                rememberId(ids[i]);
            }
        }
        out.push_back(item);
    }
    return out;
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
    std::erase_if(m_known, [&](int id) { return id >= first && id <= last; });
    for (int id = std::max(0, first); id <= std::min(last, int(kMaxId)); ++id) {
        auto r = exchange(pingPacket(std::uint8_t(id)), {id}, 0, timeout, true);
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
    if (auto why = mappingChange(id, reg.address, bytes); why && reg.address != RegOffset)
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

Status BusController::writeOffset(int id, const Register &reg, int value)
{
    auto current = readRegister(id, reg);
    if (!current)
        return current.error();
    if (*current == value)
        return Ok{};
    auto shifted = shiftedCalibration(id, value - *current);
    if (!shifted)
        return shifted.error();
    if (Status s = angleLimitsFit(id, *shifted); !s)
        return s;
    // With torque on the servo would at once drive to its goal in the new frame (§4.1: torque
    // off before the offset changes); torque-on afterwards starts from the present position.
    if (Status s = setTorque(id, false); !s)
        return s;
    Status written = Ok{};
    {
        FlagScope carrying(m_carrying);
        written = writeEeprom(id, reg, word(*reg.encode(value)), value);
    }
    followOffset(id, *current,
                 QCoreApplication::translate("dextra", "position_offset (31) of servo %1 changed from %2 to %3")
                     .arg(id).arg(*current).arg(value));
    return written;
}

void BusController::followOffset(int id, int before, const QString &why)
{
    const Register *reg = findRegister(RegOffset);
    auto after = readRegister(id, *reg);
    if (after && *after == before)
        return;
    auto shifted = after ? shiftedCalibration(id, *after - before) : Result<MotorCalibration>(after.error());
    if (!shifted) {
        if (std::find(m_invalidCalibrations.begin(), m_invalidCalibrations.end(), id) == m_invalidCalibrations.end())
            m_invalidCalibrations.push_back(id);
        carry(id, *calibration(id),
              QCoreApplication::translate("dextra", "%1; its calibration no longer holds (%2): goals for it are refused "
                                                    "until it is calibrated again").arg(why, shifted.errorString()));
        return;
    }
    m_calibrations[id] = *shifted;
    carry(id, *shifted,
          QCoreApplication::translate("dextra", "%1; its calibration moved with it: soft limits %2…%3, reference step %4")
              .arg(why).arg(shifted->minStep).arg(shifted->maxStep).arg(shifted->stepRef));
}

Status BusController::writeEeprom(int id, const Register &reg, const QByteArray &bytes, int value)
{
    if (Status s = write(id, RegLock, QByteArray(1, 0), true, m_options.slowTimeout); !s)
        return s;
    Status written = write(id, reg.address, bytes, true, m_options.slowTimeout);
    Status locked = write(id, RegLock, QByteArray(1, 1), true, m_options.slowTimeout);
    if (!written)
        return written;
    if (!locked)
        return Error{QCoreApplication::translate("dextra", "servo %1: %2 written but the EEPROM lock failed: %3")
                         .arg(id).arg(QLatin1String(reg.name)).arg(locked.errorString())};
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
    if (Status s = write(id, RegLock, QByteArray(1, 0), true, m_options.slowTimeout); !s)
        return s.error();
    // The ack may already come at the new rate, or not at all: the lock below tells.
    (void)write(id, RegBaudRate, QByteArray(1, char(index)), true, m_options.slowTimeout);
    Status locked = write(id, RegLock, QByteArray(1, 1), true, m_options.slowTimeout);
    bool switched = false;
    if (!locked) {
        if (Status s = m_transport.setBaud(baud); !s)
            return Error{QCoreApplication::translate("dextra", "servo %1 switched to %2 baud, but the link cannot follow: %3")
                             .arg(id).arg(baud).arg(s.errorString())};
        switched = true;
        locked = write(id, RegLock, QByteArray(1, 1), true, m_options.slowTimeout);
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
        ++m_counters.refused;
        return s;
    }
    const auto record = posExRecord(step, speed, acceleration);
    if (!record)
        return Error{QCoreApplication::translate("dextra", "speed %1 (0…32767) or acceleration %2 (0…254) out of range").arg(speed).arg(acceleration)};
    Status s = write(id, RegAcceleration, *record);
    if (!s && !m_linkLost)
        failSafe();
    return s;
}

Status BusController::setGoals(const std::vector<GoalCommand> &goals, int speed, int acceleration)
{
    std::vector<std::pair<std::uint8_t, QByteArray>> records;
    for (const GoalCommand &g : goals) {
        if (Status s = checkGoal(g.id, g.step); !s) {
            ++m_counters.refused;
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
    if (m_stopped) {
        ++m_counters.refused;
        return Error{QCoreApplication::translate("dextra", "torque on for servo %1 refused: emergency stop is active").arg(id)};
    }
    // Safe start: the goal register may hold anything (0 after power-up); make it the
    // present position so torque-on does not move the arm.
    auto pos = read(id, RegPresentPosition, 2);
    if (!pos)
        return pos.error();
    const int present = decodeSignMagnitude(wordAt(*pos, 0), kPositionSignBit);
    if (Status s = checkGoal(id, present); !s) {
        ++m_counters.refused;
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
        ++m_counters.refused;
        return s.error();
    }
    if (!held->torqueOn) {
        ++m_counters.refused;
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
    if (auto clash = exchange(pingPacket(std::uint8_t(newId)), {newId}, 0, m_options.timeout); clash && clash.value()[0])
        return Error{QCoreApplication::translate("dextra", "id %1 is already used by another servo on the bus; refused").arg(newId)};
    // A servo that answered before may only be deaf now (another baud rate, a loose cable):
    // two servos on one ID would share one calibration.
    if (std::find(m_known.begin(), m_known.end(), newId) != m_known.end())
        return Error{QCoreApplication::translate("dextra", "id %1 answered on this bus before and may only be silent now; "
                                                           "refused (scan again once it is gone)").arg(newId)};
    if (Status s = ping(oldId); !s)
        return s;
    if (Status s = write(oldId, RegLock, QByteArray(1, 0), true, m_options.slowTimeout); !s)
        return s;
    // The ack comes from the old ID, after the EEPROM write.
    Status idWritten = Ok{};
    {
        FlagScope carrying(m_carrying);
        idWritten = write(oldId, RegId, QByteArray(1, char(newId)), true, m_options.slowTimeout);
    }
    if (!idWritten) {
        // Without the ack the servo may answer at either ID: it must not be left uncalibrated at the new one.
        if (ping(newId))
            followId(oldId, newId);
        return idWritten;
    }
    followId(oldId, newId);
    if (Status s = write(newId, RegLock, QByteArray(1, 1), true, m_options.slowTimeout); !s)
        return Error{QCoreApplication::translate("dextra", "servo now at id %1 did not confirm the EEPROM lock: %2").arg(newId).arg(s.errorString())};
    m_known.erase(std::remove(m_known.begin(), m_known.end(), oldId), m_known.end());
    return ping(newId);
}

void BusController::followId(int oldId, int newId)
{
    const auto old = calibration(oldId);
    if (!old || calibration(newId))
        return; // uncalibrated, or it takes on the calibration of the motor whose ID it now has
    MotorCalibration moved = *old;
    moved.id = newId;
    m_calibrations.erase(oldId);
    m_calibrations[newId] = moved;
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
    for (int &invalid : m_invalidCalibrations)
        if (invalid == oldId)
            invalid = newId;
    carry(oldId, moved,
          QCoreApplication::translate("dextra", "servo %1 is now ID %2; its calibration (soft limits %3…%4) moved with it")
              .arg(oldId).arg(newId).arg(moved.minStep).arg(moved.maxStep));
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
        auto shifted = shiftedCalibration(id, wrapped - offsetBefore);
        if (!shifted)
            return shifted.error();
        if (Status s = angleLimitsFit(id, *shifted); !s)
            return s;
    }
    if (Status s = write(id, RegLock, QByteArray(1, 0), true, m_options.slowTimeout); !s)
        return s;
    Status cal = Ok{};
    {
        FlagScope carrying(m_carrying);
        cal = write(id, RegTorqueEnable, QByteArray(1, char(kTorqueCalibrate)), true, m_options.slowTimeout);
    }
    Status lock = write(id, RegLock, QByteArray(1, 1), true, m_options.slowTimeout);
    if (calibrated)
        followOffset(id, offsetBefore, QCoreApplication::translate("dextra", "servo %1: midpoint calibration").arg(id));
    if (!cal)
        return cal;
    if (!lock)
        return lock;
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
    m_stopped = true;
    const QByteArray off = writePacket(kBroadcastId, RegTorqueEnable, QByteArray(1, 0));
    // Broadcast twice (no reply to wait for), then confirm each known servo.
    for (int i = 0; i < 2; ++i)
        if (Status s = send(off); !s)
            return Error{QCoreApplication::translate("dextra", "emergency stop could not be sent: %1").arg(s.errorString())};
    QStringList unconfirmed;
    for (int id : m_known) {
        auto r = request(writePacket(std::uint8_t(id), RegTorqueEnable, QByteArray(1, 0)), id, 0);
        if (!r)
            unconfirmed << QString::number(id);
    }
    if (!unconfirmed.isEmpty())
        return Error{QCoreApplication::translate("dextra", "emergency stop sent; servo(s) %1 did not confirm torque off", nullptr, int(unconfirmed.size())).arg(unconfirmed.join(QStringLiteral(", ")))};
    return Ok{};
}

void BusController::failSafe()
{
    if (!m_options.torqueOffOnError || m_inFailSafe || m_linkLost)
        return;
    m_inFailSafe = true;
    const QByteArray off = writePacket(kBroadcastId, RegTorqueEnable, QByteArray(1, 0));
    for (int i = 0; i < 2; ++i)
        (void)send(off);
    m_inFailSafe = false;
}

void BusController::shutdown()
{
    if (m_transport.isOpen() && !m_linkLost) {
        const QByteArray off = writePacket(kBroadcastId, RegTorqueEnable, QByteArray(1, 0));
        for (int i = 0; i < 2; ++i)
            (void)send(off);
        for (int id : m_known)
            (void)exchange(writePacket(std::uint8_t(id), RegTorqueEnable, QByteArray(1, 0)), {id}, 0, m_options.timeout);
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

const BusCounters &BusController::counters() const
{
    m_counters.parser = m_parser.counters();
    return m_counters;
}

void BusController::resetCounters()
{
    m_counters = {};
    m_parser.resetCounters();
}

} // namespace dextra
