// SPDX-License-Identifier: BSD-3-Clause
// What a new user meets at the command line: missions that must not lie or destroy, INI rules,
// progress on the terminal, `marco replay` on any rawlog, exit codes, help and wording.
#include "CliTest.h"
#include "TerminalProgress.h"

#include <gtest/gtest.h>
#include <marco/core/TextParse.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace marco::clitest;

namespace
{

std::size_t count(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
    {
        ++n;
    }
    return n;
}

/** A stream buffer that keeps what is written and counts flushes (sync calls). */
class CountingBuffer : public std::stringbuf
{
public:
    int flushes{0};

protected:
    int sync() override
    {
        ++flushes;
        return std::stringbuf::sync();
    }
};

class CliUx : public CliTest
{
protected:
    /** A mission file with the given [mission] lines (the office map, a sim robot). */
    std::string mission(const std::string& name, const std::string& lines) const
    {
        std::ofstream(tmp(name)) << "[mission]\nmap = " << kOffice << "\n" << lines;
        return tmp(name);
    }

    /** Odometry at 10 Hz for `seconds` along x at 0.5 m/s, after one record stamped
     *  `years_before` years before the rest (MRPT's test_rtk_path.rawlog has such a one). */
    std::string gapRawlog(const std::string& name, double seconds, double years_before) const
    {
        mrpt::io::CFileGZOutputStream f(tmp(name));
        auto arch = mrpt::serialization::archiveFrom(f);
        const double t0 = 1.6e9;  // 2020-09-13
        const auto odometry = [&](double t, double x)
        {
            auto o = mrpt::obs::CObservationOdometry::Create();
            o->sensorLabel = "ODOMETRY";
            o->timestamp = mrpt::Clock::fromDouble(t);
            o->odometry = mrpt::poses::CPose2D(x, 0, 0);
            arch << *o;
        };
        odometry(t0 - years_before * 365.25 * 86400, 0);
        for (int i = 0; i <= static_cast<int>(seconds * 10); ++i)
        {
            odometry(t0 + i * 0.1, i * 0.05);
        }
        return tmp(name);
    }
};
}  // namespace

// ---- missions that lie or destroy ----

TEST_F(CliUx, AnOutputThatIsAnInputIsRefusedBeforeTheRunAndTheInputSurvives)
{
    const std::string text =
        "[mission]\nmap = " + kOffice + "\ngoals = 2000 1000\ntime_limit_s = 5\n";
    fs::create_directories(dir / "sub");
    std::ofstream(tmp("m.ini")) << text << "report = m.ini\n";  // relative to the working directory
    fs::create_symlink(tmp("m.ini"), tmp("link.ini"));
    std::ofstream(tmp("act.lua")) << "wait(1)\n";
    for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
             {"report", tmp("m.ini")},
             {"report", tmp("sub/../m.ini")},
             {"rawlog", tmp("link.ini")},
             {"report", kOffice},
             {"rawlog", tmp("act.lua")},
         })
    {
        const std::string body =
            text + "activity = " + tmp("act.lua") + "\n" + key + " = " + value + "\n";
        std::ofstream(tmp("m.ini")) << body;
        const CliRun r = marco("run " + tmp("m.ini"));
        EXPECT_EQ(r.code, 2) << key << " = " << value << "\n" << r.out << r.err;
        EXPECT_NE(r.err.find("m.ini:6: [mission] " + key + ": '" + value + "' is the"),
                  std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("writing it would destroy it"), std::string::npos) << r.err;
        EXPECT_EQ(slurp(tmp("m.ini")), body) << "the mission file is intact";
        EXPECT_TRUE(r.out.empty()) << "nothing ran: " << r.out;
    }
    // the working directory's spelling: ./m.ini from the mission's folder
    std::ofstream(tmp("m.ini")) << text << "report = ./m.ini\n";
    const CliRun r = run("cd " + dir.string() + " && " MARCO_BIN, "run m.ini");
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_EQ(slurp(tmp("m.ini")), text + "report = ./m.ini\n");
}

