// SPDX-License-Identifier: BSD-3-Clause
// A run recorded while it was localised live, localised again offline from its rawlog: the two
// estimates agree, because the recording keeps what the filter weighed (the wheels' odometry,
// each echo at its firing time).
#include <gtest/gtest.h>
#include <marco/follow/PurePursuit.h>
#include <marco/localize/OfflineLocalization.h>
#include <marco/map/MapLoader.h>
#include <marco/planner/Planner.h>
#include <marco/rawlog/Rawlog.h>
#include <marco/rawlog/ReplayRobot.h>
#include <marco/sim/Simulator.h>

#include <cmath>
#include <filesystem>
#include <map>

using namespace marco;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
double distance(const TPose2D& a, const TPose2D& b)
{
    return std::hypot(a.x - b.x, a.y - b.y);
}
}  // namespace

TEST(OfflineLocalization, ARecordedRunLocalisedOfflineMatchesTheLiveEstimate)
{
    core::Diagnostics warnings;
    const map::World world = map::loadMapOrThrow(MARCO_MAPS_DIR "/office/office.map", {}, warnings);
    const map::Raster raster = map::rasterize(world);
    planner::Planner planner(std::make_shared<mrpt::maps::COccupancyGridMap2D>(raster.grid));
    const auto path = planner.plan({1.0, 1.0}, {7.4, 5.4}, planner::PlannerParams{});
    ASSERT_TRUE(path.found());
    const TPoint2D d = path.smoothed_path[1] - path.smoothed_path[0];
    sim::SimParams sp;
    sp.seed = 3;
    sp.odometry_distance_bias = 0.02;
    sp.odometry_turn_bias = 0.02;
    const TPose2D start(1.0, 1.0, std::atan2(d.y, d.x));
    sim::Simulator sim(world, sp, start);
    localize::LocalizeParams lp;
    lp.seed = 3;
    localize::Localizer live(raster, lp);
    live.track(start);

    const std::string file = ::testing::TempDir() + "/offline_localization.rawlog";
    std::map<long, TPose2D> liveEstimates;  //!< by the recording's time, in ms
    localize::ErrorStats liveError;
    {
        rawlog::Recorder recorder(file);
        follow::FollowParams fp;
        fp.speed = 0.3;
        follow::PurePursuit pp(path.smoothed_path, fp);
        constexpr double dt = 0.1;
        const double t0 = sim.state().time;
        for (int k = 0; k < 2000; ++k)
        {
            const robot::RobotState s = sim.update(dt);
            recorder.record(s);
            live.update(s);
            liveEstimates[std::lround((s.time - t0) * 1000)] = live.estimate();
            liveError.add(distance(live.estimate(), sim.groundTruth()));
            const follow::FollowCommand c = pp.track(s.odometry);
            if (c.done)
            {
                break;
            }
            sim.setVelocity(c.v);
            sim.setRotationalVelocity(c.w);
        }
    }

    rawlog::ReplayRobot replay(rawlog::readRawlog(file));
    ASSERT_LT(distance(replay.state().odometry, start), 1e-3)
        << "before its first record, the replay is where the recording's odometry starts";
    localize::Localizer offline(raster, lp);
    offline.track(replay.state().odometry);
    const auto r = localize::localizeOffline(replay, offline, replay.duration());
    ASSERT_GT(r.samples.size(), 100u);
    ASSERT_GT(r.times.n, 40u);
    double maxApart = 0;
    std::size_t compared = 0;
    for (const auto& s : r.samples)
    {
        const auto it = liveEstimates.find(std::lround(s.time * 1000));
        if (it != liveEstimates.end())
        {
            maxApart = std::max(maxApart, distance(it->second, s.estimate));
            ++compared;
        }
    }
    EXPECT_GT(compared, r.samples.size() * 9 / 10);
    // (the offline samples are 10 ms off the live ones: the recording starts at the first
    // sonar firing, 10 ms into the run)
    EXPECT_LT(maxApart, 0.02) << "live error max " << liveError.max << ", offline "
                              << r.estimate_error.max;
    EXPECT_LT(r.estimate_error.max, 0.05);
    EXPECT_LT(r.estimate_error.max, r.odometry_error.max + 0.01);
    std::filesystem::remove(file);
}
