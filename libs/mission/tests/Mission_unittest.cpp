// SPDX-License-Identifier: BSD-3-Clause
// Missions: the file format and its errors, and the thesis' experiments as missions, simulated,
// seeded, in simulated time.
#include <gtest/gtest.h>
#include <marco/core/Diagnostic.h>
#include <marco/mission/Mission.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

using namespace marco;

namespace
{
std::string data(const std::string& name)
{
    return std::string(MARCO_TEST_DATA_DIR) + "/" + name;
}
/** The example missions shipped in share/missions: the tests run them as users would. */
std::string example(const std::string& name)
{
    return std::string(MARCO_SHARE_DIR) + "/missions/" + name;
}

mission::MissionSpec load(const std::string& file)
{
    core::Diagnostics warnings;
    auto spec = mission::loadMission(example(file), warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front().str();
    return spec;
}

mission::MissionReport run(const std::string& file, std::uint64_t seed = 1)
{
    auto spec = load(file);
    spec.seed = spec.sim.seed = spec.planner.roadmap.seed = seed;
    return mission::runMission(spec);
}

/** The room beyond the door: y above the corridor's wall. */
bool inTheRoom(const mrpt::math::TPose2D& p)
{
    return p.y > 2.3;
}

std::string where(const mission::MissionReport& r)
{
    return "at (" + std::to_string(r.final_pose.x) + ", " + std::to_string(r.final_pose.y) + "), " +
           r.outcome;
}

// Sonar-driven behaviours are not deterministic across sonar noise: each experiment runs with
// eight seeds. The counts asserted are below the ones measured (in the comments), which the
// thesis' single runs could not give.
constexpr int kSeeds = 8;
}  // namespace

TEST(CorridorExperiments, VerySensitiveAvoidanceDoesNotCollideAndJudgesTheDoorTooNarrow)
{
    int stayed = 0;  // measured: 7 of 8
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed)
    {
        const auto r = run("corridor_sensitive.ini", seed);
        EXPECT_EQ(r.collisions, 0u) << "seed " << seed << " " << where(r);
        EXPECT_TRUE(r.done) << "seed " << seed << " " << where(r);
        stayed += !inTheRoom(r.final_pose);
    }
    EXPECT_GE(stayed, 6);
}

TEST(CorridorExperiments, SensitivitiesTwoTurnAndGoThroughTheDoor)
{
    int through = 0;  // measured: 6 of 8
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed)
    {
        const auto r = run("corridor_door.ini", seed);
        EXPECT_EQ(r.collisions, 0u) << "seed " << seed << " " << where(r);
        through += inTheRoom(r.final_pose);
    }
    EXPECT_GE(through, 5);
}

TEST(CorridorExperiments, WithoutKeepOffItHitsTheCardboardWall)
{
    int hit = 0, atTheWall = 0;  // measured: 6 of 8, 3 of them at the cardboard wall's end
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed)
    {
        const auto r = run("corridor_no_keep_off.ini", seed);
        hit += r.collisions > 0;
        atTheWall += r.collisions > 0 && r.final_pose.x > 7.3 && !inTheRoom(r.final_pose);
    }
    EXPECT_GE(hit, 5);
    EXPECT_GE(atTheWall, 2)
        << "driving on into the cardboard wall (or its corner with the corridor)";
}

TEST(Missions, EveryFollowerTakesTheDetourWithoutCollision)
{
    for (const auto& follower : mission::followerNames())
    {
        auto spec = load("blank_detour.ini");
        spec.follower = follower;
        const auto r = mission::runMission(spec);
        EXPECT_TRUE(r.reached) << follower << ": " << where(r);
        EXPECT_EQ(r.collisions, 0u) << follower;
    }
}

TEST(Missions, TheBlankMapDetourLeavesTheStraightPathRoundTheCrateAndRejoinsIt)
{
    const auto r = run("blank_detour.ini");
    ASSERT_TRUE(r.reached) << where(r);
    EXPECT_EQ(r.collisions, 0u) << where(r);
    ASSERT_EQ(r.legs.size(), 1u);
    EXPECT_NEAR(r.legs[0].planned_length_mm, 8000, 1)
        << "the blank map's plan is the straight line";
    EXPECT_GT(r.max_deviation_mm, 400)
        << "it went round the crate, whose edge is 150 mm off the line";
    // and back on the line after it (the last metres), within the odometry's drift
    double after = 0;
    for (const auto& s : r.trajectory)
    {
        if (s.pose.x > 2.5)
        {
            after = std::max(after, std::abs(s.pose.y));
        }
    }
    EXPECT_LT(after, 0.15);
    EXPECT_GT(r.min_clearance_mm, 50);
    bool avoided = false;
    for (const auto& b : r.behaviours)
    {
        avoided = avoided || (b.name == "avoid_collision" && !b.engaged.empty());
    }
    EXPECT_TRUE(avoided) << "avoid-collision engaged on the way";
}

