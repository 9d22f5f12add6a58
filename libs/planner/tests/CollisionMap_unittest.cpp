// SPDX-License-Identifier: BSD-3-Clause
#include "TestMaps.h"

#include <gtest/gtest.h>
#include <marco/map/MapLoader.h>
#include <marco/planner/CollisionMap.h>
#include <marco/planner/Planner.h>
#include <mrpt/math/TPolygon2D.h>
#include <mrpt/math/TSegment2D.h>

#include <random>

using namespace marco;
using namespace marco::planner;
using namespace marco::planner::test;
using mrpt::math::TPoint2D;

TEST(CollisionMap, FastCheckEqualsTheMorphologicalReferenceOn10000RandomCases)
{
    std::mt19937 rng(20011);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int cases = 0, blocked = 0;
    for (int m = 0; m < 250; ++m)
    {
        const double res = 0.01 + 0.04 * u(rng);
        const int n = 30 + static_cast<int>(u(rng) * 60);
        mrpt::maps::COccupancyGridMap2D g(0.0f, static_cast<float>(n * res), 0.0f,
                                          static_cast<float>(n * res), static_cast<float>(res));
        g.fill(1.0f);
        const int obstacles = static_cast<int>(u(rng) * 12);
        for (int k = 0; k < obstacles; ++k)
        {
            const int i0 = static_cast<int>(u(rng) * n), j0 = static_cast<int>(u(rng) * n);
            const int w = 1 + static_cast<int>(u(rng) * 6), h = 1 + static_cast<int>(u(rng) * 6);
            for (int j = j0; j < std::min(n, j0 + h); ++j)
            {
                for (int i = i0; i < std::min(n, i0 + w); ++i)
                {
                    g.setCell(i, j, u(rng) < 0.1 ? 0.5f : 0.0f);
                }
            }
        }
        const CollisionMap cm(g, 0.3 * n * res * u(rng));
        for (int s = 0; s < 40; ++s, ++cases)
        {
            const double side = n * res;
            const TPoint2D a(side * u(rng), side * u(rng));
            const TPoint2D b = u(rng) < 0.2 ? a : TPoint2D(side * u(rng), side * u(rng));
            const bool ref = cm.segmentFreeReference(a, b);
            blocked += !ref;
            ASSERT_EQ(cm.segmentFree(a, b), ref) << "map " << m << " segment " << s;
        }
    }
    EXPECT_EQ(cases, 10000);
    EXPECT_GT(blocked, 1000) << "the cases exercise both answers";
    EXPECT_LT(blocked, 9000);
}

namespace
{
double segmentDistance(const mrpt::math::TSegment2D& s, const mrpt::math::TSegment2D& t)
{
    auto orient = [](const TPoint2D& a, const TPoint2D& b, const TPoint2D& c)
    { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
    const double d1 = orient(s.point1, s.point2, t.point1),
                 d2 = orient(s.point1, s.point2, t.point2);
    const double d3 = orient(t.point1, t.point2, s.point1),
                 d4 = orient(t.point1, t.point2, s.point2);
    if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)))
    {
        return 0.0;
    }
    return std::min(
        {s.distance(t.point1), s.distance(t.point2), t.distance(s.point1), t.distance(s.point2)});
}

/** The check the thesis replaced: six points on the rim of the disc, 60 degrees apart, each
 *  traced along the segment against the (undilated) obstacles. */
bool sixRimPointsFree(const CollisionMap& cm, const TPoint2D& a, const TPoint2D& b, double r)
{
    for (int k = 0; k < 6; ++k)
    {
        const double t = k * M_PI / 3;
        const TPoint2D o(r * std::cos(t), r * std::sin(t));
        const bool clear = map::forEachSegmentCell(
            a + o, b + o, cm.frame(), true, [&](int i, int j) { return !cm.obstacleCell(i, j); });
        if (!clear)
        {
            return false;
        }
    }
    return true;
}
}  // namespace

