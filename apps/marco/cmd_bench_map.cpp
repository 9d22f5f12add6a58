// SPDX-License-Identifier: BSD-3-Clause
// marco bench map: parse, measure and rasterise a generated world of many objects; time per
// phase (what `marco map info` and planning do with it).
#include "Cli.h"

#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/map/Geometry.h>
#include <marco/map/Limits.h>
#include <marco/map/MapLoader.h>
#include <marco/map/Rasterizer.h>
#include <marco/map/ThesisFormat.h>

#include <tclap/CmdLine.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <random>

namespace marco::cli
{
namespace
{
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/** A square room of side `side_m` holding `count` objects on a jittered grid, each a
 *  rectangle or a regular polygon of 4 to 12 sides, randomly rotated; one in five movable.
 *  Every object has its own shape, so each needs its own .dat file. */
map::World generateWorld(int count, double side_m, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    map::World w;
    map::MapObject outline;
    outline.name = "room";
    outline.reference = "room";
    outline.code = map::ObjectCode::Outline;
    outline.shape = {{0, 0}, {side_m, 0}, {side_m, side_m}, {0, side_m}};
    w.outline = outline;
    const int perRow = static_cast<int>(std::ceil(std::sqrt(count)));
    const double pitch = side_m / (perRow + 1);
    for (int k = 0; k < count; ++k)
    {
        map::MapObject o;
        o.name = "obj" + std::to_string(k);
        o.reference = o.name;
        o.code = (k % 5 == 4) ? map::ObjectCode::Movable : map::ObjectCode::Fixed;
        const double size = 0.2 + 0.4 * pitch * unit(rng);
        if (k % 2 == 0)
        {
            const double a = size, b = size * (0.3 + 0.7 * unit(rng));
            o.shape = {{0, 0}, {a, 0}, {a, b}, {0, b}};
        }
        else
        {
            const int sides = 4 + static_cast<int>(unit(rng) * 9);
            for (int s = 0; s < sides; ++s)
            {
                const double t = 2 * M_PI * s / sides;
                o.shape.push_back({0.5 * size * std::cos(t), 0.5 * size * std::sin(t)});
            }
        }
        const int row = k / perRow, col = k % perRow;
        o.pose = mrpt::math::TPose2D((col + 1) * pitch + 0.1 * pitch * (unit(rng) - 0.5),
                                     (row + 1) * pitch + 0.1 * pitch * (unit(rng) - 0.5),
                                     2 * M_PI * unit(rng));
        w.objects.push_back(std::move(o));
    }
    w.start = mrpt::math::TPose2D(0.5 * pitch, 0.5 * pitch, 0);
    return w;
}

struct Stats
{
    std::vector<double> ms;
    void add(double v) { ms.push_back(v); }
    double min() const { return *std::min_element(ms.begin(), ms.end()); }
    double max() const { return *std::max_element(ms.begin(), ms.end()); }
    double median() const
    {
        std::vector<double> s = ms;
        std::sort(s.begin(), s.end());
        return s[s.size() / 2];
    }
};
}  // namespace

int benchMap(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Benchmark: writes a generated world of many objects in the thesis "
                "format, then times parsing it (reading every file), its exact free "
                "area (as map info measures it) and rasterising it to an occupancy "
                "grid.",
                ' ', MARCO_VERSION);
            TCLAP::ValueArg<int> objects("", "objects",
                                         "Number of objects, 1 to 100000 (default 1000)", false,
                                         1000, "N", cmd);
            TCLAP::ValueArg<double> resolution("", "resolution", "Cell size, mm (default 10)",
                                               false, 10.0, "MM", cmd);
            TCLAP::ValueArg<double> side("", "side", "Side of the square room, m (default 50)",
                                         false, 50.0, "M", cmd);
            TCLAP::ValueArg<int> repeat("", "repeat", "Runs per phase (default 5)", false, 5, "N",
                                        cmd);
            TCLAP::ValueArg<unsigned> seed("", "seed", "Random seed (default 1)", false, 1, "N",
                                           cmd);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            if (objects.getValue() < 1 ||
                static_cast<std::size_t>(objects.getValue()) > map::kMaxObjectsPerWorld ||
                repeat.getValue() < 1 || side.getValue() <= 0)
            {
                inv.err << inv.name << ": --objects 1.." << map::kMaxObjectsPerWorld
                        << ", --repeat >= 1, --side > 0\n";
                return kBadInput;
            }

            namespace fs = std::filesystem;
            const fs::path dir =
                fs::temp_directory_path() / ("marco-bench-map-" + std::to_string(::getpid()));
            fs::create_directories(dir);
            struct RemoveOnExit  // the generated files go whatever happens (errors throw)
            {
                fs::path path;
                ~RemoveOnExit()
                {
                    std::error_code ec;
                    fs::remove_all(path, ec);
                }
            } cleanup{dir};
            const std::string worldPath = (dir / "world.map").string();

            const auto tGen = Clock::now();
            const map::World generated =
                generateWorld(objects.getValue(), side.getValue(), seed.getValue());
            map::writeThesisWorld(generated, worldPath);
            const double writeMs = msSince(tGen);

            map::RasterParams rp;
            rp.resolution = mm2m(resolution.getValue());
            Stats parse, area, raster;
            double freeM2 = 0;
            std::size_t cells = 0, freeCells = 0;
            for (int r = 0; r < repeat.getValue(); ++r)
            {
                auto t0 = Clock::now();
                const map::LoadResult loaded = map::loadMap(worldPath);
                parse.add(msSince(t0));
                if (!loaded.ok())
                {
                    inv.err << loaded.error->str() << "\n";
                    return kFailure;
                }
                t0 = Clock::now();
                freeM2 = map::exactFreeArea(*loaded.world, loaded.world->bounds()).m2;
                area.add(msSince(t0));
                t0 = Clock::now();
                const map::Raster rs = map::rasterize(*loaded.world, rp);
                raster.add(msSince(t0));
                cells = rs.classes.size();
                freeCells = rs.count(map::CellClass::Free);
            }

            auto& o = inv.out;
            o << "marco bench map: " << objects.getValue() << " objects in a "
              << core::formatNumber(side.getValue()) << " m room, "
              << core::formatNumber(resolution.getValue()) << " mm cells (" << cells / 1000000.0
              << " M cells, " << freeCells / 1000000.0 << " M free), " << repeat.getValue()
              << " runs, seed " << seed.getValue() << "\n";
            o << "exact free area " << core::formatNumber(freeM2, 3) << " m2\n";
            o << "generate + write files: " << std::fixed << std::setprecision(1) << writeMs
              << " ms\n";
            o << std::left << std::setw(28) << "phase" << std::right << std::setw(10) << "min ms"
              << std::setw(10) << "median" << std::setw(10) << "max"
              << "\n";
            auto row = [&](const char* name, const Stats& s)
            {
                o << std::left << std::setw(28) << name << std::right << std::fixed
                  << std::setprecision(2) << std::setw(10) << s.min() << std::setw(10) << s.median()
                  << std::setw(10) << s.max() << "\n";
            };
            row("parse (read + objects)", parse);
            row("free area (exact)", area);
            row("rasterise", raster);
            Stats total;
            for (std::size_t i = 0; i < parse.ms.size(); ++i)
            {
                total.add(parse.ms[i] + area.ms[i] + raster.ms[i]);
            }
            row("total", total);
            return kOk;
        });
}

}  // namespace marco::cli
