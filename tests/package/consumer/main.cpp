// SPDX-License-Identifier: BSD-3-Clause
// Loads a map with the installed libraries (the planner's headers compiled in too): "objects N".
#include <marco/map/MapLoader.h>
#include <marco/map/Rasterizer.h>
#include <marco/planner/Planner.h>

#include <iostream>

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: consumer MAP\n";
        return 2;
    }
    marco::core::Diagnostics warnings;
    const marco::map::World world = marco::map::loadMapOrThrow(argv[1], {}, warnings);
    std::cout << "objects " << world.objects.size() << "\n";
    return world.objects.empty() ? 1 : 0;
}
