// SPDX-License-Identifier: BSD-3-Clause
// Seeded random obstacle grids for the tests that hold the whole-grid transforms (distances,
// regions) to a reference cell for cell, and the grids as OpenCV images.
#pragma once

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace marco::testsupport
{
struct RandomGrid
{
    int nx, ny;
    std::vector<std::uint8_t> cells;  //!< row by row; 1: obstacle (or blocked)
};

/** Blobs (rectangles up to max_blob cells a side) and lone cells over a free grid of 1 to
 *  max_side cells a side; every 7th index one column wide, every 11th one row high. */
inline RandomGrid randomGrid(std::mt19937& rng, int index, int max_side = 160, int max_blob = 30)
{
    std::uniform_int_distribution<int> side(1, max_side);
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
        const int w = 1 + static_cast<int>(u(rng) * max_blob),
                  h = 1 + static_cast<int>(u(rng) * max_blob);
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

/** The grid as an 8-bit image, 1 on free cells and 0 on obstacles (OpenCV's distance
 *  transform measures to the zeros; its labelling labels the non-zeros). */
inline cv::Mat freeImage(const RandomGrid& g)
{
    cv::Mat free(g.ny, g.nx, CV_8UC1);
    for (int j = 0; j < g.ny; ++j)
    {
        for (int i = 0; i < g.nx; ++i)
        {
            free.at<std::uint8_t>(j, i) = g.cells[static_cast<std::size_t>(j) * g.nx + i] ? 0 : 1;
        }
    }
    return free;
}

}  // namespace marco::testsupport
