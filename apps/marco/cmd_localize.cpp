// SPDX-License-Identifier: BSD-3-Clause
// marco localize RAWLOG --map MAP [--global] [--start X,Y,DEG] [--config F.ini] [--out TRAJ.csv]
// [--image IMG]: a recorded run localised offline on a map with the sonar localiser, as a
// mission with [localization] enabled would have done it live; the error against the ground
// truth where the rawlog carries it.
#include "Cli.h"
#include "MapOptions.h"
#include "TerminalProgress.h"

#include <marco/core/IniFile.h>
#include <marco/core/Params.h>
#include <marco/core/Paths.h>
#include <marco/core/TextParse.h>
#include <marco/localize/OfflineLocalization.h>
#include <marco/mission/MissionSpec.h>
#include <marco/rawlog/ReplayRobot.h>
#include <marco/render/MapCanvas.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <tclap/CmdLine.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

namespace marco::cli
{
namespace
{
std::string mm(double m)
{
    return core::formatNumber(m * 1000, 0);
}

std::string deg(double rad)
{
    return core::formatNumber(mrpt::RAD2DEG(rad), 2);
}

/** What a recording must hold to be localised: odometry, and sonar echoes. */
void requireOdometryAndSonars(const rawlog::ReadResult& log, const std::string& path)
{
    const bool odometry = rawlog::hasOdometry(log);
    bool echoes = false;
    for (const auto& e : log.entries)
    {
        if (const auto r = std::dynamic_pointer_cast<mrpt::obs::CObservationRange>(e.observation);
            r && r->sensorLabel != "BUMPERS")
        {
            echoes = echoes || std::any_of(r->sensedData.begin(), r->sensedData.end(),
                                           [&](const auto& m)
                                           { return m.sensedDistance < r->maxSensorDistance; });
        }
    }
    if (!odometry)
    {
        throw core::InputError(path, 0, "no odometry in the recording: nothing to localise");
    }
    if (!echoes)
    {
        throw core::InputError(path, 0,
                               "no sonar echo in the recording (CObservationRange): the "
                               "localiser has nothing to weigh");
    }
}

/** The start refused when it is off the map or inside an obstacle: the map and the recording
 *  do not match. */
void requireStartOnFreeCell(const map::Raster& raster, const mrpt::math::TPose2D& start,
                            const std::string& what, const std::string& map_path)
{
    if (const std::string off = mission::offTheMap(raster, start.translation()); !off.empty())
    {
        throw core::InputError(map_path, 0,
                               what + " " + off + ": is this the map the run was recorded on?");
    }
    // (a point on the grid's far edge is in its last cell)
    const int cx = std::clamp(raster.grid.x2idx(start.x), 0, static_cast<int>(raster.width()) - 1);
    const int cy = std::clamp(raster.grid.y2idx(start.y), 0, static_cast<int>(raster.height()) - 1);
    if (raster.at(static_cast<unsigned>(cx), static_cast<unsigned>(cy)) != map::CellClass::Free)
    {
        throw core::InputError(map_path, 0,
                               what + " (" + mm(start.x) + ", " + mm(start.y) +
                                   ") mm is inside an obstacle of the map: is this the map the "
                                   "run was recorded on?");
    }
}

void writeCsv(const std::string& path, const localize::OfflineResult& r)
{
    std::ofstream f(path);
    if (!f)
    {
        throw core::InputError(path, 0, "--out: cannot create the file");
    }
    f << "time_s,x_mm,y_mm,heading_deg,converged,odometry_x_mm,odometry_y_mm,"
         "odometry_heading_deg,truth_x_mm,truth_y_mm,truth_heading_deg,error_mm\n";
    for (const auto& s : r.samples)
    {
        f << core::formatNumber(s.time, 3) << "," << mm(s.estimate.x) << "," << mm(s.estimate.y)
          << "," << deg(s.estimate.phi) << "," << (s.converged ? 1 : 0) << "," << mm(s.odometry.x)
          << "," << mm(s.odometry.y) << "," << deg(s.odometry.phi);
        if (s.truth)
        {
            f << "," << mm(s.truth->x) << "," << mm(s.truth->y) << "," << deg(s.truth->phi) << ","
              << mm(std::hypot(s.estimate.x - s.truth->x, s.estimate.y - s.truth->y));
        }
        else
        {
            f << ",,,,";
        }
        f << "\n";
    }
    if (!f.flush())
    {
        throw core::InputError(path, 0, "--out: cannot write the file (disk full?)");
    }
}

void drawImage(const std::string& path, const map::Raster& raster, const localize::OfflineResult& r)
{
    const int width = static_cast<int>(std::max(800u, std::min(raster.width(), 2000u)));
    const int height = static_cast<int>(
        std::lround(width * static_cast<double>(raster.height()) / raster.width()));
    render::MapCanvas canvas(raster, width, height);
    std::vector<mrpt::math::TPoint2D> odometry, truth;
    std::vector<mrpt::math::TPose2D> estimate;
    for (const auto& s : r.samples)
    {
        odometry.push_back(s.odometry.translation());
        estimate.push_back(s.estimate);
        if (s.truth)
        {
            truth.push_back(s.truth->translation());
        }
    }
    const int thickness = canvas.lineThickness();
    canvas.drawPolyline(odometry, cv::Scalar(220, 120, 0), thickness, false, "odometry");
    if (!truth.empty())
    {
        canvas.drawPolyline(truth, cv::Scalar(0, 0, 220), thickness, false, "ground truth");
    }
    render::drawTrajectory(canvas, estimate, {}, cv::Scalar(0, 170, 0), "estimate");
    canvas.save(path);
}
}  // namespace

int localizeRawlog(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Localises a recorded run on a map with the sonar localiser (libs/localize), as "
                "a mission with [localization] enabled does it live: tracking from the "
                "recording's first odometry pose (or --start), or globally (--global). Prints "
                "the filter's updates and time per update, and the estimate's error against "
                "the ground truth where the rawlog carries it (a simulator's), beside the "
                "odometry's.",
                ' ', MARCO_VERSION);
            TCLAP::UnlabeledValueArg<std::string> file("RAWLOG", "The rawlog", true, "", "F.rawlog",
                                                       cmd);
            TCLAP::ValueArg<std::string> mapArg("", "map", "The map the run was recorded on", true,
                                                "", "MAP", cmd);
            TCLAP::SwitchArg global(
                "", "global", "Global localisation: particles over the whole free space", cmd);
            TCLAP::ValueArg<std::string> startArg(
                "", "start",
                "Track from this pose in the map's frame, mm and degrees (default: the "
                "recording's first odometry pose)",
                false, "", "X,Y,DEG", cmd);
            TCLAP::ValueArg<std::string> outArg(
                "", "out",
                "Write the estimated trajectory as CSV (time, estimate, odometry, truth, "
                "error; 10 Hz)",
                false, "", "TRAJ.csv", cmd);
            TCLAP::ValueArg<std::string> imageArg(
                "", "image", "Draw the estimate, the odometry and the truth on the map", false, "",
                "IMG.png", cmd);
            TCLAP::SwitchArg quiet("q", "quiet", "No progress bar", cmd);
            MapOptions options(cmd, /*with_resolution=*/true,
                               "INI file: [localization] (see config/localize.ini) and [raster]",
                               {"localization"});
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            if (global.isSet() && startArg.isSet())
            {
                inv.err << inv.name << ": --global and --start exclude each other\n";
                return kBadInput;
            }
            if (imageArg.isSet())
            {
                checkImageOutput(imageArg.getValue(), "--image",
                                 {file.getValue(), mapArg.getValue()});
            }
            for (const auto& input : {file.getValue(), mapArg.getValue()})
            {
                if (outArg.isSet() && core::samePath(outArg.getValue(), input))
                {
                    throw core::InputError(outArg.getValue(), 0,
                                           "--out is an input: it would be overwritten");
                }
            }
            options.resolve(inv);
            localize::LocalizeParams params;
            if (!options.configPath().empty())
            {
                for (const auto& w :
                     core::loadParams(params, core::IniFile(options.configPath()).cfg(),
                                      "localization", options.configPath()))
                {
                    inv.err << w.str() << "\n";
                }
            }
            const map::World world = loadWorld(mapArg.getValue(), options, inv);
            const map::Raster raster = map::rasterize(world, options.rasterParams());

