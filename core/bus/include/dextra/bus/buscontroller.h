// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/controltable.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/bus/stsparser.h"
#include "dextra/bus/transport.h"
#include "dextra/common/result.h"
#include "dextra/common/servounits.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace dextra {

namespace detail {
class CalibrationTracker;
class SafetyGate;
class Transactor;
} // namespace detail

struct BusOptions
{
    double timeout = 0.005;       ///< per transaction, s (S7's default; ≥ 3 ms for 2 servos)
    double slowTimeout = 0.1;     ///< EEPROM writes, ID changes, RECOVERY: acks take 3–25 ms
    int retries = 2;              ///< extra attempts for unicast transactions
    /// After a timeout, bytes are read and dropped until the line has been silent this long
    /// (at most drainLimit in all), so a late reply cannot be taken for the next one.
    double drainTime = 0.002;
    double drainLimit = 0.05;
    /// A wait that returns this much later than asked was a stall of this process, not a
    /// silent servo; it does not count towards the timeout (waitForReadyRead rounds up to 1 ms).
    double stallTolerance = 0.002;
    /// Extra wait, once per transaction, for servos that answered their previous transaction:
    /// their reply is far more likely late (a host or simulator stall, a USB latency timer)
    /// than lost. A servo that missed its last reply gets only `timeout`, so a servo that has
    /// gone costs this once, and a scan of absent IDs never.
    /// Never granted while the bus is noisy (a corrupted request also leaves both servos
    /// silent), and only from a budget: unrewarded grace may cost at most graceBudgetShare of
    /// the bus time (refilled at that share, holding at most one grace).
    double lateReplyGrace = 0.1;
    double graceBudgetShare = 0.01;
    /// The bus counts as noisy this long after a rejected frame, garbage bytes or an
    /// implausible value. While noisy, feedback must agree with the previous frame
    /// (FeedbackCheck) and no late-reply grace is given.
    double noiseMemory = 10;
    /// Sync reads wait for what the bus's own replies take, not the fixed `timeout`: the wire
    /// time plus the smoothed turnaround of earlier complete sync reads of as many servos and
    /// four of its mean deviations (RFC 6298's retransmission timeout), at least
    /// adaptiveFloor, never more than `timeout` + wire. On a noisy bus a corrupted request
    /// leaves every servo silent and costs the whole wait; where replies take 0.5 ms a 5 ms
    /// wait spends the logger's ticks waiting for nothing. A late reply is still drained.
    bool adaptiveTimeout = true;
    double adaptiveFloor = 0.001; ///< s; covers waitForReadyRead's 1 ms rounding and a USB frame
    bool echo = false;            ///< the adapter echoes what it sends (echo cancel)
    bool torqueOffOnError = true; ///< a failed command or a lost link switches torque off
};

/// Everything that went wrong on the bus, counted (shown in the UI, logged in CSV headers).
struct BusCounters
{
    std::uint64_t transactions = 0;
    std::uint64_t timeouts = 0;      ///< a reply (or part of a sync read) did not arrive
    std::uint64_t scanSilent = 0;    ///< IDs a scan asked that did not answer (not a fault)
    std::uint64_t drainedBytes = 0;  ///< bytes read and dropped after a timeout or before a request
    std::uint64_t retries = 0;
    std::uint64_t stalls = 0;        ///< waits that came back late: this process was not running
    std::uint64_t lateReplies = 0;   ///< replies that came only within lateReplyGrace
    std::uint64_t wrongId = 0;       ///< a valid frame from an ID we did not ask, or out of order
    std::uint64_t implausible = 0;   ///< a valid frame with impossible content (e.g. position > 4095)
    std::uint64_t unconfirmed = 0;   ///< on a noisy bus, feedback that disagreed with the previous frame
    std::uint64_t stale = 0;         ///< frames complete before the request could have been answered
    std::uint64_t refused = 0;       ///< commands refused before the bus (soft limits, e-stop)
    std::uint64_t servoErrors = 0;   ///< replies with status bits set
    sts::ParserCounters parser;

    /// What happened since `start` was taken (a recording's own counts).
    BusCounters since(const BusCounters &start) const;
};

struct ServoInfo
{
    int id = 0;
    int model = 0;        ///< 6410 for the ST3025
    int firmwareMajor = 0;
    int firmwareMinor = 0;
    int baud = 0;         ///< the rate it answered at, when a scan across rates found it
};

/// One servo's part of a sync read: `data` is empty when its frame did not arrive intact.
struct SyncReadItem
{
    int id = 0;
    bool ok = false;
    std::uint8_t status = 0;
    QByteArray data;
};

