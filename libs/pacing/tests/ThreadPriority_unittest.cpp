// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/pacing/ThreadPriority.h>

#include <algorithm>
#include <thread>

using marco::pacing::lowerThisThreadPriority;
using marco::pacing::thisThreadIsBatch;
using marco::pacing::thisThreadNiceness;

#ifdef __linux__
TEST(ThreadPriority, LoweringAThreadLeavesTheOthersAsTheyWere)
{
    const int before = thisThreadNiceness();
    int inside = before;
    bool lowered = false, batch = false;
    std::thread background(
        [&]
        {
            lowered = lowerThisThreadPriority(5);
            inside = thisThreadNiceness();
            batch = thisThreadIsBatch();
        });
    background.join();
    EXPECT_TRUE(lowered);
    EXPECT_EQ(inside, std::min(19, before + 5));
    EXPECT_TRUE(batch);
    EXPECT_EQ(thisThreadNiceness(), before);  // this thread's own is untouched
    EXPECT_FALSE(thisThreadIsBatch());
}
#endif

TEST(ThreadPriority, ANicenessOutsideTheRangeIsRefused)
{
    const int before = thisThreadNiceness();
    EXPECT_FALSE(lowerThisThreadPriority(-1));  // raising it needs privileges: never asked for
    EXPECT_FALSE(lowerThisThreadPriority(20));
    EXPECT_EQ(thisThreadNiceness(), before);
}
