// SPDX-License-Identifier: BSD-3-Clause
// The probabilistic roadmap of the thesis [6.2.1]: N nodes (the robot's position and the
// goal always in), joined to their K nearest neighbours within [min, max] connection
// distance, at most M links per node, point by point or after generating them all.
#pragma once

#include <marco/planner/CollisionMap.h>
#include <marco/planner/Passages.h>
#include <marco/planner/PlannerParams.h>

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace marco::planner
{
enum class NodeKind : std::uint8_t
{
    Start,
    Goal,
    Random,
    Window,   //!< random, inside the resolution window
    Grid,     //!< the optional regular grid
    Passage   //!< placed by the narrow-passage detector
};

struct Roadmap
{
    std::vector<mrpt::math::TPoint2D> nodes;   //!< node 0 is the start, node 1 the goal
    std::vector<NodeKind> kinds;
    std::vector<std::pair<int, int>> edges;    //!< i < j
    std::vector<std::vector<int>> neighbours;  //!< adjacency, same links as edges

    int addNode(const mrpt::math::TPoint2D& p, NodeKind kind);
    void addEdge(int i, int j);
    bool connected(int i, int j) const;
    std::size_t degree(int i) const { return neighbours[static_cast<std::size_t>(i)].size(); }
};

struct RoadmapStats
{
    std::uint64_t connection_checks{0};
    std::size_t sample_attempts{0};
};

/** Where random nodes may go: uniform over the free cells of one region (the one the robot
 *  is in: nodes elsewhere could never be reached). */
class FreeSpaceSampler
{
public:
    FreeSpaceSampler(const CollisionMap& map, int region);
    mrpt::math::TPoint2D sample(std::mt19937_64& rng) const;
    bool empty() const { return m_cells.empty(); }

private:
    const CollisionMap& m_map;
    const std::vector<std::int32_t>& m_cells;
};

/** Builds the roadmap. passages: nodes placed by findPassages (may be empty). A node is
 *  free when checker.pointFree; a link when checker.segmentFree. */
Roadmap buildRoadmap(const ValidityChecker& checker, const FreeSpaceSampler& sampler,
                     const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                     const std::vector<Passage>& passages, const map::CellFrame& bounds,
                     const RoadmapParams& params, RoadmapStats& stats);

}  // namespace marco::planner
