// SPDX-License-Identifier: BSD-3-Clause
#include <marco/render/PlanImage.h>

namespace marco::render
{
void drawPlan(MapCanvas& canvas, const planner::PlanResult& plan, const PlanPalette& palette)
{
    const auto& rm = plan.roadmap;
    for (const auto& [i, j] : rm.edges)
    {
        canvas.drawPolyline({rm.nodes[static_cast<std::size_t>(i)], rm.nodes[static_cast<std::size_t>(j)]},
                            palette.roadmap_edge, 1);
    }
    for (const auto& n : rm.nodes)
    {
        canvas.drawDot(n, 2, palette.roadmap_node);
    }
    canvas.drawPolyline(plan.search_path, palette.search, 2);
    canvas.drawPolyline(plan.pruned_path, palette.pruned, 2);
    canvas.drawPolyline(plan.smoothed_path, palette.smoothed, 2);
    canvas.drawPose(mrpt::math::TPose2D(plan.start.x, plan.start.y, 0), plan.safety_radius, palette.smoothed);
    canvas.drawMarker(plan.goal, "goal", palette.goal);
}

}  // namespace marco::render
