// SPDX-License-Identifier: BSD-3-Clause
#include <marco/planner/PathPost.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

namespace marco::planner
{
using mrpt::math::TPoint2D;

double pathLength(const Path& p)
{
    double l = 0;
    for (std::size_t i = 1; i < p.size(); ++i)
    {
        l += (p[i] - p[i - 1]).norm();
    }
    return l;
}

bool pathFree(const Path& path, const ValidityChecker& checker)
{
    if (path.size() == 1)
    {
        return checker.pointFree(path[0]);
    }
    for (std::size_t i = 1; i < path.size(); ++i)
    {
        if (!checker.segmentFree(path[i - 1], path[i]))
        {
            return false;
        }
    }
    return true;
}

Path pruneRedundant(const Path& path, const ValidityChecker& checker)
{
    Path p = path;
    bool changed = true;
    while (changed && p.size() > 2)
    {
        changed = false;
        Path next;
        next.reserve(p.size());
        std::size_t i = 0;
        next.push_back(p[0]);
        while (i + 2 < p.size())
        {
            if (checker.segmentFree(p[i], p[i + 2]))
            {
                next.push_back(p[i + 2]);  // i+1 dropped
                i += 2;
                changed = true;
            }
            else
            {
                next.push_back(p[i + 1]);
                i += 1;
            }
        }
        for (++i; i < p.size(); ++i)
        {
            next.push_back(p[i]);
        }
        p = std::move(next);
    }
    return p;
}

Path subdivide(const Path& path, double step)
{
    Path dense;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        const TPoint2D d = path[i + 1] - path[i];
        const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
        for (int k = 0; k < n; ++k)
        {
            dense.push_back(path[i] + d * (static_cast<double>(k) / n));
        }
    }
    dense.push_back(path.back());
    return dense;
}

namespace
{
/** From each kept point, a far later point it sees: the end if visible, else galloping then
 *  bisecting along the path (visibility along a path is nearly monotone; every link taken
 *  is checked, so the result is free whatever). */
Path farthestVisible(const Path& dense, const ValidityChecker& checker)
{
    Path taut = {dense.front()};
    const std::size_t last = dense.size() - 1;
    std::size_t i = 0;
    while (i < last)
    {
        std::size_t best = i + 1;
        if (checker.segmentFree(dense[i], dense[last]))
        {
            best = last;
        }
        else
        {
            std::size_t step = 2, hi = last;
            while (i + step < last)
            {
                if (!checker.segmentFree(dense[i], dense[i + step]))
                {
                    hi = i + step;
                    break;
                }
                best = i + step;
                step *= 2;
            }
            std::size_t lo = best;
            while (hi - lo > 1)
            {
                const std::size_t mid = (lo + hi) / 2;
                (checker.segmentFree(dense[i], dense[mid]) ? lo : hi) = mid;
            }
            best = lo;
        }
        taut.push_back(dense[best]);
        i = best;
    }
    return taut;
}

/** Slides each corner towards the line of its neighbours while both links stay free. */
void slideCorners(Path& taut, const ValidityChecker& checker)
{
    for (std::size_t k = 1; k + 1 < taut.size(); ++k)
    {
        const TPoint2D a = taut[k - 1], b = taut[k + 1], v = taut[k];
        const TPoint2D ab = b - a;
        const double t = std::clamp(
            ((v - a).x * ab.x + (v - a).y * ab.y) / std::max(1e-12, ab.sqrNorm()), 0.0, 1.0);
        const TPoint2D target = a + ab * t;
        double lo = 0, hi = 1;
        for (int it = 0; it < 6; ++it)
        {
            const double mid = 0.5 * (lo + hi);
            const TPoint2D q = v + (target - v) * mid;
            if (checker.segmentFree(a, q) && checker.segmentFree(q, b))
            {
                lo = mid;
            }
            else
            {
                hi = mid;
            }
        }
        taut[k] = v + (target - v) * lo;
    }
}
/** The point at arc length s along a path, and the index of the segment it lies on. */
std::pair<TPoint2D, std::size_t> pointAt(const Path& p, const std::vector<double>& cumulative,
                                         double s)
{
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), s);
    std::size_t k =
        static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - cumulative.begin())) - 1;
    k = std::min(k, p.size() - 2);
    const double len = cumulative[k + 1] - cumulative[k];
    const double t = len > 0 ? std::clamp((s - cumulative[k]) / len, 0.0, 1.0) : 0.0;
    return {p[k] + (p[k + 1] - p[k]) * t, k};
}

