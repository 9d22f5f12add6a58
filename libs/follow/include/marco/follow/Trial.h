// SPDX-License-Identifier: BSD-3-Clause
// A follower driving the simulator along a planned path, measured as the follow benchmark and
// the missions report it: deviation of the true pose from the path (after a start-up
// stretch), the follower's own tracking error on the odometry, braking events, contacts.
#pragma once

#include <marco/follow/Braking.h>
#include <marco/follow/PurePursuit.h>
#include <marco/follow/SpeedProfile.h>
#include <marco/sim/Simulator.h>

namespace marco::follow
{
struct TrialResult
{
    bool done{false};
    double time{0};                              //!< s of simulated time
    double max_deviation{0}, mean_deviation{0};  //!< m: ground truth to the path
    double max_tracking{0};  //!< m: odometry to the path (the follower's own error)
    int braking{
        0};  //!< dips of the commanded speed the path's bends do not explain (PathBrakingCounter)
    std::uint64_t contacts{0};
};

/** Steps sim and follower every dt until the follower is done or time_limit passes. Deviation
 *  counts only after the first skip metres travelled. */
TrialResult runTrial(sim::Simulator& sim, Follower& follower,
                     const std::vector<mrpt::math::TPoint2D>& path, double skip = 0.5,
                     double dt = 0.05, double time_limit = 150);

/** Distance from p to a polyline, m. */
double distanceToPath(const std::vector<mrpt::math::TPoint2D>& path, const mrpt::math::TPoint2D& p);

}  // namespace marco::follow
