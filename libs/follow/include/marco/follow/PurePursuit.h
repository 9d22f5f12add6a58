// SPDX-License-Identifier: BSD-3-Clause
// Following the planner's smoothed curve without braking at control points: pure
// pursuit (Coulter, CMU-RI-TR-92-01) steering towards a point a lookahead ahead on the curve,
// with a speed profile along the curve that respects a lateral-acceleration limit in bends and
// brakes only for the goal. A robot facing away from the curve turns on the spot first.
#pragma once

#include <marco/core/Params.h>
#include <marco/follow/Follower.h>
#include <marco/follow/SpeedProfile.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <vector>

namespace marco::follow
{
struct FollowParams
{
    double speed_mmps{300.0};      //!< (Default=300 mm/s) cruising speed
    double lookahead_mm{300.0};    //!< (Default=300 mm) at rest; grows with speed
    double lookahead_time_s{0.6};  //!< (Default=0.6 s) lookahead = lookahead_mm + speed × this
    double lateral_accel_mmps2{400.0};  //!< (Default=400 mm/s²) in bends: v ≤ sqrt(a / curvature)
    double deceleration_mmps2{300.0};   //!< (Default=300 mm/s²) braking for the goal
    double goal_tolerance_mm{40.0};     //!< (Default=40 mm) done this close to the end
    double align_deg{60.0};      //!< (Default=60 deg) further off the curve's direction: turn first
    double max_turn_dps{100.0};  //!< (Default=100 deg/s)

    template <class Self, class V>
    static void forEachField(Self& s, V& v)
    {
        v("speed_mmps", s.speed_mmps, "Cruising speed, mm/s");
        v("lookahead_mm", s.lookahead_mm, "Lookahead distance at rest, mm");
        v("lookahead_time_s", s.lookahead_time_s, "Lookahead grows by the speed times this, s");
        v("lateral_accel_mmps2", s.lateral_accel_mmps2,
          "Largest lateral acceleration in bends, mm/s2");
        v("deceleration_mmps2", s.deceleration_mmps2, "Braking for the goal, mm/s2");
        v("goal_tolerance_mm", s.goal_tolerance_mm, "Done this close to the end of the curve, mm");
        v("align_deg", s.align_deg,
          "Further than this off the curve's direction, turn on the spot first, deg");
        v("max_turn_dps", s.max_turn_dps, "Largest turn rate, deg/s");
    }
    void validate() const;
};

class PurePursuit final : public Follower
{
public:
    /** curve: points in m, at least two, in the frame of the poses given to step(). Throws
     *  std::invalid_argument for a curve of fewer than two distinct points. */
    PurePursuit(const std::vector<mrpt::math::TPoint2D>& curve, const FollowParams& params = {});

    using Command = FollowCommand;
    FollowCommand step(const robot::RobotState& state) override;
    /** The same, from a pose alone. */
    FollowCommand track(const mrpt::math::TPose2D& pose);

    /** The profile's speed at arc length s (m), for tests and plots. */
    double profileSpeed(double s) const;
    double length() const { return m_profile.length(); }

private:
    FollowParams m_params;
    PathSpeedLimit m_profile;   //!< the curve and its speed profile (the cruising speed its cap)
    std::size_t m_progress{0};  //!< the segment the robot was last nearest to (it only moves on)
    bool m_underway{false};     //!< it has set off along the curve
};

/** The thesis' follower [6.2.3], kept for comparison: to each control point in turn, as
 *  Saphira's attend-at-pos did, slowing to reach each one (which is why it braked at 300 and
 *  700 mm/s), then on to the next. */
class ControlPointFollower final : public Follower
{
public:
    /** Throws std::invalid_argument for no control points. */
    ControlPointFollower(std::vector<mrpt::math::TPose2D> points, const FollowParams& params = {},
                         double reach_mm = 150.0);
    FollowCommand step(const robot::RobotState& state) override;
    /** The same, from a pose alone. */
    FollowCommand track(const mrpt::math::TPose2D& pose);

private:
    std::vector<mrpt::math::TPose2D> m_points;
    FollowParams m_params;
    double m_reach;
    std::size_t m_next{0};
};

}  // namespace marco::follow
