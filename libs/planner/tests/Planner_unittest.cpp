// SPDX-License-Identifier: BSD-3-Clause
#include "TestMaps.h"

#include <gtest/gtest.h>
#include <marco/core/Units.h>
#include <marco/map/MapLoader.h>
#include <marco/planner/Planner.h>
#include <mrpt/config/CConfigFileMemory.h>

using namespace marco;
using namespace marco::planner;
using namespace marco::planner::test;
using mrpt::math::TPoint2D;

namespace
{
/** Every piece of a path, checked with the slow reference. */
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

std::shared_ptr<mrpt::maps::COccupancyGridMap2D> office()
{
    const map::LoadResult l = map::loadMap(MARCO_MAPS_DIR "/office/office.map");
    EXPECT_TRUE(l.ok());
    return std::make_shared<mrpt::maps::COccupancyGridMap2D>(map::rasterize(*l.world).grid);
}
}  // namespace

TEST(Planner, OfficeFromTheStartPoseToTheFarCorner)
{
    Planner planner(office());
    PlannerParams p;
    const PlanResult r = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
    ASSERT_TRUE(r.found()) << r.message;
    const CollisionMap& cm = planner.prepared(p);
    EXPECT_TRUE(referenceFree(cm, r.search_path));
    EXPECT_TRUE(referenceFree(cm, r.pruned_path));
    EXPECT_TRUE(referenceFree(cm, r.smoothed_path)) << "the smoothed curve is collision-free";
    EXPECT_NEAR(r.smoothed_path.front().x, 1.0, 1e-12);
    EXPECT_NEAR(r.smoothed_path.back().y, 5.4, 1e-12);
    EXPECT_LE(r.pruned_length, r.search_length + 1e-9);
    EXPECT_GE(r.pruned_length, (TPoint2D(7.4, 5.4) - TPoint2D(1.0, 1.0)).norm() - 1e-9);
    EXPECT_EQ(r.roadmap.nodes[0], TPoint2D(1.0, 1.0));
    EXPECT_EQ(r.roadmap.nodes[1], TPoint2D(7.4, 5.4));
    EXPECT_GE(r.roadmap.nodes.size(), 70u);
    ASSERT_GE(r.control_points.size(), 2u);
    EXPECT_NEAR(r.control_points.back().x, 7.4, 1e-12);
    EXPECT_GT(r.connection_checks, 0u);
}

TEST(Planner, SameSeedSameRoadmap)
{
    Planner planner(office());
    PlannerParams p;
    p.roadmap.seed = 7;
    const PlanResult a = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
    const PlanResult b = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
    ASSERT_EQ(a.roadmap.nodes.size(), b.roadmap.nodes.size());
    for (std::size_t i = 0; i < a.roadmap.nodes.size(); ++i)
    {
        ASSERT_EQ(a.roadmap.nodes[i], b.roadmap.nodes[i]);
    }
    EXPECT_EQ(a.roadmap.edges, b.roadmap.edges);
    p.roadmap.seed = 8;
    const PlanResult c = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
    const auto firstRandom = static_cast<std::size_t>(
        std::find(a.roadmap.kinds.begin(), a.roadmap.kinds.end(), NodeKind::Random) -
        a.roadmap.kinds.begin());
    ASSERT_LT(firstRandom, a.roadmap.nodes.size());
    EXPECT_NE(a.roadmap.nodes[firstRandom], c.roadmap.nodes[firstRandom]);
}

TEST(Planner, BendsThroughADoorOnly40mmWiderThanTheRobot)
{
    // safety diameter 600 mm, door 640 mm; start and goal off the door's axis
    const auto grid = gridOf(twoRooms(0.64, 2.6));
    Planner planner(grid);
    PlannerParams p;
    int found = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed)
    {
        p.roadmap.seed = seed;
        const PlanResult r = planner.plan({1.0, 0.8}, {7.0, 0.8}, p);
        found += r.found();
        if (r.found())
        {
            ASSERT_TRUE(referenceFree(planner.prepared(p), r.smoothed_path)) << "seed " << seed;
            // it went through the door
            bool crossed = false;
            for (const auto& q : r.smoothed_path)
            {
                crossed |= q.x > 4.0 && q.x < 4.15 && std::abs(q.y - 2.6) < 0.03;
            }
            EXPECT_TRUE(crossed) << "seed " << seed;
        }
    }
    EXPECT_EQ(found, 20);
}

