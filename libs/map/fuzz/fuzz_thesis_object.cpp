// SPDX-License-Identifier: BSD-3-Clause
// Fuzz input: an object file. A parsed object must survive a write/parse round trip.
#include <marco/map/ThesisFormat.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

using namespace marco;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string input(reinterpret_cast<const char*>(data), size);
    core::Diagnostics warnings;
    map::MapObject o;
    try
    {
        o = map::parseThesisObject(input, "fuzz.dat", warnings);
    }
    catch (const core::InputError&)
    {
        return 0;
    }
    const map::MapObject back =
        map::parseThesisObject(map::thesisObjectText(o), "back.dat", warnings);
    if (back.code != o.code || back.shape.size() != o.shape.size())
    {
        std::abort();
    }
    for (std::size_t i = 0; i < o.shape.size(); ++i)
    {
        // written with 0.1 micrometre precision
        if (std::abs(back.shape[i].x - o.shape[i].x) > 1e-7 ||
            std::abs(back.shape[i].y - o.shape[i].y) > 1e-7)
        {
            std::abort();
        }
    }
    return 0;
}
