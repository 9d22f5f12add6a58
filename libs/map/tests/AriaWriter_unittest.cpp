// SPDX-License-Identifier: BSD-3-Clause
// ARIA maps for MobileSim: Dock as the start, box obstacles, the writer and its round trip,
// named goals, and what each format keeps when converting.
#include "TestUtil.h"

#include <marco/core/Units.h>
#include <marco/map/AriaFormat.h>
#include <marco/map/Conversion.h>
#include <marco/map/Limits.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/wrap2pi.h>

#include <random>
#include <sstream>

using namespace marco;
using namespace marco::map;
using namespace marco::map::test;

namespace
{
// Written for these tests (AriaCoda's own maps are GPL): every kind of content we read.
const char* kEverything = R"(2D-Map
MinPos: -200 100
MaxPos: 100 100
NumPoints: 2
Resolution: 100
NumLines: 2
MapInfo: SectorType "Name=Sim.BoxObstacle" "Label=BoxObstacle" "Shape=Plain" "Sim.Obstacle=yes"
Cairn: RobotHome 1000 500 90.000000 "" ICON "Home"
Cairn: Goal 4000 3000 0.000000 "" ICON "Lab bench"
Cairn: GoalWithHeading 2000 3000 -45.500000 "a door" ICON "Door 1"
Cairn: ForbiddenLine 0 0 0.000000 "" ICON "Glass" 100 200 300 400
Cairn: ForbiddenArea 0 0 30.000000 "" ICON "Stairs" 1000 0 2000 500
Cairn: Sim.BoxObstacle 0 0 -20.000000 "" ICON "Crate" 3000 1000 3600 1400
LINES
0 0 5000 0
5000 0 5000 4000
DATA
100 100
-200 100
)";

World parse(const std::string& text, core::Diagnostics* warnings = nullptr)
{
    core::Diagnostics w;
    World world = parseAriaMap(text, "m.map", w);
    if (warnings)
    {
        *warnings = w;
    }
    return world;
}

void expectSamePolygon(const Polygon& a, const Polygon& b, double tol)
{
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        EXPECT_NEAR(a[i].x, b[i].x, tol) << i;
        EXPECT_NEAR(a[i].y, b[i].y, tol) << i;
    }
}

/** Everything parseAriaMap reads, compared between two worlds. */
void expectSameContent(const World& a, const World& b, double tol)
{
    // forbidden lines are cairns, read before the LINES: compare each kind in its order
    auto kind = [](const World& w, bool forbidden)
    {
        std::vector<Segment> out;
        for (const auto& s : w.segments)
        {
            if (s.forbidden == forbidden)
            {
                out.push_back(s);
            }
        }
        return out;
    };
    for (const bool forbidden : {false, true})
    {
        const auto sa = kind(a, forbidden), sb = kind(b, forbidden);
        ASSERT_EQ(sa.size(), sb.size()) << forbidden;
        for (std::size_t i = 0; i < sa.size(); ++i)
        {
            EXPECT_NEAR(sa[i].a.x, sb[i].a.x, tol);
            EXPECT_NEAR(sa[i].a.y, sb[i].a.y, tol);
            EXPECT_NEAR(sa[i].b.x, sb[i].b.x, tol);
            EXPECT_NEAR(sa[i].b.y, sb[i].b.y, tol);
        }
    }
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i)
    {
        EXPECT_NEAR(a.points[i].x, b.points[i].x, tol);
        EXPECT_NEAR(a.points[i].y, b.points[i].y, tol);
    }
    ASSERT_EQ(a.start.has_value(), b.start.has_value());
    if (a.start)
    {
        EXPECT_NEAR(a.start->x, b.start->x, tol);
        EXPECT_NEAR(a.start->y, b.start->y, tol);
        EXPECT_NEAR(mrpt::math::wrapToPi(a.start->phi - b.start->phi), 0, 1e-6);
    }
    ASSERT_EQ(a.goals.size(), b.goals.size());
    for (std::size_t i = 0; i < a.goals.size(); ++i)
    {
        EXPECT_EQ(a.goals[i].name, b.goals[i].name);
        EXPECT_EQ(a.goals[i].has_heading, b.goals[i].has_heading);
        EXPECT_NEAR(a.goals[i].pose.x, b.goals[i].pose.x, tol);
        EXPECT_NEAR(a.goals[i].pose.y, b.goals[i].pose.y, tol);
        EXPECT_NEAR(mrpt::math::wrapToPi(a.goals[i].pose.phi - b.goals[i].pose.phi), 0, 1e-6);
    }
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t i = 0; i < a.objects.size(); ++i)
    {
        EXPECT_EQ(a.objects[i].name, b.objects[i].name);
        EXPECT_EQ(a.objects[i].code, b.objects[i].code);
        EXPECT_EQ(a.objects[i].forbidden, b.objects[i].forbidden);
        expectSamePolygon(a.objects[i].worldPolygon(), b.objects[i].worldPolygon(), tol);
    }
}
}  // namespace