TEST(Planner, SaysQuicklyWhenNoPathExists)
{
    const auto grid = gridOf(twoRooms(0.58));  // narrower than the 600 mm safety diameter
    Planner planner(grid);
    const PlanResult r = planner.plan({1.0, 1.0}, {7.0, 3.0}, PlannerParams{});
    EXPECT_EQ(r.status, PlanStatus::NoPath);
    EXPECT_EQ(statusKey(r.status), "no_path");
    EXPECT_TRUE(r.roadmap.nodes.empty()) << "decided before building any roadmap";
    EXPECT_NE(r.message.find("no collision-free path exists"), std::string::npos);
}

TEST(Planner, BlockedStartAndGoal)
{
    Planner planner(office());
    EXPECT_EQ(planner.plan({0.1, 1.0}, {7.4, 5.4}, PlannerParams{}).status,
              PlanStatus::StartBlocked);
    EXPECT_EQ(planner.plan({1.0, 1.0}, {1.0, 3.8}, PlannerParams{}).status, PlanStatus::GoalBlocked)
        << "the goal is inside the cabinet";
    EXPECT_EQ(planner.plan({1.0, 1.0}, {50.0, 50.0}, PlannerParams{}).status,
              PlanStatus::GoalBlocked);
}

TEST(Planner, NotFoundSuggestsAResolutionWindow)
{
    Planner planner(office());
    PlannerParams p;
    p.roadmap.nodes = 2;  // only start and goal, which do not see each other
    p.roadmap.passage_nodes = false;
    p.roadmap.medial_axis_nodes = false;
    p.roadmap.max_growth = 0;
    const PlanResult r = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
    EXPECT_EQ(r.status, PlanStatus::NotFound);
    EXPECT_NE(r.message.find("resolution window"), std::string::npos);
}

TEST(Planner, GrowsTheRoadmapWhenAPathMustExist)
{
    Planner planner(office());
    PlannerParams p;
    p.roadmap.nodes = 2;
    p.roadmap.passage_nodes = false;
    p.roadmap.medial_axis_nodes = false;
    p.roadmap.max_growth = 10;
    const PlanResult r = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
    ASSERT_TRUE(r.found()) << r.message;
    EXPECT_GT(r.roadmap.nodes.size(), 2u);
    EXPECT_LE(r.roadmap.nodes.size(), 2u << 10);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings.front().find("grown"), std::string::npos) << r.warnings.front();
}

TEST(Planner, LazyAndEagerCheckingBothGiveFreeRoadmaps)
{
    Planner planner(office());
    for (const bool lazy : {true, false})
    {
        PlannerParams p;
        p.roadmap.lazy_checks = lazy;
        const PlanResult r = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
        ASSERT_TRUE(r.found()) << r.message;
        const CollisionMap& cm = planner.prepared(p);
        for (const auto& [i, j] : r.roadmap.edges)
        {
            ASSERT_TRUE(cm.segmentFreeReference(r.roadmap.nodes[static_cast<std::size_t>(i)],
                                                r.roadmap.nodes[static_cast<std::size_t>(j)]))
                << "reported links are all free (lazy " << lazy << ")";
        }
        EXPECT_EQ(r.roadmap.edges.size(), r.roadmap.links.size());
        if (!lazy)
        {
            EXPECT_GT(r.connection_checks, r.roadmap.edges.size())
                << "eager checks every candidate";
        }
    }
}

TEST(Planner, BacktrackingFindsAPathAndHonoursItsLimits)
{
    Planner planner(office());
    PlannerParams p;
    p.search.method = SearchMethod::Backtracking;
    p.search.max_paths = 5;
    p.search.max_iterations = 200000;
    p.search.max_time = 1e6;  // limits by count only: no wall clock in tests
    const PlanResult r = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
    ASSERT_TRUE(r.found()) << r.message;
    EXPECT_GE(r.search.paths_found, 1u);

    PlannerParams a = p;
    a.search.method = SearchMethod::AStar;
    const PlanResult optimal = planner.plan({1.0, 1.0}, {7.4, 5.4}, a);
    EXPECT_GE(r.search_length, optimal.search_length - 1e-9) << "A* is optimal on the same roadmap";

    p.search.max_iterations = 3;
    const PlanResult limited = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
    EXPECT_TRUE(limited.search.stopped_by_limit);
    EXPECT_FALSE(limited.warnings.empty());
}

