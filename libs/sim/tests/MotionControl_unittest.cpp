// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/sim/MotionControl.h>
#include <mrpt/math/wrap2pi.h>

#include <cmath>

using namespace marco;
using marco::sim::MotionControl;
using mrpt::math::TPose2D;

namespace
{
/** Integrates unicycle motion under the controller for `seconds`; returns the final pose. */
TPose2D drive(MotionControl& mc, TPose2D pose, MotionControl::Speeds& speeds, double seconds,
              double* max_overshoot = nullptr, double target_x = 0)
{
    const double dt = 0.01;
    for (int k = 0; k < static_cast<int>(std::lround(seconds / dt)); ++k)
    {
        speeds = mc.step(pose, speeds, dt);
        pose.x += speeds.v * dt * std::cos(pose.phi);
        pose.y += speeds.v * dt * std::sin(pose.phi);
        pose.phi = mrpt::math::wrapToPi(pose.phi + speeds.w * dt);
        if (max_overshoot)
        {
            *max_overshoot = std::max(*max_overshoot, pose.x - target_x);
        }
    }
    return pose;
}
}  // namespace

TEST(MotionControl, VelocityRampsAtTheAcceleration)
{
    robot::MotionLimits limits;  // 0.3 m/s², 0.75 m/s
    MotionControl mc(limits);
    mc.setVelocity(0.5);
    MotionControl::Speeds s;
    drive(mc, {}, s, 1.0);
    EXPECT_NEAR(s.v, 0.3, 1e-9) << "one second at 0.3 m/s2";
    drive(mc, {}, s, 1.0);
    EXPECT_NEAR(s.v, 0.5, 1e-9) << "then held at the target";
    mc.setVelocity(5.0);
    drive(mc, {}, s, 5.0);
    EXPECT_NEAR(s.v, limits.max_velocity, 1e-9) << "capped at the limit";
}

TEST(MotionControl, MoveArrivesAtRestWithoutOvershoot)
{
    MotionControl mc;
    mc.move(1.0, {});
    MotionControl::Speeds s;
    double overshoot = -1;
    const TPose2D end = drive(mc, {}, s, 8.0, &overshoot, 1.0);
    EXPECT_NEAR(end.x, 1.0, 0.003);
    EXPECT_LT(overshoot, 0.003);
    EXPECT_DOUBLE_EQ(s.v, 0.0);
    EXPECT_TRUE(mc.translationDone());
}

TEST(MotionControl, HeadingIsReachedTheShortWayRound)
{
    MotionControl mc;
    mc.setHeading(mrpt::DEG2RAD(-170.0));  // from 170 deg: 20 deg anticlockwise, not 340 back
    MotionControl::Speeds s;
    TPose2D pose(0, 0, mrpt::DEG2RAD(170.0));
    double turned = 0, most = 0;
    for (int k = 0; k < 600; ++k)
    {
        pose = drive(mc, pose, s, 0.01);
        turned += s.w * 0.01;
        most = std::max(most, turned);
    }
    EXPECT_NEAR(mrpt::math::wrapToPi(pose.phi - mrpt::DEG2RAD(-170.0)), 0.0, mrpt::DEG2RAD(0.5));
    EXPECT_NEAR(turned, mrpt::DEG2RAD(20.0), mrpt::DEG2RAD(0.5)) << "anticlockwise, the short way";
    EXPECT_LT(most, mrpt::DEG2RAD(21.0)) << "overshoots by under a degree";
    EXPECT_TRUE(mc.rotationDone());
}

TEST(MotionControl, ChannelsAreIndependentAndEmergencyStopIsImmediate)
{
    MotionControl mc;
    mc.setVelocity(0.4);
    mc.setRotationalVelocity(0.5);
    MotionControl::Speeds s;
    drive(mc, {}, s, 3.0);
    mc.setRotationalVelocity(0.0);  // the translation goes on
    drive(mc, {}, s, 3.0);
    EXPECT_NEAR(s.v, 0.4, 1e-9);
    EXPECT_NEAR(s.w, 0.0, 1e-9);
    mc.emergencyStop();
    s = mc.step({}, s, 0.01);
    EXPECT_EQ(s.v, 0.0);
    EXPECT_EQ(s.w, 0.0);
}

TEST(MotionControl, WheelVelocitiesMapToBothChannels)
{
    MotionControl mc({}, 0.33);
    mc.setWheelVelocities(0.1, 0.3);
    MotionControl::Speeds s;
    drive(mc, {}, s, 5.0);
    EXPECT_NEAR(s.v, 0.2, 1e-9);
    EXPECT_NEAR(s.w, 0.2 / 0.33, 1e-9);
}
