// SPDX-License-Identifier: BSD-3-Clause
// marco replay F.rawlog [--speed X] [--max-gap S] [--image F.png [--map WORLD]] [--frames DIR]:
// plays a rawlog as a robot and says what it held, per sensor as `rawlog-edit --info` does;
// the camera frames it plays can be written as PNG files, and the head's last angles are shown.
#include "Cli.h"
#include "TerminalProgress.h"

#include <marco/core/TextParse.h>
#include <marco/map/MapLoader.h>
#include <marco/pacing/RealTimeRunner.h>
#include <marco/rawlog/ReplayRobot.h>
#include <marco/render/MapCanvas.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <tclap/CmdLine.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

namespace marco::cli
{
namespace
{
/** UNIX seconds as "2011-08-28 13:56:38.988" (UTC). */
std::string utc(double t)
{
    const auto whole = static_cast<std::time_t>(std::floor(t));
    std::tm tm{};
    gmtime_r(&whole, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
    const int ms = std::min(999, static_cast<int>(std::lround((t - std::floor(t)) * 1000)));
    std::ostringstream o;
    o << buf << "." << std::setw(3) << std::setfill('0') << ms;
    return o.str();
}

/** "2.8 years", "3.5 days", "12 s": a span for people. */
std::string span(double s)
{
    if (s >= 365.25 * 86400)
    {
        return core::formatNumber(s / (365.25 * 86400), 1) + " years";
    }
    if (s >= 86400)
    {
        return core::formatNumber(s / 86400, 1) + " days";
    }
    if (s >= 3600)
    {
        return core::formatNumber(s / 3600, 1) + " h";
    }
    return core::formatNumber(s, 1) + " s";
}

/** The camera frames of a log in the order a ReplayRobot plays them (by time, file order where
 *  they tie). */
std::vector<mrpt::obs::CObservationImage::Ptr> imagesInPlayOrder(const rawlog::ReadResult& log)
{
    std::vector<std::pair<double, mrpt::obs::CObservationImage::Ptr>> timed;
    for (const auto& e : log.entries)
    {
        if (auto image = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(e.observation))
        {
            timed.emplace_back(e.time, std::move(image));
        }
    }
    std::stable_sort(timed.begin(), timed.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<mrpt::obs::CObservationImage::Ptr> out;
    for (auto& [t, image] : timed)
    {
        out.push_back(std::move(image));
    }
    return out;
}

/** Writes frames as DIR/LABEL_000000.png, numbered per label. */
class FrameWriter
{
public:
    explicit FrameWriter(std::filesystem::path dir) : m_dir(std::move(dir)) {}
    void write(const mrpt::obs::CObservationImage& obs)
    {
        const std::string label = obs.sensorLabel.empty() ? "image" : obs.sensorLabel;
        char number[16];
        std::snprintf(number, sizeof number, "_%06zu.png", m_counts[label]++);
        const std::string path = (m_dir / (label + number)).string();
        if (!obs.image.saveToFile(path))
        {
            throw std::runtime_error("cannot write " + path);
        }
        ++m_written;
    }
    std::size_t written() const { return m_written; }

private:
    std::filesystem::path m_dir;
    std::map<std::string, std::size_t> m_counts;
    std::size_t m_written{0};
};

/** A free canvas around the trajectory, with a 1 m margin, about 800 pixels across. */
map::Raster blankAround(const std::vector<mrpt::math::TPose2D>& points)
{
    double x0 = points.front().x, x1 = x0, y0 = points.front().y, y1 = y0;
    for (const auto& p : points)
    {
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
        y1 = std::max(y1, p.y);
    }
    const double margin = 1.0;
    const double side = std::max(x1 - x0, y1 - y0) + 2 * margin;
    const double resolution = std::max(0.01, side / 800);
    map::Raster r;
    r.grid.setSize(static_cast<float>(x0 - margin), static_cast<float>(x1 + margin),
                   static_cast<float>(y0 - margin), static_cast<float>(y1 + margin),
                   static_cast<float>(resolution), 1.0f);
    r.classes.assign(std::size_t{r.width()} * r.height(), map::CellClass::Free);
    return r;
}

void printSensors(std::ostream& o, const rawlog::ReadResult& log)
{
    std::size_t labelWidth = 6, classWidth = 5;
    const auto shortName = [](const std::string& c)
    {
        const std::string ns = "mrpt::obs::";
        return c.rfind(ns, 0) == 0 ? c.substr(ns.size()) : c;
    };
    for (const auto& s : log.sensors)
    {
        labelWidth = std::max(labelWidth, s.label.size());
        classWidth = std::max(classWidth, shortName(s.class_name).size());
    }
    o << "per sensor:\n  " << std::left << std::setw(static_cast<int>(labelWidth)) << "label"
      << "  " << std::setw(static_cast<int>(classWidth)) << "class" << std::right << std::setw(8)
      << "count"
      << "  first (UTC)              last (UTC)               " << std::setw(10) << "span s"
      << std::setw(10) << "rate Hz"
      << "\n";
    for (const auto& s : log.sensors)
    {
        o << "  " << std::left << std::setw(static_cast<int>(labelWidth))
          << (s.label.empty() ? "-" : s.label) << "  " << std::setw(static_cast<int>(classWidth))
          << shortName(s.class_name) << std::right << std::setw(8) << s.count << "  ";
        if (s.stamped > 0)
        {
            o << utc(s.first) << "  " << utc(s.last) << "  " << std::setw(10)
              << core::formatNumber(s.last - s.first, 3) << std::setw(10)
              << (s.rate() > 0 ? core::formatNumber(s.rate(), 3) : "-") << "\n";
        }
        else
        {
            o << "(no timestamps)\n";
        }
    }
}
}  // namespace

int replay(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Plays a rawlog (ours or MRPT's, either format) as a robot, and prints a summary: "
                "records per class and per sensor (label, class, count, first and last time, rate, "
                "as rawlog-edit --info), and the odometry travelled.",
                ' ', MARCO_VERSION);
            TCLAP::UnlabeledValueArg<std::string> file("RAWLOG", "The rawlog", true, "", "F.rawlog",
                                                       cmd);
            TCLAP::ValueArg<double> speedArg(
                "", "speed",
                "Recorded seconds per second: 1 plays in real time (default 0: as fast "
                "as possible)",
                false, 0.0, "X", cmd);
            TCLAP::ValueArg<double> gapArg(
                "", "max-gap",
                "Silences between records longer than this are played as this long, s "
                "(default " +
                    core::formatNumber(rawlog::ReplayRobot::kDefaultMaxGap) + ")",
                false, rawlog::ReplayRobot::kDefaultMaxGap, "S", cmd);
            TCLAP::ValueArg<std::string> imageArg(
                "", "image",
                "Draw the odometry's trajectory to OUT.png (on --map, or on a blank "
                "canvas around it)",
                false, "", "OUT.png", cmd);
            TCLAP::ValueArg<std::string> mapArg("", "map",
                                                "Map to draw the trajectory on (default: none)",
                                                false, "", "WORLD", cmd);
            TCLAP::ValueArg<std::string> framesArg(
                "", "frames",
                "Write each camera frame played (CObservationImage) to DIR as LABEL_000000.png, "
                "numbered per label",
                false, "", "DIR", cmd);
            TCLAP::SwitchArg quiet("q", "quiet", "No progress bar", cmd);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            if (!(speedArg.getValue() >= 0) || !std::isfinite(speedArg.getValue()))
            {
                inv.err << inv.name << ": --speed must be 0 (as fast as possible) or more\n";
                return kBadInput;
            }
            if (!(gapArg.getValue() > 0) || !std::isfinite(gapArg.getValue()))
            {
                inv.err << inv.name << ": --max-gap must be a positive number of seconds\n";
                return kBadInput;
            }
            if (mapArg.isSet() && !imageArg.isSet())
            {
                inv.err << inv.name << ": --map is what --image draws on: give --image too\n";
                return kBadInput;
            }
            if (imageArg.isSet())
            {
                checkImageOutput(imageArg.getValue(), "--image",
                                 {file.getValue(), mapArg.getValue()});
            }
            std::optional<FrameWriter> frames;
            if (framesArg.isSet())
            {
                const std::filesystem::path dir(framesArg.getValue());
                std::error_code ec;
                if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
                {
                    throw core::InputError(framesArg.getValue(), 0,
                                           "--frames: not a folder (give the folder to write "
                                           "the frames into)");
                }
                std::filesystem::create_directories(dir, ec);
                if (ec)
                {
                    throw core::InputError(framesArg.getValue(), 0,
                                           "--frames: cannot make the folder: " + ec.message());
                }
                frames.emplace(dir);
            }
            // the map first: a bad one is found before the replay
            std::optional<map::Raster> mapRaster;
            if (mapArg.isSet())
            {
                core::Diagnostics warnings;
                mapRaster = map::rasterize(map::loadMapOrThrow(mapArg.getValue(), {}, warnings));
                for (const auto& w : warnings)
                {
                    inv.err << w.str() << "\n";
                }
            }
            rawlog::ReadResult log = rawlog::readRawlog(file.getValue());
            if (log.error)
            {
                inv.err << "warning: " << *log.error << "\n";
            }
            rawlog::ReadResult summary;  // what is printed: all but the entries, which are played
            summary.counts = log.counts;
            summary.records = log.records;
            summary.duration = log.duration;
            summary.first_time = log.first_time;
            summary.last_time = log.last_time;
            summary.sensors = log.sensors;
            const bool odometry = rawlog::hasOdometry(log);
            const std::size_t entries = log.entries.size();
            const auto images =
                frames ? imagesInPlayOrder(log) : std::vector<mrpt::obs::CObservationImage::Ptr>{};
            const double speed = speedArg.getValue();
            // update() time is recorded time: the runner below plays it at --speed
            rawlog::ReplayRobot robot(std::move(log), 1.0, gapArg.getValue());
            for (const auto& g : robot.gaps())
            {
                inv.err << "warning: " << file.getValue() << ": nothing recorded for "
                        << span(g.to - g.from) << " between " << utc(summary.first_time + g.from)
                        << " and " << utc(summary.first_time + g.to) << " UTC; played as "
                        << core::formatNumber(gapArg.getValue()) << " s (--max-gap)\n";
            }

            auto progress = TerminalProgress::forStderr(quiet.getValue());
            pacing::RunnerParams pace;
            pace.period_s = 0.05;  // s of played time per step
            pace.speed = speed;    // 0: as fast as possible
            pacing::RealTimeRunner runner(pace);
            std::vector<mrpt::math::TPose2D> trajectory;
            const auto writeFramesPlayed = [&]
            {
                while (frames && frames->written() < robot.imagesPlayed() &&
                       frames->written() < images.size())
                {
                    frames->write(*images[frames->written()]);
                }
            };
            runner.run(
                [&](const pacing::CycleTiming&)
                {
                    const robot::RobotState s = robot.update(pace.period_s);
                    writeFramesPlayed();
                    if (odometry && (trajectory.empty() ||
                                     std::hypot(s.odometry.x - trajectory.back().x,
                                                s.odometry.y - trajectory.back().y) >= 0.01))
                    {
                        trajectory.push_back(s.odometry);
                    }
                    progress.report("replay", entries == 0
                                                  ? 1.0
                                                  : static_cast<double>(robot.played()) / entries);
                },
                [&] { return robot.finished(); });
            progress.finish();
            writeFramesPlayed();

            const robot::RobotState s = robot.state();
            auto& o = inv.out;
            o << file.getValue() << ": " << summary.records << " records, "
              << core::formatNumber(summary.duration, 2) << " s";
            if (summary.first_time > 0)
            {
                o << " (" << utc(summary.first_time) << " to " << utc(summary.last_time) << " UTC)";
            }
            if (!robot.gaps().empty())
            {
                o << ", played as " << core::formatNumber(robot.duration(), 2) << " s";
            }
            o << "\n";
            for (const auto& [name, n] : summary.counts)
            {
                o << "  " << std::left << std::setw(44) << name << std::right << std::setw(8) << n
                  << "\n";
            }
            printSensors(o, summary);
            o << "odometry: " << core::formatNumber(robot.pathLength(), 3)
              << " m travelled, ending at (" << core::formatNumber(s.odometry.x * 1000, 0) << ", "
              << core::formatNumber(s.odometry.y * 1000, 0) << ") mm, "
              << core::formatNumber(s.odometry.phi * 180 / M_PI, 1) << " deg\n";
            o << "laser scans played: " << robot.scansPlayed() << "\n";
            if (robot.imagesPlayed() > 0)
            {
                o << "camera frames played: " << robot.imagesPlayed() << "\n";
            }
            if (frames)
            {
                o << "frames: " << frames->written() << " written to " << framesArg.getValue()
                  << "\n";
            }
            if (const auto& head = robot.head())
            {
                o << "head: pan " << core::formatNumber(mrpt::RAD2DEG(head->pan.position), 1)
                  << " deg, tilt " << core::formatNumber(mrpt::RAD2DEG(head->tilt.position), 1)
                  << " deg at the last PTU record\n";
            }
            if (imageArg.isSet())
            {
                if (trajectory.empty())
                {
                    inv.err << "warning: " << file.getValue()
                            << " has no odometry: no trajectory to draw, " << imageArg.getValue()
                            << " not written\n";
                }
                else
                {
                    const map::Raster raster =
                        mapRaster ? std::move(*mapRaster) : blankAround(trajectory);
                    const int width =
                        static_cast<int>(std::max(800u, std::min(raster.width(), 2000u)));
                    const int height = static_cast<int>(
                        std::lround(width * static_cast<double>(raster.height()) / raster.width()));
                    render::MapCanvas canvas(raster, width, height);
                    render::drawTrajectory(canvas, trajectory, {}, {0, 0, 220}, "odometry");
                    canvas.save(imageArg.getValue());
                    o << "trajectory: " << trajectory.size() << " points drawn to "
                      << imageArg.getValue() << "\n";
                }
            }
            return kOk;
        });
}

}  // namespace marco::cli
