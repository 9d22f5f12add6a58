// SPDX-License-Identifier: BSD-3-Clause
// The probabilistic roadmap of the thesis [6.2.1]: N nodes (the robot's position and the
// goal always in), joined to their K nearest neighbours within [min, max] connection
// distance, at most M links per node, point by point or after generating them all.
#pragma once

#include <marco/planner/CollisionMap.h>
#include <marco/planner/MedialAxis.h>
#include <marco/planner/Passages.h>
#include <marco/planner/PlannerParams.h>

#include <boost/container/small_vector.hpp>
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
    Window,     //!< random, inside the resolution window
    Grid,       //!< the optional regular grid
    Passage,    //!< placed by the narrow-passage detector
    MedialAxis  //!< on the medial axis of the free space
};

struct RoadmapStats;

struct Roadmap
{
    enum class Link : std::uint8_t
    {
        Unchecked,  //!< a candidate link, not checked yet (lazy checking)
        Free,
        Blocked  //!< checked and found blocked; ignored by searches
    };
    std::vector<mrpt::math::TPoint2D> nodes;  //!< node 0 is the start, node 1 the goal
    std::vector<NodeKind> kinds;
    std::vector<std::pair<int, int>> edges;  //!< i < j
    std::vector<Link> links;                 //!< per edge
    /** A node's neighbours, held inline up to a typical degree (no allocation per node when
     *  a roadmap is built or copied). */
    using Adjacency = boost::container::small_vector<int, 12>;
    std::vector<Adjacency> neighbours;       //!< adjacency (blocked links left out)
    std::vector<Adjacency> neighbour_edges;  //!< parallel to neighbours: the edge index

    int addNode(const mrpt::math::TPoint2D& p, NodeKind kind);
    void addEdge(int i, int j, Link state = Link::Free);
    bool connected(int i, int j) const;
    std::size_t degree(int i) const { return neighbours[static_cast<std::size_t>(i)].size(); }
    /** Index of the link i-j in edges, or -1. */
    int findEdge(int i, int j) const;
    /** Marks a link blocked and takes it out of the adjacency (edges keep their indices). */
    void removeEdge(int index);
    /** True when i and j are joined through links not known to be blocked (free or still
     *  unchecked): without it no search can succeed, so none needs to run. */
    bool mayConnect(int i, int j) const;
    /** Usable by a search: free, or unchecked and found free by checker now (lazy). */
    bool linkUsable(int i, int j, const ValidityChecker& checker, RoadmapStats& stats);
    /** Keeps only the links known to be free (after lazy checking): edges, links and the
     *  adjacency then hold the same links. */
    void keepCheckedEdges();
};

struct RoadmapStats
{
    std::uint64_t connection_checks{0};  //!< roadmap links checked against the map
};

/** Where random nodes may go: uniform over the free cells of one region (the one the robot
 *  is in: nodes elsewhere could never be reached). */
class FreeSpaceSampler
{
public:
    FreeSpaceSampler(const CollisionMap& map, int region);
    mrpt::math::TPoint2D sample(std::mt19937_64& rng) const;
    bool empty() const { return m_cells.empty(); }
    /** Area of the region, m². */
    double area() const;
    /** Area of the whole map, m², and its frame. */
    double boundsArea() const;
    const map::CellFrame& frame() const;

private:
    const CollisionMap& m_map;
    const std::vector<std::int32_t>& m_cells;
};

/** Checks the links of a node path that are still unchecked; drops the blocked ones and
 *  returns false, or returns true when the whole path is free. */
bool checkPathLinks(Roadmap& rm, const std::vector<int>& path, const ValidityChecker& checker,
                    RoadmapStats& stats);

/** Adds `count` random nodes to a roadmap, point by point: each tries to join its K nearest
 *  nodes (all of them, old and new). rng carries on the roadmap's random stream. */
void growRoadmap(Roadmap& rm, const ValidityChecker& checker, const FreeSpaceSampler& sampler,
                 const RoadmapParams& params, std::mt19937_64& rng, int count, RoadmapStats& stats);

/** The part of the roadmap that depends on the map alone, built once per map and radius:
 *  the passage, medial-axis and grid nodes, joined along their chains and to their K nearest
 *  (every link checked). Nodes 0 and 1 are placeholders for the start and the goal. */
Roadmap buildBaseRoadmap(const ValidityChecker& checker, const std::vector<Passage>& passages,
                         const MedialAxis& axis, const map::CellFrame& bounds,
                         const RoadmapParams& params);

/** Builds the roadmap of one query: the base, the start, the goal and N - 2 random nodes
 *  (those of the resolution window first), each joined to its K nearest. A node is free when
 *  checker.pointFree; a link when checker.segmentFree (lazily: left unchecked). */
Roadmap buildRoadmap(const ValidityChecker& checker, const FreeSpaceSampler& sampler,
                     const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                     const Roadmap& base, const RoadmapParams& params, RoadmapStats& stats);

}  // namespace marco::planner
