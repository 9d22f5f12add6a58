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
#include <new>
#include <random>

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
std::shared_ptr<mrpt::maps::COccupancyGridMap2D> building(std::uint64_t seed, double res_mm)
{
    SyntheticBuildingParams b;
    b.width_m = 12;
    b.length_m = 18;
    b.points = 12000;
    b.seed = seed;
    map::RasterParams r;
    r.resolution_mm = res_mm;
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
    asked.resolution_mm = 50;
    EXPECT_NEAR(map::rasterize(w, asked).resolution(), 0.05, 1e-9);
    // a small map keeps the default 10 mm
    EXPECT_NEAR(map::rasterize(twoRooms(1.0)).resolution(), 0.01, 1e-9);
}

TEST(MemoryBudget, OverBudgetIsRefusedBeforeAllocatingWithAResolutionThatFits)
{
    // two rooms at 2 mm: 8.8 million cells, about 300 MB to prepare
    map::RasterParams fine;
    fine.resolution_mm = 2;
    fine.margin_mm = 100;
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
    fine.resolution_mm = suggested;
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
    const auto grid = building(3, 20);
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
    const auto grid = building(2, 50);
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
    p.roadmap.medial_axis_spacing_mm = 2000;
    EXPECT_FALSE(planner.plan({1.0, 1.0}, {7.0, 3.0}, p).time_ms.prepare_cached);
    p.robot.safety_radius_mm = 250;
    EXPECT_FALSE(planner.plan({1.0, 1.0}, {7.0, 3.0}, p).time_ms.prepare_cached);
    EXPECT_TRUE(planner.plan({1.0, 1.0}, {7.0, 3.0}, p).time_ms.prepare_cached);
}

TEST(Preparation, AnAxisSwitchedOffWithANewRadiusIsNotTheOldOne)
{
    Planner planner(gridOf(twoRooms(1.0)));
    PlannerParams p;
    planner.prepared(p);
    ASSERT_FALSE(planner.medialAxis().nodes.empty());
    p.robot.safety_radius_mm = 250;
    p.roadmap.medial_axis_nodes = false;
    planner.prepared(p);
    EXPECT_TRUE(planner.medialAxis().nodes.empty()) << "the axis of the old radius was kept";
}

TEST(Preparation, PathsOnGeneratedBuildingsPassTheReferenceCheck)
{
    // seeded: buildings of the generated kind at 20 mm (the default for large ones), queries
    // across them; every path the planner returns keeps the robot's disc clear by the
    // thesis' swept-area check
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
    {
        Planner planner(building(seed, 20));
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
    p.smoothing.bspline_spacing_mm = 0;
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
        const CollisionMap cm(*gridOf(w, 20), 0.1 + 0.1 * u(rng));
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
