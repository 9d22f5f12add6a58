// SPDX-License-Identifier: BSD-3-Clause
// The planner's smoothed curve across the office, followed by the simulated robot at the
// thesis' speeds. Deviation is measured on the ground truth, after the first 0.5 m.
#include <gtest/gtest.h>
#include <marco/follow/PurePursuit.h>
#include <marco/map/MapLoader.h>
#include <marco/planner/Planner.h>
#include <marco/sim/Simulator.h>

using namespace marco;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
double distanceTo(const std::vector<TPoint2D>& curve, const TPoint2D& p)
{
    double best = 1e18;
    for (std::size_t i = 1; i < curve.size(); ++i)
    {
        const TPoint2D a = curve[i - 1], d = curve[i] - a;
        const double t = std::clamp(((p - a).x * d.x + (p - a).y * d.y) / std::max(1e-12, d.sqrNorm()), 0.0, 1.0);
        best = std::min(best, (a + d * t - p).norm());
    }
    return best;
}

struct FollowRun
{
    bool done{false};
    double max_deviation{0}, mean_deviation{0}, time{0};
    std::uint64_t collisions{0};
    int braking{0};  //!< times the commanded speed fell by over 20 % before the last metre
};

/** exact_odometry: a simulator whose odometry does not drift, to see the follower's own error. */
FollowRun followAt(double speed_mmps, bool exact_odometry = false)
{
    core::Diagnostics warnings;
    map::World world = map::loadMapOrThrow(MARCO_MAPS_DIR "/office/office.map", {}, warnings);
    const auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>(map::rasterize(world).grid);
    planner::Planner planner(grid);
    const planner::PlanResult plan = planner.plan({1.0, 1.0}, {7.4, 5.4}, planner::PlannerParams{});
    EXPECT_TRUE(plan.found());
    const auto& curve = plan.smoothed_path;
    const TPoint2D d = curve[1] - curve[0];
    sim::SimParams sp;
    sp.max_velocity_mmps = 1000;
    if (exact_odometry)
    {
        sp.odometry_distance_noise_mm = sp.odometry_heading_noise_deg = 0;
        sp.odometry_distance_bias_percent = sp.odometry_turn_bias_percent = 0;
    }
    sim::Simulator sim(world, sp, TPose2D(1.0, 1.0, std::atan2(d.y, d.x)));
    follow::FollowParams fp;
    fp.speed_mmps = speed_mmps;
    follow::PurePursuit pp(curve, fp);
    FollowRun r;
    double travelled = 0, sum = 0, lastV = 0;
    int samples = 0;
    TPose2D last = sim.groundTruth();
    for (int k = 0; k < 3000; ++k)
    {
        const auto s = sim.update(0.05);
        const auto c = pp.step(s.odometry);
        if (c.done)
        {
            r.done = true;
            break;
        }
        if (travelled < pp.length() - 1.0 && c.v < 0.8 * lastV)
        {
            ++r.braking;
        }
        lastV = c.v;
        sim.setVelocity(c.v);
        sim.setRotationalVelocity(c.w);
        const TPose2D g = sim.groundTruth();
        travelled += std::hypot(g.x - last.x, g.y - last.y);
        last = g;
        if (travelled > 0.5)
        {
            const double dev = distanceTo(curve, {g.x, g.y});
            r.max_deviation = std::max(r.max_deviation, dev);
            sum += dev;
            ++samples;
        }
    }
    r.time = sim.state().time;
    r.mean_deviation = samples ? sum / samples : 0;
    r.collisions = sim.collisions();
    return r;
}
}  // namespace

TEST(PurePursuit, FollowsTheOfficeCurveAtEverySpeed)
{
    for (const double speed : {100.0, 200.0, 300.0, 700.0})
    {
        const FollowRun r = followAt(speed);
        std::printf("  %4.0f mm/s: %s in %.1f s, deviation max %.0f mm mean %.0f mm, %d braking, %llu contacts\n",
                    speed, r.done ? "arrived" : "NOT arrived", r.time, r.max_deviation * 1000, r.mean_deviation * 1000,
                    r.braking, static_cast<unsigned long long>(r.collisions));
        EXPECT_TRUE(r.done) << speed;
        EXPECT_EQ(r.collisions, 0u) << speed;
        EXPECT_EQ(r.braking, 0) << speed;
    }
}

TEST(PurePursuit, TracksTheCurveWithinTheTargetsOnExactOdometry)
{
    // the follower's own error, without the odometry's drift: the targets
    for (const auto& [speed, limit] : {std::pair{100.0, 0.030}, std::pair{200.0, 0.040}, std::pair{300.0, 0.050},
                                       std::pair{700.0, 0.080}})
    {
        const FollowRun r = followAt(speed, /*exact_odometry=*/true);
        std::printf("  %4.0f mm/s on exact odometry: max %.0f mm, mean %.0f mm\n", speed, r.max_deviation * 1000,
                    r.mean_deviation * 1000);
        EXPECT_TRUE(r.done);
        EXPECT_LE(r.max_deviation, limit) << speed;
    }
}

TEST(PurePursuit, RefusesBadCurvesAndParameters)
{
    EXPECT_THROW(follow::PurePursuit({{1, 1}, {1, 1}}), std::invalid_argument);
    follow::FollowParams p;
    p.speed_mmps = 0;
    EXPECT_THROW(follow::PurePursuit({{0, 0}, {1, 0}}, p), core::ParamError);
    follow::PurePursuit straight({{0, 0}, {2, 0}});
    EXPECT_NEAR(straight.profileSpeed(0.5), 0.3, 1e-9) << "cruising";
    EXPECT_NEAR(straight.profileSpeed(1.99), std::sqrt(2 * 0.3 * 0.01), 1e-9) << "braking at 300 mm/s2, only for the goal";
    EXPECT_DOUBLE_EQ(straight.profileSpeed(2.0), 0.0);
}