/** Random shortcuts between two points anywhere along the path (seeded: deterministic). */
void randomShortcuts(Path& p, const ValidityChecker& checker, int attempts)
{
    std::mt19937 rng(20010601);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int a = 0; a < attempts && p.size() > 2; ++a)
    {
        std::vector<double> cumulative(p.size(), 0.0);
        for (std::size_t i = 1; i < p.size(); ++i)
        {
            cumulative[i] = cumulative[i - 1] + (p[i] - p[i - 1]).norm();
        }
        double s1 = u(rng) * cumulative.back(), s2 = u(rng) * cumulative.back();
        if (s1 > s2)
        {
            std::swap(s1, s2);
        }
        const auto [q1, k1] = pointAt(p, cumulative, s1);
        const auto [q2, k2] = pointAt(p, cumulative, s2);
        if (k1 == k2)
        {
            continue;  // same straight piece: nothing to gain
        }
        if (checker.segmentFree(q1, q2))
        {
            Path next(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(k1) + 1);
            next.push_back(q1);
            next.push_back(q2);
            next.insert(next.end(), p.begin() + static_cast<std::ptrdiff_t>(k2) + 1, p.end());
            p = std::move(next);
        }
    }
}
/** Cuts each corner with the longest free chord between points an equal distance before and
 *  after it (1 m, halving down to 2 steps): around a rounded obstacle corner the path becomes
 *  a polygon hugging it. */
void cutCorners(Path& p, const ValidityChecker& checker, double step)
{
    for (std::size_t k = 1; k + 1 < p.size(); ++k)
    {
        const TPoint2D v = p[k];
        const TPoint2D in = p[k - 1] - v, out = p[k + 1] - v;
        const double lin = in.norm(), lout = out.norm();
        for (double d = std::min({1.0, lin, lout}); d >= 2 * step; d *= 0.5)
        {
            const TPoint2D a = v + in * (d / lin), b = v + out * (d / lout);
            if (checker.segmentFree(a, b))
            {
                p[k] = b;
                p.insert(p.begin() + static_cast<std::ptrdiff_t>(k), a);
                ++k;
                break;
            }
        }
    }
}
}  // namespace

Path shortenPath(const Path& path, const ValidityChecker& checker, double step)
{
    if (path.size() < 3)
    {
        return path;
    }
    // Rounds of: subdivide (the taut path may bend anywhere along the current one), keep the
    // farthest visible points, slide the corners. Each round is never longer than the last.
    Path best = path;
    double bestLength = pathLength(path);
    for (int round = 0; round < 6; ++round)
    {
        Path taut = farthestVisible(subdivide(best, step), checker);
        randomShortcuts(taut, checker, 30);
        cutCorners(taut, checker, step);
        slideCorners(taut, checker);
        taut = pruneRedundant(taut, checker);
        const double length = pathLength(taut);
        if (length >= bestLength - 1e-6)
        {
            break;
        }
        const bool converged = length > bestLength * (1.0 - 2e-3);
        best = std::move(taut);
        bestLength = length;
        if (converged)
        {
            break;  // less than 0.2 % gained: done
        }
    }
    return best;
}

namespace
{
TPoint2D bspline(const TPoint2D& p0, const TPoint2D& p1, const TPoint2D& p2, const TPoint2D& p3,
                 double t)
{
    const double t2 = t * t, t3 = t2 * t;
    const double b0 = (-t3 + 3 * t2 - 3 * t + 1) / 6.0;
    const double b1 = (3 * t3 - 6 * t2 + 4) / 6.0;
    const double b2 = (-3 * t3 + 3 * t2 + 3 * t + 1) / 6.0;
    const double b3 = t3 / 6.0;
    return {b0 * p0.x + b1 * p1.x + b2 * p2.x + b3 * p3.x,
            b0 * p0.y + b1 * p1.y + b2 * p2.y + b3 * p3.y};
}

/** Samples of one piece, excluding its start point. */
void samplePiece(const TPoint2D& p0, const TPoint2D& p1, const TPoint2D& p2, const TPoint2D& p3,
                 double step, Path& out)
{
    const double chord = (p2 - p1).norm() + 0.5 * ((p1 - p0).norm() + (p3 - p2).norm()) / 3.0;
    const int n = std::max(1, static_cast<int>(std::ceil(chord / step)));
    for (int k = 1; k <= n; ++k)
    {
        out.push_back(bspline(p0, p1, p2, p3, static_cast<double>(k) / n));
    }
}
}  // namespace

