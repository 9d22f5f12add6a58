// SPDX-License-Identifier: BSD-3-Clause
#include "Baselines.h"

#include <mrpt/nav/planners/PlannerSimple2D.h>
#include <mrpt/poses/CPose2D.h>
#include <chrono>
#include <deque>

namespace marco::cli::bench
{
BaselineResult mrptSimple2D(const mrpt::maps::COccupancyGridMap2D& grid,
                            const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                            double robot_radius)
{
    mrpt::nav::PlannerSimple2D p;
    p.robotRadius = static_cast<float>(robot_radius);
    p.occupancyThreshold = 0.5f;
    p.minStepInReturnedPath = 0.05f;
    std::deque<mrpt::math::TPoint2D> path;
    bool notFound = true;
    const auto t0 = std::chrono::steady_clock::now();
    p.computePath(grid, mrpt::poses::CPose2D(start.x, start.y, 0),
                  mrpt::poses::CPose2D(goal.x, goal.y, 0), path, notFound);
    BaselineResult r;
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    r.found = !notFound && !path.empty();
    if (r.found)
    {
        mrpt::math::TPoint2D prev = start;
        for (const auto& q : path)
        {
            r.length += (q - prev).norm();
            prev = q;
        }
    }
    return r;
}

}  // namespace marco::cli::bench
