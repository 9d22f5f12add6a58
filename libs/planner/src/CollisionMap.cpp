// SPDX-License-Identifier: BSD-3-Clause
#include <marco/planner/CollisionMap.h>

#include <marco/core/BigBuffers.h>
#include <marco/map/DistanceField.h>
#include <marco/planner/GridTransforms.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marco::planner
{
CollisionMap::CollisionMap(const mrpt::maps::COccupancyGridMap2D& grid, double safety_radius_m,
                           float free_above, const core::Progress& progress)
{
    if (!(safety_radius_m >= 0))
    {
        throw std::invalid_argument("the safety radius cannot be negative");
    }
    const int nx = static_cast<int>(grid.getSizeX()), ny = static_cast<int>(grid.getSizeY());
    m_frame = map::CellFrame{grid.getXMin(), grid.getYMin(), grid.getResolution(), nx, ny};
    const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    // obstacles straight from the grid's log-odds cells, through a table of their 256 values
    using Grid = mrpt::maps::COccupancyGridMap2D;
    std::uint8_t isObstacle[256];
    for (int v = -128; v < 128; ++v)
    {
        isObstacle[v + 128] = !(Grid::l2p(static_cast<Grid::cellType>(v)) > free_above);
    }
    std::vector<std::uint8_t> obstacle;
    core::resizeBig(obstacle, n);
    const auto& raw = grid.getRawMap();
    for (int j = 0; j < ny; ++j)
    {
        throwIfCancelled(progress, j);
        for (std::size_t k = index(0, j), end = k + static_cast<std::size_t>(nx); k < end; ++k)
        {
            obstacle[k] = isObstacle[static_cast<int>(raw[k]) + 128];
        }
    }
    progress.report("dilating", 0.1);

    // Exact Euclidean distance of every cell centre to the nearest obstacle centre (only the
    // grid's own: beyond it, pointFree and segmentFree refuse every point anyway).
    m_field = std::make_shared<const map::DistanceField>(
        m_frame, std::move(obstacle), map::Beyond::Free,
        [&progress](int row) { throwIfCancelled(progress, row); });
    progress.report("dilating", 0.6);
    threshold(safety_radius_m, progress);
    progress.report("regions", 0.8);

    // Regions of free space (4-connected: a segment's closed traversal is 4-connected).
    labelFreeRegions(m_blocked.data(), nx, ny, m_region, m_regionCells, progress);
    progress.report("regions", 1.0);
}

CollisionMap::CollisionMap(const CollisionMap& base, double safety_radius_m)
    : m_frame(base.m_frame), m_field(base.m_field)
{
    if (!(safety_radius_m >= 0))
    {
        throw std::invalid_argument("the safety radius cannot be negative");
    }
    threshold(safety_radius_m, {});
}

void CollisionMap::threshold(double safety_radius_m, const core::Progress& progress)
{
    const int nx = m_frame.nx, ny = m_frame.ny;
    m_safetyRadius = safety_radius_m;
    m_discRadius = safety_radius_m + std::sqrt(2.0) * m_frame.res;
    const double rc = m_discRadius / m_frame.res;
    m_discCells2 = static_cast<std::int64_t>(std::floor(rc * rc + 1e-9));
    m_discRootCells = std::sqrt(static_cast<double>(m_discCells2));
    const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    core::resizeBig(m_blocked, n);
    const int bnx = (nx + kBlock - 1) / kBlock, bny = (ny + kBlock - 1) / kBlock;
    m_blockFrame = map::CellFrame{m_frame.x0, m_frame.y0, m_frame.res * kBlock, bnx, bny};
    m_blockClear.assign(static_cast<std::size_t>(bnx) * static_cast<std::size_t>(bny), 1);
    // A distance is the float square root of a whole number k of squared cells, and a cell is
    // blocked when k <= m_discCells2. Below 2^22 the roots of consecutive whole numbers are
    // distinct floats, so comparing with the root of m_discCells2 decides exactly (and in
    // vector registers); beyond it, k is recovered from the distance in double.
    constexpr std::int64_t kDistinctRoots = std::int64_t{1} << 22;
    const float rootLimit = std::sqrt(static_cast<float>(m_discCells2));
    const double limit = static_cast<double>(m_discCells2) + 0.5;
    const std::vector<float>& distance = m_field->cellDistances();
    for (int j = 0; j < ny; ++j)
    {
        throwIfCancelled(progress, j);
        const float* d = &distance[index(0, j)];
        std::uint8_t* b = &m_blocked[index(0, j)];
        if (m_discCells2 < kDistinctRoots)
        {
            for (int i = 0; i < nx; ++i)
            {
                b[i] = d[i] <= rootLimit ? 1 : 0;
            }
        }
        else
        {
            for (int i = 0; i < nx; ++i)
            {
                const double dd = static_cast<double>(d[i]);
                b[i] = dd * dd < limit ? 1 : 0;
            }
        }
        std::uint8_t* clear = &m_blockClear[static_cast<std::size_t>(j / kBlock) * bnx];
        for (int c = 0; c < bnx; ++c)
        {
            std::uint8_t any = 0;
            for (int i = c * kBlock, end = std::min(nx, i + kBlock); i < end; ++i)
            {
                any |= b[i];
            }
            if (any)
            {
                clear[c] = 0;
            }
        }
    }
}

bool CollisionMap::insideGrid(const mrpt::math::TPoint2D& p) const
{
    const double u = m_frame.u(p.x), v = m_frame.v(p.y);
    return u >= 0 && v >= 0 && u < m_frame.nx && v < m_frame.ny;
}

bool CollisionMap::pointFree(const mrpt::math::TPoint2D& p) const
{
    if (!insideGrid(p))
    {
        return false;
    }
    const int i = static_cast<int>(m_frame.u(p.x)), j = static_cast<int>(m_frame.v(p.y));
    return m_blocked[index(i, j)] == 0;
}

int CollisionMap::region(const mrpt::math::TPoint2D& p) const
{
    if (!insideGrid(p) || m_region.empty())
    {
        return -1;
    }
    return m_region[index(static_cast<int>(m_frame.u(p.x)), static_cast<int>(m_frame.v(p.y)))];
}

const std::vector<std::int32_t>& CollisionMap::regionCells(int r) const
{
    return m_regionCells.at(static_cast<std::size_t>(r));
}

namespace
{
/** Liang-Barsky: the part of a-b inside the box, or false when none. */
bool clip(mrpt::math::TPoint2D& a, mrpt::math::TPoint2D& b, double x0, double y0, double x1,
          double y1)
{
    const double dx = b.x - a.x, dy = b.y - a.y;
    double t0 = 0, t1 = 1;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
    for (int k = 0; k < 4; ++k)
    {
        if (p[k] == 0)
        {
            if (q[k] < 0)
            {
                return false;
            }
            continue;
        }
        const double r = q[k] / p[k];
        if (p[k] < 0)
        {
            t0 = std::max(t0, r);
        }
        else
        {
            t1 = std::min(t1, r);
        }
        if (t0 > t1)
        {
            return false;
        }
    }
    const mrpt::math::TPoint2D a0 = a;
    a = {a0.x + t0 * dx, a0.y + t0 * dy};
    b = {a0.x + t1 * dx, a0.y + t1 * dy};
    return true;
}
}  // namespace

bool CollisionMap::segmentFree(const mrpt::math::TPoint2D& a, const mrpt::math::TPoint2D& b) const
{
    m_checks.store(m_checks.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    if (!pointFree(a) || !pointFree(b))
    {
        return false;
    }
    // Far from obstacles: every cell the segment touches has its centre within
    // length + √2 + snap cells of a's cell centre, and the distance to the nearest obstacle
    // changes by no more than the step between two centres; when a's cell is farther than
    // that from being blocked, so is every cell of the segment.
    const double length = std::hypot(b.x - a.x, b.y - a.y) / m_frame.res;
    const int ai = static_cast<int>(m_frame.u(a.x)), aj = static_cast<int>(m_frame.v(a.y));
    if (static_cast<double>(m_field->cells(ai, aj)) - (length + std::sqrt(2.0) + 0.01) >
        m_discRootCells)
    {
        return true;
    }
    // Walk the blocks the segment touches (every block holding one of its cells is among
    // them); only inside blocks that are not entirely clear, walk the segment's cells. A
    // cell of block B within the snap tolerance of the segment is within it of the part of
    // the segment inside B grown by twice the tolerance, so clipping to that box loses none.
    const double side = kBlock * m_frame.res;
    const double pad = 2 * map::kCellSnap * m_frame.res;
    return map::forEachSegmentCell(
        a, b, m_blockFrame, true,
        [&](int bi, int bj)
        {
            if (m_blockClear[static_cast<std::size_t>(bj) * m_blockFrame.nx + bi] != 0)
            {
                return true;
            }
            mrpt::math::TPoint2D p = a, q = b;
            const double x0 = m_frame.x0 + bi * side, y0 = m_frame.y0 + bj * side;
            if (!clip(p, q, x0 - pad, y0 - pad, x0 + side + pad, y0 + side + pad))
            {
                return true;
            }
            return map::forEachSegmentCell(
                p, q, m_frame, true,
                [&](int i, int j)
                { return i / kBlock != bi || j / kBlock != bj || m_blocked[index(i, j)] == 0; });
        });
}

bool CollisionMap::segmentFreeReference(const mrpt::math::TPoint2D& a,
                                        const mrpt::math::TPoint2D& b) const
{
    if (!insideGrid(a) || !insideGrid(b))
    {
        return false;
    }
    std::vector<std::pair<int, int>> cells;
    map::forEachSegmentCell(a, b, m_frame, true, [&](int i, int j) { cells.emplace_back(i, j); });
    const int r = static_cast<int>(std::floor(std::sqrt(static_cast<double>(m_discCells2))));
    int imin = m_frame.nx, imax = -1, jmin = m_frame.ny, jmax = -1;
    for (const auto& [i, j] : cells)
    {
        imin = std::min(imin, i);
        imax = std::max(imax, i);
        jmin = std::min(jmin, j);
        jmax = std::max(jmax, j);
    }
    imin = std::max(0, imin - r);
    jmin = std::max(0, jmin - r);
    imax = std::min(m_frame.nx - 1, imax + r);
    jmax = std::min(m_frame.ny - 1, jmax + r);
    const int w = imax - imin + 1, h = jmax - jmin + 1;
    // the swept area, drawn at the map's scale
    std::vector<std::uint8_t> swept(static_cast<std::size_t>(w) * h, 0);
    for (const auto& [ci, cj] : cells)
    {
        for (int dj = -r; dj <= r; ++dj)
        {
            for (int di = -r; di <= r; ++di)
            {
                const int i = ci + di, j = cj + dj;
                if (di * di + dj * dj <= m_discCells2 && i >= imin && i <= imax && j >= jmin &&
                    j <= jmax)
                {
                    swept[static_cast<std::size_t>(j - jmin) * w + (i - imin)] = 1;
                }
            }
        }
    }
    // combined with the map image: any obstacle inside?
    for (int j = jmin; j <= jmax; ++j)
    {
        for (int i = imin; i <= imax; ++i)
        {
            if (swept[static_cast<std::size_t>(j - jmin) * w + (i - imin)] &&
                m_field->obstacle(i, j))
            {
                return false;
            }
        }
    }
    return true;
}

}  // namespace marco::planner