TEST(Missions, FollowingArrivesWithoutCollisionAtTheThesisSpeeds)
{
    for (const double speed : {100.0, 200.0, 300.0, 700.0})
    {
        auto spec = load("office_follow.ini");
        spec.speed_mmps = speed;
        spec.follow.speed = mm2m(speed);
        const auto r = mission::runMission(spec);
        EXPECT_TRUE(r.reached) << speed << " mm/s: " << where(r);
        EXPECT_EQ(r.collisions, 0u) << speed << " mm/s";
        EXPECT_LT(r.max_deviation_mm, 120) << speed << " mm/s";
        EXPECT_NEAR(r.final_pose.x, 7.4, 0.15) << speed << " mm/s";
        EXPECT_NEAR(r.final_pose.y, 5.4, 0.15) << speed << " mm/s";
    }
}

TEST(Missions, WithLocalisationTheRobotSteersByTheEstimateAndTheReportSaysHowNearItWas)
{
    for (const double speed : {100.0, 700.0})
    {
        auto spec = load("office_follow.ini");
        spec.speed_mmps = speed;
        spec.follow.speed = mm2m(speed);
        ASSERT_TRUE(spec.localization.enabled) << "on by default";
        spec.localization.enabled = false;
        const auto byOdometry = mission::runMission(spec);
        ASSERT_FALSE(byOdometry.pose_error);
        spec.localization.enabled = true;
        const auto r = mission::runMission(spec);
        EXPECT_TRUE(r.reached) << speed << " mm/s: " << where(r);
        EXPECT_EQ(r.collisions, 0u);
        ASSERT_TRUE(r.pose_error);
        // (marco run, seed 1: the truth 26 mm off the curve at 100 mm/s, against 98 mm steered
        // by the odometry, and 35 mm at 700 mm/s; the estimate within 19 and 30 mm of it)
        EXPECT_LT(r.pose_error->max_mm, 60) << speed << " mm/s";
        EXPECT_LE(r.pose_error->mean_mm, r.pose_error->rms_mm);
        EXPECT_LE(r.pose_error->rms_mm, r.pose_error->max_mm);
        EXPECT_LE(r.max_deviation_mm, speed < 200 ? 40 : 80)
            << speed << " mm/s: issue 14's targets";
        if (speed < 200)
        {
            EXPECT_LT(r.max_deviation_mm, byOdometry.max_deviation_mm / 2)
                << "the truth nearer the curve than steered by the drifting odometry";
        }
        ASSERT_GT(r.estimated_trajectory.size(), 10u);
        EXPECT_TRUE(byOdometry.estimated_trajectory.empty());
        EXPECT_NEAR(r.estimated_trajectory.back().pose.x, r.final_pose.x, 0.06)
            << "the estimate ends where the robot truly is";
        const auto j = mission::reportJson(r);
        EXPECT_EQ(j["estimated_trajectory"].size(), r.estimated_trajectory.size());
        ASSERT_TRUE(j.contains("pose_error_mm"));
        EXPECT_EQ(j["pose_error_mm"]["max"].get<double>(),
                  std::round(r.pose_error->max_mm * 10) / 10);
    }
}

TEST(Missions, TheReportImageAndRawlogAreWritten)
{
    auto spec = load("office_follow.ini");
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_mission_outputs";
    std::filesystem::remove_all(dir);
    spec.report = (dir / "report.json").string();
    spec.image = (dir / "mission.png").string();
    spec.rawlog = (dir / "mission.rawlog").string();
    const auto r = mission::runMission(spec);
    mission::writeOutputs(spec, r);
    std::ifstream in(spec.report);
    const auto j = nlohmann::json::parse(in);
    for (const char* key : {"reached", "time_s", "path_length_mm", "max_deviation_mm",
                            "mean_deviation_mm", "collisions", "min_clearance_mm", "braking_events",
                            "final_pose", "trajectory", "behaviours"})
    {
        EXPECT_TRUE(j.contains(key)) << key;
    }
    EXPECT_TRUE(j["reached"].get<bool>());
    EXPECT_EQ(j["final_pose"].size(), 3u);
    const auto& t = j["trajectory"];
    ASSERT_GT(t.size(), 10u);
    EXPECT_EQ(t[0].size(), 4u) << "[t_s, x_mm, y_mm, deg]";
    const double rate = (t.size() - 1) / (t.back()[0].get<double>() - t[0][0].get<double>());
    EXPECT_GE(rate, 5.0) << "samples per second";
    EXPECT_NEAR(t.back()[1].get<double>(), j["final_pose"][0].get<double>(), 50);
    EXPECT_TRUE(j["behaviours"].contains("follow_path"));
    EXPECT_GT(std::filesystem::file_size(dir / "mission.png"), 1000u);
    EXPECT_GT(std::filesystem::file_size(dir / "mission.tiff"), 1000u) << "the thesis saved TIFF";
    EXPECT_GT(std::filesystem::file_size(dir / "mission.rawlog"), 1000u);
}