struct GoalCommand
{
    int id = 1;
    int step = 0;
};

/// The position a servo holds, as read from it (see BusController::heldGoal()).
struct HeldGoal
{
    int step = 0;
    bool torqueOn = false; ///< false: the servo holds nothing and `step` is its present position
};

/// A relative move: where it started and the goal sent.
struct JogResult
{
    int from = 0;
    int goal = 0;
};

/// A calibration the controller carried along with a write that moved where goals land.
struct CalibrationCarried
{
    int previousId = 0;            ///< the servo's ID before (the calibration's key until now)
    MotorCalibration calibration;  ///< what the controller now holds for it
    QString text;                  ///< for the user: what changed and why
};

/**
 * The request/response state machine of the STS bus over a Transport: one transaction at a
 * time (the calls are synchronous, and the class is used from one thread), per-transaction
 * timeouts, retries, a strict forward walk through sync-read replies, echo cancel, and
 * counters for every fault.
 *
 * Safety: every outgoing packet is inspected before it is written. A goal position outside
 * the soft limits of the target servo's MotorCalibration (or, without one, the encoder range
 * 0…4095) is refused with a message naming servo, value and limits, and never reaches the
 * bus; so is every goal and every torque-on after an emergency stop until it is cleared.
 * With torqueOffOnError a failed command, a lost link and close() switch torque off.
 *
 * The soft limits are physical: a write that changes what a goal means is never let past
 * a servo's active calibration (one narrower than the encoder range). The operating mode
 * (other than position mode), the phase and angular-resolution registers and angle limits that
 * would clamp goals out of the soft limits are refused; the
 * ID, the position offset and the midpoint calibration only go through changeId(),
 * writeRegister() and calibrateMidpoint(), which carry the calibration along (the ID: the
 * calibration follows the servo; the offset: the limits shift with it, refused when the
 * shifted limits would leave the encoder range). takeCarriedCalibrations() reports them.
 */
class BusController
{
public:
    explicit BusController(Transport &transport, BusOptions options = {});
    ~BusController();
    BusController(const BusController &) = delete;
    BusController &operator=(const BusController &) = delete;

    Transport &transport() { return m_transport; }
    const BusOptions &options() const { return m_options; }
    void setOptions(const BusOptions &o) { m_options = o; }

    /// Soft limits (and the step↔θ mapping) per servo ID.
    void setCalibrations(const std::vector<MotorCalibration> &calibrations);
    std::optional<MotorCalibration> calibration(int id) const;
    /// Checks a goal against the soft limits; the error says why it is refused.
    Status checkGoal(int id, int step) const;
    /// True when servo `id` (any servo for the broadcast ID) has soft limits narrower than
    /// the encoder range: then nothing may change how its goals map to the shaft.
    bool calibrationActive(int id) const;
    /// Calibrations moved or shifted since the last call (ID change, offset change).
    std::vector<CalibrationCarried> takeCarriedCalibrations();

    // ---- raw instructions ------------------------------------------------------------------
    Status ping(int id);
    Result<QByteArray> read(int id, int address, int length);
    /// WRITE and wait for the ack (none for broadcast or response level 0 servos: `expectAck`).
    Status write(int id, int address, const QByteArray &data, bool expectAck = true, double timeout = 0);
    Status regWrite(int id, int address, const QByteArray &data);
    Status action();
    Status syncWrite(int address, int length, const std::vector<std::pair<std::uint8_t, QByteArray>> &records);
    /// One SYNC_READ; an item per ID in request order. Error only if the link failed.
    Result<std::vector<SyncReadItem>> syncRead(int address, int length, const std::vector<int> &ids);

