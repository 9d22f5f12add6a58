// SPDX-License-Identifier: BSD-3-Clause
// Preparing large maps: the memory budget, progress and cancellation, the cache's flag, and
// paths on a generated building of the character of a scanned ARIA map.
#include "TestMaps.h"

#include <gtest/gtest.h>
#include <malloc.h>
#include <marco/core/Diagnostic.h>
#include <marco/core/Units.h>
#include <marco/map/AriaFormat.h>
#include <marco/planner/Passages.h>
#include <marco/planner/Planner.h>
#include <marco/planner/SyntheticBuilding.h>

#include <atomic>
#include <cstdlib>
#include <functional>
#include <map>
#include <new>
#include <random>
#include <set>
#include <sstream>

using namespace marco;
using namespace marco::planner;
using namespace marco::planner::test;
using mrpt::math::TPoint2D;

// Every operator new of this test binary is counted: bytes allocated in all, and the peak of
// the bytes held, so that a test can say what a call allocated.
namespace
{
std::atomic<std::uint64_t> g_allocated{0};
std::atomic<std::int64_t> g_held{0};
std::atomic<std::int64_t> g_peak{0};

void* counted(std::size_t n)
{
    void* p = std::malloc(n == 0 ? 1 : n);
    if (!p)
    {
        throw std::bad_alloc();
    }
    const auto size = static_cast<std::int64_t>(malloc_usable_size(p));
    g_allocated += static_cast<std::uint64_t>(size);
    const std::int64_t held = g_held += size;
    std::int64_t peak = g_peak.load();
    while (held > peak && !g_peak.compare_exchange_weak(peak, held))
    {
    }
    return p;
}

void uncounted(void* p) noexcept
{
    if (p)
    {
        g_held -= static_cast<std::int64_t>(malloc_usable_size(p));
        std::free(p);
    }
}
}  // namespace

void* operator new(std::size_t n)
{
    return counted(n);
}
void* operator new[](std::size_t n)
{
    return counted(n);
}
void operator delete(void* p) noexcept
{
    uncounted(p);
}
void operator delete[](void* p) noexcept
{
    uncounted(p);
}
void operator delete(void* p, std::size_t) noexcept
{
    uncounted(p);
}
void operator delete[](void* p, std::size_t) noexcept
{
    uncounted(p);
}

namespace
{
bool referenceFree(const CollisionMap& cm, const Path& p)
{
    for (std::size_t i = 1; i < p.size(); ++i)
    {
        if (!cm.segmentFreeReference(p[i - 1], p[i]))
        {
            return false;
        }
    }
    return true;
}

/** A small building of the generated kind, rasterised like `marco plan` does. */
std::shared_ptr<mrpt::maps::COccupancyGridMap2D> building(std::uint64_t seed, double res)
{
    SyntheticBuildingParams b;
    b.width = 12;
    b.length = 18;
    b.points = 12000;
    b.seed = seed;
    map::RasterParams r;
    r.resolution = res;
    return std::make_shared<mrpt::maps::COccupancyGridMap2D>(
        map::rasterize(syntheticBuilding(b), r).grid);
}

/** The free cell centre of the largest region nearest to a random point. */
std::vector<std::pair<TPoint2D, TPoint2D>> queries(const CollisionMap& cm, int count,
                                                   std::uint64_t seed)
{
    int best = 0;
    for (int r = 1; r < cm.regionCount(); ++r)
    {
        if (cm.regionCells(r).size() > cm.regionCells(best).size())
        {
            best = r;
        }
    }
    const FreeSpaceSampler sampler(cm, best);
    std::mt19937_64 rng(seed);
    std::vector<std::pair<TPoint2D, TPoint2D>> out;
    while (static_cast<int>(out.size()) < count)
    {
        const TPoint2D a = sampler.sample(rng), b = sampler.sample(rng);
        if ((a - b).norm() > 5.0)
        {
            out.emplace_back(a, b);
        }
    }
    return out;
}
}  // namespace

