// SPDX-License-Identifier: BSD-3-Clause
// marco map info FILE [--json]: what a map holds.
#include "Cli.h"
#include "MapOptions.h"

#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/map/Geometry.h>
#include <marco/map/Rasterizer.h>

#include <iostream>
#include <nlohmann/json.hpp>

namespace marco::cli
{
namespace
{
nlohmann::ordered_json poseJson(const mrpt::math::TPose2D& p)
{
    return {m2mm(p.x), m2mm(p.y), RAD2DEG(p.phi)};
}

std::string mm(double metres)
{
    return core::formatNumber(m2mm(metres), 1);
}
}  // namespace

int mapInfo(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Shows what a map holds: objects by code, bounds, free area (inside the "
                "outline and outside every object, movable ones included), start pose "
                "and goals.",
                ' ', MARCO_VERSION);
            TCLAP::UnlabeledValueArg<std::string> file("FILE", "Map file (any supported format)",
                                                       true, "", "FILE", cmd);
            TCLAP::SwitchArg json("", "json", "Print JSON instead of text", cmd);
            MapOptions options(cmd, /*with_resolution=*/true);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            options.resolve(inv);
            const map::World w = loadWorld(file.getValue(), options, inv);

            // Polygon maps: exact geometry. Grid maps, self-crossing polygons and empty maps: the
            // rasterised grid (an empty map is the rasteriser's blank square, all free).
            map::Bounds bounds = w.bounds();
            map::FreeArea area;
            std::string method = "polygons";
            if (!w.raster && w.hasGeometry())
            {
                area = map::exactFreeArea(w, bounds);
            }
            if (w.raster || !w.hasGeometry() || !area.exact)
            {
                const map::Raster raster = map::rasterize(w, options.rasterParams());
                method = "grid";
                area.m2 = raster.freeArea();
                area.bounded = w.outline.has_value() || w.raster != nullptr;
                if (!w.hasGeometry())
                {
                    const auto& g = raster.grid;
                    bounds = map::Bounds{g.getXMin(), g.getYMin(), g.getXMax(), g.getYMax(), true};
                }
            }

            if (json.getValue())
            {
                nlohmann::ordered_json j;
                j["file"] = file.getValue();
                j["format"] = map::formatKey(w.format);
                j["objects"] = {{"001", w.countObjects(map::ObjectCode::Outline)},
                                {"002", w.countObjects(map::ObjectCode::Fixed)},
                                {"003", w.countObjects(map::ObjectCode::Movable)}};
                j["segments"] = w.segments.size();
                j["points"] = w.points.size();
                j["bounds_mm"] = {m2mm(bounds.xmin), m2mm(bounds.ymin), m2mm(bounds.xmax),
                                  m2mm(bounds.ymax)};
                j["free_area_m2"] = area.m2;
                j["free_area_method"] = method;
                j["free_area_bounded"] = area.bounded;
                j["start"] = w.start ? poseJson(*w.start) : nlohmann::ordered_json();
                j["goals"] = nlohmann::ordered_json::array();
                for (const auto& g : w.goals)
                {
                    j["goals"].push_back({{"name", g.name},
                                          {"pose", poseJson(g.pose)},
                                          {"has_heading", g.has_heading}});
                }
                if (w.raster)
                {
                    j["grid"] = {{"resolution_mm", m2mm(w.raster->getResolution())},
                                 {"size", {w.raster->getSizeX(), w.raster->getSizeY()}}};
                }
                inv.out << j.dump(2) << "\n";
                return kOk;
            }

            auto& o = inv.out;
            o << file.getValue() << ": " << map::formatName(w.format) << "\n";
            o << "objects: " << w.countObjects(map::ObjectCode::Outline) << " room outline (001), "
              << w.countObjects(map::ObjectCode::Fixed) << " fixed (002), "
              << w.countObjects(map::ObjectCode::Movable) << " movable (003)\n";
            if (!w.segments.empty() || !w.points.empty())
            {
                o << "lines: " << w.segments.size() << ", points: " << w.points.size() << "\n";
            }
            if (w.raster)
            {
                o << "grid: " << w.raster->getSizeX() << " x " << w.raster->getSizeY()
                  << " cells of " << core::formatNumber(m2mm(w.raster->getResolution()), 2)
                  << " mm\n";
            }
            o << "bounds: x " << mm(bounds.xmin) << " to " << mm(bounds.xmax) << " mm, y "
              << mm(bounds.ymin) << " to " << mm(bounds.ymax) << " mm ("
              << core::formatNumber(bounds.width(), 2) << " x "
              << core::formatNumber(bounds.height(), 2) << " m)\n";
            o << "free area: " << core::formatNumber(area.m2, 3) << " m2"
              << (method == "grid" ? " (counted on the grid)" : " (exact)")
              << (area.bounded ? "" : ", no room outline: measured over the bounds") << "\n";
            if (w.start)
            {
                o << "start: x " << mm(w.start->x) << " mm, y " << mm(w.start->y) << " mm, heading "
                  << core::formatNumber(RAD2DEG(w.start->phi), 1) << " deg\n";
            }
            else
            {
                o << "start: none\n";
            }
            o << "goals: " << (w.goals.empty() ? "none" : std::to_string(w.goals.size())) << "\n";
            for (const auto& g : w.goals)
            {
                o << "  " << (g.name.empty() ? "(unnamed)" : g.name) << ": x " << mm(g.pose.x)
                  << " mm, y " << mm(g.pose.y) << " mm";
                if (g.has_heading)
                {
                    o << ", heading " << core::formatNumber(RAD2DEG(g.pose.phi), 1) << " deg";
                }
                o << "\n";
            }
            return kOk;
        });
}

}  // namespace marco::cli
