// SPDX-License-Identifier: BSD-3-Clause
#include <marco/follow/Braking.h>

#include <algorithm>

namespace marco::follow
{
using mrpt::math::TPoint2D;

PathBrakingCounter::PathBrakingCounter(const std::vector<TPoint2D>& path, double lateral_accel,
                                       double deceleration)
    : m_limit(path, lateral_accel, deceleration), m_goal(path.back())
{
}

void PathBrakingCounter::add(double speed, const TPoint2D& where)
{
    m_peak = std::max(m_peak, speed);
    const double allowed = std::min(m_peak, m_limit.here(where));
    // as fast as the path lets it go counts as the peak; slower, as that much below it
    const double relative = allowed > 1e-9 ? std::min(m_peak, speed * m_peak / allowed) : speed;
    m_counter.add(relative, (where - m_goal).norm());
}

}  // namespace marco::follow