TEST(SyntheticBuilding, HasTheCharacterOfAScannedAriaMap)
{
    const map::World w = syntheticBuilding();
    EXPECT_FALSE(w.outline) << "no outline: everything round the walls is free";
    EXPECT_GE(w.segments.size(), 400u);
    EXPECT_LE(w.segments.size(), 600u);
    EXPECT_EQ(w.points.size(), 60000u);
    const map::Bounds b = w.bounds();
    EXPECT_NEAR(b.width(), 25.0, 0.2);
    EXPECT_NEAR(b.height(), 52.0, 0.2);
    const map::World again = syntheticBuilding();
    EXPECT_EQ(again.points.front(), w.points.front()) << "seeded";
    EXPECT_EQ(again.points.back(), w.points.back());
    // the ARIA text loads back as the same geometry
    const std::string text = map::ariaMapText(w);  // (the ARIA writer of libs/map)
    EXPECT_EQ(text.rfind("2D-Map\n", 0), 0u);
    EXPECT_NE(text.find("NumLines: " + std::to_string(w.segments.size())), std::string::npos);
}

TEST(ResolutionPolicy, LargeVectorMapsGetCoarserCells)
{
    // the generated 25 x 52 m building: 13.8 million cells at 10 mm, so 20 mm by default
    const map::World w = syntheticBuilding();
    const map::Raster byDefault = map::rasterize(w);
    EXPECT_NEAR(byDefault.resolution(), 0.02, 1e-9);
    EXPECT_LE(static_cast<std::uint64_t>(byDefault.width()) * byDefault.height(),
              map::RasterParams{}.auto_resolution_cells);
    map::RasterParams asked;
    asked.auto_resolution_cells = 0;  // what --resolution does
    asked.resolution = 0.05;
    EXPECT_NEAR(map::rasterize(w, asked).resolution(), 0.05, 1e-9);
    // a small map keeps the default 10 mm
    EXPECT_NEAR(map::rasterize(twoRooms(1.0)).resolution(), 0.01, 1e-9);
}

TEST(MemoryBudget, OverBudgetIsRefusedBeforeAllocatingWithAResolutionThatFits)
{
    // two rooms at 2 mm: 8.8 million cells, about 300 MB to prepare
    map::RasterParams fine;
    fine.resolution = 0.002;
    fine.margin = 0.1;
    fine.auto_resolution_cells = 0;
    const auto grid =
        std::make_shared<mrpt::maps::COccupancyGridMap2D>(map::rasterize(twoRooms(1.0), fine).grid);
    PlannerParams p;
    p.planner.memory_budget_mb = 60;
    Planner planner(grid);
    const std::uint64_t before = g_allocated.load();
    std::string message;
    try
    {
        planner.plan({1.0, 1.0}, {7.0, 3.0}, p);
        ADD_FAILURE() << "a plan over the budget was not refused";
    }
    catch (const core::InputError& e)
    {
        message = e.diagnostic().message;
    }
    EXPECT_LT(g_allocated.load() - before, 64u * 1024u)
        << "refused before allocating the map's buffers";
    EXPECT_NE(message.find("planning this map at 2 mm would need about"), std::string::npos)
        << message;
    EXPECT_NE(message.find("over the 60 MB budget ([planner] memory_budget_mb); try --resolution "),
              std::string::npos)
        << message;
    // the resolution suggested fits the budget, and plans
    const int suggested = std::stoi(message.substr(message.find("--resolution ") + 13));
    EXPECT_GT(suggested, 2);
    fine.resolution = mm2m(suggested);
    const map::Raster coarser = map::rasterize(twoRooms(1.0), fine);
    EXPECT_LE(
        preparationBytes(static_cast<int>(coarser.width()), static_cast<int>(coarser.height())),
        p.planner.memory_budget_mb * 1e6);
    Planner fits(std::make_shared<mrpt::maps::COccupancyGridMap2D>(coarser.grid));
    EXPECT_TRUE(fits.plan({1.0, 1.0}, {7.0, 3.0}, p).found());
}

TEST(MemoryBudget, TheEstimateBoundsWhatPreparationAllocates)
{
    // counted here: every buffer the preparation allocates (`marco bench plan` measures the
    // peak resident memory too)
    const auto grid = building(3, 0.02);
    PlannerParams p;
    Planner planner(grid);
    const std::int64_t held = g_held.load();
    g_peak = held;
    planner.prepared(p);
    const double used = static_cast<double>(g_peak.load() - held);
    const double estimate =
        preparationBytes(static_cast<int>(grid->getSizeX()), static_cast<int>(grid->getSizeY()));
    EXPECT_GT(used, 0.25 * (estimate - 16e6)) << "the estimate is not far off either";
    EXPECT_LE(used, estimate);
}

