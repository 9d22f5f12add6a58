// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/follow/NavInterface.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/robot/RecordingRobot.h>
#include <mrpt/core/Clock.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>

using namespace marco::robot;
using marco::follow::NavInterface;
using marco::follow::sonarEchoPoints;

TEST(Pioneer2DX, SonarRingMatchesThePublishedGeometry)
{
    const auto poses = pioneer2dx::sonarPoses();
    ASSERT_EQ(poses.size(), 16u);
    EXPECT_DOUBLE_EQ(poses[0].x, 0.069);
    EXPECT_DOUBLE_EQ(poses[0].y, 0.136);
    EXPECT_NEAR(poses[0].phi, M_PI / 2, 1e-12);
    EXPECT_NEAR(poses[3].phi, mrpt::DEG2RAD(10.0), 1e-12);
    EXPECT_DOUBLE_EQ(poses[11].x, -0.255);
    EXPECT_NEAR(poses[11].phi, mrpt::DEG2RAD(-170.0), 1e-12);
    for (std::size_t i = 0; i < 8; ++i)
    {
        // the rear ring mirrors the front one across the axle: sonars i and 15 - i side by side
        EXPECT_NEAR(poses[i].y, poses[15 - i].y, 1e-12) << i;
        EXPECT_NEAR(std::cos(poses[i].phi), -std::cos(poses[15 - i].phi), 1e-12) << i;
    }
}

TEST(NavInterface, PassesSpeedsAndStops)
{
    RecordingRobot r;
    NavInterface nav(r);
    mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
    cmd.lin_vel = 0.4;
    cmd.ang_vel = -0.2;
    ASSERT_TRUE(nav.changeSpeeds(cmd));
    EXPECT_DOUBLE_EQ(r.last("velocity"), 0.4);
    EXPECT_DOUBLE_EQ(r.last("rotational_velocity"), -0.2);
    nav.stop(false);
    nav.stop(true);
    EXPECT_EQ(r.count("stop"), 1u);
    EXPECT_EQ(r.count("emergency_stop"), 1u);
    const auto stopCmd = nav.getStopCmd();
    ASSERT_TRUE(stopCmd);
    EXPECT_TRUE(stopCmd->isStopCmd());
}

TEST(NavInterface, PoseOnlyWhenConnectedAndTimeIsTheRobots)
{
    RecordingRobot r;
    NavInterface nav(r);
    mrpt::math::TPose2D pose, odo;
    mrpt::math::TTwist2D vel;
    mrpt::system::TTimeStamp t;
    std::string frame;
    EXPECT_FALSE(nav.getCurrentPoseAndSpeeds(pose, vel, t, odo, frame));
    r.s.connection = ConnectionState::Connected;
    r.s.odometry = {1.0, 2.0, M_PI / 2};
    r.s.velocity = 0.5;
    r.s.time = 12.5;
    ASSERT_TRUE(nav.getCurrentPoseAndSpeeds(pose, vel, t, odo, frame));
    EXPECT_DOUBLE_EQ(pose.x, 1.0);
    EXPECT_NEAR(vel.vx, 0.0, 1e-12);
    EXPECT_NEAR(vel.vy, 0.5, 1e-12) << "global velocity: heading north";
    EXPECT_NEAR(mrpt::Clock::toDouble(t), 12.5, 1e-6);
    nav.resetNavigationTimer();
    r.update(3.0);
    EXPECT_NEAR(nav.getNavigationTime(), 3.0, 1e-12);
}

TEST(NavInterface, ObstaclesAreTheSonarEchoesInTheRobotFrame)
{
    RecordingRobot r;
    const auto poses = pioneer2dx::sonarPoses();
    for (int id = 0; id < 16; ++id)
    {
        r.s.sonars.push_back({id, poses[static_cast<std::size_t>(id)], 5.0, false, 0.0});
    }
    r.s.sonars[3].range = 1.0;  // front, 10 degrees left
    r.s.sonars[3].echo = true;
    r.s.sonars[0].range = 0.5;  // left side
    r.s.sonars[0].echo = true;
    r.s.sonars_enabled = true;
    NavInterface nav(r, /*arc_points=*/1);
    mrpt::maps::CSimplePointsMap points;
    mrpt::system::TTimeStamp t;
    ASSERT_TRUE(nav.senseObstacles(points, t));
    ASSERT_EQ(points.size(), 2u) << "no-echo readings are not obstacles";
    float x = 0, y = 0;
    points.getPoint(0, x, y);
    EXPECT_NEAR(x, 0.069, 1e-6);
    EXPECT_NEAR(y, 0.636, 1e-6);
    points.getPoint(1, x, y);
    EXPECT_NEAR(x, 0.166 + std::cos(mrpt::DEG2RAD(10.0)), 1e-6);
    EXPECT_NEAR(y, 0.027 + std::sin(mrpt::DEG2RAD(10.0)), 1e-6);
}

TEST(NavInterface, EchoesSpreadOverTheirCone)
{
    RobotState s;
    s.sonars.push_back({3, {0.166, 0.027, 0.0}, 2.0, true, 0.0});
    const auto points = sonarEchoPoints(s, mrpt::DEG2RAD(20.0), 5);
    ASSERT_EQ(points.size(), 5u);
    for (const auto& p : points)
    {
        EXPECT_NEAR(std::hypot(p.x - 0.166, p.y - 0.027), 2.0, 1e-12) << "on the arc at the range";
    }
    EXPECT_NEAR(std::atan2(points.front().y - 0.027, points.front().x - 0.166),
                mrpt::DEG2RAD(-10.0), 1e-12);
    EXPECT_NEAR(std::atan2(points.back().y - 0.027, points.back().x - 0.166), mrpt::DEG2RAD(10.0),
                1e-12);
}
