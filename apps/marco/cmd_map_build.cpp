// SPDX-License-Identifier: BSD-3-Clause
// marco map build RAWLOG --out MAP.gridmap.gz [--resolution MM] [--poses odometry|ground_truth|
// localized] [--map KNOWN] [--truth MAP] [--config F.ini] [--image IMG]: an occupancy grid
// built from a recording's sonars, scored against the true map when one is given.
#include "Cli.h"
#include "MapOptions.h"
#include "TerminalProgress.h"

#include <marco/core/IniFile.h>
#include <marco/core/Params.h>
#include <marco/core/Paths.h>
#include <marco/core/TextParse.h>
#include <marco/map/GridFiles.h>
#include <marco/mapping/MapScore.h>
#include <marco/mapping/RawlogMapping.h>
#include <marco/rawlog/ReplayRobot.h>
#include <tclap/CmdLine.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace marco::cli
{
namespace
{

/** The built map in grey (black obstacle, white free), the truth's walls over it green where
 *  found and red where missed, the floor it wrongly made an obstacle orange, and the path
 *  whose poses placed the echoes blue; north up, 4 pixels a cell. */
void writeScoreImage(const std::string& path, const mapping::ScoreCells& c,
                     const std::vector<mrpt::math::TPose2D>& robotPath)
{
    constexpr int kScale = 4;
    cv::Mat image(c.ny * kScale, c.nx * kScale, CV_8UC3);
    for (int j = 0; j < c.ny; ++j)
    {
        for (int i = 0; i < c.nx; ++i)
        {
            const std::size_t k = static_cast<std::size_t>(j) * c.nx + i;
            const auto grey = static_cast<unsigned char>(std::lround(c.built[k] * 255));
            cv::Vec3b colour(grey, grey, grey);
            switch (c.verdicts[k])
            {
                case mapping::CellVerdict::WallFound:
                    colour = {0, 170, 0};
                    break;
                case mapping::CellVerdict::WallMissed:
                    colour = {0, 0, 230};
                    break;
                case mapping::CellVerdict::FloorOccupied:
                    colour = {0, 140, 255};
                    break;
                default:
                    break;
            }
            const int row = (c.ny - 1 - j) * kScale;
            image(cv::Rect(i * kScale, row, kScale, kScale)).setTo(cv::Scalar(colour));
        }
    }
    std::vector<cv::Point> line;
    for (const auto& p : robotPath)
    {
        line.emplace_back(
            static_cast<int>(std::lround((p.x - c.x0) / c.resolution * kScale)),
            static_cast<int>(std::lround(c.ny * kScale - (p.y - c.y0) / c.resolution * kScale)));
    }
    cv::polylines(image, line, false, cv::Scalar(230, 90, 0), 1, cv::LINE_AA);
    if (!cv::imwrite(path, image))
    {
        throw core::InputError(path, 0, "--score-image: cannot write the image");
    }
}

std::string percent(double share)
{
    return core::formatNumber(share * 100, 1) + " %";
}
}  // namespace

static void printMapScore(std::ostream& o, const mapping::MapScore& s,
                          const mapping::ScoreParams& p)
{
    o << "against the true map: walls found within "
      << core::formatNumber(p.wall_tolerance * 1000, 0) << " mm " << percent(s.wallShare()) << " ("
      << s.walls_found << " of " << s.wall_cells << " cells), free floor marked occupied "
      << percent(s.falseShare()) << " (" << s.free_marked_occupied << " of " << s.reachable_cells
      << "), reachable floor explored " << percent(s.exploredShare()) << "\n";
}

int mapBuild(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Builds an occupancy grid from a recording's sonars with MRPT's sonar cone model "
                "(COccupancyGridMap2D::insertObservation), each echo placed where the robot was "
                "when its sonar fired: by the wheels' odometry, the simulator's ground truth, or "
                "the sonar localiser's estimate on a known map (--map). The map is written as "
                "OUT's extension says (.gridmap, .gridmap.gz, .yaml, .png) and loads back like "
                "any map. With --truth, it is scored against the true map: the walls found, "
                "the free floor marked occupied and the floor explored.",
                ' ', MARCO_VERSION);
            TCLAP::UnlabeledValueArg<std::string> file("RAWLOG", "The rawlog", true, "", "F.rawlog",
                                                       cmd);
            TCLAP::ValueArg<std::string> outArg("", "out", "The map to write", true, "",
                                                "MAP.gridmap.gz", cmd);
            TCLAP::ValueArg<double> resolution(
                "", "resolution", "Cell of the built grid, mm (default 50)", false, 0.0, "MM", cmd);
            TCLAP::ValueArg<std::string> poses(
                "", "poses",
                "The poses that place the echoes: odometry (default), calibrated (the odometry "
                "with its turns' scale and its heading's drift found from the run's own echoes), "
                "ground_truth (a simulator's) or localized (the sonar localiser's on --map)",
                false, "", "odometry|calibrated|ground_truth|localized", cmd);
            TCLAP::ValueArg<std::string> knownArg(
                "", "map", "For --poses localized: the map to localise on", false, "", "MAP", cmd);
            TCLAP::ValueArg<std::string> truthArg(
                "", "truth", "Score the built map against this true map", false, "", "MAP", cmd);
            TCLAP::ValueArg<std::string> imageArg(
                "", "image", "Also draw the built map (black obstacles, white free, grey unknown)",
                false, "", "IMG.png", cmd);
            TCLAP::ValueArg<std::string> scoreImage(
                "", "score-image",
                "With --truth: draw the score (the truth's walls green where found, red where "
                "missed; floor marked occupied orange) and the robot's path (blue) over the built "
                "map",
                false, "", "IMG.png", cmd);
            TCLAP::SwitchArg quiet("q", "quiet", "No progress bar", cmd);
            MapOptions options(cmd, /*with_resolution=*/false,
                               "INI file: [mapping] (see config/mapping.ini), [localization] and "
                               "[raster]",
                               {"mapping", "localization"});
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            const std::string& out = outArg.getValue();
            if (!endsWithNoCase(out, ".gridmap") && !endsWithNoCase(out, ".gridmap.gz") &&
                !endsWithNoCase(out, ".yaml") && !endsWithNoCase(out, ".png"))
            {
                inv.err << inv.name << ": cannot tell the output format from " << out
                        << ": end it in .gridmap, .gridmap.gz, .yaml or .png\n";
                return kBadInput;
            }
            for (const auto& input : {file.getValue(), knownArg.getValue(), truthArg.getValue()})
            {
                if (!input.empty() && core::samePath(out, input))
                {
                    throw core::InputError(out, 0, "--out is an input: it would be overwritten");
                }
            }
            if (imageArg.isSet())
            {
                checkImageOutput(imageArg.getValue(), "--image", {file.getValue(), out});
            }
            if (scoreImage.isSet())
            {
                if (!truthArg.isSet())
                {
                    inv.err << inv.name << ": --score-image draws the score: give --truth too\n";
                    return kBadInput;
                }
                checkImageOutput(scoreImage.getValue(), "--score-image",
                                 {file.getValue(), out, imageArg.getValue()});
            }
            options.resolve(inv);
            mapping::MappingParams params;
            localize::LocalizeParams localizeParams;
            if (!options.configPath().empty())
            {
                const core::IniFile ini(options.configPath());
                for (const auto& w :
                     core::loadParams(params, ini.cfg(), "mapping", options.configPath()))
                {
                    inv.err << w.str() << "\n";
                }
                for (const auto& w : core::loadParams(localizeParams, ini.cfg(), "localization",
                                                      options.configPath()))
                {
                    inv.err << w.str() << "\n";
                }
            }
            const auto setFlag = [&](const char* key, const std::string& text, const char* flag)
            {
                if (const std::string why = core::setParamFromText(params, key, text); !why.empty())
                {
                    throw core::InputError("", 0, std::string(flag) + ": " + why);
                }
            };
            if (resolution.isSet())
            {
                setFlag("resolution_mm", core::formatNumber(resolution.getValue(), 6),
                        "--resolution");
            }
            if (poses.isSet())
            {
                setFlag("poses", poses.getValue(), "--poses");
            }
            const bool localized = params.poses == mapping::PoseSource::Localized;
            if (localized != knownArg.isSet())
            {
                inv.err << inv.name
                        << (localized
                                ? ": --poses localized needs --map, the map to localise on\n"
                                : ": --map is the map to localise on, for --poses localized\n");
                return kBadInput;
            }

            std::optional<map::Raster> known, truth;
            if (knownArg.isSet())
            {
                known = map::rasterize(loadWorld(knownArg.getValue(), options, inv),
                                       options.rasterParams());
            }
            if (truthArg.isSet())
            {
                truth = map::rasterize(loadWorld(truthArg.getValue(), options, inv),
                                       options.rasterParams());
            }
            rawlog::ReadResult log = rawlog::readRawlog(file.getValue());
            if (log.error)
            {
                inv.err << "warning: " << *log.error << "\n";
            }
            rawlog::ReplayRobot replay(std::move(log));
            const mrpt::math::TPose2D start = replay.state().odometry;
            std::optional<localize::Localizer> localizer;
            if (known)
            {
                localizer.emplace(*known, localizeParams);
                localizer->track(start);
            }
            mapping::SonarMapper mapper(params);
            auto progress = TerminalProgress::forStderr(quiet.getValue());
            const mapping::BuildResult r = [&]
            {
                try
                {
                    return mapping::buildFromRecording(
                        replay, replay.duration(), mapper, localizer ? &*localizer : nullptr, 0.1,
                        [&](double share) { progress.report("map build", share); });
                }
                catch (const core::InputError& e)  // (what the recording lacks: by its file)
                {
                    throw core::InputError(file.getValue(), 0, e.diagnostic().message);
                }
            }();
            progress.finish();
            if (r.echoes == 0)
            {
                throw core::InputError(file.getValue(), 0,
                                       "no sonar echo within " +
                                           core::formatNumber(params.max_range * 1000, 0) +
                                           " mm in the recording: nothing to build a map from");
            }
            const mrpt::maps::COccupancyGridMap2D grid = mapper.finalMap();
            if (endsWithNoCase(out, ".yaml"))
            {
                map::saveRosMap(grid, out);
            }
            else if (endsWithNoCase(out, ".png"))
            {
                map::saveImageMap(grid, out);
            }
            else
            {
                map::saveGridmap(grid, out);
            }
            auto& o = inv.out;
            o << file.getValue() << ": " << core::formatNumber(r.duration, 1) << " s, " << r.echoes
              << " echoes inserted, placed by " << mapping::poseSourceName(params.poses) << "\n";
            if (r.calibration)
            {
                const auto& c = *r.calibration;
                o << "odometry calibrated on " << c.echoes << " echoes: it measures turns "
                  << core::formatNumber((c.turn_scale - 1) * 100, 2)
                  << " % too large; the echoes' entropy " << core::formatNumber(c.entropy_before, 3)
                  << " -> " << core::formatNumber(c.entropy, 3) << " nats\n";
            }
            o << out << ": " << grid.getSizeX() << " x " << grid.getSizeY() << " cells of "
              << core::formatNumber(grid.getResolution() * 1000, 0) << " mm, x "
              << core::formatNumber(grid.getXMin() * 1000, 0) << " to "
              << core::formatNumber(grid.getXMax() * 1000, 0) << " mm, y "
              << core::formatNumber(grid.getYMin() * 1000, 0) << " to "
              << core::formatNumber(grid.getYMax() * 1000, 0) << " mm\n";
            if (imageArg.isSet())
            {
                map::saveImageMap(grid, imageArg.getValue());
                o << "image: " << imageArg.getValue() << "\n";
            }
            if (truth)
            {
                const mapping::ScoreParams sp;
                const mapping::MapScore score =
                    mapping::scoreMap(grid, *truth, start.translation(), sp, scoreImage.isSet());
                printMapScore(o, score, sp);
                if (score.cells)
                {
                    writeScoreImage(scoreImage.getValue(), *score.cells, r.path);
                    o << "score image: " << scoreImage.getValue() << "\n";
                }
            }
            return kOk;
        });
}

}  // namespace marco::cli