TEST(Preparation, CancelledAfterAnyReportThenPlansAsAFreshPlanner)
{
    const auto grid = building(2, 0.05);
    PlannerParams p;
    Planner fresh(grid);
    const auto [start, goal] = queries(fresh.prepared(p), 1, 5).front();
    const PlanResult expected = fresh.plan(start, goal, p);
    ASSERT_TRUE(expected.found()) << expected.message;

    // how many reports a whole preparation makes
    int total = 0;
    std::vector<double> fractions;
    {
        Planner counting(grid);
        core::Progress progress;
        progress.on_report = [&](std::string_view, double f)
        {
            ++total;
            fractions.push_back(f);
        };
        ASSERT_TRUE(counting.plan(start, goal, p, progress).found());
    }
    ASSERT_GE(total, 8);
    for (std::size_t k = 0; k < fractions.size(); ++k)
    {
        EXPECT_GE(fractions[k], 0.0);
        EXPECT_LE(fractions[k], 1.0);
        if (k > 0)
        {
            EXPECT_GE(fractions[k], fractions[k - 1]) << "report " << k << " went back";
        }
    }
    EXPECT_EQ(fractions.back(), 1.0);

    for (int k = 0; k < total; k += 1 + total / 12)
    {
        Planner planner(grid);
        int reports = 0;
        core::Progress progress;
        progress.on_report = [&](std::string_view, double) { ++reports; };
        progress.should_cancel = [&] { return reports > k; };
        const PlanResult cancelled = planner.plan(start, goal, p, progress);
        EXPECT_EQ(cancelled.status, PlanStatus::Cancelled) << "after " << k << " reports";
        EXPECT_TRUE(cancelled.smoothed_path.empty());
        const PlanResult later = planner.plan(start, goal, p);
        ASSERT_TRUE(later.found()) << "after " << k << " reports: " << later.message;
        EXPECT_EQ(later.smoothed_path, expected.smoothed_path) << "after " << k << " reports";
        EXPECT_TRUE(referenceFree(planner.prepared(p), later.smoothed_path));
    }
}

TEST(Preparation, CachedOnlyWhenNothingWasBuilt)
{
    Planner planner(gridOf(twoRooms(1.0)));
    PlannerParams p;
    EXPECT_FALSE(planner.plan({1.0, 1.0}, {7.0, 3.0}, p).time_ms.prepare_cached);
    EXPECT_TRUE(planner.plan({1.0, 1.0}, {7.0, 3.0}, p).time_ms.prepare_cached);
    p.roadmap.medial_axis_spacing = 2.0;
    EXPECT_FALSE(planner.plan({1.0, 1.0}, {7.0, 3.0}, p).time_ms.prepare_cached);
    p.robot.safety_radius = 0.25;
    EXPECT_FALSE(planner.plan({1.0, 1.0}, {7.0, 3.0}, p).time_ms.prepare_cached);
    EXPECT_TRUE(planner.plan({1.0, 1.0}, {7.0, 3.0}, p).time_ms.prepare_cached);
}

TEST(Preparation, AnAxisSwitchedOffWithANewRadiusIsNotTheOldOne)
{
    Planner planner(gridOf(twoRooms(1.0)));
    PlannerParams p;
    planner.prepared(p);
    ASSERT_FALSE(planner.medialAxis().nodes.empty());
    p.robot.safety_radius = 0.25;
    p.roadmap.medial_axis_nodes = false;
    planner.prepared(p);
    EXPECT_TRUE(planner.medialAxis().nodes.empty()) << "the axis of the old radius was kept";
}

namespace
{
/** "section.key" -> value, from the parameters' INI text. */
std::map<std::string, std::string> iniValues(const PlannerParams& p)
{
    std::map<std::string, std::string> out;
    std::istringstream in(p.toIni());
    std::string line, section;
    while (std::getline(in, line))
    {
        const auto eq = line.find(" = ");
        if (!line.empty() && line.front() == '[')
        {
            section = line.substr(1, line.find(']') - 1);
        }
        else if (!line.empty() && line.front() != '#' && eq != std::string::npos)
        {
            out[section + "." + line.substr(0, eq)] = line.substr(eq + 3);
        }
    }
    return out;
}

/** A query of wallWithAGap whose straight line is blocked by the wall. Off the cell
 *  boundaries at 20 mm: map::forEachSegmentCell's closed traversal of a segment that runs
 *  along a row boundary and crosses it by a rounding error also emits cells of the row
 *  beyond, far past the segment's ends, and the reference check then rejects it. */
std::pair<TPoint2D, TPoint2D> acrossTheWall()
{
    return {{1.01, 0.51}, {7.01, 0.51}};
}
}  // namespace

