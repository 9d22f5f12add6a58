// SPDX-License-Identifier: BSD-3-Clause
// The speed a path allows: what the pure-pursuit follower drives at, and what the
// braking measure holds every follower's speed against.
#pragma once

#include <mrpt/math/TPoint2D.h>

#include <cstddef>
#include <vector>

namespace marco::follow
{
/** Where a point is against a polyline: the nearest point's arc length along it, and the
 *  distance to it (m). Every segment is searched (no progress window). */
struct PathProjection
{
    double s{0};
    double distance{1e18};
};
PathProjection projectOntoPath(const std::vector<mrpt::math::TPoint2D>& path,
                               const mrpt::math::TPoint2D& p);
/** Distance from p to a polyline, m. */
inline double distanceToPath(const std::vector<mrpt::math::TPoint2D>& path,
                             const mrpt::math::TPoint2D& p)
{
    return projectOntoPath(path, p).distance;
}

/** The speed a path allows, whoever follows it: sqrt(lateral_accel / curvature) in its bends
 *  (curvature from the turn over a 0.2 m window), at most `cap`, and no faster than lets a
 *  robot slow at `deceleration` to each bend's limit ahead and to rest at the end. */
class PathSpeedLimit
{
public:
    static constexpr double kNoLimit = 1e3;  //!< m/s: a cap that never binds

    /** path: m, at least two distinct points (repeated points are dropped); lateral_accel,
     *  deceleration: m/s² (the defaults: FollowParams' 400 mm/s² in bends, the Pioneer's
     *  300 mm/s² braking); cap: m/s. Throws std::invalid_argument otherwise. */
    explicit PathSpeedLimit(const std::vector<mrpt::math::TPoint2D>& path,
                            double lateral_accel = 0.4, double deceleration = 0.3,
                            double cap = kNoLimit);
    /** m/s at arc length s (m). */
    double at(double s) const;

    /** The point of the path nearest to p, searched forward from segment `from` over the next
     *  `window` metres (a path may pass near itself, and progress only goes on). */
    struct Nearest
    {
        std::size_t segment{0};  //!< from point `segment` to the next
        double s{0};             //!< arc length there, m
        double distance{0};      //!< from p, m
    };
    Nearest nearest(const mrpt::math::TPoint2D& p, std::size_t from, double window = 2.0) const;
    /** m/s where the robot is: at nearest(), from the last one asked for. */
    double here(const mrpt::math::TPoint2D& where);

    const std::vector<mrpt::math::TPoint2D>& points() const { return m_path; }
    const std::vector<double>& arcLengths() const { return m_s; }
    double length() const { return m_s.back(); }

private:
    std::vector<mrpt::math::TPoint2D> m_path;
    std::vector<double> m_s, m_bend,
        m_ahead;  //!< arc length; bend limit; with slowing for what comes
    double m_deceleration;
    std::size_t m_progress{0};
};

}  // namespace marco::follow
