// SPDX-License-Identifier: BSD-3-Clause
// The preparation's own distance transform and region labelling, held to OpenCV's answers
// cell for cell on seeded random grids of every shape.
#include <gtest/gtest.h>
#include <marco/planner/CollisionMap.h>
#include <marco/planner/GridTransforms.h>
#include <opencv2/imgproc.hpp>

#include <random>

using namespace marco::planner;

namespace
{
struct RandomGrid
{
    int nx, ny;
    std::vector<std::uint8_t> cells;  // 1: obstacle (or blocked)
};

/** Blobs and lone cells over a free grid; sizes from 1 x 1 up, lines and squares. */
RandomGrid randomGrid(std::mt19937& rng, int index)
{
    std::uniform_int_distribution<int> side(1, 160);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    RandomGrid g;
    g.nx = index % 7 == 0 ? 1 : side(rng);
    g.ny = index % 11 == 0 ? 1 : side(rng);
    g.cells.assign(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny), 0);
    const double lone = 0.3 * u(rng) * u(rng);
    for (auto& c : g.cells)
    {
        c = u(rng) < lone ? 1 : 0;
    }
    const int blobs = static_cast<int>(u(rng) * 20);
    for (int b = 0; b < blobs; ++b)
    {
        const int i0 = static_cast<int>(u(rng) * g.nx), j0 = static_cast<int>(u(rng) * g.ny);
        const int w = 1 + static_cast<int>(u(rng) * 30), h = 1 + static_cast<int>(u(rng) * 30);
        for (int j = j0; j < std::min(g.ny, j0 + h); ++j)
        {
            for (int i = i0; i < std::min(g.nx, i0 + w); ++i)
            {
                g.cells[static_cast<std::size_t>(j) * g.nx + i] = 1;
            }
        }
    }
    return g;
}

bool anyObstacle(const RandomGrid& g)
{
    return std::find(g.cells.begin(), g.cells.end(), 1) != g.cells.end();
}
}  // namespace

TEST(EuclideanDistances, EqualOpenCVsPreciseTransformOn400RandomGrids)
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
        cv::Mat notObstacle(g.ny, g.nx, CV_8UC1);
        for (int j = 0; j < g.ny; ++j)
        {
            for (int i = 0; i < g.nx; ++i)
            {
                notObstacle.at<std::uint8_t>(j, i) =
                    g.cells[static_cast<std::size_t>(j) * g.nx + i] ? 0 : 1;
            }
        }
        cv::Mat expected;
        cv::distanceTransform(notObstacle, expected, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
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

TEST(EuclideanDistances, WithoutObstaclesEveryCellIsBeyondTheDiagonal)
{
    const int nx = 37, ny = 5;
    const std::vector<std::uint8_t> none(nx * ny, 0);
    std::vector<float> d;
    euclideanDistances(none.data(), nx, ny, d);
    for (const float v : d)
    {
        EXPECT_GT(v, std::hypot(nx, ny));
    }
    euclideanDistances(none.data(), 0, 0, d);
    EXPECT_TRUE(d.empty());
}

TEST(LabelFreeRegions, EqualOpenCVs4ConnectedLabelsOn400RandomGrids)
{
    std::mt19937 rng(2002);
    int regions = 0;
    for (int m = 0; m < 400; ++m)
    {
        const RandomGrid g = randomGrid(rng, m);
        cv::Mat free(g.ny, g.nx, CV_8UC1);
        for (int j = 0; j < g.ny; ++j)
        {
            for (int i = 0; i < g.nx; ++i)
            {
                free.at<std::uint8_t>(j, i) =
                    g.cells[static_cast<std::size_t>(j) * g.nx + i] ? 0 : 1;
            }
        }
        cv::Mat expected;
        const int count = cv::connectedComponents(free, expected, 4, CV_32S) - 1;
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
    std::vector<float> d;
    EXPECT_THROW(euclideanDistances(cells.data(), nx, ny, d, cancel), PreparationCancelled);
    std::vector<std::int32_t> label;
    std::vector<std::vector<std::int32_t>> regionCells;
    EXPECT_THROW(labelFreeRegions(cells.data(), nx, ny, label, regionCells, cancel),
                 PreparationCancelled);
}
