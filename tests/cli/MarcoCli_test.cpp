// SPDX-License-Identifier: BSD-3-Clause
// `marco` end to end: exit codes, messages, files written, round trips through every format.
#include "CliTest.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace marco::clitest;

namespace
{
class MarcoCli : public CliTest
{
};
}  // namespace

TEST_F(MarcoCli, InfoJsonOfTheOffice)
{
    const nlohmann::json j = info(kOffice);
    EXPECT_EQ(j["format"], "thesis");
    EXPECT_NEAR(j["free_area_m2"].get<double>(), 39.01175, 1e-6);
    EXPECT_EQ(j["free_area_method"], "polygons");
    EXPECT_EQ(j["bounds_mm"], nlohmann::json({0.0, 0.0, 8000.0, 6000.0}));
    EXPECT_EQ(j["start"], nlohmann::json({1000.0, 1000.0, 90.0}));
    EXPECT_EQ(j["objects"]["001"], 1);
    EXPECT_EQ(j["objects"]["002"], 5);
    EXPECT_EQ(j["objects"]["003"], 4);
    EXPECT_TRUE(j["goals"].is_array() && j["goals"].empty());
}

TEST_F(MarcoCli, InfoTextAndOtherFormats)
{
    const CliRun r = marco("map info " + kOffice);
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("free area: 39.012 m2 (exact)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 room outline (001), 5 fixed (002), 4 movable (003)"),
              std::string::npos);

    const nlohmann::json aria = info(kMaps + "/aria/lab.map");
    EXPECT_EQ(aria["format"], "aria");
    ASSERT_EQ(aria["goals"].size(), 2u);
    EXPECT_EQ(aria["goals"][0]["name"], "Lab bench");
    EXPECT_EQ(aria["goals"][1]["has_heading"], true);
    EXPECT_EQ(aria["segments"], 15);
    EXPECT_FALSE(aria["free_area_bounded"].get<bool>());

    const nlohmann::json malaga =
        info(std::string(MARCO_MRPT_DATASETS_DIR) + "/2006-MalagaCampus.gridmap.gz");
    EXPECT_EQ(malaga["format"], "gridmap");
    EXPECT_EQ(malaga["grid"]["size"], nlohmann::json({1888, 2738}));
    EXPECT_EQ(malaga["start"], nullptr);
    EXPECT_GT(malaga["free_area_m2"].get<double>(), 1000.0);

    const nlohmann::json blank = info(kMaps + "/blank/blank.map");
    EXPECT_NEAR(blank["free_area_m2"].get<double>(), 100.0, 1e-4)
        << "the 10 m blank square (float cells)";
    EXPECT_FALSE(blank["free_area_bounded"].get<bool>());
}

TEST_F(MarcoCli, CheckEverySampleMap)
{
    for (const char* m : {"office/office.map", "corridor/corridor.map", "table_legs/table_legs.map",
                          "blank/blank.map", "aria/lab.map", "ros/two_rooms.yaml"})
    {
        const CliRun r = marco("map check " + kMaps + "/" + m);
        EXPECT_EQ(r.code, 0) << m << ": " << r.err;
        EXPECT_NE(r.out.find(": ok"), std::string::npos);
        EXPECT_TRUE(r.err.empty()) << m << ": " << r.err;
    }
}

TEST_F(MarcoCli, CheckReportsFileAndLine)
{
    fs::create_directories(dir / "objects");
    std::ofstream(dir / "objects" / "box.dat") << "box\n002\n4\n(0,0)\n(10,0)\n(10,10)\n";
    std::ofstream(dir / "bad.map") << "# a typo\n1\nbox 10 20 0\n0 0 0\n";
    CliRun r = marco("map check " + tmp("bad.map"));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.rfind(tmp("objects/box.dat") + ":6: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("says it has 4 points but lists 3"), std::string::npos) << r.err;

    std::ofstream(dir / "count.map") << "3\nbox 10 20 0\n0 0 0\n";
    r = marco("map check " + tmp("count.map"));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.rfind(tmp("count.map") + ":1: ", 0), 0u) << r.err;

    std::ofstream(dir / "junk.map", std::ios::binary) << std::string("\x89PNG\r\n\x1a\n\0\0\0", 11);
    r = marco("map check " + tmp("junk.map"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("not a text file"), std::string::npos) << r.err;

    r = marco("map check " + tmp("absent.map"));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, tmp("absent.map") + ": file not found\n");
}

