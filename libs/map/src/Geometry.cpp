// SPDX-License-Identifier: BSD-3-Clause
// The only translation unit that includes Boost.Geometry (it is heavy to compile).
#include <marco/map/Geometry.h>

// GCC 12 inlines Boost.Geometry's envelope of a multi-polygon and warns that the box it grows may
// be read uninitialized. It is not: the box is read only after a flag says the first polygon's
// envelope has set it. The warning points into Boost's headers, so it is off for them alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/index/rtree.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <cmath>
#include <numeric>
#include <vector>

namespace marco::map
{
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
namespace
{
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;  // clockwise, closed
using BMulti = bg::model::multi_polygon<BPolygon>;
using BBox = bg::model::box<BPoint>;

BPolygon toBoost(const Polygon& p)
{
    BPolygon out;
    for (const auto& q : p)
    {
        bg::append(out.outer(), BPoint(q.x, q.y));
    }
    bg::correct(out);  // closes the ring and fixes the winding
    return out;
}

bool usable(const BPolygon& p)
{
    return p.outer().size() >= 4 && bg::is_valid(p);
}

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i)
{
    while (parent[i] != i)
    {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

/** The union of the polygons at `members`, merged pairwise in a balanced tree (each union
 *  costs about the size of its inputs, so the whole is n log n, not n²). */
BMulti cascadedUnion(const std::vector<BPolygon>& polys, const std::vector<std::size_t>& members)
{
    std::vector<BMulti> level;
    level.reserve(members.size());
    for (const std::size_t i : members)
    {
        level.push_back(BMulti{polys[i]});
    }
    while (level.size() > 1)
    {
        std::vector<BMulti> next;
        next.reserve((level.size() + 1) / 2);
        for (std::size_t i = 0; i + 1 < level.size(); i += 2)
        {
            BMulti merged;
            bg::union_(level[i], level[i + 1], merged);
            next.push_back(std::move(merged));
        }
        if (level.size() % 2 == 1)
        {
            next.push_back(std::move(level.back()));
        }
        level = std::move(next);
    }
    return level.empty() ? BMulti{} : std::move(level.front());
}

/** The union of all obstacles. Objects of a building are mostly apart: overlapping ones are
 *  grouped first (an R-tree of their boxes finds the candidates), each group is merged on its
 *  own, and the groups, disjoint, are simply collected. Unioning one object at a time into a
 *  growing result cost the square of the object count (10,000 objects: 53 s). */
BMulti unionOfObstacles(const std::vector<BPolygon>& polys)
{
    const std::size_t n = polys.size();
    std::vector<std::pair<BBox, std::size_t>> boxes;
    boxes.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        boxes.emplace_back(bg::return_envelope<BBox>(polys[i]), i);
    }
    const bgi::rtree<std::pair<BBox, std::size_t>, bgi::rstar<16>> tree(boxes.begin(), boxes.end());
    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    std::vector<std::pair<BBox, std::size_t>> hits;
    for (std::size_t i = 0; i < n; ++i)
    {
        hits.clear();
        tree.query(bgi::intersects(boxes[i].first), std::back_inserter(hits));
        for (const auto& [box, j] : hits)
        {
            if (j > i && findRoot(parent, i) != findRoot(parent, j) &&
                bg::intersects(polys[i], polys[j]))
            {
                parent[findRoot(parent, j)] = findRoot(parent, i);
            }
        }
    }
    std::vector<std::vector<std::size_t>> groups(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        groups[findRoot(parent, i)].push_back(i);
    }
    BMulti all;
    for (const auto& g : groups)
    {
        if (g.size() == 1)
        {
            all.push_back(polys[g.front()]);
        }
        else if (!g.empty())
        {
            for (auto& p : cascadedUnion(polys, g))
            {
                all.push_back(std::move(p));
            }
        }
    }
    return all;
}
}  // namespace

double signedArea(const Polygon& p)
{
    double a = 0;
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto& u = p[i];
        const auto& v = p[(i + 1) % n];
        a += u.x * v.y - v.x * u.y;
    }
    return 0.5 * a;
}

double perimeter(const Polygon& p)
{
    double l = 0;
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        l += (p[(i + 1) % n] - p[i]).norm();
    }
    return l;
}

bool selfIntersects(const Polygon& p)
{
    if (p.size() < 3)
    {
        return false;
    }
    BPolygon b;
    for (const auto& q : p)
    {
        bg::append(b.outer(), BPoint(q.x, q.y));
    }
    bg::correct(b);
    return bg::intersects(b);
}

FreeArea exactFreeArea(const World& world, const Bounds& region)
{
    FreeArea result;
    BPolygon space;
    if (world.outline)
    {
        space = toBoost(world.outline->worldPolygon());
    }
    else
    {
        result.bounded = false;
        space = toBoost({{region.xmin, region.ymin},
                         {region.xmax, region.ymin},
                         {region.xmax, region.ymax},
                         {region.xmin, region.ymax}});
    }
    if (!usable(space))
    {
        result.exact = false;
        return result;
    }
    std::vector<BPolygon> polys;
    polys.reserve(world.objects.size());
    for (const auto& o : world.objects)
    {
        if (std::abs(signedArea(o.shape)) < 1e-12)
        {
            continue;  // encloses nothing
        }
        polys.push_back(toBoost(o.worldPolygon()));
        if (!usable(polys.back()))
        {
            result.exact = false;
            return result;
        }
    }
    BMulti free;
    bg::difference(space, unionOfObstacles(polys), free);
    result.m2 = bg::area(free);
    return result;
}

}  // namespace marco::map
