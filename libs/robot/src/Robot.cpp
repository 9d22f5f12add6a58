// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/robot/Robot.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

mrpt::math::TPose2D odometryFrame(const mrpt::math::TPose2D& pose,
                                  const mrpt::math::TPose2D& odometry)
{
    // F turns by the difference of the headings, and moves by what puts the odometry's
    // position, so turned, onto the pose's
    const double phi = mrpt::math::wrapToPi(pose.phi - odometry.phi);
    const mrpt::math::TPoint2D turned =
        mrpt::math::TPose2D(0, 0, phi).composePoint(odometry.translation());
    return {pose.x - turned.x, pose.y - turned.y, phi};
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

std::vector<mrpt::math::TPoint2D> bodyOutline(double spacing_m)
{
    if (!(spacing_m > 0))
    {
        throw std::invalid_argument("the body outline's point spacing must be positive, not " +
                                    core::formatNumber(spacing_m) + " m");
    }
    using mrpt::math::TPoint2D;
    const double hw = kWidth / 2;
    const TPoint2D corners[] = {
        {kBodyFront, hw}, {kBodyRear, hw}, {kBodyRear, -hw}, {kBodyFront, -hw}};
    std::vector<TPoint2D> out;
    for (int c = 0; c < 4; ++c)
    {
        const TPoint2D a = corners[c], b = corners[(c + 1) % 4];
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing_m)));
        for (int k = 0; k < n; ++k)
        {
            out.push_back(a + (b - a) * (static_cast<double>(k) / n));
        }
    }
    return out;
}
}  // namespace pioneer2dx

}  // namespace marco::robot
