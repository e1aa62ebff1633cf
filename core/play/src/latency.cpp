// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/play/latency.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dextra::play {

void LatencyStats::add(double seconds)
{
    if (std::isfinite(seconds))
        m_samples.push_back(seconds);
}

double LatencyStats::mean() const
{
    if (m_samples.empty())
        return 0;
    return std::accumulate(m_samples.begin(), m_samples.end(), 0.0) / double(m_samples.size());
}

double LatencyStats::stddev() const
{
    if (m_samples.size() < 2)
        return 0;
    const double m = mean();
    double s = 0;
    for (double v : m_samples)
        s += (v - m) * (v - m);
    return std::sqrt(s / double(m_samples.size() - 1));
}

double LatencyStats::min() const
{
    return m_samples.empty() ? 0 : *std::min_element(m_samples.begin(), m_samples.end());
}

double LatencyStats::max() const
{
    return m_samples.empty() ? 0 : *std::max_element(m_samples.begin(), m_samples.end());
}

double LatencyStats::percentile(double q) const
{
    if (m_samples.empty() || !std::isfinite(q))
        return 0;
    std::vector<double> v = m_samples;
    std::sort(v.begin(), v.end());
    const double pos = std::clamp(q, 0.0, 100.0) / 100.0 * double(v.size() - 1);
    const std::size_t lo = std::size_t(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
}

std::vector<int> histogram(const std::vector<double> &samples, double binWidth, int bins)
{
    std::vector<int> h(std::size_t(std::max(bins, 0)) + 1, 0);
    if (!(binWidth > 0) || !std::isfinite(binWidth) || bins <= 0)
        return h;
    for (double v : samples) {
        if (!std::isfinite(v))
            continue;
        const double k = std::floor(std::max(v, 0.0) / binWidth);
        h[k >= double(bins) ? std::size_t(bins) : std::size_t(k)] += 1;
    }
    return h;
}

LatencyRecord latencyRecord(const ThrowLatency &l)
{
    LatencyRecord r;
    r.throwIndex = l.throwIndex;
    r.human = symbolName(l.human);
    r.hand = symbolName(l.hand);
    r.outcome = outcomeName(l.outcome);
    r.confidence = l.confidence;
    r.senderTime = l.senderTime;
    r.received = l.received;
    r.sent = l.sent;
    r.toCommand = l.toCommand;
    r.toArrival = l.toArrival;
    r.total = l.total();
    r.stalled = l.stalled;
    r.superseded = l.superseded;
    r.timedOut = l.timedOut;
    r.noMotion = l.noMotion;
    r.output = l.output;
    r.error = l.error;
    return r;
}

} // namespace dextra::play
