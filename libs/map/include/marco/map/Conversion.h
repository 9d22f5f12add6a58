// SPDX-License-Identifier: BSD-3-Clause
// What converting a world to another format keeps: nothing is dropped silently.
#pragma once

#include <marco/map/World.h>

#include <string>

namespace marco::map
{
/** What a file of format `to` cannot hold of w's start pose, goals and forbidden zones, as
 *  one sentence for a warning ("the start pose, 3 goals (Lab bench, Door, Dock) and 1
 *  forbidden area are not kept by the ROS map format; forbidden zones are drawn as plain
 *  obstacles"), or empty when it keeps them all. Grid formats (gridmap, ROS, image) keep none
 *  of them; the thesis format keeps the start, and forbidden areas only as fixed objects; the
 *  ARIA format keeps everything, a forbidden area that is not a rectangle as forbidden lines. */
std::string conversionLoss(const World& w, MapFormat to);

}  // namespace marco::map