namespace
{
/** When the four points lie on one line (to well within the cell traversal's snap tolerance),
 *  the two outermost: the segment that is their convex hull. */
std::optional<std::pair<TPoint2D, TPoint2D>> collinearHull(const TPoint2D& a, const TPoint2D& b,
                                                           const TPoint2D& c, const TPoint2D& d)
{
    const TPoint2D pts[4] = {a, b, c, d};
    const TPoint2D* lo = &pts[0];
    const TPoint2D* hi = &pts[0];
    const TPoint2D dir = d - a;
    const double len = dir.norm();
    if (len < 1e-9)
    {
        return std::nullopt;
    }
    for (const TPoint2D& p : pts)
    {
        const TPoint2D q = p - a;
        if (std::abs(dir.x * q.y - dir.y * q.x) / len > 1e-9)  // off the line, m
        {
            return std::nullopt;
        }
        const double t = dir.x * q.x + dir.y * q.y;
        if (t < dir.x * (lo->x - a.x) + dir.y * (lo->y - a.y))
        {
            lo = &p;
        }
        if (t > dir.x * (hi->x - a.x) + dir.y * (hi->y - a.y))
        {
            hi = &p;
        }
    }
    return std::make_pair(*lo, *hi);
}
}  // namespace

SmoothResult smoothBSpline(const Path& path, const ValidityChecker& checker, double sample_step)
{
    SmoothResult r;
    if (path.size() < 3)
    {
        r.curve = path;
        return r;
    }
    std::vector<int> multiplicity(path.size(), 1);
    while (true)
    {
        // expanded control points, each remembering the path node it repeats
        std::vector<TPoint2D> c;
        std::vector<std::size_t> owner;
        for (std::size_t i = 0; i < path.size(); ++i)
        {
            for (int k = 0; k < multiplicity[i]; ++k)
            {
                c.push_back(path[i]);
                owner.push_back(i);
            }
        }
        const std::size_t m = c.size();
        std::vector<TPoint2D> v;  // with the phantom nodes
        v.push_back(c[0] * 2.0 - c[1]);
        v.insert(v.end(), c.begin(), c.end());
        v.push_back(c[m - 1] * 2.0 - c[m - 2]);
        Path curve = {path.front()};
        std::vector<std::size_t> bad;  // pieces that touch an obstacle
        for (std::size_t i = 1; i + 2 < v.size(); ++i)
        {
            const std::size_t first = curve.size();
            samplePiece(v[i - 1], v[i], v[i + 1], v[i + 2], sample_step, curve);
            // a piece lies in the convex hull of its control points: when they are in line
            // (most of a long subdivided path), one segment check covers the whole piece
            if (const auto hull = collinearHull(v[i - 1], v[i], v[i + 1], v[i + 2]);
                hull && checker.segmentFree(hull->first, hull->second))
            {
                continue;
            }
            for (std::size_t s = first; s < curve.size(); ++s)
            {
                if (!checker.segmentFree(curve[s - 1], curve[s]))
                {
                    bad.push_back(i);
                    break;
                }
            }
        }
        curve.back() = path.back();  // exact end (the phantom node puts it there already)
        if (bad.empty())
        {
            r.curve = std::move(curve);
            return r;
        }
        bool tightened = false;
        for (const std::size_t i : bad)
        {
            // the piece's four control points are v[i-1..i+2] = c[i-2..i+1]
            for (std::size_t k = (i >= 2 ? i - 2 : 0); k <= std::min(m - 1, i + 1); ++k)
            {
                int& mult = multiplicity[owner[k]];
                if (mult < 3)
                {
                    ++mult;
                    tightened = true;
                }
            }
        }
        ++r.repairs;
        if (!tightened)
        {
            // every corner near the bad pieces already follows the straight path
            r.fell_back = true;
            r.curve = path;
            return r;
        }
    }
}

