// SPDX-License-Identifier: BSD-3-Clause
// The medial axis is thinned on coarse cells (several map cells a side): its nodes must still
// be free on the map, its links free by the reference check, and it must join what the map's
// free regions join, a gap one or two map cells wide included.
#include "TestMaps.h"

#include <gtest/gtest.h>
#include <marco/planner/MedialAxis.h>

#include <map>
#include <numeric>
#include <random>

using namespace marco;
using namespace marco::planner;
using namespace marco::planner::test;
using mrpt::math::TPoint2D;

namespace
{
/** Components of the axis' graph among the nodes of each region, by region. */
std::map<int, int> componentsByRegion(const CollisionMap& cm, const MedialAxis& axis)
{
    std::vector<int> parent(axis.nodes.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](int a)
    {
        while (parent[static_cast<std::size_t>(a)] != a)
        {
            a = parent[static_cast<std::size_t>(a)];
        }
        return a;
    };
    for (const auto& [a, b] : axis.links)
    {
        parent[static_cast<std::size_t>(root(a))] = root(b);
    }
    std::map<int, std::vector<int>> roots;
    for (std::size_t n = 0; n < axis.nodes.size(); ++n)
    {
        roots[cm.region(axis.nodes[n])].push_back(root(static_cast<int>(n)));
    }
    std::map<int, int> out;
    for (auto& [region, r] : roots)
    {
        std::sort(r.begin(), r.end());
        out[region] = static_cast<int>(std::unique(r.begin(), r.end()) - r.begin());
    }
    return out;
}

void expectFreeAxis(const CollisionMap& cm, const MedialAxis& axis)
{
    for (const auto& p : axis.nodes)
    {
        EXPECT_TRUE(cm.pointFree(p)) << "no node in an obstacle: " << p;
    }
    for (const auto& [a, b] : axis.links)
    {
        const TPoint2D p = axis.nodes[static_cast<std::size_t>(a)];
        const TPoint2D q = axis.nodes[static_cast<std::size_t>(b)];
        EXPECT_TRUE(cm.segmentFreeReference(p, q)) << p << " - " << q;
    }
}
}  // namespace

TEST(CoarseAxis, JoinsWhatTheFineAxisJoinsOnSeededMaps)
{
    // 20 mm cells and a 300 mm radius: the axis is thinned on 40 mm cells. The walk can leave
    // a region's axis in pieces at either scale; the coarse one must reach the same regions
    // and split no more of them than the axis on the map's own cells.
    int splitFine = 0, splitCoarse = 0;
    for (std::uint64_t seed = 1; seed <= 30; ++seed)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> x(0.5, 11.0), y(0.5, 7.0), side(0.2, 1.5);
        map::World w;
        w.outline = room(12.0, 8.0);
        for (int k = 0; k < 14; ++k)
        {
            w.objects.push_back(box(x(rng), y(rng), side(rng), side(rng)));
        }
        const auto grid = gridOf(w, 0.02);
        const CollisionMap cm(*grid, 0.3);
        const MedialAxis coarse = findMedialAxis(cm, 2.5);
        const MedialAxis fine = findMedialAxis(cm, 2.5, {}, 1);
        expectFreeAxis(cm, coarse);
        std::map<int, int> c = componentsByRegion(cm, coarse), f = componentsByRegion(cm, fine);
        for (int r = 0; r < cm.regionCount(); ++r)
        {
            const double area = static_cast<double>(cm.regionCells(r).size()) * 0.02 * 0.02;
            if (area >= 4.0)
            {
                EXPECT_GE(c[r], 1)
                    << "seed " << seed << ", region " << r << " of " << area << " m² has no node";
                EXPECT_EQ(c[r] >= 1, f[r] >= 1) << "seed " << seed << ", region " << r;
                splitCoarse += c[r] > 1;
                splitFine += f[r] > 1;
            }
        }
    }
    EXPECT_LE(splitCoarse, splitFine);
}

TEST(CoarseAxis, KeepsAGapNarrowerThanACoarseCell)
{
    // a 700 mm door for a 300 mm radius (656 mm disc): about 2 map cells of free width, no
    // whole 40 mm coarse cell in it
    const auto grid = gridOf(twoRooms(0.7), 0.02);
    const CollisionMap cm(*grid, 0.3);
    const int region = cm.region({1.0, 2.0});
    ASSERT_GE(region, 0);
    ASSERT_EQ(cm.region({7.0, 2.0}), region) << "the door is open on the map";
    const MedialAxis axis = findMedialAxis(cm, 2.5);
    expectFreeAxis(cm, axis);
    EXPECT_EQ(componentsByRegion(cm, axis)[region], 1) << "the axis goes through the door";
    bool left = false, right = false;
    for (const auto& p : axis.nodes)
    {
        left = left || p.x < 3.5;
        right = right || p.x > 4.5;
    }
    EXPECT_TRUE(left && right);
}