TEST(GraphSearch, BacktrackingTimeLimitKeepsTheBestSoFar)
{
    // a ladder graph with many paths; the injected clock runs out after the first check
    Roadmap rm;
    rm.addNode({0, 0}, NodeKind::Start);
    rm.addNode({10, 0}, NodeKind::Goal);
    for (int k = 0; k < 10; ++k)
    {
        rm.addNode({1.0 + k, 1}, NodeKind::Random);
        rm.addNode({1.0 + k, -1}, NodeKind::Random);
    }
    rm.addEdge(0, 2);
    rm.addEdge(0, 3);
    for (int k = 0; k < 9; ++k)
    {
        rm.addEdge(2 + 2 * k, 4 + 2 * k);
        rm.addEdge(3 + 2 * k, 5 + 2 * k);
        rm.addEdge(2 + 2 * k, 3 + 2 * k);
    }
    rm.addEdge(20, 1);
    rm.addEdge(21, 1);
    SearchParams limits;
    limits.max_paths = 1000000;
    limits.max_time = 5;  // s of the injected clock, which ticks 1 s a call
    double clock = 0;
    const SearchResult r = backtrack(rm, 0, 1, limits, [&] { return clock += 1.0; });
    EXPECT_TRUE(r.stopped_by_limit);
    ASSERT_FALSE(r.path.empty()) << "the best path found before the limit";
    EXPECT_EQ(r.path.front(), 0);
    EXPECT_EQ(r.path.back(), 1);
    const SearchResult best = aStar(rm, 0, 1);
    EXPECT_GE(r.length, best.length - 1e-12);
}

TEST(Planner, PreGenerationGridAndWindow)
{
    Planner planner(office());
    PlannerParams p;
    p.roadmap.method = ConnectionMethod::PreGeneration;
    p.roadmap.grid_step = 1.0;
    p.roadmap.window_enabled = true;
    p.roadmap.window_x = 6.5;
    p.roadmap.window_y = 4.5;
    p.roadmap.window_width = 1.5;
    p.roadmap.window_height = 0.8;
    p.roadmap.window_angle = DEG2RAD(30.0);
    p.roadmap.window_share = 0.5;
    const PlanResult r = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
    ASSERT_TRUE(r.found()) << r.message;
    std::size_t grid = 0, window = 0;
    const mrpt::math::TPose2D windowFrame(6.5, 4.5, M_PI / 6);
    for (std::size_t i = 0; i < r.roadmap.nodes.size(); ++i)
    {
        if (r.roadmap.kinds[i] == NodeKind::Grid)
        {
            ++grid;
            // on the 1 m grid: cell centres at half a step from the map's corner (-0.5 m)
            EXPECT_NEAR(std::fmod(r.roadmap.nodes[i].x + 0.5 + 10.0, 1.0), 0.5, 1e-4);
        }
        if (r.roadmap.kinds[i] == NodeKind::Window)
        {
            ++window;
            const TPoint2D local = windowFrame.inverseComposePoint(r.roadmap.nodes[i]);
            EXPECT_LE(std::abs(local.x), 0.75 + 1e-9);
            EXPECT_LE(std::abs(local.y), 0.4 + 1e-9);
        }
    }
    EXPECT_GE(grid, 15u) << "a 1 m grid over the office's free space";
    EXPECT_EQ(window, static_cast<std::size_t>(std::lround(0.5 * (p.roadmap.nodes - 2))))
        << "half of the random nodes";
}

TEST(PlannerParams, IniRoundTripOfEverySection)
{
    PlannerParams p;
    p.robot.safety_radius = 0.25;
    p.roadmap.nodes = 200;
    p.roadmap.max_connection = 2.0;
    p.roadmap.min_connection = 0.005;
    p.roadmap.method = ConnectionMethod::PreGeneration;
    p.roadmap.k_neighbours = 9;
    p.roadmap.max_connections = 6;
    p.roadmap.grid_step = 0.5;
    p.roadmap.window_enabled = true;
    p.roadmap.window_x = -0.1;
    p.roadmap.window_y = 0.2;
    p.roadmap.window_width = 0.3;
    p.roadmap.window_height = 0.4;
    p.roadmap.window_angle = DEG2RAD(12.5);
    p.roadmap.window_share = 0.7;
    p.roadmap.passage_nodes = false;
    p.roadmap.passage_width = 0.099;
    p.roadmap.seed = 1234567890123ull;
    p.search.method = SearchMethod::Backtracking;
    p.search.max_paths = 3;
    p.search.max_iterations = 77;
    p.search.max_time = 0.0125;
    p.smoothing.method = SmoothingMethod::CornerArcs;
    p.smoothing.corner_radius = 0.15;
    p.smoothing.shorten = false;
    p.smoothing.sample_step = 0.005;
    p.smoothing.control_spacing = 0.1;
    PlannerParams q;
    const auto warnings = q.load(mrpt::config::CConfigFileMemory(p.toIni()));
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(q.toIni(), p.toIni());
    EXPECT_EQ(q.roadmap.seed, p.roadmap.seed);
    EXPECT_EQ(q.roadmap.method, ConnectionMethod::PreGeneration);
    EXPECT_EQ(q.smoothing.method, SmoothingMethod::CornerArcs);
    EXPECT_EQ(q.search.max_time, 0.0125);

    for (const char* bad :
         {"[roadmap]\nnodes = 1\n", "[roadmap]\nmethod = random\n",
          "[robot]\nsafety_radius_mm = -1\n", "[search]\nmax_paths = 0\n",
          "[smoothing]\nsample_step_mm = 0\n", "[roadmap]\nmin_connection_mm = 5000\n"})
    {
        PlannerParams r;
        EXPECT_THROW(r.load(mrpt::config::CConfigFileMemory(std::string(bad))), core::InputError)
            << bad;
    }
}

