// SPDX-License-Identifier: BSD-3-Clause
#include "CoarseGrid.h"

#include <algorithm>
#include <vector>

namespace marco::localize::detail
{
std::shared_ptr<mrpt::maps::COccupancyGridMap2D> coarseGrid(const map::Raster& raster,
                                                            double resolution)
{
    const auto& fine = raster.grid;
    auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>(
        fine.getXMin(), fine.getXMax(), fine.getYMin(), fine.getYMax(),
        static_cast<float>(std::max(resolution, static_cast<double>(fine.getResolution()))));
    std::vector<float> least(static_cast<std::size_t>(grid->getSizeX()) * grid->getSizeY(), 1.0f);
    for (unsigned cy = 0; cy < fine.getSizeY(); ++cy)
    {
        for (unsigned cx = 0; cx < fine.getSizeX(); ++cx)
        {
            const int gx = grid->x2idx(fine.idx2x(cx)), gy = grid->y2idx(fine.idx2y(cy));
            if (gx < 0 || gy < 0 || gx >= static_cast<int>(grid->getSizeX()) ||
                gy >= static_cast<int>(grid->getSizeY()))
            {
                continue;
            }
            float& l = least[static_cast<std::size_t>(gy) * grid->getSizeX() +
                             static_cast<std::size_t>(gx)];
            l = std::min(l, fine.getCell(cx, cy));
        }
    }
    for (unsigned gy = 0; gy < grid->getSizeY(); ++gy)
    {
        for (unsigned gx = 0; gx < grid->getSizeX(); ++gx)
        {
            grid->setCell(static_cast<int>(gx), static_cast<int>(gy),
                          least[static_cast<std::size_t>(gy) * grid->getSizeX() + gx]);
        }
    }
    return grid;
}

}  // namespace marco::localize::detail