TEST(AriaDock, IsTheStartWhenThereIsNoRobotHome)
{
    const World docked = parse(
        "2D-Map\nCairn: Dock 1500 -200 180 \"\" ICON \"Dock 1\"\n"
        "Cairn: Dock 9 9 0 \"\" ICON \"Dock 2\"\n");
    ASSERT_TRUE(docked.start);
    EXPECT_NEAR(docked.start->x, 1.5, 1e-12);
    EXPECT_NEAR(docked.start->y, -0.2, 1e-12);
    EXPECT_NEAR(docked.start->phi, M_PI, 1e-12);
    const World homed = parse(
        "2D-Map\nCairn: Dock 1500 -200 180 \"\" ICON \"d\"\n"
        "Cairn: RobotHome 10 20 0 \"\" ICON \"h\"\n");
    ASSERT_TRUE(homed.start);
    EXPECT_NEAR(homed.start->x, 0.01, 1e-12) << "RobotHome wins over a Dock, wherever it is";
}

TEST(AriaBoxObstacle, IsAMovableRectangleTurnedAboutTheOrigin)
{
    const World w = parse(kEverything);
    ASSERT_EQ(w.objects.size(), 2u);
    const MapObject& box = w.objects[1];
    EXPECT_EQ(box.name, "Crate");
    EXPECT_EQ(box.reference, "Sim.BoxObstacle");
    EXPECT_EQ(box.code, ObjectCode::Movable);
    EXPECT_FALSE(box.forbidden);
    // MobileSim: centre = R(th)·((from + to) / 2), size = to - from, turned by th
    const Polygon p = box.worldPolygon();
    const double th = DEG2RAD(-20.0);
    const double cx = 3.3, cy = 1.2;
    const mrpt::math::TPoint2D centre = mrpt::math::TPose2D(0, 0, th).composePoint({cx, cy});
    const mrpt::math::TPoint2D mean = (p[0] + p[1] + p[2] + p[3]) * 0.25;
    EXPECT_NEAR(mean.x, centre.x, 1e-9);
    EXPECT_NEAR(mean.y, centre.y, 1e-9);
    EXPECT_NEAR((p[1] - p[0]).norm(), 0.6, 1e-9);
    EXPECT_NEAR((p[2] - p[1]).norm(), 0.4, 1e-9);
    EXPECT_NEAR(std::atan2(p[1].y - p[0].y, p[1].x - p[0].x), th, 1e-9);
}

TEST(AriaBoxObstacle, TypesComeFromMapInfoDeclarations)
{
    const World w = parse(
        "2D-Map\n"
        "MapInfo: SectorType Name=Crate Label=Crate Sim.Obstacle=yes\n"
        "MapInfo: SectorType \"Name=Marker\" \"Sim.Obstacle=no\"\n"
        "MapInfo: SectorType \"Name=Sim.BoxObstacle\" \"Sim.Obstacle=false\"\n"
        "Cairn: Crate 0 0 0 \"\" ICON \"c1\" 0 0 500 500\n"
        "Cairn: Marker 0 0 0 \"\" ICON \"m\" 0 0 500 500\n"
        "Cairn: Sim.BoxObstacle 0 0 0 \"\" ICON \"b\" 0 0 500 500\n");
    ASSERT_EQ(w.objects.size(), 1u) << "only the type declared an obstacle";
    EXPECT_EQ(w.objects[0].reference, "Crate");
    core::Diagnostics warnings;
    const World none = parse("2D-Map\nCairn: Sim.BoxObstacle 0 0 0 \"\" ICON \"b\"\n", &warnings);
    EXPECT_TRUE(none.objects.empty());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].line, 2);
    EXPECT_TRUE(contains(warnings[0].message, "without its corners")) << warnings[0].message;
}

