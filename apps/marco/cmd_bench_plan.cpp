// SPDX-License-Identifier: BSD-3-Clause
// marco bench plan: our planner against an any-angle shortest-path reference, OMPL's PRM
// (same validity checker and sample count) and MRPT's PlannerSimple2D, on the sample maps and
// MRPT's Malaga campus map.
#include "Cli.h"
#include "bench/Baselines.h"

#include <marco/core/IniFile.h>
#include <marco/core/Paths.h>
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/map/AriaFormat.h>
#include <marco/map/MapLoader.h>
#include <marco/map/Rasterizer.h>
#include <marco/planner/Planner.h>
#include <marco/planner/ShortestPath.h>
#include <marco/planner/SyntheticBuilding.h>

#include <malloc.h>
#include <tclap/CmdLine.h>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>

namespace marco::cli
{
namespace
{
using mrpt::math::TPoint2D;
using Clock = std::chrono::steady_clock;

struct Query
{
    TPoint2D start, goal;
};

struct BenchMap
{
    std::string name;
    std::shared_ptr<mrpt::maps::COccupancyGridMap2D> grid;
    std::vector<Query> queries;
    planner::PlannerParams params;
};

double median(std::vector<double> v)
{
    if (v.empty())
    {
        return 0;
    }
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

std::shared_ptr<mrpt::maps::COccupancyGridMap2D> gridOf(const map::World& w)
{
    return std::make_shared<mrpt::maps::COccupancyGridMap2D>(map::rasterize(w).grid);
}

std::shared_ptr<mrpt::maps::COccupancyGridMap2D> loadGrid(const std::string& path)
{
    core::Diagnostics warnings;
    return gridOf(map::loadMapOrThrow(path, {}, warnings));
}

/** Two 4 x 4 m rooms, a 150 mm wall at x = 4 m, a door `door` m wide centred at y = 2.6 m. */
map::World twoRooms(double door)
{
    auto box = [](double x, double y, double w, double h)
    {
        map::MapObject o;
        o.code = map::ObjectCode::Fixed;
        o.shape = {{0, 0}, {w, 0}, {w, h}, {0, h}};
        o.pose = mrpt::math::TPose2D(x, y, 0);
        return o;
    };
    map::World w;
    map::MapObject room;
    room.code = map::ObjectCode::Outline;
    room.shape = {{0, 0}, {8.15, 0}, {8.15, 4.0}, {0, 4.0}};
    w.outline = room;
    w.objects = {box(4.0, 0.0, 0.15, 2.6 - door / 2),
                 box(4.0, 2.6 + door / 2, 0.15, 4.0 - 2.6 - door / 2)};
    return w;
}

/** Far-apart query pairs drawn (seeded) from the largest free region of a large map. */
std::vector<Query> farQueries(const planner::CollisionMap& cm, int count, double min_distance)
{
    int best = -1;
    std::size_t bestSize = 0;
    for (int r = 0; r < cm.regionCount(); ++r)
    {
        if (cm.regionCells(r).size() > bestSize)
        {
            bestSize = cm.regionCells(r).size();
            best = r;
        }
    }
    std::vector<Query> out;
    if (best < 0)
    {
        return out;
    }
    const planner::FreeSpaceSampler sampler(cm, best);
    std::mt19937_64 rng(42);
    while (static_cast<int>(out.size()) < count)
    {
        const TPoint2D a = sampler.sample(rng), b = sampler.sample(rng);
        if ((a - b).norm() >= min_distance)
        {
            out.push_back({a, b});
        }
    }
    return out;
}

std::string pct(double length, double reference)
{
    if (!(reference > 0) || !(length > 0))
    {
        return "-";
    }
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << 100.0 * (length / reference - 1.0) << "%";
    return s.str();
}

std::string fixed(double v, int digits = 2)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

/** A field of /proc/self/status in MB (VmHWM: peak resident memory, VmRSS: now), or -1. */
double statusMb(const std::string& field)
{
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
    {
        if (line.rfind(field + ":", 0) == 0)
        {
            return std::stod(line.substr(field.size() + 1)) / 1024.0;
        }
    }
    return -1;
}

/** CPU time of the whole process (every thread), ms: on a busy machine, what the work cost. */
double cpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

/** Starts a new peak: freed memory back to the system, and the peak reset to what is resident
 *  now (Linux's clear_refs; false where it is not allowed). */
bool resetPeakMemory()
{
    malloc_trim(0);
    std::ofstream f("/proc/self/clear_refs");
    f << "5";
    f.flush();
    return static_cast<bool>(f);
}

/** The big-map figures, as `marco plan` runs at its default settings: load (or generate),
 *  rasterise, prepare, then queries between far-apart points, every path checked with the
 *  reference swept-area check. */
void bigMapFigures(std::ostream& o, int seeds)
{
    o << "\nbig maps at marco plan's default settings (cpu: the preparation's CPU time; peak: "
         "resident "
         "memory of load, raster and preparation; est: resident before preparing + the planner's "
         "estimate):\n";
    o << std::left << std::setw(12) << "map" << std::right << std::setw(10) << "cells"
      << std::setw(8) << "cell mm" << std::setw(10) << "prep ms" << std::setw(9) << "cpu ms"
      << std::setw(9) << "peak MB" << std::setw(8) << "est MB" << std::setw(10) << "query ms"
      << std::setw(10) << "length m" << std::setw(8) << "found" << std::setw(10) << "ref ok"
      << "\n";
    for (const std::string& name : std::vector<std::string>{"building", "malaga"})
    {
        const bool peakReset = resetPeakMemory();
        const auto t0 = Clock::now();
        map::World w;
        if (name == "building")
        {
            w = planner::syntheticBuilding();
        }
        else
        {
            core::Diagnostics warnings;
            w = map::loadMapOrThrow(
                std::string(MARCO_MRPT_DATASETS_DIR) + "/2006-MalagaCampus.gridmap.gz", {},
                warnings);
        }
        planner::Planner planner(
            std::make_shared<mrpt::maps::COccupancyGridMap2D>(map::rasterize(w).grid));
        w = map::World{};
        const double loadMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        const planner::PlannerParams params;
        double prepareMs = 0;
        const double rss = statusMb("VmRSS"), cpu0 = cpuMs();
        const planner::CollisionMap& cm = planner.prepared(params, &prepareMs);
        const double cpu = cpuMs() - cpu0;
        const double peak = statusMb("VmHWM");
        const double estimate =
            rss + planner::preparationBytes(cm.frame().nx, cm.frame().ny) / 1048576.0;
        const auto queries = farQueries(cm, 3, 20.0);
        std::vector<double> ms, lengths;
        int found = 0, referenceOk = 0, runs = 0;
        for (const Query& q : queries)
        {
            for (int s = 1; s <= seeds; ++s)
            {
                planner::PlannerParams p = params;
                p.roadmap.seed = static_cast<std::uint64_t>(s);
                const planner::PlanResult r = planner.plan(q.start, q.goal, p);
                ++runs;
                ms.push_back(r.time_ms.total);
                if (!r.found())
                {
                    continue;
                }
                ++found;
                lengths.push_back(r.smoothed_length);
                bool ok = true;
                for (std::size_t k = 1; k < r.smoothed_path.size() && ok; ++k)
                {
                    ok = cm.segmentFreeReference(r.smoothed_path[k - 1], r.smoothed_path[k]);
                }
                referenceOk += ok;
            }
        }
        o << std::left << std::setw(12) << name << std::right << std::setw(10)
          << (std::to_string(cm.frame().nx) + "x" + std::to_string(cm.frame().ny)) << std::setw(8)
          << fixed(m2mm(cm.frame().res), 0) << std::setw(10) << fixed(prepareMs, 1) << std::setw(9)
          << fixed(cpu, 1) << std::setw(9) << (peakReset ? fixed(peak, 0) : "-") << std::setw(8)
          << fixed(estimate, 0) << std::setw(10) << fixed(median(ms), 2) << std::setw(10)
          << fixed(median(lengths), 2) << std::setw(8)
          << (std::to_string(found) + "/" + std::to_string(runs)) << std::setw(10)
          << (std::to_string(referenceOk) + "/" + std::to_string(found)) << "   (load + raster "
          << fixed(loadMs, 0) << " ms)\n";
    }
}
}  // namespace

int benchPlan(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Benchmark: plans on the sample maps and on MRPT's Malaga campus map; "
                "success rate over seeds, time per phase, connection checks per "
                "second, and path length against an any-angle shortest-path "
                "reference; side by side with OMPL's PRM (same validity checker and "
                "sample count) and MRPT's PlannerSimple2D.",
                ' ', MARCO_VERSION);
            TCLAP::ValueArg<int> seeds("", "seeds", "Runs per query (default 20)", false, 20, "N",
                                       cmd);
            TCLAP::ValueArg<std::string> only(
                "", "maps",
                "Comma-separated subset of: office, corridor, "
                "table_legs, aria_lab, ros_two_rooms, door40, malaga, big",
                false, "", "LIST", cmd);
            TCLAP::ValueArg<std::string> mapsDir(
                "", "maps-dir", "Folder of the sample maps (default: the bundled ones)", false,
                core::dataPath("maps", "", MARCO_MAPS_DIR), "DIR", cmd);
            TCLAP::ValueArg<double> omplLimit("", "ompl-time-limit",
                                              "OMPL time limit per run, s (default 2)", false, 2.0,
                                              "S", cmd);
            TCLAP::ValueArg<int> checks("", "checks",
                                        "Segments for the connection-check rate (default 1000000)",
                                        false, 1000000, "N", cmd);
            TCLAP::ValueArg<std::string> config(
                "", "config", "Planner INI for our planner (see config/planner.ini)", false, "",
                "FILE.ini", cmd);
            TCLAP::ValueArg<std::string> writeBuilding(
                "", "write-building",
                "Write the generated building (the big map) as an ARIA "
                "map to FILE.map and stop",
                false, "", "FILE.map", cmd);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            if (writeBuilding.isSet())
            {
                core::writeFile(writeBuilding.getValue(),
                                map::ariaMapText(planner::syntheticBuilding()));
                return kOk;
            }
            if (seeds.getValue() < 1 || checks.getValue() < 1)
            {
                inv.err << inv.name << ": --seeds and --checks must be at least 1\n";
                return kBadInput;
            }
            auto wanted = [&](const std::string& name)
            {
                return only.getValue().empty() ||
                       ("," + only.getValue() + ",").find("," + name + ",") != std::string::npos;
            };
            const std::string dir = mapsDir.getValue();
            std::vector<BenchMap> maps;
            planner::PlannerParams defaults;
            if (config.isSet())
            {
                const core::IniFile ini(config.getValue());
                for (const auto& w : ini.checkSections(planner::PlannerParams::sections()))
                {
                    inv.err << w.str() << "\n";
                }
                for (const auto& w : defaults.load(ini.cfg(), ini.path()))
                {
                    inv.err << w.str() << "\n";
                }
            }
            if (wanted("office"))
            {
                maps.push_back(
                    {"office",
                     loadGrid(dir + "/office/office.map"),
                     {{{1.0, 1.0}, {7.4, 5.4}}, {{1.0, 1.0}, {6.6, 1.0}}, {{2.0, 3.0}, {7.0, 4.0}}},
                     defaults});
            }
            if (wanted("corridor"))
            {
                maps.push_back({"corridor",
                                loadGrid(dir + "/corridor/corridor.map"),
                                {{{1.0, 1.0}, {6.45, 4.0}}},
                                defaults});
            }
            if (wanted("table_legs"))
            {
                maps.push_back({"table_legs",
                                loadGrid(dir + "/table_legs/table_legs.map"),
                                {{{1.2, 1.1}, {5.25, 3.9}}},
                                defaults});
            }
            if (wanted("aria_lab"))
            {
                maps.push_back({"aria_lab",
                                loadGrid(dir + "/aria/lab.map"),
                                {{{1.0, 1.0}, {9.0, 7.0}}, {{1.0, 1.0}, {2.5, 6.5}}},
                                defaults});
            }
            if (wanted("ros_two_rooms"))
            {
                maps.push_back({"ros_two_rooms",
                                loadGrid(dir + "/ros/two_rooms.yaml"),
                                {{{1.5, 1.5}, {7.0, 3.0}}},
                                defaults});
            }
            if (wanted("door40"))
            {
                maps.push_back(
                    {"door40", gridOf(twoRooms(0.64)), {{{1.0, 0.8}, {7.0, 0.8}}}, defaults});
            }
            if (wanted("malaga"))
            {
                maps.push_back({"malaga",
                                loadGrid(std::string(MARCO_MRPT_DATASETS_DIR) +
                                         "/2006-MalagaCampus.gridmap.gz"),
                                {},
                                defaults});
            }

