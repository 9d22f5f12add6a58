// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/robot/Robot.h>
#include <mrpt/core/bits_math.h>

#include <cmath>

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
        case RobotEventKind::CommandRefused:
            return "command_refused";
    }
    return "unknown";
}

std::string refusal(const std::string& command, std::initializer_list<double> values)
{
    bool bad = false;
    std::string text = command + "(";
    for (const double v : values)
    {
        bad = bad || !std::isfinite(v);
        text += (text.back() == '(' ? "" : ", ") + core::formatNumber(v, 3);
    }
    return bad ? text + "): not a finite number" : "";
}

std::string refusal(const std::string& command, const mrpt::math::TPose2D& pose)
{
    std::string why = refusal(command, {pose.x, pose.y, pose.phi});
    if (why.empty() && (std::abs(pose.x) > kMaxCoordinate || std::abs(pose.y) > kMaxCoordinate))
    {
        why = command + "(" + core::formatNumber(pose.x, 3) + ", " + core::formatNumber(pose.y, 3) +
              ", ...): beyond " + core::formatNumber(kMaxCoordinate / 1000, 0) +
              " km of the origin";
    }
    return why;
}

namespace pioneer2dx
{
std::vector<mrpt::math::TPose2D> sonarPoses()
{
    // the published Pioneer 2-DX ring: x, y in mm, heading in degrees
    constexpr double ring[kSonarCount][3] = {
        {69, 136, 90},     {114, 119, 50},     {148, 78, 30},     {166, 27, 10},
        {166, -27, -10},   {148, -78, -30},    {114, -119, -50},  {69, -136, -90},
        {-157, -136, -90}, {-203, -119, -130}, {-237, -78, -150}, {-255, -27, -170},
        {-255, 27, 170},   {-237, 78, 150},    {-203, 119, 130},  {-157, 136, 90}};
    std::vector<mrpt::math::TPose2D> poses;
    for (const auto& s : ring)
    {
        poses.emplace_back(s[0] / 1000.0, s[1] / 1000.0, mrpt::DEG2RAD(s[2]));
    }
    return poses;
}
}  // namespace pioneer2dx

}  // namespace marco::robot
