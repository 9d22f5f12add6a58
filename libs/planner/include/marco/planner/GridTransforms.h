// SPDX-License-Identifier: BSD-3-Clause
// Whole-grid transforms the map's preparation runs once besides the distance to the nearest
// obstacle (map::DistanceField): the connected regions of free cells.
//
// OpenCV has it (cv::connectedComponents), and the tests hold this to OpenCV's answers cell
// for cell. It is written here because the preparation of a big map is dominated by it: the
// labelling joins runs of free cells rather than cells, so that its work follows the number
// of runs and its output comes with each region's cells.
#pragma once

#include <marco/core/Progress.h>

#include <cstdint>
#include <vector>

namespace marco::planner
{
/** 4-connected regions of the cells where blocked[k] == 0, numbered 0, 1, ... in the order of
 *  their first cell in the rows; `label` is resized to nx·ny and holds each cell's region or
 *  -1 for a blocked cell; `cells` gets each region's cell indices, in row order. Returns the
 *  number of regions. */
int labelFreeRegions(const std::uint8_t* blocked, int nx, int ny, std::vector<std::int32_t>& label,
                     std::vector<std::vector<std::int32_t>>& cells,
                     const core::Progress& progress = {});

}  // namespace marco::planner