TEST_F(CliUx, TheImagesOtherFormatAndTheMapsCompanionFilesAreInputsToo)
{
    // a ROS map whose image is room.png: image = room.tiff would write room.png as well
    fs::copy_file(kMaps + "/ros/two_rooms.pgm", tmp("room.png"));
    std::ofstream(tmp("room.yaml"))
        << "image: room.png\nresolution: 0.05\norigin: [-0.5, -0.5, 0.0]\n"
        << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    const auto before = slurp(tmp("room.png"));
    std::ofstream(tmp("ros.ini"))
        << "[mission]\nmap = room.yaml\nstart = 500 500 0\ntime_limit_s = 1\n"
        << "image = " << tmp("room.tiff") << "\n";
    CliRun r = marco("run " + tmp("ros.ini"));
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("[mission] image: '" + tmp("room.png") + "' is the map's image"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(slurp(tmp("room.png")), before);

    // a thesis map's objects are not to be written over
    fs::copy(kMaps + "/office", dir / "office", fs::copy_options::recursive);
    std::ofstream(tmp("obj.ini"))
        << "[mission]\nmap = office/office.map\ntime_limit_s = 1\nreport = "
        << tmp("office/objects/001.dat") << "\n";
    r = marco("run " + tmp("obj.ini"));
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("is in the map's objects folder"), std::string::npos) << r.err;

    // two outputs in one file: the report and the rawlog
    r = marco("run " + mission("two.ini", "time_limit_s = 1\nreport = " + tmp("o.x") +
                                              "\nrawlog = " + tmp("o.x") + "\n"));
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("[mission] rawlog: '" + tmp("o.x") + "' is also the report"),
              std::string::npos)
        << r.err;
}

TEST_F(CliUx, AFolderAsAnOutputIsRefusedBeforeTheRun)
{
    fs::create_directories(dir / "out");
    for (const std::string key : {"report", "rawlog", "image"})
    {
        const std::string value = key == "image" ? tmp("out") + "/" : tmp("out");
        const CliRun r =
            marco("run " + mission("f.ini", "goals = 2000 1000\n" + key + " = " + value + "\n"));
        EXPECT_EQ(r.code, 2) << key << ": " << r.out << r.err;
        EXPECT_NE(r.err.find("f.ini:4: [mission] " + key + ": '" + value + "'"), std::string::npos)
            << r.err;
        EXPECT_EQ(r.out.find("reached"), std::string::npos) << "refused before the run: " << r.out;
    }
}