TEST(MissionFiles, AParameterOutOfRangeNamesTheFileLineParameterAndRange)
{
    core::Diagnostics warnings;
    try
    {
        mission::loadMission(data("bad_parameter.ini"), warnings);
        FAIL() << "accepted";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().line, 7);
        const std::string m = e.what();
        EXPECT_NE(m.find("bad_parameter.ini:7"), std::string::npos) << m;
        EXPECT_NE(m.find("[behaviour.keep_off] sensitivity"), std::string::npos) << m;
        EXPECT_NE(m.find("0.2 to 2"), std::string::npos) << m;
    }
}

TEST(MissionFiles, MappingWithoutWhereToWriteOrLocalisedWithoutTheLocaliserIsRefused)
{
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_mission_mapping";
    std::filesystem::create_directories(dir);
    const auto write = [&](const std::string& name, const std::string& text)
    {
        std::ofstream(dir / name) << "[mission]\nmap = " << MARCO_MAPS_DIR << "/office/office.map\n"
                                  << text;
        return (dir / name).string();
    };
    const auto refused = [&](const std::string& name, const std::string& text)
    {
        core::Diagnostics warnings;
        try
        {
            mission::loadMission(write(name, text), warnings);
            ADD_FAILURE() << name << " accepted";
            return std::string();
        }
        catch (const core::InputError& e)
        {
            return std::string(e.what());
        }
    };
    std::string m = refused("nowhere.ini", "[mapping]\nenabled = true\n");
    EXPECT_NE(m.find("nowhere.ini:4"), std::string::npos) << m;
    EXPECT_NE(m.find("give [mission] built_map"), std::string::npos) << m;
    m = refused("unlocalised.ini",
                "report = r.json\n[localization]\nenabled = false\n"
                "[mapping]\nenabled = true\nposes = localized\n");
    EXPECT_NE(m.find("unlocalised.ini:8"), std::string::npos) << m;
    EXPECT_NE(m.find("[mapping] poses: localized needs [localization] enabled = true"),
              std::string::npos)
        << m;
    // with a report, the map goes beside it
    core::Diagnostics warnings;
    const auto spec = mission::loadMission(
        write("beside.ini", "report = out/r.json\n[mapping]\nenabled = true\n"), warnings);
    EXPECT_EQ(spec.built_map, "out/r.gridmap.gz");
    // or where [mission] built_map says
    const auto named = mission::loadMission(
        write("named.ini", "built_map = maps/b.gridmap.gz\n[mapping]\nenabled = true\n"), warnings);
    EXPECT_EQ(named.built_map, "maps/b.gridmap.gz");
}

