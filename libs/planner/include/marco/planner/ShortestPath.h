// SPDX-License-Identifier: BSD-3-Clause
// A near-optimal reference for benchmarks: Lazy Theta* (Nash, Koenig, Tovey, AAAI 2010), an
// any-angle A* over the free cells of a prepared map whose links are checked with the same
// segment test as the planner, then pulled taut. Slow on purpose-free maps (it visits cells);
// meant for measuring how far planned paths are from the shortest.
#pragma once

#include <marco/planner/CollisionMap.h>
#include <marco/planner/PathPost.h>

#include <optional>

namespace marco::planner
{
/** The shortest free path from start to goal that the map's cells allow, or nullopt. */
std::optional<Path> anyAngleShortestPath(const CollisionMap& map, const mrpt::math::TPoint2D& start,
                                         const mrpt::math::TPoint2D& goal);

}  // namespace marco::planner
