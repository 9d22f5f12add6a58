// SPDX-License-Identifier: BSD-3-Clause
// The only translation unit that includes Boost.Geometry (it is heavy to compile).
#include <marco/map/Geometry.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <cmath>

namespace marco::map
{
namespace bg = boost::geometry;
namespace
{
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;  // clockwise, closed
using BMulti = bg::model::multi_polygon<BPolygon>;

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
    BMulti obstacles;
    for (const auto& o : world.objects)
    {
        if (std::abs(signedArea(o.shape)) < 1e-12)
        {
            continue;  // encloses nothing
        }
        const BPolygon p = toBoost(o.worldPolygon());
        if (!usable(p))
        {
            result.exact = false;
            return result;
        }
        BMulti merged;
        bg::union_(obstacles, p, merged);
        obstacles = std::move(merged);
    }
    BMulti free;
    bg::difference(space, obstacles, free);
    result.m2 = bg::area(free);
    return result;
}

}  // namespace marco::map
