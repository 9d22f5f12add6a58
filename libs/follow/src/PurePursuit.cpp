// SPDX-License-Identifier: BSD-3-Clause
#include <marco/follow/PurePursuit.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marco::follow
{
using core::requireParam;
using mrpt::math::TPoint2D;

void FollowParams::validate() const
{
    requireParam(speed_mmps > 0 && speed_mmps <= 1600, "speed_mmps", "must be above 0 and at most 1600");
    requireParam(lookahead_mm > 0, "lookahead_mm", "must be positive");
    requireParam(lookahead_time_s >= 0, "lookahead_time_s", "cannot be negative");
    requireParam(lateral_accel_mmps2 > 0, "lateral_accel_mmps2", "must be positive");
    requireParam(deceleration_mmps2 > 0, "deceleration_mmps2", "must be positive");
    requireParam(goal_tolerance_mm > 0, "goal_tolerance_mm", "must be positive");
    requireParam(align_deg > 0 && align_deg <= 180, "align_deg", "must be above 0 and at most 180");
    requireParam(max_turn_dps > 0, "max_turn_dps", "must be positive");
}

PurePursuit::PurePursuit(std::vector<TPoint2D> curve, const FollowParams& params)
    : m_params(params)
{
    m_params.validate();
    for (const auto& p : curve)
    {
        if (m_curve.empty() || (p - m_curve.back()).norm() > 1e-6)
        {
            m_curve.push_back(p);
        }
    }
    if (m_curve.size() < 2)
    {
        throw std::invalid_argument("a curve to follow needs two distinct points");
    }
    m_s.assign(m_curve.size(), 0);
    for (std::size_t i = 1; i < m_curve.size(); ++i)
    {
        m_s[i] = m_s[i - 1] + (m_curve[i] - m_curve[i - 1]).norm();
    }
    // the speed profile: the cruising speed, lower in bends (curvature from the turn between
    // neighbouring pieces over a 0.2 m window), braking for the end
    const double cruise = m_params.speed_mmps / 1000.0, lateral = m_params.lateral_accel_mmps2 / 1000.0;
    const double decel = m_params.deceleration_mmps2 / 1000.0;
    m_vmax.assign(m_curve.size(), cruise);
    for (std::size_t i = 0; i < m_curve.size(); ++i)
    {
        std::size_t a = i, b = i;
        while (a > 0 && m_s[i] - m_s[a] < 0.1)
        {
            --a;
        }
        while (b + 1 < m_curve.size() && m_s[b] - m_s[i] < 0.1)
        {
            ++b;
        }
        if (a == i || b == i)
        {
            continue;
        }
        const TPoint2D d1 = m_curve[i] - m_curve[a], d2 = m_curve[b] - m_curve[i];
        const double turn = std::abs(std::atan2(d1.x * d2.y - d1.y * d2.x, d1.x * d2.x + d1.y * d2.y));
        const double curvature = turn / std::max(1e-6, m_s[b] - m_s[a]) * 2.0;
        if (curvature > 1e-6)
        {
            m_vmax[i] = std::min(cruise, std::sqrt(lateral / curvature));
        }
    }
    // braking: before each point, no faster than lets the robot slow to that point's cap
    // (and to rest at the end)
    m_vbrake = m_vmax;
    m_vbrake.back() = 0;
    for (std::size_t i = m_curve.size() - 1; i-- > 0;)
    {
        m_vbrake[i] =
            std::min(m_vbrake[i], std::sqrt(m_vbrake[i + 1] * m_vbrake[i + 1] + 2 * decel * (m_s[i + 1] - m_s[i])));
    }
}

double PurePursuit::profileSpeed(double s) const
{
    const auto it = std::upper_bound(m_s.begin(), m_s.end(), s);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - m_s.begin())),
                                                m_s.size() - 1);
    const double t = std::clamp((s - m_s[i - 1]) / std::max(1e-9, m_s[i] - m_s[i - 1]), 0.0, 1.0);
    const double bend = m_vmax[i - 1] + t * (m_vmax[i] - m_vmax[i - 1]);
    const double decel = m_params.deceleration_mmps2 / 1000.0;
    const double brake = std::sqrt(m_vbrake[i] * m_vbrake[i] + 2 * decel * std::max(0.0, m_s[i] - s));
    return std::min(bend, brake);
}

FollowCommand PurePursuit::step(const robot::RobotState& state) { return track(state.odometry); }

