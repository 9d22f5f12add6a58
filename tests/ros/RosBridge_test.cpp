// SPDX-License-Identifier: BSD-3-Clause
// marco-ros-bridge on a real ROS graph (rosmaster of the test's own on a free loopback port)
// with roscpp clients: odom and sonar at their rates in their frames, cmd_vel moving the robot
// and silence stopping it, the map cell for cell, a goal planned and driven to, two robots in
// two namespaces, rosbag recording and playing back, the master going away and coming back.
#include "RosGraph.h"

#include <marco/map/MapLoader.h>
#include <marco/map/Rasterizer.h>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/UInt8MultiArray.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

using namespace marco;
using marco::rostest::Child;
using marco::rostest::RosGraph;
using marco::rostest::spinUntil;

namespace
{
const std::string kOffice = std::string(MARCO_MAPS_DIR) + "/office/office.map";

class RosBridge : public ::testing::Test
{
protected:
    std::vector<Child> children;

    std::string out(const std::string& name) const
    {
        return (RosGraph::instance()->dir() / name).string();
    }
    /** marco-ros-bridge on the simulated office (the robot at the map's start) under ns. */
    Child& bridge(const std::string& ns, const std::vector<std::string>& extra = {})
    {
        std::vector<std::string> argv{
            MARCO_ROS_BRIDGE_BIN, "--robot", "sim:" + kOffice, "--map", kOffice, "--ns", ns};
        argv.insert(argv.end(), extra.begin(), extra.end());
        children.emplace_back(argv, out("bridge_" + ns + ".txt"));
        return children.back();
    }
    /** What a child wrote to out(name). */
    std::string text(const std::string& name) const
    {
        std::ifstream f(out(name));
        std::stringstream s;
        s << f.rdbuf();
        return s.str();
    }
    /** What the bridge under ns wrote. */
    std::string log(const std::string& ns) const { return text("bridge_" + ns + ".txt"); }
};

/** The latest message on a topic, and how many came. */
template <class M>
struct Latest
{
    Latest(ros::NodeHandle& nh, const std::string& topic)
        : sub(nh.subscribe<M>(topic, 100,
                              [this](const typename M::ConstPtr& m)
                              {
                                  last = *m;
                                  ++count;
                                  all.push_back(*m);
                              }))
    {
    }
    ros::Subscriber sub;
    M last;
    std::size_t count{0};
    std::vector<M> all;
};

/** Messages a second, by their stamps. */
template <class M>
double rateByStamps(const std::vector<M>& messages)
{
    if (messages.size() < 2)
    {
        return 0;
    }
    const double span = (messages.back().header.stamp - messages.front().header.stamp).toSec();
    return span > 0 ? static_cast<double>(messages.size() - 1) / span : 0;
}

void publishFor(ros::Publisher& pub, const geometry_msgs::Twist& twist, double seconds)
{
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < end)
    {
        pub.publish(twist);
        spinUntil([] { return false; }, 0.1);
    }
}
}  // namespace

TEST_F(RosBridge, OdomAndSonarArriveAtTheirRatesInTheirFrames)
{
    bridge("robot0");
    ros::NodeHandle nh;
    Latest<nav_msgs::Odometry> odom(nh, "/robot0/odom");
    Latest<sensor_msgs::Range> sonar(nh, "/robot0/sonar");
    ASSERT_TRUE(spinUntil([&] { return odom.count >= 30 && sonar.count >= 160; }, 30))
        << odom.count << " odom, " << sonar.count << " sonar\n"
        << log("robot0");
    EXPECT_EQ(odom.last.header.frame_id, "robot0/odom");
    EXPECT_EQ(odom.last.child_frame_id, "robot0/base_link");
    EXPECT_NEAR(odom.last.pose.pose.position.x, 1.0, 0.05) << "the office's start";
    const double odomRate = rateByStamps(odom.all);
    EXPECT_GT(odomRate, 8.0);
    EXPECT_LT(odomRate, 12.0) << "the robot's 10 Hz cycle";
    // (two sonars fire every 40 ms: 50 readings a second)
    const double sonarRate = rateByStamps(std::vector<sensor_msgs::Range>(
        sonar.all.begin() + 16, sonar.all.end()));  // (the first cycle's 16 come at once)
    EXPECT_GT(sonarRate, 35.0);
    EXPECT_LT(sonarRate, 65.0);
    std::set<std::string> frames;
    for (const auto& r : sonar.all)
    {
        frames.insert(r.header.frame_id);
        EXPECT_EQ(r.radiation_type, sensor_msgs::Range::ULTRASOUND);
    }
    EXPECT_EQ(frames.size(), 16u) << "each sonar in its own frame";
    EXPECT_TRUE(frames.count("robot0/sonar_0") && frames.count("robot0/sonar_15"));
}

