// SPDX-License-Identifier: BSD-3-Clause
// The sonars' two offline tools on recorded runs: `marco localize` (a run localised after the
// fact agrees with the mission's live estimate; global localisation converges; a map that is
// not the run's, a damaged rawlog and zero particles are refused by name) and `marco map build`
// (a short exploration mapped from its rawlog, scored against the office, loaded back and
// planned on; a mission with [mapping] writes its map beside its report).
#include "CliTest.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

using namespace marco::clitest;

namespace
{
class SonarCli : public CliTest
{
protected:
    /** A mission on the office recorded into r.rawlog, its report r.json. */
    void recordMission(const std::string& extra, const std::string& mission_lines = {})
    {
        std::ofstream(tmp("m.ini")) << "[mission]\nmap = " << kOffice << "\n"
                                    << mission_lines << "report = " << tmp("r.json")
                                    << "\nrawlog = " << tmp("r.rawlog") << "\n"
                                    << extra;
        const CliRun r = marco("run -q " + tmp("m.ini"));
        ASSERT_EQ(r.code, 0) << r.out << r.err;
    }
    void recordLocalisedCrossing()
    {
        recordMission("[localization]\nenabled = true\n",
                      "start = 1000 1000 45\ngoals = 7400 5400\nspeed_mmps = 300\nseed = 2\n");
    }
};

std::vector<std::string> lines(const std::string& text)
{
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
    {
        out.push_back(l);
    }
    return out;
}
}  // namespace

TEST_F(SonarCli, ARunLocalisedOfflineAgreesWithTheMissionsLiveEstimate)
{
    recordLocalisedCrossing();
    const auto report = nlohmann::json::parse(slurp(tmp("r.json")));
    const auto& live = report["estimated_trajectory"].back();
    const CliRun r = marco("localize -q " + tmp("r.rawlog") + " --map " + kOffice + " --out " +
                           tmp("t.csv") + " --image " + tmp("t.png"));
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("error against the ground truth"), std::string::npos) << r.out;
    const auto csv = lines(slurp(tmp("t.csv")));
    ASSERT_GT(csv.size(), 200u);
    EXPECT_EQ(csv[0].rfind("time_s,x_mm,y_mm,heading_deg,converged,", 0), 0u) << csv[0];
    // the last estimate, offline and live
    std::istringstream last(csv.back());
    std::string t, x, y;
    std::getline(last, t, ',');
    std::getline(last, x, ',');
    std::getline(last, y, ',');
    EXPECT_NEAR(std::stod(x), live[1].get<double>(), 30) << csv.back();
    EXPECT_NEAR(std::stod(y), live[2].get<double>(), 30) << csv.back();
    EXPECT_TRUE(fs::exists(tmp("t.png")));
}

TEST_F(SonarCli, GlobalLocalisationOfARecordedRunConverges)
{
    recordLocalisedCrossing();
    const CliRun r = marco("localize -q " + tmp("r.rawlog") + " --map " + kOffice + " --global");
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("converged after"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(", localised"), std::string::npos) << r.out;
}

TEST_F(SonarCli, LocalizeRefusesAMapThatIsNotTheRunsADamagedRawlogAndZeroParticles)
{
    recordLocalisedCrossing();
    // a map all obstacle (a black image): the run's start is not on its floor
    cv::imwrite(tmp("black.png"), cv::Mat(120, 160, CV_8UC1, cv::Scalar(0)));
    CliRun r = marco("localize -q " + tmp("r.rawlog") + " --map " + tmp("black.png"));
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("is this the map the run was recorded on?"), std::string::npos) << r.err;
    // the corridor: its floor is where the run started, the rest does not fit; it runs out
    r = marco("localize -q " + tmp("r.rawlog") + " --map " + kMaps + "/corridor/corridor.map");
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("final estimate"), std::string::npos) << r.out;

    std::ofstream(tmp("bad.rawlog")) << "not a rawlog at all";
    r = marco("localize -q " + tmp("bad.rawlog") + " --map " + kOffice);
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("bad.rawlog"), std::string::npos) << r.err;

    r = marco("localize -q " + tmp("r.rawlog") + " --map " + kOffice +
              " --global --start 1000,1000,45");
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("--global and --start exclude each other"), std::string::npos) << r.err;

    std::ofstream(tmp("zero.ini")) << "[localization]\nparticles = 0\n";
    r = marco("localize -q " + tmp("r.rawlog") + " --map " + kOffice + " --config " +
              tmp("zero.ini"));
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("particles"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("zero.ini"), std::string::npos) << r.err;
}

