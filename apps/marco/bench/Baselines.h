// SPDX-License-Identifier: BSD-3-Clause
// Other planners run side by side with ours in `marco bench plan`.
#pragma once

#include <marco/planner/CollisionMap.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>

#include <cstddef>

namespace marco::cli::bench
{
struct BaselineResult
{
    bool found{false};
    double ms{0};
    double length{0};        //!< m
    std::size_t samples{0};  //!< roadmap milestones (OMPL)
};

/** OMPL's PRM with the planner's own validity checker (point and segment tests of the
 *  prepared map), k nearest neighbours, until it finds a path, reaches `samples` milestones
 *  (0: no limit) or the time limit; then OMPL's path simplifier. */
BaselineResult omplPrm(const planner::CollisionMap& map, const mrpt::math::TPoint2D& start,
                       const mrpt::math::TPoint2D& goal, std::size_t samples, unsigned k,
                       double time_limit_s);

/** Seeds OMPL's random number generator; call once, before the first omplPrm. */
void seedOmpl(unsigned seed);

/** MRPT's PlannerSimple2D (wavefront on the grid, its own inflation by the robot radius). */
BaselineResult mrptSimple2D(const mrpt::maps::COccupancyGridMap2D& grid,
                            const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                            double robot_radius);

}  // namespace marco::cli::bench