TEST_F(RosBridge, CmdVelMovesTheRobotAndSilenceStopsIt)
{
    bridge("robot0");
    ros::NodeHandle nh;
    Latest<nav_msgs::Odometry> odom(nh, "/robot0/odom");
    ros::Publisher cmd = nh.advertise<geometry_msgs::Twist>("/robot0/cmd_vel", 10);
    ASSERT_TRUE(spinUntil([&] { return odom.count >= 5 && cmd.getNumSubscribers() > 0; }, 30))
        << log("robot0");
    const auto start = odom.last.pose.pose.position;
    geometry_msgs::Twist forward;
    forward.linear.x = 0.3;
    publishFor(cmd, forward, 2.0);
    EXPECT_GT(odom.last.twist.twist.linear.x, 0.2) << "driving at the speed given";
    const double moved = std::hypot(odom.last.pose.pose.position.x - start.x,
                                    odom.last.pose.pose.position.y - start.y);
    EXPECT_GT(moved, 0.3) << "2 s at 0.3 m/s";
    // silence: the watchdog (0.5 s) stops it
    ASSERT_TRUE(spinUntil([&] { return std::abs(odom.last.twist.twist.linear.x) < 1e-3; }, 3))
        << odom.last.twist.twist.linear.x;
    const auto stopped = odom.last.pose.pose.position;
    spinUntil([] { return false; }, 1.0);
    EXPECT_NEAR(odom.last.pose.pose.position.x, stopped.x, 0.01) << "and it stays stopped";
}

TEST_F(RosBridge, TheMapMatchesTheRasterCellForCell)
{
    bridge("robot0");
    ros::NodeHandle nh;
    Latest<nav_msgs::OccupancyGrid> grid(nh, "/robot0/map");
    ASSERT_TRUE(spinUntil([&] { return grid.count >= 1; }, 30)) << log("robot0");
    core::Diagnostics warnings;
    const map::Raster raster = map::rasterize(map::loadMapOrThrow(kOffice, {}, warnings));
    const auto& g = grid.last;
    EXPECT_EQ(g.header.frame_id, "map");
    ASSERT_EQ(g.info.width, raster.grid.getSizeX());
    ASSERT_EQ(g.info.height, raster.grid.getSizeY());
    EXPECT_NEAR(g.info.resolution, raster.grid.getResolution(), 1e-6);
    EXPECT_NEAR(g.info.origin.position.x, raster.grid.getXMin(), 1e-6);
    EXPECT_NEAR(g.info.origin.position.y, raster.grid.getYMin(), 1e-6);
    std::size_t differ = 0, obstacles = 0;
    for (unsigned j = 0; j < g.info.height; ++j)
    {
        for (unsigned i = 0; i < g.info.width; ++i)
        {
            const bool obstacle =
                raster.grid.getCell(static_cast<int>(i), static_cast<int>(j)) < 0.5f;
            obstacles += obstacle ? 1 : 0;
            differ += (g.data[j * g.info.width + i] > 50) != obstacle ? 1 : 0;
        }
    }
    EXPECT_GT(obstacles, 1000u);
    EXPECT_EQ(differ, 0u);
    // a subscriber that comes later gets it too (latched)
    Latest<nav_msgs::OccupancyGrid> late(nh, "/robot0/map");
    EXPECT_TRUE(spinUntil([&] { return late.count >= 1; }, 10));
}

