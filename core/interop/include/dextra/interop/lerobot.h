// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/designfile.h"
#include "dextra/formats/lerobot.h"

#include <QByteArray>
#include <QString>

namespace dextra::interop {

/**
 * LeRobot's Feetech calibration file (core/formats: lerobot.h) against the design's motors.
 *
 * The mapping to the design's `motors` section (both sides count in present-position steps, the
 * servo's reading after its position offset, register 31):
 *   id ↔ id;  drive_mode 0 ↔ direction +1, 1 ↔ −1;  range_min/range_max ↔ min_step/max_step;
 *   homing_offset = register 31 (Present = Actual − Offset, sign-magnitude with the sign in
 *   bit 11, so |offset| ≤ 2047). The design keeps it, with LeRobot's motor name, in the
 *   top-level `"lerobot"` section (`{"<id>": {"name": …, "homing_offset": …}}`; 0 when absent).
 *   step_ref/theta_ref have no LeRobot counterpart: an import keeps the design's θ_ref and moves
 *   step_ref by (old offset − new offset), so the same lever pose keeps the same θ_A.
 */
inline constexpr char kLeRobotSection[] = "lerobot";

/// The names an export uses when the design's `lerobot` section has none: what each motor drives.
QString defaultLeRobotMotorName(int motorIndex);

/// The design's motors as a LeRobot calibration file (indent 4, like draccus). The two default
/// motors when the design has no `motors` section. An error names the motor and the field.
Result<QByteArray> leRobotCalibration(const DesignDocument &doc);

/**
 * Reads a LeRobot calibration into the design's motors, matched by `id`. Refused, with the motor
 * name, the field, the value and the limit: not an object, a missing or non-integer field, id
 * outside [0, 253] or matching no motor of the design, drive_mode not 0/1, |homing_offset| >
 * 2047, a range outside [0, 4095], range_min > range_max (a travel across the encoder's 0/4095
 * wrap), a duplicate id, or a step_ref that the changed offset would carry across the wrap.
 * Extra keys are ignored. Motors of the design that the file does not name stay as they are.
 */
Result<DesignDocument> importLeRobotCalibration(const DesignDocument &doc, const QByteArray &json);

} // namespace dextra::interop
