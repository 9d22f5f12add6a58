// SPDX-License-Identifier: BSD-3-Clause
// Fuzz input: a world file, then object files, separated by lines "@@". A name resolves to
// one of the object files (by a hash), so every reference finds a (possibly broken) object.
#include <marco/map/Rasterizer.h>
#include <marco/map/ThesisFormat.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

using namespace marco;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string input(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true)
    {
        const std::size_t sep = input.find("\n@@\n", start);
        parts.push_back(
            input.substr(start, sep == std::string::npos ? std::string::npos : sep - start));
        if (sep == std::string::npos)
        {
            break;
        }
        start = sep + 4;
    }
    const map::ObjectResolver resolver =
        [&parts](const std::string& name,
                 std::vector<std::string>& looked_for) -> std::optional<map::ObjectFile>
    {
        if (parts.size() < 2)
        {
            looked_for.push_back("objects/" + name + ".dat");
            return std::nullopt;
        }
        const std::size_t k = 1 + std::hash<std::string>{}(name) % (parts.size() - 1);
        return map::ObjectFile{"objects/" + name + ".dat", parts[k]};
    };
    core::Diagnostics warnings;
    try
    {
        const map::World w = map::parseThesisWorld(parts[0], "fuzz.map", resolver, warnings);
        map::RasterParams p;
        p.resolution = 0.05;
        p.max_cells = 2'000'000;
        const map::Raster r = map::rasterize(w, p);
        (void)r.count(map::CellClass::Free);
        (void)map::thesisFiles(w);
    }
    catch (const core::InputError&)
    {
        // bad input, reported as it should be
    }
    return 0;
}
