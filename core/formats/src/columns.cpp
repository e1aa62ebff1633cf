// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/columns.h"

#include "dextra/formats/csv.h"

#include <cstdlib>

#include <sys/mman.h>

namespace dextra {

template<class T>
T *LargeBlockAllocator<T>::allocate(std::size_t n)
{
    constexpr std::size_t kHugePage = std::size_t(2) << 20;
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) {
        if (void *p = std::malloc(bytes))
            return static_cast<T *>(p);
        throw std::bad_alloc();
    }
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void *p = std::aligned_alloc(kHugePage, rounded);
    if (!p)
        throw std::bad_alloc();
    ::madvise(p, rounded, MADV_HUGEPAGE); // advice only: without huge pages it still works
    return static_cast<T *>(p);
}

template<class T>
void LargeBlockAllocator<T>::deallocate(T *p, std::size_t) noexcept
{
    std::free(p);
}

template struct LargeBlockAllocator<double>;

int ColumnTable::columnIndex(const QString &name) const
{
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i].name == name)
            return int(i);
    return -1;
}

QByteArray columnRangeCsv(const ColumnTable &table, std::size_t first, std::size_t last, const QString &source,
                          double t0, double t1)
{
    QByteArray out = "# exported from " + source.toUtf8() + ", time " + csv::general(t0, 12) + " to "
                     + csv::general(t1, 12) + " s\n";
    for (std::size_t c = 0; c < table.columns.size(); ++c)
        out += (c ? "," : "") + table.columns[c].name.toUtf8();
    out += '\n';
    for (std::size_t i = first; i < last && i < table.rows; ++i) {
        for (std::size_t c = 0; c < table.columns.size(); ++c)
            out += (c ? "," : "") + csv::general(table.columns[c].values[i], 12);
        out += '\n';
    }
    return out;
}

} // namespace dextra