TEST_F(RosBridge, AGoalGivesAPlanAndTheRobotArrives)
{
    bridge("robot0");
    ros::NodeHandle nh;
    Latest<nav_msgs::Odometry> odom(nh, "/robot0/odom");
    Latest<nav_msgs::Path> plan(nh, "/robot0/plan");
    ros::Publisher goal =
        nh.advertise<geometry_msgs::PoseStamped>("/robot0/move_base_simple/goal", 1, true);
    ASSERT_TRUE(spinUntil([&] { return odom.count >= 5 && goal.getNumSubscribers() > 0; }, 30))
        << log("robot0");
    geometry_msgs::PoseStamped g;
    g.header.frame_id = "map";
    g.pose.position.x = 2.0;
    g.pose.position.y = 1.8;
    g.pose.orientation.w = 1;
    goal.publish(g);
    ASSERT_TRUE(spinUntil([&] { return !plan.last.poses.empty(); }, 30)) << log("robot0");
    EXPECT_EQ(plan.last.header.frame_id, "map");
    const auto& end = plan.last.poses.back().pose.position;
    EXPECT_NEAR(end.x, 2.0, 0.05);
    EXPECT_NEAR(end.y, 1.8, 0.05);
    EXPECT_TRUE(spinUntil(
        [&]
        {
            const auto& p = odom.last.pose.pose.position;
            return std::hypot(p.x - 2.0, p.y - 1.8) < 0.15 &&
                   std::abs(odom.last.twist.twist.linear.x) < 1e-3;
        },
        60))
        << "at " << odom.last.pose.pose.position.x << ", " << odom.last.pose.pose.position.y;
}

TEST_F(RosBridge, TwoRobotsInTwoNamespacesMoveIndependently)
{
    bridge("robot0");
    bridge("robot1");
    ros::NodeHandle nh;
    Latest<nav_msgs::Odometry> odom0(nh, "/robot0/odom"), odom1(nh, "/robot1/odom");
    Latest<tf2_msgs::TFMessage> tf(nh, "/tf");
    ros::Publisher cmd0 = nh.advertise<geometry_msgs::Twist>("/robot0/cmd_vel", 10);
    ASSERT_TRUE(spinUntil(
        [&] { return odom0.count >= 5 && odom1.count >= 5 && cmd0.getNumSubscribers() > 0; }, 30))
        << log("robot0") << log("robot1");
    const auto start0 = odom0.last.pose.pose.position, start1 = odom1.last.pose.pose.position;
    geometry_msgs::Twist turn;
    turn.angular.z = 0.5;
    turn.linear.x = 0.2;
    publishFor(cmd0, turn, 2.0);
    EXPECT_GT(std::hypot(odom0.last.pose.pose.position.x - start0.x,
                         odom0.last.pose.pose.position.y - start0.y),
              0.15)
        << "robot0 was driven";
    EXPECT_NEAR(odom1.last.pose.pose.position.x, start1.x, 1e-6) << "robot1 was not";
    EXPECT_NEAR(odom1.last.pose.pose.position.y, start1.y, 1e-6);
    std::set<std::string> edges;  // parent>child
    for (const auto& m : tf.all)
    {
        for (const auto& t : m.transforms)
        {
            edges.insert(t.header.frame_id + ">" + t.child_frame_id);
        }
    }
    EXPECT_TRUE(edges.count("robot0/odom>robot0/base_link"));
    EXPECT_TRUE(edges.count("robot1/odom>robot1/base_link"));
    EXPECT_TRUE(edges.count("map>robot0/odom") && edges.count("map>robot1/odom"))
        << "one tree, map at its root";
}

TEST_F(RosBridge, ARosbagRecordingOfTheTopicsPlaysBack)
{
    bridge("robot0");
    ros::NodeHandle nh;
    Latest<nav_msgs::Odometry> odom(nh, "/robot0/odom");
    ASSERT_TRUE(spinUntil([&] { return odom.count >= 3; }, 30)) << log("robot0");
    const std::string bag = out("run.bag");
    {
        Child record(
            {"rosbag", "record", "-O", bag, "--duration=3", "/robot0/odom", "/robot0/sonar"},
            out("record.txt"));
        ASSERT_TRUE(spinUntil([&] { return !record.running(); }, 30)) << "rosbag record ended";
    }
    children.clear();  // the bridge gone: what comes now is the bag's
    ASSERT_TRUE(std::filesystem::exists(bag));
    Latest<nav_msgs::Odometry> played(nh, "/robot0/odom");
    Latest<sensor_msgs::Range> sonar(nh, "/robot0/sonar");
    Child play({"rosbag", "play", "-q", "-d", "1", bag}, out("play.txt"));
    EXPECT_TRUE(spinUntil([&] { return played.count >= 15 && sonar.count >= 60; }, 30))
        << played.count << " odom, " << sonar.count << " sonar played";
    EXPECT_EQ(played.last.header.frame_id, "robot0/odom");
}

