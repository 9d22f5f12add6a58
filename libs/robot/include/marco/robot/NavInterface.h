// SPDX-License-Identifier: BSD-3-Clause
// Any Robot as MRPT's CRobot2NavInterface, so that MRPT's reactive navigators
// (CReactiveNavigationSystem and kin) can drive the simulator, a Pioneer or a replay. Poses
// are odometric; time is the robot's. Obstacles are the sonar echoes in the robot's frame,
// each spread over its cone's arc: an echo says something is at that range somewhere in the
// lobe, and one point per sonar would leave gaps a navigator drives into.
#pragma once

#include <marco/robot/Robot.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

namespace marco::robot
{
class NavInterface : public mrpt::nav::CRobot2NavInterface
{
public:
    /** arc_points: points per echo, spread evenly across the cone's arc (1: the axis only). */
    explicit NavInterface(Robot& robot, int arc_points = 5);

    bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                                 mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                                 std::string& frame_id) override;
    bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& cmd) override;
    bool stop(bool is_emergency_stop = true) override;
    mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override;
    mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override;
    /** The sonar echoes (not the "no echo" readings), in the robot's frame. */
    bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override;
    double getNavigationTime() override;
    void resetNavigationTimer() override;

private:
    Robot& m_robot;
    int m_arcPoints;
    double m_timerStart{0};
};

/** The sonar echoes of a state as points in the robot's frame (m): arc_points per echo,
 *  across a cone `cone` rad wide at the echo's range. */
std::vector<mrpt::math::TPoint2D> sonarEchoPoints(const RobotState& state, double cone = 0, int arc_points = 1);

}  // namespace marco::robot
