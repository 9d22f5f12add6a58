// SPDX-License-Identifier: BSD-3-Clause
// Fuzz input: a ROS map_server YAML file.
#include <marco/map/GridFiles.h>

#include <cstdint>
#include <string>

using namespace marco;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string input(reinterpret_cast<const char*>(data), size);
    try
    {
        (void)map::parseRosYaml(input, "/maps/fuzz.yaml");
    }
    catch (const core::InputError&)
    {
    }
    return 0;
}
