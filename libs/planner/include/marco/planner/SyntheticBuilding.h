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
    /** (Default=25 m) building width (x). */
    double width_m{25.0};
    /** (Default=52 m) building length (y). */
    double length_m{52.0};
    /** (Default=60000) laser points along the walls and furniture. */
    int points{60000};
    /** (Default=15 mm) standard deviation of the points' noise, across the wall. */
    double noise_mm{15.0};
    /** (Default=1) random seed: the same seed gives the same building. */
    std::uint64_t seed{1};
};

/** The building: segments (about 500 at the default size) and points; the start pose is in
 *  the corridor near one end. Deterministic for a seed. */
map::World syntheticBuilding(const SyntheticBuildingParams& params = {});

}  // namespace marco::planner
