// SPDX-License-Identifier: BSD-3-Clause
// Frontier exploration on a map being built (Yamauchi, "A frontier-based approach for
// autonomous exploration", 1997): the way from the robot to the nearest edge between the
// floor the sonars have seen free and what they have not seen yet, over free floor with room
// for the robot. An explorer that drives these ways sees the whole of what it can reach.
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace marco::mapping
{
struct FrontierParams
{
    /** m (Default=300 mm) the way keeps the robot's centre this far from every obstacle cell:
     *  the Pioneer 2-DX's half diagonal (290 mm). More shuts the passages a map built from
     *  sonars narrows with its stray arcs (on the office's exploration 350 mm left the way
     *  into its far corner shut on most seeds). */
    double clearance{0.3};
    /** m (Default=220 mm: the 2-DX's half width, 190 mm, and a margin) when no way keeps the
     *  clearance, one that keeps this: a map built from sonars narrows a passage with stray
     *  arcs, which the beams wear away as the robot comes near. */
    double min_clearance{0.22};
    /** m (Default=700 mm) nearer obstacles than this make a cell dearer to cross, the more so
     *  the nearer: the way keeps to the middle of a passage when it can. */
    double preferred_clearance{0.7};
    /** (Default=0.35) a cell less likely free than this is an obstacle (the importer's rule). */
    double occupied_below{0.35};
    /** (Default=0.02) a cell within this of 0.5 has not been seen. */
    double unseen_within{0.02};
    /** m (Default=600 mm) the way ends this near the frontier: the sonars see on from there
     *  (the frontier itself is often along an arc of echoes, with no room to stand on). */
    double reach{0.6};
    /** (Default=8) a frontier of fewer connected cells is a speck, not somewhere to go. */
    std::size_t min_frontier_cells{8};
    /** (Default=0.6) the way to the frontier the robot is heading for counts as this share of
     *  its cost against the others, so that it does not swap between two about as near. */
    double stick{0.6};
    /** m (Default=200 mm) between two points of the way returned. */
    double way_step{0.2};
    /** m (Default=800 mm) a frontier within this of a point given up on (wayToFrontier's
     *  `given_up`: one the robot could not reach) is not gone to. */
    double given_up_radius{0.8};
};

struct FrontierWay
{
    /** From the robot (its nearest cell with room) to a cell within reach of the frontier,
     *  about way_step apart, then the frontier's nearest cell: the way on into the unseen. */
    std::vector<mrpt::math::TPoint2D> points;
    double length{0};               //!< m, along the cells crossed (to the frontier's excluded)
    std::size_t frontier_cells{0};  //!< of the frontier it ends on
};

/** The way to the nearest frontier (by the way's cost) from `from`, in the grid's frame, with
 *  the clearance asked, else with the least; nullopt when no frontier can be reached with
 *  either (all seen, or the robot boxed in). heading_for: the end of the way it is on (the
 *  frontier it was given), whose way is preferred while that frontier lasts. given_up: points
 *  (the grid's frame) the robot failed to reach, whose frontier within given_up_radius is not
 *  gone to again (a passage the map leaves open that the robot cannot pass). A robot standing
 *  nearer an obstacle than the clearance starts from the nearest cell with room within one
 *  clearance of it. */
std::optional<FrontierWay> wayToFrontier(
    const mrpt::maps::COccupancyGridMap2D& grid, const mrpt::math::TPoint2D& from,
    const FrontierParams& params = {},
    const std::optional<mrpt::math::TPoint2D>& heading_for = std::nullopt,
    const std::vector<mrpt::math::TPoint2D>& given_up = {});

}  // namespace marco::mapping
