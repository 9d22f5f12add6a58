// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/planner/Passages.h>
#include <marco/planner/Planner.h>

#include <chrono>
#include <cmath>
#include <future>
#include <random>
#include <tuple>

namespace marco::planner
{
namespace
{
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}
std::string mm(double m)
{
    return core::formatNumber(m2mm(m), 0);
}
}  // namespace

std::string statusKey(PlanStatus s)
{
    switch (s)
    {
        case PlanStatus::Found:
            return "found";
        case PlanStatus::NoPath:
            return "no_path";
        case PlanStatus::StartBlocked:
            return "start_blocked";
        case PlanStatus::GoalBlocked:
            return "goal_blocked";
        case PlanStatus::NotFound:
            return "not_found";
        case PlanStatus::Cancelled:
            return "cancelled";
    }
    return "unknown";
}

double preparationBytes(int nx, int ny)
{
    // bytes per cell at the peak, by what is alive then (see CollisionMap, GridTransforms,
    // findPassages, findMedialAxis): the prepared map keeps obstacles 1, distances 4, blocked
    // 1, regions 4, region cells 4 at most; the roomy map's blocked cells 1. On top, the
    // largest of the passing buffers: the labelling's runs (16 bytes a run, at most one run
    // for two cells: 8), the passages (pinched 1, their list 4, their groups 4 + 8, at most)
    // or the medial axis (mask 1, three cell lists of 4 at most, visited 1).
    constexpr double persistent = 1 + 4 + 1 + 4 + 4 + 1;
    constexpr double passing = 1 + 4 + 12;
    const double cells = static_cast<double>(nx) * static_cast<double>(ny);
    return cells * (persistent + passing) + 16e6;  // + 16 MB for the roadmaps and lists
}

namespace
{
/** "5.1 GB" or "730 MB". */
std::string bytesText(double bytes)
{
    return bytes >= 1e9 ? core::formatNumber(bytes / 1e9, 1) + " GB"
                        : core::formatNumber(bytes / 1e6, 0) + " MB";
}
}  // namespace

void requireWithinBudget(int nx, int ny, double resolution_m, const PreparationParams& params)
{
    const double need = preparationBytes(nx, ny);
    const double budget = params.memory_budget_mb * 1e6;
    if (need > budget)
    {
        // memory grows with the cells, as 1 / resolution²: the resolution that fits
        const double res = m2mm(resolution_m), fixed = preparationBytes(0, 0);
        const std::string advice =
            budget > fixed
                ? "try --resolution " +
                      core::formatNumber(
                          std::ceil(res * std::sqrt((need - fixed) / (budget - fixed)) * 1.02), 0) +
                      " or coarser ([raster] resolution_mm)"
                : "raise the budget";
        throw core::InputError("", 0,
                               "planning this map at " + core::formatNumber(res, 3) +
                                   " mm would need about " + bytesText(need) + ", over the " +
                                   bytesText(budget) + " budget ([planner] memory_budget_mb); " +
                                   advice);
    }
}

bool PreparationKey::Passages::operator==(const Passages& o) const
{
    return std::tie(width, spacing) == std::tie(o.width, o.spacing);
}

bool PreparationKey::Base::operator==(const Base& o) const
{
    return std::tie(passages, axis_spacing, grid_step, min_connection, max_connection, k_neighbours,
                    max_connections, method) ==
           std::tie(o.passages, o.axis_spacing, o.grid_step, o.min_connection, o.max_connection,
                    o.k_neighbours, o.max_connections, o.method);
}

bool PreparationKey::operator==(const PreparationKey& o) const
{
    return std::tie(radius, roomy_radius, base) == std::tie(o.radius, o.roomy_radius, o.base);
}

PreparationKey PreparationKey::of(const PlannerParams& params)
{
    const RoadmapParams& rp = params.roadmap;
    const SmoothingParams& sp = params.smoothing;
    PreparationKey k;
    k.radius = params.robot.safety_radius;
    if (sp.shorten && sp.clearance > 0)
    {
        k.roomy_radius = k.radius + sp.clearance;
    }
    if (rp.passage_nodes)
    {
        k.base.passages = Passages{rp.passage_width, 0.5 * rp.max_connection};
    }
    if (rp.medial_axis_nodes)
    {
        k.base.axis_spacing = rp.medial_axis_spacing;
    }
    if (rp.grid_step > 0)
    {
        k.base.grid_step = rp.grid_step;
    }
    k.base.min_connection = rp.min_connection;
    k.base.max_connection = rp.max_connection;
    k.base.k_neighbours = rp.k_neighbours;
    k.base.max_connections = rp.max_connections;
    k.base.method = rp.method;
    return k;
}

