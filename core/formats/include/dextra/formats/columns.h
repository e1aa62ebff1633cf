// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QMap>
#include <QString>

#include <cstddef>
#include <new>
#include <utility>
#include <vector>

namespace dextra {

/**
 * Storage for the columns of large recordings: blocks of 2 MiB and more are aligned for and
 * advised to use transparent huge pages, so filling 10⁷ rows faults in a few hundred pages
 * instead of hundreds of thousands (a page fault is the dominant cost of loading otherwise).
 * Growing a vector leaves the new elements uninitialised: the reader writes every row it
 * keeps, so the pages are first touched, and zeroed by the kernel, in its parallel workers
 * rather than all at once in one thread's resize().
 */
template<class T>
struct LargeBlockAllocator
{
    using value_type = T;
    LargeBlockAllocator() = default;
    template<class U>
    LargeBlockAllocator(const LargeBlockAllocator<U> &) noexcept {}
    T *allocate(std::size_t n);
    void deallocate(T *p, std::size_t n) noexcept;
    template<class U, class... Args>
    void construct(U *p, Args &&...args)
    {
        if constexpr (sizeof...(Args) == 0)
            ::new (static_cast<void *>(p)) U; // default-initialised: no write
        else
            ::new (static_cast<void *>(p)) U(std::forward<Args>(args)...);
    }
    template<class U>
    bool operator==(const LargeBlockAllocator<U> &) const noexcept { return true; }
};
using ColumnValues = std::vector<double, LargeBlockAllocator<double>>;

/// One numeric column, one value per row; NaN where the row has none (a lost servo sample, no
/// flex sample yet). Never a value the file did not hold.
struct DataColumn
{
    QString name;
    ColumnValues values;
};

/// A text written into a table at a row: a command sent just before it (e.g. "goal 1 2465"), a throw.
struct DataEvent
{
    std::size_t row = 0;
    double time = 0; ///< s, the row's time
    QString text;
};

/**
 * What every table over time this program reads holds, whatever its file: numeric columns
 * with time first, the rows' events, the header's `key: value` lines and the trailer. A Dextra
 * log, a speed test's band and a Play latency log are all read into one.
 */
struct ColumnTable
{
    QString path;
    int version = 0;
    /// The header's `# key: value` lines (started_utc, transport, rate_hz, scheduling, units, …).
    QMap<QString, QString> header;
    /// columns[0] is time_s (strictly increasing).
    std::vector<DataColumn> columns;
    std::vector<DataEvent> events;
    std::size_t rows = 0;
    /// The `# summary:` trailer's key=value pairs; empty when the file was cut before it.
    QMap<QString, QString> summary;
    QString stopped; ///< the `# stopped:` reason, if any
    /// The file ended inside a row (an unplug or a crash): that partial row was dropped.
    bool truncated = false;
    /// No `# summary:` trailer: the recording did not finish (it may still be complete up to the cut).
    bool finished() const { return !summary.isEmpty(); }

    const ColumnValues &time() const { return columns.front().values; }
    int columnIndex(const QString &name) const;
};

/**
 * Rows [first, last) of `table` as a plain CSV: a `# exported from SOURCE, time T0 to T1 s`
 * line, the column names, then the values (an empty field where a row has none).
 */
QByteArray columnRangeCsv(const ColumnTable &table, std::size_t first, std::size_t last, const QString &source,
                          double t0, double t1);

} // namespace dextra
