// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"

#include <QByteArray>
#include <QString>

#include <vector>

/**
 * LeRobot's Feetech calibration file (huggingface/lerobot `MotorCalibration`, written by draccus;
 * docs/formats.md §8): one JSON object keyed by motor name, per motor exactly
 * `{id, drive_mode, homing_offset, range_min, range_max}` as integers. How it maps to the
 * design's calibrations is core/interop's (lerobot.h); this is the file itself.
 */
namespace dextra {

constexpr int kLeRobotMaxHomingOffset = 2047; ///< 11-bit magnitude of register 31
constexpr int kLeRobotMaxTick = 4095;         ///< STS3215/ST3025 single-turn readings 0…4095

struct LeRobotMotor
{
    QString name;
    int id = 0;
    int driveMode = 0;    ///< 0 or 1
    int homingOffset = 0; ///< register 31, |offset| ≤ 2047
    int rangeMin = 0;     ///< present-position ticks, 0…4095
    int rangeMax = 0;

    bool operator==(const LeRobotMotor &) const = default;
};

/// The file as draccus writes it: the fields in declaration order, indent 4, so that a diff of
/// the two files shows no reordering.
QByteArray serializeLeRobotCalibration(const std::vector<LeRobotMotor> &motors);

/**
 * The motors of a LeRobot calibration, in the file's order. Refused, naming the motor, the
 * field, the value and the limit: not an object keyed by name, a motor that is not an object, a
 * missing or non-integer field, id outside [0, 253], drive_mode not 0/1, |homing_offset| > 2047,
 * a range outside [0, 4095], range_min > range_max (a travel across the encoder's wrap), an id
 * used twice, no motor at all. Extra keys are ignored.
 */
Result<std::vector<LeRobotMotor>> parseLeRobotCalibration(const QByteArray &json);

} // namespace dextra
