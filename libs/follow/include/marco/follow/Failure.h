// SPDX-License-Identifier: BSD-3-Clause
// Why driving somewhere did not work out, as one enum for programs and a line for people: what
// a follower, the navigator and a mission report all say when they end without success.
#pragma once

#include <string>

namespace marco::follow
{
enum class FailureReason
{
    None,               //!< no failure
    StartBlocked,       //!< the robot's safety disc does not fit where it is
    GoalBlocked,        //!< ... nor at the goal
    NoPath,             //!< start and goal are in separate free regions
    PathNotFound,       //!< a path may exist, but the planner did not find one
    FollowerGaveUp,     //!< the path follower could not go on (or could not start)
    Blocked,            //!< the way stayed blocked after every replanning allowed
    RobotLost,          //!< the robot's connection was lost
    RobotClockStopped,  //!< the robot's clock stood still: it is gone
    LogEnded,           //!< a replayed recording came to its end
    TimeLimit,          //!< the time allowed ran out
    Cancelled,          //!< somebody stopped it
    Collision           //!< the robot touched an obstacle (runs that must not)
};

/** "no_path", "follower_gave_up", ...: for reports and scripts. */
std::string failureKey(FailureReason reason);

struct Failure
{
    FailureReason reason{FailureReason::None};
    std::string message;  //!< for people; empty with FailureReason::None

    explicit operator bool() const { return reason != FailureReason::None; }
};

}  // namespace marco::follow