TEST_F(MarcoCli, RenderWritesTheImage)
{
    CliRun r = marco("map render " + kOffice + " --out " + tmp("office.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    cv::Mat img = cv::imread(tmp("office.png"));
    EXPECT_EQ(img.cols, 900);
    EXPECT_GT(img.rows, 700) << "the map, and the legend's panel below it";

    r = marco("map render " + kOffice + " --out " + tmp("small.png") +
              " --size 400x300 --resolution 20");
    ASSERT_EQ(r.code, 0) << r.err;
    img = cv::imread(tmp("small.png"));
    EXPECT_EQ(img.cols, 400);
    EXPECT_GT(img.rows, 300);

    EXPECT_EQ(marco("map render " + kOffice + " --out " + tmp("x.png") + " --size big").code, 2);
    EXPECT_EQ(marco("map render " + kOffice + " --out " + tmp("x.png") + " --resolution -3").code,
              2);
    EXPECT_EQ(marco("map render " + kOffice + " --out /nonexistent-dir/x.png").code, 1);
    EXPECT_EQ(marco("map render " + kOffice).code, 2) << "--out is required";
}

TEST_F(MarcoCli, ConvertRoundTripsThroughEveryFormat)
{
    const nlohmann::json original = info(kOffice);

    ASSERT_EQ(marco("map convert " + kOffice + " --to " + tmp("thesis/office.map")).code, 0);
    const nlohmann::json thesis = info(tmp("thesis/office.map"));
    EXPECT_NEAR(thesis["free_area_m2"].get<double>(), original["free_area_m2"].get<double>(), 1e-9);
    EXPECT_EQ(thesis["objects"], original["objects"]);
    EXPECT_EQ(thesis["start"], original["start"]);

    // grid formats: the grid's free area is the rasterised one
    ASSERT_EQ(marco("map convert " + kOffice + " --to " + tmp("office.gridmap.gz")).code, 0);
    const nlohmann::json gridmap = info(tmp("office.gridmap.gz"));
    EXPECT_EQ(gridmap["format"], "gridmap");
    EXPECT_EQ(gridmap["grid"]["size"], nlohmann::json({900, 700}));
    const double rasterFree = gridmap["free_area_m2"].get<double>();
    EXPECT_NEAR(rasterFree, original["free_area_m2"].get<double>(), 0.5);

    ASSERT_EQ(marco("map convert " + kOffice + " --to " + tmp("office.yaml")).code, 0);
    EXPECT_TRUE(fs::exists(tmp("office.pgm")));
    const nlohmann::json ros = info(tmp("office.yaml"));
    EXPECT_EQ(ros["grid"]["size"], nlohmann::json({900, 700}));
    EXPECT_NEAR(ros["free_area_m2"].get<double>(), rasterFree, 1e-9);

    const CliRun png = marco("map convert " + kOffice + " --to " + tmp("office.png"));
    ASSERT_EQ(png.code, 0);
    EXPECT_NE(png.out.find("--image-resolution 10 --image-origin -500,-500"), std::string::npos)
        << png.out;
    const nlohmann::json image =
        info(tmp("office.png") + " --image-resolution 10 --image-origin -500,-500");
    EXPECT_EQ(image["bounds_mm"], gridmap["bounds_mm"]);
    EXPECT_NEAR(image["free_area_m2"].get<double>(), rasterFree, 1e-9);

    const CliRun refused =
        marco("map convert " + kMaps + "/aria/lab.map --to " + tmp("lab.map") + " --format thesis");
    EXPECT_EQ(refused.code, 2);
    EXPECT_NE(refused.err.find("only polygon objects"), std::string::npos) << refused.err;
    EXPECT_EQ(marco("map convert " + kOffice + " --to " + tmp("office.doc")).code, 2);
}

TEST_F(MarcoCli, ConfigFilesAreGeneratedFromTheDefaults)
{
    const CliRun r = marco("config write " + dir.string());
    ASSERT_EQ(r.code, 0) << r.err;
    for (const auto& entry : fs::directory_iterator(dir))
    {
        if (entry.path().extension() != ".ini")
        {
            continue;
        }
        const fs::path committed = fs::path(MARCO_CONFIG_DIR) / entry.path().filename();
        ASSERT_TRUE(fs::exists(committed))
            << committed << " is missing: run `marco config write config`";
        EXPECT_EQ(slurp(entry.path()), slurp(committed))
            << committed << " drifted from the code's defaults: run `marco config write config`";
    }
}

TEST_F(MarcoCli, IniValuesAreCheckedAndNamed)
{
    std::ofstream(dir / "bad.ini") << "[raster]\nmargin_mm = 100\nresolution_mm = fine\n";
    CliRun r =
        marco("map render " + kOffice + " --out " + tmp("x.png") + " --config " + tmp("bad.ini"));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, tmp("bad.ini") + ":3: [raster] resolution_mm: 'fine' is not a number\n");

    std::ofstream(dir / "typo.ini") << "[raster]\nresolutoin_mm = 20\n";
    r = marco("map check " + kOffice + " --config " + tmp("typo.ini"));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err,
              tmp("typo.ini") +
                  ":2: [raster] unknown key 'resolutoin_mm'; did you mean 'resolution_mm'?\n");

    std::ofstream(dir / "coarse.ini") << "[raster]\nresolution_mm = 50\nmargin_mm = 0\n";
    r = marco("map render " + kOffice + " --out " + tmp("c.png") + " --config " +
              tmp("coarse.ini"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(cv::imread(tmp("c.png")).cols, 160);
}

TEST_F(MarcoCli, HelpUsageAndUnknownCommands)
{
    for (const char* sub :
         {"map info", "map check", "map render", "map convert", "config write", "bench map", "plan",
          "camera", "bench camera", "ptu", "bench head", "bench render"})
    {
        const CliRun r = marco(std::string(sub) + " --help");
        EXPECT_EQ(r.code, 0) << sub;
        EXPECT_EQ(r.out.rfind("usage: marco " + std::string(sub), 0), 0u) << sub;
    }
    EXPECT_EQ(marco("--help").code, 0);
    EXPECT_EQ(marco("").code, 2);
    EXPECT_EQ(marco("fly").code, 2);
    EXPECT_EQ(marco("map fly").code, 2);
    EXPECT_EQ(marco("map info").code, 2) << "FILE is required";
    EXPECT_EQ(marco("map info " + kOffice + " --bogus").code, 2);
}

TEST_F(MarcoCli, BenchRenderPrintsTheThesisTable)
{
    // the table's shape, not its speed: three tables of five rows and six columns
    const CliRun r = marco("bench render --frames 2 --size 320x240");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("320x240 frames"), std::string::npos) << r.out;
    std::istringstream lines(r.out);
    std::string line;
    int tables = 0, rows = 0;
    while (std::getline(lines, line))
    {
        if (line == "ms per redraw" || line == "CPU ms per redraw (all threads)" ||
            line == "redraws per second")
        {
            ++tables;
            std::getline(lines, line);
            EXPECT_NE(line.find("no map"), std::string::npos) << line;
            std::getline(lines, line);
            EXPECT_EQ(line,
                      "readings         world  world+move       robot       world  world+move"
                      "       robot");
            for (const char* readings : {"30", "50", "100", "1000", "10000"})
            {
                std::getline(lines, line);
                std::istringstream cells(line);
                std::string first;
                cells >> first;
                EXPECT_EQ(first, readings) << line;
                int columns = 0;
                for (double v = 0; cells >> v; ++columns)
                {
                    EXPECT_GT(v, 0) << line;
                }
                EXPECT_EQ(columns, 6) << line;
                ++rows;
            }
        }
    }
    EXPECT_EQ(tables, 3) << r.out;
    EXPECT_EQ(rows, 15);
    EXPECT_NE(r.out.find("map layer compositions per redraw (map): world 0 world+move 0 robot 1"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("target: >= 2000 redraws/s (<= 0.5 ms) with 1000 readings and the map: "
                         "world-centred moving "),
              std::string::npos)
        << r.out;
    EXPECT_EQ(marco("bench render --frames 0").code, 2);
    EXPECT_EQ(marco("bench render --size 0x5").code, 2);
}

TEST_F(MarcoCli, MapRenderDrawsTheNavigatorsView)
{
    CliRun r = marco("map render " + kOffice + " --out " + tmp("world.png") + " --view world");
    ASSERT_EQ(r.code, 0) << r.err;
    const cv::Mat world = cv::imread(tmp("world.png"));
    EXPECT_EQ(world.size(), cv::Size(800, 600)) << "no legend below the navigator's map";
    r = marco("map render " + kOffice + " --out " + tmp("robot.png") +
              " --view robot --pose 3000,2000,30 --size 400x300 --scale 200");
    ASSERT_EQ(r.code, 0) << r.err;
    const cv::Mat robot = cv::imread(tmp("robot.png"));
    ASSERT_EQ(robot.size(), cv::Size(400, 300));
    // the robot at the centre heading up: its body (purple) 0.1 m behind the centre, 0.05 m to
    // its left, at 200 px/m
    EXPECT_EQ(robot.at<cv::Vec3b>(300 / 2 + 20, 400 / 2 - 10), cv::Vec3b(140, 0, 110));
    EXPECT_NE(robot.at<cv::Vec3b>(300 / 2 - 60, 400 / 2), cv::Vec3b(140, 0, 110))
        << "0.3 m ahead is beyond the body";
    EXPECT_EQ(marco("map render " + kOffice + " --out " + tmp("x.png") + " --pose 1,2,3").code, 2);
    r = marco("map render " + kOffice + " --out " + tmp("x.png") + " --view robot --pose 1,2");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--pose '1,2': write X,Y,HEADING in millimetres and degrees"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(marco("map render " + kOffice + " --out " + tmp("x.png") + " --view side").code, 2);
}

TEST_F(MarcoCli, BenchMapRuns)
{
    const CliRun r = marco("bench map --objects 40 --side 8 --repeat 2");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("parse (read + objects)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rasterise"), std::string::npos);
    EXPECT_EQ(marco("bench map --objects 0").code, 2);
}

namespace
{
/** Two rooms joined by a door `door_mm` wide in a 150 mm wall at x = 4000 mm. */
void writeTwoRooms(const fs::path& dir, int door_mm)
{
    fs::create_directories(dir / "objects");
    std::ofstream(dir / "objects" / "room.dat")
        << "room\n001\n4\n(0,0)\n(8150,0)\n(8150,4000)\n(0,4000)\n";
    const int low = 2000 - door_mm / 2, high = 2000 + door_mm / 2;
    std::ofstream(dir / "objects" / "low.dat")
        << "low\n002\n4\n(0,0)\n(150,0)\n(150," << low << ")\n(0," << low << ")\n";
    std::ofstream(dir / "objects" / "high.dat")
        << "high\n002\n4\n(0,0)\n(150,0)\n(150," << 4000 - high << ")\n(0," << 4000 - high << ")\n";
    std::ofstream(dir / "rooms.map")
        << "3\nroom\nlow 4000 0 0\nhigh 4000 " << high << " 0\n1000 1000 0\n";
}
}  // namespace

TEST_F(MarcoCli, PlanWritesJsonAndImage)
{
    const CliRun r = marco("plan " + kOffice + " --goal 7400,5400 --json " + tmp("plan.json") +
                           " --image " + tmp("plan.png"));
    ASSERT_EQ(r.code, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("found: "), std::string::npos) << r.out;
    const nlohmann::json j = nlohmann::json::parse(slurp(tmp("plan.json")));
    EXPECT_TRUE(j["found"].get<bool>());
    EXPECT_EQ(j["status"], "found");
    EXPECT_EQ(j["start"], nlohmann::json({1000.0, 1000.0})) << "the map's start pose";
    EXPECT_EQ(j["goal"], nlohmann::json({7400.0, 5400.0}));
    EXPECT_EQ(j["safety_radius_mm"], 300.0);
    EXPECT_GE(j["roadmap"]["nodes"].size(), 100u) << "N = 100 by default";
    EXPECT_EQ(j["roadmap"]["nodes"][0], j["start"]);
    EXPECT_EQ(j["roadmap"]["nodes"][1], j["goal"]);
    for (const char* p : {"search", "pruned", "smoothed"})
    {
        ASSERT_GE(j["path"][p].size(), 2u) << p;
        EXPECT_EQ(j["path"][p].front(), j["start"]) << p;
        EXPECT_EQ(j["path"][p].back(), j["goal"]) << p;
        EXPECT_GE(j["length_mm"][p].get<double>(), std::hypot(6400.0, 4400.0) - 1e-6) << p;
    }
    EXPECT_LE(j["length_mm"]["pruned"].get<double>(), j["length_mm"]["search"].get<double>());
    for (const char* t : {"prepare", "roadmap", "search", "prune", "smooth", "total"})
    {
        EXPECT_GE(j["time_ms"][t].get<double>(), 0.0) << t;
    }
    for (const auto& e : j["roadmap"]["edges"])
    {
        ASSERT_LT(e[0].get<std::size_t>(), j["roadmap"]["nodes"].size());
        ASSERT_LT(e[1].get<std::size_t>(), j["roadmap"]["nodes"].size());
    }
    const cv::Mat img = cv::imread(tmp("plan.png"));
    EXPECT_EQ(img.cols, 900);

    // the same seed gives the same roadmap; another seed another one
    ASSERT_EQ(marco("plan " + kOffice + " --goal 7400,5400 --json " + tmp("again.json")).code, 0);
    EXPECT_EQ(nlohmann::json::parse(slurp(tmp("again.json")))["roadmap"], j["roadmap"]);
    ASSERT_EQ(
        marco("plan " + kOffice + " --goal 7400,5400 --seed 9 --json " + tmp("other.json")).code,
        0);
    EXPECT_NE(nlohmann::json::parse(slurp(tmp("other.json")))["roadmap"], j["roadmap"]);
}

TEST_F(MarcoCli, PlanExitCodes)
{
    writeTwoRooms(dir / "wide", 900);
    writeTwoRooms(dir / "narrow", 550);
    CliRun r = marco("plan " + tmp("wide/rooms.map") + " --goal 7000,3000 --json -");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["found"].get<bool>());

    r = marco("plan " + tmp("narrow/rooms.map") + " --goal 7000,3000 --json -");
    EXPECT_EQ(r.code, 3) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["found"].get<bool>());
    EXPECT_EQ(j["status"], "no_path");

    EXPECT_EQ(marco("plan " + tmp("wide/rooms.map") + " --goal 100,100").code, 3)
        << "goal too close to a wall";
    EXPECT_EQ(marco("plan " + tmp("wide/rooms.map") + " --goal here").code, 2);
    EXPECT_EQ(marco("plan " + tmp("wide/rooms.map")).code, 2) << "--goal is required";
    EXPECT_EQ(marco("plan " + kMaps + "/ros/two_rooms.yaml --goal 7000,3000").code, 2)
        << "no start pose";
    EXPECT_EQ(
        marco("plan " + kMaps + "/ros/two_rooms.yaml --start 1500,1500 --goal 7000,3000").code, 0);

    std::ofstream(dir / "bad.ini") << "[roadmap]\nnodes = 1\n";
    r = marco("plan " + kOffice + " --goal 7400,5400 --config " + tmp("bad.ini"));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, tmp("bad.ini") + ":2: [roadmap] nodes: 1 is out of range: 2 to 1000000\n");

    std::ofstream(dir / "backtrack.ini")
        << "[search]\nmethod = backtracking\nmax_paths = 5\n[smoothing]\nmethod = corner_arcs\n";
    r = marco("plan " + kOffice + " --goal 7400,5400 --config " + tmp("backtrack.ini") +
              " --json -");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["found"].get<bool>());
}

