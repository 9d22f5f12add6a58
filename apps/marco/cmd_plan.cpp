// SPDX-License-Identifier: BSD-3-Clause
// marco plan WORLD --goal X,Y [--start X,Y] [--config FILE.ini] [--seed N] [--json OUT]
//            [--image OUT.png]            exit 0 path found, 3 no path, 2 bad input
#include "Cli.h"
#include "MapOptions.h"
#include "TerminalProgress.h"

#include <marco/core/IniFile.h>
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/mission/MissionSpec.h>
#include <marco/planner/Planner.h>
#include <marco/render/PlanImage.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

namespace marco::cli
{
namespace
{
nlohmann::ordered_json pointsJson(const planner::Path& p)
{
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& q : p)
    {
        a.push_back({m2mm(q.x), m2mm(q.y)});
    }
    return a;
}

nlohmann::ordered_json planJson(const planner::PlanResult& r)
{
    nlohmann::ordered_json j;
    j["found"] = r.found();
    j["status"] = planner::statusKey(r.status);
    j["message"] = r.message;
    j["start"] = {m2mm(r.start.x), m2mm(r.start.y)};
    j["goal"] = {m2mm(r.goal.x), m2mm(r.goal.y)};
    j["safety_radius_mm"] = m2mm(r.safety_radius);
    nlohmann::ordered_json edges = nlohmann::ordered_json::array();
    for (const auto& [a, b] : r.roadmap.edges)
    {
        edges.push_back({a, b});
    }
    j["roadmap"] = {{"nodes", pointsJson(r.roadmap.nodes)}, {"edges", edges}};
    j["path"] = {{"search", pointsJson(r.search_path)},
                 {"pruned", pointsJson(r.pruned_path)},
                 {"smoothed", pointsJson(r.smoothed_path)}};
    j["length_mm"] = {{"search", m2mm(r.search_length)},
                      {"pruned", m2mm(r.pruned_length)},
                      {"smoothed", m2mm(r.smoothed_length)}};
    j["time_ms"] = {{"prepare", r.time_ms.prepare}, {"roadmap", r.time_ms.roadmap},
                    {"search", r.time_ms.search},   {"prune", r.time_ms.prune},
                    {"smooth", r.time_ms.smooth},   {"total", r.time_ms.total}};
    nlohmann::ordered_json cps = nlohmann::ordered_json::array();
    for (const auto& c : r.control_points)
    {
        cps.push_back({m2mm(c.x), m2mm(c.y), RAD2DEG(c.phi)});
    }
    j["control_points"] = cps;
    j["connection_checks"] = r.connection_checks;
    j["link_checks"] = r.link_checks;
    j["smoothing_repairs"] = r.smoothing_repairs;
    j["warnings"] = r.warnings;
    j["notes"] = r.notes;
    return j;
}
}  // namespace

