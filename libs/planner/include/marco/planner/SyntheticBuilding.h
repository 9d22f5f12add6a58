// SPDX-License-Identifier: BSD-3-Clause
// A seeded floor plan of the character of a scanned ARIA map (AriaCoda's columbia.map, whose
// files are GPL and stay out of the repository): no outline, the walls of a building with a
// corridor down its length and rooms on both sides as short, slightly misaligned line
// segments, furniture, and laser points along every wall with noise. For benchmarks and for
// tests of planning at the scale of real maps.
#pragma once

#include <marco/map/World.h>

#include <cstdint>
#include <string>

namespace marco::planner
{
struct SyntheticBuildingParams
{
    /** m (Default=25 m) building width (x). */
    double width{25.0};
    /** m (Default=52 m) building length (y). */
    double length{52.0};
    /** (Default=60000) laser points along the walls and furniture. */
    int points{60000};
    /** m (Default=15 mm) standard deviation of the points' noise, across the wall. */
    double noise{0.015};
    /** (Default=1) random seed: the same seed gives the same building. */
    std::uint64_t seed{1};
};

/** The building: segments (about 500 at the default size) and points; the start pose is in
 *  the corridor near one end. Deterministic for a seed. */
map::World syntheticBuilding(const SyntheticBuildingParams& params = {});

}  // namespace marco::planner
