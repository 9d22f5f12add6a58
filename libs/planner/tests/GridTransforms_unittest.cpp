// SPDX-License-Identifier: BSD-3-Clause
// The preparation's own region labelling, held to OpenCV's answers cell for cell on seeded
// random grids of every shape (its distance transform is map::DistanceField's, tested there).
#include "RandomGrids.h"

#include <gtest/gtest.h>
#include <marco/planner/CollisionMap.h>
#include <marco/planner/GridTransforms.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <random>
#include <string_view>

using namespace marco::planner;

using marco::testsupport::RandomGrid;
using marco::testsupport::randomGrid;

TEST(LabelFreeRegions, EqualOpenCVs4ConnectedLabelsOn400RandomGrids)
{
    std::mt19937 rng(2002);
    int regions = 0;
    for (int m = 0; m < 400; ++m)
    {
        const RandomGrid g = randomGrid(rng, m);
        cv::Mat expected;
        const int count =
            cv::connectedComponents(marco::testsupport::freeImage(g), expected, 4, CV_32S) - 1;
        std::vector<std::int32_t> label{3, 3};
        std::vector<std::vector<std::int32_t>> cells(5);
        ASSERT_EQ(labelFreeRegions(g.cells.data(), g.nx, g.ny, label, cells), count)
            << "grid " << m;
        ASSERT_EQ(cells.size(), static_cast<std::size_t>(count));
        std::vector<std::vector<std::int32_t>> expectedCells(static_cast<std::size_t>(count));
        for (int j = 0; j < g.ny; ++j)
        {
            for (int i = 0; i < g.nx; ++i)
            {
                const std::int32_t k = j * g.nx + i, e = expected.at<std::int32_t>(j, i) - 1;
                ASSERT_EQ(label[static_cast<std::size_t>(k)], e)
                    << "grid " << m << " cell " << i << ", " << j;
                if (e >= 0)
                {
                    expectedCells[static_cast<std::size_t>(e)].push_back(k);
                }
            }
        }
        EXPECT_EQ(cells, expectedCells) << "grid " << m;
        regions += count;
    }
    EXPECT_GT(regions, 1500) << "the grids split into many regions";
}

TEST(GridTransforms, StopWhenCancelled)
{
    const int nx = 300, ny = 300;
    const std::vector<std::uint8_t> cells(nx * ny, 0);
    marco::core::Progress cancel;
    cancel.should_cancel = [] { return true; };
    std::vector<std::int32_t> label;
    std::vector<std::vector<std::int32_t>> regionCells;
    EXPECT_THROW(labelFreeRegions(cells.data(), nx, ny, label, regionCells, cancel),
                 PreparationCancelled);

    // the collision map's distance transform: the obstacle pass before it asks at rows 0 and
    // 256, the transform asks next; "dilating" reaches 0.6 once the transform is done
    mrpt::maps::COccupancyGridMap2D grid(0, 30, 0, 30, 0.1f);
    grid.fill(1.0f);
    int asked = 0;
    double reached = 0;
    marco::core::Progress midway;
    midway.should_cancel = [&asked] { return ++asked >= 3; };
    midway.on_report = [&reached](std::string_view, double f) { reached = std::max(reached, f); };
    EXPECT_THROW(CollisionMap(grid, 0.3, 0.75f, midway), PreparationCancelled);
    EXPECT_EQ(asked, 3);
    EXPECT_LT(reached, 0.6) << "stopped inside the distance transform";
}
