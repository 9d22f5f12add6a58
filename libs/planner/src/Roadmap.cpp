// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/Units.h>
#include <marco/planner/Roadmap.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace marco::planner
{
int Roadmap::addNode(const mrpt::math::TPoint2D& p, NodeKind kind)
{
    nodes.push_back(p);
    kinds.push_back(kind);
    neighbours.emplace_back();
    neighbour_edges.emplace_back();
    return static_cast<int>(nodes.size()) - 1;
}

void Roadmap::addEdge(int i, int j, Link state)
{
    const int e = static_cast<int>(edges.size());
    edges.emplace_back(std::min(i, j), std::max(i, j));
    links.push_back(state);
    neighbours[static_cast<std::size_t>(i)].push_back(j);
    neighbour_edges[static_cast<std::size_t>(i)].push_back(e);
    neighbours[static_cast<std::size_t>(j)].push_back(i);
    neighbour_edges[static_cast<std::size_t>(j)].push_back(e);
}

int Roadmap::findEdge(int i, int j) const
{
    const auto& n = neighbours[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < n.size(); ++k)
    {
        if (n[k] == j)
        {
            return neighbour_edges[static_cast<std::size_t>(i)][k];
        }
    }
    return -1;
}

void Roadmap::removeEdge(int index)
{
    links[static_cast<std::size_t>(index)] = Link::Blocked;
    const auto [i, j] = edges[static_cast<std::size_t>(index)];
    for (const int node : {i, j})
    {
        auto& n = neighbours[static_cast<std::size_t>(node)];
        auto& ne = neighbour_edges[static_cast<std::size_t>(node)];
        for (std::size_t k = 0; k < ne.size(); ++k)
        {
            if (ne[k] == index)
            {
                n.erase(n.begin() + static_cast<std::ptrdiff_t>(k));
                ne.erase(ne.begin() + static_cast<std::ptrdiff_t>(k));
                break;
            }
        }
    }
}

void Roadmap::keepCheckedEdges()
{
    const auto oldEdges = std::move(edges);
    const auto oldLinks = std::move(links);
    edges.clear();
    links.clear();
    for (auto& n : neighbours)
    {
        n.clear();
    }
    for (auto& n : neighbour_edges)
    {
        n.clear();
    }
    for (std::size_t e = 0; e < oldEdges.size(); ++e)
    {
        if (oldLinks[e] == Link::Free)
        {
            addEdge(oldEdges[e].first, oldEdges[e].second, Link::Free);
        }
    }
}

bool Roadmap::mayConnect(int i, int j) const
{
    std::vector<char> seen(nodes.size(), 0);
    std::vector<int> stack = {i};
    seen[static_cast<std::size_t>(i)] = 1;
    while (!stack.empty())
    {
        const int u = stack.back();
        stack.pop_back();
        if (u == j)
        {
            return true;
        }
        const auto& n = neighbours[static_cast<std::size_t>(u)];
        const auto& ne = neighbour_edges[static_cast<std::size_t>(u)];
        for (std::size_t k = 0; k < n.size(); ++k)
        {
            if (!seen[static_cast<std::size_t>(n[k])] && links[static_cast<std::size_t>(ne[k])] != Link::Blocked)
            {
                seen[static_cast<std::size_t>(n[k])] = 1;
                stack.push_back(n[k]);
            }
        }
    }
    return false;
}

bool Roadmap::linkUsable(int i, int j, const ValidityChecker& checker, RoadmapStats& stats)
{
    const int e = findEdge(i, j);
    if (e < 0)
    {
        return false;
    }
    Link& l = links[static_cast<std::size_t>(e)];
    if (l == Link::Unchecked)
    {
        ++stats.connection_checks;
        l = checker.segmentFree(nodes[static_cast<std::size_t>(i)], nodes[static_cast<std::size_t>(j)])
                ? Link::Free
                : Link::Blocked;
    }
    return l == Link::Free;
}

bool checkPathLinks(Roadmap& rm, const std::vector<int>& path, const ValidityChecker& checker,
                    RoadmapStats& stats)
{
    bool allFree = true;
    for (std::size_t k = 1; k < path.size(); ++k)
    {
        const int e = rm.findEdge(path[k - 1], path[k]);
        if (e < 0 || rm.links[static_cast<std::size_t>(e)] == Roadmap::Link::Free)
        {
            continue;
        }
        if (!rm.linkUsable(path[k - 1], path[k], checker, stats))
        {
            rm.removeEdge(e);  // and go on: one search rerun for all the blocked links
            allFree = false;
        }
    }
    return allFree;
}

bool Roadmap::connected(int i, int j) const
{
    const auto& n = neighbours[static_cast<std::size_t>(i)];
    return std::find(n.begin(), n.end(), j) != n.end();
}

FreeSpaceSampler::FreeSpaceSampler(const CollisionMap& map, int region)
    : m_map(map), m_cells(map.regionCells(region))
{
}

double FreeSpaceSampler::boundsArea() const
{
    const auto& f = m_map.frame();
    return f.nx * f.res * f.ny * f.res;
}

const map::CellFrame& FreeSpaceSampler::frame() const { return m_map.frame(); }

double FreeSpaceSampler::area() const
{
    return static_cast<double>(m_cells.size()) * m_map.frame().res * m_map.frame().res;
}

mrpt::math::TPoint2D FreeSpaceSampler::sample(std::mt19937_64& rng) const
{
    std::uniform_int_distribution<std::size_t> pick(0, m_cells.size() - 1);
    std::uniform_real_distribution<double> within(0.0, 1.0);
    const std::int32_t k = m_cells[pick(rng)];
    const auto& f = m_map.frame();
    const int i = k % f.nx, j = k / f.nx;
    return {f.x0 + (i + within(rng)) * f.res, f.y0 + (j + within(rng)) * f.res};
}

namespace
{
/** Nodes bucketed on a square grid over the map: nearest-neighbour queries look at rings of
 *  buckets around the point, nearest first, until the k-th candidate is nearer than the next
 *  ring. */
class NodeGrid
{
public:
    NodeGrid(double cell, const map::CellFrame& bounds)
        : m_cell(cell), m_x0(bounds.x0), m_y0(bounds.y0),
          m_nx(std::max(1, static_cast<int>(std::ceil(bounds.nx * bounds.res / cell)))),
          m_ny(std::max(1, static_cast<int>(std::ceil(bounds.ny * bounds.res / cell)))),
          m_buckets(static_cast<std::size_t>(m_nx) * static_cast<std::size_t>(m_ny))
    {
    }
    void insert(int id, const mrpt::math::TPoint2D& p)
    {
        m_buckets[static_cast<std::size_t>(by(p.y)) * m_nx + bx(p.x)].push_back(id);
        ++m_count;
    }
    /** Calls fn(id) for the nodes within `radius` of p, ring by ring; stops after the ring at
     *  which enough(distance_of_next_ring) says the candidates so far suffice. */
    template <class Fn, class Enough>
    void forNear(const mrpt::math::TPoint2D& p, double radius, Fn&& fn, Enough&& enough) const
    {
        const int x = bx(p.x), y = by(p.y);
        const int rings = static_cast<int>(std::min<double>(std::ceil(radius / m_cell), std::max(m_nx, m_ny)));
        std::size_t seen = 0;
        for (int r = 0; r <= rings && seen < m_count; ++r)
        {
            for (int dy = -r; dy <= r; ++dy)
            {
                const int yy = y + dy;
                if (yy < 0 || yy >= m_ny)
                {
                    continue;
                }
                const int step = (dy == -r || dy == r) ? 1 : 2 * r;  // the ring's border only
                for (int dx = -r; dx <= r; dx += std::max(1, step))
                {
                    const int xx = x + dx;
                    if (xx < 0 || xx >= m_nx)
                    {
                        continue;
                    }
                    const auto& bucket = m_buckets[static_cast<std::size_t>(yy) * m_nx + xx];
                    seen += bucket.size();
                    for (const int id : bucket)
                    {
                        fn(id);
                    }
                }
            }
            // every node in later rings is at least r * cell away
            if (enough(static_cast<double>(r) * m_cell))
            {
                return;
            }
        }
    }

private:
    int bx(double x) const { return std::clamp(static_cast<int>(std::floor((x - m_x0) / m_cell)), 0, m_nx - 1); }
    int by(double y) const { return std::clamp(static_cast<int>(std::floor((y - m_y0) / m_cell)), 0, m_ny - 1); }
    double m_cell, m_x0, m_y0;
    int m_nx, m_ny;
    std::size_t m_count{0};
    std::vector<std::vector<int>> m_buckets;
};

/** Bucket size: about two nodes' spacing over the free space, at most the longest link. */
double bucketSize(const FreeSpaceSampler& sampler, const RoadmapParams& p, std::size_t nodes)
{
    const double area = std::max(1e-6, sampler.area());
    // and never so small that the grid of buckets gets huge
    const double side = std::sqrt(sampler.boundsArea());
    return std::clamp(2.0 * std::sqrt(area / std::max<std::size_t>(1, nodes)), std::max(0.05, side / 1000),
                      std::max(0.05, mm2m(p.max_connection_mm)));
}

/** Tries to join node i to its K nearest among the nodes in the grid. */
void connectNode(Roadmap& rm, int i, const NodeGrid& grid, const ValidityChecker& checker,
                 const RoadmapParams& p, RoadmapStats& stats, std::vector<std::pair<double, int>>& scratch)
{
    const double maxD2 = std::pow(mm2m(p.max_connection_mm), 2);
    const double minD2 = std::pow(mm2m(p.min_connection_mm), 2);
    const auto& a = rm.nodes[static_cast<std::size_t>(i)];
    const auto k0 = static_cast<std::size_t>(p.k_neighbours);
    scratch.clear();
    grid.forNear(
        a, mm2m(p.max_connection_mm),
        [&](int j) {
            if (j == i)
            {
                return;
            }
            const auto& b = rm.nodes[static_cast<std::size_t>(j)];
            const double d2 = (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
            if (d2 <= maxD2 && d2 >= minD2)
            {
                scratch.emplace_back(d2, j);
            }
        },
        [&](double nextRing) {
            if (scratch.size() < k0)
            {
                return false;
            }
            std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k0 - 1), scratch.end());
            return scratch[k0 - 1].first <= nextRing * nextRing;
        });
    const std::size_t k = std::min<std::size_t>(scratch.size(), static_cast<std::size_t>(p.k_neighbours));
    std::partial_sort(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k), scratch.end());
    // the cap counts checked links; lazily, candidates may be blocked, so they are not capped
    const auto cap = p.lazy_checks ? std::numeric_limits<std::size_t>::max()
                                   : static_cast<std::size_t>(p.max_connections);
    for (std::size_t n = 0; n < k && rm.degree(i) < cap; ++n)
    {
        const int j = scratch[n].second;
        if (rm.degree(j) >= cap || rm.connected(i, j))
        {
            continue;
        }
        if (p.lazy_checks)
        {
            rm.addEdge(i, j, Roadmap::Link::Unchecked);
            continue;
        }
        ++stats.connection_checks;
        if (checker.segmentFree(a, rm.nodes[static_cast<std::size_t>(j)]))
        {
            rm.addEdge(i, j);
        }
    }
}

}  // namespace

