// SPDX-License-Identifier: BSD-3-Clause
// Tracking on the office: the simulated robot follows the planner's curve there and back by its
// drifting odometry; the filter, fed the robot's states, keeps its estimate near the ground
// truth while the odometry drifts away from it. Global localisation from particles over the
// free space converges on the truth within metres. A kidnapped robot (put elsewhere, its
// odometry none the wiser) is found again. Bad parameters are refused by name.
#include <gtest/gtest.h>
#include <marco/follow/PurePursuit.h>
#include <marco/localize/LocalizedRobot.h>
#include <marco/localize/Localizer.h>
#include <marco/map/MapLoader.h>
#include <marco/planner/Planner.h>
#include <marco/sim/Simulator.h>

#include <cmath>
#include <optional>

using namespace marco;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
double distance(const TPose2D& a, const TPose2D& b)
{
    return std::hypot(a.x - b.x, a.y - b.y);
}

struct Leg
{
    double max_error{0}, final_error{0}, final_odometry_error{0}, max_cpu_s{0};
    std::uint64_t updates{0};
};

/** Follows the curve by odometry with the filter alongside; errors measured at each update. */
Leg driveAlong(sim::Simulator& sim, localize::Localizer& loc, const std::vector<TPoint2D>& curve)
{
    follow::FollowParams fp;
    fp.speed = 0.3;
    follow::PurePursuit pp(curve, fp);
    Leg r;
    constexpr double dt = 0.05;
    for (int k = 0; k < 4000; ++k)
    {
        const robot::RobotState s = sim.update(dt);
        if (loc.update(s))
        {
            r.max_error = std::max(r.max_error, distance(loc.estimate(), sim.groundTruth()));
            r.max_cpu_s = std::max(r.max_cpu_s, loc.stats().cpu_s);
            ++r.updates;
        }
        const follow::FollowCommand c = pp.track(s.odometry);
        if (c.done)
        {
            break;
        }
        sim.setVelocity(c.v);
        sim.setRotationalVelocity(c.w);
    }
    sim.stop();
    r.final_error = distance(loc.estimate(), sim.groundTruth());
    r.final_odometry_error = distance(sim.state().odometry, sim.groundTruth());
    return r;
}
}  // namespace

TEST(Localizer, TracksTheOfficeCurveThereAndBackNearTheTruthWhileTheOdometryDrifts)
{
    core::Diagnostics warnings;
    const map::World world = map::loadMapOrThrow(MARCO_MAPS_DIR "/office/office.map", {}, warnings);
    const map::Raster raster = map::rasterize(world);
    const auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>(raster.grid);
    planner::Planner planner(grid);
    const auto there = planner.plan({1.0, 1.0}, {7.4, 5.4}, planner::PlannerParams{});
    const auto back = planner.plan({7.4, 5.4}, {1.0, 1.0}, planner::PlannerParams{});
    ASSERT_TRUE(there.found() && back.found());
    const TPoint2D d = there.smoothed_path[1] - there.smoothed_path[0];
    sim::SimParams sp;
    sp.odometry_distance_bias = 0.02;  // (a worn robot: the drift shows within one crossing)
    sp.odometry_turn_bias = 0.02;
    sim::Simulator sim(world, sp, TPose2D(1.0, 1.0, std::atan2(d.y, d.x)));
    localize::Localizer loc(raster);
    loc.track(sim.groundTruth());
    const Leg a = driveAlong(sim, loc, there.smoothed_path);
    const Leg b = driveAlong(sim, loc, back.smoothed_path);
    EXPECT_GT(a.updates, 50u);
    EXPECT_GT(b.updates, 50u);
    // (seed 1 here: the estimate stayed within 27 mm, the odometry ended 443 mm off)
    EXPECT_GT(b.final_odometry_error, 0.3) << "the odometry drifted";
    EXPECT_LT(std::max(a.max_error, b.max_error), 0.08);
    EXPECT_LT(b.final_error, 0.05);
    EXPECT_TRUE(loc.converged());
}

