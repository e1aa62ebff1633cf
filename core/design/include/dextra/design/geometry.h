// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

namespace dextra {

/**
 * The lever/pulley mechanism of one motor (paper Fig. 4B, conventions of
 * docs/model.md §1). Metres. Motor axis O_A at the origin, pulley centre
 * O_B = (l, h), lever length rA, pulley (tendon guide) radius rB.
 */
struct Geometry
{
    double rA = 0.1126;
    double rB = 0.008;
    double h = 0.1233;
    double l = 0.0069;

    Eigen::Vector2d pulleyCentre() const { return {l, h}; }
    bool operator==(const Geometry &) const = default;
};

/**
 * The exact closed-form state of the tendon for one lever angle θ_A.
 * When the lever tip is inside (or on) the pulley circle there is no tangent: `valid` is
 * false and every other field except thetaA, tip and clearance is 0 (never NaN).
 */
struct Pose
{
    bool valid = false;
    double thetaA = 0;          ///< lever angle, rad
    Eigen::Vector2d tip{0, 0};  ///< P_A, the tendon attachment on the lever tip
    Eigen::Vector2d exit{0, 0}; ///< P_B, where the straight tendon touches the pulley
    double thetaB = 0;          ///< polar angle of P_B about O_B, unwrapped to (-3π/2, π/2]
    double tangentLength = 0;   ///< |P_A P_B|, m
    double wrap = 0;            ///< wrap angle over the pulley up to its right-most point, = -θ_B
    double length = 0;          ///< tendon length up to a constant: tangentLength + rB·wrap, m
    double cosPhi = 0;          ///< pulling efficiency factor (Eq. 5)
    double clearance = 0;       ///< |O_B − P_A| − rB: how far the tip is from the pulley rim, m
};

/// Closed-form pose for one lever angle. Pure, allocation-free, noexcept; a few hundred ns.
Pose evaluatePose(const Geometry &g, double thetaA) noexcept;

/**
 * The smallest tip–pulley-rim clearance |O_B − P_A(θ)| − rB for θ in [a, b], in closed form:
 * the distance is smallest where the lever points at the pulley centre. `*where` gets that θ.
 */
double minClearanceOver(const Geometry &g, double a, double b, double *where = nullptr) noexcept;

/// Direction of the lever tip's velocity for growing θ_A: (−sin θ_A, cos θ_A).
inline Eigen::Vector2d leverVelocityDirection(double thetaA)
{
    return {-std::sin(thetaA), std::cos(thetaA)};
}

} // namespace dextra
