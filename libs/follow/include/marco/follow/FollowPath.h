// SPDX-License-Identifier: BSD-3-Clause
// Path following as a behaviour [thesis experiment 7.5]: a follower's speeds become
// the behaviour's desirabilities, so the engine blends them with keep-off (slowing near
// obstacles) and avoid-collision (turning away, with precedence). Pushed off the path, the
// follower steers back onto it.
#pragma once

#include <marco/behaviour/Behaviour.h>
#include <marco/follow/Follower.h>

#include <memory>

namespace marco::follow
{
class FollowPath final : public behaviour::Behaviour
{
public:
    /** cruise: the speed the follower was made for, m/s. The parameter speed_mmps (default
     *  that speed, in mm/s) scales the follower's speeds, turn rates with them, so the path's
     *  geometry stays as planned at any speed. Priority 2, like constant velocity. */
    FollowPath(std::unique_ptr<Follower> follower, double cruise);
    std::string name() const override { return "follow_path"; }
    behaviour::Desire evaluate(const behaviour::Perception& p) override;

    /** The follower said it is at the end of the path (the behaviour then has no opinion). */
    bool done() const { return m_done; }
    /** The follower gave up (see Follower::failure); FailureReason::None while it has not. */
    Failure failure() const { return m_follower->failure(); }
    /** The last command before scaling and blending. */
    const FollowCommand& lastCommand() const { return m_last; }

private:
    std::unique_ptr<Follower> m_follower;
    double m_cruise;  //!< m/s
    FollowCommand m_last;
    bool m_done{false};
};

}  // namespace marco::follow
