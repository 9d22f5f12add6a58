// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/BigBuffers.h>
#include <marco/map/DistanceField.h>
#include <marco/map/Rasterizer.h>
#include <mrpt/poses/CPose2D.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace marco::map
{
namespace
{
/** The lower envelope of the parabolas (x - i)² + g2[i] of sites lo..hi of a row (Meijster
 *  et al., phase 2): writes the square root of the least of them at every x in lo..hi.
 *  `site` and `start` are scratch of a row's length. */
void envelope(const std::int64_t* g2, int lo, int hi, int* site, int* start, float* out)
{
    const auto f = [g2](std::int64_t x, int i) { return (x - i) * (x - i) + g2[i]; };
    int q = 0;
    site[0] = lo;
    start[0] = lo;
    for (int u = lo + 1; u <= hi; ++u)
    {
        while (q >= 0 && f(start[q], site[q]) > f(start[q], u))
        {
            --q;
        }
        if (q < 0)
        {
            q = 0;
            site[0] = u;
            continue;
        }
        // the first x where u's parabola lies below site[q]'s: 1 + floor(separation). The
        // separation is at least start[q] >= 0 (site[q] is no worse there), its numerator a
        // whole number below 2^53 and its fraction at least 1 / (2·row length): truncating
        // the quotient in double floors it exactly.
        const int i = site[q];
        const double num = static_cast<double>(static_cast<std::int64_t>(u) * u -
                                               static_cast<std::int64_t>(i) * i + g2[u] - g2[i]);
        const int w = 1 + static_cast<int>(num / (2.0 * (u - i)));
        if (w <= hi)
        {
            ++q;
            site[q] = u;
            start[q] = w;
        }
    }
    for (int u = hi; u >= lo; --u)
    {
        out[u] = std::sqrt(static_cast<float>(f(u, site[q])));
        if (u == start[q])
        {
            --q;
        }
    }
}

/** A row of distances from its column distances' squares g2: obstacle cells (g2 = 0) are 0,
 *  and each run of free cells takes the envelope of its own sites and the obstacle at either
 *  end (sites beyond an obstacle are never nearer than it to a cell on this side). */
void rowDistances(const std::int64_t* g2, int nx, int* site, int* start, float* out)
{
    for (int i = 0; i < nx;)
    {
        if (g2[i] == 0)
        {
            out[i++] = 0.0f;
            continue;
        }
        const int from = i;
        while (i < nx && g2[i] != 0)
        {
            ++i;
        }
        envelope(g2, std::max(0, from - 1), std::min(i, nx - 1), site, start, out);
    }
}
}  // namespace

void euclideanDistances(const std::uint8_t* obstacle, int nx, int ny, std::vector<float>& out,
                        Beyond beyond, const std::function<void(int row)>& each_row)
{
    const std::size_t n =
        static_cast<std::size_t>(std::max(0, nx)) * static_cast<std::size_t>(std::max(0, ny));
    core::resizeBig(out, n);
    if (n == 0)
    {
        return;
    }
    const bool walled = beyond == Beyond::Obstacle;
    // Phase 1, down the columns: g, the distance to the nearest obstacle in the cell's column
    // (`far` when the column has none: more than any distance inside the grid). Kept in the
    // output's own memory, one row at a time, until phase 2 turns each row into distances.
    const std::int32_t far = nx + ny;
    // `row` is the one worked on, `done` the one finished just before it (at first the row
    // beyond the grid's edge: all obstacles, or as good as none)
    std::vector<std::int32_t> row(static_cast<std::size_t>(nx)),
        done(static_cast<std::size_t>(nx), walled ? 0 : far);
    const auto rowAt = [&](int j)
    { return out.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(nx); };
    for (int j = 0; j < ny; ++j)
    {
        if (each_row)
        {
            each_row(j);
        }
        const std::uint8_t* o =
            obstacle + static_cast<std::size_t>(j) * static_cast<std::size_t>(nx);
        for (int i = 0; i < nx; ++i)
        {
            row[i] = o[i] ? 0 : std::min(far, done[i] + 1);
        }
        std::memcpy(rowAt(j), row.data(), sizeof(std::int32_t) * static_cast<std::size_t>(nx));
        row.swap(done);
    }
    // back up the columns, finishing each row's g, then phase 2 along it (starting again from
    // the row beyond the edge: every g is at most `far`, so `far` leaves it as it is)
    std::fill(done.begin(), done.end(), walled ? 0 : far);
    std::vector<std::int64_t> g2(static_cast<std::size_t>(nx));
    std::vector<int> site(static_cast<std::size_t>(nx)), start(static_cast<std::size_t>(nx));
    for (int j = ny - 1; j >= 0; --j)
    {
        if (each_row)
        {
            each_row(j);
        }
        std::memcpy(row.data(), rowAt(j), sizeof(std::int32_t) * static_cast<std::size_t>(nx));
        for (int i = 0; i < nx; ++i)
        {
            row[i] = std::min(row[i], done[i] + 1);
            g2[i] = static_cast<std::int64_t>(row[i]) * row[i];
        }
        float* d = rowAt(j);
        rowDistances(g2.data(), nx, site.data(), start.data(), d);
        if (walled)
        {
            // the columns beyond either end: nearer than any other cell beyond them
            for (int i = 0; i < nx; ++i)
            {
                d[i] = std::min(d[i], static_cast<float>(std::min(i + 1, nx - i)));
            }
        }
        row.swap(done);
    }
}

DistanceField::DistanceField(const CellFrame& frame, std::vector<std::uint8_t> obstacle,
                             Beyond beyond, const std::function<void(int row)>& each_row)
    : m_frame(frame), m_beyond(beyond), m_obstacle(std::move(obstacle))
{
    if (frame.nx < 0 || frame.ny < 0 || !(frame.res > 0) ||
        m_obstacle.size() !=
            static_cast<std::size_t>(frame.nx) * static_cast<std::size_t>(frame.ny))
    {
        throw std::invalid_argument(
            "a distance field needs cells of a positive size and one "
            "obstacle flag per cell: " +
            std::to_string(m_obstacle.size()) + " for " + std::to_string(frame.nx) + " x " +
            std::to_string(frame.ny) + " cells");
    }
    euclideanDistances(m_obstacle.data(), frame.nx, frame.ny, m_distance, beyond, each_row);
}

namespace
{
/** The grid's obstacle cells, through a table of its cells' every log-odds value. */
std::vector<std::uint8_t> obstaclesBelow(const mrpt::maps::COccupancyGridMap2D& grid,
                                         float obstacle_below)
{
    using Grid = mrpt::maps::COccupancyGridMap2D;
    using Cell = Grid::cellType;
    constexpr Cell lowest = std::numeric_limits<Cell>::min();
    constexpr int values = std::numeric_limits<Cell>::max() - lowest + 1;
    std::uint8_t isObstacle[values];
    for (int v = 0; v < values; ++v)
    {
        isObstacle[v] = Grid::l2p(static_cast<Cell>(v + lowest)) < obstacle_below ? 1 : 0;
    }
    const auto& raw = grid.getRawMap();
    std::vector<std::uint8_t> out;
    core::resizeBig(out, raw.size());
    for (std::size_t k = 0; k < raw.size(); ++k)
    {
        out[k] = isObstacle[raw[k] - lowest];
    }
    return out;
}

CellFrame frameOf(const mrpt::maps::COccupancyGridMap2D& grid)
{
    return {grid.getXMin(), grid.getYMin(), grid.getResolution(), static_cast<int>(grid.getSizeX()),
            static_cast<int>(grid.getSizeY())};
}
}  // namespace

DistanceField::DistanceField(const mrpt::maps::COccupancyGridMap2D& grid, float obstacle_below,
                             Beyond beyond)
    : DistanceField(frameOf(grid), obstaclesBelow(grid, obstacle_below), beyond)
{
}

DistanceField::DistanceField(const Raster& raster, float obstacle_below, Beyond beyond)
    : DistanceField(raster.grid, obstacle_below, beyond)
{
}

double DistanceField::clearance(const mrpt::math::TPoint2D& p) const
{
    const double u = m_frame.u(p.x), v = m_frame.v(p.y);
    if (!(u >= 0 && v >= 0 && u < m_frame.nx && v < m_frame.ny))
    {
        return 0;  // (NaN too)
    }
    const float d = cells(static_cast<int>(u), static_cast<int>(v));
    return std::max(0.0, (static_cast<double>(d) - 0.5) * m_frame.res);
}

double DistanceField::bodyClearance(const mrpt::math::TPose2D& pose,
                                    const std::vector<mrpt::math::TPoint2D>& outline) const
{
    const mrpt::poses::CPose2D at(pose);  // (its cosine and sine once, for every point)
    double least = std::numeric_limits<double>::infinity();
    mrpt::math::TPoint2D w;
    for (const auto& p : outline)
    {
        at.composePoint(p, w);
        least = std::min(least, clearance(w));
        if (least == 0)
        {
            break;
        }
    }
    return least;
}

}  // namespace marco::map
