// SPDX-License-Identifier: BSD-3-Clause
// pf-localization's inputs written from a recording, the program run, its output read back
// (see PfLocalization.h). What MRPT 2.5.8's pf-localization needs, as found by running it:
// - Maps only as .gridmap(.gz) or .simplemap; a .gridmap's own likelihood options win over the
//   INI's, so they are set on the grid before it is saved.
// - An observations-only rawlog: each CObservationOdometry (absolute) is differenced from the
//   one used last, and the increment, with [DummyOdometryParams]' Gaussian noise, moves the
//   particles at the next observation; every other observation is one update.
// - The INI keys it fails without: the five of [PF_options], particles_count, logOutput_dir,
//   init_PDF_mode, and [MetricMap] occupancyGrid_count = 1 for a .gridmap; 3DSceneFrequency = 0
//   crashes it (-1: no 3D scenes); experimentRepetitions > 1 shares one rawlog reader.
// - No file of estimates: they are the "PDF estimation: (x,y,phi_deg)" lines of its standard
//   output, and the time of each update is exec_times.txt in <logOutput_dir>_000_<particles>.
// - The ground truth only as "t x y phi" rows whose first two times are not whole seconds,
//   interpolated at a scan's time between rows at most 200 ms apart.
// - On an error it waits for a key: standard input from /dev/null.
//
// The likelihood (PfLikelihood): on recordings of the office curve (seeds 1 to 3, three runs
// each) the likelihood field with a lead ray before each echo gave pf-localization 61 to 74 mm
// of RMS error at 0.4 ms an update; ray tracing 77 to 118 mm at 27 ms; the field on the sparse
// scans as they are (one echo weighed) 155 to 323 mm. A sonar's echo comes from the nearest
// surface anywhere in its 25 deg cone, seldom from its axis: ray tracing compares the range
// along the axis with the map's and a wall seen obliquely at the cone's edge reads far short of
// it, while the field only asks how far the echo's point is from an obstacle. Ray tracing must
// also simulate each of the scan's 720 rays (an echo may fall on any), where the field looks up
// a cached value per echo. (Other settings did no better: field_sigma 80 or 300 mm, odometry
// noise from half to four times ours, 2000 particles at least.)
#include <marco/core/Diagnostic.h>
#include <marco/core/TextParse.h>
#include <marco/localize/PfLocalization.h>
#include <marco/localize/SonarScan.h>
#include <marco/rawlog/ReplayRobot.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/serialization/CArchive.h>
#include "CoarseGrid.h"

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace marco::localize
{
namespace fs = std::filesystem;
using mrpt::math::TPose2D;
using mrpt::poses::CPose2D;

namespace
{
constexpr const char* kMapFile = "map.gridmap.gz";
constexpr const char* kRawlogFile = "observations.rawlog";
constexpr const char* kTruthFile = "ground_truth.txt";
constexpr const char* kIniFile = "pf-localization.ini";
constexpr const char* kOutputPrefix = "out";
constexpr const char* kLogFile = "pf-localization.log";  // its standard output
constexpr const char* kErrFile = "pf-localization.err";  // its standard error
constexpr std::size_t kQuotedLines = 12;                 // of its output, in an error message
/** s: the clock of the files written when the recording carries no UNIX time (2001-09-09). */
constexpr double kDefaultEpoch = 1e9;

void setLikelihood(mrpt::maps::COccupancyGridMap2D& grid, const LocalizeParams& p,
                   PfLikelihood likelihood)
{
    auto& lo = grid.likelihoodOptions;
    lo.enableLikelihoodCache = true;
    if (likelihood == PfLikelihood::RayTracing)
    {
        lo.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmRayTracing;
        lo.rayTracing_decimation = 1;  // (an echo can be on any ray)
        lo.rayTracing_stdHit = static_cast<float>(p.field_sigma);
        return;
    }
    // our Localizer's values for its scan_field likelihood
    lo.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
    lo.LF_stdHit = static_cast<float>(p.field_sigma);
    lo.LF_zHit = static_cast<float>(p.field_hit);
    lo.LF_zRandom = static_cast<float>(p.field_random);
    lo.LF_maxRange = static_cast<float>(p.max_range);
    lo.LF_maxCorrsDistance = static_cast<float>(p.field_max_distance);
    lo.LF_decimation = 1;  // (MRPT's default, 5, weighs every fifth point of 10 or more)
    lo.LF_alternateAverageMethod = false;
}

void writeText(const std::string& path, const std::string& text)
{
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << text;
    if (!f.flush())
    {
        throw core::InputError(path, 0, "cannot write the file");
    }
}

/** A number as an INI value or a column of a text file: plain, locale-independent. */
std::string num(double v)
{
    return core::formatNumber(v, 9);
}

/** The ground truth's time column: six decimals, and never a whole second (pf-localization
 *  reads a file whose first times are whole as row indices). */
std::string truthTime(double t)
{
    double whole = 0;
    if (std::abs(std::modf(t, &whole)) < 5e-7)
    {
        t += 1e-6;
    }
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6f", t);
    return buf;
}

/** The MRPT Gaussian motion noise per update for pf-localization, whose INI sets only the
 *  constant terms (minStdXY, minStdPHI; the proportional ones stay at MRPT's defaults): chosen
 *  so that an update of update_distance straight ahead gets the spread ours gets. */
std::pair<double, double> dummyOdometryNoise(const LocalizeParams& p)
{
    const mrpt::obs::CActionRobotMovement2D::TMotionModelOptions::TOptions_GaussianModel mrpt;
    const double xy = p.motion_min_xy + (p.motion_xy_per_m - mrpt.a1) * p.update_distance;
    const double phi = p.motion_min_phi + (p.motion_phi_per_m - mrpt.a3) * p.update_distance;
    return {std::max(0.001, xy), std::max(DEG2RAD(0.05), phi)};
}

std::string iniText(const LocalizeParams& p, const TPose2D& start, std::size_t particles)
{
    const auto [stdXY, stdPhi] = dummyOdometryNoise(p);
    // a uniform box with our start's standard deviations (half-width √3 σ)
    const double halfXY = std::sqrt(3.0) * p.start_std_xy;
    const double halfPhi = RAD2DEG(std::sqrt(3.0) * p.start_std_phi);
    std::ostringstream s;
    s << "; pf-localization's configuration, written by marco (libs/localize/PfLocalization.cpp)\n"
         "; from the Localizer's parameters ([localization], config/localize.ini)\n"
      << "[KLD_options]\n"
      << "KLD_binSize_XY=" << num(p.kld_bin_xy) << "\n"
      << "KLD_binSize_PHI=" << num(RAD2DEG(p.kld_bin_phi)) << "\n"  // (in degrees)
      << "KLD_delta=" << num(p.kld_delta) << "\n"
      << "KLD_epsilon=" << num(p.kld_epsilon) << "\n"
      << "KLD_minSampleSize=" << p.kld_min << "\n"
      << "KLD_maxSampleSize=" << p.kld_max << "\n"
      << "KLD_minSamplesPerBin=0\n"
      << "\n[PF_options]\n"
      << "PF_algorithm=0\n"  // pfStandardProposal, as ours
      // (MRPT draws a changing number of particles only by multinomial resampling)
      << "resamplingMethod=" << (p.adaptive ? 0 : 3) << "\n"
      << "adaptiveSampleSize=" << (p.adaptive ? 1 : 0) << "\n"
      << "BETA=" << num(p.resample_below) << "\n"
      << "sampleSize=" << particles << "\n"  // (not used, but it must be there)
      << "\n[DummyOdometryParams]\n"
      << "minStdXY=" << num(stdXY) << "\n"
      << "minStdPHI=" << num(RAD2DEG(stdPhi)) << "\n"  // (in degrees)
      << "\n[LocalizationExperiment]\n"
      << "use_3D_poses=false\n"
      << "map_file=" << kMapFile << "\n"
      << "rawlog_file=" << kRawlogFile << "\n"
      << "ground_truth_path_file=" << kTruthFile << "\n"
      << "logOutput_dir=" << kOutputPrefix << "\n"
      << "3DSceneFrequency=-1\n"
      << "SAVE_STATS_ONLY=false\n"  // (true would leave out the estimates' lines)
      << "SHOW_PROGRESS_3D_REAL_TIME=false\n"
      << "experimentRepetitions=1\n"
      << "particles_count=" << particles << "\n"
      << "init_PDF_mode=1\n"
      << "init_PDF_min_x=" << num(start.x - halfXY) << "\n"
      << "init_PDF_max_x=" << num(start.x + halfXY) << "\n"
      << "init_PDF_min_y=" << num(start.y - halfXY) << "\n"
      << "init_PDF_max_y=" << num(start.y + halfXY) << "\n"
      << "init_PDF_min_yaw_deg=" << num(RAD2DEG(start.phi) - halfPhi) << "\n"
      << "init_PDF_max_yaw_deg=" << num(RAD2DEG(start.phi) + halfPhi) << "\n"
      << "\n[MetricMap]\n"
      << "occupancyGrid_count=1\n";
    return s.str();
}

std::string shellQuote(const std::string& s)
{
    std::string out = "'";
    for (const char c : s)
    {
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return out + "'";
}

/** The program's path: as given when it names a file, else the first executable of that name
 *  in PATH. */
std::optional<std::string> findProgram(const std::string& program)
{
    const auto executable = [](const fs::path& p)
    {
        std::error_code ec;
        const auto st = fs::status(p, ec);
        return !ec && fs::is_regular_file(st) &&
               (st.permissions() & (fs::perms::owner_exec | fs::perms::group_exec |
                                    fs::perms::others_exec)) != fs::perms::none;
    };
    if (program.find('/') != std::string::npos)
    {
        return executable(program) ? std::optional<std::string>(program) : std::nullopt;
    }
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':'))
    {
        const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
        if (executable(candidate))
        {
            return candidate.string();
        }
    }
    return std::nullopt;
}

/** The last lines of a file (none when it cannot be read). */
std::string lastLines(const std::string& path, std::size_t n)
{
    std::ifstream f(path);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(f, line))
    {
        if (!core::trim(line).empty())
        {
            lines.push_back(line);
        }
    }
    std::string out;
    for (std::size_t i = lines.size() > n ? lines.size() - n : 0; i < lines.size(); ++i)
    {
        out += "\n  " + lines[i];
    }
    return out;
}

