// SPDX-License-Identifier: BSD-3-Clause
// Limits of the map readers: what a file may claim before it is refused, so that no input can
// take minutes or gigabytes before being turned down. README.md "Limits" lists them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace marco::map
{
/** Objects a thesis world may place besides its outline, and objects (forbidden areas,
 *  simulator boxes) an ARIA map may hold. The thesis' rooms hold tens of objects and a whole
 *  building floor a few thousand; 100,000 still loads in well under a second. */
inline constexpr std::size_t kMaxObjectsPerWorld = 100'000;

/** Points of one object. A 100 m outline traced every millimetre has 100,000 points, finer
 *  than any raster the planner uses (10 mm cells by default). */
inline constexpr std::size_t kMaxPointsPerObject = 100'000;

/** Size of one object file: 100,000 points at 20-30 bytes a line, with room for comments. */
inline constexpr std::size_t kMaxObjectFileBytes = 16u * 1024u * 1024u;

/** Size of a map text file: an ARIA map of kMaxMapPoints points is about 60 MB. A thesis
 *  world lists its objects, a line or two each, and is held to kMaxObjectFileBytes. */
inline constexpr std::size_t kMaxMapFileBytes = 256u * 1024u * 1024u;

/** Points of an ARIA map's DATA section: a laser-built map of a large building floor holds
 *  a few hundred thousand (AriaCoda's columbia.map, 25 x 52 m: 60,000). */
inline constexpr std::size_t kMaxMapPoints = 5'000'000;

/** Segments of an ARIA map's LINES section (a building floor: a few thousand). */
inline constexpr std::size_t kMaxMapSegments = 1'000'000;

/** Cells of a grid read from a file (.gridmap(.gz), ROS map image, plain image), checked
 *  against the file's header before anything is allocated or decoded. The same default as
 *  RasterParams::max_cells. */
inline constexpr std::uint64_t kMaxFileGridCells = 200'000'000;

/** Cell sizes a grid file (ROS YAML resolution, an image's pixel size) may give, metres:
 *  0.1 mm to 10 m. Finer or coarser is a typo (1e-12, 1e30), and MRPT's float bounds fail. */
inline constexpr double kMinResolutionM = 1e-4;
inline constexpr double kMaxResolutionM = 10.0;

/** A grid file's origin lies within 100 km of (0, 0) (as thesis and ARIA coordinates). */
inline constexpr double kMaxOriginM = 1e5;

}  // namespace marco::map
