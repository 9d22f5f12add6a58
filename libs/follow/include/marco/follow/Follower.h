// SPDX-License-Identifier: BSD-3-Clause
// What every path follower is: each control cycle it is given the robot's state (its
// odometric pose, speeds and sonars) and answers with the speeds to command.
#pragma once

#include <marco/follow/Failure.h>
#include <marco/robot/Robot.h>

#include <string>

namespace marco::follow
{
/** What a follower tells the robot each cycle. */
struct FollowCommand
{
    double v{0}, w{0};  //!< m/s, rad/s
    bool done{false};
    double cross_track{0};  //!< m from the path now (as the follower sees it)
};

/** Anything that follows a planned path. step() is given the robot's state each cycle: its
 *  odometric pose, and for a reactive follower the sonars. */
class Follower
{
public:
    virtual ~Follower() = default;
    virtual FollowCommand step(const robot::RobotState& state) = 0;
    /** Why it gave up, for good (it then commands a standstill): FailureReason::FollowerGaveUp
     *  and a message; FailureReason::None while it has not. */
    virtual Failure failure() const { return {}; }
};

}  // namespace marco::follow
