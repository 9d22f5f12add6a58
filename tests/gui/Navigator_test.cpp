// SPDX-License-Identifier: BSD-3-Clause
// The real marco-navigator in a real X server, driven through its own window with synthesized
// keys and clicks: a map loaded with its shortcut, the simulator connected, the robot driven
// and the head panned with the arrows, a goal clicked, the path followed to it and the picture
// saved; a rawlog replayed, paused and played again with the replay bar. The screenshots are kept
// in the test's folder under the build tree.
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "GuiTest.h"

using namespace marco::guitest;

namespace
{
double poseX(const Json& p)
{
    return p.contains("robot") ? p["robot"][0].get<double>() : 0.0;
}
double poseY(const Json& p)
{
    return p.contains("robot") ? p["robot"][1].get<double>() : 0.0;
}
/** "X Y" of the middle of a rectangle of the probe's, for xdotool. */
std::string centre(const Json& r)
{
    return std::to_string(r["x"].get<int>() + r["w"].get<int>() / 2) + " " +
           std::to_string(r["y"].get<int>() + r["h"].get<int>() / 2);
}
/** s played, from the replay bar's "12.3 / 45.6 s". */
double replayTimeSeconds(const Json& p)
{
    return std::stod(p["replay"]["time"].get<std::string>());
}
/** How far the robot is from where it was in `from`, m. */
double moved(const Json& from, const Json& p)
{
    return std::hypot(poseX(p) - poseX(from), poseY(p) - poseY(from));
}
}  // namespace

class Navigator : public GuiTest
{
};

TEST_F(Navigator, LoadsAMapWithItsShortcutConnectsAndDrivesTheRobotAndTheHead)
{
    startApp("");
    Json p = probe();
    EXPECT_EQ(p["title"], "MARCO Navigator");

    // Ctrl+M: the file dialog; the map's path typed into it
    ASSERT_EQ(xdo("key ctrl+m"), 0);
    answerFileChooser(Chooser::Open, "Load map", kOffice);
    p = waitFor([](const Json& j) { return j["title"] == "MARCO Navigator - office.map"; });
    ASSERT_EQ(p["title"], "MARCO Navigator - office.map") << p.dump(1);
    screenshot("1_map_loaded");

    // Ctrl+1: the robot (the simulator in the window's process)
    ASSERT_EQ(xdo("key ctrl+1"), 0);
    p = waitFor([](const Json& j) { return j["menu"]["robot"] == true && j.contains("robot"); });
    ASSERT_TRUE(p["menu"]["robot"].get<bool>()) << p.dump(1);
    EXPECT_FALSE(p["menu"]["load_map_enabled"].get<bool>()) << "no map operations while connected";
    const std::string before = text(p, "pose");
    const Json start = p;

    // Up held: the robot drives forward, the arrow is lit, and the readout changes
    ASSERT_EQ(xdo("keydown Up"), 0);
    const Json moving = waitFor([&](const Json& j) { return moved(start, j) > 0.1; }, 20);
    EXPECT_TRUE(moving["arrows"]["arrow_up"].get<bool>()) << moving.dump(1);
    ASSERT_EQ(xdo("keyup Up"), 0);
    EXPECT_GT(moved(start, moving), 0.1);
    p = waitFor([&](const Json& j) { return !j["arrows"]["arrow_up"].get<bool>(); }, 10);
    EXPECT_NE(text(p, "pose"), before) << "the pose readout follows the robot";
    screenshot("2_driven");

    // the toggle key: the keys drive the head; Right pans it clockwise
    ASSERT_EQ(xdo("key Tab"), 0);
    p = waitFor([](const Json& j)
                { return text(j, "keys_target").find("pan-tilt") != std::string::npos; },
                10);
    ASSERT_NE(text(p, "keys_target").find("pan-tilt"), std::string::npos) << p.dump(1);
    const std::string pan0 = text(p, "pan");
    ASSERT_EQ(xdo("keydown Right"), 0);
    p = waitFor([&](const Json& j) { return text(j, "pan").find("Pan: -") == 0; }, 20);
    ASSERT_EQ(xdo("keyup Right"), 0);
    EXPECT_EQ(text(p, "pan").find("Pan: -"), 0u) << "panned right (clockwise): " << text(p, "pan");
    EXPECT_NE(text(p, "pan"), pan0);
    screenshot("3_head_panned");
}

