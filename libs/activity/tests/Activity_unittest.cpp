// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/activity/Activity.h>
#include <marco/core/Diagnostic.h>
#include <marco/robot/RecordingRobot.h>

#include <cmath>
#include <fstream>

using namespace marco;
using marco::activity::Activities;
using marco::activity::ActivityState;

namespace
{
std::string data(const std::string& name)
{
    return std::string(MARCO_TEST_DATA_DIR) + "/" + name;
}

struct Rig
{
    robot::RecordingRobot robot;
    std::vector<std::string> log;
    Activities activities{robot, [this](const std::string& line) { log.push_back(line); }};
    ActivityState state(const std::string& name) const
    {
        for (const auto& i : activities.list())
        {
            if (i.name == name)
            {
                return i.state;
            }
        }
        ADD_FAILURE() << "no activity " << name;
        return ActivityState::Failed;
    }
};

/** A script written into the tests' scratch folder; its path. */
std::string writeScript(const std::string& name, const char* text)
{
    std::string path = ::testing::TempDir() + "/" + name;
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(text, f);
    std::fclose(f);
    return path;
}
}  // namespace

TEST(Activities, StepsACoroutineOncePerCycleInSimulatedTime)
{
    Rig r;
    const std::string name =
        r.activities.load(std::string(MARCO_SHARE_DIR) + "/activities/square.lua");
    EXPECT_EQ(name, "square") << "named after the file";
    r.activities.step(0.0);
    EXPECT_EQ(r.robot.count("move"), 1u);
    EXPECT_DOUBLE_EQ(r.robot.last("move"), 0.5);
    EXPECT_EQ(r.state("square"), ActivityState::Waiting);
    r.activities.step(3.9);
    EXPECT_EQ(r.robot.count("delta_heading"), 0u) << "still waiting";
    r.activities.step(4.0);
    EXPECT_EQ(r.robot.count("delta_heading"), 1u);
    for (double t = 4.1; t < 30; t += 0.1)
    {
        r.activities.step(t);
    }
    EXPECT_EQ(r.robot.count("move"), 4u);
    EXPECT_EQ(r.state("square"), ActivityState::Finished);
    EXPECT_NE(std::find(r.log.begin(), r.log.end(), "square: square done"), r.log.end());
}

TEST(Activities, AScriptErrorStopsOnlyThatActivityWithFileAndLine)
{
    Rig r;
    r.activities.load(data("ticker.lua"));
    r.activities.load(data("runtime_error.lua"));
    r.activities.step(0);
    r.activities.step(1);
    EXPECT_EQ(r.state("runtime_error"), ActivityState::Failed);
    const auto list = r.activities.list();
    const std::string error = list[1].error;
    EXPECT_NE(error.find("runtime_error.lua:3:"), std::string::npos) << error;
    EXPECT_NE(r.state("ticker"), ActivityState::Failed) << "the other one runs on";
    r.activities.step(2);
    EXPECT_EQ(r.log.back(), "ticker: tick\t3");
    try
    {
        r.activities.load(data("syntax_error.lua"));
        FAIL() << "a syntax error was accepted";
    }
    catch (const core::InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("syntax_error.lua:"), std::string::npos) << e.what();
    }
    EXPECT_EQ(r.activities.list().size(), 2u) << "nothing loaded, nothing lost";
    EXPECT_THROW(r.activities.load(data("missing.lua")), core::InputError);
}

TEST(Activities, SandboxedAndBoundedLoops)
{
    Rig r;
    r.activities.load(data("sandbox.lua"));
    r.activities.step(0);
    ASSERT_FALSE(r.log.empty());
    EXPECT_EQ(r.log.front(), "sandbox: nil\tnil\tnil\tnil\tnil\tnil\tnil")
        << "no io, os, loading, package or debug";
    r.activities.load(data("busy.lua"));
    r.activities.step(1);  // returns: the loop is cut off
    EXPECT_EQ(r.state("busy"), ActivityState::Failed);
}

TEST(Activities, PauseResumeRemoveAndAddedFunctions)
{
    Rig r;
    double gain = 0;
    r.activities.addFunction("behaviour", "set_gain",
                             [&](const std::vector<double>& a)
                             {
                                 if (a.size() != 1)
                                 {
                                     throw std::invalid_argument("set_gain takes one number");
                                 }
                                 gain = a[0];
                                 return std::vector<double>{gain * 2};
                             });
    const std::string a = r.activities.load(data("ticker.lua"));
    const std::string b = r.activities.load(data("ticker.lua"));
    EXPECT_EQ(b, "ticker#2") << "names stay unique";
    r.activities.step(0);
    ASSERT_TRUE(r.activities.pause(a));
    r.activities.step(1);
    r.activities.step(2);
    EXPECT_EQ(r.state(a), ActivityState::Paused);
    ASSERT_TRUE(r.activities.resume(a));
    r.activities.step(3);
    EXPECT_TRUE(r.activities.remove(b));
    EXPECT_FALSE(r.activities.remove(b));
    EXPECT_EQ(r.activities.list().size(), 1u);
    r.activities.load(
        writeScript("gain.lua", "print(behaviour.set_gain(4))\nbehaviour.set_gain(1, 2)\n"));
    r.activities.step(4);
    EXPECT_DOUBLE_EQ(gain, 4.0);
    EXPECT_NE(std::find(r.log.begin(), r.log.end(), "gain: 8.0"), r.log.end());
    EXPECT_EQ(r.state("gain"), ActivityState::Failed);
    EXPECT_NE(r.activities.list().back().error.find("gain.lua:2: set_gain takes one number"),
              std::string::npos)
        << r.activities.list().back().error;
}