void growRoadmap(Roadmap& rm, const ValidityChecker& checker, const FreeSpaceSampler& sampler,
                 const RoadmapParams& p, std::mt19937_64& rng, int count, RoadmapStats& stats)
{
    std::vector<std::pair<double, int>> scratch;
    NodeGrid grid(bucketSize(sampler, p, rm.nodes.size() + static_cast<std::size_t>(count)),
                  sampler.frame());
    for (std::size_t i = 0; i < rm.nodes.size(); ++i)
    {
        grid.insert(static_cast<int>(i), rm.nodes[i]);
    }
    for (int k = 0; k < count && !sampler.empty(); ++k)
    {
        const int i = rm.addNode(sampler.sample(rng), NodeKind::Random);
        connectNode(rm, i, grid, checker, p, stats, scratch);
        grid.insert(i, rm.nodes[static_cast<std::size_t>(i)]);
    }
}

Roadmap buildRoadmap(const ValidityChecker& checker, const FreeSpaceSampler& sampler,
                     const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                     const std::vector<Passage>& passages, const map::CellFrame& bounds,
                     const RoadmapParams& p, RoadmapStats& stats)
{
    std::mt19937_64 rng(p.seed);
    Roadmap rm;
    rm.addNode(start, NodeKind::Start);
    rm.addNode(goal, NodeKind::Goal);

    // Generation order: passages and grid first (they are the map's structure), then random.
    std::vector<int> order = {0, 1};
    std::vector<std::pair<int, int>> chains;
    for (const auto& passage : passages)
    {
        int previous = -1;
        for (const auto& q : passage.nodes)
        {
            const int k = rm.addNode(q, NodeKind::Passage);
            if (previous >= 0)
            {
                chains.emplace_back(previous, k);
            }
            previous = k;
        }
    }
    if (p.grid_step_mm > 0)
    {
        const double step = mm2m(p.grid_step_mm);
        const double x1 = bounds.x0 + bounds.nx * bounds.res, y1 = bounds.y0 + bounds.ny * bounds.res;
        for (double y = bounds.y0 + 0.5 * step; y < y1; y += step)
        {
            for (double x = bounds.x0 + 0.5 * step; x < x1; x += step)
            {
                if (checker.pointFree({x, y}))
                {
                    rm.addNode({x, y}, NodeKind::Grid);
                }
            }
        }
    }
    const int randomCount = p.nodes - 2;
    const int inWindow = p.window_enabled
                             ? static_cast<int>(std::lround(randomCount * p.window_percent / 100.0))
                             : 0;
    if (!sampler.empty())
    {
        // the window: uniform over the rotated box, free points only
        std::uniform_real_distribution<double> u(-0.5, 0.5);
        const double c = std::cos(DEG2RAD(p.window_angle_deg)), s = std::sin(DEG2RAD(p.window_angle_deg));
        int placed = 0;
        for (std::size_t attempt = 0; placed < inWindow && attempt < 100u * static_cast<std::size_t>(inWindow); ++attempt)
        {
                const double lx = u(rng) * mm2m(p.window_width_mm), ly = u(rng) * mm2m(p.window_height_mm);
            const mrpt::math::TPoint2D q(mm2m(p.window_x_mm) + c * lx - s * ly,
                                         mm2m(p.window_y_mm) + s * lx + c * ly);
            if (checker.pointFree(q))
            {
                rm.addNode(q, NodeKind::Window);
                ++placed;
            }
        }
        for (int k = placed; k < randomCount; ++k)
        {
                rm.addNode(sampler.sample(rng), NodeKind::Random);
        }
    }

    for (const auto& [a, b] : chains)
    {
        if (p.lazy_checks)
        {
            rm.addEdge(a, b, Roadmap::Link::Unchecked);
            continue;
        }
        ++stats.connection_checks;
        if (checker.segmentFree(rm.nodes[static_cast<std::size_t>(a)], rm.nodes[static_cast<std::size_t>(b)]))
        {
            rm.addEdge(a, b);
        }
    }
    std::vector<std::pair<double, int>> scratch;
    const int n = static_cast<int>(rm.nodes.size());
    NodeGrid grid(bucketSize(sampler, p, static_cast<std::size_t>(n)), sampler.frame());
    if (p.method == ConnectionMethod::PreGeneration)
    {
        for (int i = 0; i < n; ++i)
        {
            grid.insert(i, rm.nodes[static_cast<std::size_t>(i)]);
        }
    }
    for (int i = 0; i < n; ++i)
    {
        connectNode(rm, i, grid, checker, p, stats, scratch);
        if (p.method == ConnectionMethod::PointByPoint)
        {
            grid.insert(i, rm.nodes[static_cast<std::size_t>(i)]);  // later nodes see it
        }
    }
    return rm;
}

}  // namespace marco::planner