TEST(Localizer, TracksTheCorridorAndThroughTheDoorNearTheTruth)
{
    // a long corridor (the walls alike along it: only its ends and the door fix where along
    // it the robot is), then the door into the room
    core::Diagnostics warnings;
    const map::World world =
        map::loadMapOrThrow(MARCO_MAPS_DIR "/corridor/corridor.map", {}, warnings);
    const map::Raster raster = map::rasterize(world);
    planner::Planner planner(std::make_shared<mrpt::maps::COccupancyGridMap2D>(raster.grid));
    const auto path = planner.plan({1.0, 1.0}, {7.0, 4.5}, planner::PlannerParams{});
    ASSERT_TRUE(path.found()) << path.message;
    const TPoint2D d = path.smoothed_path[1] - path.smoothed_path[0];
    for (const std::uint64_t seed : {1, 2})
    {
        sim::SimParams sp;
        sp.seed = seed;
        sp.odometry_distance_bias = 0.03;
        sp.odometry_turn_bias = 0.03;
        sim::Simulator sim(world, sp, TPose2D(1.0, 1.0, std::atan2(d.y, d.x)));
        localize::LocalizeParams lp;
        lp.seed = seed;
        localize::Localizer loc(raster, lp);
        loc.track(sim.groundTruth());
        const Leg leg = driveAlong(sim, loc, path.smoothed_path);
        EXPECT_GT(leg.updates, 40u) << "seed " << seed;
        // (seeds 1 and 2: at most 79 and 97 mm off, 75 and 81 mm at the end, where the
        // odometry was 170 and 199 mm off: the corridor is the harder place)
        EXPECT_GT(leg.final_odometry_error, 0.1) << "seed " << seed << ": the odometry drifted";
        EXPECT_LT(leg.max_error, 0.15) << "seed " << seed;
        EXPECT_LT(leg.final_error, 0.1) << "seed " << seed;
        EXPECT_LT(leg.final_error, 0.6 * leg.final_odometry_error) << "seed " << seed;
        EXPECT_TRUE(loc.converged()) << "seed " << seed;
    }
}

TEST(Localizer, GlobalLocalisationConvergesOnTheTruthWithinAFewMetres)
{
    core::Diagnostics warnings;
    const map::World world = map::loadMapOrThrow(MARCO_MAPS_DIR "/office/office.map", {}, warnings);
    const map::Raster raster = map::rasterize(world);
    const auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>(raster.grid);
    const auto there =
        planner::Planner(grid).plan({1.0, 1.0}, {7.4, 5.4}, planner::PlannerParams{});
    ASSERT_TRUE(there.found());
    for (const std::uint64_t seed : {1, 2})
    {
        const TPoint2D d = there.smoothed_path[1] - there.smoothed_path[0];
        sim::SimParams sp;
        sp.seed = seed;
        sim::Simulator sim(world, sp, TPose2D(1.0, 1.0, std::atan2(d.y, d.x)));
        localize::LocalizeParams lp;
        lp.seed = seed;
        localize::Localizer loc(raster, lp);
        loc.global();
        EXPECT_FALSE(loc.converged()) << "particles over the whole free space";
        EXPECT_EQ(loc.particles().size(), lp.global_particles);
        follow::FollowParams fp;
        fp.speed = 0.3;
        follow::PurePursuit pp(there.smoothed_path, fp);
        double travelled = 0;
        std::optional<double> convergedAfter;
        TPose2D last = sim.groundTruth();
        for (int k = 0; k < 4000; ++k)
        {
            const robot::RobotState s = sim.update(0.05);
            travelled += distance(last, sim.groundTruth());
            last = sim.groundTruth();
            if (loc.update(s) && !convergedAfter && loc.converged())
            {
                convergedAfter = travelled;
                // (seeds 1 and 2: converged after 2.4 and 2.5 m, 9 and 62 mm off)
                EXPECT_LT(distance(loc.estimate(), sim.groundTruth()), 0.15) << "seed " << seed;
            }
            const follow::FollowCommand c = pp.track(s.odometry);
            if (c.done)
            {
                break;
            }
            sim.setVelocity(c.v);
            sim.setRotationalVelocity(c.w);
        }
        ASSERT_TRUE(convergedAfter) << "seed " << seed;
        EXPECT_LT(*convergedAfter, 10.0) << "seed " << seed;
        EXPECT_LT(distance(loc.estimate(), sim.groundTruth()), 0.05) << "seed " << seed;
        EXPECT_LT(loc.particles().size(), lp.global_particles / 4)
            << "KLD: far fewer particles once converged";
    }
}

TEST(Localizer, AKidnappedRobotIsFoundAgain)
{
    core::Diagnostics warnings;
    const map::World world = map::loadMapOrThrow(MARCO_MAPS_DIR "/office/office.map", {}, warnings);
    const map::Raster raster = map::rasterize(world);
    for (const std::uint64_t seed : {1, 2})
    {
        sim::SimParams sp;
        sp.seed = seed;
        sim::Simulator sim(world, sp, TPose2D(1.0, 1.0, 0.5));
        localize::LocalizeParams lp;
        lp.seed = seed;
        localize::Localizer loc(raster, lp);
        loc.track(sim.groundTruth());
        sim.setVelocity(0.2);
        for (int k = 0; k < 100; ++k)  // 1 m, tracked
        {
            loc.update(sim.update(0.05));
        }
        ASSERT_LT(distance(loc.estimate(), sim.groundTruth()), 0.05);
        // carried to the middle of the office; it then turns on a small circle
        const TPose2D kidnapped(3.5, 3.0, -1.0);
        ASSERT_FALSE(sim.bodyCollides(kidnapped));
        sim.setGroundTruth(kidnapped);
        sim.setVelocity(0.05);
        sim.setRotationalVelocity(0.4);
        std::optional<double> foundAfter;
        std::size_t thrown = 0;
        const double t0 = sim.state().time;
        for (int k = 0; k < 1200 && !foundAfter; ++k)  // (at most 60 s)
        {
            const robot::RobotState s = sim.update(0.05);
            if (loc.update(s))
            {
                thrown += loc.stats().thrown;
                if (loc.converged() && distance(loc.estimate(), sim.groundTruth()) < 0.1)
                {
                    foundAfter = s.time - t0;  // (seeds 1 and 2: 5.9 s each)
                }
            }
        }
        EXPECT_GT(thrown, 0u) << "the poor fit threw particles anew";
        ASSERT_TRUE(foundAfter) << "seed " << seed << ": still "
                                << distance(loc.estimate(), sim.groundTruth()) << " m off";
        EXPECT_LT(*foundAfter, 30.0) << "seed " << seed;
    }
}

