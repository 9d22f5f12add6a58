// SPDX-License-Identifier: BSD-3-Clause
// Any Robot as MRPT's CRobot2NavInterface, so that MRPT's reactive navigators
// (CReactiveNavigationSystem and kin) can drive the simulator, a Pioneer or a replay. Poses
// are odometric; time is the robot's. Obstacles are the sonar echoes of the last `memory`
// seconds, each spread over the middle of its cone's arc and carried along with the odometry
// into the robot's current frame: an echo says something is at that range somewhere in the
// lobe, and 16 sonars going round in 0.32 s are too sparse on their own (MRPT's reactive
// navigator drove into a crate between two readings).
#pragma once

#include <marco/robot/Robot.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

namespace marco::follow
{
class NavInterface : public mrpt::nav::CRobot2NavInterface
{
public:
    /** arc_points: points per echo, spread evenly over arc_width of the cone's width about
     *  its axis (1 point: the axis only); memory: s an echo is kept, carried along with the
     *  odometry (a ring of sonars takes 0.32 s to go round). */
    explicit NavInterface(robot::Robot& robot, int arc_points = 5, double arc_width = 1.0,
                          double memory = 1.0);

    bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                                 mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                                 std::string& frame_id) override;
    bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& cmd) override;
    bool stop(bool is_emergency_stop = true) override;
    mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override;
    mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override;
    /** The sonar echoes (not the "no echo" readings), in the robot's frame. */
    bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles,
                        mrpt::system::TTimeStamp& timestamp) override;
    double getNavigationTime() override;
    void resetNavigationTimer() override;

private:
    robot::Robot& m_robot;
    int m_arcPoints;
    double m_arcWidth;
    double m_memory;
    struct Echo
    {
        double time;
        mrpt::math::TPoint2D point;  //!< in the odometric frame
    };
    std::vector<Echo> m_echoes;
    std::vector<double> m_seen;  //!< per sonar: the firing time already taken
    double m_timerStart{0};
};

/** The sonar echoes of a state as points in the robot's frame (m): arc_points per echo,
 *  across a cone `cone` rad wide at the echo's range. */
std::vector<mrpt::math::TPoint2D> sonarEchoPoints(const robot::RobotState& state, double cone = 0,
                                                  int arc_points = 1);

}  // namespace marco::follow
