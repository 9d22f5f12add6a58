// SPDX-License-Identifier: BSD-3-Clause
#include <marco/robot/NavInterface.h>
#include <mrpt/core/Clock.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>

#include <algorithm>
#include <cmath>

namespace marco::robot
{
NavInterface::NavInterface(Robot& robot, int arc_points) : m_robot(robot), m_arcPoints(std::max(1, arc_points)) {}

bool NavInterface::getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                                           mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                                           std::string& frame_id)
{
    const RobotState s = m_robot.state();
    if (s.connection != ConnectionState::Connected)
    {
        return false;
    }
    pose = odometry = s.odometry;
    velocity_global = {s.velocity * std::cos(s.odometry.phi), s.velocity * std::sin(s.odometry.phi),
                       s.rotational_velocity};
    timestamp = mrpt::Clock::fromDouble(s.time);
    frame_id = "map";
    return true;
}

bool NavInterface::changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& cmd)
{
    const auto* diff = dynamic_cast<const mrpt::kinematics::CVehicleVelCmd_DiffDriven*>(&cmd);
    if (!diff)
    {
        return false;
    }
    m_robot.setVelocity(diff->lin_vel);
    m_robot.setRotationalVelocity(diff->ang_vel);
    return true;
}

bool NavInterface::stop(bool is_emergency_stop)
{
    is_emergency_stop ? m_robot.emergencyStop() : m_robot.stop();
    return true;
}

mrpt::kinematics::CVehicleVelCmd::Ptr NavInterface::getEmergencyStopCmd() { return getStopCmd(); }

mrpt::kinematics::CVehicleVelCmd::Ptr NavInterface::getStopCmd()
{
    auto cmd = std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
    cmd->setToStop();
    return cmd;
}

bool NavInterface::senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp)
{
    const RobotState s = m_robot.state();
    obstacles.clear();
    for (const auto& p : sonarEchoPoints(s, m_robot.info().sonar_cone, m_arcPoints))
    {
        obstacles.insertPoint(static_cast<float>(p.x), static_cast<float>(p.y));
    }
    timestamp = mrpt::Clock::fromDouble(s.time);
    return true;
}

double NavInterface::getNavigationTime() { return m_robot.state().time - m_timerStart; }

void NavInterface::resetNavigationTimer() { m_timerStart = m_robot.state().time; }

std::vector<mrpt::math::TPoint2D> sonarEchoPoints(const RobotState& state, double cone, int arc_points)
{
    std::vector<mrpt::math::TPoint2D> points;
    const int n = std::max(1, arc_points);
    for (const auto& r : state.sonars)
    {
        if (!r.echo)
        {
            continue;
        }
        const auto& p = r.sensor_pose;
        for (int k = 0; k < n; ++k)
        {
            const double a = p.phi + (n == 1 ? 0.0 : cone * (static_cast<double>(k) / (n - 1) - 0.5));
            points.emplace_back(p.x + r.range * std::cos(a), p.y + r.range * std::sin(a));
        }
    }
    return points;
}

}  // namespace marco::robot