TEST(Activities, AnAddedFunctionMayReturnMoreValuesThanLuasStackStartsWith)
{
    Rig r;
    r.activities.addFunction("probe", "many",
                             [](const std::vector<double>& a)
                             {
                                 std::vector<double> out(static_cast<std::size_t>(a.at(0)));
                                 for (std::size_t k = 0; k < out.size(); ++k)
                                 {
                                     out[k] = static_cast<double>(k);
                                 }
                                 return out;
                             });
    r.activities.load(
        writeScript("many.lua", "local t = {probe.many(5000)}\nprint(#t, t[1], t[5000])\n"));
    r.activities.step(0);
    EXPECT_NE(std::find(r.log.begin(), r.log.end(), "many: 5000\t0.0\t4999.0"), r.log.end())
        << (r.log.empty() ? std::string("(nothing)") : r.log.back());
    // more than a script could want is a script error, not a stack overflow
    r.activities.load(writeScript("toomany.lua", "local t = {probe.many(200000)}\n"));
    r.activities.step(1);
    EXPECT_EQ(r.state("toomany"), ActivityState::Failed);
    EXPECT_NE(r.activities.list().back().error.find("toomany.lua:1: probe.many: too many results "
                                                    "(200000)"),
              std::string::npos)
        << r.activities.list().back().error;
}

TEST(Activities, TheShippedExamplesLoadAndRun)
{
    for (const char* name : {"square.lua", "wander.lua"})
    {
        Rig r;
        for (int id = 0; id < 16; ++id)
        {
            r.robot.s.sonars.push_back(
                {id, {}, id == 3 ? 0.5 : 5.0, id == 3, 0});  // something close ahead
        }
        const std::string script = std::string(MARCO_SHARE_DIR) + "/activities/" + name;
        r.activities.load(script);
        for (double t = 0; t < 10; t += 0.1)
        {
            r.activities.step(t);
        }
        EXPECT_NE(r.activities.list().front().state, ActivityState::Failed)
            << r.activities.list().front().error;
        EXPECT_FALSE(r.robot.commands.empty()) << name << " commands the robot";
    }
}

TEST(Activities, TheEstimateIsTheLocalisersOrNilWithoutOne)
{
    Rig r;
    const std::string script = ::testing::TempDir() + "/estimate.lua";
    {
        std::ofstream(script) << "while true do\n"
                                 "  local x, y, h, localised = robot.estimate()\n"
                                 "  print(x and string.format('%.0f %.0f %.0f %s', x, y, h, "
                                 "tostring(localised)) or 'none')\n"
                                 "  wait(1)\n"
                                 "end\n";
    }
    r.activities.load(script);
    r.activities.step(0.0);
    r.robot.s.wheel_odometry = mrpt::math::TPose2D(1.0, 2.0, 0.0);
    r.robot.s.odometry = mrpt::math::TPose2D(1.5, 2.25, M_PI / 2);  // the estimate
    r.robot.s.estimate_converged = true;
    r.activities.step(1.0);
    r.robot.s.estimate_converged = false;
    r.activities.step(2.0);
    ASSERT_EQ(r.log.size(), 3u);
    EXPECT_EQ(r.log[0], "estimate: none") << "no localiser";
    EXPECT_EQ(r.log[1], "estimate: 1500 2250 90 true");
    EXPECT_EQ(r.log[2], "estimate: 1500 2250 90 false") << "lost";
}

TEST(Activities, BumpedSaysWhetherAndWhichBumperIsPressed)
{
    Rig r;
    r.activities.load(writeScript("bumped.lua",
                                  "while true do\n"
                                  "  local any, front, rear = robot.bumped()\n"
                                  "  print(any, front, rear)\n"
                                  "  wait(1)\n"
                                  "end\n"));
    r.activities.step(0.0);
    r.robot.s.bumpers.front = 0x04;
    r.activities.step(1.0);
    r.robot.s.bumpers = {0, 0x01};
    r.activities.step(2.0);
    ASSERT_EQ(r.log.size(), 3u);
    EXPECT_EQ(r.log[0], "bumped: false\tfalse\tfalse");
    EXPECT_EQ(r.log[1], "bumped: true\ttrue\tfalse") << "a front segment";
    EXPECT_EQ(r.log[2], "bumped: true\tfalse\ttrue") << "a rear one";
}
