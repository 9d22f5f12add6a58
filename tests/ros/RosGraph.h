// SPDX-License-Identifier: BSD-3-Clause
// What the ROS tests share: a real rosmaster of the test process's own on a free loopback
// port (ctest runs each test in a process of its own, so each test has its own master), the
// test as a roscpp node on it, and child processes (the bridge, marco-sim, rosbag) started with
// the same ROS environment and stopped with SIGTERM.
#pragma once

#include "ChildProcess.h"

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace marco::rostest
{
namespace fs = std::filesystem;

using cli::freeLoopbackPort;
using cli::freeLoopbackPorts;
using Child = cli::ChildProcess;

/** The test process's ROS graph: its master and its own node. */
class RosGraph : public ::testing::Environment
{
public:
    static RosGraph*& instance()
    {
        static RosGraph* graph = nullptr;
        return graph;
    }
    void SetUp() override
    {
        m_dir = fs::path(::testing::TempDir()) / ("marco_ros_" + std::to_string(::getpid()));
        fs::create_directories(m_dir);
        m_port = freeLoopbackPort();
        ASSERT_NE(m_port, 0) << "no free port on 127.0.0.1";
        const std::string uri = "http://127.0.0.1:" + std::to_string(m_port);
        ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
        ::setenv("ROS_IP", "127.0.0.1", 1);  // (loopback only)
        ::unsetenv("ROS_HOSTNAME");
        ::setenv("ROS_HOME", (m_dir / "home").c_str(), 1);
        ::setenv("ROS_LOG_DIR", (m_dir / "log").c_str(), 1);
        startMaster();
        ros::M_string none;
        ros::init(none, "marco_test",
                  ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
        ASSERT_TRUE(waitForMaster()) << "no master on " << uri;
        instance() = this;
    }
    void TearDown() override
    {
        ros::shutdown();
        m_master.stop();
        std::error_code ignored;
        fs::remove_all(m_dir, ignored);
    }

    void startMaster()
    {
        m_master =
            Child({"rosmaster", "--core", "-p", std::to_string(m_port)}, m_dir / "master.txt");
    }
    void stopMaster() { m_master.stop(); }
    bool waitForMaster(double timeout_s = 15) const
    {
        for (int k = 0; k < timeout_s * 20; ++k)
        {
            if (ros::master::check())
            {
                return true;
            }
            ::poll(nullptr, 0, 50);
        }
        return false;
    }
    const fs::path& dir() const { return m_dir; }

private:
    fs::path m_dir;
    unsigned short m_port{0};
    Child m_master;
};

/** Spins this node's callbacks until done() or timeout_s of wall time; whether done(). */
inline bool spinUntil(const std::function<bool()>& done, double timeout_s)
{
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < end)
    {
        ros::spinOnce();
        if (done())
        {
            return true;
        }
        ::poll(nullptr, 0, 5);
    }
    ros::spinOnce();
    return done();
}

}  // namespace marco::rostest
