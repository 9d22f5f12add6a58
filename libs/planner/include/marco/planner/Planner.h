// SPDX-License-Identifier: BSD-3-Clause
// Plans a collision-free, smooth path on a map: roadmap, search, pruning, smoothing [6].
#pragma once

#include <marco/planner/CollisionMap.h>
#include <marco/planner/GraphSearch.h>
#include <marco/planner/PathPost.h>
#include <marco/planner/PlannerParams.h>
#include <marco/planner/Roadmap.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace marco::planner
{
enum class PlanStatus
{
    Found,
    NoPath,        //!< start and goal are in separate free regions: no path exists
    StartBlocked,  //!< the robot's disc does not fit at the start
    GoalBlocked,   //!< ... nor at the goal
    NotFound,      //!< a path may exist, but the roadmap did not join start and goal
    Cancelled
};

std::string statusKey(PlanStatus s);  //!< "found", "no_path", ...

/** Milliseconds per phase. `prepare` (dilation, regions, passages, medial axis and the
 *  roadmap's base built on them) happens once per map and safety radius and is cached: it is
 *  not part of `total`. */
struct PhaseTimes
{
    double prepare{0}, roadmap{0}, search{0}, prune{0}, smooth{0}, total{0};
    /** True when this query built nothing: the prepared map of an earlier one was reused. */
    bool prepare_cached{false};
};

struct PlanResult
{
    PlanStatus status{PlanStatus::NotFound};
    std::string message;  //!< what happened, for people
    std::vector<std::string> warnings;
    std::vector<std::string> notes;  //!< information, not a problem (a repair that worked)
    mrpt::math::TPoint2D start, goal;
    double safety_radius{0};  //!< m
    Roadmap roadmap;
    Path search_path, pruned_path, smoothed_path;
    double search_length{0}, pruned_length{0}, smoothed_length{0};  //!< m
    std::vector<mrpt::math::TPose2D> control_points;
    int smoothing_repairs{0};
    PhaseTimes time_ms;
    std::uint64_t connection_checks{0};  //!< every segment checked (roadmap, pruning, smoothing)
    std::uint64_t link_checks{0};        //!< of which roadmap links
    SearchResult search;

    bool found() const { return status == PlanStatus::Found; }
};

/** Upper bound of the bytes preparing a map of nx x ny cells allocates at its peak (both
 *  prepared maps, the labelling's, passages' and medial axis' work buffers), the grid
 *  itself not included. Checked against the memory budget before anything is allocated. */
double preparationBytes(int nx, int ny);

/** Throws core::InputError (no file) when preparing a map of nx x ny cells of resolution_m
 *  would go over params.memory_budget_mb, naming the resolution that would fit. The Planner
 *  asks it before preparing; tools ask it before they rasterise, with map::rasterFrame. */
void requireWithinBudget(int nx, int ny, double resolution_m, const PreparationParams& params);

/** What a Planner's preparation is built for, taken from PlannerParams. "Switched off" is an
 *  empty optional, never a value of the setting. The parts are compared whole; each prepared
 *  product remembers the part it was built for and is rebuilt when that part differs, and a
 *  new radius rebuilds everything. */
struct PreparationKey
{
    /** The narrow passages' (RoadmapParams::passage_width, and half the longest link for the
     *  spacing of their nodes). */
    struct Passages
    {
        double width{0};    //!< m
        double spacing{0};  //!< m
        bool operator==(const Passages& o) const;
        bool operator!=(const Passages& o) const { return !(*this == o); }
    };
    /** The base roadmap's: the structure it is built on and how its links are made. */
    struct Base
    {
        std::optional<Passages> passages;    //!< none: passage_nodes is off
        std::optional<double> axis_spacing;  //!< m; none: medial_axis_nodes is off
        std::optional<double> grid_step;     //!< m; none: grid_step is 0
        double min_connection{0};            //!< m
        double max_connection{0};            //!< m
        int k_neighbours{0};
        int max_connections{0};
        ConnectionMethod method{ConnectionMethod::PointByPoint};
        bool operator==(const Base& o) const;
        bool operator!=(const Base& o) const { return !(*this == o); }
    };

    double radius{0};  //!< m, the safety radius: the prepared map
    /** m, the safety radius plus SmoothingParams::clearance: the roomy map the shortening
     *  uses; none when it does not (shorten off, or no clearance). */
    std::optional<double> roomy_radius;
    Base base;

    static PreparationKey of(const PlannerParams& params);
    bool operator==(const PreparationKey& o) const;
    bool operator!=(const PreparationKey& o) const { return !(*this == o); }
};

/** One map, many queries (OMPL's multi-query planners: setup once, solve many times, clear to
 *  start over). The first query prepares the map for its parameters (PreparationKey); later
 *  ones reuse what their parameters share with it and rebuild the rest. */
class Planner
{
public:
    explicit Planner(std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> grid);

    /** cancelled, when given, is polled between phases, inside the preparation every few
     *  rows, and by the backtracking search. */
    PlanResult plan(const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                    const PlannerParams& params, const std::function<bool()>& cancelled = {});
    /** The same, reporting the preparation's progress ("dilating", "regions", "passages",
     *  "medial axis", "roadmap", fractions 0 to 1, never decreasing) when it has to be done.
     *  Cancelled, it returns PlanStatus::Cancelled and keeps only what was finished. */
    PlanResult plan(const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                    const PlannerParams& params, const core::Progress& progress);

    /** The prepared map for the parameters, built or completed as needed (OMPL's setup; plan()
     *  calls it). Throws core::InputError when the map is over params.planner.memory_budget_mb,
     *  PreparationCancelled when progress says cancel. */
    const CollisionMap& prepared(const PlannerParams& params, double* prepare_ms = nullptr,
                                 const core::Progress& progress = {});
    /** Drops everything prepared (OMPL's clear()): the next query prepares again, as on a new
     *  Planner of the same map. A map prepared() returned before is no longer valid. */
    void clear();
    const std::vector<Passage>& passages() const { return m_passages; }
    const MedialAxis& medialAxis() const { return m_axis; }

private:
    std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> m_grid;
    // Each product and the part of the key it was built for.
    std::unique_ptr<CollisionMap> m_map;  //!< for its safetyRadius(); none: nothing prepared
    /** m_map for a larger disc, for its safetyRadius(); none: not built. */
    std::unique_ptr<CollisionMap> m_roomy;
    std::vector<Passage> m_passages;  //!< on m_map, for m_passagesFor (off: empty)
    std::optional<PreparationKey::Passages> m_passagesFor;
    MedialAxis m_axis;  //!< on m_map, for m_axisFor (off: empty)
    std::optional<double> m_axisFor;
    Roadmap m_base;                                 //!< on m_map, for m_baseFor
    std::optional<PreparationKey::Base> m_baseFor;  //!< none: not built
    bool m_lastCached{false};                       //!< the last prepared() built nothing
};

}  // namespace marco::planner
