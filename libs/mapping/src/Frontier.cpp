// SPDX-License-Identifier: BSD-3-Clause
#include <marco/map/DistanceField.h>
#include <marco/mapping/Frontier.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace marco::mapping
{
namespace
{
constexpr std::int32_t kNone = -1;

struct Cells
{
    int nx{0}, ny{0};
    std::size_t at(int i, int j) const
    {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) +
               static_cast<std::size_t>(i);
    }
    std::vector<std::uint8_t> obstacle, unseen, frontier;
    std::vector<float> clearance;      // m to the nearest obstacle cell
    std::vector<std::uint32_t> sizes;  // of the frontier a frontier cell belongs to
    std::vector<std::int32_t> steps;   // cells over the seen floor to a big enough frontier, or -1

    /** Seen floor with `room` (m) to the nearest obstacle. */
    bool passable(std::size_t k, double room) const
    {
        return !obstacle[k] && !unseen[k] && clearance[k] >= room;
    }
};

std::vector<std::uint32_t> frontierSizes(const Cells& c);

/** Every cell of the grid as the search needs it. */
Cells classify(const mrpt::maps::COccupancyGridMap2D& grid, const FrontierParams& params,
               const std::vector<mrpt::math::TPoint2D>& given_up)
{
    Cells c;
    c.nx = static_cast<int>(grid.getSizeX());
    c.ny = static_cast<int>(grid.getSizeY());
    const auto n = static_cast<std::size_t>(c.nx) * static_cast<std::size_t>(c.ny);
    c.obstacle.assign(n, 0);
    c.unseen.assign(n, 0);
    for (int j = 0; j < c.ny; ++j)
    {
        for (int i = 0; i < c.nx; ++i)
        {
            const float p = grid.getCell(i, j);
            const auto k = c.at(i, j);
            c.obstacle[k] = p < params.occupied_below ? 1 : 0;
            c.unseen[k] = std::abs(p - 0.5f) <= params.unseen_within ? 1 : 0;
        }
    }
    map::euclideanDistances(c.obstacle.data(), c.nx, c.ny, c.clearance, map::Beyond::Free);
    const auto res = static_cast<float>(grid.getResolution());
    for (float& d : c.clearance)
    {
        d *= res;
    }
    c.frontier.assign(n, 0);
    for (int j = 0; j < c.ny; ++j)
    {
        for (int i = 0; i < c.nx; ++i)
        {
            const auto k = c.at(i, j);
            if (c.obstacle[k] || c.unseen[k])
            {
                continue;
            }
            const auto unseenAt = [&](int a, int b)
            { return a >= 0 && b >= 0 && a < c.nx && b < c.ny && c.unseen[c.at(a, b)]; };
            c.frontier[k] =
                unseenAt(i - 1, j) || unseenAt(i + 1, j) || unseenAt(i, j - 1) || unseenAt(i, j + 1)
                    ? 1
                    : 0;
        }
    }
    c.sizes = frontierSizes(c);
    // the cells within reach of a frontier big enough to go to, over the seen floor (not
    // through a wall: a frontier beyond one is not what a robot before it sees on to)
    c.steps.assign(c.frontier.size(), -1);
    const double givenUp2 = params.given_up_radius * params.given_up_radius;
    const auto givenUpOn = [&](std::size_t k)
    {
        const double x = grid.idx2x(static_cast<int>(k % static_cast<std::size_t>(c.nx))),
                     y = grid.idx2y(static_cast<int>(k / static_cast<std::size_t>(c.nx)));
        return std::any_of(given_up.begin(), given_up.end(),
                           [&](const mrpt::math::TPoint2D& p)
                           { return (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y) <= givenUp2; });
    };
    std::vector<std::int32_t> wave;
    for (std::size_t k = 0; k < c.steps.size(); ++k)
    {
        if (c.frontier[k] && c.sizes[k] >= params.min_frontier_cells && !givenUpOn(k))
        {
            c.steps[k] = 0;
            wave.push_back(static_cast<std::int32_t>(k));
        }
    }
    const int reachSteps = static_cast<int>(std::floor(params.reach / grid.getResolution() + 1e-9));
    for (std::size_t w = 0; w < wave.size(); ++w)
    {
        const std::int32_t k = wave[w];
        const int d = c.steps[static_cast<std::size_t>(k)];
        if (d >= reachSteps)
        {
            continue;
        }
        const int i = k % c.nx, j = k / c.nx;
        for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        {
            const int a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a >= c.nx || b >= c.ny)
            {
                continue;
            }
            const auto m = c.at(a, b);
            if (c.steps[m] < 0 && !c.obstacle[m] && !c.unseen[m])
            {
                c.steps[m] = d + 1;
                wave.push_back(static_cast<std::int32_t>(m));
            }
        }
    }
    return c;
}

