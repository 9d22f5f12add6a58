// SPDX-License-Identifier: BSD-3-Clause
// A follower driving a robot (the simulator, in the benchmark and the tests) along a planned
// path with nothing else in the loop, measured as the missions measure: deviation of the true
// pose from the path (after a start-up stretch), the follower's own tracking error on the
// odometry, braking events, contacts.
#pragma once

#include <marco/follow/Follower.h>
#include <mrpt/math/TPoint2D.h>

#include <cstdint>
#include <vector>

namespace marco::evaluation
{
struct TrialParams
{
    double skip_m{0.5};        //!< m travelled before deviation counts
    double dt{0.05};           //!< s, the control cycle
    double time_limit_s{150};  //!< s of the robot's time
};

struct TrialResult
{
    bool done{false};
    double time{0};  //!< s of the robot's time
    double max_deviation{0},
        mean_deviation{0};      //!< m: ground truth (odometry when none) to the path
    double max_tracking{0};     //!< m: odometry to the path (the follower's own error)
    int braking{0};             //!< dips of the commanded speed the path's bends do not explain
    std::uint64_t contacts{0};  //!< collisions, for robots that count them
};

/** Steps robot and follower every dt until the follower is done or the time limit passes. */
TrialResult runTrial(robot::Robot& robot, follow::Follower& follower,
                     const std::vector<mrpt::math::TPoint2D>& path, const TrialParams& params = {});

}  // namespace marco::evaluation