TEST_F(Navigator, AClickedGoalIsPlannedFollowedAndItsPictureSaved)
{
    startApp("--map " + kOffice + " --robot sim");
    Json p =
        waitFor([](const Json& j) { return j.contains("robot") && j["menu"]["robot"] == true; });
    ASSERT_TRUE(p.contains("robot")) << p.dump(1);
    const cv::Point2d goal = onScreen(p, 7.4, 5.4);
    ASSERT_EQ(xdo("mousemove " + std::to_string(static_cast<int>(goal.x)) + " " +
                  std::to_string(static_cast<int>(goal.y)) + " click 1"),
              0);
    // planned: "Follow it?" (Follow is the default button)
    p = waitFor([](const Json& j) { return j["stage"] == 2 && j["asking"] == true; }, 60);
    ASSERT_EQ(p["stage"], 2) << p.dump(1);
    screenshot("1_planned");
    focusDialog("Follow the path");
    ASSERT_EQ(xdo("key Return"), 0);
    p = waitFor([](const Json& j) { return j["stage"] == 3; }, 20);
    ASSERT_EQ(p["stage"], 3) << "following: " << p.dump(1);
    // arrived: "Save the image?" Yes, then the file's name
    p = waitFor([](const Json& j) { return said(j, "arrived") && j["asking"] == true; }, 120);
    ASSERT_TRUE(said(p, "arrived")) << p.dump(1);
    screenshot("2_arrived");
    const std::string image = file("navigation.png");
    focusDialog("Arrived");
    ASSERT_EQ(xdo("key Return"), 0);  // Yes
    answerFileChooser(Chooser::Save, "Save the map's image", image);
    p = waitFor([&](const Json& j) { return said(j, "image saved"); }, 20);
    ASSERT_TRUE(said(p, "image saved")) << p.dump(1);
    const cv::Mat saved = cv::imread(image);
    ASSERT_FALSE(saved.empty());
    EXPECT_NEAR(poseX(p), 7.4, 0.2);
    EXPECT_NEAR(poseY(p), 5.4, 0.2);
}

TEST_F(Navigator, TheMapAreaIsThePictureTheCommandLineDrawsOfTheSameView)
{
    startApp("--map " + kOffice);
    Json p = waitFor([](const Json& j) { return j["title"] == "MARCO Navigator - office.map"; });
    ASSERT_EQ(p["title"], "MARCO Navigator - office.map");
    // two probes after the map layer was composed: the window has painted it since
    p = waitFor([](const Json& j) { return j["view"]["compositions"].get<int>() >= 1; });
    const int after = p["probe"].get<int>() + 2;
    p = waitFor([&](const Json& j) { return j["probe"].get<int>() >= after; });
    const cv::Rect area = zone(p, "map");
    const cv::Mat screen = screenshot("window");
    ASSERT_FALSE(screen.empty());
    const cv::Mat shown = screen(area).clone();
    cv::imwrite(file("window_map_area.png"), shown);
    // the same view headless: the map fitted to a picture of the map area's size, no robot in
    // it (its pose far outside the picture)
    const std::string headless = file("headless.png");
    ASSERT_EQ(shell(std::string(MARCO_BIN) + " map render " + kOffice + " --view world --size " +
                    std::to_string(area.width) + "x" + std::to_string(area.height) +
                    " --pose -1000000,-1000000,0 --out " + headless + " >" + file("render.txt") +
                    " 2>&1"),
              0)
        << slurp(file("render.txt"));
    const cv::Mat drawn = cv::imread(headless);
    ASSERT_EQ(drawn.size(), shown.size());
    // the window's only addition is the box saying what the keys drive
    cv::Mat differs;
    cv::absdiff(drawn, shown, differs);
    cv::cvtColor(differs, differs, cv::COLOR_BGR2GRAY);
    const auto& b = p["view"]["mode_box"];
    differs(cv::Rect(b[0].get<int>(), b[1].get<int>(), b[2].get<int>(), b[3].get<int>()) &
            cv::Rect(0, 0, differs.cols, differs.rows)) = 0;
    const double share = cv::countNonZero(differs > 16) / static_cast<double>(differs.total());
    cv::imwrite(file("differences.png"), differs);
    EXPECT_LT(share, 0.001) << "the window and marco map render --view disagree on " << share * 100
                            << " % of the pixels (see " << file("differences.png") << ")";
}

TEST(NavigatorKeys, TheReadmesTableIsTheWindowsOwn)
{
    const std::string out = marco::guitest::slurp(MARCO_README);
    const std::string keys = (std::filesystem::temp_directory_path() / "marco_keys.md").string();
    ASSERT_EQ(shell(std::string(MARCO_NAVIGATOR_BIN) + " --keys >" + keys), 0);
    const std::string table = slurp(keys);
    ASSERT_FALSE(table.empty());
    EXPECT_NE(out.find(table), std::string::npos)
        << "README.md does not hold the table `marco-navigator --keys` prints:\n"
        << table;
}

