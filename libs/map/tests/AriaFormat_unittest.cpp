// SPDX-License-Identifier: BSD-3-Clause
#include "TestUtil.h"

#include <marco/core/Units.h>
#include <marco/map/AriaFormat.h>
#include <marco/map/Limits.h>

using namespace marco;
using namespace marco::map;
using namespace marco::map::test;

namespace
{
const char* kLab = R"(2D-Map
MinPos: 0 0
MaxPos: 5000 4000
NumPoints: 2
NumLines: 2
Resolution: 100
Cairn: RobotHome 1000 500 90.000000 "" ICON "Home"
Cairn: Goal 4000 3000 0.000000 "" ICON "Bench"
Cairn: GoalWithHeading 2000 3000 -45 "a door" ICON "Door 1"
Cairn: ForbiddenLine 0 0 0.000000 "" ICON "Glass" 100 200 300 400
Cairn: ForbiddenArea 0 0 90.000000 "" ICON "Stairs" 1000 0 2000 500
Cairn: Dock 10 10 0 "" ICON "dock"
LINES
0 0 5000 0
5000 0 5000 4000
DATA
100 100
-200 300
)";

core::Diagnostic ariaError(const std::string& text)
{
    return errorOf(
        [&]
        {
            core::Diagnostics w;
            parseAriaMap(text, "lab.map", w);
        });
}
}  // namespace

TEST(AriaMap, ToldApartFromThesisWorldsByContent)
{
    EXPECT_TRUE(looksLikeAriaMap(kLab));
    EXPECT_TRUE(looksLikeAriaMap("\n\n2D-Map-Ex4\nLINES\n"));
    EXPECT_FALSE(looksLikeAriaMap("3\nroom\n"));
    EXPECT_FALSE(looksLikeAriaMap(""));
}

TEST(AriaMap, LinesPointsAndCairns)
{
    core::Diagnostics warnings;
    const World w = parseAriaMap(kLab, "lab.map", warnings);
    EXPECT_TRUE(warnings.empty()) << warnings[0].str();
    EXPECT_EQ(w.format, MapFormat::Aria);
    ASSERT_EQ(w.segments.size(), 3u) << "the forbidden line, then the 2 LINES";
    EXPECT_NEAR(w.segments[0].a.y, 0.2, 1e-12);
    EXPECT_NEAR(w.segments[2].b.y, 4.0, 1e-12);
    ASSERT_EQ(w.points.size(), 2u);
    EXPECT_NEAR(w.points[1].x, -0.2, 1e-12);
    ASSERT_TRUE(w.start);
    EXPECT_NEAR(w.start->x, 1.0, 1e-12);
    EXPECT_NEAR(w.start->phi, M_PI / 2, 1e-12);
    ASSERT_EQ(w.goals.size(), 2u);
    EXPECT_EQ(w.goals[0].name, "Bench");
    EXPECT_FALSE(w.goals[0].has_heading);
    EXPECT_EQ(w.goals[1].name, "Door 1");
    EXPECT_TRUE(w.goals[1].has_heading);
    EXPECT_NEAR(w.goals[1].pose.phi, DEG2RAD(-45.0), 1e-12);
}

TEST(AriaMap, ForbiddenAreaIsRotatedAboutTheOrigin)
{
    core::Diagnostics warnings;
    const World w = parseAriaMap(kLab, "lab.map", warnings);
    ASSERT_EQ(w.objects.size(), 1u);
    EXPECT_EQ(w.objects[0].name, "Stairs");
    const Polygon p = w.objects[0].worldPolygon();
    // corner (1000, 0) rotated 90 degrees about the map origin is (0, 1000)
    EXPECT_NEAR(p[0].x, 0.0, 1e-9);
    EXPECT_NEAR(p[0].y, 1.0, 1e-9);
}

TEST(AriaMap, CountMismatchIsAWarning)
{
    core::Diagnostics warnings;
    parseAriaMap("2D-Map\nNumLines: 3\nNumPoints: 0\nLINES\n0 0 1 1\nDATA\n5 5\n", "m.map",
                 warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0].line, 2);
    EXPECT_TRUE(contains(warnings[0].message, "NumLines says 3"));
}

TEST(AriaMap, Errors)
{
    auto d = ariaError("2D-Map\nLINES\n0 0 1000\n");
    EXPECT_EQ(d.line, 3);
    EXPECT_TRUE(contains(d.message, "4 numbers")) << d.message;
    d = ariaError("2D-Map\nDATA\n10 abc\n");
    EXPECT_EQ(d.message, "y 'abc' is not a number");
    d = ariaError("2D-Map\nCairn: Goal 1 2 3 \"x ICON \"name\"\n");
    EXPECT_EQ(d.line, 2);
    d = ariaError("2D-Map\nCairn: Goal 1 2\n");
    EXPECT_TRUE(contains(d.message, "at least")) << d.message;
    d = ariaError("2D-Map\nCairn: ForbiddenArea 0 0 0 \"\" ICON \"a\"\n");
    EXPECT_TRUE(contains(d.message, "corners")) << d.message;
    d = ariaError("2D-Map\nthis is not a header line\n");
    EXPECT_EQ(d.line, 2);
    d = ariaError("3\nroom\n");
    EXPECT_TRUE(contains(d.message, "2D-Map")) << d.message;
    d = ariaError("2D-Map\nNumLines: lots\n");
    EXPECT_EQ(d.line, 2);
}

TEST(AriaMap, PointsAndLinesAreCappedWithTheLineOfTheFirstOneOver)
{
    // (a map of millions of lines is read line by line: no list of its lines is made)
    std::string text = "2D-Map\nDATA\n";
    text.reserve(4 * kMaxMapPoints + 64);
    for (std::size_t k = 0; k <= kMaxMapPoints; ++k)
    {
        text += "0 0\n";
    }
    auto d = ariaError(text);
    EXPECT_EQ(d.line, static_cast<int>(kMaxMapPoints) + 3);
    EXPECT_EQ(d.message, "a map may hold at most 5000000 points");
    text = "2D-Map\nLINES\n";
    for (std::size_t k = 0; k <= kMaxMapSegments; ++k)
    {
        text += "0 0 1 1\n";
    }
    d = ariaError(text);
    EXPECT_EQ(d.line, static_cast<int>(kMaxMapSegments) + 3);
    EXPECT_EQ(d.message, "a map may hold at most 1000000 lines");
    // one under the caps loads
    text.resize(text.size() - 8);
    core::Diagnostics warnings;
    EXPECT_EQ(parseAriaMap(text, "big.map", warnings).segments.size(), kMaxMapSegments);
}

TEST(AriaMap, UnknownSectionsAreSkipped)
{
    core::Diagnostics warnings;
    const World w =
        parseAriaMap("2D-Map-Ex2\nSCAN\nwhatever 1 2 3\nLINES\n0 0 1 1\n", "m.map", warnings);
    EXPECT_EQ(w.segments.size(), 1u);
}
