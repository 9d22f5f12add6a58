// SPDX-License-Identifier: BSD-3-Clause
// A built map scored against the true one: how much of the walls it found, how much free
// floor it wrongly made an obstacle, and how much of the floor the robot could reach it saw.
#pragma once

#include <marco/map/Rasterizer.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace marco::mapping
{
struct ScoreParams
{
    /** m (Default=150 mm) a wall cell is found when a built obstacle cell is this near. */
    double wall_tolerance{0.15};
    /** (Default=0.35) a built cell less likely free than this is an obstacle (the importer's
     *  map::RasterParams::raster_occupied_below). */
    double occupied_below{0.35};
    /** (Default=0.02) a built cell this far from 0.5 has been seen. */
    double seen_beyond{0.02};
};

/** Counted on the built grid's cells, the truth resampled onto them: a cell is a wall when
 *  it holds an obstacle cell of the truth next to floor the robot could reach (8-neighbours,
 *  at the truth's cell), and free when all it holds is such floor. */
/** What the score made of one cell of the built grid (grown to hold the truth). */
enum class CellVerdict : std::uint8_t
{
    Other,          //!< neither a wall nor reachable floor in the truth
    WallFound,      //!< a wall with a built obstacle within the tolerance
    WallMissed,     //!< a wall without
    Floor,          //!< reachable floor, not marked an obstacle
    FloorOccupied,  //!< reachable floor marked an obstacle
};

/** The verdict of every cell, for a picture: row by row from (x0, y0), the lower-left corner. */
struct ScoreCells
{
    int nx{0}, ny{0};
    double x0{0}, y0{0}, resolution{0};  //!< m
    std::vector<CellVerdict> verdicts;   //!< [j * nx + i]
    std::vector<float> built;            //!< the built grid's free probability, same cells
};

struct MapScore
{
    std::size_t wall_cells{0};   //!< the truth's walls
    std::size_t walls_found{0};  //!< of them with a built obstacle within wall_tolerance
    /** The truth's free cells, all floor the robot could reach from where it started
     *  (4-neighbours, at the truth's cell). */
    std::size_t reachable_cells{0};
    std::size_t free_marked_occupied{0};  //!< of them an obstacle in the built map
    std::size_t explored_cells{0};        //!< of them seen in the built map
    /** Filled when asked (scoreMap's cells argument). */
    std::optional<ScoreCells> cells;

    double wallShare() const { return share(walls_found, wall_cells); }
    double falseShare() const { return share(free_marked_occupied, reachable_cells); }
    double exploredShare() const { return share(explored_cells, reachable_cells); }

private:
    static double share(std::size_t a, std::size_t b)
    {
        return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
    }
};

/** built against truth (both in the world's frame), the reachable floor flooded from start;
 *  beyond the built grid is unknown. keep_cells: the result carries every cell's verdict.
 *  Throws std::invalid_argument when start is not on a free cell of the truth. */
MapScore scoreMap(const mrpt::maps::COccupancyGridMap2D& built, const map::Raster& truth,
                  const mrpt::math::TPoint2D& start, const ScoreParams& params = {},
                  bool keep_cells = false);

}  // namespace marco::mapping