            bench::seedOmpl(1);
            auto& o = inv.out;
            if (wanted("big"))
            {
                // first, while the process is small: peak memory is then the big maps' own
                bigMapFigures(o, std::min(seeds.getValue(), 5));
                o << "\n";
            }
            o << "marco bench plan: " << seeds.getValue() << " seeds per query; safety radius "
              << m2mm(defaults.robot.safety_radius)
              << " mm; lengths are % over the any-angle reference\n\n";
            o << std::left << std::setw(15) << "map" << std::setw(3) << "q" << std::right
              << std::setw(8) << "prep ms" << std::setw(9) << "ours ok" << std::setw(9) << "ours ms"
              << std::setw(8) << "roadmap" << std::setw(8) << "search" << std::setw(8) << "prune"
              << std::setw(8) << "smooth" << std::setw(9) << "ours len" << std::setw(9) << "ompl ok"
              << std::setw(9) << "ompl ms" << std::setw(9) << "ompl len" << std::setw(8)
              << "speedup" << std::setw(9) << "s2d ms" << std::setw(9) << "s2d len"
              << "\n";

            std::vector<std::pair<std::string, double>> checkRates;
            for (auto& bm : maps)
            {
                planner::Planner planner(bm.grid);
                double prepareMs = 0;
                const planner::CollisionMap& cm = planner.prepared(bm.params, &prepareMs);
                if (bm.queries.empty())
                {
                    bm.queries = farQueries(cm, 3, 40.0);
                }
                for (std::size_t qi = 0; qi < bm.queries.size(); ++qi)
                {
                    const Query& q = bm.queries[qi];
                    const auto reference = planner::anyAngleShortestPath(cm, q.start, q.goal);
                    const double refLength = reference ? planner::pathLength(*reference) : 0;
                    std::vector<double> total, roadmap, search, prune, smooth, lengths;
                    int found = 0;
                    for (int s = 1; s <= seeds.getValue(); ++s)
                    {
                        planner::PlannerParams p = bm.params;
                        p.roadmap.seed = static_cast<std::uint64_t>(s);
                        const planner::PlanResult r = planner.plan(q.start, q.goal, p);
                        total.push_back(r.time_ms.total);
                        roadmap.push_back(r.time_ms.roadmap);
                        search.push_back(r.time_ms.search);
                        prune.push_back(r.time_ms.prune);
                        smooth.push_back(r.time_ms.smooth);
                        if (r.found())
                        {
                            ++found;
                            lengths.push_back(r.smoothed_length);
                        }
                    }
                    std::vector<double> omplMs, omplLen;
                    int omplFound = 0;
                    for (int s = 1; s <= seeds.getValue(); ++s)
                    {
                        // the same sample budget as ours: N nodes, doubled up to max_growth times
                        const auto budget = static_cast<std::size_t>(bm.params.roadmap.nodes)
                                            << static_cast<unsigned>(bm.params.roadmap.max_growth);
                        const auto r =
                            bench::omplPrm(cm, q.start, q.goal, budget,
                                           static_cast<unsigned>(bm.params.roadmap.k_neighbours),
                                           omplLimit.getValue());
                        omplMs.push_back(r.ms);
                        if (r.found)
                        {
                            ++omplFound;
                            omplLen.push_back(r.length);
                        }
                    }
                    const auto s2d =
                        bench::mrptSimple2D(*bm.grid, q.start, q.goal, cm.safetyRadius());
                    const double ours = median(total), theirs = median(omplMs);
                    o << std::left << std::setw(15) << bm.name << std::setw(3) << qi << std::right
                      << std::setw(8) << fixed(qi == 0 ? prepareMs : 0.0, 1) << std::setw(9)
                      << (std::to_string(found) + "/" + std::to_string(seeds.getValue()))
                      << std::setw(9) << fixed(ours, 3) << std::setw(8) << fixed(median(roadmap))
                      << std::setw(8) << fixed(median(search), 3) << std::setw(8)
                      << fixed(median(prune)) << std::setw(8) << fixed(median(smooth))
                      << std::setw(9) << pct(median(lengths), refLength) << std::setw(9)
                      << (std::to_string(omplFound) + "/" + std::to_string(seeds.getValue()))
                      << std::setw(9) << fixed(theirs, 3) << std::setw(9)
                      << pct(median(omplLen), refLength) << std::setw(8)
                      << (ours > 0 ? fixed(theirs / ours, 1) + "x" : "-") << std::setw(9)
                      << (s2d.found ? fixed(s2d.ms, 1) : "fail") << std::setw(9)
                      << pct(s2d.length, refLength) << "\n";
                }

                // connection checks per second: 1 m segments from free points, random directions
                const std::int64_t n = checks.getValue();
                std::vector<std::pair<TPoint2D, TPoint2D>> segs;
                segs.reserve(static_cast<std::size_t>(n));
                const planner::FreeSpaceSampler sampler(cm, cm.region(bm.queries.front().start));
                std::mt19937_64 rng(7);
                std::uniform_real_distribution<double> angle(-M_PI, M_PI);
                for (std::int64_t k = 0; k < n; ++k)
                {
                    const TPoint2D a = sampler.sample(rng);
                    const double t = angle(rng);
                    segs.emplace_back(a, TPoint2D(a.x + std::cos(t), a.y + std::sin(t)));
                }
                std::size_t free = 0;
                const auto t0 = Clock::now();
                for (const auto& [a, b] : segs)
                {
                    free += cm.segmentFree(a, b);
                }
                const double s = std::chrono::duration<double>(Clock::now() - t0).count();
                checkRates.emplace_back(bm.name + " (" + fixed(m2mm(cm.frame().res), 0) +
                                            " mm cells, " + fixed(100.0 * free / n, 0) + "% free)",
                                        n / s);
            }

            o << "\nconnection checks per second, 1 m segments from free points:\n";
            for (const auto& [name, rate] : checkRates)
            {
                o << "  " << std::left << std::setw(44) << name << std::right << std::setw(8)
                  << fixed(rate / 1e6, 2) << " M/s\n";
            }

            // "no path": a door 20 mm narrower than the safety diameter
            {
                planner::Planner planner(gridOf(twoRooms(0.58)));
                double prepareMs = 0;
                planner.prepared(defaults, &prepareMs);
                std::vector<double> ms;
                planner::PlanStatus status{};
                for (int s = 0; s < 100; ++s)
                {
                    const auto r = planner.plan({1.0, 0.8}, {7.0, 0.8}, defaults);
                    ms.push_back(r.time_ms.total);
                    status = r.status;
                }
                o << "\nno path (door 580 mm, robot 600 mm): status " << planner::statusKey(status)
                  << ", median " << fixed(median(ms), 4)
                  << " ms per query (preparing the map once: " << fixed(prepareMs, 1) << " ms)\n";
            }
            return kOk;
        });
}

}  // namespace marco::cli
