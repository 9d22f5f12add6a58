// SPDX-License-Identifier: BSD-3-Clause
// A plan drawn over its map, like the thesis' figures 6.11 to 6.17: roadmap, search path,
// pruned path and smoothed curve.
#pragma once

#include <marco/planner/Planner.h>
#include <marco/render/MapCanvas.h>

#include <optional>

namespace marco::render
{
struct PlanPalette
{
    cv::Scalar roadmap_edge{200, 200, 200};
    cv::Scalar roadmap_node{150, 150, 150};
    cv::Scalar search{0, 140, 255};  //!< orange
    cv::Scalar pruned{220, 120, 0};  //!< blue
    cv::Scalar smoothed{0, 0, 220};  //!< red
};

/** Draws the roadmap, the three paths, the start (at start_heading, rad, when it is known;
 *  with the safety disc) and the goal, and writes the outcome as the caption. */
void drawPlan(MapCanvas& canvas, const planner::PlanResult& plan,
              std::optional<double> start_heading = {}, const PlanPalette& palette = {});

}  // namespace marco::render
