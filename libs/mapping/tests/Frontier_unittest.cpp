// SPDX-License-Identifier: BSD-3-Clause
// Frontier ways: to the nearest edge of the seen floor, round obstacles with room for the
// robot, never through a gap narrower than it, and none once everything reachable is seen.
#include <gtest/gtest.h>
#include <marco/mapping/Frontier.h>

using namespace marco;
using mrpt::maps::COccupancyGridMap2D;
using mrpt::math::TPoint2D;

namespace
{
/** 10 x 6 m of 50 mm cells, all unseen. */
COccupancyGridMap2D unseenGrid()
{
    return COccupancyGridMap2D(0, 10, 0, 6, 0.05);
}

void fill(COccupancyGridMap2D& g, double x0, double y0, double x1, double y1, float p)
{
    for (double y = y0 + 0.025; y < y1; y += 0.05)
    {
        for (double x = x0 + 0.025; x < x1; x += 0.05)
        {
            g.setPos(static_cast<float>(x), static_cast<float>(y), p);
        }
    }
}
/** A seen corridor 2..8 x 2..4 m, walled along, unseen beyond both ends. */
COccupancyGridMap2D corridorGrid()
{
    COccupancyGridMap2D g = unseenGrid();
    fill(g, 2, 2, 8, 4, 0.9f);
    fill(g, 2, 1.9, 8, 2, 0.1f);
    fill(g, 2, 4, 8, 4.1, 0.1f);
    return g;
}
}  // namespace

TEST(Frontier, LeadsToTheNearestEdgeOfTheSeenFloor)
{
    COccupancyGridMap2D g = unseenGrid();
    fill(g, 1, 1, 4, 5, 0.9f);    // seen free: 3 x 4 m; unseen beyond x = 4 (and all round)
    fill(g, 0.9, 1, 1, 5, 0.1f);  // walls on three sides
    fill(g, 1, 0.9, 4, 1, 0.1f);
    fill(g, 1, 5, 4, 5.1, 0.1f);
    const auto way = mapping::wayToFrontier(g, TPoint2D(3.0, 3.0));
    ASSERT_TRUE(way);
    ASSERT_GE(way->points.size(), 2u);
    EXPECT_NEAR(way->points.front().x, 3.0, 0.05);
    EXPECT_NEAR(way->points.back().x, 3.975, 0.03) << "the last seen cell before x = 4";
    EXPECT_NEAR(way->points.back().y, 3.0, 0.3);
    EXPECT_GE(way->frontier_cells, 75u) << "the edge along x = 4, 1 to 5 m: 80 cells";
    EXPECT_LE(way->frontier_cells, 82u);
    EXPECT_NEAR(way->length, 0.45, 0.06) << "from its cell to the first cell within reach of it";
    for (std::size_t k = 1; k < way->points.size(); ++k)
    {
        EXPECT_LE((way->points[k] - way->points[k - 1]).norm(), 0.6 + 0.075);
    }
}

TEST(Frontier, GoesRoundAnObstacleThroughAGapWithRoomForTheRobot)
{
    // a seen room 1..5 x 1..5 m walled all round but for an opening on the right, unseen
    // beyond; a wall across the middle with a gap, and the robot below it
    COccupancyGridMap2D g = unseenGrid();
    fill(g, 1, 1, 5, 5, 0.9f);
    fill(g, 0.9, 0.9, 5.1, 1, 0.1f);
    fill(g, 0.9, 5, 5.1, 5.1, 0.1f);
    fill(g, 0.9, 0.9, 1, 5.1, 0.1f);
    fill(g, 5, 0.9, 5.1, 4, 0.1f);  // the right wall: open from y = 4 to 5, into the unseen
    const auto wallAcross = [&](double gapFrom, double gapTo)
    {
        fill(g, 1, 2.9, 5, 3.1, 0.9f);
        fill(g, 1, 2.9, gapFrom, 3.1, 0.1f);
        fill(g, gapTo, 2.9, 5, 3.1, 0.1f);
    };
    wallAcross(2.0, 2.4);  // 0.4 m: narrower than the robot
    EXPECT_FALSE(mapping::wayToFrontier(g, TPoint2D(3, 2))) << "no way through 0.4 m";
    wallAcross(2.0, 2.5);  // 0.5 m: room for it only at the least clearance
    mapping::FrontierParams roomy;
    roomy.min_clearance = roomy.clearance;
    EXPECT_FALSE(mapping::wayToFrontier(g, TPoint2D(3, 2), roomy)) << "0.5 m, 300 mm of room";
    EXPECT_TRUE(mapping::wayToFrontier(g, TPoint2D(3, 2))) << "0.5 m, 220 mm of room";
    wallAcross(2.0, 3.0);  // 1 m
    const auto way = mapping::wayToFrontier(g, TPoint2D(3, 2));
    ASSERT_TRUE(way);
    bool throughTheGap = false;
    for (const auto& p : way->points)
    {
        throughTheGap = throughTheGap || (std::abs(p.y - 3.0) < 0.15 && p.x > 2.2 && p.x < 2.8);
    }
    EXPECT_TRUE(throughTheGap);
    EXPECT_GT(way->points.back().x, 4.3) << "to the opening on the right";
    EXPECT_GT(way->points.back().y, 4.0);
    EXPECT_GT(way->length, 3.0) << "round by the gap, not across the wall";
}

