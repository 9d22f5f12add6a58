// SPDX-License-Identifier: BSD-3-Clause
#include <marco/follow/FollowPath.h>
#include <mrpt/core/bits_math.h>

#include <algorithm>
#include <stdexcept>

namespace marco::follow
{
using behaviour::FuzzySet;

FollowPath::FollowPath(std::unique_ptr<Follower> follower, double cruise_mmps)
    : Behaviour(2, {{"speed_mmps", std::clamp(cruise_mmps, 1.0, 1200.0), 1, 1200, "mm/s"}}),
      m_follower(std::move(follower)),
      m_cruise(cruise_mmps)
{
    if (!m_follower)
    {
        throw std::invalid_argument("follow_path needs a follower");
    }
    if (!(cruise_mmps > 0))
    {
        throw std::invalid_argument("follow_path needs a cruising speed above 0 mm/s");
    }
}

behaviour::Desire FollowPath::evaluate(const behaviour::Perception& p)
{
    behaviour::Desire d;
    if (m_done)
    {
        return d;
    }
    m_last = m_follower->step(p.state);
    if (m_last.done)
    {
        m_done = true;
        return d;
    }
    const double scale = param(0) / m_cruise;
    const auto& speeds = behaviour::speedDomain();
    const auto& turns = behaviour::turnDomain();
    const double v = std::clamp(m_last.v * 1000 * scale, speeds.lo, speeds.hi);
    const double w = std::clamp(mrpt::RAD2DEG(m_last.w) * scale, turns.lo, turns.hi);
    d.speed.addRule(1, FuzzySet::triangle(speeds, v, 20));
    d.turn.addRule(1, FuzzySet::triangle(turns, w, 4));
    d.speed_activity = d.turn_activity = 1;
    return d;
}

}  // namespace marco::follow
