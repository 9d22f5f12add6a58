// SPDX-License-Identifier: BSD-3-Clause
// MARCO as ROS messages: frames under a namespace, poses and yaw both ways, the odometry and
// the map -> odom correction, sonar ranges (no echo is +inf, stamped when fired) and the ring's
// cloud, an occupancy grid cell for cell, paths, the battery and the bumpers.
#include <gtest/gtest.h>
#include <marco/map/World.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/rosbridge/Messages.h>
#include <marco/sim/Simulator.h>
#include <mrpt/math/wrap2pi.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>

using namespace marco;
using mrpt::math::TPose2D;

TEST(RosFrames, ARobotsFramesAreUnderItsNamespaceAndTheMapIsShared)
{
    const auto f = rosbridge::Frames::under("/robot3/");
    EXPECT_EQ(f.map, "map");
    EXPECT_EQ(f.odom, "robot3/odom");
    EXPECT_EQ(f.base, "robot3/base_link");
    EXPECT_EQ(f.sonar(7), "robot3/sonar_7");
    EXPECT_EQ(f.pan(), "robot3/ptu_pan");
    const auto none = rosbridge::Frames::under("");
    EXPECT_EQ(none.odom, "odom");
    EXPECT_EQ(none.sonar(0), "sonar_0");
}

TEST(RosMessages, APoseGoesToRosAndBackWithItsHeading)
{
    for (const double phi : {0.0, 0.5, -2.0, 3.1})
    {
        const TPose2D p(1.5, -2.25, phi);
        const auto pose = rosbridge::toPose(p);
        EXPECT_DOUBLE_EQ(pose.position.x, 1.5);
        EXPECT_NEAR(std::hypot(std::hypot(pose.orientation.z, pose.orientation.w),
                               std::hypot(pose.orientation.x, pose.orientation.y)),
                    1.0, 1e-12)
            << "a unit quaternion";
        const TPose2D back = rosbridge::fromPose(pose);
        EXPECT_NEAR(mrpt::math::wrapToPi(back.phi - phi), 0.0, 1e-12);
        EXPECT_DOUBLE_EQ(back.y, -2.25);
    }
}

TEST(RosMessages, OdometryIsTheWheelsAndMapToOdomTakesThemToTheEstimate)
{
    robot::RobotState s;
    s.wheel_odometry = TPose2D(2.0, 1.0, M_PI / 2);
    s.odometry = TPose2D(2.5, 0.5, M_PI / 2 + 0.1);  // the localiser's estimate
    s.velocity = 0.3;
    s.rotational_velocity = -0.2;
    const auto f = rosbridge::Frames::under("r");
    const ros::Time stamp(100, 5);
    const auto o = rosbridge::toOdometry(s, f, stamp);
    EXPECT_EQ(o.header.frame_id, "r/odom");
    EXPECT_EQ(o.child_frame_id, "r/base_link");
    EXPECT_EQ(o.header.stamp, stamp);
    EXPECT_DOUBLE_EQ(o.pose.pose.position.x, 2.0) << "the wheels', not the estimate";
    EXPECT_DOUBLE_EQ(o.twist.twist.linear.x, 0.3);
    EXPECT_DOUBLE_EQ(o.twist.twist.angular.z, -0.2);
    const auto odom = rosbridge::odomToBase(s, f, stamp);
    EXPECT_EQ(odom.child_frame_id, "r/base_link");
    EXPECT_DOUBLE_EQ(odom.transform.translation.y, 1.0);

    const auto m = rosbridge::mapToOdom(s.odometry, *s.wheel_odometry, f, stamp);
    EXPECT_EQ(m.header.frame_id, "map");
    EXPECT_EQ(m.child_frame_id, "r/odom");
    // map->odom ⊕ odom->base is the estimate
    geometry_msgs::Pose mo;
    mo.position.x = m.transform.translation.x;
    mo.position.y = m.transform.translation.y;
    mo.orientation = m.transform.rotation;
    const TPose2D composed = rosbridge::fromPose(mo) + *s.wheel_odometry;
    EXPECT_NEAR(composed.x, 2.5, 1e-9);
    EXPECT_NEAR(composed.y, 0.5, 1e-9);
    EXPECT_NEAR(composed.phi, M_PI / 2 + 0.1, 1e-9);
}

TEST(RosMessages, ASonarReadsItsRangeInItsFrameAndNoEchoIsInfinite)
{
    robot::SonarReading r;
    r.id = 4;
    r.sensor_pose = robot::pioneer2dx::sonarPoses()[4];
    r.range = 1.25;
    r.echo = true;
    r.time = 9.96;
    const auto f = rosbridge::Frames::under("robot0");
    const ros::Time stamp(50, 0);
    const auto range = rosbridge::toRange(r, 10.0, f, stamp, mrpt::DEG2RAD(25.0), 0.1, 5.0);
    EXPECT_EQ(range.header.frame_id, "robot0/sonar_4");
    EXPECT_EQ(range.radiation_type, sensor_msgs::Range::ULTRASOUND);
    EXPECT_FLOAT_EQ(range.range, 1.25f);
    EXPECT_NEAR(range.field_of_view, 0.436f, 1e-3);
    EXPECT_NEAR((stamp - range.header.stamp).toSec(), 0.04, 1e-6) << "stamped when it fired";
    r.echo = false;
    EXPECT_TRUE(std::isinf(rosbridge::toRange(r, 10.0, f, stamp, 0.4, 0.1, 5.0).range));
    const auto t = rosbridge::baseToSonar(r, f, stamp);
    EXPECT_EQ(t.header.frame_id, "robot0/base_link");
    EXPECT_EQ(t.child_frame_id, "robot0/sonar_4");
    EXPECT_DOUBLE_EQ(t.transform.translation.x, r.sensor_pose.x);
}

