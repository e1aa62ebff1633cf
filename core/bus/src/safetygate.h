// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "calibrationtracker.h"

#include "dextra/common/result.h"

#include <QByteArray>
#include <QString>

#include <map>
#include <optional>
#include <vector>

namespace dextra::detail {

/**
 * What every packet passes before it reaches the bus. A goal outside the soft limits of its
 * servo (or, without a calibration, the encoder range) is refused, and so is every goal and
 * every torque-on after an emergency stop, a torque-on whose goal register holds a goal outside
 * the limits, and a write that would change how goals map to the shaft of a calibrated servo
 * (mode, phase, resolution, angle limits that clamp goals out of the limits, and, unless the
 * controller carries the calibration along, the ID, the offset and the midpoint calibration).
 * It remembers what the servos' goal registers and REG_WRITE buffers hold from what went out.
 */
class SafetyGate
{
public:
    /// One data block of a WRITE, REG_WRITE or SYNC_WRITE: what `target` gets at `address`.
    struct WriteBlock
    {
        int target = 0;
        int address = 0;
        QByteArray data;
    };
    static Result<std::vector<WriteBlock>> writeBlocks(const QByteArray &packet);

    explicit SafetyGate(const CalibrationTracker &calibrations) : m_calibrations(calibrations) {}

    /// Checks a goal against the soft limits (and the emergency stop); the error says why.
    Status checkGoal(int id, int step) const;
    /// Error when `packet` may not be sent, saying why.
    Status check(const QByteArray &packet) const;
    /// After `packet` went out: what the goal registers and REG_WRITE buffers now hold.
    void recordWritten(const QByteArray &packet);
    /// The error for a write of `data` at `address` to `target` that would change the goal ↔
    /// shaft mapping under an active calibration.
    std::optional<QString> mappingChange(int target, int address, const QByteArray &data) const;

    /// Goals and torque-on refused until clearStop().
    void stop() { m_stopped = true; }
    void clearStop() { m_stopped = false; }
    bool stopped() const { return m_stopped; }
    /// While raised, the ID, offset and midpoint writes pass: the controller is carrying the
    /// calibration along (changeId(), writeOffset(), calibrateMidpoint()).
    void setCarrying(bool carrying) { m_carrying = carrying; }
    /// The servo now answers at `newId`: what its goal register and REG_WRITE buffer hold follows.
    void followId(int oldId, int newId);

private:
    Status checkBlock(const WriteBlock &block) const;
    /// The servo clamps goals into its angle limits (9, 11): a min above the soft maximum or a
    /// max below the soft minimum would move a goal out of the soft limits.
    std::optional<QString> angleLimitOutside(int target, int reg, int value) const;

    const CalibrationTracker &m_calibrations;
    bool m_stopped = false;
    bool m_carrying = false;
    std::map<int, int> m_heldGoals;               ///< per ID: the goal its register holds, as far as written here
    std::map<int, WriteBlock> m_pendingRegWrites; ///< per ID: the REG_WRITE waiting for ACTION
};

/// The angle-limit register `reg` (9 or 11) holding `value` would clamp goals inside `c`'s soft
/// limits out of them.
bool angleLimitClamps(int reg, int value, const MotorCalibration &c);

} // namespace dextra::detail
