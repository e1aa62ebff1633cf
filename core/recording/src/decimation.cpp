// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/recording/decimation.h"

#include <algorithm>
#include <cmath>

namespace dextra {

namespace {

/// A bucket while it is filled: rows, not times, so that merging a block reads no time (a
/// time looked up for every block whose extreme wins is a cache miss each); the two times are
/// read once, at the end.
struct Extremes
{
    double min = 0;
    double max = 0;
    std::size_t minRow = 0;
    std::size_t maxRow = 0;
    std::size_t count = 0;
    std::size_t lost = 0;
};

/// Adds a finite sample or a block summary that comes after everything `e` holds: strict
/// comparisons keep the earliest extremes.
inline void add(Extremes &e, double min, std::size_t minRow, double max, std::size_t maxRow, std::size_t count)
{
    if (e.count == 0 || min < e.min) {
        e.min = min;
        e.minRow = minRow;
    }
    if (e.count == 0 || max > e.max) {
        e.max = max;
        e.maxRow = maxRow;
    }
    e.count += count;
}

void addRows(Extremes &e, std::span<const double> values, std::size_t from, std::size_t to)
{
    for (std::size_t i = from; i < to; ++i) {
        if (std::isfinite(values[i]))
            add(e, values[i], i, values[i], i, 1);
        else
            ++e.lost;
    }
}

/// The first index at or after `from` whose time is ≥ t, searched from `guess`: a gallop
/// outwards from the guess, then a binary search in the bracket found. A log's rows come at a
/// steady rate, so a guess from the rate is a row or two off and the search touches two or
/// three cache lines, where a binary search over the rest of a 10⁷-row column starts with a
/// dozen cache misses per bucket.
std::size_t firstAtOrAfter(std::span<const double> time, std::size_t from, double t, std::size_t guess)
{
    std::size_t low = from, high = time.size(); // the answer is in [low, high]
    guess = std::clamp(guess, from, time.size());
    if (guess < time.size() && time[guess] < t) {
        low = guess + 1;
        for (std::size_t step = 1; low < high; step *= 2) {
            const std::size_t probe = std::min(high, low + step) - 1;
            if (time[probe] >= t) {
                high = probe;
                break;
            }
            low = probe + 1;
        }
    } else {
        high = guess;
        for (std::size_t step = 1; low < high; step *= 2) {
            const std::size_t probe = high - std::min(step, high - low);
            if (time[probe] < t) {
                low = probe + 1;
                break;
            }
            high = probe;
        }
    }
    const auto begin = time.begin() + std::ptrdiff_t(low), end = time.begin() + std::ptrdiff_t(high);
    return std::size_t(std::lower_bound(begin, end, t) - time.begin());
}

/// Merges `block`, which starts `offset` rows after `into` starts and comes after everything
/// `into` holds: strict comparisons keep the earliest extremes.
inline void mergeBlock(MinMaxBlocks::Block &into, const MinMaxBlocks::Block &block, std::uint32_t offset)
{
    if (block.count == 0)
        return;
    if (into.count == 0) {
        into = block;
        into.minAt += offset;
        into.maxAt += offset;
        return;
    }
    if (block.min < into.min) {
        into.min = block.min;
        into.minAt = block.minAt + offset;
    }
    if (block.max > into.max) {
        into.max = block.max;
        into.maxAt = block.maxAt + offset;
    }
    into.count += block.count;
}

/// Adds rows [from, to), through the coarsest whole blocks of `level` and below.
void addRange(Extremes &e, std::span<const double> values, const MinMaxBlocks &blocks, int level, std::size_t from,
              std::size_t to)
{
    if (level < 0) {
        addRows(e, values, from, to);
        return;
    }
    const std::size_t n = MinMaxBlocks::rowsPerBlock(level);
    const std::vector<MinMaxBlocks::Block> &summaries = blocks.levels[level];
    const std::size_t first = (from + n - 1) / n, end = std::min(to / n, summaries.size());
    if (first >= end) {
        addRange(e, values, blocks, level - 1, from, to);
        return;
    }
    addRange(e, values, blocks, level - 1, from, first * n);
    for (std::size_t b = first; b < end; ++b) {
        const MinMaxBlocks::Block &s = summaries[b];
        e.lost += n - s.count;
        if (s.count > 0)
            add(e, s.min, b * n + s.minAt, s.max, b * n + s.maxAt, s.count);
    }
    addRange(e, values, blocks, level - 1, end * n, to);
}

} // namespace

MinMaxBlocks summariseMinMax(std::span<const double> values)
{
    constexpr std::size_t rows = MinMaxBlocks::kRows, fan = MinMaxBlocks::kFanOut;
    MinMaxBlocks out;
    out.rows = values.size();
    out.levels[0].resize(values.size() / rows);
    for (std::size_t b = 0; b < out.levels[0].size(); ++b) {
        MinMaxBlocks::Block &k = out.levels[0][b];
        const double *v = values.data() + b * rows;
        for (std::size_t i = 0; i < rows; ++i)
            if (std::isfinite(v[i]))
                mergeBlock(k, MinMaxBlocks::Block{v[i], v[i], 0, 0, 1}, std::uint32_t(i));
    }
    for (int level = 1; level < MinMaxBlocks::kLevels; ++level) {
        const std::vector<MinMaxBlocks::Block> &finer = out.levels[level - 1];
        std::vector<MinMaxBlocks::Block> &coarser = out.levels[level];
        coarser.resize(finer.size() / fan);
        const std::uint32_t n = std::uint32_t(MinMaxBlocks::rowsPerBlock(level - 1));
        for (std::size_t b = 0; b < coarser.size(); ++b)
            for (std::size_t i = 0; i < fan; ++i)
                mergeBlock(coarser[b], finer[b * fan + i], std::uint32_t(i) * n);
    }
    return out;
}

std::vector<MinMaxBucket> decimateMinMax(std::span<const double> time, std::span<const double> values,
                                         double from, double to, int buckets, const MinMaxBlocks *blocks)
{
    std::vector<MinMaxBucket> out;
    if (buckets <= 0 || !(to > from) || time.size() != values.size())
        return out;
    if (blocks && blocks->rows != values.size())
        blocks = nullptr;
    out.resize(std::size_t(buckets));
    const double width = (to - from) / buckets;
    for (int b = 0; b < buckets; ++b) {
        out[std::size_t(b)].t0 = from + b * width;
        out[std::size_t(b)].t1 = b + 1 == buckets ? to : from + (b + 1) * width;
    }
    // Each bucket's samples are a contiguous index range (time increases): find its end by a
    // search on the bucket's edge, then take its whole blocks from their summaries and scan
    // the rows at its edges.
    std::size_t i = std::size_t(std::lower_bound(time.begin(), time.end(), from) - time.begin());
    const double rowsPerSecond = time.size() > 1 && time.back() > time.front()
                                     ? double(time.size() - 1) / (time.back() - time.front()) : 0.0;
    for (MinMaxBucket &k : out) {
        const double ahead = i < time.size() ? std::max(0.0, (k.t1 - time[i]) * rowsPerSecond) : 0.0;
        const std::size_t guess = i + std::size_t(std::min(ahead, double(time.size())));
        const std::size_t stop = firstAtOrAfter(time, i, k.t1, guess);
        Extremes e;
        if (blocks)
            addRange(e, values, *blocks, MinMaxBlocks::kLevels - 1, i, stop);
        else
            addRows(e, values, i, stop);
        k.lost = e.lost;
        if (e.count > 0) {
            k.min = e.min;
            k.max = e.max;
            k.tMin = time[e.minRow];
            k.tMax = time[e.maxRow];
            k.count = e.count;
        }
        i = stop;
    }
    return out;
}

} // namespace dextra
