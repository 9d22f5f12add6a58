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
 *  RobotHome the start pose, Goal/GoalWithHeading named goals, ForbiddenLine a segment and
 *  ForbiddenArea a fixed polygon (a keep-out zone). Throws core::InputError on bad input. */
World parseAriaMap(std::string_view text, const std::string& path, core::Diagnostics& warnings);

}  // namespace marco::map
