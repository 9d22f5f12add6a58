// SPDX-License-Identifier: BSD-3-Clause
// Missions over the Pioneer protocol against marco-sim on loopback: the simulated robot is put
// at the mission's start and measured on its true pose (SIM_SET_POSE, SIMSTAT); a robot that
// answers as a real one is measured on its odometry and the report says so; a client flooding
// garbage does not keep the next one from its mission. No timing is asserted: waits only bound
// a failure.
#include "CliTest.h"

#include <LoopbackSocket.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>

namespace fs = std::filesystem;
using namespace marco::clitest;

namespace
{

int connectTo(unsigned short port)
{
    return marco::testsupport::connectToLoopback(port);
}

class PioneerCli : public SimCliTest
{
protected:
    /** `marco run` of a mission whose [mission] section has these lines. */
    int runMission(const std::string& name, unsigned short port, const std::string& lines,
                   std::string* out = nullptr)
    {
        std::ofstream(tmp(name + ".ini"))
            << "[mission]\nmap = " << kOffice << "\nrobot = tcp://127.0.0.1:" << port
            << "\nreport = " << tmp(name + ".json") << "\n"
            << lines;
        const std::string cmd = std::string(MARCO_BIN) + " run " + tmp(name + ".ini") + " >" +
                                tmp(name + ".out") + " 2>&1";
        const int status = std::system(cmd.c_str());
        if (out)
        {
            *out = slurp(tmp(name + ".out"));
        }
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    }
    nlohmann::json report(const std::string& name) const
    {
        return nlohmann::json::parse(slurp(tmp(name + ".json")));
    }
};

// (the robot truly faces 90 degrees where this start says 0: the odometry's frame is the
// start's, and the sonar localiser, whose echoes would not fit it, is off)
const std::string kDriveTwoSeconds =
    "start = 1000 1000 0\nbehaviours = constant_velocity\ntime_limit_s = 2\n"
    "[behaviour.constant_velocity]\nspeed_mmps = 200\n[localization]\nenabled = false\n";
}  // namespace

// marco-sim's robot stands at the map's start, (1000, 1000) facing 90 degrees. The mission
// starts it at (3500, 3000) facing 0 degrees and goes 1 m north: had the start only been
// written into the odometry, the robot would drive from (1000, 1000) into the wall at x = 0.
TEST_F(PioneerCli, AMissionPlacedAtAStartFacingAnotherWayCompletesWithoutContact)
{
    startSim(28142);
    std::string out;
    const int code = runMission(
        "placed", 28142,
        "start = 3500 3000 0\ngoals = 3500 4000\nspeed_mmps = 300\ntime_limit_s = 60\n", &out);
    ASSERT_EQ(code, 0) << out << slurp(tmp("sim.txt"));
    const auto r = report("placed");
    EXPECT_TRUE(r["reached"].get<bool>()) << out;
    EXPECT_EQ(r["collisions"], 0) << out;
    EXPECT_EQ(r["poses"], "ground_truth");
    EXPECT_NEAR(r["trajectory"][0][1].get<double>(), 3500, 20) << "measured from where it was put";
    EXPECT_NEAR(r["trajectory"][0][2].get<double>(), 3000, 20);
    EXPECT_NEAR(r["final_pose"][0].get<double>(), 3500, 150);
    EXPECT_NEAR(r["final_pose"][1].get<double>(), 4000, 150);
    EXPECT_EQ(out.find("not a simulator"), std::string::npos) << out;
}

TEST_F(PioneerCli, ARobotThatIsNoSimulatorIsMeasuredOnItsOdometryAndTheReportSaysSo)
{
    startSim(28143, "--as-robot");
    std::string out;
    ASSERT_EQ(runMission("robot", 28143, kDriveTwoSeconds, &out), 0)
        << out << slurp(tmp("sim.txt"));
    EXPECT_NE(out.find("the robot is not a simulator: poses and measures are its odometry"),
              std::string::npos)
        << out;
    const auto r = report("robot");
    EXPECT_EQ(r["poses"], "odometry");
    EXPECT_NEAR(r["final_pose"][1].get<double>(), 1000, 30) << "the start is the odometry's frame";
}

TEST_F(PioneerCli, AClientFloodingGarbageDoesNotKeepTheNextFromItsMission)
{
    startSim(28144);
    int fd = -1;
    for (int k = 0; k < 500 && fd < 0; ++k)
    {
        fd = connectTo(28144);
        if (fd < 0)
        {
            ::poll(nullptr, 0, 20);  // (bounds the wait for marco-sim to listen)
        }
    }
    ASSERT_GE(fd, 0) << slurp(tmp("sim.txt"));
    // the flooder connected first: the mission's client waits behind it
    std::atomic<bool> dropped{false};
    timeval wake{0, 200000};  // a blocked send gives up now and then (the loop is bounded)
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &wake, sizeof wake);
    std::thread flood(
        [&]
        {
            std::mt19937 rng(5);
            std::vector<std::uint8_t> chunk(4096);
            for (int k = 0; k < 2000; ++k)
            {
                for (auto& b : chunk)
                {
                    b = static_cast<std::uint8_t>(rng());
                }
                if (::send(fd, chunk.data(), chunk.size(), MSG_NOSIGNAL) < 0 && errno != EAGAIN &&
                    errno != EINTR)
                {
                    dropped = true;
                    return;
                }
            }
        });
    std::string out;
    const int code = runMission("after_flood", 28144, kDriveTwoSeconds, &out);
    flood.join();
    ::close(fd);
    ASSERT_EQ(code, 0) << out << slurp(tmp("sim.txt"));
    EXPECT_TRUE(dropped) << "marco-sim closed the flooder's connection";
    EXPECT_NE(slurp(tmp("sim.txt")).find("client dropped"), std::string::npos)
        << slurp(tmp("sim.txt"));
    const auto r = report("after_flood");
    EXPECT_EQ(r["poses"], "ground_truth");
    EXPECT_GT(r["final_pose"][0].get<double>(), 1150)
        << "it drove: 200 mm/s for 2 s from x = 1000 mm";
}

TEST_F(PioneerCli, AStartTheSimulatedRobotDoesNotFitAtIsBadInputNamingTheKey)
{
    startSim(28145);
    std::string out;
    // (inside the cabinet at 750..1200, 3400..4200)
    EXPECT_EQ(runMission("inside", 28145, "start = 1000 3800 0\ngoals = 2000 2000\n", &out), 2)
        << out;
    EXPECT_NE(out.find("inside.ini:5: [mission] start: the simulator"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(tmp("inside.json"))) << "nothing run, nothing written";
}