TEST(PlannerParams, FilesInMillimetresAndDegreesLoadAsSI)
{
    PlannerParams p;
    p.load(mrpt::config::CConfigFileMemory(
        std::string("[robot]\nsafety_radius_mm = 350\n[roadmap]\nmax_connection_mm = 1200\n"
                    "window_angle_deg = 90\nwindow_percent = 25\n[search]\nmax_time_ms = 250\n"
                    "[smoothing]\nsample_step_mm = 15\n")));
    EXPECT_EQ(p.robot.safety_radius, 0.35);
    EXPECT_EQ(p.roadmap.max_connection, 1.2);
    EXPECT_NEAR(p.roadmap.window_angle, M_PI / 2, 1e-15);
    EXPECT_EQ(p.roadmap.window_share, 0.25);
    EXPECT_EQ(p.search.max_time, 0.25);
    EXPECT_EQ(p.smoothing.sample_step, 0.015);
}

TEST(Planner, StraightLineWhenTheGoalIsInSight)
{
    Planner planner(office());
    PlannerParams p;
    const PlanResult r = planner.plan({1.0, 1.0}, {2.5, 1.4}, p);
    ASSERT_TRUE(r.found()) << r.message;
    EXPECT_EQ(r.roadmap.nodes.size(), 2u);
    EXPECT_EQ(r.roadmap.edges.size(), 1u);
    EXPECT_NEAR(r.smoothed_length, std::hypot(1.5, 0.4), 1e-9);

    p.roadmap.try_direct = false;  // the thesis always built the roadmap
    const PlanResult full = planner.plan({1.0, 1.0}, {2.5, 1.4}, p);
    ASSERT_TRUE(full.found());
    EXPECT_GT(full.roadmap.nodes.size(), 2u);
}

TEST(Planner, SmoothedCurveHasNoSharpCorners)
{
    // With the default clearance and B-spline spacing the curve rounds every corner: over
    // 20 mm samples the heading never turns by more than 15 degrees (a radius above 75 mm),
    // where the pruned path turns by up to 90.
    Planner planner(office());
    PlannerParams p;
    for (std::uint64_t seed = 1; seed <= 10; ++seed)
    {
        p.roadmap.seed = seed;
        const PlanResult r = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
        ASSERT_TRUE(r.found());
        double maxTurn = 0;
        const Path& c = r.smoothed_path;
        for (std::size_t i = 2; i < c.size(); ++i)
        {
            const TPoint2D d1 = c[i - 1] - c[i - 2], d2 = c[i] - c[i - 1];
            maxTurn = std::max(maxTurn, std::abs(std::atan2(d1.x * d2.y - d1.y * d2.x,
                                                            d1.x * d2.x + d1.y * d2.y)));
        }
        EXPECT_LT(maxTurn, DEG2RAD(15.0)) << "seed " << seed;
        EXPECT_TRUE(referenceFree(planner.prepared(p), c)) << "seed " << seed;
    }
}

TEST(Planner, CancelledBetweenPhases)
{
    Planner planner(office());
    int polls = 0;
    const PlanResult r =
        planner.plan({1.0, 1.0}, {7.4, 5.4}, PlannerParams{}, [&] { return ++polls > 0; });
    EXPECT_EQ(r.status, PlanStatus::Cancelled);
    EXPECT_EQ(statusKey(r.status), "cancelled");
    EXPECT_GE(polls, 1);
    EXPECT_TRUE(r.smoothed_path.empty());
}

TEST(Planner, LinkChecksAreCountedApart)
{
    Planner planner(office());
    PlannerParams p;
    p.roadmap.lazy_checks = false;
    p.roadmap.try_direct = false;
    p.roadmap.medial_axis_nodes = false;  // their links are checked once, when preparing
    p.roadmap.passage_nodes = false;
    const PlanResult r = planner.plan({1.0, 1.0}, {7.4, 5.4}, p);
    ASSERT_TRUE(r.found());
    EXPECT_GE(r.link_checks, r.roadmap.edges.size()) << "every kept link was checked";
    EXPECT_GT(r.connection_checks, r.link_checks) << "pruning and smoothing check segments too";
}