TEST(CollisionMap, TheOldSixPointCheckMissesWhatOursCatches)
{
    // A 200 mm object on the way of a segment at 30 degrees; safety radius 250 mm. The six
    // rim points pair up into lines 125 mm either side of the centre: the object slips
    // between them.
    map::World w;
    w.outline = room(4.0, 3.0);
    const TPoint2D a(0.8, 0.6), b(a.x + 2.0 * std::cos(M_PI / 6), a.y + 2.0 * std::sin(M_PI / 6));
    const TPoint2D mid = (a + b) * 0.5;
    w.objects.push_back(box(mid.x - 0.1, mid.y - 0.1, 0.2, 0.2, 0.0));
    // keep it a 20 cm disc-like square centred on the path, rotated along it
    w.objects.back().pose = mrpt::math::TPose2D(mid.x, mid.y, M_PI / 6);
    w.objects.back().shape = {{-0.07, -0.07}, {0.07, -0.07}, {0.07, 0.07}, {-0.07, 0.07}};
    const auto grid = gridOf(w, 0.01);
    const CollisionMap cm(*grid, 0.25);
    EXPECT_TRUE(sixRimPointsFree(cm, a, b, 0.25)) << "the old method misses the object";
    EXPECT_FALSE(cm.segmentFree(a, b)) << "ours does not";
    EXPECT_FALSE(cm.segmentFreeReference(a, b));
}

TEST(CollisionMap, PointsRegionsAndTheMapEdge)
{
    map::World w = twoRooms(0.5);  // a door narrower than a 600 mm disc
    const auto grid = gridOf(w);
    const CollisionMap cm(*grid, 0.3);
    EXPECT_TRUE(cm.pointFree({1.0, 1.0}));
    EXPECT_FALSE(cm.pointFree({0.2, 1.0})) << "too close to the wall";
    EXPECT_FALSE(cm.pointFree({-5.0, 1.0})) << "off the map";
    EXPECT_NE(cm.region({1.0, 1.0}), cm.region({6.0, 1.0}));
    EXPECT_EQ(cm.region({1.0, 1.0}), cm.region({2.0, 3.0}));
    EXPECT_EQ(cm.region({0.2, 1.0}), -1);
    EXPECT_NEAR(cm.discRadius(), 0.3 + std::sqrt(2.0) * 0.01, 1e-6);
}

TEST(CollisionMap, NeverJoinsTwoNodesNearTableLegs)
{
    // [7.6.2]: 200 nodes, point by point, 1 m links, 300 mm radius, a room of table legs ten
    // times smaller than the robot. Every link must keep the whole disc off every leg.
    const map::LoadResult l = map::loadMap(MARCO_MAPS_DIR "/table_legs/table_legs.map");
    ASSERT_TRUE(l.ok()) << l.error->str();
    const auto grid =
        std::make_shared<mrpt::maps::COccupancyGridMap2D>(map::rasterize(*l.world).grid);
    Planner planner(grid);
    PlannerParams p;
    p.roadmap.nodes = 200;
    p.roadmap.max_connection = 1.0;
    p.roadmap.method = ConnectionMethod::PointByPoint;
    p.robot.safety_radius = 0.3;
    p.roadmap.lazy_checks = false;  // every link checked as it is made, as in the thesis
    p.roadmap.try_direct = false;
    const PlanResult r = planner.plan({1.2, 1.1}, {5.25, 3.9}, p);  // under two tables
    ASSERT_GT(r.roadmap.edges.size(), 100u);
    for (const auto& [i, j] : r.roadmap.edges)
    {
        const mrpt::math::TSegment2D seg(r.roadmap.nodes[static_cast<std::size_t>(i)],
                                         r.roadmap.nodes[static_cast<std::size_t>(j)]);
        for (const auto& leg : l.world->objects)
        {
            const map::Polygon poly = leg.worldPolygon();
            for (std::size_t k = 0; k < poly.size(); ++k)
            {
                const mrpt::math::TSegment2D edge(poly[k], poly[(k + 1) % poly.size()]);
                ASSERT_GT(segmentDistance(seg, edge), 0.3) << "link " << i << "-" << j;
            }
        }
    }
}
