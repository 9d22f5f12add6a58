// SPDX-License-Identifier: BSD-3-Clause
// What a run is measured by: clearance of the body, deviation after the start stretch,
// trajectory at its own rate, behaviour spells.
#include <gtest/gtest.h>
#include <marco/evaluation/Measures.h>
#include <marco/robot/Pioneer2DX.h>

using namespace marco;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
/** Free cells at 20 mm from -3 m to 8 m each way (beyond the grid is an obstacle), with a
 *  wall column at x = 4 m. */
mrpt::maps::COccupancyGridMap2D roomWithWall()
{
    mrpt::maps::COccupancyGridMap2D g(-3, 8, -3, 8, 0.02);
    g.fill(1.0f);
    for (double y = -2.99; y < 8; y += 0.02)
    {
        g.setCell(g.x2idx(4.01), g.y2idx(y), 0.0f);
    }
    return g;
}
}  // namespace

TEST(RunMeasures, ClearanceIsTheGapBetweenTheBodysNearestSideAndTheWall)
{
    const auto world = std::make_shared<const map::DistanceField>(roomWithWall());
    const auto minClearance = [&](const TPose2D& pose)
    {
        evaluation::RunMeasures measures(world);
        evaluation::RunSample s;
        s.truth = s.odometry = pose;
        measures.add(s);
        return measures.result(0, pose).min_clearance_m.value();
    };
    // facing the wall from x = 2: the front of the body is nearest
    const double front = 4.0 - (2.0 + robot::pioneer2dx::kBodyFront);
    EXPECT_NEAR(minClearance(TPose2D(2.0, 2.5, 0)), front, 0.03);
    // backing onto it: the rear is nearest (kBodyRear is negative)
    const double rear = 4.0 - (2.0 - robot::pioneer2dx::kBodyRear);
    EXPECT_NEAR(minClearance(TPose2D(2.0, 2.5, M_PI)), rear, 0.03);
    // off the grid: touching its edge
    EXPECT_EQ(minClearance(TPose2D(-2.95, 2.5, 0)), 0.0);
}

TEST(RunMeasures, DeviationCountsAfterTheStartStretchAndBehaviourSpellsAreKept)
{
    evaluation::MeasureParams params;
    params.skip_m = 0.5;
    evaluation::RunMeasures measures(nullptr, params);
    measures.startLeg({{0, 0}, {10, 0}});
    const std::vector<std::pair<std::string, double>> idle{{"keep_off", 0.0}};
    const std::vector<std::pair<std::string, double>> busy{{"keep_off", 0.5}};
    // 4 s at 0.25 m/s sampled at 20 Hz; 0.3 m off the path in the first 0.4 m, then 0.1 m off;
    // keep_off engaged from 1 s to 2 s
    for (int k = 0; k <= 80; ++k)
    {
        const double t = 0.05 * k, x = 0.25 * t;
        evaluation::RunSample s;
        s.t = t;
        s.truth = TPose2D(x, x < 0.4 ? 0.3 : 0.1, 0);
        s.odometry = TPose2D(x, 0.05, 0);
        s.commanded_speed = 0.25;
        s.following = true;
        s.activity = t >= 1 && t < 2 ? &busy : &idle;
        s.dt = 0.05;
        measures.add(s);
    }
    const evaluation::Measurements m = measures.result(4.0, TPose2D(1, 0.1, 0));
    EXPECT_NEAR(m.max_deviation_m, 0.1, 1e-9) << "the 0.3 m of the start stretch do not count";
    EXPECT_NEAR(m.mean_deviation_m, 0.1, 1e-9);
    EXPECT_NEAR(m.max_tracking_m, 0.05, 1e-9);
    EXPECT_GT(m.travelled_m, 1.0);
    EXPECT_EQ(m.trajectory.size(), 41u) << "10 Hz of 20 Hz samples";
    EXPECT_FALSE(m.min_clearance_m) << "no grid: no clearance";
    ASSERT_EQ(m.behaviours.size(), 1u);
    EXPECT_NEAR(m.behaviours[0].active_s, 81 * 0.05, 1e-9);
    EXPECT_NEAR(m.behaviours[0].max_activity, 0.5, 1e-12);
    ASSERT_EQ(m.behaviours[0].engaged.size(), 1u);
    EXPECT_NEAR(m.behaviours[0].engaged[0].first, 1.0, 1e-9);
    EXPECT_NEAR(m.behaviours[0].engaged[0].second, 2.0, 1e-9);
    EXPECT_EQ(m.braking_events, 0) << "a constant speed never brakes";
}