TEST(PreparationKey, SwitchedOffIsNoValueAndOnlyPreparationSettingsCount)
{
    PlannerParams p;
    const PreparationKey defaults = PreparationKey::of(p);
    ASSERT_TRUE(defaults.base.passages && defaults.base.axis_spacing && defaults.roomy_radius);
    EXPECT_FALSE(defaults.base.grid_step) << "grid_step 0 is off";
    p.roadmap.seed = 9;
    p.roadmap.nodes = 30;
    p.search.method = SearchMethod::Backtracking;
    p.smoothing.method = SmoothingMethod::CornerArcs;
    EXPECT_EQ(PreparationKey::of(p), defaults) << "the queries' settings are not the key's";
    p.roadmap.medial_axis_nodes = false;
    const PreparationKey off = PreparationKey::of(p);
    EXPECT_FALSE(off.base.axis_spacing);
    EXPECT_NE(off, defaults);
    p.roadmap.medial_axis_spacing = 1.0;
    EXPECT_EQ(PreparationKey::of(p), off) << "the spacing of an axis switched off does not count";
    p.roadmap.passage_nodes = false;
    EXPECT_FALSE(PreparationKey::of(p).base.passages);
    p.smoothing.clearance = 0.0;
    EXPECT_FALSE(PreparationKey::of(p).roomy_radius) << "no clearance: no roomy map";
    p.robot.safety_radius = 0.25;
    EXPECT_NEAR(PreparationKey::of(p).radius, 0.25, 1e-12);
}