SmoothResult smoothCornerArcs(const Path& path, const ValidityChecker& checker, double radius,
                              double sample_step)
{
    SmoothResult r;
    if (path.size() < 3 || radius <= 0)
    {
        r.curve = path;
        return r;
    }
    std::vector<double> radii(path.size(), radius);
    // the arc of corner k, from its entry tangent point to its exit one
    auto arc = [&](std::size_t k, double rad) -> Path
    {
        const TPoint2D a = path[k - 1], v = path[k], b = path[k + 1];
        const TPoint2D d1 = (v - a) * (1.0 / std::max(1e-12, (v - a).norm()));
        const TPoint2D d2 = (b - v) * (1.0 / std::max(1e-12, (b - v).norm()));
        const double cross = d1.x * d2.y - d1.y * d2.x;
        const double turn = std::atan2(cross, d1.x * d2.x + d1.y * d2.y);  // signed
        if (std::abs(turn) < 1e-6 || rad <= 0)
        {
            return {v};
        }
        double t = rad * std::tan(std::abs(turn) / 2);
        const double tmax = 0.5 * std::min((v - a).norm(), (b - v).norm());
        if (t > tmax)
        {
            t = tmax;
            rad = t / std::tan(std::abs(turn) / 2);
        }
        const TPoint2D t1 = v - d1 * t;
        const double side = turn > 0 ? 1.0 : -1.0;
        const TPoint2D centre(t1.x - side * d1.y * rad, t1.y + side * d1.x * rad);
        const double a0 = std::atan2(t1.y - centre.y, t1.x - centre.x);
        const int n = std::max(2, static_cast<int>(std::ceil(std::abs(turn) * rad / sample_step)));
        Path out;
        for (int s = 0; s <= n; ++s)
        {
            const double ang = a0 + turn * s / n;
            out.emplace_back(centre.x + rad * std::cos(ang), centre.y + rad * std::sin(ang));
        }
        return out;
    };
    auto assemble = [&]() -> Path
    {
        Path curve = {path.front()};
        for (std::size_t k = 1; k + 1 < path.size(); ++k)
        {
            const Path a = arc(k, radii[k]);
            curve.insert(curve.end(), a.begin(), a.end());
        }
        curve.push_back(path.back());
        return curve;
    };
    for (int round = 0; round < 12; ++round)
    {
        bool allFree = true;
        for (std::size_t k = 1; k + 1 < path.size(); ++k)
        {
            if (radii[k] <= 0)
            {
                continue;
            }
            const Path a = arc(k, radii[k]);
            Path piece = {path[k - 1]};
            piece.insert(piece.end(), a.begin(), a.end());
            piece.push_back(path[k + 1]);
            if (!pathFree(piece, checker))
            {
                radii[k] = round < 10 ? radii[k] * 0.5 : 0.0;
                allFree = false;
            }
        }
        if (allFree)
        {
            break;
        }
        ++r.repairs;
    }
    r.curve = assemble();
    if (!pathFree(r.curve, checker))
    {
        r.fell_back = true;
        r.curve = path;
    }
    // densify the straight parts to the sample step
    Path dense = {r.curve.front()};
    for (std::size_t i = 1; i < r.curve.size(); ++i)
    {
        const TPoint2D d = r.curve[i] - r.curve[i - 1];
        const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / sample_step)));
        for (int k = 1; k <= n; ++k)
        {
            dense.push_back(r.curve[i - 1] + d * (static_cast<double>(k) / n));
        }
    }
    r.curve = std::move(dense);
    return r;
}

std::vector<mrpt::math::TPose2D> controlPoints(const Path& curve, double spacing)
{
    std::vector<mrpt::math::TPose2D> out;
    if (curve.empty())
    {
        return out;
    }
    auto heading = [&](std::size_t i)
    {
        const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(curve.size() - 1, i + 1);
        const TPoint2D d = curve[b] - curve[a];
        return std::atan2(d.y, d.x);
    };
    double since = 0;
    out.emplace_back(curve[0].x, curve[0].y, heading(0));
    for (std::size_t i = 1; i < curve.size(); ++i)
    {
        since += (curve[i] - curve[i - 1]).norm();
        if (since >= spacing || i + 1 == curve.size())
        {
            out.emplace_back(curve[i].x, curve[i].y, heading(i));
            since = 0;
        }
    }
    return out;
}

}  // namespace marco::planner
