// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/render/PlanImage.h>

#include <algorithm>

namespace marco::render
{
void drawPlan(MapCanvas& canvas, const planner::PlanResult& plan,
              std::optional<double> start_heading, const PlanPalette& palette)
{
    const auto& rm = plan.roadmap;
    for (const auto& [i, j] : rm.edges)
    {
        canvas.drawPolyline(
            {rm.nodes[static_cast<std::size_t>(i)], rm.nodes[static_cast<std::size_t>(j)]},
            palette.roadmap_edge, 1, false, "roadmap");
    }
    const int node = std::max(2, canvas.lineThickness());
    for (const auto& n : rm.nodes)
    {
        canvas.drawDot(n, node, palette.roadmap_node);
    }
    const int t = canvas.lineThickness();
    canvas.drawPolyline(plan.search_path, palette.search, t, false, "searched path");
    canvas.drawPolyline(plan.pruned_path, palette.pruned, t, false, "pruned path");
    canvas.drawPolyline(plan.smoothed_path, palette.smoothed, t, false, "smoothed path");
    canvas.drawCircle(plan.start, plan.safety_radius, palette.smoothed, "safety radius");
    if (start_heading)
    {
        canvas.drawStart(mrpt::math::TPose2D(plan.start.x, plan.start.y, *start_heading));
    }
    else
    {
        canvas.drawStartPoint(plan.start);
    }
    canvas.drawGoal(plan.goal, "", "");
    canvas.addCaption(plan.found() ? "path found: " + core::formatNumber(plan.smoothed_length, 2) +
                                         " m smoothed (" +
                                         core::formatNumber(plan.search_length, 2) + " m searched)"
                                   : "no path: " + plan.message);
}

}  // namespace marco::render
