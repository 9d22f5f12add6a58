// SPDX-License-Identifier: BSD-3-Clause
// MRPT's reactive navigator as the third follower: along the planner's office curve, and round
// a crate the plan did not know about, seeing only the sonars. Simulated time only, seeded.
#include <gtest/gtest.h>
#include <marco/evaluation/Trial.h>
#include <marco/follow/ReactiveFollower.h>
#include <marco/map/MapLoader.h>
#include <marco/planner/Planner.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/sim/Simulator.h>

#include <filesystem>

using namespace marco;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
follow::ReactiveParams testParams()
{
    follow::ReactiveParams p;
    p.ptg_cache_dir = (std::filesystem::path(::testing::TempDir()) / "marco_ptg_cache").string();
    return p;
}

void print(const std::string& what, const evaluation::TrialResult& r,
           const follow::ReactiveFollower& f)
{
    std::printf(
        "  %s: %s in %.1f s, deviation max %.0f mm mean %.0f mm, %d braking, %llu contacts%s%s\n",
        what.c_str(), r.done ? "arrived" : "NOT arrived", r.time, r.max_deviation * 1000,
        r.mean_deviation * 1000, r.braking, static_cast<unsigned long long>(r.contacts),
        f.failed() ? ", error: " : "", f.errorMessage().c_str());
}

/** A connected robot standing at `pose` at time t, its sonars silent. */
robot::RobotState standing(const TPose2D& pose, double t)
{
    robot::RobotState s;
    s.connection = robot::ConnectionState::Connected;
    s.odometry = pose;
    s.time = t;
    s.sonars_enabled = true;
    return s;
}
}  // namespace

TEST(ReactiveFollower, FollowsTheOfficeCurveAt300WithoutContact)
{
    core::Diagnostics warnings;
    const map::World world = map::loadMapOrThrow(MARCO_MAPS_DIR "/office/office.map", {}, warnings);
    const auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>(map::rasterize(world).grid);
    planner::Planner planner(grid);
    const planner::PlanResult plan = planner.plan({1.0, 1.0}, {7.4, 5.4}, planner::PlannerParams{});
    ASSERT_TRUE(plan.found());
    const auto& curve = plan.smoothed_path;
    const TPoint2D d = curve[1] - curve[0];
    for (const std::uint64_t seed : {1u, 2u, 3u})
    {
        sim::SimParams sp;
        sp.seed = seed;
        sp.max_velocity = 1.0;
        sim::Simulator sim(world, sp, TPose2D(1.0, 1.0, std::atan2(d.y, d.x)));
        follow::FollowParams fp;
        fp.speed = 0.3;
        follow::ReactiveFollower f(curve, fp, sim.info(), testParams());
        const evaluation::TrialResult r = evaluation::runTrial(sim, f, curve);
        print("office, seed " + std::to_string(seed), r, f);
        EXPECT_TRUE(r.done) << seed << ": " << f.errorMessage();
        EXPECT_FALSE(f.failed()) << f.errorMessage();
        EXPECT_EQ(r.contacts, 0u) << seed;
        // measured over seeds 1-12: max 178-230 mm, mean 74-127 mm, 28.7-31.7 s (pure pursuit:
        // 78 mm, 38 mm, 26.4 s); MRPT picks among its trajectories afresh every cycle, so it
        // weaves about the curve
        EXPECT_LE(r.max_deviation, 0.35) << seed;
        EXPECT_LE(r.mean_deviation, 0.20) << seed;
        EXPECT_LE(r.time, 45.0) << seed;
    }
}

TEST(ReactiveFollower, GetsRoundACrateThePlanDidNotKnow)
{
    // the plan: a straight line through a room; the crate is in the simulator's world only
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 8, 4);
    w.objects.push_back(map::rectangleObject("crate", map::ObjectCode::Fixed, 3.5, 1.5, 0.4, 1.0));
    const std::vector<TPoint2D> line{{1.0, 2.0}, {6.5, 2.0}};
    for (const std::uint64_t seed : {1u, 2u, 3u})
    {
        sim::SimParams sp;
        sp.resolution = 0.02;
        sp.seed = seed;
        sim::Simulator sim(w, sp, TPose2D(1.0, 2.0, 0));
        follow::FollowParams fp;
        fp.speed = 0.3;
        follow::ReactiveFollower f(line, fp, sim.info(), testParams());
        const evaluation::TrialResult r = evaluation::runTrial(sim, f, line, {0.5, 0.05, 60});
        print("crate, seed " + std::to_string(seed), r, f);
        EXPECT_TRUE(r.done) << seed << ": " << f.errorMessage();
        EXPECT_EQ(r.contacts, 0u) << seed;
        // round it, not through it: the crate reaches 0.5 m either side of the line and the
        // body 0.19 m beyond its axle (measured over seeds 1-12: 1.02-1.37 m), and within the room
        EXPECT_GE(r.max_deviation, 0.5 + 0.5 * robot::pioneer2dx::kWidth) << seed;
        EXPECT_LE(r.max_deviation, 1.8) << seed;
    }
}