TEST_F(RosBridge, TheMasterGoingAwayAndComingBackIsSurvived)
{
    Child& b = bridge("robot0");
    ros::NodeHandle nh;
    Latest<nav_msgs::Odometry> odom(nh, "/robot0/odom");
    ASSERT_TRUE(spinUntil([&] { return odom.count >= 3; }, 30)) << log("robot0");
    RosGraph::instance()->stopMaster();
    spinUntil([] { return false; }, 2.0);
    EXPECT_TRUE(b.running()) << "no master, no crash:\n" << log("robot0");
    const std::size_t during = odom.count;
    spinUntil([] { return false; }, 1.0);
    EXPECT_GT(odom.count, during) << "the connection made before goes on without the master";
    RosGraph::instance()->startMaster();
    ASSERT_TRUE(RosGraph::instance()->waitForMaster());
    spinUntil([] { return false; }, 2.0);
    EXPECT_TRUE(b.running()) << log("robot0");
    EXPECT_EQ(b.stop(), 0) << "a clean stop on SIGTERM:\n" << log("robot0");
}

TEST_F(RosBridge, TheFleetLaunchFileBringsUpMarcoSimAndABridgePerRobotOnTheMap)
{
    // (roslaunch on the test's master, marco-sim on free ports)
    const unsigned short port = rostest::freeLoopbackPorts(3);
    ::setenv("ROS_PACKAGE_PATH", MARCO_SHARE_DIR, 1);
    ::setenv("MARCO_BUILD_DIR", MARCO_BUILD_DIR, 1);
    ::unsetenv("MARCO_BIN_DIR");
    children.emplace_back(std::vector<std::string>{"roslaunch", "marco_ros", "fleet.launch",
                                                   "robots:=3", "port:=" + std::to_string(port)},
                          out("launch.txt"));
    ros::NodeHandle nh;
    std::vector<std::unique_ptr<Latest<nav_msgs::Odometry>>> odom;
    for (int k = 0; k < 3; ++k)
    {
        odom.push_back(std::make_unique<Latest<nav_msgs::Odometry>>(
            nh, "/robot" + std::to_string(k) + "/odom"));
    }
    Latest<tf2_msgs::TFMessage> tf(nh, "/tf");
    ASSERT_TRUE(spinUntil(
        [&] {
            return std::all_of(odom.begin(), odom.end(),
                               [](const auto& o) { return o->count >= 5; });
        },
        60))
        << text("launch.txt");
    std::set<std::pair<long, long>> places;  // (cm)
    for (int k = 0; k < 3; ++k)
    {
        const auto& m = odom[static_cast<std::size_t>(k)]->last;
        EXPECT_EQ(m.header.frame_id, "robot" + std::to_string(k) + "/odom");
        places.insert(
            {std::lround(m.pose.pose.position.x * 100), std::lround(m.pose.pose.position.y * 100)});
    }
    EXPECT_EQ(places.size(), 3u) << "each robot where marco-sim put it, not all at the start";
    std::set<std::string> edges;
    for (const auto& m : tf.all)
    {
        for (const auto& t : m.transforms)
        {
            edges.insert(t.header.frame_id + ">" + t.child_frame_id);
        }
    }
    for (int k = 0; k < 3; ++k)
    {
        EXPECT_TRUE(edges.count("map>robot" + std::to_string(k) + "/odom")) << k;
    }
}

