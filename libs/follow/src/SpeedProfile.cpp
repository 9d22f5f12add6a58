// SPDX-License-Identifier: BSD-3-Clause
#include <marco/follow/SpeedProfile.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marco::follow
{
using mrpt::math::TPoint2D;

PathProjection projectOntoPath(const std::vector<TPoint2D>& path, const TPoint2D& p)
{
    PathProjection best;
    double s = 0;
    for (std::size_t i = 1; i < path.size(); ++i)
    {
        const TPoint2D a = path[i - 1], d = path[i] - a;
        const double t = std::clamp(
            ((p - a).x * d.x + (p - a).y * d.y) / std::max(1e-12, d.sqrNorm()), 0.0, 1.0);
        const double dist = (a + d * t - p).norm();
        const double length = std::sqrt(d.sqrNorm());
        if (dist < best.distance)
        {
            best = {s + t * length, dist};
        }
        s += length;
    }
    return best;
}

PathSpeedLimit::PathSpeedLimit(const std::vector<TPoint2D>& path, double lateral_accel,
                               double deceleration, double cap)
    : m_deceleration(deceleration)
{
    for (const auto& p : path)
    {
        if (m_path.empty() || (p - m_path.back()).norm() > 1e-6)
        {
            m_path.push_back(p);
        }
    }
    if (m_path.size() < 2 || !(lateral_accel > 0) || !(deceleration > 0) || !(cap > 0))
    {
        throw std::invalid_argument(
            "a path's speed limit needs two distinct points, positive accelerations and a positive "
            "cap");
    }
    const std::size_t n = m_path.size();
    m_s.assign(n, 0);
    for (std::size_t i = 1; i < n; ++i)
    {
        m_s[i] = m_s[i - 1] + (m_path[i] - m_path[i - 1]).norm();
    }
    m_bend.assign(n, cap);
    for (std::size_t i = 0; i < n; ++i)
    {
        std::size_t a = i, b = i;
        while (a > 0 && m_s[i] - m_s[a] < 0.1)
        {
            --a;
        }
        while (b + 1 < n && m_s[b] - m_s[i] < 0.1)
        {
            ++b;
        }
        if (a == i || b == i)
        {
            continue;
        }
        const TPoint2D d1 = m_path[i] - m_path[a], d2 = m_path[b] - m_path[i];
        const double turn =
            std::abs(std::atan2(d1.x * d2.y - d1.y * d2.x, d1.x * d2.x + d1.y * d2.y));
        const double curvature = turn / std::max(1e-6, m_s[b] - m_s[a]) * 2.0;
        if (curvature > 1e-6)
        {
            m_bend[i] = std::min(cap, std::sqrt(lateral_accel / curvature));
        }
    }
    m_ahead = m_bend;
    m_ahead.back() = 0;
    for (std::size_t i = n - 1; i-- > 0;)
    {
        m_ahead[i] = std::min(m_ahead[i], std::sqrt(m_ahead[i + 1] * m_ahead[i + 1] +
                                                    2 * deceleration * (m_s[i + 1] - m_s[i])));
    }
}

double PathSpeedLimit::at(double s) const
{
    const auto it = std::upper_bound(m_s.begin(), m_s.end(), s);
    const std::size_t i =
        std::clamp<std::size_t>(static_cast<std::size_t>(it - m_s.begin()), 1, m_s.size() - 1);
    const double t = std::clamp((s - m_s[i - 1]) / std::max(1e-9, m_s[i] - m_s[i - 1]), 0.0, 1.0);
    const double bend = m_bend[i - 1] + t * (m_bend[i] - m_bend[i - 1]);
    const double ahead =
        std::sqrt(m_ahead[i] * m_ahead[i] + 2 * m_deceleration * std::max(0.0, m_s[i] - s));
    return std::min(bend, ahead);
}

PathSpeedLimit::Nearest PathSpeedLimit::nearest(const TPoint2D& p, std::size_t from,
                                                double window) const
{
    from = std::min(from, m_path.size() - 2);
    Nearest best{from, m_s[from], 1e18};
    for (std::size_t i = from; i + 1 < m_path.size() && m_s[i] - m_s[from] < window; ++i)
    {
        const TPoint2D a = m_path[i], d = m_path[i + 1] - a;
        const double t = std::clamp(
            ((p - a).x * d.x + (p - a).y * d.y) / std::max(1e-12, d.sqrNorm()), 0.0, 1.0);
        const double dist = (a + d * t - p).norm();
        if (dist < best.distance)
        {
            best = {i, m_s[i] + t * (m_s[i + 1] - m_s[i]), dist};
        }
    }
    return best;
}

double PathSpeedLimit::here(const TPoint2D& where)
{
    const Nearest n = nearest(where, m_progress);
    m_progress = n.segment;
    return at(n.s);
}

}  // namespace marco::follow