Planner::Planner(std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> grid)
    : m_grid(std::move(grid))
{
}

void Planner::clear()
{
    // the empty passages and axis are those of "switched off", as their keys say
    m_map.reset();
    m_roomy.reset();
    m_passages.clear();
    m_passagesFor.reset();
    m_axis = MedialAxis{};
    m_axisFor.reset();
    m_base = Roadmap{};
    m_baseFor.reset();
    m_lastCached = false;
}

const CollisionMap& Planner::prepared(const PlannerParams& params, double* prepare_ms,
                                      const core::Progress& progress)
{
    const PreparationKey key = PreparationKey::of(params);
    const auto t0 = Clock::now();
    bool built = false;
    auto cancelPoint = [&]
    {
        if (progress.cancelled())
        {
            throw PreparationCancelled{};
        }
    };
    if (!m_map || m_map->safetyRadius() != key.radius)
    {
        requireWithinBudget(static_cast<int>(m_grid->getSizeX()),
                            static_cast<int>(m_grid->getSizeY()), m_grid->getResolution(),
                            params.planner);
        clear();  // everything is derived from the map; its memory is free before the new one
        m_map =
            std::make_unique<CollisionMap>(*m_grid, key.radius, 0.75f, progress.part(0.0, 0.35));
        built = true;
    }
    // The roomy map and the passages on a second thread while the medial axis is found on
    // this one: all three only read the prepared map, and each one's result is kept as soon
    // as it is whole (a cancelled preparation keeps what was finished). Progress is the
    // axis'; the other thread only asks whether to stop.
    const auto& passages = key.base.passages;
    const auto& spacing = key.base.axis_spacing;
    const bool roomyWanted =
        key.roomy_radius && (!m_roomy || m_roomy->safetyRadius() != *key.roomy_radius);
    const bool passagesWanted = m_passagesFor != passages;
    const bool axisWanted = m_axisFor != spacing;
    cancelPoint();
    progress.report("passages", 0.4);
    const auto sideWork = [&, cancelOnly = core::Progress{{}, progress.should_cancel}]
    {
        if (roomyWanted)
        {
            m_roomy = std::make_unique<CollisionMap>(*m_map, *key.roomy_radius);
        }
        if (passagesWanted)
        {
            m_passages = passages ? findPassages(*m_map, passages->width, /*extension=*/key.radius,
                                                 passages->spacing, cancelOnly)
                                  : std::vector<Passage>{};
            m_passagesFor = passages;
        }
    };
    std::future<void> side;
    if (roomyWanted || passagesWanted)
    {
        side = std::async(sideWork);  // (run here at get() when no thread can be had)
        built = true;
    }
    progress.report("medial axis", 0.55);
    if (axisWanted)
    {
        try
        {
            m_axis =
                spacing ? findMedialAxis(*m_map, *spacing, progress.part(0.55, 0.9)) : MedialAxis{};
        }
        catch (...)
        {
            if (side.valid())
            {
                side.wait();  // (its own outcome is kept, or dropped with this one's)
            }
            throw;
        }
        m_axisFor = spacing;
        built = true;
    }
    if (side.valid())
    {
        side.get();  // (rethrows what stopped it)
    }
    // built on the passages and the axis above: their keys are part of its own
    if (m_baseFor != key.base)
    {
        cancelPoint();
        progress.report("roadmap", 0.9);
        m_base = buildBaseRoadmap(*m_map, m_passages, m_axis, m_map->frame(), params.roadmap);
        m_baseFor = key.base;
        built = true;
    }
    progress.report("ready", 1.0);
    m_lastCached = !built;
    if (prepare_ms)
    {
        *prepare_ms = msSince(t0);
    }
    return *m_map;
}

PlanResult Planner::plan(const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                         const PlannerParams& params, const std::function<bool()>& cancelled)
{
    core::Progress progress;
    progress.should_cancel = cancelled;
    return plan(start, goal, params, progress);
}

