// SPDX-License-Identifier: BSD-3-Clause
// Whole-grid transforms the map's preparation runs once: the exact Euclidean distance to the
// nearest obstacle, and the connected regions of free cells.
//
// OpenCV has both (cv::distanceTransform with DIST_MASK_PRECISE, cv::connectedComponents), and
// the tests hold these to OpenCV's answers cell for cell. They are written here because the
// preparation of a big map is dominated by them: the distance transform works in place in
// the output (no image of its own, one thread, its squared distances whole numbers), and the
// labelling joins runs of free cells rather than cells, so that its work follows the number
// of runs and its output comes with each region's cells.
#pragma once

#include <marco/core/Progress.h>

#include <cstdint>
#include <vector>

namespace marco::planner
{
/** The distance (in cells) from every cell centre to the nearest obstacle cell's centre, for
 *  a grid of nx x ny cells in rows (index j·nx + i; obstacle[k] != 0 for an obstacle).
 *  Exact: out[k] is the float square root of a whole number of squared cells, as
 *  cv::distanceTransform(DIST_L2, DIST_MASK_PRECISE) gives it; with no obstacle in the grid
 *  every cell gets a distance beyond the grid's diagonal. Meijster, Roerdink and Hesselink's
 *  two-pass algorithm (2000): a pass down the columns, then the lower envelope of parabolas
 *  along each row. `out` is resized to nx·ny. Checks `progress` for cancellation every so
 *  many rows and throws PreparationCancelled. */
void euclideanDistances(const std::uint8_t* obstacle, int nx, int ny, std::vector<float>& out,
                        const core::Progress& progress = {});

/** 4-connected regions of the cells where blocked[k] == 0, numbered 0, 1, ... in the order of
 *  their first cell in the rows; `label` is resized to nx·ny and holds each cell's region or
 *  -1 for a blocked cell; `cells` gets each region's cell indices, in row order. Returns the
 *  number of regions. */
int labelFreeRegions(const std::uint8_t* blocked, int nx, int ny, std::vector<std::int32_t>& label,
                     std::vector<std::vector<std::int32_t>>& cells,
                     const core::Progress& progress = {});

}  // namespace marco::planner