TEST(MissionFiles, BadGoalsAndUnknownBehavioursAreRefusedWithTheirLine)
{
    core::Diagnostics warnings;
    try
    {
        mission::loadMission(data("bad_behaviour.ini"), warnings);
        FAIL() << "accepted";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().line, 3) << e.what();
        EXPECT_NE(std::string(e.what()).find("'6000' is not"), std::string::npos) << e.what();
    }
    const auto dir = std::filesystem::path(::testing::TempDir());
    std::ofstream(dir / "fly.ini")
        << "[mission]\nmap = " << MARCO_MAPS_DIR << "/office/office.map\n"
        << "behaviours = keep_off fly ; no such\n";
    try
    {
        mission::loadMission((dir / "fly.ini").string(), warnings);
        FAIL() << "accepted";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().line, 3) << e.what();
        EXPECT_NE(std::string(e.what()).find("'fly'"), std::string::npos) << e.what();
    }
    // a key nobody reads is an error naming it and the key meant, in [mission] as in the others
    for (const auto& [text, line, message] :
         {std::tuple{"speed = 3\n", 3, "[mission] unknown key 'speed'; did you mean 'speed_mmps'?"},
          {"goal = 1000 1000\n", 3, "[mission] unknown key 'goal'; did you mean 'goals'?"},
          {"[follow]\nlookahead = 4\n", 4,
           "[follow] unknown key 'lookahead'; did you mean 'lookahead_mm'?"},
          {"seed = 2\nseed = 3\n", 4,
           "[mission] duplicate key 'seed' (also on line 3): give it once"},
          {"[mision]\nseed = 2\n", 3, "unknown section [mision]; did you mean [mission]?"},
          {"[behavior.keep_off]\npriority = 2\n", 3,
           "unknown section [behavior.keep_off]; did you mean [behaviour.keep_off]?"}})
    {
        std::ofstream(dir / "typo.ini")
            << "[mission]\nmap = " << MARCO_MAPS_DIR << "/office/office.map\n"
            << text;
        try
        {
            mission::loadMission((dir / "typo.ini").string(), warnings);
            ADD_FAILURE() << "accepted " << text;
        }
        catch (const core::InputError& e)
        {
            EXPECT_EQ(e.diagnostic().line, line) << text;
            EXPECT_EQ(e.diagnostic().message, message);
        }
    }
    std::ofstream(dir / "other.ini")
        << "[mission]\nmap = " << MARCO_MAPS_DIR << "/office/office.map\n"
        << "[another_tool]\nx = 1\n";
    warnings.clear();
    const auto spec = mission::loadMission((dir / "other.ini").string(), warnings);
    ASSERT_EQ(warnings.size(), 1u) << "a section nobody reads is only a warning";
    EXPECT_EQ(warnings[0].line, 3);
    EXPECT_EQ(warnings[0].message, "unknown section [another_tool] is ignored");
    EXPECT_EQ(spec.robot, "sim");
    std::ofstream(dir / "nomap.ini") << "[mission]\nmap = nowhere.map\n";
    EXPECT_THROW(mission::loadMission((dir / "nomap.ini").string(), warnings), core::InputError);
}

TEST(Missions, AnActivityDrivesAndSwitchesBehavioursAndItsErrorsStopOnlyIt)
{
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_mission_activity";
    std::filesystem::create_directories(dir);
    // the activity switches on constant velocity for 5 s, then stops it and fails on purpose
    std::ofstream(dir / "go.lua")
        << "constant_velocity.on()\nconstant_velocity.speed_mmps(200)\nwait(5)\n"
        << "constant_velocity.off()\nrobot.stop()\nwait(1)\nerror('on purpose')\n";
    std::ofstream(dir / "go.ini")
        << "[mission]\nmap = " << MARCO_MAPS_DIR << "/blank/blank.map\nactivity = go.lua\n"
        << "behaviours = avoid_collision\ntime_limit_s = 10\n[behaviour.constant_velocity]\n";
    core::Diagnostics warnings;
    const auto spec = mission::loadMission((dir / "go.ini").string(), warnings);
    EXPECT_EQ(spec.activity, (dir / "go.lua").string()) << "found next to the mission file";
    const auto r = mission::runMission(spec);
    EXPECT_TRUE(r.done) << r.outcome;
    EXPECT_NEAR(r.final_pose.x, 1.0, 0.1) << "200 mm/s for 5 s";
    EXPECT_NEAR(r.time_s, 10, 0.2) << "the mission went on after the script failed";
    bool reported = false;
    for (const auto& line : r.log)
    {
        reported = reported || line.find("go.lua:7") != std::string::npos;
    }
    EXPECT_TRUE(reported) << "the script error names file and line";
    bool ran = false;
    for (const auto& b : r.behaviours)
    {
        if (b.name == "constant_velocity")
        {
            ran = true;
            EXPECT_NEAR(b.active_s, 5, 0.2);
        }
    }
    EXPECT_TRUE(ran);
}

TEST(Missions, GoalsAreVisitedInOrderAndAnUnreachableOneEndsTheMission)
{
    auto spec = load("office_follow.ini");
    spec.goals = {{4.0, 2.0}, {7.4, 5.4}};
    spec.behaviours = {"avoid_collision"};
    auto r = mission::runMission(spec);
    EXPECT_TRUE(r.reached) << where(r);
    ASSERT_EQ(r.legs.size(), 2u);
    EXPECT_TRUE(r.legs[0].reached && r.legs[1].reached);
    EXPECT_LT(r.legs[0].time_s, r.legs[1].time_s);
    EXPECT_LT((r.legs[1].curve.front() - r.legs[0].curve.back()).norm(), 0.1)
        << "the second leg starts where the first ended";

    spec.goals = {{4.0, 2.0}, {6.0, 5.0}};  // inside an obstacle
    r = mission::runMission(spec);
    EXPECT_FALSE(r.done);
    ASSERT_EQ(r.legs.size(), 2u);
    EXPECT_TRUE(r.legs[0].reached);
    EXPECT_FALSE(r.legs[1].planned);
    EXPECT_NE(r.outcome.find("goal 2 not reached"), std::string::npos) << r.outcome;
    EXPECT_EQ(r.failure, follow::FailureReason::GoalBlocked) << "the reason, besides the words";
    EXPECT_EQ(mission::reportJson(r)["failure"], "goal_blocked");

    spec.goals = {{7.4, 5.4}};
    spec.time_limit_s = 2;
    r = mission::runMission(spec);
    EXPECT_EQ(r.failure, follow::FailureReason::TimeLimit) << r.outcome;
}