TEST_F(RosBridge, TheHeadsJointsAndTheCameraArePublishedAndPtuCmdPointsTheHead)
{
    bridge("robot0", {"--camera", "sim"});  // (the simulated robot brings its head)
    ros::NodeHandle nh;
    Latest<sensor_msgs::JointState> joints(nh, "/robot0/ptu/joint_states");
    Latest<sensor_msgs::Image> image(nh, "/robot0/camera/image_raw");
    ros::Publisher cmd = nh.advertise<sensor_msgs::JointState>("/robot0/ptu/cmd", 1);
    ASSERT_TRUE(spinUntil(
        [&] { return joints.count >= 3 && image.count >= 1 && cmd.getNumSubscribers() > 0; }, 30))
        << joints.count << " joint states, " << image.count << " images\n"
        << log("robot0");
    ASSERT_EQ(joints.last.name.size(), 2u);
    EXPECT_EQ(joints.last.name[0], "robot0/ptu_pan");
    EXPECT_EQ(joints.last.name[1], "robot0/ptu_tilt");
    EXPECT_EQ(image.last.encoding, "bgr8");
    EXPECT_GT(image.last.width, 0u);
    EXPECT_EQ(image.last.step, image.last.width * 3);
    EXPECT_EQ(image.last.data.size(), image.last.step * image.last.height);
    sensor_msgs::JointState point;
    point.name = {"pan", "tilt"};
    point.position = {0.5, -0.2};
    cmd.publish(point);
    EXPECT_TRUE(spinUntil(
        [&]
        {
            return joints.last.position.size() == 2 &&
                   std::abs(joints.last.position[0] - 0.5) < 0.01 &&
                   std::abs(joints.last.position[1] + 0.2) < 0.01;
        },
        20))
        << "pan " << joints.last.position[0] << ", tilt " << joints.last.position[1];
}

TEST_F(RosBridge, AnInitialPoseStartsTheLocaliserThereAndMapToOdomSaysSo)
{
    bridge("robot0");
    ros::NodeHandle nh;
    Latest<tf2_msgs::TFMessage> tf(nh, "/tf");
    ros::Publisher pose =
        nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("/robot0/initialpose", 1, true);
    const auto mapToOdom = [&]() -> std::optional<geometry_msgs::Transform>
    {
        for (auto it = tf.all.rbegin(); it != tf.all.rend(); ++it)
        {
            for (const auto& t : it->transforms)
            {
                if (t.header.frame_id == "map" && t.child_frame_id == "robot0/odom")
                {
                    return t.transform;
                }
            }
        }
        return std::nullopt;
    };
    ASSERT_TRUE(spinUntil([&] { return mapToOdom() && pose.getNumSubscribers() > 0; }, 30))
        << log("robot0");
    EXPECT_NEAR(mapToOdom()->translation.x, 0.0, 1e-6) << "the identity before";
    // the robot stands at the office's start (1, 1) heading 0: told it is 0.3 m further on
    geometry_msgs::PoseWithCovarianceStamped p;
    p.header.frame_id = "map";
    p.pose.pose.position.x = 1.3;
    p.pose.pose.position.y = 1.0;
    p.pose.pose.orientation.w = 1;
    pose.publish(p);
    EXPECT_TRUE(spinUntil([&] { return std::abs(mapToOdom()->translation.x - 0.3) < 0.05; }, 20))
        << "map -> odom x " << mapToOdom()->translation.x << "\n"
        << log("robot0");
}

TEST_F(RosBridge, ItsOwnParametersComeFromTheParameterServerToo)
{
    ros::param::set("/robot0/marco_bridge/rate_hz", 5);
    bridge("robot0");
    ros::NodeHandle nh;
    Latest<nav_msgs::Odometry> odom(nh, "/robot0/odom");
    ASSERT_TRUE(spinUntil([&] { return odom.count >= 15; }, 30)) << log("robot0");
    EXPECT_NEAR(rateByStamps(odom.all), 5.0, 1.0) << "~rate_hz = 5";
    ros::param::set("/robot1/marco_bridge/cmd_vel_timeout_s", -1.0);
    Child& bad = bridge("robot1");
    ASSERT_TRUE(spinUntil([&] { return !bad.running(); }, 30));
    EXPECT_EQ(bad.stop(), 2);
    EXPECT_NE(log("robot1").find("ROS parameter /robot1/marco_bridge/cmd_vel_timeout_s"),
              std::string::npos)
        << log("robot1");
}

TEST_F(RosBridge, WithoutAMasterItWaitsSaysSoAndStopsOnSigterm)
{
    const std::string ours = std::getenv("ROS_MASTER_URI");
    const std::string nobody =
        "http://127.0.0.1:" + std::to_string(rostest::freeLoopbackPort());  // (none there)
    ::setenv("ROS_MASTER_URI", nobody.c_str(), 1);
    Child& waiting = bridge("robot0");
    ::setenv("ROS_MASTER_URI", ours.c_str(), 1);
    ASSERT_TRUE(spinUntil(
        [&] {
            return log("robot0").find("waiting for the ROS master at " + nobody) !=
                   std::string::npos;
        },
        30))
        << log("robot0");
    EXPECT_TRUE(waiting.running());
    EXPECT_EQ(waiting.stop(2.0), 0) << "SIGTERM ends the wait at once";
}

