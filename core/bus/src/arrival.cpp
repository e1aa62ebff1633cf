// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/arrival.h"

#include <cstdlib>

namespace dextra {

void ArrivalTracker::start(std::vector<int> goals, double commandTime)
{
    m_goals = std::move(goals);
    m_commandTime = commandTime;
    m_lastMove = commandTime;
    m_moved = false;
    m_lastPositions.clear();
}

std::optional<Arrival> ArrivalTracker::observe(double t, const std::vector<int> *positions)
{
    bool all = positions != nullptr && positions->size() == m_goals.size();
    if (all) {
        for (std::size_t i = 0; i < m_goals.size(); ++i)
            if (std::abs((*positions)[i] - m_goals[i]) > m_options.tolerance)
                all = false;
        // Movement counts only beyond the tolerance from where the motors last were seen
        // moving: a motor pressing the finger on the palm creeps a step now and then, and
        // that must not postpone "stalled".
        if (m_lastPositions.empty()) {
            m_lastPositions = *positions;
        } else {
            for (std::size_t i = 0; i < positions->size(); ++i) {
                if (std::abs((*positions)[i] - m_lastPositions[i]) > m_options.tolerance) {
                    m_moved = true;
                    m_lastMove = t;
                    m_lastPositions = *positions;
                    break;
                }
            }
        }
    }
    if (all) {
        // At the goal without having moved: the hand already held this pose (a tie after a
        // beat with the same answer), nothing to time. Polls come every few ms and no motor
        // moves before its response latency, so a real move is always seen moving first.
        Arrival a{t, false, false};
        a.noMotion = !m_moved;
        return a;
    }
    if (!m_moved && t - m_commandTime >= m_options.noMotionTime) {
        // Nothing moved well past the response latency: the hand already showed this pose
        // (e.g. a tie after a beat with the same answer), stopped short on the palm.
        Arrival a{t, false, false};
        a.noMotion = true;
        return a;
    }
    if (m_moved && t - m_lastMove >= m_options.stallTime)
        return Arrival{m_lastMove, true, false};
    if (t - m_commandTime >= m_options.timeout)
        return Arrival{t, false, true};
    return std::nullopt;
}

} // namespace dextra
