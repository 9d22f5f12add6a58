// SPDX-License-Identifier: BSD-3-Clause
#include <marco/evaluation/Measures.h>
#include <marco/follow/SpeedProfile.h>
#include <marco/planner/CollisionMap.h>
#include <marco/robot/Pioneer2DX.h>

#include <algorithm>
#include <cmath>

namespace marco::evaluation
{
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

BodyClearance::BodyClearance(const mrpt::maps::COccupancyGridMap2D& grid)
    : m_map(std::make_unique<planner::CollisionMap>(grid, 0.0))
{
    using namespace robot::pioneer2dx;
    const double hw = kWidth / 2;
    const TPoint2D corners[] = {
        {kBodyFront, hw}, {kBodyRear, hw}, {kBodyRear, -hw}, {kBodyFront, -hw}};
    for (int c = 0; c < 4; ++c)
    {
        const TPoint2D a = corners[c], b = corners[(c + 1) % 4];
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.02)));
        for (int k = 0; k < n; ++k)
        {
            m_outline.push_back(a + (b - a) * (static_cast<double>(k) / n));
        }
    }
}

BodyClearance::~BodyClearance() = default;
BodyClearance::BodyClearance(BodyClearance&&) noexcept = default;

double BodyClearance::at(const TPose2D& pose) const
{
    const auto& f = m_map->frame();
    double best = 1e9;
    for (const auto& p : m_outline)
    {
        const TPoint2D w = pose.composePoint(p);
        const int i = static_cast<int>(std::floor(f.u(w.x)));
        const int j = static_cast<int>(std::floor(f.v(w.y)));
        if (i < 0 || j < 0 || i >= f.nx || j >= f.ny)
        {
            return 0;  // off the grid: as good as touching its edge
        }
        best = std::min(best, std::max(0.0, (m_map->obstacleDistance(i, j) - 0.5) * f.res));
    }
    return best;
}

RunMeasures::RunMeasures(const mrpt::maps::COccupancyGridMap2D* world, MeasureParams params)
    : m_params(params)
{
    if (world)
    {
        m_clearance.emplace(*world);
    }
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
    if (m_clearance)
    {
        m_minClearance = std::min(m_minClearance, m_clearance->at(here));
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
    if (m_clearance)
    {
        m.min_clearance_m = m_last ? m_minClearance : m_clearance->at(final_pose);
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
