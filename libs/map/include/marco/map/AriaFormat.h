// SPDX-License-Identifier: BSD-3-Clause
// MobileSim/ARIA map files: first line "2D-Map" (or 2D-Map-Ex...), "Key: value" header lines,
// "Cairn:" objects, then a LINES section (x1 y1 x2 y2 per line) and a DATA section (x y per
// line). Millimetres and degrees. Facts from ARIA's ArMap/ArMapObject (no code taken).
#pragma once

#include <marco/core/Diagnostic.h>
#include <marco/map/World.h>

#include <string>
#include <string_view>

namespace marco::map
{
/** True when the first meaningful line starts with "2D-Map" (tells ARIA maps apart from
 *  thesis worlds, which share the .map extension). */
bool looksLikeAriaMap(std::string_view text);

/** Parses an ARIA map: LINES become segments, DATA points become point obstacles,
 *  RobotHome the start pose (a Dock when there is no RobotHome, as MobileSim does),
 *  Goal/GoalWithHeading named goals, ForbiddenLine a forbidden segment, ForbiddenArea a
 *  forbidden fixed rectangle, and MobileSim's box obstacles (Sim.BoxObstacle cairns, and
 *  cairns of any SectorType declared with Sim.Obstacle=yes) movable rectangles; both
 *  rectangles are the cairn's from/to corners turned by its heading about the map origin, and
 *  keep the cairn type in MapObject::reference. Throws core::InputError on bad input. */
World parseAriaMap(std::string_view text, const std::string& path, core::Diagnostics& warnings);

struct AriaWriteParams
{
    /** (Default=0.35) a raster cell with a lower free probability is written as a DATA point
     *  (RasterParams::raster_occupied_below). */
    double occupied_below{0.35};
};

/** An ARIA map (MobileSim loads it) for w, in whole millimetres: LINES for segments and the
 *  edges of the outline and of objects, DATA for points and a raster's occupied cells (one
 *  point at each cell's centre, Resolution = the cell size), RobotHome from the start pose,
 *  Goal/GoalWithHeading from the goals, ForbiddenLine from forbidden segments, ForbiddenArea
 *  from forbidden rectangles and Sim.BoxObstacle from movable rectangles (with its MapInfo
 *  declaration). A forbidden object that is not a rectangle is written as forbidden lines
 *  along its edges, a movable one as lines. parseAriaMap reads it back to the same content. */
std::string ariaMapText(const World& w, const AriaWriteParams& params = {});
void writeAriaMap(const World& w, const std::string& path, const AriaWriteParams& params = {});

/** True when ARIA can hold the object as one rectangle cairn (its shape is a rectangle in its
 *  own frame). */
bool isAriaRectangle(const MapObject& o);

}  // namespace marco::map