PlanResult Planner::plan(const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                         const PlannerParams& params, const core::Progress& progress)
{
    PlanResult r;
    r.start = start;
    r.goal = goal;
    r.safety_radius = params.robot.safety_radius;
    const auto tPrepare = Clock::now();
    try
    {
        prepared(params, &r.time_ms.prepare, progress);
    }
    catch (const PreparationCancelled&)
    {
        r.status = PlanStatus::Cancelled;
        r.message = "cancelled while preparing the map";
        r.time_ms.prepare = msSince(tPrepare);
        return r;
    }
    r.time_ms.prepare_cached = m_lastCached;
    const CollisionMap& map = *m_map;
    const auto& cancelled = progress.should_cancel;
    const std::uint64_t checks0 = map.segmentChecks();
    const auto tTotal = Clock::now();
    RoadmapStats stats;
    auto finish = [&](PlanStatus s, std::string message) -> PlanResult&
    {
        r.status = s;
        r.message = std::move(message);
        r.time_ms.total = msSince(tTotal);
        r.connection_checks = map.segmentChecks() - checks0;
        r.link_checks = stats.connection_checks;
        return r;
    };
    auto isCancelled = [&] { return cancelled && cancelled(); };

    const std::string radius = mm(r.safety_radius) + " mm";
    if (!map.pointFree(start))
    {
        return finish(PlanStatus::StartBlocked, "the robot (safety radius " + radius +
                                                    ") does not fit at the start (" + mm(start.x) +
                                                    ", " + mm(start.y) +
                                                    ") mm: it is too close to an obstacle "
                                                    "or off the map");
    }
    if (!map.pointFree(goal))
    {
        return finish(PlanStatus::GoalBlocked, "the robot (safety radius " + radius +
                                                   ") does not fit at the goal (" + mm(goal.x) +
                                                   ", " + mm(goal.y) +
                                                   ") mm: it is too close to an obstacle "
                                                   "or off the map");
    }
    const int region = map.region(start);
    if (region != map.region(goal))
    {
        return finish(PlanStatus::NoPath,
                      "no collision-free path exists: with a safety radius of " + radius +
                          " the goal cannot be reached from the start (every way there is "
                          "narrower than the robot)");
    }

    // roadmap; when the robot can go straight to the goal, that is the shortest path and the
    // roadmap is just the two of them
    auto t0 = Clock::now();
    const FreeSpaceSampler sampler(map, region);
    if (params.roadmap.try_direct && map.segmentFree(start, goal))
    {
        r.roadmap.addNode(start, NodeKind::Start);
        r.roadmap.addNode(goal, NodeKind::Goal);
        r.roadmap.addEdge(0, 1);
    }
    else
    {
        r.roadmap = buildRoadmap(map, sampler, start, goal, m_base, params.roadmap, stats);
    }
    r.time_ms.roadmap = msSince(t0);
    if (isCancelled())
    {
        return finish(PlanStatus::Cancelled, "cancelled");
    }

    // search; the start and the goal share a region, so a path exists: when the roadmap
    // misses it, grow the roadmap and search again
    auto search = [&]
    {
        const auto ts = Clock::now();
        r.search = SearchResult{};
        while (r.roadmap.mayConnect(0, 1))  // else no search can join them: grow first
        {
            if (params.search.method == SearchMethod::AStar)
            {
                // links are checked as A* reaches them: each at most once, only those it needs
                r.search =
                    aStar(r.roadmap, 0, 1,
                          [&](int u, int v) { return r.roadmap.linkUsable(u, v, map, stats); });
            }
            else
            {
                // the thesis' enumeration walks the whole roadmap: check every link first
                for (std::size_t e = 0; e < r.roadmap.edges.size(); ++e)
                {
                    const auto [a, b] = r.roadmap.edges[e];
                    r.roadmap.linkUsable(a, b, map, stats);
                }
                r.roadmap.keepCheckedEdges();
                r.search = backtrack(r.roadmap, 0, 1, params.search,
                                     [&] { return isCancelled() ? 1e300 : secondsSince(ts); });
            }
            // lazy checking: the links of the path found are checked now; a blocked one is
            // dropped and the search runs again
            if (r.search.path.empty() || checkPathLinks(r.roadmap, r.search.path, map, stats))
            {
                break;
            }
        }
        r.time_ms.search += msSince(ts);
    };
    search();
    std::mt19937_64 growthRng(params.roadmap.seed ^ 0x9E3779B97F4A7C15ull);
    // (not when a search limit stopped it: more nodes would not lift the limit)
    for (int g = 0; g < params.roadmap.max_growth && r.search.path.empty() &&
                    !r.search.stopped_by_limit && !isCancelled();
         ++g)
    {
        const auto tg = Clock::now();
        // double the random nodes each time: large maps get the density they need
        growRoadmap(r.roadmap, map, sampler, params.roadmap, growthRng,
                    static_cast<int>(r.roadmap.nodes.size()), stats);
        r.time_ms.roadmap += msSince(tg);
        search();
        if (!r.search.path.empty() && params.roadmap.densify_after_growth)
        {
            // the first join of a sparse roadmap is often a detour: one more doubling lets
            // the search see the shorter ways
            const SearchResult first = r.search;
            const auto td = Clock::now();
            growRoadmap(r.roadmap, map, sampler, params.roadmap, growthRng,
                        static_cast<int>(r.roadmap.nodes.size()), stats);
            r.time_ms.roadmap += msSince(td);
            search();
            if (r.search.path.empty() || r.search.length > first.length)
            {
                r.search = first;
            }
        }
        if (!r.search.path.empty())
        {
            r.warnings.push_back("the roadmap was grown to " +
                                 std::to_string(r.roadmap.nodes.size()) +
                                 " nodes to join the start and the goal");
        }
    }
    r.roadmap.keepCheckedEdges();
    if (r.search.stopped_by_limit)
    {
        r.warnings.push_back("the backtracking search stopped at a limit after " +
                             std::to_string(r.search.paths_found) +
                             " paths; the best one found so far is kept");
    }
    if (r.search.path.empty())
    {
        return finish(PlanStatus::NotFound,
                      "the roadmap did not join the start and the goal (" +
                          std::to_string(r.roadmap.nodes.size()) + " nodes, " +
                          std::to_string(r.roadmap.edges.size()) +
                          " links): try more nodes, a longer connection distance, or a "
                          "resolution window over the hard spot");
    }
    for (const int k : r.search.path)
    {
        r.search_path.push_back(r.roadmap.nodes[static_cast<std::size_t>(k)]);
    }
    r.search_length = r.search.length;

    // prune
    t0 = Clock::now();
    r.pruned_path = pruneRedundant(r.search_path, map);
    if (params.smoothing.shorten)
    {
        // keep the extra clearance where the whole path allows it (not through a door only
        // a little wider than the robot)
        const bool roomy =
            params.smoothing.clearance > 0 && m_roomy && pathFree(r.pruned_path, *m_roomy);
        r.pruned_path =
            shortenPath(r.pruned_path, roomy ? *m_roomy : map, std::max(2 * map.frame().res, 0.05));
    }
    r.pruned_length = pathLength(r.pruned_path);
    r.time_ms.prune = msSince(t0);

    // smooth
    t0 = Clock::now();
    const double step = params.smoothing.sample_step;
    SmoothResult s;
    switch (params.smoothing.method)
    {
        case SmoothingMethod::BSpline:
            s = smoothBSpline(params.smoothing.bspline_spacing > 0
                                  ? subdivide(r.pruned_path, params.smoothing.bspline_spacing)
                                  : r.pruned_path,
                              map, step);
            break;
        case SmoothingMethod::CornerArcs:
            s = smoothCornerArcs(r.pruned_path, map, params.smoothing.corner_radius, step);
            break;
        case SmoothingMethod::None:
            s.curve = r.pruned_path;
            break;
    }
    r.smoothed_path = std::move(s.curve);
    r.smoothing_repairs = s.repairs;
    if (s.repairs > 0)
    {
        // the repair worked (the curve is checked free): information; a fall-back is a warning
        (s.fell_back ? r.warnings : r.notes)
            .push_back("the smoothed curve touched an obstacle; " + std::to_string(s.repairs) +
                       " repair rounds tightened corners to keep it collision-free");
    }
    if (s.fell_back)
    {
        r.warnings.push_back("smoothing fell back to the straight path");
    }
    r.smoothed_length = pathLength(r.smoothed_path);
    r.control_points = controlPoints(r.smoothed_path, params.smoothing.control_spacing);
    r.time_ms.smooth = msSince(t0);
    return finish(PlanStatus::Found,
                  "path found: " + core::formatNumber(r.smoothed_length, 2) + " m");
}

}  // namespace marco::planner