TEST(MissionFiles, AnyMangledFileIsAcceptedOrRefusedWithAMessageNeverAnotherError)
{
    // seeded mutations of a real mission file: every outcome is a mission that runs, or an
    // InputError naming the file
    std::ifstream in(example("blank_detour.ini"));
    std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // The mangled copies are written where the original's relative paths still find the maps
    // and the worlds (links to them): the text, and so every mutation, is the same wherever the
    // tree is checked out (absolute paths of another length mutated differently).
    const auto root = std::filesystem::path(::testing::TempDir()) / "marco_mission_mangled";
    const auto dir = root / "share" / "missions";
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(dir);
    std::filesystem::create_directory_symlink(MARCO_MAPS_DIR, root / "maps");
    std::filesystem::create_directory_symlink(example("worlds"), dir / "worlds");
    const std::string alphabet = "[]=;#., -+0123456789eEaz\n\t\"'";
    std::uint64_t x = 88172645463325252ull;
    auto next = [&x]
    {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        return x;
    };
    int refused = 0;
    for (int k = 0; k < 400; ++k)
    {
        std::string text = original;
        for (int m = 0; m < 1 + static_cast<int>(next() % 4); ++m)
        {
            const std::size_t at = next() % text.size();
            switch (next() % 3)
            {
                case 0:
                    text[at] = alphabet[next() % alphabet.size()];
                    break;
                case 1:
                    text.erase(at, 1 + next() % 6);
                    break;
                default:
                    text.insert(at, 1, alphabet[next() % alphabet.size()]);
                    break;
            }
        }
        const auto file = dir / "mangled.ini";
        std::ofstream(file) << text;
        core::Diagnostics warnings;
        try
        {
            auto spec = mission::loadMission(file.string(), warnings);
            if (k % 10 == 0)  // and some run, briefly (a run takes 0.1 s)
            {
                spec.time_limit_s = std::min(spec.time_limit_s, 0.5);
                spec.report = spec.image = spec.rawlog = "";
                mission::runMission(spec);
            }
        }
        catch (const core::InputError& e)
        {
            ++refused;
            EXPECT_NE(std::string(e.what()).find("mangled.ini"), std::string::npos) << e.what();
        }
        catch (const std::exception& e)
        {
            ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << text;
        }
    }
    EXPECT_GT(refused, 50) << "the mutations do break files";
}

TEST(Missions, AGoalWhereTheRobotIsIsReachedAtOnceAndFollowPathObeysTheActivity)
{
    auto spec = load("office_follow.ini");
    spec.goals = {{1.0, 1.0}, {4.0, 2.0}};  // the first is the start
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_mission_pause";
    std::filesystem::create_directories(dir);
    // the activity holds the robot for 3 s on the way: the mission must not plan again
    std::ofstream(dir / "pause.lua") << "wait(3)\nfollow_path.off()\nwait(3)\nfollow_path.on()\n";
    spec.activity = (dir / "pause.lua").string();
    const auto r = mission::runMission(spec);
    EXPECT_TRUE(r.reached) << where(r);
    ASSERT_EQ(r.legs.size(), 2u) << "one leg per goal";
    EXPECT_EQ(r.legs[0].message, "already at the goal");
    EXPECT_DOUBLE_EQ(r.legs[0].time_s, 0);
    // about 3 s standing still: the same leg without the pause
    spec.activity.clear();
    const auto plain = mission::runMission(spec);
    EXPECT_NEAR(r.legs[1].time_s - plain.legs[1].time_s, 3.0, 1.0);
}

