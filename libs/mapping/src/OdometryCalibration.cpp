// SPDX-License-Identifier: BSD-3-Clause
#include <marco/mapping/OdometryCalibration.h>
#include <marco/robot/FreshSonars.h>
#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace marco::mapping
{
namespace
{
/** An echo by the odometry step it fired in: between poses `after` - 1 and `after`, a share
 *  `s` of the way. */
struct Echo
{
    std::size_t after{0};
    double s{0};
    mrpt::math::TPose2D sensor;
    double range{0};
};

/** Cells a side of the dense grid echoEntropy counts on, at most (2000: 100 m at 50 mm). */
constexpr double kMaxGridSide = 2000;

/** A point (in cells) of weight `share` shared between the four cells nearest it,
 *  bilinearly: add(i, j, weight) for each, i and j the cell's corner. */
template <class Add>
void shareBilinearly(const mrpt::math::TPoint2D& point, double share, Add&& add)
{
    const double fu = std::floor(point.x), fv = std::floor(point.y);
    const double su = point.x - fu, sv = point.y - fv;
    add(fu, fv, share * (1 - su) * (1 - sv));
    add(fu + 1, fv, share * su * (1 - sv));
    add(fu, fv + 1, share * (1 - su) * sv);
    add(fu + 1, fv + 1, share * su * sv);
}

/** A cell's term of the entropy: its count c of the n echoes. */
double entropyTerm(double c, double n)
{
    return c > 0 ? -c / n * std::log(c / n) : 0.0;
}

/** The entropy of `points` (in cells), each of weight `share` shared bilinearly between the
 *  four cells nearest it, over `n`: counted in a hash map, for runs too wide for a dense grid. */
double sparseEntropy(const std::vector<mrpt::math::TPoint2D>& points, double share, double n)
{
    std::unordered_map<std::uint64_t, double> counts;
    counts.reserve(points.size() * 2);
    const auto key = [](double i, double j)  // (beyond 2^30 cells, 50,000 km, cells merge)
    {
        constexpr double kSide = 1 << 30;
        const auto at = [&](double x)
        {
            return static_cast<std::uint64_t>(
                static_cast<std::int64_t>(std::clamp(x, -kSide, kSide)) + (1 << 30));
        };
        return (at(i) << 32) | at(j);
    };
    for (const auto& point : points)
    {
        shareBilinearly(point, share,
                        [&](double i, double j, double w) { counts[key(i, j)] += w; });
    }
    double h = 0;
    for (const auto& [cell, c] : counts)
    {
        h += entropyTerm(c, n);
    }
    return h;
}

/** Entropy of where the echoes fall, placed by `poses`: each echo is its arc across the cone
 *  (it came off the nearest surface somewhere in it), sampled at `arc.size()` bearings off the
 *  sonar's axis, each point shared between the four cells of `cell` m nearest it (bilinearly),
 *  so that the measure moves smoothly with the poses. `points` and `counts` are buffers kept
 *  between calls (the points in cells, then a dense grid over their bounds, or sparseEntropy when
 *  they spread wider than kMaxGridSide cells). */
double echoEntropy(const std::vector<mrpt::math::TPose2D>& poses, const std::vector<Echo>& echoes,
                   const std::vector<double>& arc, double cell,
                   std::vector<mrpt::math::TPoint2D>& points, std::vector<double>& counts)
{
    points.clear();
    double minU = std::numeric_limits<double>::infinity(), minV = minU;
    double maxU = -minU, maxV = -minU;
    for (const Echo& e : echoes)
    {
        const auto& a = poses[e.after - 1];
        const auto& b = poses[e.after];
        const mrpt::math::TPose2D robot(a.x + e.s * (b.x - a.x), a.y + e.s * (b.y - a.y),
                                        a.phi + e.s * mrpt::math::wrapToPi(b.phi - a.phi));
        const mrpt::math::TPose2D sonar = robot + e.sensor;
        for (const double bearing : arc)
        {
            const double u = (sonar.x + e.range * std::cos(sonar.phi + bearing)) / cell - 0.5;
            const double v = (sonar.y + e.range * std::sin(sonar.phi + bearing)) / cell - 0.5;
            if (!(std::isfinite(u) && std::isfinite(v)))
            {
                continue;  // (lands nowhere)
            }
            points.emplace_back(u, v);
            minU = std::min(minU, u);
            maxU = std::max(maxU, u);
            minV = std::min(minV, v);
            maxV = std::max(maxV, v);
        }
    }
    const double n = static_cast<double>(echoes.size());
    const double share = 1.0 / static_cast<double>(arc.size());
    if (points.empty())
    {
        return 0;
    }
    const double u0 = std::floor(minU), v0 = std::floor(minV);
    if (!(maxU - u0 < kMaxGridSide && maxV - v0 < kMaxGridSide))  // (a run too wide)
    {
        return sparseEntropy(points, share, n);
    }
    const auto width = static_cast<std::size_t>(maxU - u0) + 2;
    const auto height = static_cast<std::size_t>(maxV - v0) + 2;
    counts.assign(width * height, 0.0);
    for (const auto& point : points)
    {
        shareBilinearly(
            {point.x - u0, point.y - v0}, share,
            [&](double i, double j, double w)
            { counts[static_cast<std::size_t>(j) * width + static_cast<std::size_t>(i)] += w; });
    }
    double h = 0;
    for (const double c : counts)
    {
        h += entropyTerm(c, n);
    }
    return h;
}

/** Searches value (within [centre - span, centre + span], clamped to [lo, hi]) for the least
 *  of entropyOf, coarse to fine down to `finest`; value is left at the best. */
template <class Fn>
void searchLeast(double& value, double& best, double lo, double hi, double span, double finest,
                 Fn&& entropyOf)
{
    double step = finest * 16;
    while (true)
    {
        const double centre = value;
        for (double d = -span; d <= span + 1e-12; d += step)
        {
            const double x = centre + d;
            if (x < lo - 1e-12 || x > hi + 1e-12 || d == 0)
            {
                continue;
            }
            const double h = entropyOf(x);
            if (h < best)
            {
                best = h;
                value = x;
            }
        }
        if (step <= finest + 1e-12)
        {
            return;
        }
        span = 2 * step;
        step = std::max(finest, step / 2);
    }
}
}  // namespace

std::vector<mrpt::math::TPose2D> recalibrated(const std::vector<mrpt::math::TPose2D>& odometry,
                                              const OdometryCalibration& calibration)
{
    if (odometry.empty())
    {
        return {};
    }
    const auto travelled = [&](std::size_t k)  // by step k, to pose k
    { return std::hypot(odometry[k].x - odometry[k - 1].x, odometry[k].y - odometry[k - 1].y); };
    std::vector<double> turn(odometry.size(), 0.0);  // each step's share of its piece's
    for (const auto& piece : calibration.pieces)
    {
        const std::size_t last = std::min(piece.last, odometry.size() - 1);
        double travel = 0;
        for (std::size_t k = piece.first + 1; k <= last; ++k)
        {
            travel += travelled(k);
        }
        for (std::size_t k = piece.first + 1; k <= last && travel > 0; ++k)
        {
            turn[k] += piece.turn * travelled(k) / travel;
        }
    }
    std::vector<mrpt::math::TPose2D> out;
    out.reserve(odometry.size());
    for (std::size_t k = 0; k < odometry.size(); ++k)
    {
        if (k == 0)
        {
            out.push_back(odometry.front());
            continue;
        }
        mrpt::math::TPose2D step = odometry[k] - odometry[k - 1];  // in the earlier's frame
        step.phi = step.phi / calibration.turn_scale + turn[k];
        out.push_back(out.back() + step);
    }
    return out;
}

OdometryCalibration calibrateOdometry(const std::vector<robot::RobotState>& states,
                                      const CalibrationParams& params)
{
    if (!(params.max_turn_error >= 0 && params.max_turn_error < 1 && params.turn_step > 0 &&
          params.cell > 0 && params.max_range > 0 && params.arc_width >= 0 &&
          params.arc_points >= 1 && params.piece >= 0 && params.max_piece_turn >= 0 &&
          params.piece_step > 0 && params.passes >= 0))
    {
        throw std::invalid_argument("odometry calibration: a bad search range, step or cell");
    }
    std::vector<mrpt::math::TPose2D> odometry;
    odometry.reserve(states.size());
    std::vector<Echo> echoes;
    robot::FreshSonars fresh;
    for (std::size_t k = 0; k < states.size(); ++k)
    {
        odometry.push_back(states[k].wheels());
        const auto fired = fresh.take(states[k]);
        if (k == 0)
        {
            continue;  // (fired before the first pose: nothing to place them by)
        }
        const double t0 = states[k - 1].time, t1 = states[k].time;
        for (const auto& [time, readings] : fired)
        {
            for (const auto& r : readings)
            {
                if (r.echo && r.range <= params.max_range)
                {
                    const double s = t1 > t0 ? std::clamp((time - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
                    echoes.push_back({k, s, r.sensor_pose, r.range});
                }
            }
        }
    }
    OdometryCalibration best;
    best.echoes = echoes.size();
    if (echoes.empty())
    {
        return best;
    }
    std::vector<mrpt::math::TPoint2D> points;
    std::vector<double> counts;
    std::vector<double> arc;
    for (std::size_t k = 0; k < params.arc_points; ++k)
    {
        arc.push_back(
            params.arc_points == 1
                ? 0.0
                : params.arc_width *
                      (static_cast<double>(k) / static_cast<double>(params.arc_points - 1) - 0.5));
    }
    const auto entropyOf = [&](const OdometryCalibration& c)
    { return echoEntropy(recalibrated(odometry, c), echoes, arc, params.cell, points, counts); };
    best.entropy = best.entropy_before = entropyOf(best);
    searchLeast(best.turn_scale, best.entropy, 1 - params.max_turn_error, 1 + params.max_turn_error,
                params.max_turn_error, params.turn_step,
                [&](double turn)
                {
                    OdometryCalibration c;
                    c.turn_scale = turn;
                    return entropyOf(c);
                });
    if (params.piece <= 0)
    {
        return best;
    }
    // then the heading's drift, piece by piece
    double travel = 0;
    std::size_t first = 0;
    for (std::size_t k = 1; k < odometry.size(); ++k)
    {
        travel += std::hypot(odometry[k].x - odometry[k - 1].x, odometry[k].y - odometry[k - 1].y);
        if (travel >= params.piece || k + 1 == odometry.size())
        {
            best.pieces.push_back({first, k, 0.0});
            first = k;
            travel = 0;
        }
    }
    for (int pass = 0; pass < params.passes; ++pass)
    {
        for (std::size_t p = 0; p < best.pieces.size(); ++p)
        {
            double turn = best.pieces[p].turn;
            searchLeast(turn, best.entropy, -params.max_piece_turn, params.max_piece_turn,
                        params.max_piece_turn, params.piece_step,
                        [&](double x)
                        {
                            OdometryCalibration c = best;
                            c.pieces[p].turn = x;
                            return entropyOf(c);
                        });
            best.pieces[p].turn = turn;
        }
    }
    return best;
}

}  // namespace marco::mapping