TEST_F(Navigator, ConnectingWithoutAMapOpensABlankOneTheCameraIsLiveAndThe3DViewDraws)
{
    startApp("--robot sim --camera sim");
    Json p = waitFor(
        [](const Json& j) {
            return j.contains("robot") && text(j, "camera_label").find("FPS") != std::string::npos;
        });
    EXPECT_EQ(p["title"], "MARCO Navigator - blank") << "a blank map to plan on";
    EXPECT_NE(text(p, "camera_label").find("Camera: sim"), std::string::npos)
        << text(p, "camera_label");
    EXPECT_NE(text(p, "segmented_label").find("Segmented: "), std::string::npos);
    const cv::Mat flat = screenshot("1_blank_map_camera");
    const cv::Rect camera = zone(p, "camera");
    cv::Scalar mean, deviation;
    cv::meanStdDev(flat(camera), mean, deviation);
    EXPECT_GT(deviation[0] + deviation[1] + deviation[2], 10.0) << "the camera's pictures show";

    ASSERT_EQ(xdo("key F3"), 0);
    p = waitFor([](const Json& j) { return j["tab"] == "3d"; }, 10);
    ASSERT_EQ(p["tab"], "3d");
    const int after = p["probe"].get<int>() + 3;
    p = waitFor([&](const Json& j) { return j["probe"].get<int>() >= after; });
    const cv::Mat three = screenshot("2_view_3d");
    cv::meanStdDev(three(zone(p, "map")), mean, deviation);
    EXPECT_GT(deviation[0] + deviation[1] + deviation[2], 10.0) << "the 3D view draws something";
    cv::Mat difference;
    cv::absdiff(flat(zone(p, "map")), three(zone(p, "map")), difference);
    EXPECT_GT(cv::mean(difference)[0], 5.0) << "and it is not the 2D map";
}

TEST_F(Navigator, ClosingTheWindowWhileRecordingFinishesTheRawlog)
{
    startApp("--map " + kOffice + " --robot sim");
    waitFor([](const Json& j) { return j.contains("robot"); });
    ASSERT_EQ(xdo("key ctrl+r"), 0);
    const std::string rawlog = file("run.rawlog");
    answerFileChooser(Chooser::Save, "Record rawlog", rawlog);
    Json p = waitFor([](const Json& j) { return j["menu"]["record"] == true; }, 20);
    ASSERT_TRUE(p["menu"]["record"].get<bool>()) << p.dump(1);
    ASSERT_EQ(xdo("keydown Up"), 0);  // something to record
    waitFor([&](const Json& j) { return text(j, "pose").find("y 1000 mm") == std::string::npos; },
            20);
    ASSERT_EQ(xdo("keyup Up"), 0);
    ASSERT_EQ(xdo("key ctrl+q"), 0);
    ASSERT_TRUE(
        waitUntil([&] { return !appRunning() || ::waitpid(app, nullptr, WNOHANG) > 0; }, 30))
        << "the window did not close";
    app = -1;
    // the rawlog is whole: marco reads it to its end
    ASSERT_EQ(shell(std::string(MARCO_BIN) + " replay " + rawlog + " --speed 0 >" +
                    file("replay.txt") + " 2>&1"),
              0)
        << slurp(file("replay.txt"));
    EXPECT_NE(slurp(file("replay.txt")).find("record"), std::string::npos)
        << slurp(file("replay.txt"));
}

TEST_F(Navigator, ALostConnectionStopsTheRobotSaysSoAndOffersToReconnect)
{
    // marco-sim on a free port of the loopback, then gone
    const std::string port = "18" + std::to_string(100 + (::getpid() % 800));
    ASSERT_EQ(shell("sh -c 'echo $$ >" + file("sim.pid") + "; exec " + MARCO_SIM_BIN + " --map " +
                    kOffice + " --port " + port + " --no-ptu --duration 120' >" + file("sim.txt") +
                    " 2>&1 &"),
              0);
    pid_t sim = -1;
    ASSERT_TRUE(waitUntil([&] { return (std::ifstream(file("sim.pid")) >> sim) && sim > 0; }, 10));
    ASSERT_TRUE(
        waitUntil([&] { return slurp(file("sim.txt")).find(port) != std::string::npos; }, 20))
        << slurp(file("sim.txt"));
    startApp("--map " + kOffice + " --robot tcp://127.0.0.1:" + port);
    Json p = waitFor(
        [](const Json& j)
        {
            return j.contains("status") &&
                   j["status"][0].get<std::string>().find("(connected)") != std::string::npos;
        },
        30);
    ASSERT_NE(p["status"][0].get<std::string>().find("(connected)"), std::string::npos)
        << p.dump(1);
    p = waitFor([](const Json& j)
                { return said(j, "odometry set to the simulator's true pose") && poseX(j) > 0.5; },
                20);
    EXPECT_NEAR(poseX(p), 1.0, 0.05) << "the robot on the link is where marco-sim has it: the "
                                        "map's start";
    EXPECT_NEAR(poseY(p), 1.0, 0.05);
    ::kill(sim, SIGKILL);
    ::waitpid(sim, nullptr, 0);
    p = waitFor([](const Json& j) { return said(j, "is lost") && j["asking"] == true; }, 30);
    EXPECT_TRUE(said(p, "is lost: the robot is stopped")) << p.dump(1);
    EXPECT_TRUE(p["asking"].get<bool>()) << "a reconnection is offered";
    focusDialog("Connection lost");
    screenshot("connection_lost");
    EXPECT_TRUE(appRunning()) << "the window goes on";
}

