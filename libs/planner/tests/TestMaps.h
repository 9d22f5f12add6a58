// SPDX-License-Identifier: BSD-3-Clause
// Worlds built in code for the planner's tests.
#pragma once

#include <marco/map/Rasterizer.h>

#include <memory>

namespace marco::planner::test
{
inline map::MapObject box(double x, double y, double w, double h, double phi = 0)
{
    return map::rectangleObject("box", map::ObjectCode::Fixed, x, y, w, h, phi);
}

inline map::MapObject room(double w, double h)
{
    return map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, w, h);
}

inline std::shared_ptr<mrpt::maps::COccupancyGridMap2D> gridOf(const map::World& w,
                                                               double res = 0.01)
{
    map::RasterParams p;
    p.resolution = res;
    p.margin = 0.1;
    return std::make_shared<mrpt::maps::COccupancyGridMap2D>(map::rasterize(w, p).grid);
}

/** Two 4 x 4 m rooms side by side, split by a 150 mm wall at x = 4 m with a door of
 *  `door` metres centred at y = door_y. */
inline map::World twoRooms(double door, double door_y = 2.0)
{
    map::World w;
    w.outline = room(8.15, 4.0);
    w.objects.push_back(box(4.0, 0.0, 0.15, door_y - door / 2));
    w.objects.push_back(box(4.0, door_y + door / 2, 0.15, 4.0 - (door_y + door / 2)));
    return w;
}

/** An 8 x 4 m room split at x = 4 m by a 150 mm wall that stops 1 m short of the top, with a
 *  gap of `gap` metres centred at y = 1.5 m: a robot that fits the gap takes it, one that
 *  does not goes round the wall's end. */
inline map::World wallWithAGap(double gap)
{
    map::World w;
    w.outline = room(8.15, 4.0);
    w.objects.push_back(box(4.0, 0.0, 0.15, 1.5 - gap / 2));
    w.objects.push_back(box(4.0, 1.5 + gap / 2, 0.15, 1.5 - gap / 2));
    return w;
}

}  // namespace marco::planner::test