TEST(MissionFiles, OutputsAndFollowPathSettingsAreCheckedBeforeTheRun)
{
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_mission_checks";
    std::filesystem::create_directories(dir);
    const std::string head = std::string("[mission]\nmap = ") + MARCO_MAPS_DIR +
                             "/office/office.map\ngoals = 4000 2000\n";
    core::Diagnostics warnings;
    std::ofstream(dir / "timeout.ini") << head << "[behaviour.follow_path]\ntimeout_ms = 2000\n";
    try
    {
        mission::loadMission((dir / "timeout.ini").string(), warnings);
        FAIL() << "accepted";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().line, 5) << e.what();
    }
    std::ofstream(dir / "slow.ini") << head << "[behaviour.follow_path]\nspeed_mmps = 0\n";
    EXPECT_THROW(mission::loadMission((dir / "slow.ini").string(), warnings), core::InputError);
    std::ofstream(dir / "image.ini") << head << "image = " << (dir / "out.xyz").string() << "\n";
    const auto spec = mission::loadMission((dir / "image.ini").string(), warnings);
    try
    {
        mission::runMission(spec);
        FAIL() << "ran";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().line, 4) << e.what();
        EXPECT_NE(std::string(e.what()).find(".png"), std::string::npos) << e.what();
    }
    // a misspelt section is not ignored (it was a warning, and the mission ran without it)
    std::ofstream(dir / "section.ini") << head << "[behavior.keep_off]\nsensitivity = 1\n";
    try
    {
        mission::loadMission((dir / "section.ini").string(), warnings);
        FAIL() << "accepted";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().line, 4) << e.what();
        EXPECT_NE(std::string(e.what()).find("did you mean [behaviour.keep_off]?"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Missions, ProgressIsGoalsDoneOrTimeAndACancelEndsTheRunWithAReport)
{
    auto spec = load("office_follow.ini");
    spec.goals = {{4.0, 2.0}, {7.4, 5.4}};
    spec.report = spec.image = spec.rawlog = "";
    std::vector<std::pair<std::string, double>> seen;
    core::Progress progress;
    std::size_t preparing = 0;  // the map's preparation for planning reports its own stages first
    progress.on_report = [&](std::string_view stage, double f)
    {
        if (stage.rfind("mission", 0) != 0)
        {
            EXPECT_TRUE(seen.empty()) << "the map is prepared before the mission runs";
            ++preparing;
            return;
        }
        if (seen.empty() || seen.back().first != stage || seen.back().second != f)
        {
            seen.emplace_back(std::string(stage), f);
        }
    };
    auto r = mission::runMission(spec, {}, progress);
    ASSERT_TRUE(r.reached) << r.outcome;
    EXPECT_GT(preparing, 0u);
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_EQ(seen[0], (std::pair<std::string, double>{"mission: goal 1 of 2", 0.0}));
    EXPECT_EQ(seen[1], (std::pair<std::string, double>{"mission: goal 2 of 2", 0.5}));

    // no goals: the robot's time over the time limit; cancelled half way
    spec.goals.clear();
    spec.behaviours = {"constant_velocity", "avoid_collision"};
    spec.time_limit_s = 10;
    double last = -1;
    bool rising = true;
    progress.on_report = [&](std::string_view stage, double f)
    {
        rising = rising && stage == "mission" && f >= last && f < 1;
        last = f;
    };
    progress.should_cancel = [&] { return last >= 0.5; };
    r = mission::runMission(spec, {}, progress);
    EXPECT_TRUE(rising);
    EXPECT_FALSE(r.done);
    EXPECT_EQ(r.outcome.rfind("cancelled at 5", 0), 0u) << r.outcome;
    EXPECT_NEAR(r.time_s, 5.0, 0.15);
}

// A map over the planner's memory budget is bad input found before the robot is connected (it
// was found at the first leg, after the robot had set off, and no report was written). The
// robot here cannot be connected at all: had the mission tried, it would fail differently.
TEST(MissionFiles, AMapOverThePlannersMemoryBudgetIsRefusedBeforeTheRobotIsConnected)
{
    auto spec = load("office_follow.ini");
    spec.planner.planner.memory_budget_mb = 20;  // the office at 10 mm needs about 37 MB
    spec.robot = "tcp://127.0.0.1:9";
    try
    {
        mission::runMission(spec);
        FAIL() << "the mission ran";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().file, spec.source);
        EXPECT_NE(e.diagnostic().message.find("memory_budget_mb"), std::string::npos) << e.what();
        EXPECT_NE(e.diagnostic().message.find("try --resolution"), std::string::npos) << e.what();
    }
}

