// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/Units.h>
#include <marco/planner/Roadmap.h>

#include <algorithm>
#include <cmath>

namespace marco::planner
{
int Roadmap::addNode(const mrpt::math::TPoint2D& p, NodeKind kind)
{
    nodes.push_back(p);
    kinds.push_back(kind);
    neighbours.emplace_back();
    return static_cast<int>(nodes.size()) - 1;
}

void Roadmap::addEdge(int i, int j)
{
    edges.emplace_back(std::min(i, j), std::max(i, j));
    neighbours[static_cast<std::size_t>(i)].push_back(j);
    neighbours[static_cast<std::size_t>(j)].push_back(i);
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
/** Tries to join node i to its K nearest among candidates [0, limit). */
void connectNode(Roadmap& rm, int i, int limit, const ValidityChecker& checker,
                 const RoadmapParams& p, RoadmapStats& stats, std::vector<std::pair<double, int>>& scratch)
{
    const double maxD2 = std::pow(mm2m(p.max_connection_mm), 2);
    const double minD2 = std::pow(mm2m(p.min_connection_mm), 2);
    const auto& a = rm.nodes[static_cast<std::size_t>(i)];
    scratch.clear();
    for (int j = 0; j < limit; ++j)
    {
        if (j == i)
        {
            continue;
        }
        const auto& b = rm.nodes[static_cast<std::size_t>(j)];
        const double d2 = (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
        if (d2 <= maxD2 && d2 >= minD2)
        {
            scratch.emplace_back(d2, j);
        }
    }
    const std::size_t k = std::min<std::size_t>(scratch.size(), static_cast<std::size_t>(p.k_neighbours));
    std::partial_sort(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k), scratch.end());
    const auto cap = static_cast<std::size_t>(p.max_connections);
    for (std::size_t n = 0; n < k && rm.degree(i) < cap; ++n)
    {
        const int j = scratch[n].second;
        if (rm.degree(j) >= cap || rm.connected(i, j))
        {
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
            ++stats.sample_attempts;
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
            ++stats.sample_attempts;
            rm.addNode(sampler.sample(rng), NodeKind::Random);
        }
    }

    for (const auto& [a, b] : chains)
    {
        ++stats.connection_checks;
        if (checker.segmentFree(rm.nodes[static_cast<std::size_t>(a)], rm.nodes[static_cast<std::size_t>(b)]))
        {
            rm.addEdge(a, b);
        }
    }
    std::vector<std::pair<double, int>> scratch;
    const int n = static_cast<int>(rm.nodes.size());
    for (int i = 0; i < n; ++i)
    {
        connectNode(rm, i, p.method == ConnectionMethod::PointByPoint ? i : n, checker, p, stats, scratch);
    }
    return rm;
}

}  // namespace marco::planner
