// SPDX-License-Identifier: BSD-3-Clause
#include <marco/follow/NavInterface.h>
#include <mrpt/core/Clock.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPose2D.h>

#include <algorithm>
#include <cmath>

namespace marco::follow
{
using robot::ConnectionState;
using robot::Robot;
using robot::RobotState;

NavInterface::NavInterface(Robot& robot, int arc_points, double arc_width, double memory)
    : m_robot(robot),
      m_arcPoints(std::max(1, arc_points)),
      m_arcWidth(std::clamp(arc_width, 0.0, 1.0)),
      m_memory(std::max(0.0, memory))
{
}

bool NavInterface::getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose,
                                           mrpt::math::TTwist2D& velocity_global,
                                           mrpt::system::TTimeStamp& timestamp,
                                           mrpt::math::TPose2D& odometry, std::string& frame_id)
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

mrpt::kinematics::CVehicleVelCmd::Ptr NavInterface::getEmergencyStopCmd()
{
    return getStopCmd();
}

mrpt::kinematics::CVehicleVelCmd::Ptr NavInterface::getStopCmd()
{
    auto cmd = std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
    cmd->setToStop();
    return cmd;
}

bool NavInterface::senseObstacles(mrpt::maps::CSimplePointsMap& obstacles,
                                  mrpt::system::TTimeStamp& timestamp)
{
    const RobotState s = m_robot.state();
    const mrpt::poses::CPose2D odometry(s.odometry);  // (its cosine and sine once, for every echo)
    // new firings into the memory, in the odometric frame
    m_seen.resize(s.sonars.size(), -1e300);
    RobotState fresh;
    for (std::size_t i = 0; i < s.sonars.size(); ++i)
    {
        if (s.sonars[i].time > m_seen[i])
        {
            m_seen[i] = s.sonars[i].time;
            fresh.sonars.push_back(s.sonars[i]);
        }
    }
    for (const auto& p :
         sonarEchoPoints(fresh, m_arcWidth * m_robot.info().sonar_cone, m_arcPoints))
    {
        m_echoes.push_back({s.time, odometry + p});
    }
    m_echoes.erase(std::remove_if(m_echoes.begin(), m_echoes.end(),
                                  [&](const Echo& e)
                                  { return e.time < s.time - m_memory || !s.sonars_enabled; }),
                   m_echoes.end());
    // and out of it, in the robot's frame now
    obstacles.clear();
    for (const auto& e : m_echoes)
    {
        const mrpt::math::TPoint2D local = odometry.inverseComposePoint(e.point);
        obstacles.insertPoint(static_cast<float>(local.x), static_cast<float>(local.y));
    }
    timestamp = mrpt::Clock::fromDouble(s.time);
    return true;
}

double NavInterface::getNavigationTime()
{
    return m_robot.state().time - m_timerStart;
}

void NavInterface::resetNavigationTimer()
{
    m_timerStart = m_robot.state().time;
}

std::vector<mrpt::math::TPoint2D> sonarEchoPoints(const RobotState& state, double cone,
                                                  int arc_points)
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
            const double a =
                p.phi + (n == 1 ? 0.0 : cone * (static_cast<double>(k) / (n - 1) - 0.5));
            points.emplace_back(p.x + r.range * std::cos(a), p.y + r.range * std::sin(a));
        }
    }
    return points;
}

}  // namespace marco::follow
