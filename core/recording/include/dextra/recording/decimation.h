// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace dextra {

/// One pixel column of a decimated series: the extremes of the samples that fall in it.
struct MinMaxBucket
{
    double t0 = 0;           ///< the bucket's time span [t0, t1)
    double t1 = 0;
    double min = 0;          ///< smallest and largest finite value in the span
    double max = 0;
    double tMin = 0;         ///< when they occurred
    double tMax = 0;
    std::size_t count = 0;   ///< finite samples in the span (0: nothing to draw in it)
    std::size_t lost = 0;    ///< NaN samples in the span: a line must not be drawn across them
};

/**
 * A column's extremes per block of rows, in levels: level 0 summarises each kRows rows, level
 * l each kFanOut blocks of level l − 1. A pixel column holding many rows reads a few
 * summaries of the coarsest level that fits and at most kFanOut − 1 of each finer one at its
 * edges instead of every sample, so a 10⁷-row log seen whole costs about what a zoomed view
 * does. The result is the scan's: each block keeps its earliest extremes, and blocks merge in
 * order with strict comparisons, as the scan does. About 36 bytes per 64 rows: 7 % of the column.
 */
struct MinMaxBlocks
{
    static constexpr std::size_t kRows = 64;  ///< rows per block of level 0
    static constexpr std::size_t kFanOut = 8; ///< blocks of one level per block of the next
    static constexpr int kLevels = 6;         ///< blocks of 64, 512, … 2 097 152 rows
    struct Block
    {
        double min = 0;
        double max = 0;
        std::uint32_t minAt = 0; ///< row of the earliest min, from the block's first row
        std::uint32_t maxAt = 0;
        std::uint32_t count = 0; ///< finite samples (0: the block is all gap)
    };
    std::size_t rows = 0; ///< the column's length when summarised
    /// levels[l] holds one block per whole rowsPerBlock(l) rows; the rows after the last have none.
    std::vector<Block> levels[kLevels];
    static constexpr std::size_t rowsPerBlock(int level)
    {
        std::size_t n = kRows;
        for (int l = 0; l < level; ++l)
            n *= kFanOut;
        return n;
    }
};

/// The block summary of `values` (NaN samples are gaps).
MinMaxBlocks summariseMinMax(std::span<const double> values);

/**
 * Min/max decimation for drawing: [from, to) is cut into `buckets` equal spans and each keeps
 * the smallest and largest finite value of the samples in it, with their times. Whatever the
 * zoom, a one-sample spike stays visible; NaN samples (lost) are gaps, never values.
 * `time` must be increasing (a recording's time is); only the samples inside [from, to) are
 * visited (found by a search on the bucket edges), so the cost is proportional to what is on screen.
 * With `blocks` (summariseMinMax(values)), whole blocks inside a bucket are read from their
 * summary; the buckets are identical to those without it. Blocks of another length are ignored.
 */
std::vector<MinMaxBucket> decimateMinMax(std::span<const double> time, std::span<const double> values,
                                         double from, double to, int buckets, const MinMaxBlocks *blocks = nullptr);

} // namespace dextra
