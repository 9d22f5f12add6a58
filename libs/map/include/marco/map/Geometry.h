// SPDX-License-Identifier: BSD-3-Clause
// Exact polygon geometry on the world model (Boost.Geometry underneath).
#pragma once

#include <marco/map/World.h>

namespace marco::map
{
/** Shoelace area, m²; positive for anticlockwise points. */
double signedArea(const Polygon& p);

/** Length of the closed boundary, m. */
double perimeter(const Polygon& p);

/** True when two edges of the closed polygon cross or touch anywhere but at a shared
 *  vertex of neighbouring edges. */
bool selfIntersects(const Polygon& p);

/** Free area of a world, m²: inside the outline and outside every object (movable ones
 *  included). With no outline the world is unbounded: the area is then measured over
 *  region (normally the world's bounds) and `bounded` is false. `exact` is false when a
 *  polygon is self-intersecting and the result had to come from the rasterised map. */
struct FreeArea
{
    double m2{0};
    bool exact{true};
    bool bounded{true};
};
FreeArea exactFreeArea(const World& world, const Bounds& region);

}  // namespace marco::map