TEST(Frontier, NoneWhenAllTheRobotCanReachIsSeenNotEvenBeyondAWall)
{
    COccupancyGridMap2D g = unseenGrid();
    fill(g, 1, 1, 4, 4, 0.9f);  // a closed room, seen
    fill(g, 0.9, 0.9, 4.1, 1, 0.1f);
    fill(g, 0.9, 4, 4.1, 4.1, 0.1f);
    fill(g, 0.9, 0.9, 1, 4.1, 0.1f);
    fill(g, 4, 0.9, 4.1, 4.1, 0.1f);
    fill(g, 4.1, 2, 4.5, 3, 0.9f);  // floor seen through the wall, unseen round it
    EXPECT_FALSE(mapping::wayToFrontier(g, TPoint2D(3.7, 2.5)))
        << "the frontier beyond the wall is within reach as the crow flies, not for the robot";
    // a speck of unseen floor inside is not a frontier either
    fill(g, 2, 2, 2.05, 2.05, 0.5f);  // (one cell: a frontier of four)
    EXPECT_FALSE(mapping::wayToFrontier(g, TPoint2D(3.0, 3.0)));
}

TEST(Frontier, ARobotTooNearAWallStartsFromTheNearestCellWithRoom)
{
    COccupancyGridMap2D g = unseenGrid();
    fill(g, 1, 1, 4, 5, 0.9f);
    fill(g, 0.9, 1, 1, 5, 0.1f);
    const auto way = mapping::wayToFrontier(g, TPoint2D(1.15, 3.0));  // 0.15 m from the wall
    ASSERT_TRUE(way);
    EXPECT_NEAR(way->points.front().x, 1.0 + mapping::FrontierParams{}.clearance, 0.06)
        << "the clearance from the wall";
    EXPECT_FALSE(mapping::wayToFrontier(g, TPoint2D(7, 3))) << "in the unseen: nowhere to start";
}

TEST(Frontier, KeepsToTheFrontierItIsHeadingForWhileItLasts)
{
    const COccupancyGridMap2D g = corridorGrid();
    const TPoint2D from(4.9, 3.0);  // the left end a little nearer
    const auto nearest = mapping::wayToFrontier(g, from);
    ASSERT_TRUE(nearest);
    EXPECT_LT(nearest->points.back().x, 2.1) << "the nearer end";
    const auto kept = mapping::wayToFrontier(g, from, {}, TPoint2D(7.975, 3.0));
    ASSERT_TRUE(kept);
    EXPECT_GT(kept->points.back().x, 7.9) << "the end it was heading for, a little farther";
    const auto gone = mapping::wayToFrontier(g, TPoint2D(7.0, 3.0), {}, TPoint2D(9.5, 3.0));
    ASSERT_TRUE(gone);
    EXPECT_GT(gone->points.back().x, 7.9) << "a point that is no frontier changes nothing";
}

TEST(Frontier, GoesNoMoreToAFrontierGivenUpOn)
{
    const COccupancyGridMap2D g = corridorGrid();
    const TPoint2D from(4.9, 3.0);  // the left end nearer, the right end farther
    const auto other = mapping::wayToFrontier(g, from, {}, std::nullopt, {TPoint2D(2.0, 3.0)});
    ASSERT_TRUE(other);
    EXPECT_GT(other->points.back().x, 7.9) << "the left end given up on: the right one";
    const auto far = mapping::wayToFrontier(g, from, {}, std::nullopt, {TPoint2D(1.0, 3.0)});
    ASSERT_TRUE(far);
    EXPECT_LT(far->points.back().x, 2.1) << "1 m beyond the left end: it is not given up";
    EXPECT_FALSE(mapping::wayToFrontier(
        g, from, {}, std::nullopt,
        {TPoint2D(2.0, 2.5), TPoint2D(2.0, 3.5), TPoint2D(8.0, 2.5), TPoint2D(8.0, 3.5)}))
        << "both ends (2 m across) given up on: nowhere left";
}