TEST(Preparation, EveryParameterChangedInTurnPlansAsAFreshPlanner)
{
    // one planner through a sequence of changes, each of one setting (and two of the radius
    // with a part switched off at once); after each, its plan is the one a fresh planner makes
    // with the same parameters, and the paths pass the reference check of the right radius.
    // The gap fits a robot of 250 mm (6.3 m through it) but not one of 350 mm (8.4 m round).
    const auto grid = gridOf(wallWithAGap(0.6), 0.02);
    const auto [start, goal] = acrossTheWall();
    using Change = std::function<void(PlannerParams&)>;
    const std::vector<std::pair<std::string, Change>> steps{
        {"safety_radius 0.25", [](PlannerParams& p) { p.robot.safety_radius = 0.25; }},
        {"memory_budget_mb", [](PlannerParams& p) { p.planner.memory_budget_mb = 1024; }},
        {"nodes", [](PlannerParams& p) { p.roadmap.nodes = 60; }},
        {"grid_step on", [](PlannerParams& p) { p.roadmap.grid_step = 0.7; }},
        {"min_connection", [](PlannerParams& p) { p.roadmap.min_connection = 0.8; }},
        {"pre_generation",
         [](PlannerParams& p) { p.roadmap.method = ConnectionMethod::PreGeneration; }},
        {"k_neighbours", [](PlannerParams& p) { p.roadmap.k_neighbours = 8; }},
        {"max_connections", [](PlannerParams& p) { p.roadmap.max_connections = 6; }},
        {"window_enabled on", [](PlannerParams& p) { p.roadmap.window_enabled = true; }},
        {"window_x", [](PlannerParams& p) { p.roadmap.window_x = 4.0; }},
        {"window_y", [](PlannerParams& p) { p.roadmap.window_y = 1.5; }},
        {"window_width", [](PlannerParams& p) { p.roadmap.window_width = 1.5; }},
        {"window_height", [](PlannerParams& p) { p.roadmap.window_height = 1.2; }},
        {"window_angle", [](PlannerParams& p) { p.roadmap.window_angle = DEG2RAD(20.0); }},
        {"window_share", [](PlannerParams& p) { p.roadmap.window_share = 0.5; }},
        {"passage_nodes off", [](PlannerParams& p) { p.roadmap.passage_nodes = false; }},
        {"max_connection", [](PlannerParams& p) { p.roadmap.max_connection = 1.2; }},
        {"safety_radius 0.35", [](PlannerParams& p) { p.robot.safety_radius = 0.35; }},
        {"clearance", [](PlannerParams& p) { p.smoothing.clearance = 0.1; }},
        {"medial_axis_nodes off", [](PlannerParams& p) { p.roadmap.medial_axis_nodes = false; }},
        {"safety_radius 0.25", [](PlannerParams& p) { p.robot.safety_radius = 0.25; }},
        {"passage_nodes on", [](PlannerParams& p) { p.roadmap.passage_nodes = true; }},
        {"passage_width", [](PlannerParams& p) { p.roadmap.passage_width = 0.2; }},
        {"medial_axis_nodes on", [](PlannerParams& p) { p.roadmap.medial_axis_nodes = true; }},
        {"medial_axis_spacing", [](PlannerParams& p) { p.roadmap.medial_axis_spacing = 1.5; }},
        {"safety_radius 0.35 and the axis off at once",
         [](PlannerParams& p)
         {
             p.robot.safety_radius = 0.35;
             p.roadmap.medial_axis_nodes = false;
         }},
        {"safety_radius 0.25 and the passages off at once",
         [](PlannerParams& p)
         {
             p.robot.safety_radius = 0.25;
             p.roadmap.passage_nodes = false;
         }},
        {"the axis and the passages on",
         [](PlannerParams& p) { p.roadmap.medial_axis_nodes = p.roadmap.passage_nodes = true; }},
        {"try_direct off", [](PlannerParams& p) { p.roadmap.try_direct = false; }},
        {"try_direct on", [](PlannerParams& p) { p.roadmap.try_direct = true; }},
        {"lazy_checks off", [](PlannerParams& p) { p.roadmap.lazy_checks = false; }},
        {"lazy_checks on", [](PlannerParams& p) { p.roadmap.lazy_checks = true; }},
        {"max_growth", [](PlannerParams& p) { p.roadmap.max_growth = 4; }},
        {"densify_after_growth off",
         [](PlannerParams& p) { p.roadmap.densify_after_growth = false; }},
        {"densify_after_growth on",
         [](PlannerParams& p) { p.roadmap.densify_after_growth = true; }},
        {"seed", [](PlannerParams& p) { p.roadmap.seed = 7; }},
        {"window_enabled off", [](PlannerParams& p) { p.roadmap.window_enabled = false; }},
        {"grid_step off", [](PlannerParams& p) { p.roadmap.grid_step = 0.0; }},
        {"point_by_point",
         [](PlannerParams& p) { p.roadmap.method = ConnectionMethod::PointByPoint; }},
        // limits by count only: no wall clock in tests
        {"max_time", [](PlannerParams& p) { p.search.max_time = 1e6; }},
        {"backtracking", [](PlannerParams& p) { p.search.method = SearchMethod::Backtracking; }},
        {"max_paths", [](PlannerParams& p) { p.search.max_paths = 3; }},
        {"max_iterations", [](PlannerParams& p) { p.search.max_iterations = 50000; }},
        {"astar", [](PlannerParams& p) { p.search.method = SearchMethod::AStar; }},
        {"corner_arcs", [](PlannerParams& p) { p.smoothing.method = SmoothingMethod::CornerArcs; }},
        {"corner_radius", [](PlannerParams& p) { p.smoothing.corner_radius = 0.2; }},
        {"no smoothing", [](PlannerParams& p) { p.smoothing.method = SmoothingMethod::None; }},
        {"bspline", [](PlannerParams& p) { p.smoothing.method = SmoothingMethod::BSpline; }},
        {"bspline_spacing", [](PlannerParams& p) { p.smoothing.bspline_spacing = 0.0; }},
        {"shorten off", [](PlannerParams& p) { p.smoothing.shorten = false; }},
        {"shorten on", [](PlannerParams& p) { p.smoothing.shorten = true; }},
        {"clearance off", [](PlannerParams& p) { p.smoothing.clearance = 0.0; }},
        {"safety_radius 0.35", [](PlannerParams& p) { p.robot.safety_radius = 0.35; }},
        {"clearance on", [](PlannerParams& p) { p.smoothing.clearance = 0.08; }},
        {"sample_step", [](PlannerParams& p) { p.smoothing.sample_step = 0.03; }},
        {"control_spacing", [](PlannerParams& p) { p.smoothing.control_spacing = 0.3; }},
    };
    Planner planner(grid);
    PlannerParams p;
    std::set<std::string> changed;
    int throughTheGap = 0, roundTheWall = 0;
    for (const auto& [what, change] : steps)
    {
        const auto before = iniValues(p);
        change(p);
        p.planner.validate();
        p.robot.validate();
        p.roadmap.validate();
        p.search.validate();
        p.smoothing.validate();
        const auto after = iniValues(p);
        for (const auto& [key, value] : after)
        {
            if (before.at(key) != value)
            {
                changed.insert(key);
            }
        }
        const PlanResult r = planner.plan(start, goal, p);
        Planner fresh(grid);
        const PlanResult expected = fresh.plan(start, goal, p);
        ASSERT_EQ(r.status, expected.status) << what << ": " << r.message;
        ASSERT_TRUE(r.found()) << what << ": " << r.message;
        EXPECT_NEAR(r.search_length, expected.search_length, 1e-9) << what;
        EXPECT_NEAR(r.smoothed_length, expected.smoothed_length, 1e-9) << what;
        // the same roadmap (the prepared base is part of it) and the same curve
        EXPECT_EQ(r.roadmap.nodes, expected.roadmap.nodes) << what;
        EXPECT_EQ(r.roadmap.edges, expected.roadmap.edges) << what;
        EXPECT_EQ(r.smoothed_path, expected.smoothed_path) << what;
        const CollisionMap& cm = fresh.prepared(p);
        EXPECT_TRUE(referenceFree(cm, r.search_path)) << what;
        EXPECT_TRUE(referenceFree(cm, r.pruned_path)) << what;
        EXPECT_TRUE(referenceFree(cm, r.smoothed_path)) << what;
        (r.smoothed_length < 7.0 ? throughTheGap : roundTheWall) += 1;
    }
    for (const auto& [key, value] : iniValues(p))
    {
        EXPECT_EQ(changed.count(key), 1u) << key << " was never changed";
    }
    EXPECT_GT(throughTheGap, 0) << "the small robot never took the gap: the map shows little";
    EXPECT_GT(roundTheWall, 0) << "the large robot never went round: the map shows little";
}

