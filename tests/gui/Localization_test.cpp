// SPDX-License-Identifier: BSD-3-Clause
// The sonar localiser in the window: Localisation > Set pose here, then a drag on the map from
// the robot's place towards its heading starts it there; its particles are drawn round the
// robot and the status bar says "localised"; Localise globally spreads them over the office
// ("lost"); Stop localising takes them away.
#include <opencv2/imgproc.hpp>

#include <string>

#include "GuiTest.h"

using namespace marco::guitest;

namespace
{
std::string at(const cv::Point2d& p)
{
    return std::to_string(static_cast<int>(p.x)) + " " + std::to_string(static_cast<int>(p.y));
}
std::string localizationStatus(const Json& p)
{
    return p.contains("status") && p["status"].size() > 3 ? p["status"][3].get<std::string>()
                                                          : std::string();
}
/** Pixels of the map zone in the particles' colour (cyan: BGR 220, 200, 0). */
int particlePixels(const cv::Mat& screen, const cv::Rect& map)
{
    cv::Mat mask;
    cv::inRange(screen(map & cv::Rect(0, 0, screen.cols, screen.rows)), cv::Scalar(210, 190, 0),
                cv::Scalar(230, 210, 10), mask);
    return cv::countNonZero(mask);
}
}  // namespace

class Localization : public GuiTest
{
};

TEST_F(Localization, SetPoseHereShowsTheParticlesAndLocalisedThenGlobalAndStop)
{
    startApp("--map " + kOffice + " --robot sim");
    Json p =
        waitFor([](const Json& j) { return j.contains("robot") && j["menu"]["robot"] == true; });
    ASSERT_TRUE(p.contains("robot")) << p.dump(1);
    EXPECT_FALSE(p.contains("localization")) << "off until started";
    EXPECT_EQ(localizationStatus(p), "");

    ASSERT_EQ(xdo("key alt+l"), 0);
    ASSERT_EQ(xdo("key s"), 0);  // Set pose here
    p = waitFor([](const Json& j) { return j.value("pose_tool", false); }, 20);
    ASSERT_TRUE(p.value("pose_tool", false)) << p.dump(1);

    // from the robot's start (1000, 1000) mm towards +y, its heading
    const cv::Point2d from = onScreen(p, 1.0, 1.0), to = onScreen(p, 1.0, 1.6);
    ASSERT_EQ(xdo("mousemove " + at(from) + " mousedown 1"), 0);
    ASSERT_EQ(xdo("mousemove " + at((from + to) / 2) + " mousemove " + at(to) + " mouseup 1"), 0);
    p = waitFor([](const Json& j) { return j.contains("localization"); }, 30);
    ASSERT_TRUE(p.contains("localization")) << p.dump(1);
    EXPECT_FALSE(p.value("pose_tool", true)) << "one pose a time";
    const auto& l = p["localization"];
    EXPECT_NEAR(l["estimate"][0].get<double>(), 1.0, 0.1) << l.dump();
    EXPECT_NEAR(l["estimate"][1].get<double>(), 1.0, 0.1) << l.dump();
    EXPECT_NEAR(l["estimate"][2].get<double>(), M_PI / 2, 0.2) << "heading where dragged";
    EXPECT_GT(l["particles_shown"].get<int>(), 100);
    p = waitFor([](const Json& j) { return localizationStatus(j) == "localised"; }, 20);
    EXPECT_EQ(localizationStatus(p), "localised") << p.dump(1);
    const cv::Mat tracking = screenshot("1_set_pose_here");
    EXPECT_GT(particlePixels(tracking, zone(p, "map")), 30) << "the particles round the robot";

    ASSERT_EQ(xdo("key alt+l"), 0);
    ASSERT_EQ(xdo("key g"), 0);  // Localise globally
    p = waitFor([](const Json& j)
                { return j.contains("localization") && j["localization"]["particles"] == 20000; },
                30);
    ASSERT_TRUE(p.contains("localization")) << p.dump(1);
    EXPECT_EQ(localizationStatus(p), "lost") << "spread over the office";
    const cv::Mat global = screenshot("2_global");
    EXPECT_GT(particlePixels(global, zone(p, "map")), 5 * particlePixels(tracking, zone(p, "map")))
        << "all over the office";

    ASSERT_EQ(xdo("key alt+l"), 0);
    ASSERT_EQ(xdo("key t"), 0);  // Stop localising
    p = waitFor([](const Json& j) { return !j.contains("localization"); }, 30);
    EXPECT_FALSE(p.contains("localization")) << p.dump(1);
    EXPECT_EQ(localizationStatus(p), "");
    EXPECT_TRUE(said(p, "localisation stopped")) << p.dump(1);
    screenshot("3_stopped");
}
