// SPDX-License-Identifier: BSD-3-Clause
// The mission's outputs: the report JSON and the thesis' saved image.
#include <marco/core/TextParse.h>
#include <marco/map/GridFiles.h>
#include <marco/map/MapLoader.h>
#include <marco/mission/Mission.h>
#include <marco/render/MapCanvas.h>
#include <marco/robot/Pioneer2DX.h>
#include <mrpt/core/bits_math.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace marco::mission
{
namespace
{
double round1(double v)
{
    return std::round(v * 10) / 10;
}
double round3(double v)
{
    return std::round(v * 1000) / 1000;
}
nlohmann::json pose(const mrpt::math::TPose2D& p)
{
    return {round1(p.x * 1000), round1(p.y * 1000), round1(mrpt::RAD2DEG(p.phi))};
}
nlohmann::json sample(const TrajectorySample& s)
{
    return {round3(s.t), round1(s.pose.x * 1000), round1(s.pose.y * 1000),
            round1(mrpt::RAD2DEG(s.pose.phi))};
}
}  // namespace

nlohmann::json reportJson(const MissionReport& r)
{
    nlohmann::json j;
    j["done"] = r.done;
    j["reached"] = r.reached;
    j["outcome"] = r.outcome;
    j["failure"] = follow::failureKey(r.failure);
    j["time_s"] = round3(r.time_s);
    j["path_length_mm"] = round1(r.path_length_mm);
    j["max_deviation_mm"] = round1(r.max_deviation_mm);
    j["mean_deviation_mm"] = round1(r.mean_deviation_mm);
    j["collisions"] = r.collisions;
    auto& contacts = j["contacts"] = nlohmann::json::array();
    for (const auto& c : r.contacts)
    {
        contacts.push_back(sample(c));
    }
    j["min_clearance_mm"] = round1(r.min_clearance_mm);
    j["braking_events"] = r.braking_events;
    j["final_pose"] = pose(r.final_pose);
    j["poses"] = r.ground_truth ? "ground_truth" : "odometry";
    auto& goals = j["goals"] = nlohmann::json::array();
    for (const auto& leg : r.legs)
    {
        goals.push_back({{"goal", {round1(leg.goal.x * 1000), round1(leg.goal.y * 1000)}},
                         {"planned", leg.planned},
                         {"reached", leg.reached},
                         {"planned_length_mm", round1(leg.planned_length_mm)},
                         {"time_s", round3(leg.time_s)},
                         {"replans", leg.replans},
                         {"message", leg.message}});
    }
    auto& behaviours = j["behaviours"] = nlohmann::json::object();
    for (const auto& b : r.behaviours)
    {
        auto spells = nlohmann::json::array();
        for (const auto& [from, to] : b.engaged)
        {
            spells.push_back({round3(from), round3(to)});
        }
        behaviours[b.name] = {{"active_s", round3(b.active_s)},
                              {"max_activity", round3(b.max_activity)},
                              {"mean_activity", round3(b.mean_activity)},
                              {"engaged", spells}};
    }
    auto& trajectory = j["trajectory"] = nlohmann::json::array();
    for (const auto& s : r.trajectory)
    {
        trajectory.push_back(sample(s));
    }
    if (r.head)
    {
        const HeadReport& h = *r.head;
        j["head"] = {{"address", h.address},
                     {"connection", h.connection},
                     {"pan_deg", round3(mrpt::RAD2DEG(h.pan))},
                     {"tilt_deg", round3(mrpt::RAD2DEG(h.tilt))},
                     {"errors", h.errors},
                     {"last_error", h.last_error}};
    }
    if (r.camera)
    {
        const CameraReport& c = *r.camera;
        j["camera"] = {{"source", c.source},
                       {"fps", c.fps},
                       {"frames_grabbed", c.grabbed},
                       {"frames_recorded", c.recorded},
                       {"frames_segmented", c.segmented},
                       {"mean_marked_fraction", round3(c.mean_marked_fraction)},
                       {"errors", c.errors},
                       {"last_error", c.last_error}};
    }
    if (!r.estimated_trajectory.empty())
    {
        auto& estimated = j["estimated_trajectory"] = nlohmann::json::array();
        for (const auto& s : r.estimated_trajectory)
        {
            estimated.push_back(sample(s));
        }
    }
    if (r.built_map)
    {
        nlohmann::json b = {
            {"echoes", r.built_map->echoes},
            {"cells", {r.built_map->grid->getSizeX(), r.built_map->grid->getSizeY()}},
            {"resolution_mm", round1(r.built_map->grid->getResolution() * 1000)}};
        if (const auto& c = r.built_map->calibration)
        {
            b["odometry_turn_error_pct"] = std::round((c->turn_scale - 1) * 1e4) / 100;
        }
        if (const auto& s = r.built_map->score)
        {
            b["walls_found_pct"] = round1(s->wallShare() * 100);
            b["free_marked_occupied_pct"] = round1(s->falseShare() * 100);
            b["explored_pct"] = round1(s->exploredShare() * 100);
        }
        j["built_map"] = b;
    }
    if (r.pose_error)
    {
        j["pose_error_mm"] = {{"max", round1(r.pose_error->max_mm)},
                              {"mean", round1(r.pose_error->mean_mm)},
                              {"rms", round1(r.pose_error->rms_mm)}};
    }
    j["log"] = r.log;
    return j;
}

void writeMissionImage(const MissionSpec& spec, const MissionReport& r, const std::string& path)
{
    std::shared_ptr<const map::Raster> loaded = r.map;
    if (!loaded)
    {
        core::Diagnostics warnings;
        loaded = std::make_shared<const map::Raster>(
            map::rasterize(map::loadMapOrThrow(spec.map, {}, warnings), spec.raster));
    }
    const map::Raster& raster = *loaded;
    // at least 800 pixels across, so that the paths show on a fine grid as on a coarse one
    const int width = static_cast<int>(std::max(800u, std::min(raster.width(), 2000u)));
    const int height = static_cast<int>(
        std::lround(width * static_cast<double>(raster.height()) / raster.width()));
    render::MapCanvas canvas(raster, width, height);
    if (r.world)
    {
        canvas.drawForbidden(*r.world);
    }
    const int thickness = canvas.lineThickness();
    for (const auto& leg : r.legs)
    {
        canvas.drawPolyline(leg.curve, cv::Scalar(220, 120, 0), thickness, false,
                            "planned curve");  // blue
    }
    const int dot = std::max(2, thickness);
    const auto drawDots = [&](const std::vector<TrajectorySample>& poses, const cv::Scalar& colour)
    {
        mrpt::math::TPoint2D lastDot(1e9, 1e9);
        for (const auto& s : poses)
        {
            const mrpt::math::TPoint2D p(s.pose.x, s.pose.y);
            if ((p - lastDot).norm() >= 0.05)  // dots 50 mm apart
            {
                canvas.drawDot(p, dot, colour);
                lastDot = p;
            }
        }
    };
    const cv::Scalar estimatedColour(0, 170, 0);  // green, under the red of the truth
    drawDots(r.estimated_trajectory, estimatedColour);
    if (!r.estimated_trajectory.empty())
    {
        canvas.addLegend("estimated path", estimatedColour, render::LegendSymbol::Dots);
    }
    drawDots(r.trajectory, cv::Scalar(0, 0, 220));  // the robot's red dots
    if (!r.trajectory.empty())
    {
        canvas.addLegend("path followed", cv::Scalar(0, 0, 220), render::LegendSymbol::Dots);
        using namespace robot::pioneer2dx;
        canvas.drawFootprint(r.final_pose, {{kBodyFront, kWidth / 2},
                                            {kBodyRear, kWidth / 2},
                                            {kBodyRear, -kWidth / 2},
                                            {kBodyFront, -kWidth / 2}});
    }
    for (const auto& c : r.contacts)
    {
        canvas.drawContact(c.pose.translation());
    }
    for (std::size_t i = 0; i < spec.goals.size(); ++i)
    {
        canvas.drawGoal(spec.goals[i], std::to_string(i + 1), "");
    }
    const auto start = !r.trajectory.empty() ? std::optional(r.trajectory.front().pose)
                       : spec.start          ? spec.start
                       : r.world             ? r.world->start
                                             : std::nullopt;
    if (start)
    {
        canvas.drawStart(*start);
    }
    const std::string contacts =
        std::to_string(r.collisions) + (r.collisions == 1 ? " contact" : " contacts");
    if (spec.goals.empty())
    {
        canvas.addCaption(r.outcome);
    }
    else
    {
        const auto reached =
            std::count_if(r.legs.begin(), r.legs.end(), [](const Leg& l) { return l.reached; });
        canvas.addCaption("reached " + std::to_string(reached) + "/" +
                          std::to_string(spec.goals.size()) + " goals in " +
                          core::formatNumber(r.time_s, 1) + " s, " + contacts);
        if (!r.done)
        {
            canvas.addCaption(r.outcome);
        }
    }
    namespace fs = std::filesystem;
    const fs::path p(path);
    if (p.has_parent_path())
    {
        fs::create_directories(p.parent_path());
    }
    canvas.save(path);
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    fs::path other = p;
    other.replace_extension(ext == ".png" ? ".tiff" : ".png");
    canvas.save(other.string());
}

std::string builtMapBeside(const std::string& report)
{
    return std::filesystem::path(report).replace_extension("").string() + ".gridmap.gz";
}

std::string builtMapPicture(const std::string& built_map)
{
    std::filesystem::path p(built_map);
    if (p.extension() == ".gz")
    {
        p.replace_extension("");
    }
    return p.string() + ".png";
}

void writeOutputs(const MissionSpec& spec, const MissionReport& report)
{
    if (!spec.report.empty())
    {
        const std::filesystem::path p(spec.report);
        if (p.has_parent_path())
        {
            std::filesystem::create_directories(p.parent_path());
        }
        core::writeFile(spec.report, reportJson(report).dump(1) + "\n");
    }
    if (!spec.image.empty())
    {
        writeMissionImage(spec, report, spec.image);
    }
    if (report.built_map && !spec.built_map.empty())
    {
        map::saveGridmap(*report.built_map->grid, spec.built_map);
        map::saveImageMap(*report.built_map->grid, builtMapPicture(spec.built_map));
    }
}

}  // namespace marco::mission
