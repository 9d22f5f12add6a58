// SPDX-License-Identifier: BSD-3-Clause
// cmd_vel's watchdog: commands that keep coming hold; silence longer than the timeout stops the
// robot once; a bad timeout is refused.
#include <gtest/gtest.h>
#include <marco/rosbridge/VelocityWatchdog.h>

using marco::rosbridge::VelocityWatchdog;

TEST(VelocityWatchdog, SilenceLongerThanTheTimeoutStopsTheRobotOnce)
{
    VelocityWatchdog w(0.5);
    EXPECT_FALSE(w.expired(10.0)) << "nothing commanded: nothing to stop";
    w.command(10.0);
    EXPECT_TRUE(w.holding());
    EXPECT_FALSE(w.expired(10.4));
    w.command(10.4);
    EXPECT_FALSE(w.expired(10.8)) << "commands that keep coming hold";
    EXPECT_TRUE(w.expired(10.95));
    EXPECT_FALSE(w.holding());
    EXPECT_FALSE(w.expired(11.5)) << "stopped once, not at every look";
    w.command(12.0);
    EXPECT_TRUE(w.expired(13.0));
}

TEST(VelocityWatchdog, ABadTimeoutIsRefused)
{
    EXPECT_THROW(VelocityWatchdog(0.0), std::invalid_argument);
    EXPECT_THROW(VelocityWatchdog(-1.0), std::invalid_argument);
}