TEST_F(MarcoCli, SimRefusesBadInput)
{
    EXPECT_EQ(marcoSim("--robots 0").code, 2);
    const CliRun missing = marcoSim("--map " + tmp("nowhere.map"));
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("nowhere.map"), std::string::npos) << missing.err;
    {
        std::ofstream(tmp("bad.ini")) << "[sim]\nstep_ms = 10\nsonar_cone_deg = 0\n";
    }
    const CliRun bad = marcoSim("--config " + tmp("bad.ini") + " --duration 1 --port 28130");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("sonar_cone_deg"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("bad.ini"), std::string::npos) << bad.err;
}

TEST_F(MarcoCli, SimServesOneRobotPerPort)
{
    const CliRun r = marcoSim("--robots 2 --port 28131 --duration 1 --speed 50");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("127.0.0.1:28131"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("127.0.0.1:28132"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("0 client(s)"), std::string::npos) << r.out;
}

TEST_F(MarcoCli, RecordsASimulatedRunAndReplaysIt)
{
    const CliRun rec = marco("record --robot sim:" MARCO_MAPS_DIR "/corridor/corridor.map --out " +
                             tmp("run.rawlog") + " --duration 5 --velocity 200");
    ASSERT_EQ(rec.code, 0) << rec.err;
    EXPECT_NE(rec.out.find("5 s of sim"), std::string::npos) << rec.out;
    const CliRun play = marco("replay " + tmp("run.rawlog") + " --speed 0");
    ASSERT_EQ(play.code, 0) << play.err;
    EXPECT_NE(play.out.find("mrpt::obs::CObservationOdometry                   51"),
              std::string::npos)
        << play.out;
    EXPECT_NE(play.out.find("CObservationRobotPose"), std::string::npos) << play.out;
    EXPECT_EQ(marco("record --robot bogus --out " + tmp("x.rawlog") + " --duration 1").code, 2);
    EXPECT_EQ(marco("record --robot sim --out " + tmp("x.rawlog") + " --duration 0").code, 2);
    EXPECT_EQ(marco("replay " + tmp("missing.rawlog")).code, 2);
}

TEST_F(MarcoCli, ReplayWritesTheCameraFramesOfAMissionWithTheHead)
{
    std::ofstream(tmp("head.ini"))
        << "[mission]\nmap = " << kOffice << "\nptu = sim\ncamera = sim\n"
        << "start = 1000 1000 45\nactivity = " << kMaps << "/../share/activities/sweep_head.lua\n"
        << "time_limit_s = 2\nrawlog = " << tmp("head.rawlog") << "\n"
        << "[camera]\nwidth = 160\nheight = 120\nfps = 10\n";
    const CliRun run = marco("run -q " + tmp("head.ini"));
    ASSERT_EQ(run.code, 0) << run.out << run.err;
    // "time T s, ..." and "camera: N frame(s) grabbed, M recorded, 0 error(s)": 10 FPS
    double seconds = 0;
    unsigned grabbed = 0, recorded = 0;
    ASSERT_EQ(std::sscanf(run.out.substr(run.out.find("time ")).c_str(), "time %lf s", &seconds), 1)
        << run.out;
    ASSERT_EQ(std::sscanf(run.out.substr(run.out.find("camera: ")).c_str(),
                          "camera: %u frame(s) grabbed, %u recorded", &grabbed, &recorded),
              2)
        << run.out;
    EXPECT_NEAR(grabbed, 10 * seconds, 1) << run.out;
    EXPECT_EQ(recorded, grabbed);
    EXPECT_NE(run.out.find("head: pan "), std::string::npos) << run.out;
    const std::string n = std::to_string(recorded);

    const CliRun play = marco("replay -q " + tmp("head.rawlog") + " --frames " + tmp("frames"));
    ASSERT_EQ(play.code, 0) << play.err;
    EXPECT_NE(play.out.find("camera frames played: " + n), std::string::npos) << play.out;
    EXPECT_NE(play.out.find("frames: " + n + " written to " + tmp("frames")), std::string::npos)
        << play.out;
    EXPECT_NE(play.out.find("tilt -10 deg at the last PTU record"), std::string::npos) << play.out;
    std::size_t pngs = 0;
    for (const auto& e : fs::directory_iterator(tmp("frames")))
    {
        pngs += e.path().extension() == ".png";
    }
    EXPECT_EQ(pngs, recorded);
    const cv::Mat last = cv::imread(tmp("frames") + "/CAMERA_000010.png");
    EXPECT_EQ(last.cols, 160) << "the frames as recorded";
    EXPECT_EQ(last.rows, 120);

    std::ofstream(tmp("a_file")) << "x";
    const CliRun bad = marco("replay -q " + tmp("head.rawlog") + " --frames " + tmp("a_file"));
    EXPECT_EQ(bad.code, 2) << bad.out << bad.err;
    EXPECT_NE(bad.err.find("--frames: not a folder"), std::string::npos) << bad.err;
}

TEST_F(MarcoCli, ReplaysMrptsDataset)
{
    const CliRun r = marco("replay " MARCO_MRPT_DATASETS_DIR "/localization_demo.rawlog --speed 0");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("74 records, 9.28 s"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("laser scans played: 37"), std::string::npos) << r.out;
}

TEST_F(MarcoCli, BenchSimRuns)
{
    // speed belongs to the benchmark; here only that it runs and reports both figures
    const CliRun r = marco("bench sim --seconds 5 --round-trips 20 --port 28185");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("x real time"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("protocol round trip on 127.0.0.1"), std::string::npos) << r.out;
}

TEST_F(MarcoCli, BenchHeadRunsAndPrintsItsTable)
{
    const CliRun r = marco("bench head --rounds 20 --frames 10");
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* row :
         {"DP round trip \"PP \", 127.0.0.1 (20)", "simulated camera 640x480, segmentation off",
          "simulated camera 640x480, segmentation on", "segmentation per frame (floor_colour)",
          "target: simulated camera >= 60 FPS with segmentation on: "})
    {
        EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
    }
    EXPECT_NE(r.out.find(">= 60 FPS"), std::string::npos) << r.out;
    EXPECT_EQ(marco("bench head --rounds 0").code, 2);
}

