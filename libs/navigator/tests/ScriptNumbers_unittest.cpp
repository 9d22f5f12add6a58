// SPDX-License-Identifier: BSD-3-Clause
// Every number a script gives a behaviour (NAME.priority, NAME.PARAMETER) through the control
// loop: NaN, infinities and huge values are script errors naming file, line and function, and
// leave the behaviour as it was.
#include <gtest/gtest.h>
#include <marco/navigator/ControlLoop.h>
#include <marco/robot/RecordingRobot.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace marco;

TEST(ScriptNumbers, NoBehaviourTakesANonFiniteOrHugeValueFromAScript)
{
    const std::vector<std::string> names{
        "constant_velocity", "avoid_collision", "keep_off",      "stop",
        "stop_collision",    "go_to_pos",       "attend_at_pos", "turn_to"};
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_script_numbers";
    std::filesystem::create_directories(dir);
    int cases = 0;
    for (const auto& name : names)
    {
        std::vector<std::string> settings{"priority"};
        const auto made = behaviour::makeBehaviour(name);
        for (const auto& p : made->parameters())
        {
            settings.push_back(p.name);
        }
        for (const auto& setting : settings)
        {
            for (const char* value : {"0/0", "1/0", "-1/0", "1e300", "-2^63"})
            {
                robot::RecordingRobot robot;
                std::vector<std::string> log;
                navigator::ControlLoop loop(robot, [&](const std::string& l) { log.push_back(l); });
                loop.addBehaviour(behaviour::makeBehaviour(name));
                loop.exposeBehavioursToActivities();
                const auto& b = loop.engine().get(name);
                const int priority = b.priority;
                std::vector<double> before;
                for (const auto& p : b.parameters())
                {
                    before.push_back(p.value);
                }
                const auto path = dir / "set.lua";
                std::ofstream(path) << "print('set')\n"
                                    << name << "." << setting << "(" << value << ")\n";
                loop.activities().load(path.string());
                loop.step(0.1);
                const auto info = loop.activities().list().front();
                const std::string what = name + "." + setting + "(" + value + ")";
                EXPECT_EQ(info.state, activity::ActivityState::Failed) << what;
                EXPECT_NE(info.error.find(path.string() + ":2: "), std::string::npos)
                    << what << ": " << info.error;
                EXPECT_NE(info.error.find(setting), std::string::npos)
                    << what << ": " << info.error;
                EXPECT_EQ(b.priority, priority) << what;
                for (std::size_t i = 0; i < before.size(); ++i)
                {
                    EXPECT_EQ(b.parameters()[i].value, before[i]) << what;
                }
                ++cases;
            }
        }
    }
    EXPECT_GT(cases, 100);
}
