// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/Units.h>
#include <marco/follow/FollowPath.h>

#include <algorithm>
#include <stdexcept>

namespace marco::follow
{
using behaviour::FuzzySet;

namespace
{
double positive(double cruise)
{
    if (!(cruise > 0))
    {
        throw std::invalid_argument("follow_path needs a cruising speed above 0 mm/s");
    }
    return cruise;
}
}  // namespace

FollowPath::FollowPath(std::unique_ptr<Follower> follower, double cruise)
    : Behaviour(2,
                {{"speed_mmps", std::clamp(m2mm(positive(cruise)), 1.0, 1200.0), 1, 1200, "mm/s"}}),
      m_follower(std::move(follower)),
      m_cruise(cruise)
{
    if (!m_follower)
    {
        throw std::invalid_argument("follow_path needs a follower");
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
    const double scale = si(0) / m_cruise;
    const auto& speeds = behaviour::speedDomain();
    const auto& turns = behaviour::turnDomain();
    const double v = std::clamp(m_last.v * scale, speeds.lo, speeds.hi);
    const double w = std::clamp(m_last.w * scale, turns.lo, turns.hi);
    d.speed.addRule(1, FuzzySet::triangle(speeds, v, 0.020));
    d.turn.addRule(1, FuzzySet::triangle(turns, w, DEG2RAD(4.0)));
    d.speed_activity = d.turn_activity = 1;
    return d;
}

}  // namespace marco::follow