TEST_F(Navigator, AReplayIsPausedAndPlayedWithTheReplayBar)
{
    // a minute of the simulator driving a circle, recorded headlessly
    const std::string rawlog = file("circle.rawlog");
    ASSERT_EQ(shell(std::string(MARCO_BIN) + " record --robot sim --out " + rawlog +
                    " --duration 60 --velocity 100 --turn 10 >" + file("record.txt") + " 2>&1"),
              0)
        << slurp(file("record.txt"));
    startApp("--map " + kOffice + " --robot rawlog:" + rawlog);
    const auto replayTime = [](const Json& j) { return j["replay"]["time"].get<std::string>(); };
    Json p = waitFor([](const Json& j)
                     { return j.contains("replay") && j["replay"]["playing"] == true; });
    ASSERT_TRUE(p.contains("replay")) << p.dump(1);
    EXPECT_TRUE(p["zones"]["replay"]["shown"].get<bool>());
    EXPECT_EQ(p["replay"]["play_label"], "Pause");
    EXPECT_EQ(p["replay"]["speed"], "1x");
    // a minute of states, and the sonars that fired in the 90 ms before the first one
    EXPECT_NE(replayTime(p).find("/ 60.1 s"), std::string::npos) << replayTime(p);
    const std::string started = replayTime(p);
    p = waitFor([&](const Json& j) { return replayTime(j) != started; }, 20);
    ASSERT_NE(replayTime(p), started) << "the time plays on";
    screenshot("1_replaying");

    // Pause clicked: the time stands while the session runs on
    const std::string at = centre(p["replay"]["play_rect"]);
    ASSERT_EQ(xdo("mousemove " + at + " click 1"), 0);
    p = waitFor([](const Json& j) { return j["replay"]["playing"] == false; }, 20);
    ASSERT_FALSE(p["replay"]["playing"].get<bool>()) << p.dump(1);
    EXPECT_EQ(p["replay"]["play_label"], "Play");
    const std::string held = replayTime(p);
    const std::uint64_t pausedAt = p["replay"]["cycle"];
    const Json later = waitFor([&](const Json& j) { return j["replay"]["cycle"] > pausedAt + 20; });
    ASSERT_GT(later["replay"]["cycle"].get<std::uint64_t>(), pausedAt + 20) << later.dump(1);
    EXPECT_EQ(replayTime(later), held) << "paused for 20 cycles";
    EXPECT_EQ(later["robot"], p["robot"]) << "the robot stands where it was";
    screenshot("2_paused");

    // the slider clicked three quarters along: sought there (GTK puts the thumb where the
    // trough is clicked), still paused
    const auto& slider = p["replay"]["seek_rect"];
    ASSERT_EQ(
        xdo("mousemove " + std::to_string(slider["x"].get<int>() + slider["w"].get<int>() * 3 / 4) +
            " " + std::to_string(slider["y"].get<int>() + slider["h"].get<int>() / 2) + " click 1"),
        0);
    p = waitFor([](const Json& j) { return j["replay"]["seek"] > 400; }, 20);
    ASSERT_GT(p["replay"]["seek"].get<int>(), 400) << p.dump(1);
    EXPECT_LT(p["replay"]["seek"].get<int>(), 500);
    p = waitFor([](const Json& j) { return replayTimeSeconds(j) > 40; }, 20);
    EXPECT_GT(replayTimeSeconds(p), 40) << p.dump(1);
    EXPECT_FALSE(p["replay"]["playing"].get<bool>());
    const std::string sought = replayTime(p);

    // Play clicked: it plays on from there
    ASSERT_EQ(xdo("mousemove " + at + " click 1"), 0);
    p = waitFor(
        [&](const Json& j) { return j["replay"]["playing"] == true && replayTime(j) != held; }, 20);
    ASSERT_TRUE(p["replay"]["playing"].get<bool>()) << p.dump(1);
    EXPECT_NE(replayTime(p), held);
    EXPECT_EQ(p["replay"]["play_label"], "Pause");
}