    // ---- servo operations ------------------------------------------------------------------
    Result<ServoInfo> identify(int id);
    /// Pings IDs first…last; each absent ID costs one timeout (no retries).
    std::vector<ServoInfo> scan(int first = 0, int last = sts::kMaxId, double timeout = 0.003);
    Result<int> readRegister(int id, const sts::Register &reg);
    /// Range-checked write of a named register; EEPROM registers use unlock → write → lock
    /// and are read back (docs/protocol.md §5.1). Writes only when the value differs. The ID
    /// and the baud rate go through changeId() and changeBaud().
    Status writeRegister(int id, const sts::Register &reg, int value);
    /// Goal position (WritePosEx at 41: acc, goal, time 0, speed), soft limits checked.
    Status setGoal(int id, int step, int speed = 0, int acceleration = 0);
    /// Both (all) goals in one SYNC_WRITE; refused as a whole if any is outside its limits.
    Status setGoals(const std::vector<GoalCommand> &goals, int speed = 0, int acceleration = 0);
    /// Torque on follows the safe start (docs/protocol.md §5.4): goal := present position first.
    Status setTorque(int id, bool on);
    /// Register 40 as the servo reports it: its own protection may have switched torque off.
    Result<bool> torqueEnabled(int id);
    /// The goal the servo is holding, read from the servo in one transaction (never from what
    /// this side last asked for, which a refusal, a failure, a torque-off, an emergency stop,
    /// the servo's own protection or a reconnect makes stale): with torque on, its goal
    /// register; with torque off it holds nothing, so its present position.
    Result<HeldGoal> heldGoal(int id);
    /// A relative move of `delta` steps from heldGoal(), soft limits checked like setGoal().
    /// With torque off nothing would move, so nothing is sent and the error says so.
    Result<JogResult> jog(int id, int delta, int speed = 0, int acceleration = 0);
    Result<sts::Feedback> feedback(int id);
    /// ID change with the unlock → write → lock-at-new-ID sequence; refuses an ID in use.
    Status changeId(int oldId, int newId);
    /// Baud-rate change (reg 6 = index): unlock → write at the old rate; then the lock is
    /// tried at the old rate and, if the servo no longer answers there, at the new one, which
    /// the link then keeps; read back. Returns the link's rate afterwards. Other servos on
    /// the bus keep their rate (with the link switched they no longer answer). True when the
    /// link switched to the new rate.
    Result<bool> changeBaud(int id, int index);
    /// Midpoint calibration (reg 40 = 128) with torque off, unlock/lock, and the check that
    /// the position then reads 2048 ± 3.
    Status calibrateMidpoint(int id);

    /// Torque off on every servo (broadcast twice, then each known ID confirmed), and latch:
    /// goals and torque-on are refused until clearEmergencyStop().
    Status emergencyStop();
    void clearEmergencyStop();
    bool emergencyStopped() const;
    /// Best-effort torque off on every known servo, then closes the transport.
    void shutdown();

    const BusCounters &counters() const;
    void resetCounters();
    /// IDs seen answering (scan, ping, reads): the ones the emergency stop confirms.
    const std::vector<int> &knownIds() const;
    bool linkLost() const;

private:
    /// What the EEPROM procedure did: the unlock, the change, the lock.
    struct EepromOutcome
    {
        Status unlocked = Ok{};
        Status written = Ok{};
        Status locked = Ok{};
    };
    /// The servo's EEPROM procedure, written once (docs/protocol.md §5.1): unlock (register
    /// 55 = 0) at `id`, `change`, lock (55 = 1) at `lockId`, the ID the servo answers at after
    /// the change. Nothing is changed when the unlock fails.
    EepromOutcome withEepromUnlocked(int id, int lockId, const std::function<Status()> &change);
    Status lockEeprom(int id);
    /// Unlock → write → lock → read back of an EEPROM register.
    Status writeEeprom(int id, const sts::Register &reg, const QByteArray &bytes, int value);
    /// Reads the register back: an error unless it holds `value`.
    Status verifyRegister(int id, const sts::Register &reg, int value);
    /// Reads the angle limits: an error when they would clamp goals out of `shifted`.
    Status angleLimitsFit(int id, const MotorCalibration &shifted);
    /// Position-offset write under an active calibration: refused when the shifted limits
    /// would not fit, else torque off, written, and the calibration shifted by what the servo
    /// reads back.
    Status writeOffset(int id, const sts::Register &reg, int value);
    /// After a write that may have moved servo `id`'s offset from `before`: shifts its
    /// calibration by what the servo now holds, or invalidates it (goals refused) when the
    /// offset cannot be read or the shifted limits do not fit.
    void followOffset(int id, int before, const QString &why);
    /// After the ID write: an active servo's calibration follows it to `newId`, unless that ID
    /// has a calibration of its own (the motor it was assigned to).
    void followId(int oldId, int newId);
    void failSafe();
    /// A command refused before the bus: counted.
    void refuse();

    Transport &m_transport;
    BusOptions m_options;
    std::unique_ptr<detail::CalibrationTracker> m_calibrations;
    std::unique_ptr<detail::SafetyGate> m_gate;
    std::unique_ptr<detail::Transactor> m_link; ///< the wire: every packet through the gate
    bool m_inFailSafe = false;
};

} // namespace dextra
