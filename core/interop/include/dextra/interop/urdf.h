// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/designfile.h"
#include "dextra/design/provenance.h"
#include "dextra/common/servounits.h"

#include <QByteArray>

namespace dextra::interop {

/// The per-joint parameters of htchr/waveshare_servos (`waveshare_servos/WaveshareServos`, the
/// ros2_control driver written for the ST3025), derived from one motor's calibration. That driver
/// reads q = sign·(tick·2π/4096 − offset) with sign = −1 when inverted; choosing offset and
/// inverted as below makes q the design's θ_A.
struct WaveshareJoint
{
    int id = 1;
    double offset = 0;     ///< rad: stepRef·2π/4096 − direction·θ_ref
    bool inverted = false; ///< direction −1
    double min = 0;        ///< rad, θ_A at the soft limits (joint frame)
    double max = 0;

    /// The driver's joint angle for a present-position tick.
    double jointAngle(int tick) const;
};

WaveshareJoint waveshareJoint(const MotorCalibration &c);

/// ST3025 limits written into the URDF and the ros2_control fragment.
struct UrdfOptions
{
    double effort = 2.94;      ///< N·m, stall torque at 12 V (30 kg·cm)
    double motorSpacing = 0.03; ///< m between the two actuators along the motor axis
    QString port = QStringLiteral("/dev/ttyACM0");
    int baudrate = 1000000;
};

/**
 * A URDF of the hand's two actuators: per motor a revolute joint `motorN_joint` about z (the
 * angle is θ_A), limits from that motor's soft limits and the servo's torque and top speed, the
 * lever as a link with its tip at R_A, and the pulley (R_B at (L, H)) fixed to the base.
 */
Result<QByteArray> urdfModel(const DesignDocument &doc, const Provenance &provenance, const UrdfOptions &options = {});

/**
 * A xacro fragment with macro `dextra_hand_ros2_control` (params `prefix`, `port`): a
 * `<ros2_control type="system">` block for waveshare_servos with, per joint, `id`, `offset`,
 * `inverted` and the position command interface's `min`/`max`. The LeRobot-style register values
 * (`homing_offset`, `range_min`, `range_max`) are given in a comment per joint: none of the
 * Feetech ros2_control drivers reads them, and an unknown parameter only draws a warning.
 */
Result<QByteArray> ros2ControlFragment(const DesignDocument &doc, const Provenance &provenance,
                                       const UrdfOptions &options = {});

} // namespace dextra::interop
