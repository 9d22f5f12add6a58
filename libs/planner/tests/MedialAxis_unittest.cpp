// SPDX-License-Identifier: BSD-3-Clause
#include "TestMaps.h"

#include <gtest/gtest.h>
#include <marco/map/MapLoader.h>
#include <marco/planner/MedialAxis.h>
#include <marco/planner/Planner.h>

#include <cmath>
#include <numeric>

using namespace marco;
using namespace marco::planner;
using namespace marco::planner::test;
using mrpt::math::TPoint2D;

namespace
{
/** Components of a graph on n nodes, by union-find. */
int components(std::size_t n, const std::vector<std::pair<int, int>>& links)
{
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](int a)
    {
        while (parent[static_cast<std::size_t>(a)] != a)
        {
            a = parent[static_cast<std::size_t>(a)] =
                parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
        }
        return a;
    };
    int count = static_cast<int>(n);
    for (const auto& [a, b] : links)
    {
        const int ra = root(a), rb = root(b);
        if (ra != rb)
        {
            parent[static_cast<std::size_t>(ra)] = rb;
            --count;
        }
    }
    return count;
}

/** Nodes free, links free by the reference check and not longer than max_link. */
void expectSoundAxis(const CollisionMap& cm, const MedialAxis& axis, double max_link)
{
    for (const auto& p : axis.nodes)
    {
        EXPECT_TRUE(cm.pointFree(p)) << p;
    }
    for (const auto& [a, b] : axis.links)
    {
        ASSERT_LT(a, b);
        const TPoint2D p = axis.nodes[static_cast<std::size_t>(a)],
                       q = axis.nodes[static_cast<std::size_t>(b)];
        EXPECT_TRUE(cm.segmentFreeReference(p, q)) << p << " - " << q;
        EXPECT_LE((q - p).norm(), max_link) << p << " - " << q;
    }
}
}  // namespace

TEST(MedialAxis, CorridorSkeletonRunsDownTheMiddle)
{
    map::World w;
    w.outline = room(10.0, 2.0);
    const auto grid = gridOf(w, 0.02);
    const CollisionMap cm(*grid, 0.3);
    const auto skeleton = freeSpaceSkeleton(cm, 0.5);
    const auto& f = cm.frame();
    std::size_t cells = 0, central = 0;
    double xmin = 1e9, xmax = -1e9;
    for (int j = 0; j < f.ny; ++j)
    {
        for (int i = 0; i < f.nx; ++i)
        {
            if (skeleton[cm.index(i, j)])
            {
                ASSERT_FALSE(cm.blockedCell(i, j)) << "the skeleton is in the free space";
                const TPoint2D c = cm.cellCentre(i, j);
                ++cells;
                central += std::abs(c.y - 1.0) <= 2 * f.res;
                xmin = std::min(xmin, c.x);
                xmax = std::max(xmax, c.x);
            }
        }
    }
    ASSERT_GT(cells, 0u);
    EXPECT_GE(static_cast<double>(central), 0.95 * static_cast<double>(cells))
        << "on the centre line";
    EXPECT_LT(xmin, 2.0);
    EXPECT_GT(xmax, 8.0);
    EXPECT_LE(static_cast<double>(cells) * f.res, 10.0 * 1.1) << "one cell wide";

    const MedialAxis axis = findMedialAxis(cm, 2.5);
    expectSoundAxis(cm, axis, 2.5 * 1.3);
    EXPECT_EQ(components(axis.nodes.size(), axis.links), 1);
    EXPECT_GE(axis.nodes.size(), 4u);  // about 8 m of axis, a node every 2.5 m
    EXPECT_LE(axis.nodes.size(), 7u);
}

TEST(MedialAxis, LoopsRoundAnIsland)
{
    map::World w;
    w.outline = room(6.0, 6.0);
    w.objects.push_back(box(2.0, 2.0, 2.0, 2.0));
    const auto grid = gridOf(w, 0.02);
    const CollisionMap cm(*grid, 0.3);
    const MedialAxis axis = findMedialAxis(cm, 2.0);
    expectSoundAxis(cm, axis, 2.0 * 1.3);
    EXPECT_EQ(components(axis.nodes.size(), axis.links), 1);
    EXPECT_GE(axis.links.size(), axis.nodes.size()) << "a connected graph with a cycle";
    int sides[4] = {0, 0, 0, 0};  // nodes to the left, right, below and above the island
    for (const auto& p : axis.nodes)
    {
        sides[0] += p.x < 2.0;
        sides[1] += p.x > 4.0;
        sides[2] += p.y < 2.0;
        sides[3] += p.y > 4.0;
    }
    for (const int s : sides)
    {
        EXPECT_GE(s, 1);
    }
}

TEST(MedialAxis, OfficeAxisIsOneSoundNetwork)
{
    const map::LoadResult l = map::loadMap(MARCO_MAPS_DIR "/office/office.map");
    ASSERT_TRUE(l.ok());
    const auto grid =
        std::make_shared<mrpt::maps::COccupancyGridMap2D>(map::rasterize(*l.world).grid);
    const CollisionMap cm(*grid, 0.3);
    const MedialAxis axis = findMedialAxis(cm, 2.5);
    EXPECT_GE(axis.nodes.size(), 8u);
    expectSoundAxis(cm, axis, 2.5 * 1.3);
    EXPECT_EQ(components(axis.nodes.size(), axis.links), 1);
    const MedialAxis again = findMedialAxis(cm, 2.5);
    EXPECT_EQ(again.nodes, axis.nodes) << "deterministic";
    EXPECT_EQ(again.links, axis.links);
}

TEST(MedialAxis, JoinsALongSerpentineWithoutGrowingTheRoadmap)
{
    // 40 x 12 m, walls every 4 m leaving a 1.5 m gap alternately at the top and the bottom:
    // the way from one end to the other is about 100 m long
    map::World w;
    w.outline = room(40.0, 12.0);
    for (int k = 1; k < 10; ++k)
    {
        const double x = 4.0 * k;
        w.objects.push_back(k % 2 ? box(x, 0.0, 0.15, 10.5) : box(x, 1.5, 0.15, 10.5));
    }
    Planner planner(gridOf(w, 0.05));
    const TPoint2D start(2.0, 2.0), goal(38.0, 2.0);
    PlannerParams withAxis;
    const PlanResult r = planner.plan(start, goal, withAxis);
    ASSERT_TRUE(r.found()) << r.message;
    for (const auto& warning : r.warnings)
    {
        EXPECT_EQ(warning.find("grown"), std::string::npos) << warning;
    }
    EXPECT_GT(r.smoothed_length, 90.0);

    PlannerParams without = withAxis;
    without.roadmap.medial_axis_nodes = false;
    const PlanResult u = planner.plan(start, goal, without);
    ASSERT_TRUE(u.found()) << u.message;
    ASSERT_FALSE(u.warnings.empty());
    EXPECT_NE(u.warnings.front().find("grown"), std::string::npos)
        << "100 uniform nodes do not reach the far end";
    EXPECT_GT(u.roadmap.nodes.size(), r.roadmap.nodes.size());
}