TEST_F(RosBridge, AContactIsPublishedWhenItHappensNotAtTheNextStatus)
{
    ros::param::set("/robot0/marco_bridge/status_hz", 0.1);  // (a status every 10 s)
    bridge("robot0");
    ros::NodeHandle nh;
    std::vector<std::pair<ros::WallTime, std_msgs::UInt8MultiArray>> bumper;
    ros::Subscriber sub =
        nh.subscribe<std_msgs::UInt8MultiArray>("/robot0/bumper", 10,
                                                [&](const std_msgs::UInt8MultiArray::ConstPtr& m)
                                                { bumper.emplace_back(ros::WallTime::now(), *m); });
    ros::Publisher cmd = nh.advertise<geometry_msgs::Twist>("/robot0/cmd_vel", 10);
    ASSERT_TRUE(spinUntil([&] { return !bumper.empty() && cmd.getNumSubscribers() > 0; }, 30))
        << log("robot0");
    ASSERT_EQ(bumper.front().second.data, (std::vector<std::uint8_t>{0, 0})) << "no contact yet";
    geometry_msgs::Twist ahead;  // (from the office's start, into the wall ahead of it)
    ahead.linear.x = 0.5;
    const auto contact = [&]
    {
        return std::find_if(bumper.begin(), bumper.end(),
                            [](const auto& b) { return b.second.data.at(0) != 0; });
    };
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(8.0);
    while (ros::WallTime::now() < end && contact() == bumper.end())
    {
        cmd.publish(ahead);
        spinUntil([] { return false; }, 0.1);
    }
    ASSERT_NE(contact(), bumper.end()) << "the front bumper pressed within 8 s";
    EXPECT_LT((contact()->first - bumper.front().first).toSec(), 9.0)
        << "before the next status, 10 s after the first";
}

TEST_F(RosBridge, ABadValueInItsConfigIsRefusedNamingTheFileLineAndKey)
{
    const std::string ini = out("bad.ini");
    std::ofstream(ini) << "[ros]\ncmd_vel_timeout_s = 0\n";
    Child bad({MARCO_ROS_BRIDGE_BIN, "--config", ini}, out("bad.txt"));
    ASSERT_TRUE(spinUntil([&] { return !bad.running(); }, 30));
    EXPECT_EQ(bad.stop(), 2);
    std::ifstream f(out("bad.txt"));
    const std::string said((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_NE(said.find("bad.ini:2: [ros] cmd_vel_timeout_s"), std::string::npos) << said;
}

TEST_F(RosBridge, MarcoBenchRosMeasuresAFleetOnAMasterOfItsOwn)
{
    Child bench({MARCO_BIN, "bench", "ros", "--robots", "2", "--seconds", "2"}, out("bench.txt"));
    ASSERT_TRUE(spinUntil([&] { return !bench.running(); }, 90));
    EXPECT_EQ(bench.stop(), 0);
    std::ifstream f(out("bench.txt"));
    std::string line, row;
    while (std::getline(f, line))
    {
        if (line.rfind("      2 ", 0) == 0)
        {
            row = line;
        }
    }
    ASSERT_FALSE(row.empty()) << "a row for 2 robots";
    std::istringstream fields(row);
    int robots = 0;
    double odomRate = 0, perRobot = 0;
    fields >> robots >> odomRate >> perRobot;
    EXPECT_EQ(robots, 2);
    EXPECT_NEAR(perRobot, 10, 2.5) << row << ": each robot's 10 Hz";
    Child bad({MARCO_BIN, "bench", "ros", "--robots", "0"}, out("bad.txt"));
    ASSERT_TRUE(spinUntil([&] { return !bad.running(); }, 30));
    EXPECT_EQ(bad.stop(), 2) << "a fleet of none is bad input";
}

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::AddGlobalTestEnvironment(new RosGraph);
    return RUN_ALL_TESTS();
}
