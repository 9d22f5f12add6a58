// SPDX-License-Identifier: BSD-3-Clause
// (internal) The map's grid at the localiser's cell, shared by the Localizer and the files
// written for MRPT's pf-localization, so that both weigh echoes against the same cells.
#pragma once

#include <marco/map/Rasterizer.h>
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <memory>

namespace marco::localize::detail
{
/** The raster's grid at a coarser cell (at least the raster's own): each cell the least free
 *  of the fine cells in it, so an obstacle anywhere in a cell makes it one. */
std::shared_ptr<mrpt::maps::COccupancyGridMap2D> coarseGrid(const map::Raster& raster,
                                                            double resolution);

}  // namespace marco::localize::detail
