// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/buscontroller.h"
#include "dextra/common/result.h"
#include "dextra/common/servounits.h"

#include <QString>

#include <map>
#include <optional>
#include <vector>

namespace dextra::detail {

/**
 * The soft limits (and the step ↔ θ mapping) the controller holds per servo ID, and how they
 * follow the servos: an ID change moves a calibration to the new ID, an offset change shifts it
 * (present = shaft − offset), and one that cannot follow is invalid, its goals refused, until a
 * different calibration replaces it. Every move is reported once (takeCarried()).
 */
class CalibrationTracker
{
public:
    void set(const std::vector<MotorCalibration> &calibrations);
    std::optional<MotorCalibration> get(int id) const;
    const std::map<int, MotorCalibration> &all() const { return m_calibrations; }
    /// Soft limits narrower than the encoder range for `id` (for the broadcast ID: any servo):
    /// then nothing may change how its goals map to the shaft.
    bool active(int id) const;
    /// The servo's calibration no longer fits after an offset change (`id` or, for the
    /// broadcast ID, any such servo): the ID to name in a refusal.
    std::optional<int> invalid(int id) const;

    /// `id`'s calibration for an offset change of `delta` steps; an error when the shifted
    /// limits would leave 0…4095.
    Result<MotorCalibration> shifted(int id, int delta) const;
    /// The offset moved by `delta` (`why` says how): shifts the calibration, or invalidates it
    /// (with `reason`) when the shifted limits do not fit; reported.
    void followOffset(int id, const Result<MotorCalibration> &shiftedCalibration, const QString &why);
    /// The servo now answers at `newId`: an active calibration follows it, unless that ID has a
    /// calibration of its own (the motor it was assigned to). True when it moved.
    bool followId(int oldId, int newId);

    std::vector<CalibrationCarried> takeCarried();

private:
    void carry(int previousId, const MotorCalibration &c, const QString &text);

    std::map<int, MotorCalibration> m_calibrations;
    std::vector<int> m_invalid; ///< IDs whose calibration no longer fits after an offset change
    std::vector<CalibrationCarried> m_carried;
};

/// Soft limits narrower than the encoder's 0…4095.
bool narrowerThanEncoder(const MotorCalibration &c);

} // namespace dextra::detail