TEST(ReactiveFollower, FailsOnTheRobotsClockWhenItCannotMove)
{
    // the robot never moves, whatever MRPT commands: no progress for stuck_timeout_s of robot
    // time (a few milliseconds of wall clock) is an error, with the speeds then zero
    follow::ReactiveParams p = testParams();
    p.stuck_timeout_s = 2.0;
    follow::ReactiveFollower f({{0, 0}, {3, 0}}, {}, {}, p);
    follow::FollowCommand c;
    double t = 0;
    bool commanded = false;
    for (; t < 10 && !f.failed(); t += 0.05)
    {
        c = f.step(standing({0, 0, 0}, t));
        commanded = commanded || c.v > 0;
    }
    EXPECT_TRUE(commanded) << "MRPT set off towards the first waypoint";
    ASSERT_TRUE(f.failed());
    EXPECT_NEAR(t, 2.0, 0.2) << "timed on the robot's clock";
    EXPECT_NE(f.errorMessage().find("no progress"), std::string::npos) << f.errorMessage();
    c = f.step(standing({0, 0, 0}, t));
    EXPECT_FALSE(c.done);
    EXPECT_EQ(c.v, 0.0);
    EXPECT_EQ(c.w, 0.0);
}

TEST(ReactiveFollower, ReportsMrptsNavigationError)
{
    // a robot that gives no pose (not connected): MRPT goes to NAV_ERROR
    follow::ReactiveFollower f({{0, 0}, {3, 0}}, {}, {}, testParams());
    robot::RobotState lost = standing({0, 0, 0}, 1.0);
    lost.connection = robot::ConnectionState::Lost;
    const follow::FollowCommand c = f.step(lost);
    EXPECT_FALSE(c.done);
    EXPECT_EQ(c.v, 0.0);
    EXPECT_EQ(c.w, 0.0);
    ASSERT_TRUE(f.failed());
    EXPECT_FALSE(f.errorMessage().empty());
    std::printf("  error: %s\n", f.errorMessage().c_str());
}

TEST(ReactiveFollower, DoneWithinTheGoalToleranceAndWaypointsAlongThePath)
{
    follow::ReactiveParams p = testParams();
    p.waypoint_spacing_m = 0.5;
    follow::ReactiveFollower f({{0, 0}, {2, 0}, {2, 1.2}}, {}, {}, p);
    const auto& wps = f.waypoints();
    ASSERT_EQ(wps.size(), 6u) << "every 0.5 m of the 3.2 m path, then its end";
    EXPECT_NEAR(wps[0].x, 0.5, 1e-9);
    EXPECT_NEAR(wps[4].x, 2.0, 1e-9);
    EXPECT_NEAR(wps[4].y, 0.5, 1e-9);
    EXPECT_NEAR(wps.back().y, 1.2, 1e-9);
    EXPECT_TRUE(std::filesystem::is_directory(f.ptgCacheDir()));
    const follow::FollowCommand c = f.step(standing({2.0, 1.17, M_PI / 2}, 0.0));
    EXPECT_TRUE(c.done) << "30 mm from the end, within the default 40 mm";
    EXPECT_FALSE(f.failed());
}

TEST(ReactiveFollower, RefusesBadPathsAndParameters)
{
    EXPECT_THROW(follow::ReactiveFollower({{1, 1}, {1, 1}}, {}, {}, testParams()),
                 std::invalid_argument);
    follow::ReactiveParams p = testParams();
    p.holonomic_method = "CHolonomicMagic";
    EXPECT_THROW(follow::ReactiveFollower({{0, 0}, {1, 0}}, {}, {}, p), core::ParamError);
    p = testParams();
    p.body_rear_m = 0.3;
    EXPECT_THROW(follow::ReactiveFollower({{0, 0}, {1, 0}}, {}, {}, p), core::ParamError);
    follow::FollowParams fp;
    fp.speed = 0;
    EXPECT_THROW(follow::ReactiveFollower({{0, 0}, {1, 0}}, fp, {}, testParams()),
                 core::ParamError);
}