TEST(RosMessages, TheRingsCloudHoldsEachEchoWhereItCameFrom)
{
    std::vector<robot::SonarReading> ring(3);
    ring[0].sensor_pose = {0.1, 0.0, 0.0};
    ring[0].range = 1.0;
    ring[0].echo = true;
    ring[1].echo = false;  // heard nothing: not in the cloud
    ring[2].sensor_pose = {0.0, 0.1, M_PI / 2};
    ring[2].range = 0.5;
    ring[2].echo = true;
    const auto cloud = rosbridge::ringCloud(ring, rosbridge::Frames::under(""), ros::Time(1, 0));
    EXPECT_EQ(cloud.header.frame_id, "base_link");
    ASSERT_EQ(cloud.width * cloud.height, 2u);
    sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x"), y(cloud, "y");
    EXPECT_NEAR(*x, 1.1f, 1e-6);
    EXPECT_NEAR(*y, 0.0f, 1e-6);
    ++x;
    ++y;
    EXPECT_NEAR(*x, 0.0f, 1e-6);
    EXPECT_NEAR(*y, 0.6f, 1e-6);
}

TEST(RosMessages, TheOccupancyGridMatchesTheRasterCellForCell)
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 3, 2);
    w.objects.push_back(map::rectangleObject("box", map::ObjectCode::Fixed, 1, 1, 0.4, 0.3));
    map::RasterParams rp;
    rp.resolution = 0.05;
    const map::Raster raster = map::rasterize(w, rp);
    auto grid = raster.grid;
    grid.setCell(0, 0, 0.5f);  // one cell never seen
    const auto g = rosbridge::toOccupancyGrid(grid, rosbridge::Frames::under("x"), ros::Time(1, 0));
    EXPECT_EQ(g.header.frame_id, "map");
    ASSERT_EQ(g.info.width, grid.getSizeX());
    ASSERT_EQ(g.info.height, grid.getSizeY());
    EXPECT_FLOAT_EQ(g.info.resolution, 0.05f);
    EXPECT_NEAR(g.info.origin.position.x, grid.getXMin(), 1e-6);
    std::size_t obstacles = 0;
    for (unsigned j = 0; j < g.info.height; ++j)
    {
        for (unsigned i = 0; i < g.info.width; ++i)
        {
            const auto cell = g.data[j * g.info.width + i];
            if (i == 0 && j == 0)
            {
                EXPECT_EQ(cell, -1) << "unknown";
                continue;
            }
            const bool obstacle = grid.getCell(static_cast<int>(i), static_cast<int>(j)) < 0.5f;
            EXPECT_EQ(cell > 50, obstacle) << i << ", " << j;
            obstacles += obstacle ? 1 : 0;
        }
    }
    EXPECT_GT(obstacles, 50u) << "the walls and the box";
}

TEST(RosMessages, PathsTrailsTheBatteryAndTheBumpers)
{
    const std::vector<mrpt::math::TPoint2D> points{{0, 0}, {1, 0}, {1, 1}};
    const auto path = rosbridge::toPath(points, rosbridge::Frames::under(""), ros::Time(2, 0));
    ASSERT_EQ(path.poses.size(), 3u);
    EXPECT_EQ(path.header.frame_id, "map");
    EXPECT_NEAR(rosbridge::fromPose(path.poses[1].pose).phi, M_PI / 2, 1e-9)
        << "each pose heads for the next";
    const std::vector<TPose2D> trail{{0, 0, 0}, {0.05, 0, 0.1}};
    EXPECT_EQ(rosbridge::toPath(trail, rosbridge::Frames::under(""), ros::Time(2, 0)).poses.size(),
              2u);
    robot::RobotState s;
    s.battery = 12.6;
    s.bumpers.front = 0b00100;
    s.bumpers.rear = 0b10000;
    const auto b = rosbridge::toBattery(s, ros::Time(3, 0));
    EXPECT_FLOAT_EQ(b.voltage, 12.6f);
    EXPECT_TRUE(std::isnan(b.percentage)) << "not measured";
    const auto bumpers = rosbridge::toBumpers(s);
    ASSERT_EQ(bumpers.data.size(), 2u);
    EXPECT_EQ(bumpers.data[0], 0b00100);
    EXPECT_EQ(bumpers.data[1], 0b10000);
}

TEST(RosMessages, TheHeadsJointsAndACameraFrame)
{
    robot::PanTiltState head;
    head.pan.position = 0.5;
    head.tilt.position = -0.2;
    head.pan.velocity = 0.1;
    const auto j = rosbridge::headJoints(head, rosbridge::Frames::under("r"), ros::Time(1, 0));
    ASSERT_EQ(j.name.size(), 2u);
    EXPECT_EQ(j.name[0], "r/ptu_pan");
    EXPECT_DOUBLE_EQ(j.position[1], -0.2);
    EXPECT_DOUBLE_EQ(j.velocity[0], 0.1);
    cv::Mat bgr(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));
    bgr.at<cv::Vec3b>(1, 2) = cv::Vec3b(1, 2, 3);
    const auto image = rosbridge::toImage(bgr, "r/camera", ros::Time(1, 0));
    EXPECT_EQ(image.encoding, "bgr8");
    EXPECT_EQ(image.width, 3u);
    EXPECT_EQ(image.step, 9u);
    EXPECT_EQ(image.data[0], 10);
    EXPECT_EQ(image.data[1 * 9 + 2 * 3 + 2], 3);
    EXPECT_THROW(rosbridge::toImage(cv::Mat(2, 2, CV_8UC1), "c", ros::Time(1, 0)),
                 std::invalid_argument);
}