/** The pose of a "PDF estimation: (x,y,phi_deg)" line (m, m, deg), or none. */
std::optional<TPose2D> parseEstimate(std::string_view line)
{
    constexpr std::string_view kTag = "PDF estimation: (";
    const auto at = line.find(kTag);
    if (at == std::string_view::npos)
    {
        return std::nullopt;
    }
    const auto open = at + kTag.size();
    const auto close = line.find(')', open);
    if (close == std::string_view::npos)
    {
        return std::nullopt;
    }
    const std::string_view inside = line.substr(open, close - open);
    const auto c1 = inside.find(',');
    const auto c2 = c1 == std::string_view::npos ? c1 : inside.find(',', c1 + 1);
    if (c2 == std::string_view::npos)
    {
        return std::nullopt;
    }
    std::string_view phi = core::trim(inside.substr(c2 + 1));
    if (phi.size() > 3 && phi.substr(phi.size() - 3) == "deg")
    {
        phi.remove_suffix(3);
    }
    const auto x = core::parseDouble(core::trim(inside.substr(0, c1)));
    const auto y = core::parseDouble(core::trim(inside.substr(c1 + 1, c2 - c1 - 1)));
    const auto p = core::parseDouble(phi);
    if (!x || !y || !p)
    {
        return std::nullopt;
    }
    return TPose2D(*x, *y, DEG2RAD(*p));
}
}  // namespace