int plan(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Plans a collision-free, smooth path: a probabilistic roadmap, a graph "
                "search, redundant-node pruning and smoothing checked against the map. "
                "Exit 0 when a path is found, 3 when there is none, 2 for bad input.",
                ' ', MARCO_VERSION);
            TCLAP::UnlabeledValueArg<std::string> file("WORLD", "Map file (any supported format)",
                                                       true, "", "WORLD", cmd);
            TCLAP::ValueArg<std::string> goal(
                "", "goal", "Goal: X,Y in mm, or the name of one of the map's goals", true, "",
                "X,Y|NAME", cmd);
            TCLAP::ValueArg<std::string> start("", "start",
                                               "Start position, mm (default: the map's start pose)",
                                               false, "", "X,Y", cmd);
            TCLAP::ValueArg<std::uint64_t> seed(
                "", "seed", "Random seed of the roadmap (default 1)", false, 1, "N", cmd);
            TCLAP::ValueArg<std::string> json("", "json",
                                              "Write the plan as JSON (mm) to OUT ('-': "
                                              "standard output; default: not written)",
                                              false, "", "OUT", cmd);
            TCLAP::ValueArg<std::string> image("", "image",
                                               "Draw map, roadmap and paths to OUT.png "
                                               "(default: not drawn)",
                                               false, "", "OUT.png", cmd);
            TCLAP::SwitchArg quiet("q", "quiet", "No progress while the map is prepared", cmd);
            MapOptions options(
                cmd, /*with_resolution=*/true,
                "INI file: [planner], [robot], [roadmap], [search], [smoothing] (see "
                "config/planner.ini), and [raster]",
                planner::PlannerParams::sections());
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            if (image.isSet())
            {
                checkImageOutput(image.getValue(), "--image", {file.getValue()});
            }
            options.resolve(inv);
            planner::PlannerParams params;
            if (!options.configPath().empty())
            {
                for (const auto& w :
                     params.load(core::IniFile(options.configPath()).cfg(), options.configPath()))
                {
                    inv.err << w.str() << "\n";
                }
            }
            if (seed.isSet())
            {
                params.roadmap.seed = seed.getValue();
            }
            const map::World w = loadWorld(file.getValue(), options, inv);
            const auto goalPoint = parseGoal(goal.getValue(), w, "--goal").pose.translation();
            mrpt::math::TPoint2D startPoint;
            if (start.isSet())
            {
                startPoint = parsePointMm(start.getValue(), "--start");
            }
            else if (w.start)
            {
                startPoint = w.start->translation();
            }
            else
            {
                throw core::InputError(file.getValue(), 0,
                                       "the map has no start pose: give --start X,Y");
            }

            // the planner's budget before any cell is made (the raster alone can be large)
            const map::CellFrame cells = map::rasterFrame(w, options.rasterParams());
            planner::requireWithinBudget(cells.nx, cells.ny, cells.res, params.planner);
            const map::Raster raster = map::rasterize(w, options.rasterParams());
            for (const auto& [flag, p] : {std::pair{"--start", startPoint}, {"--goal", goalPoint}})
            {
                if (const std::string off = mission::offTheMap(raster, p); !off.empty())
                {
                    throw core::InputError(
                        "", 0, std::string(flag) + " " + off);  // bad input, not "no path"
                }
            }
            planner::Planner planner(
                std::make_shared<mrpt::maps::COccupancyGridMap2D>(raster.grid));
            planner::PlanResult r;
            {
                auto progress = TerminalProgress::forStderr(quiet.getValue());
                r = planner.plan(startPoint, goalPoint, params, progress.sink());
            }

            if (json.isSet())
            {
                const std::string text = planJson(r).dump(1) + "\n";
                if (json.getValue() == "-")
                {
                    inv.out << text;
                }
                else
                {
                    core::writeFile(json.getValue(), text);
                }
            }
            if (image.isSet())
            {
                render::MapCanvas canvas(raster);
                canvas.drawForbidden(w);
                render::drawPlan(
                    canvas, r,
                    start.isSet() || !w.start ? std::nullopt : std::optional<double>(w.start->phi));
                canvas.save(image.getValue());
            }
            if (json.getValue() != "-")
            {
                auto& o = inv.out;
                o << planner::statusKey(r.status) << ": " << r.message << "\n";
                for (const auto& wmsg : r.warnings)
                {
                    o << "warning: " << wmsg << "\n";
                }
                for (const auto& note : r.notes)
                {
                    o << "note: " << note << "\n";
                }
                if (r.found())
                {
                    o << "length: search " << core::formatNumber(m2mm(r.search_length), 0)
                      << " mm, pruned " << core::formatNumber(m2mm(r.pruned_length), 0)
                      << " mm, smoothed " << core::formatNumber(m2mm(r.smoothed_length), 0)
                      << " mm\n";
                }
                o << "roadmap: " << r.roadmap.nodes.size() << " nodes, " << r.roadmap.edges.size()
                  << " links (" << r.link_checks << " checked); " << r.connection_checks
                  << " connection checks in all\n";
                o << "time: prepare " << core::formatNumber(r.time_ms.prepare, 2)
                  << (r.time_ms.prepare_cached ? " ms (cached), total " : " ms, total ")
                  << core::formatNumber(r.time_ms.total, 2) << " ms (roadmap "
                  << core::formatNumber(r.time_ms.roadmap, 2) << ", search "
                  << core::formatNumber(r.time_ms.search, 2) << ", prune "
                  << core::formatNumber(r.time_ms.prune, 2) << ", smooth "
                  << core::formatNumber(r.time_ms.smooth, 2) << ")\n";
            }
            return r.found() ? kOk : kNoPath;
        });
}

}  // namespace marco::cli
