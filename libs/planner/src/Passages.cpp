// SPDX-License-Identifier: BSD-3-Clause
#include <marco/planner/Passages.h>

#include <marco/core/BigBuffers.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace marco::planner
{
namespace
{
/** Pinched cells (1 in the mask): the run of free cells through the cell along a direction d
 *  is at most max_run long, and the run along d's perpendicular goes on at least min_side on
 *  both sides of it (lengths: cells times the step). The runs are walked from each cell, only
 *  as far as the tests need; a cell farther than discRadius + max_run from every obstacle,
 *  and off the grid's edges, has no run that short and is skipped on its distance alone (the
 *  blocked cell that ends a short run is within max_run of it, and within the disc of an
 *  obstacle). */
struct Pinched
{
    std::vector<std::uint8_t> mask;   //!< 1 at a pinched cell, indexed like CollisionMap::index
    std::vector<std::int32_t> cells;  //!< the pinched cells, in row order
};

Pinched pinchedMask(const CollisionMap& m, float max_run, float min_side,
                    const core::Progress& progress)
{
    const auto& f = m.frame();
    const int nx = f.nx, ny = f.ny;
    // directions: horizontal, vertical, diagonal, anti-diagonal; each one's perpendicular
    constexpr int kPerpendicular[4] = {1, 0, 3, 2};
    constexpr int kDi[4] = {1, 0, 1, -1}, kDj[4] = {0, 1, 1, 1};
    constexpr float kStep[4] = {1.0f, 1.0f, 1.41421356f, 1.41421356f};
    const std::vector<std::uint8_t>& blocked = m.blockedMask();
    const auto freeAt = [&](int i, int j)
    { return i >= 0 && j >= 0 && i < nx && j < ny && !blocked[m.index(i, j)]; };
    // free cells after (i, j) along (di, dj), counted up to `most` (no bounds to check on
    // cells that far from the grid's edges)
    const int edge = static_cast<int>(std::ceil(std::max(max_run, min_side))) + 2;
    const auto run = [&](int i, int j, int di, int dj, int most)
    {
        int n = 0;
        if (i >= edge && j >= edge && i < nx - edge && j < ny - edge)
        {
            const std::uint8_t* c = &blocked[m.index(i, j)];
            const std::ptrdiff_t step = di + static_cast<std::ptrdiff_t>(dj) * nx;
            while (n < most && !c[(n + 1) * step])
            {
                ++n;
            }
            return n;
        }
        while (n < most && freeAt(i + (n + 1) * di, j + (n + 1) * dj))
        {
            ++n;
        }
        return n;
    };
    const float reach = static_cast<float>(m.discRadius() / f.res) + max_run + 1.0f;
    Pinched pinched;
    core::resizeBig(pinched.mask, static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
    for (int j = 0; j < ny; ++j)
    {
        throwIfCancelled(progress, j);
        std::uint8_t* row = &pinched.mask[m.index(0, j)];
        const bool nearRowEdge = j < edge || j >= ny - edge;
        for (int i = 0; i < nx; ++i)
        {
            if (blocked[m.index(i, j)] ||
                (m.obstacleDistance(i, j) > reach && !nearRowEdge && i >= edge && i < nx - edge))
            {
                continue;
            }
            for (int d = 0; d < 4 && !row[i]; ++d)
            {
                // across: enough cells to tell a run longer than max_run
                const int most = static_cast<int>(max_run / kStep[d]) + 1;
                const int ahead = run(i, j, kDi[d], kDj[d], most);
                if (ahead == most)
                {
                    continue;
                }
                const int across = ahead + run(i, j, -kDi[d], -kDj[d], most) + 1;
                if (static_cast<float>(across) * kStep[d] > max_run)
                {
                    continue;
                }
                const int q = kPerpendicular[d];
                const int side = static_cast<int>(std::ceil(min_side / kStep[q]));
                row[i] =
                    static_cast<float>(run(i, j, kDi[q], kDj[q], side)) * kStep[q] >= min_side &&
                            static_cast<float>(run(i, j, -kDi[q], -kDj[q], side)) * kStep[q] >=
                                min_side
                        ? 1
                        : 0;
            }
            if (row[i])
            {
                pinched.cells.push_back(static_cast<std::int32_t>(m.index(i, j)));
            }
        }
    }
    return pinched;
}

/** The 8-connected groups of pinched cells, each as (i, j) cells in row order; the groups in
 *  the order of the first 2 x 2 cell block (in row order of the blocks) each one touches: the
 *  order cv::connectedComponents numbers them in. Work follows the pinched cells, not the
 *  grid; the mask is marked (2) on the way. */
std::vector<std::vector<std::pair<int, int>>> pinchedGroups(Pinched& pinched, int nx, int ny)
{
    struct Group
    {
        std::int64_t first_block;
        std::vector<std::int32_t> cells;
    };
    std::vector<Group> found;
    std::vector<std::int32_t> stack;
    for (const std::int32_t start : pinched.cells)
    {
        if (pinched.mask[static_cast<std::size_t>(start)] != 1)
        {
            continue;
        }
        Group g{std::numeric_limits<std::int64_t>::max(), {}};
        pinched.mask[static_cast<std::size_t>(start)] = 2;
        stack.assign(1, start);
        while (!stack.empty())
        {
            const std::int32_t c = stack.back();
            stack.pop_back();
            g.cells.push_back(c);
            const int i = c % nx, j = c / nx;
            g.first_block = std::min(g.first_block, static_cast<std::int64_t>(j / 2) * nx + i / 2);
            for (int dj = -1; dj <= 1; ++dj)
            {
                for (int di = -1; di <= 1; ++di)
                {
                    const int a = i + di, b = j + dj;
                    if (a < 0 || b < 0 || a >= nx || b >= ny)
                    {
                        continue;
                    }
                    std::uint8_t& q =
                        pinched.mask[static_cast<std::size_t>(b) * static_cast<std::size_t>(nx) +
                                     static_cast<std::size_t>(a)];
                    if (q == 1)
                    {
                        q = 2;
                        stack.push_back(b * nx + a);
                    }
                }
            }
        }
        std::sort(g.cells.begin(), g.cells.end());
        found.push_back(std::move(g));
    }
    std::sort(found.begin(), found.end(),
              [](const Group& a, const Group& b) { return a.first_block < b.first_block; });
    std::vector<std::vector<std::pair<int, int>>> groups(found.size());
    for (std::size_t k = 0; k < found.size(); ++k)
    {
        for (const std::int32_t c : found[k].cells)
        {
            groups[k].emplace_back(c % nx, c / nx);
        }
    }
    return groups;
}
}  // namespace

std::vector<std::uint8_t> pinchedCells(const CollisionMap& m, double width)
{
    const auto& f = m.frame();
    const float maxRun = static_cast<float>(width / f.res);
    return pinchedMask(m, maxRun, std::max(2.0f, 0.5f * maxRun), {}).mask;
}

std::vector<Passage> findPassages(const CollisionMap& m, double width, double extension,
                                  double spacing, const core::Progress& progress)
{
    const auto& f = m.frame();
    const float maxRun = static_cast<float>(width / f.res);
    // directions: horizontal, vertical and the two diagonals; each one's perpendicular
    // Pinched: a short run across (along d), and free space on BOTH sides along the
    // perpendicular. The second test tells a passage from a room's concave corner, where the
    // diagonal across is short too but one side runs into the corner.
    const float minSide = std::max(2.0f, 0.5f * maxRun);
    Pinched pinched = pinchedMask(m, maxRun, minSide, progress);
    const auto groups = pinchedGroups(pinched, f.nx, f.ny);
    if (progress.cancelled())
    {
        throw PreparationCancelled{};
    }

    std::vector<Passage> out;
    for (const auto& g : groups)
    {
        // principal axis of the group's cell centres
        double mx = 0, my = 0;
        for (const auto& [i, j] : g)
        {
            mx += i + 0.5;
            my += j + 0.5;
        }
        mx /= g.size();
        my /= g.size();
        double sxx = 0, syy = 0, sxy = 0;
        for (const auto& [i, j] : g)
        {
            const double dx = i + 0.5 - mx, dy = j + 0.5 - my;
            sxx += dx * dx;
            syy += dy * dy;
            sxy += dx * dy;
        }
        const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
        const double ux = std::cos(angle), uy = std::sin(angle);
        double tmin = 1e30, tmax = -1e30;
        for (const auto& [i, j] : g)
        {
            const double t = (i + 0.5 - mx) * ux + (j + 0.5 - my) * uy;
            tmin = std::min(tmin, t);
            tmax = std::max(tmax, t);
        }
        // ridge point of the cross-section at t: the mean of the cells farthest from obstacles
        auto ridge = [&](double t) -> std::optional<mrpt::math::TPoint2D>
        {
            float best = -1;
            double sx = 0, sy = 0;
            int n = 0;
            for (const auto& [i, j] : g)
            {
                const double ti = (i + 0.5 - mx) * ux + (j + 0.5 - my) * uy;
                if (std::abs(ti - t) > 0.75)
                {
                    continue;
                }
                const float d = m.obstacleDistance(i, j);
                if (d > best + 1e-4f)
                {
                    best = d;
                    sx = sy = 0;
                    n = 0;
                }
                if (std::abs(d - best) <= 1e-4f)
                {
                    sx += i + 0.5;
                    sy += j + 0.5;
                    ++n;
                }
            }
            if (n == 0)
            {
                return std::nullopt;
            }
            return mrpt::math::TPoint2D(f.x0 + sx / n * f.res, f.y0 + sy / n * f.res);
        };

        Passage p;
        const double length = tmax - tmin;
        const double spacingCells = std::max(1.0, spacing / f.res);
        const int stations = std::max(1, static_cast<int>(std::ceil(length / spacingCells)));
        std::vector<mrpt::math::TPoint2D> ridgePoints;
        for (int s = 0; s <= stations; ++s)
        {
            const double t = stations == 0 ? 0.5 * (tmin + tmax) : tmin + length * s / stations;
            if (const auto r = ridge(t))
            {
                const bool repeated =
                    !ridgePoints.empty() && (*r - ridgePoints.back()).norm() < 2 * f.res;
                if (m.pointFree(*r) && !repeated)
                {
                    ridgePoints.push_back(*r);
                }
            }
        }
        if (ridgePoints.empty())
        {
            continue;
        }
        // one node beyond each end, along the axis, where the open space begins
        auto beyond = [&](const mrpt::math::TPoint2D& from,
                          double sign) -> std::optional<mrpt::math::TPoint2D>
        {
            for (double e = extension; e >= 2 * f.res; e *= 0.5)
            {
                const mrpt::math::TPoint2D q(from.x + sign * ux * e, from.y + sign * uy * e);
                if (m.pointFree(q) && m.segmentFree(from, q))
                {
                    return q;
                }
            }
            return std::nullopt;
        };
        if (const auto a = beyond(ridgePoints.front(), -1.0))
        {
            p.nodes.push_back(*a);
        }
        p.nodes.insert(p.nodes.end(), ridgePoints.begin(), ridgePoints.end());
        if (const auto b = beyond(ridgePoints.back(), +1.0))
        {
            p.nodes.push_back(*b);
        }
        out.push_back(std::move(p));
    }
    return out;
}

}  // namespace marco::planner
