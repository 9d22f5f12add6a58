// SPDX-License-Identifier: BSD-3-Clause
#include <marco/planner/GraphSearch.h>

#include <algorithm>
#include <limits>
#include <queue>

namespace marco::planner
{
namespace
{
double dist(const Roadmap& rm, int a, int b)
{
    return (rm.nodes[static_cast<std::size_t>(a)] - rm.nodes[static_cast<std::size_t>(b)]).norm();
}
}  // namespace

SearchResult aStar(const Roadmap& rm, int start, int goal,
                   const std::function<bool(int, int)>& usable)
{
    SearchResult r;
    const std::size_t n = rm.nodes.size();
    std::vector<double> g(n, std::numeric_limits<double>::infinity());
    std::vector<int> parent(n, -1);
    std::vector<char> closed(n, 0);
    using Item = std::pair<double, int>;  // f, node
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    g[static_cast<std::size_t>(start)] = 0;
    open.emplace(dist(rm, start, goal), start);
    while (!open.empty())
    {
        const int u = open.top().second;
        open.pop();
        if (closed[static_cast<std::size_t>(u)])
        {
            continue;
        }
        closed[static_cast<std::size_t>(u)] = 1;
        ++r.iterations;
        if (u == goal)
        {
            break;
        }
        for (const int v : rm.neighbours[static_cast<std::size_t>(u)])
        {
            const double candidate = g[static_cast<std::size_t>(u)] + dist(rm, u, v);
            if (candidate < g[static_cast<std::size_t>(v)] && (!usable || usable(u, v)))
            {
                g[static_cast<std::size_t>(v)] = candidate;
                parent[static_cast<std::size_t>(v)] = u;
                open.emplace(candidate + dist(rm, v, goal), v);
            }
        }
    }
    if (!closed[static_cast<std::size_t>(goal)])
    {
        return r;
    }
    for (int v = goal; v != -1; v = parent[static_cast<std::size_t>(v)])
    {
        r.path.push_back(v);
    }
    std::reverse(r.path.begin(), r.path.end());
    r.length = g[static_cast<std::size_t>(goal)];
    r.paths_found = 1;
    return r;
}

SearchResult backtrack(const Roadmap& rm, int start, int goal, const SearchParams& limits,
                       const std::function<double()>& elapsed)
{
    SearchResult best;
    best.length = std::numeric_limits<double>::infinity();
    const std::size_t n = rm.nodes.size();
    // children are tried nearest-to-goal first: the same paths are enumerated, but the
    // first one comes after a greedy descent instead of a random walk
    std::vector<Roadmap::Adjacency> ordered = rm.neighbours;
    for (auto& adj : ordered)
    {
        std::sort(adj.begin(), adj.end(),
                  [&](int a, int b) { return dist(rm, a, goal) < dist(rm, b, goal); });
    }
    std::vector<char> onPath(n, 0);
    std::vector<int> path = {start};
    std::vector<std::size_t> nextChild = {0};
    std::vector<double> lengths = {0.0};
    onPath[static_cast<std::size_t>(start)] = 1;
    std::size_t iterations = 0;
    while (!path.empty())
    {
        if (++iterations > static_cast<std::size_t>(limits.max_iterations) ||
            (iterations % 64 == 0 && elapsed() > limits.max_time))
        {
            best.stopped_by_limit = true;
            break;
        }
        const int u = path.back();
        const auto& adj = ordered[static_cast<std::size_t>(u)];
        std::size_t& k = nextChild.back();
        if (u == goal || k >= adj.size())
        {
            if (u == goal)
            {
                ++best.paths_found;
                if (lengths.back() < best.length)
                {
                    best.length = lengths.back();
                    best.path = path;
                }
                if (best.paths_found >= static_cast<std::size_t>(limits.max_paths))
                {
                    break;
                }
            }
            onPath[static_cast<std::size_t>(u)] = 0;
            path.pop_back();
            nextChild.pop_back();
            lengths.pop_back();
            continue;
        }
        const int v = adj[k++];
        const double l = lengths.back() + dist(rm, u, v);
        // a branch already longer than the best path cannot improve it
        if (onPath[static_cast<std::size_t>(v)] || l >= best.length)
        {
            continue;
        }
        onPath[static_cast<std::size_t>(v)] = 1;
        path.push_back(v);
        nextChild.push_back(0);
        lengths.push_back(l);
    }
    best.iterations = iterations;
    if (best.path.empty())
    {
        best.length = 0;
    }
    return best;
}

}  // namespace marco::planner
