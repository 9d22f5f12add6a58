// SPDX-License-Identifier: BSD-3-Clause
// The distance field: held to brute force and to OpenCV's precise transform cell for cell on
// seeded random grids, its grid rule, and the clearance of points and bodies.
#include "RandomGrids.h"

#include <gtest/gtest.h>
#include <marco/map/DistanceField.h>
#include <marco/map/Rasterizer.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

using namespace marco::map;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

using marco::testsupport::RandomGrid;
using marco::testsupport::randomGrid;

namespace
{
bool anyObstacle(const RandomGrid& g)
{
    return std::find(g.cells.begin(), g.cells.end(), 1) != g.cells.end();
}

/** The least squared distance from (i, j) to an obstacle cell, looking at every cell (and,
 *  walled, the ring of cells just beyond the grid); -1 for none. */
std::int64_t bruteForce2(const RandomGrid& g, int i, int j, bool walled)
{
    std::int64_t best = -1;
    const auto consider = [&](int a, int b)
    {
        const std::int64_t d2 =
            static_cast<std::int64_t>(a - i) * (a - i) + static_cast<std::int64_t>(b - j) * (b - j);
        if (best < 0 || d2 < best)
        {
            best = d2;
        }
    };
    for (int b = -1; b <= g.ny; ++b)
    {
        for (int a = -1; a <= g.nx; ++a)
        {
            const bool inside = a >= 0 && b >= 0 && a < g.nx && b < g.ny;
            if (inside ? g.cells[static_cast<std::size_t>(b) * g.nx + a] != 0 : walled)
            {
                consider(a, b);
            }
        }
    }
    return best;
}

/** A grid of free cells, `res` m, from (0, 0) to (w, h). */
mrpt::maps::COccupancyGridMap2D freeGrid(float w, float h, float res)
{
    mrpt::maps::COccupancyGridMap2D g(0, w, 0, h, res);
    g.fill(1.0f);
    return g;
}
}  // namespace

TEST(DistanceField, EqualsBruteForceOn600SmallRandomGridsEitherSideOfTheEdge)
{
    std::mt19937 rng(2101);
    int compared = 0, beyondNearer = 0;
    for (int m = 0; m < 600; ++m)
    {
        const RandomGrid g = randomGrid(rng, m, 24, 5);
        for (const Beyond beyond : {Beyond::Free, Beyond::Obstacle})
        {
            const bool walled = beyond == Beyond::Obstacle;
            std::vector<float> d;
            euclideanDistances(g.cells.data(), g.nx, g.ny, d, beyond);
            ASSERT_EQ(d.size(), g.cells.size());
            for (int j = 0; j < g.ny; ++j)
            {
                for (int i = 0; i < g.nx; ++i)
                {
                    const float got = d[static_cast<std::size_t>(j) * g.nx + i];
                    const std::int64_t want2 = bruteForce2(g, i, j, walled);
                    if (want2 < 0)
                    {
                        ASSERT_GT(got, std::hypot(g.nx, g.ny)) << "grid " << m;
                        continue;
                    }
                    ASSERT_EQ(got, std::sqrt(static_cast<float>(want2)))
                        << "grid " << m << " (" << g.nx << " x " << g.ny << ") cell " << i << ", "
                        << j << (walled ? ", walled" : ", open");
                    beyondNearer += walled && want2 < bruteForce2(g, i, j, false);
                }
            }
            ++compared;
        }
    }
    EXPECT_EQ(compared, 1200);
    EXPECT_GT(beyondNearer, 10000) << "the edge is often the nearest obstacle";
}

TEST(DistanceField, EqualsOpenCVsPreciseTransformOn400RandomGrids)
{
    std::mt19937 rng(2001);
    int compared = 0, positive = 0;
    for (int m = 0; m < 400; ++m)
    {
        const RandomGrid g = randomGrid(rng, m);
        if (!anyObstacle(g))
        {
            continue;  // (no obstacle: see the next test)
        }
        cv::Mat expected;
        cv::distanceTransform(marco::testsupport::freeImage(g), expected, cv::DIST_L2,
                              cv::DIST_MASK_PRECISE, CV_32F);
        std::vector<float> ours{7.0f};  // (stale contents are replaced)
        euclideanDistances(g.cells.data(), g.nx, g.ny, ours);
        ASSERT_EQ(ours.size(), g.cells.size());
        for (int j = 0; j < g.ny; ++j)
        {
            for (int i = 0; i < g.nx; ++i)
            {
                const float d = ours[static_cast<std::size_t>(j) * g.nx + i];
                ASSERT_EQ(d, expected.at<float>(j, i))
                    << "grid " << m << " (" << g.nx << " x " << g.ny << ") cell " << i << ", " << j;
                positive += d > 0;
            }
        }
        ++compared;
    }
    EXPECT_GT(compared, 350);
    EXPECT_GT(positive, 100000) << "the grids have free cells far from obstacles too";
}

