// SPDX-License-Identifier: BSD-3-Clause
#include <marco/evaluation/Measures.h>
#include <marco/follow/SpeedProfile.h>
#include <marco/robot/Pioneer2DX.h>

#include <algorithm>
#include <cmath>

namespace marco::evaluation
{
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

RunMeasures::RunMeasures(std::shared_ptr<const map::DistanceField> world, MeasureParams params)
    : m_params(params), m_world(std::move(world)), m_outline(robot::pioneer2dx::bodyOutline(0.02))
{
}

void RunMeasures::startLeg(const std::vector<TPoint2D>& curve)
{
    m_curve = curve;
    m_legTravelled = 0;
    m_brakingBefore += m_braking ? m_braking->count() : 0;
    m_braking.emplace(curve, m_params.lateral_accel_mps2, m_params.deceleration_mps2);
}

void RunMeasures::add(const RunSample& s)
{
    const TPose2D& here = s.truth;
    if (m_last)
    {
        const double step = std::hypot(here.x - m_last->x, here.y - m_last->y);
        m_travelled += step;
        m_legTravelled += step;
    }
    m_last = here;
    if (m_trajectory.empty() || s.t >= m_trajectory.back().t + m_params.trajectory_period_s - 1e-6)
    {
        m_trajectory.push_back({s.t, here});
    }
    if (m_world)
    {
        m_minClearance = std::min(m_minClearance, m_world->bodyClearance(here, m_outline));
    }
    if (s.activity)
    {
        for (const auto& [behaviour, a] : *s.activity)
        {
            const std::string& name = behaviour;
            auto it = std::find_if(m_behaviours.begin(), m_behaviours.end(),
                                   [&](const BehaviourStats& b) { return b.name == name; });
            if (it == m_behaviours.end())
            {
                m_behaviours.push_back(BehaviourStats{name, 0, 0, 0, {}});
                it = m_behaviours.end() - 1;
            }
            it->active_s += s.dt;
            it->max_activity = std::max(it->max_activity, a);
            m_activitySum[name] += a * s.dt;
            auto& spell = m_spell[name];
            if (a > m_params.engaged_activity && !spell)
            {
                spell = s.t;
            }
            else if (a <= m_params.engaged_activity && spell)
            {
                it->engaged.emplace_back(*spell, s.t);
                spell.reset();
            }
        }
    }
    if (s.following && m_braking)
    {
        if (m_legTravelled > m_params.skip_m)
        {
            const double d = follow::distanceToPath(m_curve, {here.x, here.y});
            m_maxDeviation = std::max(m_maxDeviation, d);
            m_deviationSum += d;
            ++m_deviationSamples;
            m_maxTracking = std::max(m_maxTracking,
                                     follow::distanceToPath(m_curve, {s.odometry.x, s.odometry.y}));
        }
        m_braking->add(s.commanded_speed, {here.x, here.y});
    }
}

Measurements RunMeasures::result(double t, const TPose2D& final_pose) const
{
    Measurements m;
    m.travelled_m = m_travelled;
    m.trajectory = m_trajectory;
    m.max_deviation_m = m_maxDeviation;
    m.mean_deviation_m = m_deviationSamples ? m_deviationSum / m_deviationSamples : 0;
    m.max_tracking_m = m_maxTracking;
    m.braking_events = m_brakingBefore + (m_braking ? m_braking->count() : 0);
    if (m_world)
    {
        m.min_clearance_m = m_last ? m_minClearance : m_world->bodyClearance(final_pose, m_outline);
    }
    m.behaviours = m_behaviours;
    for (auto& b : m.behaviours)
    {
        const auto spell = m_spell.find(b.name);
        if (spell != m_spell.end() && spell->second)
        {
            b.engaged.emplace_back(*spell->second, t);
        }
        const auto sum = m_activitySum.find(b.name);
        b.mean_activity =
            b.active_s > 0 && sum != m_activitySum.end() ? sum->second / b.active_s : 0;
    }
    return m;
}

}  // namespace marco::evaluation