TEST(Preparation, ClearDropsEverythingPrepared)
{
    const auto grid = gridOf(wallWithAGap(0.6), 0.02);
    PlannerParams p;
    p.robot.safety_radius = 0.25;
    const auto [start, goal] = acrossTheWall();
    Planner planner(grid);
    const PlanResult first = planner.plan(start, goal, p);
    ASSERT_TRUE(first.found()) << first.message;
    ASSERT_FALSE(planner.passages().empty());
    ASSERT_FALSE(planner.medialAxis().nodes.empty());
    EXPECT_TRUE(planner.plan(start, goal, p).time_ms.prepare_cached);

    planner.clear();
    EXPECT_TRUE(planner.passages().empty());
    EXPECT_TRUE(planner.medialAxis().nodes.empty());
    const PlanResult again = planner.plan(start, goal, p);
    EXPECT_FALSE(again.time_ms.prepare_cached) << "prepared again after clear()";
    EXPECT_EQ(again.smoothed_path, first.smoothed_path);
    EXPECT_TRUE(planner.plan(start, goal, p).time_ms.prepare_cached);

    // cleared, then a new radius with the axis switched off: nothing of before is left
    planner.clear();
    p.robot.safety_radius = 0.35;
    p.roadmap.medial_axis_nodes = false;
    const PlanResult other = planner.plan(start, goal, p);
    EXPECT_TRUE(planner.medialAxis().nodes.empty());
    ASSERT_TRUE(other.found()) << other.message;
    EXPECT_TRUE(referenceFree(planner.prepared(p), other.smoothed_path));
    EXPECT_EQ(other.smoothed_path, Planner(grid).plan(start, goal, p).smoothed_path);
}

TEST(Preparation, PathsOnGeneratedBuildingsPassTheReferenceCheck)
{
    // seeded: buildings of the generated kind at 20 mm (the default for large ones), queries
    // across them; every path the planner returns keeps the robot's disc clear by the
    // thesis' swept-area check
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
    {
        Planner planner(building(seed, 0.02));
        PlannerParams p;
        const CollisionMap& cm = planner.prepared(p);
        for (const auto& [a, b] : queries(cm, 6, seed))
        {
            p.roadmap.seed = seed;
            const PlanResult r = planner.plan(a, b, p);
            ASSERT_TRUE(r.found()) << "building " << seed << ": " << r.message;
            EXPECT_TRUE(referenceFree(cm, r.search_path)) << "building " << seed;
            EXPECT_TRUE(referenceFree(cm, r.pruned_path)) << "building " << seed;
            EXPECT_TRUE(referenceFree(cm, r.smoothed_path)) << "building " << seed;
        }
    }
}

