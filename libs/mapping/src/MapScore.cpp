// SPDX-License-Identifier: BSD-3-Clause
#include <marco/map/DistanceField.h>
#include <marco/mapping/MapScore.h>

#include <stdexcept>
#include <vector>

namespace marco::mapping
{
namespace
{
/** The truth's free cells reachable from (sx, sy) through free 4-neighbours. */
std::vector<std::uint8_t> reachable(const map::Raster& truth, int sx, int sy)
{
    const int nx = static_cast<int>(truth.width()), ny = static_cast<int>(truth.height());
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
    std::vector<std::pair<int, int>> stack{{sx, sy}};
    seen[static_cast<std::size_t>(sy) * nx + sx] = 1;
    while (!stack.empty())
    {
        const auto [x, y] = stack.back();
        stack.pop_back();
        for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        {
            const int i = x + dx, j = y + dy;
            if (i < 0 || j < 0 || i >= nx || j >= ny)
            {
                continue;
            }
            auto& s = seen[static_cast<std::size_t>(j) * nx + i];
            if (s == 0 && truth.at(static_cast<unsigned>(i), static_cast<unsigned>(j)) ==
                              map::CellClass::Free)
            {
                s = 1;
                stack.emplace_back(i, j);
            }
        }
    }
    return seen;
}
}  // namespace

MapScore scoreMap(const mrpt::maps::COccupancyGridMap2D& built_in, const map::Raster& truth,
                  const mrpt::math::TPoint2D& start, const ScoreParams& params, bool keep_cells)
{
    const auto& tg = truth.grid;
    const int sx = tg.x2idx(start.x), sy = tg.y2idx(start.y);
    const int nx = static_cast<int>(truth.width()), ny = static_cast<int>(truth.height());
    if (sx < 0 || sy < 0 || sx >= nx || sy >= ny ||
        truth.at(static_cast<unsigned>(sx), static_cast<unsigned>(sy)) != map::CellClass::Free)
    {
        throw std::invalid_argument(
            "the map is scored from where the robot started, which must "
            "be on the true map's floor");
    }
    const std::vector<std::uint8_t> floor = reachable(truth, sx, sy);

    // the built grid grown (unknown) to hold the whole truth: both are judged cell by cell on
    // the built grid's cells
    mrpt::maps::COccupancyGridMap2D built = built_in;
    built.resizeGrid(std::min(built.getXMin(), tg.getXMin()),
                     std::max(built.getXMax(), tg.getXMax()),
                     std::min(built.getYMin(), tg.getYMin()),
                     std::max(built.getYMax(), tg.getYMax()), 0.5f, false);
    const int bx = static_cast<int>(built.getSizeX()), by = static_cast<int>(built.getSizeY());
    // per built cell, what the truth has in it: 1 floor reached, 2 an obstacle, 4 a wall (an
    // obstacle cell next to reached floor)
    std::vector<std::uint8_t> inside(static_cast<std::size_t>(bx) * static_cast<std::size_t>(by),
                                     0);
    for (int j = 0; j < ny; ++j)
    {
        for (int i = 0; i < nx; ++i)
        {
            const int ci = built.x2idx(tg.idx2x(i)), cj = built.y2idx(tg.idx2y(j));
            if (ci < 0 || cj < 0 || ci >= bx || cj >= by)
            {
                continue;
            }
            auto& c = inside[static_cast<std::size_t>(cj) * bx + ci];
            if (floor[static_cast<std::size_t>(j) * nx + i] != 0)
            {
                c |= 1;
                continue;
            }
            if (truth.at(static_cast<unsigned>(i), static_cast<unsigned>(j)) ==
                map::CellClass::Free)
            {
                continue;  // floor the robot could not reach
            }
            c |= 2;
            bool wall = false;
            for (int dj = -1; dj <= 1 && !wall; ++dj)
            {
                for (int di = -1; di <= 1 && !wall; ++di)
                {
                    const int a = i + di, b = j + dj;
                    wall = a >= 0 && b >= 0 && a < nx && b < ny &&
                           floor[static_cast<std::size_t>(b) * nx + a] != 0;
                }
            }
            c |= wall ? 4 : 0;
        }
    }
    const map::DistanceField near(built, static_cast<float>(params.occupied_below),
                                  map::Beyond::Free);
    MapScore s;
    ScoreCells cells;
    if (keep_cells)
    {
        cells.nx = bx;
        cells.ny = by;
        cells.x0 = built.getXMin();
        cells.y0 = built.getYMin();
        cells.resolution = built.getResolution();
        cells.verdicts.assign(inside.size(), CellVerdict::Other);
        cells.built.resize(inside.size());
    }
    for (int cj = 0; cj < by; ++cj)
    {
        for (int ci = 0; ci < bx; ++ci)
        {
            const std::size_t k = static_cast<std::size_t>(cj) * bx + ci;
            const std::uint8_t c = inside[k];
            const float p = built.getCell(ci, cj);
            CellVerdict v = CellVerdict::Other;
            if ((c & 4) != 0)
            {
                ++s.wall_cells;
                const bool found = near.metres(ci, cj) <= params.wall_tolerance + 1e-9;
                s.walls_found += found ? 1 : 0;
                v = found ? CellVerdict::WallFound : CellVerdict::WallMissed;
            }
            else if (c == 1)  // floor only: a free cell
            {
                ++s.reachable_cells;
                const bool occupied = p < params.occupied_below;
                s.free_marked_occupied += occupied ? 1 : 0;
                s.explored_cells += std::abs(p - 0.5f) > params.seen_beyond ? 1 : 0;
                v = occupied ? CellVerdict::FloorOccupied : CellVerdict::Floor;
            }
            if (keep_cells)
            {
                cells.verdicts[k] = v;
                cells.built[k] = p;
            }
        }
    }
    if (keep_cells)
    {
        s.cells = std::move(cells);
    }
    return s;
}

}  // namespace marco::mapping