TEST_F(MarcoCli, BenchFollowRuns)
{
    const CliRun r = marco("bench follow");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("pure_pursuit        700      yes"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("control_points"), std::string::npos) << r.out;
}

TEST_F(MarcoCli, RunsAMissionAndExitsByItsOutcome)
{
    const auto mission = [&](const std::string& name, const std::string& extra)
    {
        std::ofstream(tmp(name)) << "[mission]\nmap = " << kOffice
                                 << "\nstart = 1000 1000 45\ngoals = 7400 5400\n"
                                 << "speed_mmps = 700\nreport = " << tmp(name + ".json")
                                 << "\nimage = " << tmp(name + ".png") << "\n"
                                 << extra;
        return tmp(name);
    };
    const CliRun done =
        marco("run " + mission("done.ini", "rawlog = " + tmp("done.rawlog") + "\n"));
    EXPECT_EQ(done.code, 0) << done.out << done.err;
    EXPECT_NE(done.out.find("reached 1 goal(s)"), std::string::npos) << done.out;
    const auto report = nlohmann::json::parse(slurp(tmp("done.ini.json")));
    EXPECT_TRUE(report["reached"].get<bool>());
    EXPECT_EQ(report["collisions"].get<int>(), 0);
    EXPECT_TRUE(fs::exists(tmp("done.ini.png")) && fs::exists(tmp("done.ini.tiff")));
    const CliRun replay = marco("replay --speed 0 " + tmp("done.rawlog"));
    EXPECT_EQ(replay.code, 0) << replay.err;

    const CliRun late = marco("run " + mission("late.ini", "time_limit_s = 2\n"));
    EXPECT_EQ(late.code, 4) << "not done: " << late.out << late.err;
    EXPECT_NE(late.out.find("not reached in the time limit"), std::string::npos) << late.out;
    EXPECT_FALSE(nlohmann::json::parse(slurp(tmp("late.ini.json")))["reached"].get<bool>());

    const CliRun bad =
        marco("run " + mission("bad.ini", "[behaviour.avoid_collision]\nturn_gain = 11\n"));
    EXPECT_EQ(bad.code, 2) << bad.out << bad.err;
    EXPECT_NE(bad.err.find("bad.ini:9: [behaviour.avoid_collision] turn_gain"), std::string::npos)
        << bad.err;
    EXPECT_NE(bad.err.find("4 to 10"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(tmp("bad.ini.json"))) << "nothing run, nothing written";
}

TEST_F(MarcoCli, RunsAMissionOnARobotOverThePioneerProtocol)
{
    // marco-sim serves the robot on loopback (and stops by itself); the mission puts it at its
    // start (marco-sim's own is 1000 1000 90) and drives it for 2 s of the robot's clock with
    // constant velocity, measured on its true pose
    const std::string sim = std::string(MARCO_SIM_BIN) + " --map " + kOffice +
                            " --port 28141 --duration 15 >" + tmp("sim.txt") + " 2>&1 &";
    ASSERT_EQ(std::system(sim.c_str()), 0);
    std::ofstream(tmp("tcp.ini"))
        << "[mission]\nmap = " << kOffice << "\nrobot = tcp://127.0.0.1:28141\n"
        << "start = 1000 1000 0\nbehaviours = constant_velocity\ntime_limit_s = 2\n"
        << "report = " << tmp("tcp.json") << "\n[behaviour.constant_velocity]\nspeed_mmps = 200\n";
    const CliRun r = marco("run " + tmp("tcp.ini"));
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("connected to MARCO"), std::string::npos) << r.out;
    const auto report = nlohmann::json::parse(slurp(tmp("tcp.json")));
    EXPECT_EQ(report["poses"], "ground_truth");
    EXPECT_NEAR(report["trajectory"][0][1].get<double>(), 1000, 20) << "from the start asked for";
    EXPECT_NEAR(report["trajectory"][0][3].get<double>(), 0, 1.5) << "facing the way asked for";
    const double x = report["final_pose"][0].get<double>();
    EXPECT_GT(x, 1150) << "it drove on: 200 mm/s for 2 s of the robot's clock from x = 1000 mm";
    EXPECT_LT(x, 1450);
    EXPECT_NEAR(report["final_pose"][1].get<double>(), 1000, 30);
}

