// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/robot/Robot.h>
#include <mrpt/math/wrap2pi.h>

#include <random>

using marco::robot::odometryFrame;
using mrpt::math::TPose2D;

TEST(OdometryFrame, ComposedWithTheOdometryItGivesThePose)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coordinate(-50, 50), angle(-4, 4);
    for (int k = 0; k < 1000; ++k)
    {
        const TPose2D pose(coordinate(rng), coordinate(rng), angle(rng)),
            odometry(coordinate(rng), coordinate(rng), angle(rng));
        const TPose2D frame = odometryFrame(pose, odometry);
        const TPose2D reads = frame + odometry;
        ASSERT_NEAR(reads.x, pose.x, 1e-9) << k;
        ASSERT_NEAR(reads.y, pose.y, 1e-9) << k;
        ASSERT_NEAR(mrpt::math::wrapToPi(reads.phi - pose.phi), 0, 1e-12) << k;
        ASSERT_LE(std::abs(frame.phi), M_PI) << k;
    }
}
