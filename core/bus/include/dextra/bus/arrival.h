// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <vector>

namespace dextra {

/// The motors reached (or stopped short of) their goals; `time` on the caller's clock.
struct Arrival
{
    double time = 0;
    bool stalled = false;  ///< stopped moving short of the goal (a finger on the palm)
    bool timedOut = false; ///< neither within the timeout
    bool noMotion = false; ///< the motors never moved: the pose was already held
};

/// When a move counts as arrived: one definition for a throw in Play and a jog on the command line.
struct ArrivalOptions
{
    int tolerance = 3;         ///< steps from the goal that count as there
    double stallTime = 0.03;   ///< s without movement beyond the tolerance (after it began) = stalled;
                               ///< the arrival is then the last movement
    double noMotionTime = 0.1; ///< s without any movement after the command = the pose was held
    double timeout = 1.0;      ///< s
};

/**
 * Tells from encoder readings when a move arrived: every motor within the tolerance of its
 * goal, stalled short of it (moving, then still for stallTime), never moved (noMotionTime), or
 * the timeout. Times are seconds on one clock, the command's included.
 */
class ArrivalTracker
{
public:
    explicit ArrivalTracker(const ArrivalOptions &options = {}) : m_options(options) {}
    /// A new move: `goals` (steps, one per motor) commanded at `commandTime`.
    void start(std::vector<int> goals, double commandTime);
    /// One reading at `t`: `positions` in the goals' order, or null for an incomplete one.
    /// Returns the arrival once it is decided.
    std::optional<Arrival> observe(double t, const std::vector<int> *positions);

private:
    ArrivalOptions m_options;
    std::vector<int> m_goals;
    double m_commandTime = 0;
    double m_lastMove = 0;
    bool m_moved = false;
    std::vector<int> m_lastPositions;
};

} // namespace dextra