/** The size of the connected (8-neighbour) frontier each frontier cell belongs to. */
std::vector<std::uint32_t> frontierSizes(const Cells& c)
{
    std::vector<std::uint32_t> size(c.frontier.size(), 0);
    std::vector<std::int32_t> members;
    for (std::size_t start = 0; start < c.frontier.size(); ++start)
    {
        if (!c.frontier[start] || size[start] > 0)
        {
            continue;
        }
        members.assign(1, static_cast<std::int32_t>(start));
        size[start] = 1;  // (marks it taken)
        for (std::size_t m = 0; m < members.size(); ++m)
        {
            const int i = members[m] % c.nx, j = members[m] / c.nx;
            for (int dj = -1; dj <= 1; ++dj)
            {
                for (int di = -1; di <= 1; ++di)
                {
                    const int a = i + di, b = j + dj;
                    if (a < 0 || b < 0 || a >= c.nx || b >= c.ny)
                    {
                        continue;
                    }
                    const auto k = c.at(a, b);
                    if (c.frontier[k] && size[k] == 0)
                    {
                        size[k] = 1;
                        members.push_back(static_cast<std::int32_t>(k));
                    }
                }
            }
        }
        for (const auto k : members)
        {
            size[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(members.size());
        }
    }
    return size;
}

/** The cell with `room` nearest to (i, j) within `radius` cells, or kNone. */
std::int32_t startCell(const Cells& c, int i, int j, int radius, double room)
{
    std::int32_t best = kNone;
    int bestD2 = std::numeric_limits<int>::max();
    for (int dj = -radius; dj <= radius; ++dj)
    {
        for (int di = -radius; di <= radius; ++di)
        {
            const int a = i + di, b = j + dj, d2 = di * di + dj * dj;
            if (a < 0 || b < 0 || a >= c.nx || b >= c.ny || d2 > radius * radius || d2 >= bestD2)
            {
                continue;
            }
            if (c.passable(c.at(a, b), room))
            {
                best = b * c.nx + a;
                bestD2 = d2;
            }
        }
    }
    return best;
}

/** The way with `room` (m) of clearance. */
std::optional<FrontierWay> searchWay(const mrpt::maps::COccupancyGridMap2D& grid, const Cells& c,
                                     const mrpt::math::TPoint2D& from, const FrontierParams& params,
                                     double room,
                                     const std::optional<mrpt::math::TPoint2D>& heading_for)
{
    const double res = grid.getResolution();
    const int radius = static_cast<int>(std::ceil(room / res));
    const std::int32_t start =
        startCell(c, grid.x2idx(from.x), grid.y2idx(from.y), std::max(radius, 1), room);
    if (start == kNone)
    {
        return std::nullopt;
    }

    // Dijkstra over the passable cells, 8 neighbours (no corner cut), dearer near obstacles
    const auto n = c.obstacle.size();
    std::vector<double> cost(n, std::numeric_limits<double>::infinity());
    std::vector<std::int32_t> from_cell(n, kNone);
    using Entry = std::pair<double, std::int32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    cost[static_cast<std::size_t>(start)] = 0;
    open.emplace(0.0, start);
    const double span = std::max(1e-9, params.preferred_clearance - room);
    // a goal near the frontier it is heading for costs `stick` of its way's cost
    const double cheapest = heading_for ? params.stick : 1.0;
    const double near2 = (params.reach + params.way_step) * (params.reach + params.way_step);
    const auto factor = [&](std::int32_t k)
    {
        if (!heading_for)
        {
            return 1.0;
        }
        const double dx = grid.idx2x(k % c.nx) - heading_for->x,
                     dy = grid.idx2y(k / c.nx) - heading_for->y;
        return dx * dx + dy * dy <= near2 ? params.stick : 1.0;
    };
    std::int32_t goal = kNone;
    double goalCost = std::numeric_limits<double>::infinity();
    while (!open.empty())
    {
        const auto [g, k] = open.top();
        open.pop();
        const auto ku = static_cast<std::size_t>(k);
        if (g > cost[ku])
        {
            continue;
        }
        if (g * cheapest >= goalCost)
        {
            break;  // (no goal after this one can cost less)
        }
        if (c.steps[ku] >= 0 && g * factor(k) < goalCost)
        {
            goal = k;
            goalCost = g * factor(k);
        }
        const int i = k % c.nx, j = k / c.nx;
        for (int dj = -1; dj <= 1; ++dj)
        {
            for (int di = -1; di <= 1; ++di)
            {
                const int a = i + di, b = j + dj;
                if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= c.nx || b >= c.ny)
                {
                    continue;
                }
                const auto m = c.at(a, b);
                if (!c.passable(m, room) ||
                    (di != 0 && dj != 0 &&
                     (!c.passable(c.at(a, j), room) || !c.passable(c.at(i, b), room))))
                {
                    continue;
                }
                const double step = (di != 0 && dj != 0 ? M_SQRT2 : 1.0) * res;
                const double tight =
                    std::max(0.0, params.preferred_clearance - c.clearance[m]) / span;
                const double next = g + step * (1.0 + 2.0 * tight);
                if (next < cost[m])
                {
                    cost[m] = next;
                    from_cell[m] = k;
                    open.emplace(next, static_cast<std::int32_t>(m));
                }
            }
        }
    }
    if (goal == kNone)
    {
        return std::nullopt;
    }

    // and on to the frontier, down the steps that reached the goal from it
    std::int32_t target = goal;
    while (c.steps[static_cast<std::size_t>(target)] > 0)
    {
        const int i = target % c.nx, j = target / c.nx;
        const int d = c.steps[static_cast<std::size_t>(target)];
        for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        {
            const int a = i + di, b = j + dj;
            if (a >= 0 && b >= 0 && a < c.nx && b < c.ny && c.steps[c.at(a, b)] == d - 1)
            {
                target = b * c.nx + a;
                break;
            }
        }
    }
    std::vector<std::int32_t> cells;
    for (std::int32_t k = goal; k != kNone; k = from_cell[static_cast<std::size_t>(k)])
    {
        cells.push_back(k);
    }
    std::reverse(cells.begin(), cells.end());
    const std::size_t passed = cells.size();  // (the frontier's cell after them may not be)
    if (target != goal)
    {
        cells.push_back(target);
    }
    FrontierWay way;
    way.frontier_cells = c.sizes[static_cast<std::size_t>(target)];
    const auto centre = [&](std::int32_t k)
    { return mrpt::math::TPoint2D(grid.idx2x(k % c.nx), grid.idx2y(k / c.nx)); };
    double sinceLast = 0;
    for (std::size_t s = 0; s < cells.size(); ++s)
    {
        const mrpt::math::TPoint2D p = centre(cells[s]);
        if (s > 0)
        {
            const double d = (p - centre(cells[s - 1])).norm();
            way.length += s < passed ? d : 0.0;
            sinceLast += d;
        }
        if (s == 0 || s + 1 >= passed || sinceLast >= params.way_step - 1e-9)
        {
            way.points.push_back(p);
            sinceLast = 0;
        }
    }
    return way;
}
}  // namespace

std::optional<FrontierWay> wayToFrontier(const mrpt::maps::COccupancyGridMap2D& grid,
                                         const mrpt::math::TPoint2D& from,
                                         const FrontierParams& params,
                                         const std::optional<mrpt::math::TPoint2D>& heading_for,
                                         const std::vector<mrpt::math::TPoint2D>& given_up)
{
    if (grid.getSizeX() == 0 || grid.getSizeY() == 0)
    {
        return std::nullopt;
    }
    const Cells c = classify(grid, params, given_up);
    if (auto way = searchWay(grid, c, from, params, params.clearance, heading_for))
    {
        return way;
    }
    if (params.min_clearance >= params.clearance)
    {
        return std::nullopt;
    }
    return searchWay(grid, c, from, params, params.min_clearance, heading_for);
}

}  // namespace marco::mapping
