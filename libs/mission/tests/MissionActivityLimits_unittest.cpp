// SPDX-License-Identifier: BSD-3-Clause
// A mission whose activity hits a limit (instructions, memory, a finalizer at close) or sends
// the robot a NaN: the activity is stopped with its message, the mission runs to its end in
// the simulator, and the report it writes holds the message.
#include <gtest/gtest.h>
#include <marco/core/Diagnostic.h>
#include <marco/mission/Mission.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace marco;

namespace
{
/** Runs the blank map for 3 s with the activity `lua` (after a first line switching constant
 *  velocity on, when driving), and returns the report it wrote. */
nlohmann::json runWith(const std::string& name, const std::string& lua,
                       const std::string& extra = "", bool drive = true)
{
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_mission_limits";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / (name + ".lua"))
        << (drive ? "constant_velocity.on() constant_velocity.speed_mmps(200)\n"
                  : "robot.velocity(200)\n")
        << lua;
    std::ofstream(dir / (name + ".ini"))
        << "[mission]\nmap = " << MARCO_MAPS_DIR << "/blank/blank.map\n"
        << "activity = " << name << ".lua\ntime_limit_s = 3\n"
        << "report = " << (dir / (name + ".json")).string() << "\n"
        << extra << "[behaviour.constant_velocity]\n";
    core::Diagnostics warnings;
    const auto spec = mission::loadMission((dir / (name + ".ini")).string(), warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front().str();
    const auto r = mission::runMission(spec);
    EXPECT_NEAR(r.time_s, 3, 0.2) << name << ": the mission ran to its end";
    if (drive)
    {
        EXPECT_NEAR(r.final_pose.x, 0.55, 0.1)
            << name << ": 200 mm/s for 3 s, the behaviour on after the activity stopped";
    }
    mission::writeOutputs(spec, r);
    std::ifstream in(spec.report);
    return nlohmann::json::parse(in);
}

/** The report's log has a line with all of these. */
bool logged(const nlohmann::json& report, const std::vector<std::string>& parts)
{
    for (const auto& line : report["log"])
    {
        const std::string text = line.get<std::string>();
        bool all = true;
        for (const auto& p : parts)
        {
            all = all && text.find(p) != std::string::npos;
        }
        if (all)
        {
            return true;
        }
    }
    return false;
}
}  // namespace

TEST(MissionActivityLimits, AnActivityThatHitsALimitIsStoppedAndTheReportSaysSo)
{
    const std::string instructions = "instruction limit of 1000000 per step exceeded";
    auto j = runWith("pcall_loop", "while true do pcall(function() while true do end end) end\n");
    EXPECT_TRUE(logged(j, {"pcall_loop: stopped: ", "pcall_loop.lua:2: ", instructions}))
        << j["log"];
    j = runWith("spawning",
                "while true do coroutine.wrap(function() for i = 1, 100 do end end)() end\n");
    EXPECT_TRUE(logged(j, {"spawning: stopped: ", "spawning.lua:2: ", instructions})) << j["log"];
    j = runWith("gc_in_step",
                "setmetatable({}, {__gc = function() while true do end end})\n"
                "while true do collectgarbage() wait(0.5) end\n");
    EXPECT_TRUE(logged(j, {"gc_in_step: stopped: ", "gc_in_step.lua:2: ", instructions}))
        << j["log"];
    j = runWith("gc_at_close",
                "keep = setmetatable({}, {__gc = function() while true do end end})\n"
                "while true do wait(1) end\n");
    EXPECT_TRUE(
        logged(j, {"gc_at_close: stopped while closing: ", "gc_at_close.lua:2: ", instructions}))
        << j["log"];
    j = runWith(
        "memory",
        "local keep = {}\nwhile true do keep[#keep + 1] = string.rep('x', 1 << 20) .. #keep end\n",
        "activity_memory_mb = 16\n");
    EXPECT_TRUE(
        logged(j, {"memory: stopped: ", "memory.lua:3: ", "memory limit of 16 MB exceeded"}))
        << j["log"];
    j = runWith("budget", "for i = 1, 3000 do end\nprint('within')\nfor i = 1, 1e9 do end\n",
                "activity_instruction_limit = 5000\n");
    EXPECT_TRUE(logged(j, {"budget: within"})) << j["log"];
    EXPECT_TRUE(logged(j, {"budget: stopped: ", "instruction limit of 5000 per step exceeded"}))
        << j["log"];
}

TEST(MissionActivityLimits, ANanFromAScriptNeverReachesTheSimulatedRobot)
{
    for (const char* call :
         {"robot.velocity(0/0)", "robot.turn(0/0)", "robot.heading(1/0)", "robot.move(-1/0)"})
    {
        const auto j = runWith("nan", std::string("wait(1)\n") + call + "\n", "", false);
        EXPECT_TRUE(logged(j, {"nan: stopped: ", "nan.lua:3: ", "not a finite number"}))
            << call << j["log"];
        ASSERT_EQ(j["final_pose"].size(), 3u);
        for (const auto& v : j["final_pose"])
        {
            EXPECT_TRUE(v.is_number() && std::isfinite(v.get<double>()))
                << call << ": " << j["final_pose"];
        }
        EXPECT_EQ(j["collisions"].get<int>(), 0) << call;
    }
}

TEST(MissionActivityLimits, TheLimitsAreMissionKeysCheckedWithTheirLine)
{
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_mission_limits";
    std::filesystem::create_directories(dir);
    for (const char* bad :
         {"activity_memory_mb = 0", "activity_memory_mb = 1e300", "activity_instruction_limit = 10",
          "activity_instruction_limit = 5000.5"})
    {
        std::ofstream(dir / "bad.ini")
            << "[mission]\nmap = " << MARCO_MAPS_DIR << "/blank/blank.map\n"
            << bad << "\n";
        core::Diagnostics warnings;
        try
        {
            mission::loadMission((dir / "bad.ini").string(), warnings);
            ADD_FAILURE() << bad << " accepted";
        }
        catch (const core::InputError& e)
        {
            EXPECT_EQ(e.diagnostic().line, 3) << bad;
            const std::string key = std::string(bad).substr(0, std::string(bad).find(' '));
            EXPECT_NE(std::string(e.what()).find("[mission] " + key), std::string::npos)
                << e.what();
        }
    }
}
