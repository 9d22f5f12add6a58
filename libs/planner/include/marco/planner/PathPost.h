// SPDX-License-Identifier: BSD-3-Clause
// After the search: redundant-node elimination [6.2.2.2], shortening, smoothing [6.2.2.3]
// checked against the map, and control points for the path follower [6.2.3].
#pragma once

#include <marco/planner/CollisionMap.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <vector>

namespace marco::planner
{
using Path = std::vector<mrpt::math::TPoint2D>;

double pathLength(const Path& p);

/** The thesis' pruning: take nodes i, i+1, i+2; if the robot can go straight from i to i+2,
 *  drop i+1; move on; repeat whole passes until nothing changes. */
Path pruneRedundant(const Path& path, const ValidityChecker& checker);

/** Pulls a free path taut: subdivides it every `step` m, keeps from each point the farthest
 *  one it sees, then slides each corner towards the line of its neighbours while both links
 *  stay free. The result is free and never longer. */
Path shortenPath(const Path& path, const ValidityChecker& checker, double step);

struct SmoothResult
{
    Path curve;             //!< sampled every sample_step (and at the exact ends)
    int repairs{0};         //!< corners tightened to keep the curve free
    bool fell_back{false};  //!< a piece had to follow the straight path itself
};

/** Uniform cubic B-spline over the path's nodes, with phantom nodes v0 = 2·v1 − v2 and
 *  v(m+1) = 2·v(m) − v(m−1) so that it starts at the robot and ends at the goal. Where a
 *  piece of the curve would touch an obstacle, the corners around it are tightened (their
 *  node repeated; three times makes the curve follow the straight path, which is free). */
SmoothResult smoothBSpline(const Path& path, const ValidityChecker& checker, double sample_step);

/** Each corner replaced by an arc of `radius` tangent to both straight pieces (smaller where
 *  the pieces are short); an arc that would touch an obstacle is shrunk until it does not. */
SmoothResult smoothCornerArcs(const Path& path, const ValidityChecker& checker, double radius,
                              double sample_step);

/** Points along a curve every `spacing` m (and the last one), with the curve's heading. */
std::vector<mrpt::math::TPose2D> controlPoints(const Path& curve, double spacing);

/** The same path with every piece cut into equal parts no longer than `step` m. */
Path subdivide(const Path& path, double step);

/** True when every consecutive pair of points is a free segment. */
bool pathFree(const Path& path, const ValidityChecker& checker);

}  // namespace marco::planner
