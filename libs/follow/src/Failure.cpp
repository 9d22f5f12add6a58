// SPDX-License-Identifier: BSD-3-Clause
#include <marco/follow/Failure.h>

namespace marco::follow
{
std::string failureKey(FailureReason reason)
{
    switch (reason)
    {
        case FailureReason::None:
            return "none";
        case FailureReason::StartBlocked:
            return "start_blocked";
        case FailureReason::GoalBlocked:
            return "goal_blocked";
        case FailureReason::NoPath:
            return "no_path";
        case FailureReason::PathNotFound:
            return "path_not_found";
        case FailureReason::FollowerGaveUp:
            return "follower_gave_up";
        case FailureReason::Blocked:
            return "blocked";
        case FailureReason::RobotLost:
            return "robot_lost";
        case FailureReason::RobotClockStopped:
            return "robot_clock_stopped";
        case FailureReason::LogEnded:
            return "log_ended";
        case FailureReason::TimeLimit:
            return "time_limit";
        case FailureReason::Cancelled:
            return "cancelled";
        case FailureReason::Collision:
            return "collision";
    }
    return "unknown";
}

}  // namespace marco::follow
