// SPDX-License-Identifier: BSD-3-Clause
// MARCO's robot, map and navigation as standard ROS 1 messages (REP 103: x forward, y left,
// metres, radians, anticlockwise): pure functions of a state or a snapshot and the frames, so
// that they are tested without a ROS master. marco-ros-bridge publishes them.
#pragma once

#include <marco/map/Rasterizer.h>
#include <marco/robot/PanTilt.h>
#include <marco/robot/Robot.h>
#include <marco/rosbridge/Frames.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <sensor_msgs/BatteryState.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/UInt8MultiArray.h>
#include <opencv2/core.hpp>

#include <vector>

namespace marco::rosbridge
{
/** A planar pose as a ROS pose (z 0, a yaw quaternion). */
geometry_msgs::Pose toPose(const mrpt::math::TPose2D& p);
/** A ROS pose's planar part (its yaw; roll and pitch ignored). */
mrpt::math::TPose2D fromPose(const geometry_msgs::Pose& p);

/** The wheels' odometry (state's wheel_odometry when its odometry is a localiser's estimate)
 *  as odom -> base_link, with the wheels' speeds in the base frame. */
nav_msgs::Odometry toOdometry(const robot::RobotState& state, const Frames& frames,
                              const ros::Time& stamp);
/** The same pose as the transform odom -> base_link. */
geometry_msgs::TransformStamped odomToBase(const robot::RobotState& state, const Frames& frames,
                                           const ros::Time& stamp);
/** map -> odom: what takes the wheels' odometry to the map's estimate (estimate ⊖ wheels; the
 *  identity when there is no localiser). */
geometry_msgs::TransformStamped mapToOdom(const mrpt::math::TPose2D& estimate,
                                          const mrpt::math::TPose2D& wheels, const Frames& frames,
                                          const ros::Time& stamp);
/** base_link -> sonar i (static), from where the sonar sits on the robot. */
geometry_msgs::TransformStamped baseToSonar(const robot::SonarReading& reading,
                                            const Frames& frames, const ros::Time& stamp);

/** One reading as sensor_msgs/Range (ULTRASOUND, in the sonar's frame, stamped when it fired on
 *  the robot's clock: `stamp` is the state's time there); no echo reads +inf (REP 117). */
sensor_msgs::Range toRange(const robot::SonarReading& reading, double state_time,
                           const Frames& frames, const ros::Time& stamp, double cone_rad,
                           double min_range, double max_range);
/** The echoes of the ring as one cloud of x, y, z (float32) in base_link. */
sensor_msgs::PointCloud2 ringCloud(const std::vector<robot::SonarReading>& readings,
                                   const Frames& frames, const ros::Time& stamp);

/** An occupancy grid as nav_msgs/OccupancyGrid in the map frame: 0 to 100 (the chance the cell
 *  is occupied), -1 for a cell never seen (free chance 0.5 exactly). */
nav_msgs::OccupancyGrid toOccupancyGrid(const mrpt::maps::COccupancyGridMap2D& grid,
                                        const Frames& frames, const ros::Time& stamp);
/** Points (a planned path) or poses (a trail) as nav_msgs/Path in the map frame. */
nav_msgs::Path toPath(const std::vector<mrpt::math::TPoint2D>& points, const Frames& frames,
                      const ros::Time& stamp);
nav_msgs::Path toPath(const std::vector<mrpt::math::TPose2D>& poses, const Frames& frames,
                      const ros::Time& stamp);

/** The battery's voltage (the rest unknown: NaN, as the message says for what is not
 *  measured). */
sensor_msgs::BatteryState toBattery(const robot::RobotState& state, const ros::Time& stamp);
/** The bumpers as {front, rear}: bit i of each is its i-th segment from the robot's left. */
std_msgs::UInt8MultiArray toBumpers(const robot::RobotState& state);

/** The head's pan and tilt (rad, positive left and up) as the joints Frames::pan() and
 *  Frames::tilt(), with their velocities. */
sensor_msgs::JointState headJoints(const robot::PanTiltState& head, const Frames& frames,
                                   const ros::Time& stamp);
/** A camera frame (BGR, 8 bits a channel) as sensor_msgs/Image "bgr8" in frame_id; an image of
 *  another type is refused (std::invalid_argument). */
sensor_msgs::Image toImage(const cv::Mat& bgr, const std::string& frame_id, const ros::Time& stamp);

}  // namespace marco::rosbridge