TEST(Localizer, RefusesBadParametersNamingTheField)
{
    core::Diagnostics warnings;
    const map::Raster raster =
        map::rasterize(map::loadMapOrThrow(MARCO_MAPS_DIR "/office/office.map", {}, warnings));
    localize::LocalizeParams p;
    p.particles = 0;
    try
    {
        localize::Localizer loc(raster, p);
        ADD_FAILURE() << "zero particles were taken";
    }
    catch (const core::ParamError& e)
    {
        EXPECT_EQ(e.key(), "particles");
    }
    p = {};
    p.kld_min = 500;
    p.kld_max = 100;
    EXPECT_THROW(localize::Localizer(raster, p), core::ParamError);
    p = {};
    p.cone_sigma = 0;
    EXPECT_THROW(localize::Localizer(raster, p), core::ParamError);
}

TEST(LocalizedRobot, ReportsTheEstimateAsItsOdometryAndKeepsTheWheels)
{
    core::Diagnostics warnings;
    const map::World world = map::loadMapOrThrow(MARCO_MAPS_DIR "/office/office.map", {}, warnings);
    const map::Raster raster = map::rasterize(world);
    sim::SimParams sp;
    sp.odometry_distance_bias = 0.05;  // (5 %: 100 mm short over the 2 m driven)
    sim::Simulator sim(world, sp, TPose2D(1.0, 1.0, 0.5));
    localize::LocalizedRobot robot(sim, raster);
    robot.resetOdometry(sim.groundTruth());
    robot.setVelocity(0.2);
    robot::RobotState s;
    for (int k = 0; k < 200; ++k)
    {
        s = robot.update(0.05);
    }
    ASSERT_TRUE(s.wheel_odometry);
    EXPECT_EQ(s.wheel_odometry->x, sim.state().odometry.x) << "the wheels' own, unchanged";
    EXPECT_EQ(s.odometry.x, robot.localizer()->estimate().x) << "odometry is the estimate";
    const double byWheels = distance(*s.wheel_odometry, sim.groundTruth());
    const double byEstimate = distance(s.odometry, sim.groundTruth());
    EXPECT_GT(byWheels, 0.05);
    EXPECT_LT(byEstimate, byWheels / 2);
    EXPECT_EQ(robot.state().odometry.x, s.odometry.x);
    EXPECT_TRUE(s.estimate_converged.value_or(false)) << "tracking, localised";
    EXPECT_TRUE(robot.capabilities().simulated);
}

TEST(LocalizedRobot, IsSwitchedOnAtAPoseAndOffWhileItRuns)
{
    core::Diagnostics warnings;
    const map::World world = map::loadMapOrThrow(MARCO_MAPS_DIR "/office/office.map", {}, warnings);
    const map::Raster raster = map::rasterize(world);
    sim::Simulator sim(world, {}, TPose2D(1.0, 1.0, 0.5));
    localize::LocalizedRobot robot(sim);
    robot.setVelocity(0.2);
    robot::RobotState s = robot.update(0.1);
    EXPECT_FALSE(robot.localizing());
    EXPECT_FALSE(s.wheel_odometry) << "off: the simulator's state as it is";
    EXPECT_EQ(s.odometry.x, sim.state().odometry.x);

    // "set pose here": the estimate starts where the user says, the wheels where they were
    const TPose2D here(1.3, 1.1, 0.4);
    robot.localize(raster, {}, here);
    ASSERT_TRUE(robot.localizing());
    s = robot.update(0.1);
    ASSERT_TRUE(s.wheel_odometry);
    EXPECT_LT(distance(s.odometry, here), 0.05) << "(it moved 20 mm since)";
    EXPECT_GT(distance(*s.wheel_odometry, here), 0.2);

    localize::LocalizeParams bad;
    bad.particles = 0;
    EXPECT_THROW(robot.localize(raster, bad, here), core::ParamError);
    EXPECT_TRUE(robot.localizing()) << "a refused start leaves it as it was";

    robot.stopLocalizing();
    s = robot.update(0.1);
    EXPECT_FALSE(s.wheel_odometry);
    EXPECT_EQ(s.odometry.x, sim.state().odometry.x);
}