TEST_F(CliUx, UnknownAndDuplicateKeysInAMissionAreErrorsNamingTheKeyMeant)
{
    CliRun r = marco("run " + mission("goal.ini", "goal = 2000 1000\n"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err, tmp("goal.ini") + ":3: [mission] unknown key 'goal'; did you mean 'goals'?\n");
    r = marco("run " + mission("speed.ini", "goals = 2000 1000\nspeed = 500\n"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err,
              tmp("speed.ini") + ":4: [mission] unknown key 'speed'; did you mean 'speed_mmps'?\n");
    r = marco("run " +
              mission("dup.ini", "goals = 2000 1000\ntime_limit_s = 5\ngoals = 3000 1000\n"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err, tmp("dup.ini") +
                         ":5: [mission] duplicate key 'goals' (also on line 3): give it once\n");
    r = marco("run " + mission("sec.ini", "time_limit_s = 1\n[smoothng]\ncorner_radius_mm = 5\n"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err,
              tmp("sec.ini") + ":4: unknown section [smoothng]; did you mean [smoothing]?\n");
}

TEST_F(CliUx, TheSameRulesForEveryToolsConfigFile)
{
    std::ofstream(tmp("typo.ini")) << "[roadmap]\nnodse = 100\n";
    CliRun r = marco("plan " + kOffice + " --goal 7000,5000 --config " + tmp("typo.ini"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err,
              tmp("typo.ini") + ":2: [roadmap] unknown key 'nodse'; did you mean 'nodes'?\n");
    std::ofstream(tmp("dup.ini")) << "[raster]\nmargin_mm = 100\n\n[raster]\nmargin_mm = 200\n";
    r = marco("plan " + kOffice + " --goal 7000,5000 --config " + tmp("dup.ini"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err, tmp("dup.ini") +
                         ":5: [raster] duplicate key 'margin_mm' (also on line 2): give it once\n");
    std::ofstream(tmp("sec.ini")) << "[serch]\nnodes = 10\n";
    r = marco("plan " + kOffice + " --goal 7000,5000 --config " + tmp("sec.ini"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err, tmp("sec.ini") + ":1: unknown section [serch]; did you mean [search]?\n");
    std::ofstream(tmp("other.ini")) << "[someone_else]\nx = 1\n[search]\n";
    r = marco("plan " + kOffice + " --goal 7000,5000 --config " + tmp("other.ini"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, tmp("other.ini") + ":1: warning: unknown section [someone_else] is ignored\n");
    // and for the other tools' --config: a misspelt section is an error there too
    std::ofstream(tmp("simm.ini")) << "[simm]\nsonar_noise_mm = 5\n";
    r = marco("record --robot sim:" + kOffice + " --out " + tmp("r.rawlog") +
              " --duration 1 --config " + tmp("simm.ini"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err, tmp("simm.ini") + ":1: unknown section [simm]; did you mean [sim]?\n");
    EXPECT_FALSE(std::filesystem::exists(tmp("r.rawlog"))) << "refused before recording";
    r = marcoSim("--map " + kOffice + " --duration 0 --config " + tmp("simm.ini"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err, tmp("simm.ini") + ":1: unknown section [simm]; did you mean [sim]?\n");
    std::ofstream(tmp("smothing.ini")) << "[smothing]\nshorten = false\n";
    r = marco("bench plan --maps office --seeds 1 --config " + tmp("smothing.ini"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err,
              tmp("smothing.ini") + ":1: unknown section [smothing]; did you mean [smoothing]?\n");
    // the generated files pass their own rules
    for (const char* f : {"map.ini", "planner.ini"})
    {
        r = marco("plan " + kOffice + " --goal 7000,5000 --config " MARCO_MAPS_DIR "/../config/" +
                  f);
        EXPECT_EQ(r.code, 0) << f << ": " << r.err;
        EXPECT_TRUE(r.err.empty()) << f << ": " << r.err;
    }
}

// ---- progress ----

TEST(TerminalProgress, OffATerminalALineASecondAtMost)
{
    std::ostringstream err;
    double now = 100;
    {
        marco::cli::TerminalProgress p(err, /*terminal=*/false, /*quiet=*/false,
                                       [&] { return now; });
        p.report("replay", 0.0);
        for (int i = 1; i <= 10; ++i)  // 10 reports over 2.5 s
        {
            now += 0.25;
            p.report("replay", i / 10.0);
        }
    }
    EXPECT_EQ(err.str(), "replay: 40%\nreplay: 80%\n") << "one a second, the first after a second";
}

TEST(TerminalProgress, OnATerminalABarRedrawnInPlaceAndTakenAwayAtTheEnd)
{
    std::ostringstream err;
    double now = 0;
    {
        marco::cli::TerminalProgress p(err, /*terminal=*/true, /*quiet=*/false,
                                       [&] { return now; });
        p.report("mission", 0.5);
        p.report("mission", 0.6);  // at the same instant: not drawn (rate limit)
        now = 0.2;
        p.report("mission", 0.7);
        p.report("mission: goal 2 of 2", 0.7);  // a new stage shows at once
    }
    const std::string s = err.str();
    EXPECT_EQ(count(s, "\r\033[K"), 4u) << "three bars and the clearing: " << s;
    EXPECT_NE(s.find("mission [###############...............] 50%"), std::string::npos) << s;
    EXPECT_EQ(s.find("60%"), std::string::npos) << s;
    EXPECT_NE(s.find("mission: goal 2 of 2 ["), std::string::npos) << s;
    EXPECT_EQ(s.substr(s.size() - 4), "\r\033[K") << "the bar is taken away";
}

TEST(TerminalProgress, QuietShowsNothing)
{
    std::ostringstream err;
    {
        marco::cli::TerminalProgress p(err, true, /*quiet=*/true, [] { return 0.0; });
        p.report("replay", 0.5);
        p.sink().report("replay", 1.0);
    }
    EXPECT_TRUE(err.str().empty());
}

TEST(TerminalProgress, EachOutputLineIsFlushedAsItHappensAndTheBarKeptOffIt)
{
    CountingBuffer outBuffer;
    std::ostream out(&outBuffer);
    std::ostringstream err;
    double now = 0;
    marco::cli::TerminalProgress p(err, true, false, [&] { return now; });
    p.report("mission", 0.1);
    p.line(out, "reached goal 1 at 3.2 s");
    EXPECT_EQ(outBuffer.str(), "reached goal 1 at 3.2 s\n");
    EXPECT_EQ(outBuffer.flushes, 1) << "a pipe sees the line now, not at the end";
    p.line(out, "reached goal 2 at 6.0 s");
    EXPECT_EQ(outBuffer.flushes, 2);
    // cleared before each line, drawn again after it
    EXPECT_EQ(count(err.str(), "mission ["), 3u) << err.str();
    p.finish();
    EXPECT_EQ(err.str().substr(err.str().size() - 4), "\r\033[K");
}

TEST_F(CliUx, MissionLinesReachAFileAsTheyHappen)
{
    // the mission is killed part way, when its rawlog outgrows a file size limit (SIGXFSZ, at
    // about 11 s of its 26): 'reached goal 1' (at 4 s) is in the output file only if the line
    // was flushed when it happened, not kept for the end
    const std::string m = mission(
        "live.ini",
        "start = 1000 1000 0\ngoals = 2000 1000; 7000 5000\nrawlog = " + tmp("live.rawlog") + "\n");
    const CliRun r = run("ulimit -c 0; ulimit -f 150; " MARCO_BIN, "run " + m);
    EXPECT_NE(r.code, 0) << "killed by the limit: " << r.out << r.err;
    EXPECT_EQ(r.out.find("reached 2 goal(s)"), std::string::npos)
        << "killed before the end: " << r.out;
    EXPECT_NE(r.out.find("\nreached goal 1 at "), std::string::npos)
        << r.out;  // (after "localisation on: ...")
}

// ---- replay ----

TEST_F(CliUx, ReplayIsAsFastAsPossibleAndSkipsYearsOfSilence)
{
    // test_rtk_path.rawlog: a comment stamped 3 years after its GPS records, first in the file
    const std::string rtk = MARCO_MRPT_DATASETS_DIR "/test_rtk_path.rawlog";
    ASSERT_TRUE(fs::exists(rtk)) << "mrpt-common's datasets";
    CliRun r = marco("replay --quiet " + rtk);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: " + rtk +
                         ": nothing recorded for 2.8 years between 2008-11-09 10:10:31.200 and "
                         "2011-08-28 13:56:38.988 UTC; played as 5 s (--max-gap)\n"),
              std::string::npos)
        << r.err;
    EXPECT_NE(
        r.out.find(
            "692 records, 88314443.99 s (2008-11-09 10:09:15.000 to 2011-08-28 13:56:38.988 UTC), "
            "played as 81.2 s"),
        std::string::npos)
        << r.out;
    // rawlog-edit: GPS_RTK_FRONT_L / 307 / 4.016 / 76.200, GPS_RTK_REAR / 77 / 1.000 / 76.000
    EXPECT_NE(r.out.find("GPS_RTK_FRONT_L  CObservationGPS"), std::string::npos) << r.out;
    std::istringstream lines(r.out);
    std::string line;
    int sensors = 0;
    while (std::getline(lines, line))
    {
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string x; words >> x;)
        {
            w.push_back(x);
        }
        if (w.size() == 9 && w[0] == "GPS_RTK_FRONT_L")
        {
            ++sensors;
            EXPECT_EQ(w[2], "307");
            EXPECT_EQ(w[7], "76.2");
            EXPECT_EQ(w[8], "4.016");
        }
        if (w.size() == 9 && w[0] == "GPS_RTK_REAR")
        {
            ++sensors;
            EXPECT_EQ(w[2], "77");
            EXPECT_EQ(w[8], "1");
        }
    }
    EXPECT_EQ(sensors, 2) << r.out;

    // our own: a record 3 years early, then 2 s of odometry; --max-gap sets how long it plays
    const std::string log = gapRawlog("gap.rawlog", 2, 3);
    r = marco("replay " + log + " --max-gap 0.5");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(
        r.out.find(
            "22 records, 94672802 s (2017-09-13 18:26:40.000 to 2020-09-13 12:26:42.000 UTC)"),
        std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("UTC), played as 2.5 s\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ODOMETRY  CObservationOdometry      22"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("odometry: 1 m travelled, ending at (1000, 0) mm"), std::string::npos)
        << r.out;
    EXPECT_EQ(marco("replay " + log + " --max-gap 0").code, 2);
    EXPECT_EQ(marco("replay " + log + " --speed -1").code, 2);
}

TEST_F(CliUx, ReplayDrawsTheTrajectoryOnTheMapOrOnABlankCanvas)
{
    const std::string log = gapRawlog("walk.rawlog", 4, 0.001);
    CliRun r = marco("replay --quiet " + log + " --image " + tmp("blank.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    const cv::Mat blank = cv::imread(tmp("blank.png"));
    ASSERT_FALSE(blank.empty());
    EXPECT_GE(blank.cols, 800);
    r = marco("replay --quiet " + log + " --image " + tmp("office.png") + " --map " + kOffice);
    ASSERT_EQ(r.code, 0) << r.err;
    const cv::Mat office = cv::imread(tmp("office.png"));
    ASSERT_FALSE(office.empty());
    // the trajectory (red) is on it
    int red = 0;
    for (int y = 0; y < office.rows; ++y)
    {
        for (int x = 0; x < office.cols; ++x)
        {
            const auto& c = office.at<cv::Vec3b>(y, x);
            red += c[2] > 180 && c[1] < 60 && c[0] < 60;
        }
    }
    EXPECT_GT(red, 100);
    // refused before reading anything, in our words
    r = marco("replay " + log + " --image " + tmp("t.xyz"));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err,
              "--image '" + tmp("t.xyz") +
                  "': cannot write a '.xyz' image: use .png, .jpg, .jpeg, .bmp, .tif or .tiff\n");
    EXPECT_EQ(
        marco("replay " + log + " --image " + log + ".png --map " + kOffice + ".nowhere").code, 2);
    r = marco("replay " MARCO_MRPT_DATASETS_DIR "/test_rtk_path.rawlog --quiet --image " +
              tmp("gps.png"));
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.err.find("has no odometry: no trajectory to draw"), std::string::npos) << r.err;
}

// ---- exit codes ----

TEST_F(CliUx, ExitCodesSayWhoseFaultItIs)
{
    // a goal off the map is bad input, not "no path"
    CliRun r = marco("plan " + kOffice + " --goal 1e300,1e300");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.err.find("--goal ("), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("mm is off the map (x -500 to 8500 mm, y -500 to 6500 mm)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(marco("plan " + kOffice + " --goal 7000,5000 --start 90000,1000").code, 2);
    r = marco("run " + mission("off.ini", "goals = 2000 1000; 50000 1000\n"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.err.find("off.ini:3: [mission] goals: goal 2 (50000, 1000) mm is off the map"),
              std::string::npos)
        << r.err;
    // an image format we cannot write: refused before planning
    r = marco("plan " + kOffice + " --goal 7000,5000 --image " + tmp("plan.gif"));
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.out.empty()) << "nothing planned: " << r.out;
    EXPECT_NE(r.err.find("cannot write a '.gif' image: use .png, .jpg, .jpeg, .bmp, .tif or .tiff"),
              std::string::npos)
        << r.err;
    r = marco("map render " + kOffice + " --out " + tmp("map.gif"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.err,
              "--out '" + tmp("map.gif") +
                  "': cannot write a '.gif' image: use .png, .jpg, .jpeg, .bmp, .tif or .tiff\n");
    // an image map drawn over itself
    fs::copy_file(kMaps + "/ros/two_rooms.pgm", tmp("room.png"));
    const std::string before = slurp(tmp("room.png"));
    r = marco("map render " + tmp("room.png") + " --out " + dir.string() + "/./room.png");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.err.find("is an input: writing it would destroy it"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(tmp("room.png")), before);
}

TEST_F(CliUx, ARobotThatCannotBeConnectedIsAFailureNamingItsAddress)
{
    // a port nobody listens on (marco-sim's tests use 28185 and up)
    const CliRun r =
        marco("run " + mission("tcp.ini", "robot = tcp://127.0.0.1:9\nstart = 1000 1000 0\n"));
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("could not connect to the robot at tcp://127.0.0.1:9"), std::string::npos)
        << r.err;
}

// ---- wording and help ----

TEST_F(CliUx, NoDeviationWithoutGoals)
{
    CliRun r =
        marco("run " + mission("wander.ini", "time_limit_s = 2\nbehaviours = avoid_collision\n"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.find("deviation"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("clearance min"), std::string::npos) << r.out;
    r = marco("run " + mission("go.ini", "goals = 2000 1000\n"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("deviation max"), std::string::npos) << r.out;
}

TEST_F(CliUx, HelpListsRequiredFirstHidesIgnoreRestAndStatesDefaults)
{
    for (const std::string sub :
         {"map info", "map check", "map render", "map convert", "plan", "run", "record", "replay",
          "config write", "bench map", "bench plan", "bench sim", "bench follow", "bench render",
          "bench localize", "localize", "map build"})
    {
        const CliRun r = marco(sub + " --help");
        EXPECT_EQ(r.code, 0) << sub;
        EXPECT_EQ(r.out.rfind("usage: marco " + sub, 0), 0u) << r.out;
        EXPECT_EQ(r.out.find("ignore_rest"), std::string::npos) << sub << ":\n" << r.out;
        const auto required = r.out.find("\nRequired:\n"), options = r.out.find("\nOptions:\n"),
                   help = r.out.find("\nHelp:\n");
        EXPECT_NE(help, std::string::npos) << r.out;
        if (required != std::string::npos && options != std::string::npos)
        {
            EXPECT_LT(required, options) << r.out;
        }
    }
    const CliRun plan = marco("plan --help");
    EXPECT_EQ(plan.out.rfind("usage: marco plan WORLD --goal X,Y|NAME [options]\n", 0), 0u)
        << plan.out;
    EXPECT_NE(plan.out.find("  --seed N\n      Random seed of the roadmap (default 1)\n"),
              std::string::npos)
        << plan.out;
    EXPECT_NE(
        plan.out.find("mm (default 10; vector maps over 4 million cells get a\n      coarser whole "
                      "multiple; grid maps keep their own cell size unless this is given)"),
        std::string::npos)
        << plan.out;
    EXPECT_NE(plan.out.find("  -q, --quiet\n"), std::string::npos) << plan.out;
    const CliRun run = marco("run --help");
    EXPECT_NE(run.out.find("(default: the mission's seed =, else 1)"), std::string::npos)
        << run.out;
    const CliRun replay = marco("replay --help");
    EXPECT_NE(replay.out.find("(default 0: as fast as possible)"), std::string::npos) << replay.out;
    EXPECT_NE(replay.out.find("(default 5)"), std::string::npos) << replay.out;
    // marco-sim's help is laid out the same, and a bad argument answered the same way
    const CliRun sim = marcoSim("--help");
    EXPECT_EQ(sim.code, 0);
    EXPECT_EQ(sim.out.rfind("usage: marco-sim [options]\n", 0), 0u) << sim.out;
    EXPECT_EQ(sim.out.find("ignore_rest"), std::string::npos) << sim.out;
    EXPECT_NE(sim.out.find("  -p, --port PORT\n      TCP port of the first robot (default 8101)\n"),
              std::string::npos)
        << sim.out;
    EXPECT_NE(sim.out.find("(default: the bundled office,"), std::string::npos) << sim.out;
    EXPECT_NE(sim.out.find("\nHelp:\n"), std::string::npos) << sim.out;
    const CliRun bogus = marcoSim("--bogus");
    EXPECT_EQ(bogus.code, 2);
    EXPECT_NE(bogus.err.find("Try 'marco-sim --help'."), std::string::npos) << bogus.err;
}

TEST(Readme, DefinesTheReportsFields)
{
    const std::string readme = slurp(MARCO_README);
    EXPECT_NE(readme.find("`min_clearance_mm`:"), std::string::npos)
        << "what the clearance measures";
}