TEST(DistanceField, WithoutObstaclesEveryCellIsBeyondTheDiagonalOrNearTheEdge)
{
    const int nx = 37, ny = 5;
    const std::vector<std::uint8_t> none(nx * ny, 0);
    std::vector<float> d;
    euclideanDistances(none.data(), nx, ny, d);
    for (const float v : d)
    {
        EXPECT_GT(v, std::hypot(nx, ny));
    }
    euclideanDistances(none.data(), nx, ny, d, Beyond::Obstacle);
    EXPECT_EQ(d[0], 1.0f);
    EXPECT_EQ(d[2 * nx + 18], 3.0f) << "the middle of 5 rows: 3 from either long side";
    euclideanDistances(none.data(), 0, 0, d);
    EXPECT_TRUE(d.empty());
}

TEST(DistanceField, EachRowIsAskedInBothPassesAndCanStopTheTransform)
{
    const int nx = 4, ny = 3;
    const std::vector<std::uint8_t> cells(nx * ny, 0);
    std::vector<int> rows;
    std::vector<float> d;
    euclideanDistances(cells.data(), nx, ny, d, Beyond::Free, [&](int j) { rows.push_back(j); });
    EXPECT_EQ(rows, (std::vector<int>{0, 1, 2, 2, 1, 0}));
    struct Stop
    {
    };
    EXPECT_THROW(euclideanDistances(cells.data(), nx, ny, d, Beyond::Free,
                                    [](int j)
                                    {
                                        if (j == 2)
                                        {
                                            throw Stop{};
                                        }
                                    }),
                 Stop);
}

TEST(DistanceField, FromAGridObstaclesAreCellsBelowTheThresholdAndUnknownIsFree)
{
    auto grid = freeGrid(1.0f, 0.5f, 0.1f);
    ASSERT_EQ(grid.getSizeX(), 10u);
    ASSERT_EQ(grid.getSizeY(), 5u);
    grid.setCell(2, 2, 0.0f);  // occupied
    grid.setCell(7, 2, 0.5f);  // unknown
    grid.setCell(9, 4, 0.3f);
    const DistanceField f(grid, DistanceField::kObstacleBelow, Beyond::Free);
    EXPECT_EQ(f.frame().nx, 10);
    EXPECT_EQ(f.frame().ny, 5);
    EXPECT_DOUBLE_EQ(f.frame().res, grid.getResolution());
    EXPECT_TRUE(f.obstacle(2, 2));
    EXPECT_FALSE(f.obstacle(7, 2)) << "unknown is free by the simulator's rule";
    EXPECT_TRUE(f.obstacle(9, 4));
    EXPECT_EQ(f.cells(2, 2), 0.0f);
    EXPECT_EQ(f.cells(5, 2), 3.0f);
    EXPECT_EQ(f.cells(0, 0), std::sqrt(8.0f));
    EXPECT_NEAR(f.metres(5, 2), 0.3, 1e-6);

    const DistanceField strict(grid, 0.6f, Beyond::Free);
    EXPECT_TRUE(strict.obstacle(7, 2)) << "a higher threshold takes unknown cells in";
    EXPECT_EQ(strict.cells(5, 2), 2.0f);

    const DistanceField walled(grid);
    EXPECT_EQ(walled.beyond(), Beyond::Obstacle);
    EXPECT_EQ(walled.cells(0, 0), 1.0f);
    EXPECT_EQ(walled.cells(5, 2), 3.0f) << "3 from the obstacle and from the edge";
    EXPECT_EQ(walled.cellDistances().size(), 50u);
    EXPECT_EQ(walled.obstacles().size(), 50u);
}

TEST(DistanceField, ARasterIsMeasuredByItsGrid)
{
    Raster r;
    r.grid = freeGrid(1.0f, 1.0f, 0.1f);
    r.grid.setCell(4, 4, 0.0f);
    const DistanceField f(r);
    EXPECT_TRUE(f.obstacle(4, 4));
    EXPECT_EQ(f.cells(4, 6), 2.0f);
}