double PfRun::meanUpdate() const
{
    double sum = 0;
    for (const double t : update_s)
    {
        sum += t;
    }
    return update_s.empty() ? 0.0 : sum / static_cast<double>(update_s.size());
}

double PfRun::maxUpdate() const
{
    return update_s.empty() ? 0.0 : *std::max_element(update_s.begin(), update_s.end());
}

double PfRun::meanParticles() const
{
    double sum = 0;
    for (const std::size_t n : particles)
    {
        sum += static_cast<double>(n);
    }
    return particles.empty() ? 0.0 : sum / static_cast<double>(particles.size());
}

PfInputs writePfLocalizationInputs(const rawlog::ReadResult& log, const map::Raster& raster,
                                   const std::string& folder, const LocalizeParams& params,
                                   const PfLocalizationParams& pf)
{
    params.validate();
    core::requireParam(pf.step > 0 && std::isfinite(pf.step), "step",
                       "must be a positive number of seconds");
    if (!rawlog::hasOdometry(log))
    {
        throw core::InputError("", 0,
                               "the recording has no odometry: nothing for pf-localization to "
                               "localise");
    }
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (!fs::is_directory(folder))
    {
        throw core::InputError(folder, 0,
                               "cannot create the folder for pf-localization's inputs" +
                                   (ec ? ": " + ec.message() : std::string()));
    }
    PfInputs in;
    in.folder = folder;
    in.map = (fs::path(folder) / kMapFile).string();
    in.rawlog = (fs::path(folder) / kRawlogFile).string();
    in.ground_truth = (fs::path(folder) / kTruthFile).string();
    in.ini = (fs::path(folder) / kIniFile).string();
    in.output_prefix = kOutputPrefix;
    in.particles = params.particles;

    // the map, with the likelihood in it
    {
        mrpt::maps::COccupancyGridMap2D grid = *detail::coarseGrid(raster, params.map_resolution);
        setLikelihood(grid, params, pf.likelihood);
        mrpt::io::CFileGZOutputStream f;
        if (!f.open(in.map))
        {
            throw core::InputError(in.map, 0, "cannot create the map file");
        }
        mrpt::serialization::archiveFrom(f) << grid;
    }

    // the recording replayed as localizeOffline replays it: the rings gathered as the
    // Localizer gathers them, a scan wherever it would update
    rawlog::ReplayRobot replay(log);
    const TPose2D start = pf.start.value_or(replay.state().odometry);
    const double epoch = log.first_time > 0 ? log.first_time : kDefaultEpoch;
    const auto stamp = [&](double t) { return mrpt::Clock::fromDouble(epoch + t); };
    mrpt::io::CFileOutputStream rawlogFile;
    if (!rawlogFile.open(in.rawlog))
    {
        throw core::InputError(in.rawlog, 0, "cannot create the rawlog");
    }
    auto out = mrpt::serialization::archiveFrom(rawlogFile);
    const auto writeOdometry = [&](const robot::RobotState& s)
    {
        mrpt::obs::CObservationOdometry odo;
        odo.sensorLabel = "ODOMETRY";
        odo.timestamp = stamp(s.time);
        odo.odometry = CPose2D(s.odometry);
        out << odo;
    };
    std::ostringstream truth;
    SonarScanBuilder ring(params.scan_rays, params.max_range);
    std::optional<TPose2D> odometryAtUpdate;
    const auto maxSteps = static_cast<std::size_t>(std::max(0.0, replay.duration()) / pf.step) + 10;
    for (std::size_t k = 0; k < maxSteps; ++k)
    {
        const robot::RobotState s = replay.update(pf.step);
        ring.add(s);
        if (!odometryAtUpdate)
        {
            odometryAtUpdate = s.odometry;
            writeOdometry(s);  // (the first: pf-localization's increments start from it)
        }
        else
        {
            const CPose2D increment = CPose2D(s.odometry) - CPose2D(*odometryAtUpdate);
            if (increment.norm() >= params.update_distance ||
                std::abs(increment.phi()) >= params.update_angle)
            {
                odometryAtUpdate = s.odometry;
                const mrpt::obs::CObservation2DRangeScan sparse = ring.take();
                mrpt::obs::CObservation2DRangeScan scan =
                    pf.likelihood == PfLikelihood::LikelihoodField ? scanForLikelihoodField(sparse)
                                                                   : sparse;
                for (std::size_t i = 0; i < sparse.getScanSize(); ++i)
                {
                    in.echoes += sparse.getScanRangeValidity(i) ? 1 : 0;
                }
                scan.timestamp = stamp(s.time);
                writeOdometry(s);
                out << scan;
                in.scan_times.push_back(s.time);
            }
        }
        // the truth at every step (pf-localization interpolates it between rows at most 200 ms
        // apart)
        if (s.ground_truth)
        {
            truth << truthTime(epoch + s.time) << " " << num(s.ground_truth->x) << " "
                  << num(s.ground_truth->y) << " " << num(s.ground_truth->phi) << "\n";
        }
        if (s.ended)
        {
            break;
        }
    }
    rawlogFile.close();
    writeText(in.ground_truth, truth.str());
    writeText(in.ini, iniText(params, start, in.particles));
    return in;
}