FollowCommand PurePursuit::track(const mrpt::math::TPose2D& pose)
{
    FollowCommand c;
    const TPoint2D here(pose.x, pose.y);
    // nearest point, searching forward from the last progress (a curve may pass near itself)
    double best = 1e18, bestS = m_s[m_progress];
    std::size_t bestSeg = m_progress;
    for (std::size_t i = m_progress; i + 1 < m_curve.size() && m_s[i] - m_s[m_progress] < 2.0; ++i)
    {
        const TPoint2D a = m_curve[i], d = m_curve[i + 1] - a;
        const double t = std::clamp(((here - a).x * d.x + (here - a).y * d.y) / std::max(1e-12, d.sqrNorm()), 0.0, 1.0);
        const double dist = (a + d * t - here).norm();
        if (dist < best)
        {
            best = dist;
            bestS = m_s[i] + t * std::sqrt(d.sqrNorm());
            bestSeg = i;
        }
    }
    m_progress = bestSeg;
    c.cross_track = best;
    const double toGo = m_s.back() - bestS;
    if (toGo <= m_params.goal_tolerance_mm / 1000.0 || (here - m_curve.back()).norm() <= m_params.goal_tolerance_mm / 1000.0)
    {
        c.done = true;
        return c;
    }
    const double v = profileSpeed(bestS);
    // the lookahead point, further at speed
    const double lookahead = m_params.lookahead_mm / 1000.0 + v * m_params.lookahead_time_s;
    const double target = std::min(m_s.back(), bestS + lookahead);
    TPoint2D goal = m_curve.back();
    for (std::size_t i = bestSeg; i + 1 < m_curve.size(); ++i)
    {
        if (m_s[i + 1] >= target)
        {
            const double t = (target - m_s[i]) / std::max(1e-12, m_s[i + 1] - m_s[i]);
            goal = m_curve[i] + (m_curve[i + 1] - m_curve[i]) * t;
            break;
        }
    }
    const double dx = goal.x - pose.x, dy = goal.y - pose.y;
    const double lx = std::cos(pose.phi) * dx + std::sin(pose.phi) * dy;
    const double ly = -std::sin(pose.phi) * dx + std::cos(pose.phi) * dy;
    const double bearing = std::atan2(ly, lx);
    const double maxTurn = mrpt::DEG2RAD(m_params.max_turn_dps);
    // facing away: turn on the spot first. At the start it turns until nearly facing the curve;
    // once under way only when further off than align_deg, so that a robot pushed aside (by
    // avoid-collision, round an obstacle) keeps driving back instead of turning into it.
    const double align = mrpt::DEG2RAD(m_params.align_deg);
    if (std::abs(bearing) > align || (!m_underway && std::abs(bearing) > 0.5 * align))
    {
        c.w = std::clamp(2.0 * bearing, -maxTurn, maxTurn);
        return c;
    }
    m_underway = true;
    const double l2 = lx * lx + ly * ly;
    const double curvature = l2 > 1e-9 ? 2.0 * ly / l2 : 0.0;
    c.v = v;
    c.w = std::clamp(v * curvature, -maxTurn, maxTurn);
    return c;
}

ControlPointFollower::ControlPointFollower(std::vector<mrpt::math::TPose2D> points, const FollowParams& params,
                                           double reach_mm)
    : m_points(std::move(points)), m_params(params), m_reach(reach_mm / 1000.0)
{
    m_params.validate();
    if (m_points.empty())
    {
        throw std::invalid_argument("no control points to follow");
    }
}

FollowCommand ControlPointFollower::step(const robot::RobotState& state) { return track(state.odometry); }

FollowCommand ControlPointFollower::track(const mrpt::math::TPose2D& pose)
{
    FollowCommand c;
    // the next point not yet reached (the last one within the goal tolerance)
    while (m_next + 1 < m_points.size() &&
           std::hypot(m_points[m_next].x - pose.x, m_points[m_next].y - pose.y) <= m_reach)
    {
        ++m_next;
    }
    const auto& t = m_points[m_next];
    const double dx = t.x - pose.x, dy = t.y - pose.y, distance = std::hypot(dx, dy);
    c.cross_track = distance;
    if (m_next + 1 == m_points.size() && distance <= m_params.goal_tolerance_mm / 1000.0)
    {
        c.done = true;
        return c;
    }
    const double bearing = mrpt::math::wrapToPi(std::atan2(dy, dx) - pose.phi);
    const double maxTurn = mrpt::DEG2RAD(m_params.max_turn_dps);
    c.w = std::clamp(2.0 * bearing, -maxTurn, maxTurn);
    if (std::abs(bearing) > mrpt::DEG2RAD(m_params.align_deg))
    {
        return c;  // face it first
    }
    // attend-at-pos: arrive at each point ready to stop there
    const double decel = m_params.deceleration_mmps2 / 1000.0;
    c.v = std::min(m_params.speed_mmps / 1000.0, std::sqrt(2 * decel * distance)) * std::max(0.0, std::cos(bearing));
    return c;
}

}  // namespace marco::follow
