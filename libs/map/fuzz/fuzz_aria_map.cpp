// SPDX-License-Identifier: BSD-3-Clause
// Fuzz input: an ARIA/MobileSim map file. Whatever parses is written back as ARIA and must
// parse again to the same amount of content (the writer never makes a map we cannot read).
#include <marco/map/AriaFormat.h>
#include <marco/map/Rasterizer.h>

#include <cstdint>
#include <cstdlib>
#include <string>

using namespace marco;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string input(reinterpret_cast<const char*>(data), size);
    (void)map::looksLikeAriaMap(input);
    core::Diagnostics warnings;
    map::World w;
    try
    {
        w = map::parseAriaMap(input, "fuzz.map", warnings);
        map::RasterParams p;
        p.resolution = 0.05;
        p.max_cells = 2'000'000;
        (void)map::rasterize(w, p);
    }
    catch (const core::InputError&)
    {
        return 0;
    }
    const map::World back = map::parseAriaMap(map::ariaMapText(w), "written.map", warnings);
    if (back.points.size() != w.points.size() || back.goals.size() != w.goals.size() ||
        back.objects.size() != w.objects.size() || back.segments.size() != w.segments.size() ||
        back.start.has_value() != w.start.has_value())
    {
        std::abort();  // the writer lost or invented content
    }
    return 0;
}
