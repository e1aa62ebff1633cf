// SPDX-License-Identifier: GPL-3.0-or-later
// When a move counts as arrived: the one test a throw in Play and a jog on the command line use.
#include "dextra/bus/arrival.h"

#include <gtest/gtest.h>

using namespace dextra;

TEST(ArrivalTracker, APoseAlreadyHeldIsNoMotionAndARealMoveIsAnArrival)
{
    ArrivalTracker held;
    held.start({2465, 1672}, 1.0);
    // The first poll, 2 ms after the command: both motors already within 3 steps of the goals.
    const std::vector<int> there{2463, 1673};
    auto a = held.observe(1.002, &there);
    ASSERT_TRUE(a);
    EXPECT_TRUE(a->noMotion);
    EXPECT_FALSE(a->timedOut);

    ArrivalTracker moving;
    moving.start({2465, 1672}, 1.0);
    const std::vector<int> start{2185, 1932};
    EXPECT_FALSE(moving.observe(1.002, &start));
    const std::vector<int> halfway{2300, 1800};
    EXPECT_FALSE(moving.observe(1.040, &halfway));
    a = moving.observe(1.080, &there);
    ASSERT_TRUE(a);
    EXPECT_FALSE(a->noMotion);
    EXPECT_FALSE(a->stalled);
    EXPECT_DOUBLE_EQ(a->time, 1.080);
}

TEST(ArrivalTracker, AMoveThatStopsShortIsStalledAtItsLastMovementAndNothingIsATimeout)
{
    ArrivalTracker palm;
    palm.start({2465}, 0.0);
    const std::vector<int> start{2185}, onThePalm{2440};
    EXPECT_FALSE(palm.observe(0.010, &start));
    EXPECT_FALSE(palm.observe(0.050, &onThePalm));
    EXPECT_FALSE(palm.observe(0.070, &onThePalm)); // still within the stall time
    auto a = palm.observe(0.081, &onThePalm);
    ASSERT_TRUE(a);
    EXPECT_TRUE(a->stalled);
    EXPECT_DOUBLE_EQ(a->time, 0.050);

    // Readings that did not arrive intact are no movement: past the no-motion time the move
    // is over without having started, never an arrival.
    ArrivalTracker silent;
    silent.start({2465}, 0.0);
    EXPECT_FALSE(silent.observe(0.05, nullptr));
    a = silent.observe(0.1, nullptr);
    ASSERT_TRUE(a);
    EXPECT_TRUE(a->noMotion);
    EXPECT_FALSE(a->stalled);
}
