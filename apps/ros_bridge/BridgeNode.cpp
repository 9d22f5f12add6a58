// SPDX-License-Identifier: BSD-3-Clause
#include "BridgeNode.h"

#include <marco/core/TextParse.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/rosbridge/Messages.h>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/BatteryState.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/UInt8MultiArray.h>

#include <algorithm>
#include <cmath>

namespace marco::rosbridge
{
namespace
{
/** The session's limits on a drive command (session::command::Drive). */
constexpr double kMaxDrive = 1.2;  //!< m/s
constexpr double kMaxTurn = 2.1;   //!< rad/s
/** s between two looks for the session's next snapshot. */
constexpr double kLook_s = 0.005;

session::SessionParams sessionParams(const BridgeSetup& setup)
{
    session::SessionParams p;
    p.rate_hz = setup.params.rate_hz;
    p.planner = setup.settings.planner;
    p.localization = setup.settings.localization;
    return p;
}
}  // namespace

BridgeNode::BridgeNode(BridgeSetup setup)
    : m_setup(std::move(setup)),
      m_frames(Frames::under(m_setup.ns)),
      m_session(sessionParams(m_setup)),
      m_events(m_session.listen()),
      m_watchdog(m_setup.params.cmd_vel_timeout),
      m_nh()
{
    namespace cmd = session::command;
    const ui::NavigatorSettings& s = m_setup.settings;
    if (!s.map.empty())
    {
        m_session.post(cmd::LoadMap{s.map});
    }
    for (const auto& [name, parameters] : s.behaviour_parameters)
    {
        for (const auto& [key, value] : parameters)
        {
            m_session.post(cmd::SetBehaviourParameter{name, key, value});
        }
    }
    for (const auto& name : s.behaviours)
    {
        m_session.post(cmd::SwitchBehaviour{name, true});
    }
    m_session.post(cmd::Connect{s.connection.robot});
    if (!s.connection.ptu.empty())
    {
        m_session.post(cmd::ConnectHead{s.connection.ptu});
    }
    if (!s.connection.camera.empty())
    {
        m_session.post(cmd::ConnectCamera{s.connection.camera, s.connection.camera_fps, false});
    }

    m_odom = m_nh.advertise<nav_msgs::Odometry>("odom", 50);
    m_sonar = m_nh.advertise<sensor_msgs::Range>("sonar", 64);
    m_cloud = m_nh.advertise<sensor_msgs::PointCloud2>("sonar_cloud", 10);
    m_bumper = m_nh.advertise<std_msgs::UInt8MultiArray>("bumper", 10);
    m_battery = m_nh.advertise<sensor_msgs::BatteryState>("battery", 10);
    m_map = m_nh.advertise<nav_msgs::OccupancyGrid>("map", 1, /*latch=*/true);
    m_plan = m_nh.advertise<nav_msgs::Path>("plan", 1, /*latch=*/true);
    m_trail = m_nh.advertise<nav_msgs::Path>("trail", 1);
    m_joints = m_nh.advertise<sensor_msgs::JointState>("ptu/joint_states", 10);
    m_image = m_nh.advertise<sensor_msgs::Image>("camera/image_raw", 2);
    m_diagnostics = m_nh.advertise<diagnostic_msgs::DiagnosticArray>("diagnostics", 10);
    m_cmdVel = m_nh.subscribe("cmd_vel", 10, &BridgeNode::onCmdVel, this);
    m_goal = m_nh.subscribe("move_base_simple/goal", 1, &BridgeNode::onGoal, this);
    m_initialPose = m_nh.subscribe("initialpose", 1, &BridgeNode::onInitialPose, this);
    m_ptuCmd = m_nh.subscribe("ptu/cmd", 10, &BridgeNode::onPtuCmd, this);
    // (each cycle's snapshot is published as soon as it is seen: looked for every 5 ms)
    m_timer = m_nh.createWallTimer(ros::WallDuration(kLook_s),
                                   [this](const ros::WallTimerEvent&) { onTimer(); });
    say("bridging " + s.connection.robot + (m_setup.ns.empty() ? "" : " under /" + m_setup.ns));
}

BridgeNode::~BridgeNode()
{
    m_timer.stop();
    m_session.stop();
}

void BridgeNode::say(const std::string& text) const
{
    ROS_INFO_STREAM("marco-ros-bridge: " << text);
}

void BridgeNode::onTimer()
{
    for (const auto& e : m_events->take())
    {
        if (e.kind == session::SessionEvent::Kind::Message)
        {
            say(e.text);
        }
    }
    if (m_watchdog.expired(ros::WallTime::now().toSec()))
    {
        drive(0, 0);
        say("cmd_vel silent for " + core::formatNumber(m_setup.params.cmd_vel_timeout, 2) +
            " s: the robot is stopped");
    }
    const auto snapshot = m_session.snapshot();
    const session::Snapshot& s = *snapshot;
    if (s.cycle == m_cycleSent)
    {
        return;  // (published already)
    }
    m_cycleSent = s.cycle;
    // stamped when the session made it, just after the robot's update (wall clock, as ROS
    // stamps are unless a simulated /clock is used)
    const ros::Time now = s.wall_time > 0 ? ros::Time(s.wall_time) : ros::Time::now();
    if (s.raster && s.raster != m_mapSent)  // (with a robot or without)
    {
        m_map.publish(toOccupancyGrid(s.raster->grid, m_frames, now));
        m_mapSent = s.raster;
    }
    if (s.robot_name.empty())
    {
        return;  // (no robot yet: nothing of it to say)
    }
    if (s.robot.connection != robot::ConnectionState::Connected)
    {
        // (connecting, or lost: its pose and readings are not to be believed; the
        // diagnostics say why)
        if ((ros::WallTime::now() - m_statusSent).toSec() >= 1.0 / m_setup.params.status_hz)
        {
            publishDiagnostics(s, now);
            m_statusSent = ros::WallTime::now();
        }
        return;
    }
    m_odom.publish(toOdometry(s.robot, m_frames, now));
    std::vector<geometry_msgs::TransformStamped> transforms{odomToBase(s.robot, m_frames, now)};
    if (m_setup.params.publish_map_to_odom)
    {
        transforms.push_back(mapToOdom(s.robot.odometry, s.robot.wheels(), m_frames, now));
    }
    m_tf.sendTransform(transforms);
    publishSonars(s, now);
    if (s.robot.bumpers.front != m_bumpersSent.front || s.robot.bumpers.rear != m_bumpersSent.rear)
    {
        publishBumpers(s);  // (a contact at once, not at the next status)
    }
    if (s.path != m_planSent)
    {
        m_plan.publish(s.path ? toPath(*s.path, m_frames, now)
                              : toPath(std::vector<mrpt::math::TPoint2D>{}, m_frames, now));
        m_planSent = s.path;
    }
    if (s.trail && s.trail != m_trailSent)
    {
        m_trail.publish(toPath(*s.trail, m_frames, now));
        m_trailSent = s.trail;
    }
    if (s.head)
    {
        m_joints.publish(headJoints(s.head->state, m_frames, now));
    }
    if (s.camera && s.camera->latest && s.camera->latest != m_frameSent)
    {
        m_image.publish(toImage(s.camera->latest->frame.image, m_frames.prefix + "camera", now));
        m_frameSent = s.camera->latest;
    }
    if ((ros::WallTime::now() - m_statusSent).toSec() >= 1.0 / m_setup.params.status_hz)
    {
        publishStatus(s, now);
        m_statusSent = ros::WallTime::now();
    }
}

void BridgeNode::publishSonars(const session::Snapshot& s, const ros::Time& now)
{
    const auto& readings = s.robot.sonars;
    if (!m_sonarFramesSent && !readings.empty())
    {
        std::vector<geometry_msgs::TransformStamped> frames;
        for (const auto& r : readings)
        {
            frames.push_back(baseToSonar(r, m_frames, now));
        }
        m_tfStatic.sendTransform(frames);
        m_sonarFramesSent = true;
    }
    m_sonarTimes.resize(std::max(m_sonarTimes.size(), readings.size()), -1.0);
    for (const auto& r : readings)
    {
        auto& last = m_sonarTimes[static_cast<std::size_t>(r.id) % m_sonarTimes.size()];
        if (r.time > last)
        {
            m_sonar.publish(toRange(r, s.robot.time, m_frames, now, mrpt::DEG2RAD(25.0),
                                    robot::pioneer2dx::kSonarMinRange,
                                    robot::pioneer2dx::kSonarMaxRange));
            last = r.time;
        }
    }
    m_cloud.publish(ringCloud(readings, m_frames, now));
}

void BridgeNode::publishStatus(const session::Snapshot& s, const ros::Time& now)
{
    m_battery.publish(toBattery(s.robot, now));
    publishBumpers(s);
    publishDiagnostics(s, now);
}

void BridgeNode::publishBumpers(const session::Snapshot& s)
{
    m_bumper.publish(toBumpers(s.robot));
    m_bumpersSent = s.robot.bumpers;
}

void BridgeNode::publishDiagnostics(const session::Snapshot& s, const ros::Time& now)
{
    diagnostic_msgs::DiagnosticArray a;
    a.header.stamp = now;
    const auto status = [&](const std::string& name, bool ok, const std::string& message)
    {
        diagnostic_msgs::DiagnosticStatus d;
        d.name = "marco: " + m_frames.prefix + name;
        d.hardware_id = s.robot_name;
        d.level =
            ok ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::ERROR;
        d.message = message;
        return d;
    };
    const bool connected = s.robot.connection == robot::ConnectionState::Connected;
    auto robotStatus = status("robot", connected, robot::connectionStateName(s.robot.connection));
    diagnostic_msgs::KeyValue battery;
    battery.key = "battery_v";
    battery.value = std::to_string(s.robot.battery);
    robotStatus.values.push_back(battery);
    a.status.push_back(robotStatus);
    if (s.head)
    {
        a.status.push_back(status(
            "ptu", s.head->state.connection == robot::ConnectionState::Connected,
            s.head->state.error.empty() ? robot::connectionStateName(s.head->state.connection)
                                        : s.head->state.error));
    }
    if (s.camera)
    {
        a.status.push_back(status(
            "camera", s.camera->stats.last_error.empty(),
            s.camera->stats.last_error.empty() ? s.camera->source : s.camera->stats.last_error));
    }
    m_diagnostics.publish(a);
}

void BridgeNode::drive(double v, double w)
{
    namespace cmd = session::command;
    const auto direction = [](double x) { return x > 1e-4 ? 1 : (x < -1e-4 ? -1 : 0); };
    m_session.post(cmd::Drive{navigator::Channel::Translation, direction(v),
                              std::min(std::abs(v), kMaxDrive)});
    m_session.post(
        cmd::Drive{navigator::Channel::Rotation, direction(w), std::min(std::abs(w), kMaxTurn)});
}

void BridgeNode::onCmdVel(const geometry_msgs::Twist& twist)
{
    if (!std::isfinite(twist.linear.x) || !std::isfinite(twist.angular.z))
    {
        ROS_WARN_THROTTLE(1,
                          "marco-ros-bridge: cmd_vel with a value that is not a number: "
                          "ignored");
        return;
    }
    if (std::abs(twist.linear.x) > kMaxDrive || std::abs(twist.angular.z) > kMaxTurn)
    {
        ROS_WARN_THROTTLE(1,
                          "marco-ros-bridge: cmd_vel beyond %.1f m/s or %.1f rad/s: held "
                          "to them",
                          kMaxDrive, kMaxTurn);
    }
    m_watchdog.command(ros::WallTime::now().toSec());
    drive(twist.linear.x, twist.angular.z);
}

void BridgeNode::onGoal(const geometry_msgs::PoseStamped& goal)
{
    if (!goal.header.frame_id.empty() && goal.header.frame_id != m_frames.map &&
        goal.header.frame_id != "/" + m_frames.map)
    {
        ROS_WARN_STREAM("marco-ros-bridge: a goal in frame '"
                        << goal.header.frame_id << "' taken as in '" << m_frames.map << "'");
    }
    const mrpt::math::TPose2D p = fromPose(goal.pose);
    say("goal " + std::to_string(p.x) + ", " + std::to_string(p.y));
    m_session.post(session::command::NavigateTo{{p.translation()}});
}

void BridgeNode::onInitialPose(const geometry_msgs::PoseWithCovarianceStamped& pose)
{
    m_session.post(session::command::Localize{fromPose(pose.pose.pose)});
}

void BridgeNode::onPtuCmd(const sensor_msgs::JointState& joints)
{
    const auto snapshot = m_session.snapshot();
    double pan = snapshot->head ? snapshot->head->state.pan.position : 0.0;
    double tilt = snapshot->head ? snapshot->head->state.tilt.position : 0.0;
    for (std::size_t k = 0; k < joints.name.size() && k < joints.position.size(); ++k)
    {
        const std::string& n = joints.name[k];
        if (n == "pan" || n == m_frames.pan())
        {
            pan = joints.position[k];
        }
        else if (n == "tilt" || n == m_frames.tilt())
        {
            tilt = joints.position[k];
        }
    }
    m_session.post(session::command::PointHead{pan, tilt});
}

}  // namespace marco::rosbridge
