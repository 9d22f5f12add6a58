// SPDX-License-Identifier: BSD-3-Clause
// Braking events, as the thesis saw them at 300 and 700 mm/s: the robot slowing down
// on its way, not for the goal. Counted on the commanded speed, one event per dip.
#pragma once

#include <marco/follow/SpeedProfile.h>
#include <mrpt/math/TPoint2D.h>

#include <algorithm>
#include <vector>

namespace marco::follow
{
class BrakingCounter
{
public:
    /** drop: a fall below (1 - drop) × the highest speed since the last event is an event;
     *  recover: the speed must climb back above (1 - recover) × that before another counts;
     *  near_goal: m, slowing this close to the goal is arriving, not braking. */
    explicit BrakingCounter(double drop = 0.2, double recover = 0.1, double near_goal = 1.0)
        : m_drop(drop), m_recover(recover), m_nearGoal(near_goal)
    {
    }
    /** One control cycle: the commanded speed (m/s) and the distance left to the goal (m). */
    void add(double speed, double to_goal)
    {
        if (to_goal <= m_nearGoal)
        {
            return;
        }
        if (!m_inDip)
        {
            m_peak = std::max(m_peak, speed);
            if (m_peak > kMoving && speed < (1 - m_drop) * m_peak)
            {
                ++m_count;
                m_inDip = true;
            }
        }
        else if (speed >= (1 - m_recover) * m_peak)
        {
            m_inDip = false;
            m_peak = speed;
        }
    }
    int count() const { return m_count; }

private:
    static constexpr double kMoving = 0.02;  //!< m/s: below this it has not set off yet
    double m_drop, m_recover, m_nearGoal;
    double m_peak{0};
    bool m_inDip{false};
    int m_count{0};
};

/** Braking events along a path: BrakingCounter's dips (more than 20 % below the highest
 *  speed since the last event, counted once, re-armed above 90 % of it, none within 1 m of
 *  the goal), but of the commanded speed measured against what the path allows there: the
 *  speed is scaled by peak / min(peak, PathSpeedLimit) before counting, peak being the highest
 *  speed commanded so far. So slowing for a bend no more than its lateral-acceleration limit
 *  asks (pure pursuit) is no braking; slowing at control points (the thesis' follower) or for
 *  an obstacle (a reactive navigator) is, whether sudden or gradual over many cycles. */
class PathBrakingCounter
{
public:
    explicit PathBrakingCounter(const std::vector<mrpt::math::TPoint2D>& path,
                                double lateral_accel = 0.4, double deceleration = 0.3);
    /** One control cycle: the commanded speed (m/s), the robot truly at `where`. */
    void add(double speed, const mrpt::math::TPoint2D& where);
    int count() const { return m_counter.count(); }

private:
    PathSpeedLimit m_limit;
    mrpt::math::TPoint2D m_goal;
    BrakingCounter m_counter;
    double m_peak{0};
};

}  // namespace marco::follow
