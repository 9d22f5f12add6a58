// SPDX-License-Identifier: BSD-3-Clause
// Fuzz input: an ARIA/MobileSim map file.
#include <marco/map/AriaFormat.h>
#include <marco/map/Rasterizer.h>

#include <cstdint>
#include <string>

using namespace marco;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string input(reinterpret_cast<const char*>(data), size);
    (void)map::looksLikeAriaMap(input);
    core::Diagnostics warnings;
    try
    {
        const map::World w = map::parseAriaMap(input, "fuzz.map", warnings);
        map::RasterParams p;
        p.resolution_mm = 50;
        p.max_cells = 2'000'000;
        (void)map::rasterize(w, p);
    }
    catch (const core::InputError&)
    {
    }
    return 0;
}
