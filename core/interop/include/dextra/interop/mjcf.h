// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/designfile.h"
#include "dextra/design/provenance.h"
#include "dextra/design/stroke.h"

#include <QByteArray>

namespace dextra::interop {

/// What the design does not say about the finger and the servo: the MJCF's assumptions.
struct MjcfOptions
{
    double fingerRun = 0.05;        ///< m: straight tendon from the pulley's right-most point up to the finger
    double fingerStiffness = 50;    ///< N/m: the elastic return of the finger, a spring on the slider
    double fingerDamping = 1;       ///< N·s/m
    double fingerMass = 0.005;      ///< kg
    double leverMass = 0.01;        ///< kg
    double servoKp = 5;             ///< N·m/rad: the position actuator's gain
    double servoStallTorque = 2.94; ///< N·m: ST3025 at 12 V (30 kg·cm), the actuator's force range
};

/// Names the exported model uses; the motor's hinge is joint 0 and the flexion tendon tendon 0.
inline constexpr char kMjcfMotorJoint[] = "motor";
inline constexpr char kMjcfFingerJoint[] = "finger_pull";
inline constexpr char kMjcfTendon[] = "flexion";
inline constexpr char kMjcfActuator[] = "servo";

/**
 * The actuator of motor 1 as a MuJoCo 2.2 model (MJCF), metres and radians, motor axis = z at
 * the origin, x right, y up (docs/model.md §1.1). A hinge with the lever (qpos = θ_A), the pulley as
 * a wrapping cylinder with a side site on its right, a spatial tendon lever tip → pulley →
 * finger anchor, the finger as a slider (qpos = pulled length, towards the pulley) with its
 * elastic return as the joint's spring, and a position actuator within the motor's soft limits.
 * The tendon's length is ℓ(θ_A) + fingerRun − pulled; it may not exceed its length at θ_A0, so
 * the lever pulls the finger. Error when the soft limits do not cover the stroke.
 */
Result<QByteArray> mjcfModel(const DesignDocument &doc, const Stroke &stroke, const Provenance &provenance,
                             const MjcfOptions &options = {});

} // namespace dextra::interop
