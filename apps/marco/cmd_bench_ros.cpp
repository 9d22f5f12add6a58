// SPDX-License-Identifier: BSD-3-Clause
// marco bench ros: a fleet on one machine's ROS 1 graph (a rosmaster of its own on a free
// loopback port, marco-sim serving N robots, one marco-ros-bridge per robot) measured by a
// roscpp subscriber to every robot's odom and sonar: messages a second, and the latency from
// the robot's update (the message's stamp: the session's snapshot for odom, the firing for a
// sonar reading) to the subscriber, for 1, 4 and 16 robots.
#include "ChildProcess.h"
#include "Cli.h"

#include <marco/core/Paths.h>
#include <marco/core/Statistics.h>
#include <marco/core/TextParse.h>
#include <tclap/CmdLine.h>
#include <unistd.h>

#ifdef MARCO_WITH_ROS
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>
#endif

#include <poll.h>
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>
#include <thread>

namespace marco::cli
{
#ifdef MARCO_WITH_ROS
namespace
{
/** What a subscriber saw of one topic of one robot. */
struct Seen
{
    std::size_t count{0};
    std::vector<double> latency_ms;
    void take(const ros::Time& stamp)
    {
        ++count;
        latency_ms.push_back((ros::Time(ros::WallTime::now().toSec()) - stamp).toSec() * 1000);
    }
};

/** Spins until done() or timeout_s; whether done(). */
template <class Fn>
bool spinUntil(Fn&& done, double timeout_s)
{
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < end && ros::ok())
    {
        ros::spinOnce();
        if (done())
        {
            return true;
        }
        ::poll(nullptr, 0, 2);
    }
    return done();
}

struct FleetResult
{
    int robots{0};
    double odom_rate{0}, sonar_rate{0};  //!< messages a second, all robots
    double odom_median{0}, odom_p99{0}, sonar_median{0}, sonar_p99{0};  //!< ms
    int robots_heard{0};
};

FleetResult measureFleet(int robots, double seconds, const std::filesystem::path& scratch,
                         const std::string& sim, const std::string& bridge, const std::string& map,
                         std::ostream& err)
{
    const unsigned short port = freeLoopbackPorts(robots);
    std::vector<ChildProcess> children;
    children.emplace_back(
        std::vector<std::string>{sim, "--map", map, "--robots", std::to_string(robots), "--port",
                                 std::to_string(port), "--no-ptu"},
        (scratch / ("sim_" + std::to_string(robots) + ".txt")).string());
    ros::NodeHandle nh;
    std::vector<Seen> odom(static_cast<std::size_t>(robots)), sonar(odom.size());
    std::vector<ros::Subscriber> subs;
    for (int k = 0; k < robots; ++k)
    {
        const std::string ns = "robot" + std::to_string(k);
        children.emplace_back(
            std::vector<std::string>{bridge, "--robot",
                                     "tcp://127.0.0.1:" + std::to_string(port + k), "--map", map,
                                     "--ns", ns},
            (scratch / ("bridge_" + ns + ".txt")).string());
        auto& o = odom[static_cast<std::size_t>(k)];
        auto& s = sonar[static_cast<std::size_t>(k)];
        subs.push_back(nh.subscribe<nav_msgs::Odometry>("/" + ns + "/odom", 100,
                                                        [&o](const nav_msgs::Odometry::ConstPtr& m)
                                                        { o.take(m->header.stamp); }));
        subs.push_back(nh.subscribe<sensor_msgs::Range>("/" + ns + "/sonar", 1000,
                                                        [&s](const sensor_msgs::Range::ConstPtr& m)
                                                        { s.take(m->header.stamp); }));
    }
    // every robot heard (connected, its bridge up), then measured afresh
    const bool up = spinUntil(
        [&] {
            return std::all_of(odom.begin(), odom.end(),
                               [](const Seen& x) { return x.count >= 5; });
        },
        60 + 2.0 * robots);
    if (!up)
    {
        err << "marco bench ros: not every one of " << robots
            << " robots was heard within the time given (see " << scratch.string() << ")\n";
    }
    for (auto* seen : {&odom, &sonar})
    {
        for (auto& x : *seen)
        {
            x = Seen{};
        }
    }
    const ros::WallTime start = ros::WallTime::now();
    spinUntil([] { return false; }, seconds);
    const double span = (ros::WallTime::now() - start).toSec();
    FleetResult r;
    r.robots = robots;
    std::vector<double> odomMs, sonarMs;
    std::size_t odomCount = 0, sonarCount = 0;
    for (int k = 0; k < robots; ++k)
    {
        const auto& o = odom[static_cast<std::size_t>(k)];
        const auto& s = sonar[static_cast<std::size_t>(k)];
        r.robots_heard += o.count > 0 ? 1 : 0;
        odomCount += o.count;
        sonarCount += s.count;
        odomMs.insert(odomMs.end(), o.latency_ms.begin(), o.latency_ms.end());
        sonarMs.insert(sonarMs.end(), s.latency_ms.begin(), s.latency_ms.end());
    }
    r.odom_rate = static_cast<double>(odomCount) / span;
    r.sonar_rate = static_cast<double>(sonarCount) / span;
    if (!odomMs.empty())
    {
        r.odom_median = core::nearestRank(odomMs, 0.5);
        r.odom_p99 = core::nearestRank(odomMs, 0.99);
    }
    if (!sonarMs.empty())
    {
        r.sonar_median = core::nearestRank(sonarMs, 0.5);
        r.sonar_p99 = core::nearestRank(sonarMs, 0.99);
    }
    subs.clear();
    for (auto it = children.rbegin(); it != children.rend(); ++it)
    {
        it->stop();  // (the bridges, then marco-sim)
    }
    return r;
}
}  // namespace
#endif