TEST_F(MarcoCli, RunsAMissionOnARecordingUntilItEnds)
{
    ASSERT_EQ(marco("record --robot sim:" + kOffice + " --out " + tmp("r.rawlog") +
                    " --duration 3 --velocity 200")
                  .code,
              0);
    std::ofstream(tmp("replay.ini"))
        << "[mission]\nmap = " << kOffice << "\nrobot = rawlog:" << tmp("r.rawlog")
        << "\nbehaviours = keep_off\ntime_limit_s = 60\n";
    const CliRun r = marco("run " + tmp("replay.ini"));
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    // 2.99 s recorded: from the first sonar firing, 10 ms in, to the last odometry at 3 s
    EXPECT_NE(r.out.find("the rawlog ended at 3 s"), std::string::npos) << r.out;
}

// An installed marco-sim finds its data under the prefix it is installed in
// (<prefix>/share/marco/maps), not in the source tree it was built from; built, it uses the
// source tree's.
TEST_F(MarcoCli, AnInstalledSimulatorFindsTheMapsOfItsPrefix)
{
    const fs::path prefix = dir / "prefix";
    fs::create_directories(prefix / "bin");
    fs::create_directories(prefix / "share" / "marco" / "maps");
    fs::copy_file(MARCO_SIM_BIN, prefix / "bin" / "marco-sim");
    fs::copy(fs::path(kMaps) / "office", prefix / "share" / "marco" / "maps" / "office",
             fs::copy_options::recursive);
    const std::string args = " --port 28151 --speed 100 --duration 0.05";
    CliRun r = run((prefix / "bin" / "marco-sim").string(), args);
    EXPECT_EQ(r.code, 0) << r.err;
    const std::string installed =
        (prefix / "share" / "marco" / "maps" / "office" / "office.map").string();
    EXPECT_NE(r.out.find("simulating " + installed), std::string::npos) << r.out;
    r = run((prefix / "bin" / "marco-sim").string(), "--help");
    EXPECT_NE(r.out.find("(default: the bundled office,"), std::string::npos) << r.out;
    // built: the source tree's map
    r = marcoSim(args);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("simulating " + fs::path(kOffice).lexically_normal().string()),
              std::string::npos)
        << r.out;
}

