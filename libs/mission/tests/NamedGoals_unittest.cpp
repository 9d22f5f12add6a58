// SPDX-License-Identifier: BSD-3-Clause
// A mission's goals may name the map's goals (ARIA Goal cairns) instead of giving numbers.
#include <gtest/gtest.h>
#include <marco/core/Diagnostic.h>
#include <marco/mission/MissionSpec.h>

#include <filesystem>
#include <fstream>

using namespace marco;
namespace fs = std::filesystem;

namespace
{
class NamedGoals : public ::testing::Test
{
protected:
    fs::path dir = fs::path(::testing::TempDir()) /
                   (std::string("marco_mission_named_goals_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
    void SetUp() override
    {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    std::string mission(const std::string& goals) const
    {
        const fs::path p = dir / "m.ini";
        std::ofstream(p) << "[mission]\nmap = " MARCO_MAPS_DIR
                            "/aria/lab.map\n# the goals\ngoals = "
                         << goals << "\n";
        return p.string();
    }
};
}  // namespace

TEST_F(NamedGoals, NamesAndNumbersMix)
{
    core::Diagnostics warnings;
    const auto spec = mission::loadMission(mission("Lab bench; 1000, 2000; Door"), warnings);
    ASSERT_EQ(spec.goals.size(), 3u);
    EXPECT_NEAR(spec.goals[0].x, 9.0, 1e-12);
    EXPECT_NEAR(spec.goals[0].y, 7.0, 1e-12);
    EXPECT_NEAR(spec.goals[1].x, 1.0, 1e-12);
    EXPECT_NEAR(spec.goals[1].y, 2.0, 1e-12);
    EXPECT_NEAR(spec.goals[2].x, 2.5, 1e-12);
    EXPECT_NEAR(spec.goals[2].y, 6.5, 1e-12);
}

TEST_F(NamedGoals, AnUnknownNameListsTheMapsGoals)
{
    core::Diagnostics warnings;
    const std::string path = mission("Lab bench; Kitchen");
    try
    {
        mission::loadMission(path, warnings);
        FAIL() << "expected an InputError";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().file, path);
        EXPECT_EQ(e.diagnostic().line, 4);
        EXPECT_EQ(
            e.diagnostic().message,
            "[mission] goals: the map has no goal 'Kitchen'; its goals are 'Lab bench', 'Door'");
    }
    // three numbers are still a malformed goal, not a name
    EXPECT_THROW(mission::loadMission(mission("1 2 3"), warnings), core::InputError);
}

// Goals are separated by '|'; a ';' does too where it starts no comment. "x y ; x y" lost its
// second goal to the INI comment rule without a word: now it warns, and says how to write it.
TEST_F(NamedGoals, GoalsAreSeparatedByBarsAndACommentThatReadsAsGoalsWarns)
{
    core::Diagnostics warnings;
    auto spec = mission::loadMission(mission("4000 2000 | 6000, 5000 | Door"), warnings);
    ASSERT_EQ(spec.goals.size(), 3u);
    EXPECT_NEAR(spec.goals[1].x, 6.0, 1e-12);
    EXPECT_NEAR(spec.goals[2].x, 2.5, 1e-12);
    EXPECT_TRUE(warnings.empty());

    spec = mission::loadMission(mission("4000 2000; 6000 5000"), warnings);  // no blank before ';'
    EXPECT_EQ(spec.goals.size(), 2u);
    EXPECT_TRUE(warnings.empty());

    const std::string path = mission("4000 2000 ; 6000 5000");
    spec = mission::loadMission(path, warnings);
    EXPECT_EQ(spec.goals.size(), 1u) << "the INI rules make it a comment";
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].file, path);
    EXPECT_EQ(warnings[0].line, 4);
    EXPECT_EQ(
        warnings[0].message,
        "[mission] goals: '; 6000 5000' follows a blank, so it is a comment and its goals are "
        "ignored; separate goals with '|' (goals = 4000 2000 | 6000 5000)");

    warnings.clear();
    spec = mission::loadMission(mission("4000 2000   ; to the bench"), warnings);
    EXPECT_EQ(spec.goals.size(), 1u);
    EXPECT_TRUE(warnings.empty()) << "a comment that is words stays a comment";
}