// A misspelt behaviour parameter is an unknown key with the nearest one suggested (its value
// was read first, so "sensitivty = high" said "not a number").
TEST(MissionFiles, AMisspeltBehaviourParameterSuggestsTheOneMeant)
{
    const auto dir = std::filesystem::path(::testing::TempDir());
    const auto path = (dir / "marco_misspelt_parameter.ini").string();
    for (const char* value : {"high", "2"})
    {
        std::ofstream(path) << "[mission]\nmap = " << MARCO_MAPS_DIR << "/office/office.map\n"
                            << "behaviours = keep_off\n[behaviour.keep_off]\nsensitivty = " << value
                            << "\n";
        core::Diagnostics warnings;
        try
        {
            mission::loadMission(path, warnings);
            ADD_FAILURE() << "accepted";
        }
        catch (const core::InputError& e)
        {
            EXPECT_EQ(e.diagnostic().line, 5) << e.what();
            EXPECT_NE(e.diagnostic().message.find(
                          "[behaviour.keep_off] unknown key 'sensitivty'; did you mean "
                          "'sensitivity'?"),
                      std::string::npos)
                << e.what();
        }
    }
}

// A folder where a file is wanted (the map, the activity) is refused naming the mission's line,
// not left to the map reader to call an unknown format.
TEST(MissionFiles, AFolderGivenAsAnInputIsRefusedAtItsLine)
{
    const auto path =
        (std::filesystem::path(::testing::TempDir()) / "marco_mission_folder.ini").string();
    std::ofstream(path) << "[mission]\nmap = " MARCO_MAPS_DIR "/office\n";
    core::Diagnostics warnings;
    try
    {
        mission::loadMission(path, warnings);
        FAIL() << "a folder was taken as the map";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().file, path);
        EXPECT_EQ(e.diagnostic().line, 2);
        EXPECT_EQ(e.diagnostic().message,
                  "[mission] map: '" MARCO_MAPS_DIR "/office' is a folder: give a file");
    }
}

// The navigator's section is read and checked like the others: a value out of range names
// the file, the line and the key.
TEST(MissionFiles, ABadNavigatorValueIsRefusedAtItsLine)
{
    const auto path =
        (std::filesystem::path(::testing::TempDir()) / "marco_bad_navigator.ini").string();
    std::ofstream(path) << "[mission]\nmap = " << MARCO_MAPS_DIR << "/office/office.map\n"
                        << "goals = 4000 2000\n[navigator]\nmax_replans = -1\n";
    core::Diagnostics warnings;
    try
    {
        mission::loadMission(path, warnings);
        FAIL() << "accepted max_replans = -1";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().line, 5) << e.what();
        EXPECT_NE(std::string(e.what()).find("max_replans"), std::string::npos) << e.what();
    }
}