TEST_F(SonarCli, AnExplorationIsMappedScoredLoadedBackAndPlannedOn)
{
    // a minute of the shipped exploration, mapped live ([mapping]) and recorded
    recordMission(
        "[behaviour.keep_off]\nsensitivity = 0.4\ncaution_speed_mmps = 150\n"
        "[mapping]\nenabled = true\nposes = ground_truth\n",
        "robot = sim\nstart = 1000 1000 45\nactivity = " MARCO_MAPS_DIR
        "/../share/activities/explore.lua\nbehaviours = keep_off avoid_collision\n"
        "time_limit_s = 60\n");
    const auto report = nlohmann::json::parse(slurp(tmp("r.json")));
    ASSERT_TRUE(report.contains("built_map")) << report.dump(1);
    EXPECT_GT(report["built_map"]["echoes"].get<int>(), 1000);
    EXPECT_GT(report["built_map"]["walls_found_pct"].get<double>(), 20);
    EXPECT_LT(report["built_map"]["free_marked_occupied_pct"].get<double>(), 10);
    EXPECT_TRUE(fs::exists(tmp("r.gridmap.gz"))) << "beside the report";
    EXPECT_TRUE(fs::exists(tmp("r.gridmap.png")));

    // the same from the rawlog, offline
    CliRun r = marco("map build -q " + tmp("r.rawlog") + " --out " + tmp("b.gridmap.gz") +
                     " --poses ground_truth --truth " + kOffice);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const auto walls = r.out.find("walls found within 150 mm ");
    ASSERT_NE(walls, std::string::npos) << r.out;
    const double offline = std::stod(r.out.substr(walls + 26));
    EXPECT_NEAR(offline, report["built_map"]["walls_found_pct"].get<double>(), 3)
        << "live and offline, the same echoes at the same poses";

    // by the odometry calibrated on the run's own echoes (the simulator's turns 0.5 % large)
    r = marco("map build -q " + tmp("r.rawlog") + " --out " + tmp("c.gridmap.gz") +
              " --poses calibrated --truth " + kOffice);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const auto found = r.out.find("odometry calibrated on ");
    ASSERT_NE(found, std::string::npos) << r.out;
    EXPECT_NE(r.out.find("% too large", found), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(tmp("c.gridmap.gz")));

    r = marco("map info " + tmp("b.gridmap.gz"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("MRPT gridmap"), std::string::npos) << r.out;
    r = marco("plan " + tmp("b.gridmap.gz") + " --start 1000,1000 --goal 2000,1500");
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("smoothed"), std::string::npos) << r.out;
}

TEST_F(SonarCli, TheBuiltMapFollowsTheReportWhereverRunWritesIt)
{
    std::ofstream(tmp("m.ini")) << "[mission]\nmap = " << kOffice
                                << "\nrobot = sim\nstart = 1000 1000 0\n"
                                   "behaviours = constant_velocity\ntime_limit_s = 2\nreport = "
                                << tmp("r.json") << "\n[mapping]\nenabled = true\n";
    fs::remove(tmp("r.gridmap.gz"));
    const CliRun r = marco("run -q " + tmp("m.ini") + " --report " + tmp("elsewhere.json"));
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_TRUE(fs::exists(tmp("elsewhere.gridmap.gz")));
    EXPECT_TRUE(fs::exists(tmp("elsewhere.gridmap.png")));
    EXPECT_FALSE(fs::exists(tmp("r.gridmap.gz"))) << "not beside the report it did not write";
}

TEST_F(SonarCli, MapBuildRefusesWhatItCannotDoByName)
{
    recordMission("",
                  "robot = sim\nstart = 1000 1000 0\nbehaviours = constant_velocity\n"
                  "time_limit_s = 3\n");
    CliRun r = marco("map build -q " + tmp("r.rawlog") + " --out " + tmp("b.txt"));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(".gridmap"), std::string::npos) << r.err;
    r = marco("map build -q " + tmp("r.rawlog") + " --out " + tmp("b.gridmap") +
              " --poses localized");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--map"), std::string::npos) << r.err;
    r = marco("map build -q " + tmp("r.rawlog") + " --out " + tmp("b.gridmap") + " --poses guess");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--poses"), std::string::npos) << r.err;
    std::ofstream(tmp("cal.ini")) << "[mapping]\ncalibration_piece_max_deg = 100\n";
    r = marco("map build -q " + tmp("r.rawlog") + " --out " + tmp("b.gridmap") +
              " --poses calibrated --config " + tmp("cal.ini"));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("calibration_piece_max_deg"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cal.ini"), std::string::npos) << r.err;
    r = marco("map build -q " + tmp("r.rawlog") + " --out " + tmp("r.rawlog"));
    EXPECT_NE(r.code, 0);
    std::ofstream(tmp("bad.rawlog")) << "garbage";
    r = marco("map build -q " + tmp("bad.rawlog") + " --out " + tmp("b.gridmap"));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("bad.rawlog"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(tmp("b.gridmap"))) << "nothing written from nothing";

    // MRPT's own dataset: laser scans and odometry, no sonar, no ground truth
    const std::string mrpt = std::string("'") + MARCO_MRPT_DATASETS_DIR +
                             "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog'";
    r = marco("map build -q " + mrpt + " --out " + tmp("b.gridmap") + " --poses ground_truth");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("no ground truth"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("one_loop_only.rawlog"), std::string::npos) << "the file named: " << r.err;
    r = marco("map build -q " + mrpt + " --out " + tmp("b.gridmap") + " --poses calibrated");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("no sonar echo"), std::string::npos)
        << "nothing to calibrate on: " << r.err;
    r = marco("localize -q " + mrpt + " --map " + kOffice);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("no sonar echo"), std::string::npos) << r.err;
}
