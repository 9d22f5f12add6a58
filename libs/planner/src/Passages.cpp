// SPDX-License-Identifier: BSD-3-Clause
#include <marco/planner/Passages.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <opencv2/imgproc.hpp>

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
cv::Mat pinchedMask(const CollisionMap& m, float max_run, float min_side,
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
    cv::Mat pinched(ny, nx, CV_8UC1, cv::Scalar(0));
    for (int j = 0; j < ny; ++j)
    {
        if (j % 256 == 0 && progress.cancelled())
        {
            throw PreparationCancelled{};
        }
        auto* row = pinched.ptr<std::uint8_t>(j);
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
                row[i] = static_cast<float>(run(i, j, kDi[q], kDj[q], side)) * kStep[q] >= min_side &&
                                 static_cast<float>(run(i, j, -kDi[q], -kDj[q], side)) * kStep[q] >=
                                     min_side
                             ? 1
                             : 0;
            }
        }
    }
    return pinched;
}
}  // namespace

std::vector<std::uint8_t> pinchedCells(const CollisionMap& m, double width)
{
    const auto& f = m.frame();
    const float maxRun = static_cast<float>(width / f.res);
    const cv::Mat mask = pinchedMask(m, maxRun, std::max(2.0f, 0.5f * maxRun), {});
    std::vector<std::uint8_t> out(static_cast<std::size_t>(f.nx) * static_cast<std::size_t>(f.ny));
    for (int j = 0; j < f.ny; ++j)
    {
        std::copy(mask.ptr<std::uint8_t>(j), mask.ptr<std::uint8_t>(j) + f.nx,
                  out.begin() + static_cast<std::ptrdiff_t>(m.index(0, j)));
    }
    return out;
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
    cv::Mat pinched = pinchedMask(m, maxRun, minSide, progress);
    cv::Mat labels;
    const int count = cv::connectedComponents(pinched, labels, 8, CV_32S);
    pinched.release();
    if (progress.cancelled())
    {
        throw PreparationCancelled{};
    }
    std::vector<std::vector<std::pair<int, int>>> groups(static_cast<std::size_t>(std::max(0, count - 1)));
    for (int j = 0; j < f.ny; ++j)
    {
        const auto* l = labels.ptr<std::int32_t>(j);
        for (int i = 0; i < f.nx; ++i)
        {
            if (l[i] > 0)
            {
                groups[static_cast<std::size_t>(l[i] - 1)].emplace_back(i, j);
            }
        }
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
                const bool repeated = !ridgePoints.empty() && (*r - ridgePoints.back()).norm() < 2 * f.res;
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
        auto beyond = [&](const mrpt::math::TPoint2D& from, double sign) -> std::optional<mrpt::math::TPoint2D>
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
