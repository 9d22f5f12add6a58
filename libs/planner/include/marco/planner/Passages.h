// SPDX-License-Identifier: BSD-3-Clause
// A deterministic narrow-passage detector: uniform sampling almost never lands a node inside
// a door only a few centimetres wider than the robot, so the roadmap gets nodes there.
//
// A free cell (one where the robot's disc fits) is "pinched" when the run of free cells
// through it, along one of four directions (horizontal, vertical, both diagonals), is shorter
// than the passage width. Pinched cells are grouped (8-connected); each group gets nodes on
// its axis (principal direction of its cells): on its ridge (farthest from the obstacles)
// every `spacing` metres, and one beyond each end, `extension` metres out, so that the
// passage joins the open space on both sides.
#pragma once

#include <marco/planner/CollisionMap.h>
#include <mrpt/math/TPoint2D.h>

#include <cstdint>
#include <vector>

namespace marco::planner
{
struct Passage
{
    std::vector<mrpt::math::TPoint2D> nodes;  //!< ordered along the axis; consecutive ones join
};

/** The pinched cells (1) of a prepared map for a passage width (m), indexed like
 *  CollisionMap::index: what findPassages groups. */
std::vector<std::uint8_t> pinchedCells(const CollisionMap& map, double width);

/** Finds the narrow passages of a prepared map. width, extension and spacing in metres.
 *  Throws PreparationCancelled when progress says cancel. */
std::vector<Passage> findPassages(const CollisionMap& map, double width, double extension,
                                  double spacing, const core::Progress& progress = {});

}  // namespace marco::planner
