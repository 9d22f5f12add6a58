// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/map/World.h>
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <algorithm>

namespace marco::map
{
std::string codeText(ObjectCode code)
{
    switch (code)
    {
        case ObjectCode::Outline:
            return "001";
        case ObjectCode::Fixed:
            return "002";
        case ObjectCode::Movable:
            return "003";
    }
    return "???";
}

std::string codeDescription(ObjectCode code)
{
    switch (code)
    {
        case ObjectCode::Outline:
            return "room outline";
        case ObjectCode::Fixed:
            return "fixed object";
        case ObjectCode::Movable:
            return "movable object";
    }
    return "unknown";
}

std::string formatName(MapFormat f)
{
    switch (f)
    {
        case MapFormat::Thesis:
            return "thesis world (.map + objects/*.dat)";
        case MapFormat::Aria:
            return "ARIA/MobileSim 2D-Map";
        case MapFormat::MrptGridmap:
            return "MRPT gridmap";
        case MapFormat::RosYaml:
            return "ROS map_server YAML";
        case MapFormat::Image:
            return "image";
    }
    return "unknown";
}

std::string formatKey(MapFormat f)
{
    switch (f)
    {
        case MapFormat::Thesis:
            return "thesis";
        case MapFormat::Aria:
            return "aria";
        case MapFormat::MrptGridmap:
            return "gridmap";
        case MapFormat::RosYaml:
            return "ros";
        case MapFormat::Image:
            return "image";
    }
    return "unknown";
}

Polygon MapObject::worldPolygon() const
{
    Polygon out;
    out.reserve(shape.size());
    for (const auto& p : shape)
    {
        out.push_back(pose.composePoint(p));
    }
    return out;
}

void Bounds::extend(const mrpt::math::TPoint2D& p)
{
    if (!valid)
    {
        xmin = xmax = p.x;
        ymin = ymax = p.y;
        valid = true;
        return;
    }
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
}

void Bounds::merge(const Bounds& b)
{
    if (b.valid)
    {
        extend(mrpt::math::TPoint2D{b.xmin, b.ymin});
        extend(mrpt::math::TPoint2D{b.xmax, b.ymax});
    }
}

std::size_t World::countObjects(ObjectCode code) const
{
    if (code == ObjectCode::Outline)
    {
        return outline ? 1 : 0;
    }
    return static_cast<std::size_t>(std::count_if(
        objects.begin(), objects.end(), [code](const auto& o) { return o.code == code; }));
}

Bounds World::bounds(bool include_raster) const
{
    Bounds b;
    if (outline)
    {
        for (const auto& p : outline->worldPolygon())
        {
            b.extend(p);
        }
    }
    for (const auto& o : objects)
    {
        for (const auto& p : o.worldPolygon())
        {
            b.extend(p);
        }
    }
    for (const auto& s : segments)
    {
        b.extend(s.a);
        b.extend(s.b);
    }
    for (const auto& p : points)
    {
        b.extend(p);
    }
    if (start)
    {
        b.extend(start->translation());
    }
    for (const auto& g : goals)
    {
        b.extend(g.pose.translation());
    }
    if (raster && include_raster)
    {
        b.extend(mrpt::math::TPoint2D{raster->getXMin(), raster->getYMin()});
        b.extend(mrpt::math::TPoint2D{raster->getXMax(), raster->getYMax()});
    }
    return b;
}

bool World::hasGeometry() const
{
    return outline || !objects.empty() || !segments.empty() || !points.empty() || raster;
}

MapObject rectangleObject(std::string name, ObjectCode code, double x, double y, double w, double h,
                          double phi)
{
    MapObject o;
    o.name = std::move(name);
    o.code = code;
    if (code == ObjectCode::Outline)
    {
        o.shape = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
        return o;
    }
    o.shape = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    o.pose = mrpt::math::TPose2D(x, y, phi);
    return o;
}

std::optional<NamedGoal> findGoal(const World& w, std::string_view name)
{
    for (const auto& g : w.goals)
    {
        if (g.name == name)
        {
            return g;
        }
    }
    return std::nullopt;
}

std::string unknownGoalMessage(const World& w, std::string_view name)
{
    std::string m = "the map has no goal " + core::quoteForMessage(name, 80);
    std::string names;
    std::size_t listed = 0, named = 0;
    for (const auto& g : w.goals)
    {
        if (g.name.empty())
        {
            continue;
        }
        if (++named <= 20)  // a long list would drown the message
        {
            names += (listed++ ? ", " : "") + core::quoteForMessage(g.name, 80);
        }
    }
    if (named > listed)
    {
        names += " and " + std::to_string(named - listed) + " more";
    }
    return m + (names.empty() ? "; it has no named goals" : "; its goals are " + names);
}

}  // namespace marco::map
