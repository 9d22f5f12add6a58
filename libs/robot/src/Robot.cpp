// SPDX-License-Identifier: BSD-3-Clause
#include <marco/robot/Pioneer2DX.h>
#include <marco/robot/Robot.h>
#include <mrpt/core/bits_math.h>

namespace marco::robot
{
std::string connectionStateName(ConnectionState s)
{
    switch (s)
    {
        case ConnectionState::Disconnected:
            return "disconnected";
        case ConnectionState::Connecting:
            return "connecting";
        case ConnectionState::Connected:
            return "connected";
        case ConnectionState::Lost:
            return "lost";
    }
    return "unknown";
}

std::string eventKindName(RobotEventKind k)
{
    switch (k)
    {
        case RobotEventKind::Connected:
            return "connected";
        case RobotEventKind::Disconnected:
            return "disconnected";
        case RobotEventKind::ConnectionLost:
            return "connection_lost";
        case RobotEventKind::Bumped:
            return "bumped";
        case RobotEventKind::Stalled:
            return "stalled";
        case RobotEventKind::MotorsEnabled:
            return "motors_enabled";
        case RobotEventKind::MotorsDisabled:
            return "motors_disabled";
        case RobotEventKind::LowBattery:
            return "low_battery";
        case RobotEventKind::ProtocolError:
            return "protocol_error";
    }
    return "unknown";
}

namespace pioneer2dx
{
std::vector<mrpt::math::TPose2D> sonarPoses()
{
    // the published Pioneer 2-DX ring [SPEC 1]: x, y in mm, heading in degrees
    constexpr double ring[kSonarCount][3] = {
        {69, 136, 90},     {114, 119, 50},   {148, 78, 30},    {166, 27, 10},
        {166, -27, -10},   {148, -78, -30},  {114, -119, -50}, {69, -136, -90},
        {-157, -136, -90}, {-203, -119, -130}, {-237, -78, -150}, {-255, -27, -170},
        {-255, 27, 170},   {-237, 78, 150},  {-203, 119, 130}, {-157, 136, 90}};
    std::vector<mrpt::math::TPose2D> poses;
    for (const auto& s : ring)
    {
        poses.emplace_back(s[0] / 1000.0, s[1] / 1000.0, mrpt::DEG2RAD(s[2]));
    }
    return poses;
}
}  // namespace pioneer2dx

}  // namespace marco::robot
