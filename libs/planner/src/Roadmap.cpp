// SPDX-License-Identifier: BSD-3-Clause
#include <marco/planner/Roadmap.h>
#include <mrpt/poses/CPose2D.h>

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
            if (!seen[static_cast<std::size_t>(n[k])] &&
                links[static_cast<std::size_t>(ne[k])] != Link::Blocked)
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
        l = checker.segmentFree(nodes[static_cast<std::size_t>(i)],
                                nodes[static_cast<std::size_t>(j)])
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

const map::CellFrame& FreeSpaceSampler::frame() const
{
    return m_map.frame();
}

double FreeSpaceSampler::area() const
{
    return static_cast<double>(m_cells.size()) * m_map.frame().res * m_map.frame().res;
}

namespace
{
// A GCC and Clang extension (ISO C++ has no 128-bit integer); __extension__ says it is meant.
__extension__ using Uint128 = unsigned __int128;
}  // namespace

mrpt::math::TPoint2D FreeSpaceSampler::sample(std::mt19937_64& rng) const
{
    // (by hand rather than with the standard distributions, whose libstdc++ versions take a
    // long-double logarithm per number: this is the roadmap's inner loop)
    const auto pick =
        static_cast<std::size_t>((static_cast<Uint128>(rng()) * m_cells.size()) >> 64);
    const auto within = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };  // [0, 1)
    const std::int32_t k = m_cells[pick];
    const auto& f = m_map.frame();
    const int i = k % f.nx, j = k / f.nx;
    const double u = within();
    return {f.x0 + (i + u) * f.res, f.y0 + (j + within()) * f.res};
}

