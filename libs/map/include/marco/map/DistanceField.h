// SPDX-License-Identifier: BSD-3-Clause
// The distance from every cell of an occupancy grid to the nearest obstacle cell, built once
// per map and shared by everything that measures clearance on it: the simulator's contact
// test, a mission's clearance measure, the planner's dilation of the obstacles.
//
// Distances are exact and Euclidean, between cell centres: the float square root of a whole
// number of squared cells, as cv::distanceTransform(DIST_L2, DIST_MASK_PRECISE) gives them.
// Written here rather than taken from OpenCV because a big map's preparation is dominated by
// it: it works in place in its output (no image of its own, one thread, whole-number squared
// distances), and the planner, the simulator and the mission measures need it without OpenCV.
#pragma once

#include <marco/map/CellRaster.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace marco::map
{
struct Raster;

/** What lies beyond the grid's edge, for the distances. */
enum class Beyond
{
    Free,     //!< nothing: only the grid's own obstacle cells count
    Obstacle  //!< obstacle cells all round: a cell of the outermost row is one cell from one
};

/** The distance (in cells) from every cell centre to the nearest obstacle cell's centre, for
 *  a grid of nx x ny cells in rows (index j·nx + i; obstacle[k] != 0 for an obstacle). `out`
 *  is resized to nx·ny; out[k] is the float square root of a whole number of squared cells.
 *  With Beyond::Free and no obstacle in the grid every cell gets a distance beyond the grid's
 *  diagonal. Meijster, Roerdink and Hesselink's two-pass algorithm (2000): a pass down the
 *  columns, then the lower envelope of parabolas along each row. `each_row`, when set, is
 *  called with the row about to be worked on in each of the two passes; an exception it
 *  throws (a cancellation) stops the transform, leaving `out` unspecified. */
void euclideanDistances(const std::uint8_t* obstacle, int nx, int ny, std::vector<float>& out,
                        Beyond beyond = Beyond::Free,
                        const std::function<void(int row)>& each_row = {});

/** A grid's obstacle cells and every cell's distance to the nearest of them. Immutable once
 *  built, so one field can be shared (std::shared_ptr<const DistanceField>) by several users
 *  and read from several threads at once. */
class DistanceField
{
public:
    /** (Default=0.5) a grid cell whose free probability is below this is an obstacle: the
     *  simulator's rule, under which unknown cells (0.5) are free. */
    static constexpr float kObstacleBelow = 0.5f;

    /** From an occupancy grid: the cells whose free probability is below obstacle_below are
     *  obstacles, and so, by default, is everything beyond the grid. */
    explicit DistanceField(const mrpt::maps::COccupancyGridMap2D& grid,
                           float obstacle_below = kObstacleBelow, Beyond beyond = Beyond::Obstacle);
    /** From a rasterised world's occupancy grid, by the same rule. */
    explicit DistanceField(const Raster& raster, float obstacle_below = kObstacleBelow,
                           Beyond beyond = Beyond::Obstacle);
    /** From obstacle cells already decided (obstacle[j·nx + i] != 0, frame.nx·frame.ny of
     *  them; std::invalid_argument otherwise); each_row as in euclideanDistances. */
    DistanceField(const CellFrame& frame, std::vector<std::uint8_t> obstacle, Beyond beyond,
                  const std::function<void(int row)>& each_row = {});

    const CellFrame& frame() const { return m_frame; }
    Beyond beyond() const { return m_beyond; }

    bool insideGrid(int i, int j) const
    {
        return i >= 0 && j >= 0 && i < m_frame.nx && j < m_frame.ny;
    }
    /** Cell (i, j) is an obstacle; (i, j) inside the grid. */
    bool obstacle(int i, int j) const { return m_obstacle[index(i, j)] != 0; }
    /** Distance from the centre of cell (i, j), inside the grid, to the nearest obstacle
     *  cell's centre, in cells (0 in an obstacle cell). */
    float cells(int i, int j) const { return m_distance[index(i, j)]; }
    /** The same in metres. */
    double metres(int i, int j) const { return static_cast<double>(cells(i, j)) * m_frame.res; }

    /** Clearance of a point, m: the distance from the centre of the cell holding it to the
     *  nearest obstacle cell's centre less half a cell (about the distance to that cell's
     *  near side), at least 0. A point beyond the grid has none (0), whatever beyond(): it is
     *  off the map. */
    double clearance(const mrpt::math::TPoint2D& p) const;
    /** A body's clearance at `pose`, m: the least clearance() of its outline points
     *  (`outline`, in the body's frame, e.g. robot::pioneer2dx::bodyOutline()) placed at the
     *  pose; 0 when any of them is off the grid; +infinity for an empty outline. */
    double bodyClearance(const mrpt::math::TPose2D& pose,
                         const std::vector<mrpt::math::TPoint2D>& outline) const;

    /** Every cell's distance in cells, row by row (index j·nx + i). */
    const std::vector<float>& cellDistances() const { return m_distance; }
    /** Every cell's obstacle flag (1 for an obstacle), row by row. */
    const std::vector<std::uint8_t>& obstacles() const { return m_obstacle; }

    std::size_t index(int i, int j) const
    {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(m_frame.nx) +
               static_cast<std::size_t>(i);
    }

private:
    CellFrame m_frame;
    Beyond m_beyond{Beyond::Obstacle};
    std::vector<std::uint8_t> m_obstacle;
    std::vector<float> m_distance;
};

}  // namespace marco::map
