// SPDX-License-Identifier: BSD-3-Clause
// marco map convert FILE --to OUT [--format thesis|aria]
//   (OUT: .map thesis or ARIA, .gridmap(.gz), .yaml ROS, .png)
#include "Cli.h"
#include "MapOptions.h"

#include <marco/core/Paths.h>
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/map/AriaFormat.h>
#include <marco/map/Conversion.h>
#include <marco/map/GridFiles.h>
#include <marco/map/ThesisFormat.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace marco::cli
{
int mapConvert(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Converts a map. The output format follows OUT's extension: .map (the "
                "thesis' world + objects/ folder, or an ARIA map MobileSim loads: see "
                "--format), .gridmap or .gridmap.gz (MRPT), .yaml (ROS map_server, "
                "with a .pgm beside it), .png (black obstacles, white free, grey "
                "unknown; one pixel per cell). A warning names what the output "
                "format cannot hold (start pose, goals, forbidden zones).",
                ' ', MARCO_VERSION);
            TCLAP::UnlabeledValueArg<std::string> file("FILE", "Map file (any supported format)",
                                                       true, "", "FILE", cmd);
            TCLAP::ValueArg<std::string> to("", "to", "Output file", true, "", "OUT", cmd);
            TCLAP::ValueArg<std::string> format(
                "", "format",
                "For a .map output: thesis or aria (default: thesis for a thesis world, aria for "
                "anything else)",
                false, "", "thesis|aria", cmd);
            MapOptions options(cmd, /*with_resolution=*/true);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            const std::string& outPath = to.getValue();
            const bool toThesis = endsWithNoCase(outPath, ".map");
            const bool toGridmap =
                endsWithNoCase(outPath, ".gridmap") || endsWithNoCase(outPath, ".gridmap.gz");
            const bool toRos = endsWithNoCase(outPath, ".yaml") || endsWithNoCase(outPath, ".yml");
            const bool toImage = endsWithNoCase(outPath, ".png");
            if (!toThesis && !toGridmap && !toRos && !toImage)
            {
                inv.err << inv.name << ": cannot tell the output format from " << outPath
                        << ": end it in .map, .gridmap, .gridmap.gz, .yaml or .png\n";
                return kBadInput;
            }
            if (format.isSet() && format.getValue() != "thesis" && format.getValue() != "aria")
            {
                inv.err << inv.name << ": --format " << core::quoteForMessage(format.getValue())
                        << ": write thesis or aria\n";
                return kBadInput;
            }
            if (format.isSet() && !toThesis)
            {
                inv.err << inv.name << ": --format is for .map outputs; " << outPath
                        << " gets its format from its extension\n";
                return kBadInput;
            }
            // An output (or the image a ROS output writes beside it) that is the input destroys it.
            {
                namespace fs = std::filesystem;
                std::vector<std::string> written{outPath};
                if (toRos)
                {
                    written.push_back((fs::path(outPath).parent_path() /
                                       (fs::path(outPath).stem().string() + ".pgm"))
                                          .string());
                }
                for (const auto& out : written)
                {
                    if (core::samePath(out, file.getValue()))
                    {
                        inv.err << inv.name << ": --to '" << out
                                << "' is the map being converted: writing it would destroy it\n";
                        return kBadInput;
                    }
                }
            }
            options.resolve(inv);
            const map::World w = loadWorld(file.getValue(), options, inv);
            map::MapFormat target = map::MapFormat::Image;
            if (toThesis)
            {
                const bool aria = format.isSet() ? format.getValue() == "aria"
                                                 : w.format != map::MapFormat::Thesis;
                target = aria ? map::MapFormat::Aria : map::MapFormat::Thesis;
            }
            else if (toGridmap)
            {
                target = map::MapFormat::MrptGridmap;
            }
            else if (toRos)
            {
                target = map::MapFormat::RosYaml;
            }
            const std::string loss = map::conversionLoss(w, target);
            auto warnLoss = [&]
            {
                if (!loss.empty())
                {
                    inv.err << core::makeWarning(outPath, 0, loss).str() << "\n";
                }
            };
            if (target == map::MapFormat::Thesis)
            {
                try
                {
                    map::writeThesisWorld(w, outPath);
                }
                catch (const std::invalid_argument& e)
                {
                    inv.err << inv.name << ": " << e.what() << "\n";
                    return kBadInput;
                }
                inv.out << "wrote " << outPath << " and its objects/ folder\n";
                warnLoss();
                return kOk;
            }
            if (target == map::MapFormat::Aria)
            {
                map::AriaWriteParams ap;
                ap.occupied_below = options.rasterParams().raster_occupied_below;
                map::World out = w;
                if (w.raster && options.resolutionGiven())
                {
                    // --resolution resamples a grid map; its occupied cells become the points
                    out.raster = std::make_shared<const mrpt::maps::COccupancyGridMap2D>(
                        map::rasterize(w, options.rasterParams()).grid);
                }
                map::writeAriaMap(out, outPath, ap);
                inv.out << "wrote " << outPath << " (ARIA map for MobileSim)\n";
                warnLoss();
                return kOk;
            }
            const map::Raster raster = map::rasterize(w, options.rasterParams());
            if (toGridmap)
            {
                map::saveGridmap(raster.grid, outPath);
            }
            else if (toRos)
            {
                map::saveRosMap(raster.grid, outPath);
            }
            else
            {
                map::saveImageMap(raster.grid, outPath);
            }
            inv.out << "wrote " << outPath << " (" << raster.width() << " x " << raster.height()
                    << " cells of " << core::formatNumber(m2mm(raster.resolution()), 3)
                    << " mm, lower-left corner at "
                    << core::formatNumber(m2mm(raster.grid.getXMin()), 3) << ","
                    << core::formatNumber(m2mm(raster.grid.getYMin()), 3) << " mm)\n";
            if (toImage)
            {
                inv.out << "to load it back: --image-resolution "
                        << core::formatNumber(m2mm(raster.resolution()), 3) << " --image-origin "
                        << core::formatNumber(m2mm(raster.grid.getXMin()), 3) << ","
                        << core::formatNumber(m2mm(raster.grid.getYMin()), 3) << "\n";
            }
            warnLoss();
            return kOk;
        });
}

}  // namespace marco::cli
