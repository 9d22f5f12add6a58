// SPDX-License-Identifier: BSD-3-Clause
// Roadmap nodes on the medial axis of the free space (after Wilmarth, Amato and Stiller,
// "MAPRM", ICRA 1999, here computed on the grid rather than sampled): on a large map, uniform
// sampling needs thousands of nodes before links of a few metres join the far ends, while the
// medial axis already is a connected network through every corridor and round every obstacle.
//
// How (all deterministic, once per map and radius):
// 1. The free cells of the prepared map (where the robot's disc fits), on cells of up to 2 x 2
//    map cells (see findMedialAxis), are thinned to a one-cell-wide, 8-connected skeleton
//    (Zhang and Suen, CACM 1984, tracking only the cells on the moving border, so the cost
//    grows with the free area, not with area x width).
// 2. Branches that end within `min_branch` of a junction (spurs from wall noise and room
//    corners) are trimmed away.
// 3. The skeleton is walked: a node at every junction and end, and along each branch one every
//    `spacing` metres of arc; consecutive nodes along a branch are linked. Nodes closer than a
//    quarter spacing are merged (a junction spread over a few cells gives one node).
// The links are candidates like any other: the roadmap still checks them against the map.
#pragma once

#include <marco/planner/CollisionMap.h>
#include <mrpt/math/TPoint2D.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace marco::planner
{
struct MedialAxis
{
    std::vector<mrpt::math::TPoint2D> nodes;  //!< cell centres on the skeleton
    std::vector<std::pair<int, int>> links;   //!< consecutive nodes along a branch, i < j
};

/** The free-space skeleton of a prepared map as a mask (1 = skeleton cell), indexed like
 *  CollisionMap::index; spurs shorter than min_branch (m) are trimmed. */
std::vector<std::uint8_t> freeSpaceSkeleton(const CollisionMap& map, double min_branch,
                                            const core::Progress& progress = {});

/** Nodes every `spacing` metres along the skeleton (spurs under spacing / 2 trimmed). Reports
 *  progress while thinning; throws PreparationCancelled when progress says cancel.
 *  The skeleton is thinned on cells of cell_factor x cell_factor map cells; 0 (the default)
 *  picks the largest factor up to 2 whose cells are at most spacing / 12 and the safety
 *  radius a side. A coarse cell is free when any of its map cells is (so a gap one cell wide
 *  stays open; the dilated obstacles are thicker than a coarse cell, so free spaces they part
 *  stay apart); its point is the centre of its free map cell nearest its centre. */
MedialAxis findMedialAxis(const CollisionMap& map, double spacing,
                          const core::Progress& progress = {}, int cell_factor = 0);

}  // namespace marco::planner
