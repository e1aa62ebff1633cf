// SPDX-License-Identifier: GPL-3.0-or-later
// Result<T>: a value or an error, and a value taken out of it is moved, not copied.
#include "dextra/common/result.h"

#include <gtest/gtest.h>

#include <utility>

using namespace dextra;

namespace {

/// Counts how it was made: a copy of a large value (a recording's columns) must never happen
/// where a move was asked for.
struct Counted
{
    static inline int copies = 0;
    int value = 0;
    explicit Counted(int v) : value(v) {}
    Counted(const Counted &o) : value(o.value) { ++copies; }
    Counted(Counted &&o) noexcept : value(o.value) { o.value = -1; }
    Counted &operator=(const Counted &o)
    {
        value = o.value;
        ++copies;
        return *this;
    }
    Counted &operator=(Counted &&o) noexcept
    {
        value = o.value;
        o.value = -1;
        return *this;
    }
};

Result<Counted> made(int v)
{
    Counted c(v);
    return c;
}

} // namespace

TEST(Result, HoldsAValueOrAnError)
{
    const Result<int> good = 3;
    ASSERT_TRUE(good);
    EXPECT_EQ(*good, 3);
    EXPECT_TRUE(good.errorString().isEmpty());
    const Result<int> bad = Error{QStringLiteral("rA = 0 mm is below its limit 5 mm")};
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.errorString(), QStringLiteral("rA = 0 mm is below its limit 5 mm"));
}

TEST(Result, AValueIsMovedInAndOutNotCopied)
{
    Counted::copies = 0;
    Result<Counted> r = made(7);
    ASSERT_TRUE(r);
    EXPECT_EQ(Counted::copies, 0) << "returning a local into a Result";

    Counted assigned(0);
    assigned = std::move(*r); // as parseRecording() takes the log's table
    EXPECT_EQ(assigned.value, 7);
    EXPECT_EQ(Counted::copies, 0) << "std::move(*result)";

    Result<Counted> again = made(8);
    const Counted taken = std::move(again).value();
    EXPECT_EQ(taken.value, 8);
    Result<Counted> third = made(9);
    const Counted fromStar = *std::move(third);
    EXPECT_EQ(fromStar.value, 9);
    EXPECT_EQ(Counted::copies, 0) << "std::move(result).value(), *std::move(result)";

    // Read through a const Result, the value is still the one in it.
    const Result<Counted> kept = made(10);
    EXPECT_EQ(kept->value, 10);
    EXPECT_EQ((*kept).value, 10);
    EXPECT_EQ(Counted::copies, 0);
}