TEST(DistanceField, RefusesAMaskThatDoesNotFitItsFrame)
{
    const CellFrame frame{0, 0, 0.1, 4, 3};
    EXPECT_THROW(DistanceField(frame, std::vector<std::uint8_t>(11, 0), Beyond::Free),
                 std::invalid_argument);
    EXPECT_THROW(
        DistanceField(CellFrame{0, 0, 0, 4, 3}, std::vector<std::uint8_t>(12, 0), Beyond::Free),
        std::invalid_argument);
    EXPECT_NO_THROW(DistanceField(frame, std::vector<std::uint8_t>(12, 0), Beyond::Free));
}

TEST(DistanceField, APointsClearanceIsToTheNearSideOfTheNearestObstacleCell)
{
    auto grid = freeGrid(2.0f, 1.0f, 0.1f);
    for (int j = 0; j < 10; ++j)
    {
        grid.setCell(15, j, 0.0f);  // a wall at x = 1.5 to 1.6
    }
    const DistanceField f(grid, DistanceField::kObstacleBelow, Beyond::Free);
    EXPECT_NEAR(f.clearance({1.03, 0.52}), 0.45, 1e-6) << "cell 10: 5 cells less half a cell";
    EXPECT_EQ(f.clearance({1.55, 0.5}), 0.0) << "in the wall";
    EXPECT_NEAR(f.clearance({1.45, 0.5}), 0.05, 1e-6);
    EXPECT_EQ(f.clearance({-0.01, 0.5}), 0.0) << "off the grid";
    EXPECT_EQ(f.clearance({1.0, 1.01}), 0.0) << "off the grid";
    EXPECT_EQ(f.clearance({std::nan(""), 0.5}), 0.0);
}

TEST(DistanceField, ABodysClearanceIsItsOutlinesNearestApproach)
{
    // a wall from x = 2.00 to 2.10 across a 1 cm grid; a 44 x 38 cm box body, its reference
    // point 17.5 cm behind the front, outline points 1 cm apart
    auto grid = freeGrid(3.0f, 2.0f, 0.01f);
    for (int j = 0; j < static_cast<int>(grid.getSizeY()); ++j)
    {
        for (int i = 200; i < 210; ++i)
        {
            grid.setCell(i, j, 0.0f);
        }
    }
    const DistanceField f(grid);
    const double front = 0.175, rear = -0.265, half = 0.19;
    std::vector<TPoint2D> outline;
    for (int k = 0; k <= 44; ++k)
    {
        outline.emplace_back(rear + 0.01 * k, half);
        outline.emplace_back(rear + 0.01 * k, -half);
    }
    for (int k = 0; k <= 38; ++k)
    {
        outline.emplace_back(front, -half + 0.01 * k);
        outline.emplace_back(rear, -half + 0.01 * k);
    }
    const double cell = 0.01;
    // facing the wall: the front is nearest; turned half round, the rear; sideways, a side
    EXPECT_NEAR(f.bodyClearance({1.5, 1.0, 0}, outline), 2.0 - (1.5 + front), cell);
    EXPECT_NEAR(f.bodyClearance({1.5, 1.0, M_PI}, outline), 2.0 - (1.5 - rear), cell);
    EXPECT_NEAR(f.bodyClearance({1.5, 1.0, M_PI / 2}, outline), 2.0 - (1.5 + half), cell);
    EXPECT_NEAR(f.bodyClearance({1.5, 1.0, -M_PI / 2}, outline), 2.0 - (1.5 + half), cell);
    // turned 30 degrees: the front corner on the wall's side leads
    const TPose2D turned(1.5, 1.0, M_PI / 6);
    EXPECT_NEAR(f.bodyClearance(turned, outline), 2.0 - turned.composePoint({front, -half}).x,
                cell);
    // the least of its points' clearances, each where the pose puts it
    const TPose2D pose(1.2, 0.9, 0.4);
    double least = 1e9;
    for (const auto& p : outline)
    {
        least = std::min(least, f.clearance(pose.composePoint(p)));
    }
    EXPECT_DOUBLE_EQ(f.bodyClearance(pose, outline), least);
    // touching, off the map, and no outline at all
    EXPECT_EQ(f.bodyClearance({2.005 - front, 1.0, 0}, outline), 0.0) << "its front in the wall";
    EXPECT_EQ(f.bodyClearance({0.1, 1.0, 0}, outline), 0.0) << "its rear is off the grid";
    EXPECT_EQ(f.bodyClearance({1.5, 1.0, 0}, {}), std::numeric_limits<double>::infinity());
}