TEST(MissionMapping, AnActivityGetsTheWayToTheFrontierInTheFrameOfItsPose)
{
    // mapped on the simulator's true poses, with wheels that read 20 % long: the way comes in
    // the frame of robot.pose(), 200 mm from the truth after a metre
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_mission_frontier";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "look.lua")
        << "robot.velocity(300)\n"
           "wait(3.3)\n"
           "robot.velocity(0)\n"
           "wait(1)\n"
           "if not mapping then print('no mapping') return end\n"
           "local xy = {mapping.frontier()}\n"
           "local x, y = robot.pose()\n"
           "print(string.format('frontier %d %.0f %.0f %.0f %.0f', "
           "#xy, x, y, xy[1] or 0, xy[2] or 0))\n"
           "local ok, err = pcall(function() return mapping.frontier(1) end)\n"
           "print('refused: ' .. tostring(err))\n"
           "mapping.give_up(xy[#xy - 1], xy[#xy])\n"
           "local other = {mapping.frontier()}\n"
           "print(string.format('given up %.0f %.0f, then %d %.0f %.0f', xy[#xy - 1], xy[#xy], "
           "#other, other[#other - 1] or 0, other[#other] or 0))\n"
           "ok, err = pcall(function() return mapping.give_up(1) end)\n"
           "print('refused: ' .. tostring(err))\n"
           "for i = 1, 500 do mapping.give_up(-1000, -1000) end\n"
           "local n = 0\n"
           "ok, err = pcall(function()\n"
           "  for i = 1, 2000 do mapping.give_up(-1000 - 10000 * i, 0); n = i end end)\n"
           "print('more: ' .. n .. ', then ' .. tostring(err))\n";
    const auto mission = [&](const std::string& name, const std::string& mapping)
    {
        std::ofstream(dir / name)
            << "[mission]\nmap = " << MARCO_MAPS_DIR
            << "/blank/blank.map\nrobot = sim:" << MARCO_MAPS_DIR
            << "/office/office.map\nstart = 1000 1000 45\nactivity = look.lua\n"
               "time_limit_s = 6\nbuilt_map = built.gridmap.gz\n[sim]\n"
               "odometry_distance_bias_percent = 20\n"
            << mapping;
        core::Diagnostics warnings;
        const mission::MissionReport r =
            mission::runMission(mission::loadMission((dir / name).string(), warnings));
        std::string printed;  // (what look.lua printed, a line each)
        for (const auto& line : r.log)
        {
            if (line.find("look: ") == 0)
            {
                printed += line.substr(6) + "\n";
            }
        }
        return std::pair{printed.empty() ? std::string("(nothing printed)\n") : printed,
                         r.final_pose};
    };
    const auto [line, truth] =
        mission("mapped.ini", "[mapping]\nenabled = true\nposes = ground_truth\n");
    int n = 0;
    double x = 0, y = 0, fx = 0, fy = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "frontier %d %lf %lf %lf %lf", &n, &x, &y, &fx, &fy), 5)
        << line;
    EXPECT_GE(n, 2);
    EXPECT_EQ(n % 2, 0) << "x, y of each point";
    EXPECT_GT(std::hypot(x - truth.x * 1000, y - truth.y * 1000), 150)
        << "the odometry is off the truth: " << line;
    EXPECT_LT(std::hypot(fx - x, fy - y), 100) << "the way starts where robot.pose() is: " << line;
    EXPECT_NE(line.find("look.lua:9: mapping.frontier takes no argument, or the x, y"),
              std::string::npos)
        << "one number is a script error naming the line: " << line;
    const auto givenUp = line.find("given up ");
    ASSERT_NE(givenUp, std::string::npos) << line;
    double gx = 0, gy = 0, ox = 0, oy = 0;
    ASSERT_EQ(std::sscanf(line.c_str() + givenUp, "given up %lf %lf, then %d %lf %lf", &gx, &gy, &n,
                          &ox, &oy),
              5)
        << line;
    EXPECT_GE(n, 2) << "a blank office seen from its corner has other frontiers: " << line;
    EXPECT_GT(std::hypot(ox - gx, oy - gy), 800) << "the one given up is not offered: " << line;
    EXPECT_NE(line.find("look.lua:14: mapping.give_up takes the x, y (mm) of the frontier"),
              std::string::npos)
        << line;
    EXPECT_NE(line.find("more: 998, then /"), std::string::npos)
        << "the way's end and one point 500 times (counted once), then 998 more: " << line;
    EXPECT_NE(line.find("look.lua:19: mapping.give_up: at most 1000 frontiers"), std::string::npos)
        << line;
    EXPECT_EQ(mission("unmapped.ini", "").first.rfind("no mapping\n", 0), 0u)
        << "without [mapping] there is none";
}

TEST(MissionMapping, WithCalibratedPosesTheMapIsBuiltAtTheEndByTheOdometryCalibrated)
{
    // the shipped exploration (five minutes) by odometry that measures its turns 3 % too large
    // (in two, the explorer following on either hand turns about as much each way, and the
    // plain odometry's map is still about as good)
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_mission_calibrated";
    std::filesystem::create_directories(dir);
    core::Diagnostics warnings;
    const mission::MissionSpec shipped = mission::loadMission(
        std::string(MARCO_MAPS_DIR) + "/../share/missions/office_explore.ini", warnings);
    const auto explore = [&](mapping::PoseSource poses)
    {
        mission::MissionSpec spec = shipped;
        spec.report.clear();
        spec.image.clear();
        spec.rawlog.clear();
        spec.built_map = (dir / "built.gridmap.gz").string();
        spec.sim.odometry_turn_bias = 0.03;
        spec.mapping.poses = poses;
        return mission::runMission(spec);
    };
    const mission::MissionReport r = explore(mapping::PoseSource::Calibrated);
    ASSERT_TRUE(r.built_map);
    ASSERT_TRUE(r.built_map->calibration) << "calibrated at the end";
    EXPECT_NEAR(r.built_map->calibration->turn_scale, 1.03, 0.01);
    EXPECT_GT(r.built_map->echoes, 1000u);
    bool said = false;
    for (const auto& line : r.log)
    {
        said = said || line.find("mapping: the odometry measured its turns") == 0;
    }
    EXPECT_TRUE(said) << "the log says what was found";
    const mission::MissionReport odometry = explore(mapping::PoseSource::Odometry);
    ASSERT_TRUE(r.built_map->score && odometry.built_map && odometry.built_map->score);
    EXPECT_FALSE(odometry.built_map->calibration);
    EXPECT_GT(r.built_map->score->wallShare(), odometry.built_map->score->wallShare() + 0.1)
        << "the walls the odometry turned away are found";
}
