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
/** Along one direction, for every free cell: the length of the run of free cells through it
 *  and how far the run goes on either side of it (cells times the step length). */
struct Runs
{
    std::vector<float> total, before, after;
};

Runs runLengths(const CollisionMap& m, int di, int dj)
{
    const auto& f = m.frame();
    const std::size_t n = static_cast<std::size_t>(f.nx) * static_cast<std::size_t>(f.ny);
    Runs r{std::vector<float>(n, 0.0f), std::vector<float>(n, 0.0f), std::vector<float>(n, 0.0f)};
    const float step = static_cast<float>(std::sqrt(static_cast<double>(di * di + dj * dj)));
    std::vector<std::size_t> run;
    auto inside = [&](int i, int j) { return i >= 0 && j >= 0 && i < f.nx && j < f.ny; };
    for (int j = 0; j < f.ny; ++j)
    {
        for (int i = 0; i < f.nx; ++i)
        {
            if (inside(i - di, j - dj))
            {
                continue;  // not the first cell of a line in this direction
            }
            int ci = i, cj = j;
            while (inside(ci, cj))
            {
                run.clear();
                while (inside(ci, cj) && !m.blockedCell(ci, cj))
                {
                    run.push_back(m.index(ci, cj));
                    ci += di;
                    cj += dj;
                }
                for (std::size_t k = 0; k < run.size(); ++k)
                {
                    r.total[run[k]] = static_cast<float>(run.size()) * step;
                    r.before[run[k]] = static_cast<float>(k) * step;
                    r.after[run[k]] = static_cast<float>(run.size() - 1 - k) * step;
                }
                ci += di;
                cj += dj;
            }
        }
    }
    return r;
}
}  // namespace

std::vector<Passage> findPassages(const CollisionMap& m, double width, double extension,
                                  double spacing)
{
    const auto& f = m.frame();
    const float maxRun = static_cast<float>(width / f.res);
    // directions: horizontal, vertical and the two diagonals; each one's perpendicular
    const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
    const int perpendicular[4] = {1, 0, 3, 2};
    std::vector<Runs> runs;
    for (const auto& d : dirs)
    {
        runs.push_back(runLengths(m, d[0], d[1]));
    }
    // Pinched: a short run across (along d), and free space on BOTH sides along the
    // perpendicular. The second test tells a passage from a room's concave corner, where the
    // diagonal across is short too but one side runs into the corner.
    const float minSide = std::max(2.0f, 0.5f * maxRun);
    cv::Mat pinched(f.ny, f.nx, CV_8UC1, cv::Scalar(0));
    for (int j = 0; j < f.ny; ++j)
    {
        auto* row = pinched.ptr<std::uint8_t>(j);
        for (int i = 0; i < f.nx; ++i)
        {
            if (m.blockedCell(i, j))
            {
                continue;
            }
            const std::size_t k = m.index(i, j);
            for (int d = 0; d < 4; ++d)
            {
                const Runs& across = runs[static_cast<std::size_t>(d)];
                const Runs& along = runs[static_cast<std::size_t>(perpendicular[d])];
                if (across.total[k] <= maxRun && along.before[k] >= minSide && along.after[k] >= minSide)
                {
                    row[i] = 1;
                    break;
                }
            }
        }
    }
    cv::Mat labels;
    const int count = cv::connectedComponents(pinched, labels, 8, CV_32S);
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
