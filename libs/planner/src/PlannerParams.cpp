// SPDX-License-Identifier: BSD-3-Clause
#include <marco/planner/PlannerParams.h>

namespace marco::planner
{
using core::requireParam;

void PreparationParams::validate() const
{
    requireParam(memory_budget_mb > 0 && memory_budget_mb <= 1e9, "memory_budget_mb",
                 "must be between 0 and 1000000000 MB");
}

void RobotParams::validate() const
{
    requireParam(safety_radius_mm > 0 && safety_radius_mm < 100000, "safety_radius_mm",
                 "must be between 0 and 100000 mm");
}

void RoadmapParams::validate() const
{
    requireParam(nodes >= 2 && nodes <= 1000000, "nodes",
                 "must be at least 2 (the start and the goal) and at most 1000000");
    requireParam(max_connection_mm > 0, "max_connection_mm", "must be positive");
    requireParam(min_connection_mm >= 0 && min_connection_mm < max_connection_mm,
                 "min_connection_mm", "must be between 0 and max_connection_mm");
    requireParam(k_neighbours >= 1, "k_neighbours", "must be at least 1");
    requireParam(max_connections >= 1, "max_connections", "must be at least 1");
    requireParam(grid_step_mm >= 0, "grid_step_mm", "cannot be negative (0 turns the grid off)");
    requireParam(window_width_mm > 0, "window_width_mm", "must be positive");
    requireParam(window_height_mm > 0, "window_height_mm", "must be positive");
    requireParam(window_percent >= 0 && window_percent <= 100, "window_percent",
                 "must be between 0 and 100");
    requireParam(passage_width_mm >= 0, "passage_width_mm", "cannot be negative");
    requireParam(medial_axis_spacing_mm > 0, "medial_axis_spacing_mm", "must be positive");
    requireParam(max_growth >= 0 && max_growth <= 100, "max_growth", "must be between 0 and 100");
}

void SearchParams::validate() const
{
    requireParam(max_paths >= 1, "max_paths", "must be at least 1");
    requireParam(max_iterations >= 1, "max_iterations", "must be at least 1");
    requireParam(max_time_ms > 0, "max_time_ms", "must be positive");
}

void SmoothingParams::validate() const
{
    requireParam(corner_radius_mm >= 0, "corner_radius_mm", "cannot be negative");
    requireParam(clearance_mm >= 0, "clearance_mm", "cannot be negative");
    requireParam(bspline_spacing_mm >= 0, "bspline_spacing_mm", "cannot be negative (0 = off)");
    requireParam(sample_step_mm > 0, "sample_step_mm", "must be positive");
    requireParam(control_spacing_mm > 0, "control_spacing_mm", "must be positive");
}

const std::vector<std::string>& PlannerParams::sections()
{
    static const std::vector<std::string> names{"planner", "robot", "roadmap", "search",
                                                "smoothing"};
    return names;
}

core::Diagnostics PlannerParams::load(const mrpt::config::CConfigFileBase& cfg,
                                      const std::string& source)
{
    PlannerParams p = *this;  // all sections load, or none
    core::Diagnostics w;
    auto append = [&w](const core::Diagnostics& d) { w.insert(w.end(), d.begin(), d.end()); };
    append(core::loadParams(p.planner, cfg, "planner", source));
    append(core::loadParams(p.robot, cfg, "robot", source));
    append(core::loadParams(p.roadmap, cfg, "roadmap", source));
    append(core::loadParams(p.search, cfg, "search", source));
    append(core::loadParams(p.smoothing, cfg, "smoothing", source));
    *this = p;
    return w;
}

std::string PlannerParams::toIni() const
{
    return core::paramsToIni(planner, "planner") + "\n" + core::paramsToIni(robot, "robot") + "\n" +
           core::paramsToIni(roadmap, "roadmap") + "\n" + core::paramsToIni(search, "search") +
           "\n" + core::paramsToIni(smoothing, "smoothing");
}

}  // namespace marco::planner
