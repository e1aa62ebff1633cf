// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrationtracker.h"

#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>

#include <algorithm>

namespace dextra::detail {

bool narrowerThanEncoder(const MotorCalibration &c)
{
    return c.minStep > 0 || c.maxStep < kStepsPerTurn - 1;
}

void CalibrationTracker::set(const std::vector<MotorCalibration> &calibrations)
{
    std::map<int, MotorCalibration> next;
    for (const MotorCalibration &c : calibrations)
        next[c.id] = c;
    // An invalidated calibration stays refused until a different one replaces it: sending
    // the same stale limits again (a design re-sync) must not revive them.
    std::erase_if(m_invalid, [&](int id) {
        const auto before = m_calibrations.find(id);
        const auto after = next.find(id);
        return after == next.end() || before == m_calibrations.end() || !(before->second == after->second);
    });
    m_calibrations = std::move(next);
}

std::optional<MotorCalibration> CalibrationTracker::get(int id) const
{
    const auto it = m_calibrations.find(id);
    if (it == m_calibrations.end())
        return std::nullopt;
    return it->second;
}

bool CalibrationTracker::active(int id) const
{
    if (id == sts::kBroadcastId)
        return std::any_of(m_calibrations.begin(), m_calibrations.end(),
                           [](const auto &entry) { return narrowerThanEncoder(entry.second); });
    const auto c = get(id);
    return c && narrowerThanEncoder(*c);
}

std::optional<int> CalibrationTracker::invalid(int id) const
{
    for (int bad : m_invalid)
        if (id == bad || id == sts::kBroadcastId)
            return bad;
    return std::nullopt;
}

Result<MotorCalibration> CalibrationTracker::shifted(int id, int delta) const
{
    MotorCalibration c = *get(id);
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

void CalibrationTracker::followOffset(int id, const Result<MotorCalibration> &shiftedCalibration, const QString &why)
{
    if (!shiftedCalibration) {
        if (std::find(m_invalid.begin(), m_invalid.end(), id) == m_invalid.end())
            m_invalid.push_back(id);
        carry(id, *get(id),
              QCoreApplication::translate("dextra", "%1; its calibration no longer holds (%2): goals for it are refused "
                                                    "until it is calibrated again").arg(why, shiftedCalibration.errorString()));
        return;
    }
    const MotorCalibration &c = shiftedCalibration.value();
    m_calibrations[id] = c;
    carry(id, c,
          QCoreApplication::translate("dextra", "%1; its calibration moved with it: soft limits %2…%3, reference step %4")
              .arg(why).arg(c.minStep).arg(c.maxStep).arg(c.stepRef));
}

bool CalibrationTracker::followId(int oldId, int newId)
{
    const auto old = get(oldId);
    if (!old || get(newId))
        return false; // uncalibrated, or it takes on the calibration of the motor whose ID it now has
    MotorCalibration moved = *old;
    moved.id = newId;
    m_calibrations.erase(oldId);
    m_calibrations[newId] = moved;
    for (int &bad : m_invalid)
        if (bad == oldId)
            bad = newId;
    carry(oldId, moved,
          QCoreApplication::translate("dextra", "servo %1 is now ID %2; its calibration (soft limits %3…%4) moved with it")
              .arg(oldId).arg(newId).arg(moved.minStep).arg(moved.maxStep));
    return true;
}

void CalibrationTracker::carry(int previousId, const MotorCalibration &c, const QString &text)
{
    m_carried.push_back({previousId, c, text});
}

std::vector<CalibrationCarried> CalibrationTracker::takeCarried()
{
    return std::exchange(m_carried, {});
}

} // namespace dextra::detail