TEST(AriaLimits, ObjectsAreCapped)
{
    std::string text = "2D-Map\n";
    for (std::size_t i = 0; i <= kMaxObjectsPerWorld; ++i)
    {
        text += "Cairn: ForbiddenArea 0 0 0 \"\" ICON \"a\" 0 0 10 10\n";
    }
    const core::Diagnostic d = errorOf([&] { parse(text); });
    EXPECT_EQ(d.line, static_cast<int>(kMaxObjectsPerWorld) + 2);
    EXPECT_TRUE(contains(d.message, "at most 100000")) << d.message;
}

TEST(AriaWriter, RoundTripsEverythingTheReaderReads)
{
    const World original = parse(kEverything);
    const std::string text = ariaMapText(original);
    core::Diagnostics warnings;
    const World back = parse(text, &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings[0].str() << "\n" << text;
    expectSameContent(original, back, 1e-9);
    // and once more: the written text is a fixed point
    EXPECT_EQ(ariaMapText(back), text);
    EXPECT_TRUE(contains(text, "Cairn: GoalWithHeading 2000 3000 -45.5 \"\" ICON \"Door 1\"\n"))
        << text;
    EXPECT_TRUE(contains(text, "\"Sim.Obstacle=yes\"\n")) << "MobileSim needs the declaration";
    EXPECT_TRUE(contains(text, "NumLines: 2\n")) << text;
    EXPECT_TRUE(contains(text, "NumPoints: 2\n")) << text;
}

TEST(AriaWriter, SeededRandomWorldsRoundTrip)
{
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> mm(-20000, 20000), small(50, 3000), deg(-179, 180);
    for (int round = 0; round < 50; ++round)
    {
        World w;
        w.format = MapFormat::Aria;
        const int n = 1 + round % 9;
        for (int i = 0; i < n; ++i)
        {
            const mrpt::math::TPoint2D a{mm(rng) / 1000.0, mm(rng) / 1000.0},
                b{mm(rng) / 1000.0, mm(rng) / 1000.0};
            w.segments.push_back(Segment{a, b, i % 3 == 0});
            w.points.push_back({mm(rng) / 1000.0, mm(rng) / 1000.0});
            w.goals.push_back(NamedGoal{
                "goal " + std::to_string(i),
                mrpt::math::TPose2D(mm(rng) / 1000.0, mm(rng) / 1000.0, DEG2RAD(deg(rng))),
                i % 2 == 0});
            // rectangles turned about the origin, as ARIA keeps them
            MapObject o = rectangleObject(
                "r" + std::to_string(i), i % 2 ? ObjectCode::Movable : ObjectCode::Fixed,
                mm(rng) / 1000.0, mm(rng) / 1000.0, small(rng) / 1000.0, small(rng) / 1000.0);
            o.forbidden = i % 2 == 0;
            o.shape = o.worldPolygon();  // the axis-aligned corners, turned about the origin
            o.pose = mrpt::math::TPose2D(0, 0, DEG2RAD(deg(rng)));
            w.objects.push_back(o);
        }
        w.start = mrpt::math::TPose2D(mm(rng) / 1000.0, mm(rng) / 1000.0, DEG2RAD(deg(rng)));
        const World back = parse(ariaMapText(w));
        // whole millimetres for positions, from/to corners rounded in the turned frame
        expectSameContent(w, back, 1.5e-3);
    }
}

TEST(AriaWriter, AThesisWorldBecomesLinesBoxesAndCairns)
{
    World w;
    w.outline = rectangleObject("room", ObjectCode::Outline, 0, 0, 6, 4);
    w.objects.push_back(rectangleObject("cabinet", ObjectCode::Fixed, 1, 1, 0.8, 0.4, M_PI / 6));
    w.objects.push_back(rectangleObject("chair", ObjectCode::Movable, 3, 2, 0.5, 0.5, -M_PI / 4));
    MapObject triangle;
    triangle.name = "stool";
    triangle.code = ObjectCode::Movable;
    triangle.pose = mrpt::math::TPose2D(5, 3, 0);
    triangle.shape = {{0, 0}, {0.3, 0}, {0, 0.3}};
    w.objects.push_back(triangle);
    MapObject keepOut = triangle;
    keepOut.name = "pit";
    keepOut.code = ObjectCode::Fixed;
    keepOut.forbidden = true;
    keepOut.pose = mrpt::math::TPose2D(1, 3, 0);
    w.objects.push_back(keepOut);
    w.start = mrpt::math::TPose2D(0.5, 0.5, M_PI / 2);
    w.goals.push_back(NamedGoal{"Window", mrpt::math::TPose2D(5.5, 0.5, 0), false});

    const World back = parse(ariaMapText(w));
    // outline 4 + cabinet 4 + stool 3 edges as LINES; the pit as 3 forbidden lines
    std::size_t walls = 0, forbidden = 0;
    for (const auto& s : back.segments)
    {
        (s.forbidden ? forbidden : walls) += 1;
    }
    EXPECT_EQ(walls, 11u);
    EXPECT_EQ(forbidden, 3u);
    ASSERT_EQ(back.objects.size(), 1u) << "the chair, a MobileSim box";
    EXPECT_EQ(back.objects[0].name, "chair");
    EXPECT_EQ(back.objects[0].code, ObjectCode::Movable);
    expectSamePolygon(back.objects[0].worldPolygon(), w.objects[1].worldPolygon(), 1.5e-3);
    ASSERT_TRUE(back.start);
    EXPECT_NEAR(back.start->phi, M_PI / 2, 1e-9);
    ASSERT_EQ(back.goals.size(), 1u);
    EXPECT_EQ(back.goals[0].name, "Window");
    EXPECT_FALSE(back.goals[0].has_heading);
    EXPECT_EQ(conversionLoss(w, MapFormat::Aria),
              "1 forbidden area is not a rectangle: kept as forbidden lines along the edges");
}

TEST(AriaWriter, ARasterBecomesPointsAtItsCellCentres)
{
    auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>(0.0f, 1.0f, 0.0f, 0.5f, 0.05f);
    grid->fill(1.0f);
    grid->setCell(0, 0, 0.0f);
    grid->setCell(19, 9, 0.0f);
    grid->setCell(5, 5, 0.5f);  // unknown: not an obstacle
    World w;
    w.format = MapFormat::MrptGridmap;
    w.raster = grid;
    const std::string text = ariaMapText(w);
    EXPECT_TRUE(contains(text, "Resolution: 50\n")) << text;
    const World back = parse(text);
    ASSERT_EQ(back.points.size(), 2u);
    EXPECT_NEAR(back.points[0].x, 0.025, 1e-9);
    EXPECT_NEAR(back.points[0].y, 0.025, 1e-9);
    EXPECT_NEAR(back.points[1].x, 0.975, 1e-9);
    EXPECT_NEAR(back.points[1].y, 0.475, 1e-9);
}

TEST(NamedGoals, FoundByTheirExactName)
{
    const World w = parse(kEverything);
    const auto bench = findGoal(w, "Lab bench");
    ASSERT_TRUE(bench);
    EXPECT_NEAR(bench->pose.x, 4.0, 1e-12);
    const auto door = findGoal(w, "Door 1");
    ASSERT_TRUE(door);
    EXPECT_TRUE(door->has_heading);
    EXPECT_NEAR(door->pose.phi, DEG2RAD(-45.5), 1e-12);
    EXPECT_FALSE(findGoal(w, "lab bench")) << "case-sensitive";
    EXPECT_FALSE(findGoal(w, "Lab bench "));
    EXPECT_EQ(unknownGoalMessage(w, "lab bench"),
              "the map has no goal 'lab bench'; its goals are 'Lab bench', 'Door 1'");
    EXPECT_EQ(unknownGoalMessage(World{}, "x"), "the map has no goal 'x'; it has no named goals");
}

TEST(ConversionLoss, NamesWhatEachFormatCannotHold)
{
    World w = parse(kEverything);
    w.goals.push_back(NamedGoal{"Dock 2", {}, false});
    w.goals.push_back(NamedGoal{"Office", {}, false});
    EXPECT_EQ(conversionLoss(w, MapFormat::RosYaml),
              "the start pose, 4 goals (Lab bench, Door 1, Dock 2, ...), 1 forbidden line and 1 "
              "forbidden area are not kept by the ROS map format; forbidden zones are drawn as "
              "plain obstacles");
    EXPECT_EQ(conversionLoss(w, MapFormat::Aria), "");
    EXPECT_EQ(conversionLoss(w, MapFormat::Thesis),
              "4 goals (Lab bench, Door 1, Dock 2, ...) are not kept by the thesis format; 1 "
              "forbidden area becomes a fixed object (002): the thesis format has no forbidden "
              "zones");
    World startOnly;
    startOnly.start = mrpt::math::TPose2D(1, 2, 0);
    EXPECT_EQ(conversionLoss(startOnly, MapFormat::Image),
              "the start pose is not kept by an image");
    EXPECT_EQ(conversionLoss(startOnly, MapFormat::Thesis), "");
    EXPECT_EQ(conversionLoss(World{}, MapFormat::MrptGridmap), "");
}
