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
#include <utility>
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

/** One map, many queries. Preparation for a safety radius is cached between queries. */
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

    /** The prepared map for a safety radius (m), built on first use. Throws core::InputError
     *  when the map is over params.planner.memory_budget_mb, PreparationCancelled when
     *  progress says cancel. */
    const CollisionMap& prepared(const PlannerParams& params, double* prepare_ms = nullptr,
                                 const core::Progress& progress = {});
    const std::vector<Passage>& passages() const { return m_passages; }
    const MedialAxis& medialAxis() const { return m_axis; }

private:
    std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> m_grid;
    std::unique_ptr<CollisionMap> m_map;
    std::unique_ptr<CollisionMap> m_roomy;  //!< the same map for a disc larger by clearance_mm
    double m_roomyRadius{-1};
    double m_preparedRadius{-1};
    std::vector<Passage> m_passages;
    /** (width, spacing) m_passages were found with for m_map (width -1: switched off); none
     *  when they are not for the current map. */
    std::optional<std::pair<double, double>> m_passageKey;
    MedialAxis m_axis;
    std::optional<double> m_axisKey;  //!< spacing of m_axis (-1: switched off), as m_passageKey
    Roadmap m_base;
    std::string m_baseKey;     //!< the parameters m_base was built with
    bool m_lastCached{false};  //!< the last prepared() built nothing
};

}  // namespace marco::planner