namespace
{
/** Nodes bucketed on a square grid over the map, built once for a set of nodes (one array,
 *  each bucket's ids ascending): nearest-neighbour queries look at rings of buckets around the
 *  point, nearest first, until the k-th candidate is nearer than the next ring. */
class NodeGrid
{
public:
    NodeGrid(double cell, const map::CellFrame& bounds,
             const std::vector<mrpt::math::TPoint2D>& nodes, int first_id)
        : m_cell(cell),
          m_x0(bounds.x0),
          m_y0(bounds.y0),
          m_nx(std::max(1, static_cast<int>(std::ceil(bounds.nx * bounds.res / cell)))),
          m_ny(std::max(1, static_cast<int>(std::ceil(bounds.ny * bounds.res / cell)))),
          m_start(static_cast<std::size_t>(m_nx) * static_cast<std::size_t>(m_ny) + 1, 0)
    {
        const int n = static_cast<int>(nodes.size());
        std::vector<std::int32_t> bucketOf(nodes.size(), 0);
        for (int id = first_id; id < n; ++id)
        {
            const auto& q = nodes[static_cast<std::size_t>(id)];
            bucketOf[static_cast<std::size_t>(id)] = by(q.y) * m_nx + bx(q.x);
            ++m_start[static_cast<std::size_t>(bucketOf[static_cast<std::size_t>(id)]) + 1];
        }
        for (std::size_t b = 1; b < m_start.size(); ++b)
        {
            m_start[b] += m_start[b - 1];
        }
        m_ids.resize(static_cast<std::size_t>(std::max(0, n - first_id)));
        std::vector<std::int32_t> fill(m_start.begin(), m_start.end() - 1);
        for (int id = first_id; id < n; ++id)
        {
            m_ids[static_cast<std::size_t>(
                fill[static_cast<std::size_t>(bucketOf[static_cast<std::size_t>(id)])]++)] = id;
        }
    }
    /** Calls fn(id) for the nodes within `radius` of p, ring by ring; stops after the ring at
     *  which enough(distance_of_next_ring) says the candidates so far suffice. */
    template <class Fn, class Enough>
    void forNear(const mrpt::math::TPoint2D& p, double radius, Fn&& fn, Enough&& enough) const
    {
        const int x = bx(p.x), y = by(p.y);
        const int rings =
            static_cast<int>(std::min<double>(std::ceil(radius / m_cell), std::max(m_nx, m_ny)));
        std::size_t seen = 0;
        for (int r = 0; r <= rings && seen < m_ids.size(); ++r)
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
                    const std::size_t b =
                        static_cast<std::size_t>(yy) * static_cast<std::size_t>(m_nx) +
                        static_cast<std::size_t>(xx);
                    seen += m_start[b + 1] - m_start[b];
                    for (std::int32_t k = m_start[b]; k < m_start[b + 1]; ++k)
                    {
                        fn(m_ids[static_cast<std::size_t>(k)]);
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
    // (truncation is the floor for the points inside; those outside are clamped anyway)
    int bx(double x) const
    {
        return std::clamp(static_cast<int>((x - m_x0) / m_cell), 0, m_nx - 1);
    }
    int by(double y) const
    {
        return std::clamp(static_cast<int>((y - m_y0) / m_cell), 0, m_ny - 1);
    }
    double m_cell, m_x0, m_y0;
    int m_nx, m_ny;
    std::vector<std::int32_t> m_start;  //!< bucket b holds m_ids[m_start[b] .. m_start[b + 1])
    std::vector<int> m_ids;
};

/** Bucket size: about two nodes' spacing over the free space, at most the longest link. */
double bucketSize(double free_area, const RoadmapParams& p, std::size_t nodes, double bounds_area)
{
    const double area = std::max(1e-6, free_area);
    // and never so small that the grid of buckets gets huge
    const double side = std::sqrt(bounds_area);
    return std::clamp(2.0 * std::sqrt(area / std::max<std::size_t>(1, nodes)),
                      std::max(0.05, side / 1000), std::max(0.05, p.max_connection));
}

/** Tries to join node i to its K nearest among the nodes of the grid that `visible` admits. */
template <class Visible>
void connectNode(Roadmap& rm, int i, const NodeGrid& grid, Visible&& visible,
                 const ValidityChecker& checker, const RoadmapParams& p, RoadmapStats& stats,
                 std::vector<std::pair<double, int>>& scratch)
{
    const double maxD2 = std::pow(p.max_connection, 2);
    const double minD2 = std::pow(p.min_connection, 2);
    const auto& a = rm.nodes[static_cast<std::size_t>(i)];
    const auto k0 = static_cast<std::size_t>(p.k_neighbours);
    scratch.clear();
    grid.forNear(
        a, p.max_connection,
        [&](int j)
        {
            if (j == i || !visible(j))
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
        [&](double nextRing)
        {
            // enough when K candidates are nearer than any node of the later rings
            const double ring2 = nextRing * nextRing;
            std::size_t nearer = 0;
            for (std::size_t c = 0; c < scratch.size() && nearer < k0; ++c)
            {
                nearer += scratch[c].first <= ring2;
            }
            return nearer >= k0;
        });
    const std::size_t k =
        std::min<std::size_t>(scratch.size(), static_cast<std::size_t>(p.k_neighbours));
    const auto kth = scratch.begin() + static_cast<std::ptrdiff_t>(k);
    if (k < scratch.size())
    {
        std::nth_element(scratch.begin(), kth, scratch.end());
    }
    std::sort(scratch.begin(), kth);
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

/** Adds candidate links between the given pairs, checked now. */
void addCheckedLinks(Roadmap& rm, const std::vector<std::pair<int, int>>& pairs,
                     const ValidityChecker& checker)
{
    for (const auto& [a, b] : pairs)
    {
        if (!rm.connected(a, b) && checker.segmentFree(rm.nodes[static_cast<std::size_t>(a)],
                                                       rm.nodes[static_cast<std::size_t>(b)]))
        {
            rm.addEdge(a, b);
        }
    }
}

/** Random nodes of the roadmap's free region. */
void addRandomNodes(Roadmap& rm, const FreeSpaceSampler& sampler, std::mt19937_64& rng, int count)
{
    for (int k = 0; k < count && !sampler.empty(); ++k)
    {
        rm.addNode(sampler.sample(rng), NodeKind::Random);
    }
}

}  // namespace

void growRoadmap(Roadmap& rm, const ValidityChecker& checker, const FreeSpaceSampler& sampler,
                 const RoadmapParams& p, std::mt19937_64& rng, int count, RoadmapStats& stats)
{
    const int old = static_cast<int>(rm.nodes.size());
    addRandomNodes(rm, sampler, rng, count);
    const NodeGrid grid(bucketSize(sampler.area(), p, rm.nodes.size(), sampler.boundsArea()),
                        sampler.frame(), rm.nodes, 0);
    std::vector<std::pair<double, int>> scratch;
    for (int i = old; i < static_cast<int>(rm.nodes.size()); ++i)
    {
        // point by point: each new node sees the old ones and the new ones before it
        connectNode(
            rm, i, grid, [i](int j) { return j < i; }, checker, p, stats, scratch);
    }
}

Roadmap buildBaseRoadmap(const ValidityChecker& checker, const std::vector<Passage>& passages,
                         const MedialAxis& axis, const map::CellFrame& bounds,
                         const RoadmapParams& p)
{
    Roadmap rm;
    rm.addNode({0, 0}, NodeKind::Start);  // placeholders: each query sets them
    rm.addNode({0, 0}, NodeKind::Goal);

    // passages, the medial axis and the grid: the map's structure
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
    const int axis0 = static_cast<int>(rm.nodes.size());
    for (const auto& q : axis.nodes)
    {
        rm.addNode(q, NodeKind::MedialAxis);
    }
    if (p.grid_step > 0)
    {
        const double step = p.grid_step;
        const double x1 = bounds.x0 + bounds.nx * bounds.res,
                     y1 = bounds.y0 + bounds.ny * bounds.res;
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
    // every link of the base is checked now, once per map: queries only check their own
    addCheckedLinks(rm, chains, checker);
    for (const auto& [a, b] : axis.links)
    {
        rm.addEdge(axis0 + a, axis0 + b);  // findMedialAxis checked them
    }
    RoadmapParams eager = p;
    eager.lazy_checks = false;
    RoadmapStats stats;
    const double area = bounds.nx * bounds.res * bounds.ny * bounds.res;
    const NodeGrid grid(bucketSize(area, p, rm.nodes.size(), area), bounds, rm.nodes, 2);
    std::vector<std::pair<double, int>> scratch;
    const bool pointByPoint = p.method == ConnectionMethod::PointByPoint;
    for (int i = 2; i < static_cast<int>(rm.nodes.size()); ++i)
    {
        connectNode(
            rm, i, grid, [&](int j) { return !pointByPoint || j < i; }, checker, eager, stats,
            scratch);
    }
    return rm;
}

Roadmap buildRoadmap(const ValidityChecker& checker, const FreeSpaceSampler& sampler,
                     const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                     const Roadmap& base, const RoadmapParams& p, RoadmapStats& stats)
{
    std::mt19937_64 rng(p.seed);
    Roadmap rm = base;
    rm.nodes[0] = start;
    rm.nodes[1] = goal;

    const int randomCount = p.nodes - 2;
    const int inWindow =
        p.window_enabled ? static_cast<int>(std::lround(randomCount * p.window_share)) : 0;
    const int first = static_cast<int>(rm.nodes.size());
    int placed = 0;
    if (!sampler.empty())
    {
        // the window: uniform over the rotated box, free points only
        std::uniform_real_distribution<double> u(-0.5, 0.5);
        // (from a TPose2D: the angle as given, its cosine and sine once)
        const mrpt::poses::CPose2D window(
            mrpt::math::TPose2D(p.window_x, p.window_y, p.window_angle));
        for (std::size_t attempt = 0;
             placed < inWindow && attempt < 100u * static_cast<std::size_t>(inWindow); ++attempt)
        {
            const double lx = u(rng) * p.window_width, ly = u(rng) * p.window_height;
            const mrpt::math::TPoint2D q = window + mrpt::math::TPoint2D(lx, ly);
            if (checker.pointFree(q))
            {
                rm.addNode(q, NodeKind::Window);
                ++placed;
            }
        }
    }
    addRandomNodes(rm, sampler, rng, randomCount - placed);

    // start, goal and the new nodes join the base and each other: point by point in the
    // order base, start, goal, new nodes; after pre-generation, each sees all
    const NodeGrid grid(bucketSize(sampler.area(), p, rm.nodes.size(), sampler.boundsArea()),
                        sampler.frame(), rm.nodes, 0);
    const auto rank = [first](int k) { return k < 2 ? first + k - 2 : (k < first ? k - 2 : k); };
    const bool pointByPoint = p.method == ConnectionMethod::PointByPoint;
    std::vector<std::pair<double, int>> scratch;
    for (int i = 0; i < static_cast<int>(rm.nodes.size()); i = (i == 1 ? first : i + 1))
    {
        connectNode(
            rm, i, grid, [&](int j) { return !pointByPoint || rank(j) < rank(i); }, checker, p,
            stats, scratch);
    }
    return rm;
}

}  // namespace marco::planner
