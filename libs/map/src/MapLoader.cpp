// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/map/AriaFormat.h>
#include <marco/map/Limits.h>
#include <marco/map/MapLoader.h>
#include <marco/map/ThesisFormat.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <new>

namespace marco::map
{
namespace
{
std::string lowerExtension(const std::string& path)
{
    std::string name = std::filesystem::path(path).filename().string();
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (name.size() > 11 && name.compare(name.size() - 11, 11, ".gridmap.gz") == 0)
    {
        return ".gridmap.gz";
    }
    const auto dot = name.rfind('.');
    return dot == std::string::npos ? std::string() : name.substr(dot);
}
}  // namespace

MapFormat detectFormat(const std::string& path)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
    {
        throw core::InputError(path, 0, "file not found");
    }
    const std::string ext = lowerExtension(path);
    if (ext == ".gridmap" || ext == ".gridmap.gz")
    {
        return MapFormat::MrptGridmap;
    }
    if (ext == ".yaml" || ext == ".yml")
    {
        return MapFormat::RosYaml;
    }
    if (ext == ".map")
    {
        // (its first bytes tell: the file itself may be large)
        std::ifstream in(path, std::ios::binary);
        std::string head(4096, '\0');
        in.read(head.data(), static_cast<std::streamsize>(head.size()));
        head.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
        return looksLikeAriaMap(head) ? MapFormat::Aria : MapFormat::Thesis;
    }
    for (const char* e : {".png", ".pgm", ".ppm", ".pbm", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"})
    {
        if (ext == e)
        {
            return MapFormat::Image;
        }
    }
    throw core::InputError(path, 0,
                           "unknown map format '" + ext +
                               "': supported are .map (thesis or ARIA), .gridmap, .gridmap.gz, "
                               ".yaml (ROS), and images (.png, .pgm, .jpg, .bmp, .tif)");
}

World loadMapOrThrow(const std::string& path, const LoadOptions& options,
                     core::Diagnostics& warnings)
{
    const MapFormat format = detectFormat(path);
    World w;
    switch (format)
    {
        case MapFormat::Thesis:
            w = parseThesisWorld(core::readFile(path, true, kMaxObjectFileBytes), path,
                                 objectFolderResolver(path), warnings);
            break;
        case MapFormat::Aria:
            w = parseAriaMap(core::readFile(path, true, kMaxMapFileBytes), path, warnings);
            break;
        case MapFormat::MrptGridmap:
            w.raster = loadGridmap(path);
            break;
        case MapFormat::RosYaml:
            w.raster = loadRosMap(path, warnings);
            break;
        case MapFormat::Image:
            w.raster = loadImageMap(path, options.image);
            break;
    }
    w.format = format;
    w.source = path;
    return w;
}

LoadResult loadMap(const std::string& path, const LoadOptions& options)
{
    LoadResult r;
    try
    {
        r.world = loadMapOrThrow(path, options, r.warnings);
    }
    catch (const core::InputError& e)
    {
        r.error = e.diagnostic();
    }
    catch (const std::bad_alloc&)
    {
        r.error = core::makeError(path, 0, "not enough memory to load this map");
    }
    catch (const std::exception& e)
    {
        r.error = core::makeError(path, 0, e.what());
    }
    if (r.error)
    {
        r.world.reset();
    }
    return r;
}

}  // namespace marco::map
