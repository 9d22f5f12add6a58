// SPDX-License-Identifier: BSD-3-Clause
#include <marco/planner/ShortestPath.h>

#include <cmath>
#include <limits>
#include <queue>

namespace marco::planner
{
std::optional<Path> anyAngleShortestPath(const CollisionMap& map, const mrpt::math::TPoint2D& start,
                                         const mrpt::math::TPoint2D& goal)
{
    if (!map.pointFree(start) || !map.pointFree(goal) || map.region(start) != map.region(goal))
    {
        return std::nullopt;
    }
    const auto& f = map.frame();
    const auto cellOf = [&](const mrpt::math::TPoint2D& p)
    {
        return static_cast<std::int32_t>(
            map.index(static_cast<int>(f.u(p.x)), static_cast<int>(f.v(p.y))));
    };
    const std::int32_t s = cellOf(start), t = cellOf(goal);
    const std::size_t n = static_cast<std::size_t>(f.nx) * static_cast<std::size_t>(f.ny);
    auto position = [&](std::int32_t c) -> mrpt::math::TPoint2D
    {
        if (c == s)
        {
            return start;
        }
        if (c == t)
        {
            return goal;
        }
        return map.cellCentre(c % f.nx, c / f.nx);
    };
    std::vector<float> g(n, std::numeric_limits<float>::infinity());
    std::vector<std::int32_t> parent(n, -1);
    std::vector<std::uint8_t> closed(n, 0);
    using Item = std::pair<float, std::int32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    const auto h = [&](std::int32_t c) { return static_cast<float>((position(c) - goal).norm()); };
    const auto d = [&](std::int32_t a, std::int32_t b)
    { return static_cast<float>((position(a) - position(b)).norm()); };
    g[static_cast<std::size_t>(s)] = 0;
    parent[static_cast<std::size_t>(s)] = s;
    open.emplace(h(s), s);

    // the 8 neighbours that a straight move between centres reaches without touching a
    // blocked cell (a diagonal move passes the shared corner: both side cells must be free)
    auto forNeighbours = [&](std::int32_t c, auto&& fn)
    {
        const int i = c % f.nx, j = c / f.nx;
        for (int dj = -1; dj <= 1; ++dj)
        {
            for (int di = -1; di <= 1; ++di)
            {
                const int a = i + di, b = j + dj;
                if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= f.nx || b >= f.ny ||
                    map.blockedCell(a, b))
                {
                    continue;
                }
                if (di != 0 && dj != 0 &&
                    (map.blockedCell(i + di, j) || map.blockedCell(i, j + dj)))
                {
                    continue;
                }
                fn(static_cast<std::int32_t>(map.index(a, b)));
            }
        }
    };

    while (!open.empty())
    {
        const std::int32_t c = open.top().second;
        open.pop();
        if (closed[static_cast<std::size_t>(c)])
        {
            continue;
        }
        // Lazy Theta*: check the assumed line of sight now; if absent, take the best closed
        // neighbour as parent
        const std::int32_t p = parent[static_cast<std::size_t>(c)];
        if (p != c && !map.segmentFree(position(p), position(c)))
        {
            float best = std::numeric_limits<float>::infinity();
            std::int32_t bestParent = -1;
            forNeighbours(c,
                          [&](std::int32_t q)
                          {
                              if (closed[static_cast<std::size_t>(q)])
                              {
                                  const float cand = g[static_cast<std::size_t>(q)] + d(q, c);
                                  if (cand < best)
                                  {
                                      best = cand;
                                      bestParent = q;
                                  }
                              }
                          });
            if (bestParent < 0)
            {
                continue;
            }
            g[static_cast<std::size_t>(c)] = best;
            parent[static_cast<std::size_t>(c)] = bestParent;
        }
        closed[static_cast<std::size_t>(c)] = 1;
        if (c == t)
        {
            break;
        }
        const std::int32_t pc = parent[static_cast<std::size_t>(c)];
        forNeighbours(c,
                      [&](std::int32_t q)
                      {
                          if (closed[static_cast<std::size_t>(q)])
                          {
                              return;
                          }
                          const float cand = g[static_cast<std::size_t>(pc)] + d(pc, q);
                          if (cand < g[static_cast<std::size_t>(q)])
                          {
                              g[static_cast<std::size_t>(q)] = cand;
                              parent[static_cast<std::size_t>(q)] = pc;
                              open.emplace(cand + h(q), q);
                          }
                      });
    }
    if (!closed[static_cast<std::size_t>(t)])
    {
        return std::nullopt;
    }
    Path path;
    for (std::int32_t c = t;; c = parent[static_cast<std::size_t>(c)])
    {
        path.push_back(position(c));
        if (c == s)
        {
            break;
        }
    }
    std::reverse(path.begin(), path.end());
    if (path.size() == 1)
    {
        path.push_back(goal);
    }
    return shortenPath(path, map, 2 * f.res);
}

}  // namespace marco::planner
