// SPDX-License-Identifier: BSD-3-Clause
#include "TestMaps.h"

#include <gtest/gtest.h>
#include <marco/planner/PathPost.h>
#include <marco/planner/ShortestPath.h>

using namespace marco;
using namespace marco::planner;
using namespace marco::planner::test;
using mrpt::math::TPoint2D;

namespace
{
/** A 6 x 4 m room with a 2 x 2 m block in the middle. */
struct BlockRoom : ::testing::Test
{
    std::shared_ptr<mrpt::maps::COccupancyGridMap2D> grid;
    std::unique_ptr<CollisionMap> cm;
    void SetUp() override
    {
        map::World w;
        w.outline = room(6.0, 4.0);
        w.objects.push_back(box(2.0, 1.0, 2.0, 2.0));
        grid = gridOf(w, 0.02);
        cm = std::make_unique<CollisionMap>(*grid, 0.3);
    }
};
}  // namespace

TEST_F(BlockRoom, PruningDropsNodesTheRobotCanSkip)
{
    const Path zigzag = {{0.6, 0.6}, {1.0, 0.5}, {1.5, 0.6}, {2.5, 0.5}, {3.5, 0.6}, {5.4, 0.5}};
    const Path p = pruneRedundant(zigzag, *cm);
    EXPECT_EQ(p.size(), 2u);
    EXPECT_EQ(p.front(), zigzag.front());
    EXPECT_EQ(p.back(), zigzag.back());

    // around the block: the corner must stay
    const Path around = {{1.0, 2.0}, {1.0, 3.5}, {3.0, 3.5}, {5.0, 3.5}, {5.0, 2.0}};
    const Path q = pruneRedundant(around, *cm);
    EXPECT_TRUE(pathFree(q, *cm));
    EXPECT_GE(q.size(), 3u);
    EXPECT_LT(q.size(), around.size());
}

TEST_F(BlockRoom, ShorteningPullsThePathTaut)
{
    const Path loose = {{1.0, 2.0}, {0.6, 3.4}, {3.0, 3.5}, {5.4, 3.4}, {5.0, 2.0}};
    const Path taut = shortenPath(loose, *cm, 0.05);
    EXPECT_TRUE(pathFree(taut, *cm));
    EXPECT_LT(pathLength(taut), pathLength(loose) - 0.3);
    // The shortest way wraps the block's corners, rounded by the 0.328 m disc (0.3 m plus a
    // 20 mm cell's diagonal) and up to a cell more of rasterisation: two tangents of 1.37 m,
    // two arcs of 1.03 rad and the 2 m top side make 5.45 m. Within 2 % of it:
    EXPECT_LT(pathLength(taut), 5.45 * 1.02);
}

TEST_F(BlockRoom, BSplineStartsAtTheRobotEndsAtTheGoalAndStaysFree)
{
    const Path corner = {{4.6, 0.45}, {5.5, 0.45}, {5.5, 3.5}};
    const SmoothResult s = smoothBSpline(corner, *cm, 0.02);
    EXPECT_EQ(s.repairs, 0);
    EXPECT_EQ(s.curve.front(), corner.front());
    EXPECT_EQ(s.curve.back(), corner.back());
    EXPECT_TRUE(pathFree(s.curve, *cm));
    EXPECT_LT(pathLength(s.curve), pathLength(corner)) << "a spline cuts corners";
}

TEST_F(BlockRoom, BSplineIsRepairedWhereItWouldCutIntoAnObstacle)
{
    // a path hugging the block: the spline's corner cutting would hit it
    const double c = 2.0 - 0.3 - 0.05;  // just outside the dilated block
    const Path hug = {{c, 0.5}, {c, 3.0 + 0.35}, {4.35, 3.35}, {4.35, 0.5}};
    ASSERT_TRUE(pathFree(hug, *cm));
    const SmoothResult s = smoothBSpline(hug, *cm, 0.02);
    EXPECT_GT(s.repairs, 0);
    EXPECT_TRUE(pathFree(s.curve, *cm));
    EXPECT_EQ(s.curve.front(), hug.front());
    EXPECT_EQ(s.curve.back(), hug.back());
}

TEST_F(BlockRoom, CornerArcsAreTangentAndShrinkNearObstacles)
{
    const Path corner = {{4.6, 0.45}, {5.5, 0.45}, {5.5, 3.5}};
    const SmoothResult s = smoothCornerArcs(corner, *cm, 0.4, 0.02);
    EXPECT_TRUE(pathFree(s.curve, *cm));
    EXPECT_EQ(s.repairs, 0);
    // the arc is tangent to both legs: it leaves the first leg 0.4 m before the corner
    EXPECT_NEAR(pathLength(s.curve), 0.9 + 3.05 - 2 * 0.4 + M_PI / 2 * 0.4, 0.005);

    const double c = 2.0 - 0.3 - 0.05;
    const Path hug = {{c, 0.5}, {c, 3.35}, {4.35, 3.35}};
    const SmoothResult t = smoothCornerArcs(hug, *cm, 1.5, 0.02);
    EXPECT_GT(t.repairs, 0);
    EXPECT_TRUE(pathFree(t.curve, *cm));
}

TEST(ControlPoints, EverySpacingWithHeadings)
{
    Path line;
    for (int i = 0; i <= 100; ++i)
    {
        line.emplace_back(0.01 * i, 0.0);
    }
    const auto cps = controlPoints(line, 0.2);
    ASSERT_EQ(cps.size(), 6u);
    EXPECT_NEAR(cps[1].x, 0.2, 1e-9);
    EXPECT_NEAR(cps.back().x, 1.0, 1e-12);
    for (const auto& c : cps)
    {
        EXPECT_NEAR(c.phi, 0.0, 1e-12);
    }
}

TEST_F(BlockRoom, AnyAngleReferenceIsShortAndFree)
{
    const auto p = anyAngleShortestPath(*cm, {1.0, 2.0}, {5.0, 2.0});
    ASSERT_TRUE(p.has_value());
    EXPECT_TRUE(pathFree(*p, *cm));
    EXPECT_EQ(p->front(), TPoint2D(1.0, 2.0));
    EXPECT_EQ(p->back(), TPoint2D(5.0, 2.0));
    // 5.45 m around the dilated block (see ShorteningPullsThePathTaut); a cell of slack
    EXPECT_LT(pathLength(*p), 5.45 + 0.05);
    EXPECT_GT(pathLength(*p), 5.3);
    EXPECT_FALSE(anyAngleShortestPath(*cm, {1.0, 2.0}, {3.0, 2.0}).has_value())
        << "goal in the block";
}