PfRun runPfLocalization(const PfInputs& inputs, const PfLocalizationParams& pf)
{
    const std::optional<std::string> program = findProgram(pf.program);
    if (!program)
    {
        throw core::InputError(pf.program, 0,
                               "MRPT's pf-localization program is not found (in PATH): run "
                               "scripts/install-deps.sh (Debian package mrpt-apps)");
    }
    core::requireParam(pf.timeout > 0 && std::isfinite(pf.timeout), "timeout",
                       "must be a positive number of seconds");
    const fs::path folder(inputs.folder);
    for (const std::string& f : {inputs.ini, inputs.rawlog, inputs.map})
    {
        if (!fs::is_regular_file(f))
        {
            throw core::InputError(f, 0, "pf-localization's input is missing");
        }
    }
    char outName[64];
    std::snprintf(outName, sizeof outName, "%s_000_%07u", inputs.output_prefix.c_str(),
                  static_cast<unsigned>(inputs.particles));
    PfRun run;
    run.log = (folder / kLogFile).string();
    run.output_dir = (folder / outName).string();
    const std::string err = (folder / kErrFile).string();
    std::error_code ec;
    fs::remove_all(run.output_dir, ec);
    fs::remove(folder / (inputs.output_prefix + "_SUMMARY.txt"), ec);  // (it appends)

    // in its folder (the INI's paths are relative), with nothing to read on standard input (it
    // waits for a key after an error) and no display; stopped when it takes too long
    const std::string command = "cd " + shellQuote(inputs.folder) +
                                " && exec env -u DISPLAY timeout -k 10 " + num(pf.timeout) + " " +
                                shellQuote(*program) + " " +
                                shellQuote(fs::path(inputs.ini).filename().string()) + " " +
                                shellQuote(fs::path(inputs.rawlog).filename().string()) +
                                " </dev/null >" + shellQuote(run.log) + " 2>" + shellQuote(err);
    const auto t0 = std::chrono::steady_clock::now();
    const int status = std::system(command.c_str());  // NOLINT(cert-env33-c): a fixed program
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto output = [&] { return lastLines(err, kQuotedLines) + lastLines(run.log, 4); };
    if (status == -1)
    {
        throw core::InputError(*program, 0, "cannot start a shell to run pf-localization");
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    {
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        const std::string why =
            code == 124 || code == 137
                ? "took longer than " + num(pf.timeout) + " s and was stopped"
                : (WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                       : "failed (exit status " + std::to_string(code) + ")");
        throw core::InputError(run.log, 0, "pf-localization " + why + ":" + output());
    }

    // the estimates, one per update, from its log
    const std::string text = core::readFile(run.log);
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    std::vector<TPose2D> poses;
    while (std::getline(lines, line))
    {
        ++number;
        if (line.find("PDF estimation:") == std::string::npos)
        {
            continue;
        }
        const auto pose = parseEstimate(line);
        if (!pose)
        {
            throw core::InputError(
                run.log, number,
                "cannot read pf-localization's estimate in " + core::quoteForMessage(line, 120));
        }
        poses.push_back(*pose);
    }
    if (poses.size() != inputs.scan_times.size())
    {
        throw core::InputError(
            run.log, 0,
            "pf-localization gave " + std::to_string(poses.size()) + " estimates for the " +
                std::to_string(inputs.scan_times.size()) + " scans written:" + output());
    }
    for (std::size_t i = 0; i < poses.size(); ++i)
    {
        run.estimates.push_back({inputs.scan_times[i], poses[i]});
    }

    // the time of each update
    const std::string times = (fs::path(run.output_dir) / "exec_times.txt").string();
    const std::string timesText = core::readFile(times);
    for (const core::TextLine& l : core::contentLines(timesText, '%'))
    {
        const auto t = core::parseDouble(l.text);
        if (!t || *t < 0)
        {
            throw core::InputError(times, l.number,
                                   "not a time in seconds: " + core::quoteForMessage(l.text));
        }
        run.update_s.push_back(*t);
    }
    if (run.update_s.size() != poses.size())
    {
        throw core::InputError(times, 0,
                               std::to_string(run.update_s.size()) + " times for " +
                                   std::to_string(poses.size()) + " updates");
    }

    // the particles after each update: the first column of PF_stats.txt
    const std::string stats = (fs::path(run.output_dir) / "PF_stats.txt").string();
    const std::string statsText = core::readFile(stats);
    for (const core::TextLine& l : core::contentLines(statsText, '%'))
    {
        const auto columns = core::splitWhitespace(l.text);
        const auto n = columns.empty() ? std::nullopt : core::parseInt(columns[0]);
        if (!n || *n < 0)
        {
            throw core::InputError(stats, l.number,
                                   "not a count of particles: " + core::quoteForMessage(l.text));
        }
        run.particles.push_back(static_cast<std::size_t>(*n));
    }
    if (run.particles.size() != poses.size())
    {
        throw core::InputError(stats, 0,
                               std::to_string(run.particles.size()) + " lines for " +
                                   std::to_string(poses.size()) + " updates");
    }
    return run;
}

ErrorStats scoreAgainstTruth(const rawlog::ReadResult& log, const std::vector<TimedPose>& estimates)
{
    ErrorStats e;
    rawlog::ReplayRobot replay(log);
    for (const TimedPose& p : estimates)
    {
        replay.seek(p.time);
        if (const auto& truth = replay.state().ground_truth)
        {
            e.add(std::hypot(p.pose.x - truth->x, p.pose.y - truth->y));
        }
    }
    return e;
}

std::vector<TimedPose> estimatesAt(const OfflineResult& run, const std::vector<double>& times)
{
    constexpr double kWithin = 1e-3;  // s
    std::vector<TimedPose> out;
    for (const double t : times)
    {
        const auto it =
            std::lower_bound(run.samples.begin(), run.samples.end(), t - kWithin,
                             [](const EstimateSample& s, double v) { return s.time < v; });
        if (it != run.samples.end() && std::abs(it->time - t) <= kWithin)
        {
            out.push_back({t, it->estimate});
        }
    }
    return out;
}

}  // namespace marco::localize
