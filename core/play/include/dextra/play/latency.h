// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/play/game.h"
#include "dextra/formats/latencylog.h"

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace dextra::play {

/**
 * The timing of one throw (paper Fig. 2's budget: ≈ 20 ms inference + hand motion against
 * ≈ 200 ms of human perception).
 *
 * - toCommand: prediction received (the datagram read, the key pressed) → the hand's command
 *   handed to the output (bus packet written, firmware byte written), on the host's
 *   monotonic clock.
 * - toArrival: command → the encoders reached the target pose (or stalled on the palm), on
 *   the output's own clock: the wall clock for a serial bus, the simulator's clock for the
 *   simulated hand (its virtual clock in tests). Only outputs with encoders have it, and
 *   not when the pose was already held (noMotion).
 * - total = toCommand + toArrival.
 */
struct ThrowLatency
{
    std::uint64_t throwIndex = 0;
    Symbol human = Symbol::Rock;
    Symbol hand = Symbol::Rock;
    Outcome outcome = Outcome::Tie;
    double confidence = 1;
    std::optional<double> senderTime;  ///< ms, the sender's clock
    double received = 0;               ///< s, monotonicSeconds()
    bool sent = false;                 ///< false: the output refused or failed
    double toCommand = 0;              ///< s
    std::optional<double> toArrival;   ///< s
    bool stalled = false;              ///< arrival = the motors stopped short (palm contact)
    bool superseded = false;           ///< a newer throw came before arrival
    bool timedOut = false;             ///< no arrival within the output's arrival timeout
    bool noMotion = false;             ///< the pose was already held: nothing to measure
    QString output;                    ///< "sim", "bus", "gesture"
    QString error;                     ///< why it was not sent

    std::optional<double> total() const
    {
        return toArrival ? std::optional<double>(toCommand + *toArrival) : std::nullopt;
    }
};

/// Running statistics of one latency figure (seconds). Keeps every sample (a show is
/// thousands of throws, not millions) so percentiles are exact.
class LatencyStats
{
public:
    void add(double seconds);
    void clear() { m_samples.clear(); }
    std::size_t count() const { return m_samples.size(); }
    double mean() const;       ///< 0 when empty
    double stddev() const;     ///< sample σ, 0 with fewer than two samples
    double min() const;
    double max() const;
    /// Linear-interpolated percentile, q in [0, 100]; 0 when empty.
    double percentile(double q) const;
    const std::vector<double> &samples() const { return m_samples; }

private:
    std::vector<double> m_samples;
};

/// Histogram of `samples`: `bins` bins of `binWidth` s from 0; the last entry counts
/// everything at or beyond bins·binWidth (the overflow bin). Size bins + 1.
std::vector<int> histogram(const std::vector<double> &samples, double binWidth, int bins);

/// The throw as the latency log holds it (formats/latencylog.h).
LatencyRecord latencyRecord(const ThrowLatency &l);

} // namespace dextra::play
