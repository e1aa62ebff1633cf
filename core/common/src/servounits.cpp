// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/common/servounits.h"

#include <QCoreApplication>

#include <cmath>

namespace dextra {

double MotorCalibration::stepToTheta(double step) const
{
    return thetaRef + direction * (step - stepRef) * kRadPerStep;
}

int MotorCalibration::thetaToStep(double thetaA) const
{
    return stepRef + direction * static_cast<int>(std::lround((thetaA - thetaRef) / kRadPerStep));
}

Status MotorCalibration::validate() const
{
    const auto err = [this](const QString &what) {
        return Error{QCoreApplication::translate("dextra", "motor %1: %2").arg(id).arg(what)};
    };
    if (id < 0 || id > 253)
        return err(QCoreApplication::translate("dextra", "id must be in [0, 253], got %1").arg(id));
    if (direction != 1 && direction != -1)
        return err(QCoreApplication::translate("dextra", "direction must be 1 or -1, got %1").arg(direction));
    if (stepRef < 0 || stepRef >= kStepsPerTurn)
        return err(QCoreApplication::translate("dextra", "step_ref must be in [0, 4095], got %1").arg(stepRef));
    if (!std::isfinite(thetaRef))
        return err(QCoreApplication::translate("dextra", "theta_ref must be finite"));
    if (minStep < 0 || maxStep >= kStepsPerTurn || minStep > maxStep)
        return err(QCoreApplication::translate("dextra", "soft limits need 0 ≤ min_step ≤ max_step ≤ 4095, got [%1, %2]")
                       .arg(minStep).arg(maxStep));
    return Ok{};
}

MotorCalibration MotorCalibration::defaultFor(int motorIndex)
{
    MotorCalibration c;
    c.id = motorIndex + 1;
    c.direction = motorIndex == 0 ? 1 : -1;
    return c;
}

FirmwarePositions firmwarePositions(int motorIndex)
{
    const double pi = std::numbers::pi;
    if (motorIndex == 0) {
        const int ext = int(std::lround(2047 + 2047 * (0.11 + 0.0662 + 0.035) / pi));
        return {ext, ext + 280};
    }
    const int ext = int(std::lround(2047 - 2047 * (0.11 + 0.0662) / pi));
    return {ext, ext - 260};
}

} // namespace dextra
