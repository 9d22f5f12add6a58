// SPDX-License-Identifier: BSD-3-Clause
#include <marco/rosbridge/Messages.h>
#include <mrpt/math/wrap2pi.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace marco::rosbridge
{
namespace
{
geometry_msgs::Quaternion yaw(double phi)
{
    geometry_msgs::Quaternion q;
    q.x = 0;
    q.y = 0;
    q.z = std::sin(phi / 2);
    q.w = std::cos(phi / 2);
    return q;
}

geometry_msgs::Transform toTransform(const mrpt::math::TPose2D& p)
{
    geometry_msgs::Transform t;
    t.translation.x = p.x;
    t.translation.y = p.y;
    t.translation.z = 0;
    t.rotation = yaw(p.phi);
    return t;
}
}  // namespace

geometry_msgs::Pose toPose(const mrpt::math::TPose2D& p)
{
    geometry_msgs::Pose pose;
    pose.position.x = p.x;
    pose.position.y = p.y;
    pose.position.z = 0;
    pose.orientation = yaw(p.phi);
    return pose;
}

mrpt::math::TPose2D fromPose(const geometry_msgs::Pose& p)
{
    const auto& q = p.orientation;
    const double phi = std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
    return {p.position.x, p.position.y, phi};
}

nav_msgs::Odometry toOdometry(const robot::RobotState& state, const Frames& frames,
                              const ros::Time& stamp)
{
    nav_msgs::Odometry o;
    o.header.stamp = stamp;
    o.header.frame_id = frames.odom;
    o.child_frame_id = frames.base;
    o.pose.pose = toPose(state.wheels());
    o.twist.twist.linear.x = state.velocity;
    o.twist.twist.angular.z = state.rotational_velocity;
    return o;
}

geometry_msgs::TransformStamped odomToBase(const robot::RobotState& state, const Frames& frames,
                                           const ros::Time& stamp)
{
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = frames.odom;
    t.child_frame_id = frames.base;
    t.transform = toTransform(state.wheels());
    return t;
}

geometry_msgs::TransformStamped mapToOdom(const mrpt::math::TPose2D& estimate,
                                          const mrpt::math::TPose2D& wheels, const Frames& frames,
                                          const ros::Time& stamp)
{
    // map->odom ⊕ odom->base = map->base: map->odom = estimate ⊕ wheels⁻¹
    const mrpt::math::TPose2D inverse = mrpt::math::TPose2D(0, 0, 0) - wheels;
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = frames.map;
    t.child_frame_id = frames.odom;
    t.transform = toTransform(estimate + inverse);
    return t;
}

geometry_msgs::TransformStamped baseToSonar(const robot::SonarReading& reading,
                                            const Frames& frames, const ros::Time& stamp)
{
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = frames.base;
    t.child_frame_id = frames.sonar(reading.id);
    t.transform = toTransform(reading.sensor_pose);
    return t;
}

sensor_msgs::Range toRange(const robot::SonarReading& reading, double state_time,
                           const Frames& frames, const ros::Time& stamp, double cone_rad,
                           double min_range, double max_range)
{
    sensor_msgs::Range r;
    const double age = std::max(0.0, state_time - reading.time);
    r.header.stamp = stamp.toSec() > age ? stamp - ros::Duration(age) : stamp;
    r.header.frame_id = frames.sonar(reading.id);
    r.radiation_type = sensor_msgs::Range::ULTRASOUND;
    r.field_of_view = static_cast<float>(cone_rad);
    r.min_range = static_cast<float>(min_range);
    r.max_range = static_cast<float>(max_range);
    r.range =
        reading.echo ? static_cast<float>(reading.range) : std::numeric_limits<float>::infinity();
    return r;
}

sensor_msgs::PointCloud2 ringCloud(const std::vector<robot::SonarReading>& readings,
                                   const Frames& frames, const ros::Time& stamp)
{
    sensor_msgs::PointCloud2 cloud;
    cloud.header.stamp = stamp;
    cloud.header.frame_id = frames.base;
    std::size_t echoes = 0;
    for (const auto& r : readings)
    {
        echoes += r.echo ? 1 : 0;
    }
    sensor_msgs::PointCloud2Modifier modifier(cloud);
    modifier.setPointCloud2FieldsByString(1, "xyz");
    modifier.resize(echoes);
    sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z");
    for (const auto& r : readings)
    {
        if (!r.echo)
        {
            continue;
        }
        const auto& s = r.sensor_pose;
        *x = static_cast<float>(s.x + r.range * std::cos(s.phi));
        *y = static_cast<float>(s.y + r.range * std::sin(s.phi));
        *z = 0.0f;
        ++x;
        ++y;
        ++z;
    }
    return cloud;
}

nav_msgs::OccupancyGrid toOccupancyGrid(const mrpt::maps::COccupancyGridMap2D& grid,
                                        const Frames& frames, const ros::Time& stamp)
{
    nav_msgs::OccupancyGrid g;
    g.header.stamp = stamp;
    g.header.frame_id = frames.map;
    g.info.map_load_time = stamp;
    g.info.resolution = grid.getResolution();
    g.info.width = static_cast<std::uint32_t>(grid.getSizeX());
    g.info.height = static_cast<std::uint32_t>(grid.getSizeY());
    g.info.origin = toPose({grid.getXMin(), grid.getYMin(), 0});
    g.data.resize(static_cast<std::size_t>(g.info.width) * g.info.height);
    for (unsigned j = 0; j < g.info.height; ++j)
    {
        for (unsigned i = 0; i < g.info.width; ++i)
        {
            const float free = grid.getCell(static_cast<int>(i), static_cast<int>(j));
            auto& cell = g.data[static_cast<std::size_t>(j) * g.info.width + i];
            cell = std::abs(free - 0.5f) < 1e-3f
                       ? std::int8_t{-1}
                       : static_cast<std::int8_t>(std::lround((1.0f - free) * 100.0f));
        }
    }
    return g;
}

nav_msgs::Path toPath(const std::vector<mrpt::math::TPoint2D>& points, const Frames& frames,
                      const ros::Time& stamp)
{
    nav_msgs::Path path;
    path.header.stamp = stamp;
    path.header.frame_id = frames.map;
    for (std::size_t k = 0; k < points.size(); ++k)
    {
        // (heading along the way, to the next point: RViz draws the poses' arrows)
        const auto& p = points[k];
        const auto& q = k + 1 < points.size() ? points[k + 1] : p;
        const double phi =
            k + 1 < points.size()
                ? std::atan2(q.y - p.y, q.x - p.x)
                : (k > 0 ? std::atan2(p.y - points[k - 1].y, p.x - points[k - 1].x) : 0.0);
        geometry_msgs::PoseStamped s;
        s.header = path.header;
        s.pose = toPose({p.x, p.y, phi});
        path.poses.push_back(s);
    }
    return path;
}

nav_msgs::Path toPath(const std::vector<mrpt::math::TPose2D>& poses, const Frames& frames,
                      const ros::Time& stamp)
{
    nav_msgs::Path path;
    path.header.stamp = stamp;
    path.header.frame_id = frames.map;
    for (const auto& p : poses)
    {
        geometry_msgs::PoseStamped s;
        s.header = path.header;
        s.pose = toPose(p);
        path.poses.push_back(s);
    }
    return path;
}

sensor_msgs::BatteryState toBattery(const robot::RobotState& state, const ros::Time& stamp)
{
    const float unknown = std::numeric_limits<float>::quiet_NaN();
    sensor_msgs::BatteryState b;
    b.header.stamp = stamp;
    b.voltage = static_cast<float>(state.battery);
    b.current = unknown;
    b.charge = unknown;
    b.capacity = unknown;
    b.design_capacity = unknown;
    b.percentage = unknown;
    b.power_supply_status = sensor_msgs::BatteryState::POWER_SUPPLY_STATUS_UNKNOWN;
    b.power_supply_health = sensor_msgs::BatteryState::POWER_SUPPLY_HEALTH_UNKNOWN;
    b.power_supply_technology = sensor_msgs::BatteryState::POWER_SUPPLY_TECHNOLOGY_UNKNOWN;
    b.present = true;
    return b;
}

std_msgs::UInt8MultiArray toBumpers(const robot::RobotState& state)
{
    std_msgs::UInt8MultiArray m;
    m.layout.dim.resize(1);
    m.layout.dim[0].label = "front,rear";
    m.layout.dim[0].size = 2;
    m.layout.dim[0].stride = 2;
    m.data = {state.bumpers.front, state.bumpers.rear};
    return m;
}

sensor_msgs::JointState headJoints(const robot::PanTiltState& head, const Frames& frames,
                                   const ros::Time& stamp)
{
    sensor_msgs::JointState j;
    j.header.stamp = stamp;
    j.name = {frames.pan(), frames.tilt()};
    j.position = {head.pan.position, head.tilt.position};
    j.velocity = {head.pan.velocity, head.tilt.velocity};
    return j;
}

sensor_msgs::Image toImage(const cv::Mat& bgr, const std::string& frame_id, const ros::Time& stamp)
{
    if (bgr.type() != CV_8UC3)
    {
        throw std::invalid_argument("a camera frame to publish must be BGR, 8 bits a channel");
    }
    sensor_msgs::Image image;
    image.header.stamp = stamp;
    image.header.frame_id = frame_id;
    image.height = static_cast<std::uint32_t>(bgr.rows);
    image.width = static_cast<std::uint32_t>(bgr.cols);
    image.encoding = "bgr8";
    image.is_bigendian = 0;
    image.step = image.width * 3;
    image.data.resize(static_cast<std::size_t>(image.step) * image.height);
    for (int r = 0; r < bgr.rows; ++r)
    {
        std::copy_n(bgr.ptr<std::uint8_t>(r), image.step,
                    image.data.begin() + static_cast<std::ptrdiff_t>(r) * image.step);
    }
    return image;
}

}  // namespace marco::rosbridge