            rawlog::ReadResult log = rawlog::readRawlog(file.getValue());
            if (log.error)
            {
                inv.err << "warning: " << *log.error << "\n";
            }
            requireOdometryAndSonars(log, file.getValue());
            rawlog::ReplayRobot replay(std::move(log));
            const double duration = replay.duration();
            localize::Localizer localizer(raster, params);
            if (global.isSet())
            {
                localizer.global();
            }
            else
            {
                const bool given = startArg.isSet();
                const mrpt::math::TPose2D start =
                    given ? parsePoseMmDeg(startArg.getValue(), "--start")
                          : replay.state().odometry;
                requireStartOnFreeCell(raster, start,
                                       given ? "--start" : "the recording's first pose",
                                       mapArg.getValue());
                localizer.track(start);
            }

            auto progress = TerminalProgress::forStderr(quiet.getValue());
            const localize::OfflineResult r = localize::localizeOffline(
                replay, localizer, duration, {},
                [&](double share) { progress.report("localize", share); });
            progress.finish();

            auto& o = inv.out;
            o << file.getValue() << " on " << mapArg.getValue() << ": "
              << core::formatNumber(duration, 1) << " s, " << r.times.n << " filter updates, "
              << (r.times.n > 0 ? r.times.particles / r.times.n : 0) << " particles on average, "
              << core::formatNumber(r.times.mean() * 1000, 2) << " ms per update ("
              << core::formatNumber(r.times.max * 1000, 2) << " ms at most)\n";
            if (global.isSet())
            {
                o << (r.converged_at
                          ? "converged after " +
                                core::formatNumber(*r.converged_at - r.samples.front().time, 1) +
                                " s"
                          : std::string("never converged"))
                  << "\n";
            }
            if (!r.samples.empty())
            {
                const auto& last = r.samples.back();
                o << "final estimate: (" << mm(last.estimate.x) << ", " << mm(last.estimate.y)
                  << ") mm, " << core::formatNumber(mrpt::RAD2DEG(last.estimate.phi), 1) << " deg"
                  << (last.converged ? ", localised" : ", lost") << "\n";
            }
            if (r.estimate_error.n > 0)
            {
                const auto line = [&](const char* what, const localize::ErrorStats& e)
                {
                    o << "  " << what << ": max " << mm(e.max) << ", mean " << mm(e.mean())
                      << ", rms " << mm(e.rms()) << " mm\n";
                };
                o << "error against the ground truth (" << r.estimate_error.n << " samples):\n";
                line("estimate", r.estimate_error);
                line("odometry", r.odometry_error);
            }
            else
            {
                o << "no ground truth in the recording: no error measured\n";
            }
            if (outArg.isSet())
            {
                writeCsv(outArg.getValue(), r);
                o << "trajectory: " << r.samples.size() << " samples written to "
                  << outArg.getValue() << "\n";
            }
            if (imageArg.isSet())
            {
                drawImage(imageArg.getValue(), raster, r);
                o << "image: " << imageArg.getValue() << "\n";
            }
            return kOk;
        });
}

}  // namespace marco::cli
