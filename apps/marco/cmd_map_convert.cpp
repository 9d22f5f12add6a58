// SPDX-License-Identifier: BSD-3-Clause
// marco map convert FILE --to OUT   (OUT: .map thesis format, .gridmap(.gz), .yaml ROS, .png)
#include "Cli.h"
#include "MapOptions.h"

#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/map/GridFiles.h>
#include <marco/map/ThesisFormat.h>

#include <algorithm>
#include <iostream>

namespace marco::cli
{
namespace
{
bool endsWith(std::string s, const std::string& suffix)
{
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

int mapConvert(const Invocation& inv)
{
    return guarded(inv, [&]
    {
        TCLAP::CmdLine cmd("Converts a map. The output format follows OUT's extension: .map (the "
                           "thesis' world + objects/ folder), .gridmap or .gridmap.gz (MRPT), "
                           ".yaml (ROS map_server, with a .pgm beside it), .png (black obstacles, "
                           "white free, grey unknown; one pixel per cell).",
                           ' ', MARCO_VERSION);
        TCLAP::UnlabeledValueArg<std::string> file("FILE", "Map file (any supported format)", true,
                                                   "", "FILE", cmd);
        TCLAP::ValueArg<std::string> to("", "to", "Output file", true, "", "OUT", cmd);
        MapOptions options(cmd, /*with_resolution=*/true);
        int code = kOk;
        if (!parse(cmd, inv, code))
        {
            return code;
        }
        const std::string& outPath = to.getValue();
        const bool toThesis = endsWith(outPath, ".map");
        const bool toGridmap = endsWith(outPath, ".gridmap") || endsWith(outPath, ".gridmap.gz");
        const bool toRos = endsWith(outPath, ".yaml") || endsWith(outPath, ".yml");
        const bool toImage = endsWith(outPath, ".png");
        if (!toThesis && !toGridmap && !toRos && !toImage)
        {
            inv.err << inv.name << ": cannot tell the output format from " << outPath
                    << ": end it in .map, .gridmap, .gridmap.gz, .yaml or .png\n";
            return kBadInput;
        }
        options.resolve(inv);
        const map::World w = loadWorld(file.getValue(), options, inv);
        if (toThesis)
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
                << " mm, lower-left corner at " << core::formatNumber(m2mm(raster.grid.getXMin()), 3)
                << "," << core::formatNumber(m2mm(raster.grid.getYMin()), 3) << " mm)\n";
        if (toImage)
        {
            inv.out << "to load it back: --image-resolution "
                    << core::formatNumber(m2mm(raster.resolution()), 3) << " --image-origin "
                    << core::formatNumber(m2mm(raster.grid.getXMin()), 3) << ","
                    << core::formatNumber(m2mm(raster.grid.getYMin()), 3) << "\n";
        }
        return kOk;
    });
}

}  // namespace marco::cli
