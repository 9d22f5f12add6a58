// SPDX-License-Identifier: BSD-3-Clause
// One robot on a ROS 1 graph: a navigator session (the robot, the head, the camera, the map,
// the behaviours, the planner and the localiser) whose snapshots are published as standard
// messages under the robot's namespace, and whose commands come from standard topics.
//
//   publishes  odom (nav_msgs/Odometry), tf odom -> base_link and map -> odom, tf_static
//              base_link -> sonar_N, sonar (sensor_msgs/Range, each reading as it fires, in its
//              sonar's frame), sonar_cloud (sensor_msgs/PointCloud2, the ring's echoes),
//              bumper (std_msgs/UInt8MultiArray {front, rear}: when it changes, and with the
//              status), battery (BatteryState), map
//              (nav_msgs/OccupancyGrid, latched), plan and trail (nav_msgs/Path),
//              ptu/joint_states, camera/image_raw, diagnostics
//   subscribes cmd_vel (geometry_msgs/Twist; silence stops the robot), move_base_simple/goal
//              (plan and follow), initialpose (localise there), ptu/cmd (JointState: point the
//              head)
#pragma once

#include "BridgeParams.h"

#include <marco/rosbridge/Frames.h>
#include <marco/rosbridge/VelocityWatchdog.h>
#include <marco/session/Session.h>
#include <marco/ui/NavigatorSettings.h>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <vector>

namespace marco::rosbridge
{
/** What to bridge: the settings (robot, head, camera, map, behaviours, planner, localiser) and
 *  the bridge's own. */
struct BridgeSetup
{
    ui::NavigatorSettings settings;
    BridgeParams params;
    std::string ns;  //!< the robot's namespace ("" for none)
};

class BridgeNode
{
public:
    /** Starts the session (connecting what setup names) and advertises and subscribes under
     *  setup.ns. ros::init must have been called. */
    explicit BridgeNode(BridgeSetup setup);
    ~BridgeNode();
    BridgeNode(const BridgeNode&) = delete;
    BridgeNode& operator=(const BridgeNode&) = delete;

private:
    void onTimer();
    void publishSonars(const session::Snapshot& s, const ros::Time& now);
    void publishStatus(const session::Snapshot& s, const ros::Time& now);
    void publishDiagnostics(const session::Snapshot& s, const ros::Time& now);
    void publishBumpers(const session::Snapshot& s);
    void onCmdVel(const geometry_msgs::Twist& twist);
    void onGoal(const geometry_msgs::PoseStamped& goal);
    void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped& pose);
    void onPtuCmd(const sensor_msgs::JointState& joints);
    void drive(double v, double w);
    void say(const std::string& text) const;

    BridgeSetup m_setup;
    Frames m_frames;
    session::Session m_session;
    std::shared_ptr<session::EventQueue> m_events;
    VelocityWatchdog m_watchdog;

    ros::NodeHandle m_nh;
    ros::Publisher m_odom, m_sonar, m_cloud, m_bumper, m_battery, m_map, m_plan, m_trail, m_joints,
        m_image, m_diagnostics;
    ros::Subscriber m_cmdVel, m_goal, m_initialPose, m_ptuCmd;
    tf2_ros::TransformBroadcaster m_tf;
    tf2_ros::StaticTransformBroadcaster m_tfStatic;
    ros::WallTimer m_timer;

    // what was published last, so that each thing goes out once (held: a new one is never
    // taken for it at the same address)
    std::vector<double> m_sonarTimes;  //!< per sonar, the firing time published
    bool m_sonarFramesSent{false};
    robot::Bumpers m_bumpersSent;
    std::shared_ptr<const map::Raster> m_mapSent;
    std::shared_ptr<const std::vector<mrpt::math::TPoint2D>> m_planSent;
    std::shared_ptr<const std::vector<mrpt::math::TPose2D>> m_trailSent;
    std::shared_ptr<const camera::Capture> m_frameSent;
    ros::WallTime m_statusSent;
    std::uint64_t m_cycleSent{0};  //!< the session's cycle last published
};

}  // namespace marco::rosbridge
