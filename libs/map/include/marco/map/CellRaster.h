// SPDX-License-Identifier: BSD-3-Clause
// Exact cell enumeration of polygons and segments on a regular grid.
//
// Cell (i, j) covers [x0 + i·res, x0 + (i+1)·res) × [y0 + j·res, y0 + (j+1)·res).
// - polygonInterior: cells whose centre lies inside the polygon (non-zero winding rule; a
//   centre exactly on a left edge is inside, on a right edge outside).
// - segmentCrossing: cells whose OPEN interior the segment passes through. A segment lying
//   exactly on a grid line touches no cell, so an axis-aligned rectangle whose corners sit
//   on grid lines covers exactly its cells.
// - segmentTouching: cells holding any point of the closed segment (point (x, y) belongs to
//   cell floor). A zero-area obstacle (a wall line, a point) never vanishes.
// Grid bounds come from MRPT as floats, so a coordinate within kCellSnap cells of a grid line
// counts as on it: open intervals shrink by it, closed ones grow by it.
#pragma once

#include <mrpt/math/TPoint2D.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>

namespace marco::map
{
struct CellFrame
{
    double x0{0};      //!< x of the left edge of column 0, m
    double y0{0};      //!< y of the bottom edge of row 0, m
    double res{0.01};  //!< cell size, m
    int nx{0};         //!< columns
    int ny{0};         //!< rows

    double u(double x) const { return (x - x0) / res; }
    double v(double y) const { return (y - y0) / res; }
};

/** Tolerance, in cells, for coordinates that should sit on grid lines (float grid bounds
 *  carry about 1e-5 cells of error on maps of a few thousand cells). */
constexpr double kCellSnap = 1e-4;

namespace detail
{
inline int clampIndex(double value, int n)
{
    if (!(value > 0))
    {
        return 0;
    }
    if (value > n - 1)
    {
        return n - 1;
    }
    return static_cast<int>(value);
}
}  // namespace detail

namespace detail
{
/** Calls fn(i, j); a callback that returns bool stops the walk by returning false. */
template <class Fn>
bool visit(Fn& fn, int i, int j)
{
    if constexpr (std::is_same_v<decltype(fn(i, j)), bool>)
    {
        return fn(i, j);
    }
    else
    {
        fn(i, j);
        return true;
    }
}
}  // namespace detail

/** Calls fn(i, j) for every cell the segment a-b passes through (closed = false: open cell
 *  interiors only; closed = true: every cell holding a point of the segment), row by row from
 *  the lower row up. Cells outside the frame are skipped. A callback returning bool stops
 *  the walk by returning false; the function then returns false. */
template <class Fn>
bool forEachSegmentCell(const mrpt::math::TPoint2D& a, const mrpt::math::TPoint2D& b,
                        const CellFrame& f, bool closed, Fn&& fn)
{
    const double u0 = f.u(a.x), v0 = f.v(a.y), u1 = f.u(b.x), v1 = f.v(b.y);
    const double vmin = std::min(v0, v1), vmax = std::max(v0, v1);
    const double e = closed ? -kCellSnap : kCellSnap;
    const double jloD = std::floor(vmin + e);
    const double jhiD = closed ? std::floor(vmax - e) : std::ceil(vmax - e) - 1;
    if (jhiD < 0 || jloD > f.ny - 1 || jhiD < jloD)
    {
        return true;
    }
    const int jlo = detail::clampIndex(jloD, f.ny);
    const int jhi = detail::clampIndex(jhiD, f.ny);
    for (int j = jlo; j <= jhi; ++j)
    {
        double ua, ub;
        if (v0 == v1)
        {
            ua = std::min(u0, u1);
            ub = std::max(u0, u1);
        }
        else
        {
            const double ya = std::max(vmin, static_cast<double>(j));
            const double yb = std::min(vmax, static_cast<double>(j + 1));
            const double k = (u1 - u0) / (v1 - v0);
            ua = u0 + (ya - v0) * k;
            ub = u0 + (yb - v0) * k;
            if (ua > ub)
            {
                std::swap(ua, ub);
            }
        }
        const double iloD = std::floor(ua + e);
        const double ihiD = closed ? std::floor(ub - e) : std::ceil(ub - e) - 1;
        if (ihiD < 0 || iloD > f.nx - 1 || ihiD < iloD)
        {
            continue;
        }
        const int ihi = detail::clampIndex(ihiD, f.nx);
        for (int i = detail::clampIndex(iloD, f.nx); i <= ihi; ++i)
        {
            if (!detail::visit(fn, i, j))
            {
                return false;
            }
        }
    }
    return true;
}

/** Calls fn(i, j) for every cell whose centre is inside the closed polygon (non-zero
 *  winding). */
template <class Fn>
void forEachPolygonInteriorCell(const std::vector<mrpt::math::TPoint2D>& poly, const CellFrame& f,
                                Fn&& fn)
{
    const std::size_t n = poly.size();
    if (n < 3)
    {
        return;
    }
    double vmin = f.v(poly[0].y), vmax = vmin;
    for (const auto& p : poly)
    {
        vmin = std::min(vmin, f.v(p.y));
        vmax = std::max(vmax, f.v(p.y));
    }
    // rows whose centre j + 0.5 lies in [vmin, vmax]
    const double jloD = std::ceil(vmin - 0.5), jhiD = std::floor(vmax - 0.5);
    if (jhiD < 0 || jloD > f.ny - 1 || jhiD < jloD)
    {
        return;
    }
    const int jlo = detail::clampIndex(jloD, f.ny), jhi = detail::clampIndex(jhiD, f.ny);
    std::vector<std::pair<double, int>> crossings;
    for (int j = jlo; j <= jhi; ++j)
    {
        const double yc = j + 0.5;
        crossings.clear();
        for (std::size_t e = 0; e < n; ++e)
        {
            const auto& p = poly[e];
            const auto& q = poly[(e + 1) % n];
            const double pv = f.v(p.y), qv = f.v(q.y);
            if ((pv <= yc) != (qv <= yc))
            {
                const double pu = f.u(p.x), qu = f.u(q.x);
                const double x = pu + (yc - pv) * (qu - pu) / (qv - pv);
                crossings.emplace_back(x, qv > pv ? 1 : -1);
            }
        }
        std::sort(crossings.begin(), crossings.end());
        int winding = 0;
        for (std::size_t k = 0; k + 1 < crossings.size(); ++k)
        {
            winding += crossings[k].second;
            if (winding == 0)
            {
                continue;
            }
            // centres i + 0.5 in [x_k, x_{k+1})
            const double iloD = std::ceil(crossings[k].first - 0.5);
            const double ihiD = std::ceil(crossings[k + 1].first - 0.5) - 1;
            if (ihiD < 0 || iloD > f.nx - 1 || ihiD < iloD)
            {
                continue;
            }
            const int ihi = detail::clampIndex(ihiD, f.nx);
            for (int i = detail::clampIndex(iloD, f.nx); i <= ihi; ++i)
            {
                fn(i, j);
            }
        }
    }
}

/** Interior cells plus every cell the boundary passes through: all cells the polygon's
 *  area overlaps with positive area (thin shapes never vanish). A cell may be reported
 *  twice. */
template <class Fn>
void forEachPolygonCell(const std::vector<mrpt::math::TPoint2D>& poly, const CellFrame& f, Fn&& fn)
{
    forEachPolygonInteriorCell(poly, f, fn);
    for (std::size_t e = 0; e < poly.size(); ++e)
    {
        forEachSegmentCell(poly[e], poly[(e + 1) % poly.size()], f, false, fn);
    }
}

}  // namespace marco::map