TEST(Preparation, ASuccessfulSmoothingRepairIsANoteNotAWarning)
{
    Planner planner(gridOf(twoRooms(1.0)));
    PlannerParams p;
    p.smoothing.shorten = false;
    p.smoothing.bspline_spacing = 0.0;
    int repaired = 0;
    for (std::uint64_t seed = 1; seed <= 30; ++seed)
    {
        p.roadmap.seed = seed;
        const PlanResult r = planner.plan({1.0, 0.5}, {7.0, 0.5}, p);
        ASSERT_TRUE(r.found());
        for (const auto& w : r.warnings)
        {
            EXPECT_EQ(w.find("repair"), std::string::npos) << w;
        }
        if (r.smoothing_repairs > 0)
        {
            ++repaired;
            ASSERT_FALSE(r.notes.empty());
            EXPECT_NE(r.notes.front().find("repair rounds"), std::string::npos) << r.notes.front();
        }
    }
    EXPECT_GT(repaired, 0) << "no query needed a repair: the test shows nothing";
}

TEST(Passages, PinchedCellsAreThoseOfTheRunsThroughThem)
{
    // seeded random boxes; each free cell checked by walking its runs one cell at a time
    // (the definition in Passages.h) against the two-sweep computation
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int total = 0;
    for (int trial = 0; trial < 6; ++trial)
    {
        map::World w;
        w.outline = room(4.0, 3.0);
        for (int k = 0; k < 12; ++k)
        {
            w.objects.push_back(box(0.2 + 3.4 * u(rng), 0.2 + 2.4 * u(rng), 0.05 + 0.4 * u(rng),
                                    0.05 + 0.4 * u(rng)));
        }
        const CollisionMap cm(*gridOf(w, 0.02), 0.1 + 0.1 * u(rng));
        const double width = 0.08 + 0.3 * u(rng);
        const auto pinched = pinchedCells(cm, width);
        const auto& f = cm.frame();
        const float maxRun = static_cast<float>(width / f.res),
                    minSide = std::max(2.0f, 0.5f * maxRun);
        const int di[4] = {1, 0, 1, 1}, dj[4] = {0, 1, 1, -1}, perpendicular[4] = {1, 0, 3, 2};
        const float step[4] = {1.0f, 1.0f, static_cast<float>(std::sqrt(2.0)),
                               static_cast<float>(std::sqrt(2.0))};
        const auto freeCell = [&](int i, int j)
        { return i >= 0 && j >= 0 && i < f.nx && j < f.ny && !cm.blockedCell(i, j); };
        const auto count = [&](int i, int j, int a, int b)
        {
            int n = 0;
            while (freeCell(i + (n + 1) * a, j + (n + 1) * b))
            {
                ++n;
            }
            return n;
        };
        int seen = 0;
        for (int j = 0; j < f.ny; ++j)
        {
            for (int i = 0; i < f.nx; ++i)
            {
                bool expected = false;
                for (int d = 0; d < 4 && freeCell(i, j); ++d)
                {
                    const int q = perpendicular[d];
                    const int before = count(i, j, -di[d], -dj[d]),
                              after = count(i, j, di[d], dj[d]);
                    const int sideBefore = count(i, j, -di[q], -dj[q]),
                              sideAfter = count(i, j, di[q], dj[q]);
                    expected =
                        expected || (static_cast<float>(before + after + 1) * step[d] <= maxRun &&
                                     static_cast<float>(sideBefore) * step[q] >= minSide &&
                                     static_cast<float>(sideAfter) * step[q] >= minSide);
                }
                seen += expected;
                ASSERT_EQ(pinched[cm.index(i, j)] != 0, expected)
                    << "trial " << trial << " cell " << i << ", " << j;
            }
        }
        total += seen;
    }
    EXPECT_GT(total, 50) << "the random maps had hardly any pinched cells: the test shows little";
}