TEST_F(MarcoCli, CameraWritesFramesAndRefusesBadSources)
{
    const std::string marcoNoDisplay = std::string("env -u DISPLAY ") + MARCO_BIN;
    const std::string video = std::string(MARCO_MRPT_DATASETS_DIR) + "/dummy_video.avi";
    CliRun r = run(marcoNoDisplay, "camera " + video + " --frames 3 --fps 20 --out " + tmp("v"));
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* f : {"frame_0000.png", "frame_0001.png", "frame_0002.png"})
    {
        const cv::Mat m = cv::imread((dir / "v" / f).string());
        EXPECT_EQ(m.cols, 320) << f;
        EXPECT_NE(r.out.find(std::string("wrote ") + tmp("v") + "/" + f), std::string::npos);
    }
    EXPECT_FALSE(fs::exists(dir / "v" / "frame_0003.png"));

    r = run(marcoNoDisplay, "camera sim --frames 1 --segmented --tilt -20 --out " + tmp("s"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(cv::imread(tmp("s/frame_0000.png")).cols, 640);
    EXPECT_EQ(cv::imread(tmp("s/segmented_0000.png")).rows, 480);
    EXPECT_NE(r.out.find("floor_colour"), std::string::npos) << r.out;

    for (const std::string& bad :
         {std::string("camera cam:0 --frames 1 --out ") + tmp("x"),
          "camera file:/no/such.avi --frames 1 --out " + tmp("x"),
          "camera dir:/no/such --frames 1 --out " + tmp("x"),
          "camera " + video + " --frames 1 --fps 90 --out " + tmp("x"),
          "camera " + video + " --frames 1 --map " + kOffice + " --out " + tmp("x")})
    {
        r = marco(bad);
        EXPECT_EQ(r.code, 2) << bad << "\n" << r.err;
        EXPECT_FALSE(r.err.empty()) << bad;
    }
    EXPECT_NE(marco("camera cam:0 --frames 1 --out " + tmp("x")).err.find("accepted forms"),
              std::string::npos);
    EXPECT_NE(
        marco("camera file:/no/such.avi --frames 1 --out " + tmp("x")).err.find("/no/such.avi"),
        std::string::npos);
}