int benchRos(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "A fleet on this machine's ROS 1 graph: a rosmaster of its own on a free "
                "loopback port, marco-sim serving N robots on the blank map and one "
                "marco-ros-bridge per robot, measured by one roscpp subscriber to every "
                "robot's odom and sonar: messages a second, and the latency from the robot's "
                "update (the message's stamp: the session's cycle for odom, the firing for a "
                "sonar reading) to the subscriber, for each fleet size.",
                ' ', MARCO_VERSION);
            TCLAP::ValueArg<std::string> robotsArg("", "robots",
                                                   "Fleet sizes, 1 to 64 (default 1,4,16)", false,
                                                   "1,4,16", "N,N,...", cmd);
            TCLAP::ValueArg<double> secondsArg(
                "", "seconds", "Seconds measured per fleet (default 10)", false, 10, "S", cmd);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            std::vector<int> fleets;
            std::stringstream list(robotsArg.getValue());
            for (std::string field; std::getline(list, field, ',');)
            {
                const auto n = core::parseInt(field);
                if (!n || *n < 1 || *n > 64)
                {
                    inv.err << inv.name << ": --robots: '" << field
                            << "' is not a fleet size of 1 to 64\n";
                    return kBadInput;
                }
                fleets.push_back(static_cast<int>(*n));
            }
            if (!(secondsArg.getValue() > 0 && secondsArg.getValue() <= 3600))
            {
                inv.err << inv.name << ": --seconds must be above 0, at most 3600\n";
                return kBadInput;
            }
#ifndef MARCO_WITH_ROS
            inv.err << inv.name
                    << ": this marco was built without ROS 1 (scripts/install-deps.sh installs "
                       "it; then build again)\n";
            return kFailure;
#else
            const std::string sim = siblingTool("marco-sim", "sim");
            const std::string bridge = siblingTool("marco-ros-bridge", "ros_bridge");
            if (sim.empty() || bridge.empty())
            {
                inv.err << inv.name << ": marco-sim and marco-ros-bridge are not beside marco\n";
                return kFailure;
            }
            namespace fs = std::filesystem;
            const fs::path scratch =
                fs::temp_directory_path() / ("marco_bench_ros_" + std::to_string(::getpid()));
            fs::create_directories(scratch);
            const unsigned short masterPort = freeLoopbackPort();
            const std::string uri = "http://127.0.0.1:" + std::to_string(masterPort);
            ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
            ::setenv("ROS_IP", "127.0.0.1", 1);
            ::unsetenv("ROS_HOSTNAME");
            ::setenv("ROS_HOME", (scratch / "home").c_str(), 1);
            ::setenv("ROS_LOG_DIR", (scratch / "log").c_str(), 1);
            ChildProcess master({"rosmaster", "--core", "-p", std::to_string(masterPort)},
                                (scratch / "master.txt").string());
            if (!master.started())
            {
                inv.err << inv.name << ": rosmaster could not be started (is ROS 1 installed?)\n";
                return kFailure;
            }
            ros::M_string none;
            ros::init(none, "marco_bench_ros",
                      ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
            if (!spinUntil([] { return ros::master::check(); }, 15))
            {
                inv.err << inv.name << ": no master on " << uri << "\n";
                return kFailure;
            }
            // (the blank map: the office has room for 10 robots beside its start, not 16)
            const std::string map = core::dataPath("maps", "blank/blank.map", MARCO_MAPS_DIR);
            auto& o = inv.out;
            o << "ROS 1 fleet on this machine (" << std::thread::hardware_concurrency()
              << " cores): marco-sim + one marco-ros-bridge per robot, one roscpp subscriber; "
              << core::formatNumber(secondsArg.getValue(), 0) << " s each\n"
              << std::setw(7) << "robots" << std::setw(12) << "odom/s" << std::setw(11)
              << "per robot" << std::setw(17) << "odom ms med/p99" << std::setw(11) << "sonar/s"
              << std::setw(11) << "per robot" << std::setw(18) << "sonar ms med/p99"
              << "\n";
            for (const int n : fleets)
            {
                const FleetResult r =
                    measureFleet(n, secondsArg.getValue(), scratch, sim, bridge, map, inv.err);
                const auto pair = [](double a, double b)
                { return core::formatNumber(a, 1) + " / " + core::formatNumber(b, 1); };
                o << std::setw(7) << n << std::setw(12) << core::formatNumber(r.odom_rate, 1)
                  << std::setw(11) << core::formatNumber(r.odom_rate / n, 1) << std::setw(17)
                  << pair(r.odom_median, r.odom_p99) << std::setw(11)
                  << core::formatNumber(r.sonar_rate, 1) << std::setw(11)
                  << core::formatNumber(r.sonar_rate / n, 1) << std::setw(18)
                  << pair(r.sonar_median, r.sonar_p99)
                  << (r.robots_heard < n ? "   (" + std::to_string(r.robots_heard) + " heard)" : "")
                  << "\n"
                  << std::flush;
            }
            ros::shutdown();
            master.stop();
            std::error_code ignored;
            fs::remove_all(scratch, ignored);
            return kOk;
#endif
        });
}

}  // namespace marco::cli
