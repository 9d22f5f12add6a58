// SPDX-License-Identifier: BSD-3-Clause
// MRPT's own Monte Carlo localisation program, pf-localization (Debian package mrpt-apps), run
// on one of our recordings beside our Localizer, to compare the two. The recording becomes the
// program's inputs in a folder: the map as a .gridmap.gz, an observations-only rawlog of the
// odometry and of the sonar rings as 2D range scans (one scan per filter update, at the travel
// and turn our Localizer updates after, with the same echoes it weighs), the ground truth, and
// the INI (particles, KLD, motion noise and start as our LocalizeParams say, headless). The
// program's estimates and its time per update are read back from its log and output folder.
//
//   const auto inputs = localize::writePfLocalizationInputs(log, raster, folder, params);
//   const auto run = localize::runPfLocalization(inputs);
//   const localize::ErrorStats e = localize::scoreAgainstTruth(log, run.estimates);
//
// pf-localization seeds its random numbers from the clock: two runs on the same inputs differ.
#pragma once

#include <marco/localize/LocalizeParams.h>
#include <marco/localize/OfflineLocalization.h>
#include <marco/map/Rasterizer.h>
#include <marco/rawlog/Rawlog.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace marco::localize
{
/** How pf-localization weighs a scan against the map. A .gridmap file carries its own
 *  likelihood options, which win over the INI's, so the choice is stored in the map file. */
enum class PfLikelihood
{
    /** Thrun's likelihood field (the distance from each echo's point to the nearest obstacle),
     *  with our LocalizeParams' field_* values, on scans given a lead ray before each echo (see
     *  scanForLikelihoodField()). */
    LikelihoodField,
    /** Ray tracing: each valid ray's range against the one simulated in the map from the
     *  particle (rayTracing_stdHit = field_sigma), every ray simulated. */
    RayTracing
};

struct PfLocalizationParams
{
    /** (Default="pf-localization") the program: a name looked up in PATH, or a path. */
    std::string program{"pf-localization"};
    /** s (Default=300 s) a run taking longer is stopped and reported as failed. */
    double timeout{300};
    /** (Default=likelihood_field) see PfLikelihood: the field gives pf-localization its best
     *  results on the sonar rings (see PfLocalization.cpp). */
    PfLikelihood likelihood{PfLikelihood::LikelihoodField};
    /** The pose tracking starts from, in the map's frame (none: the recording's first
     *  odometry pose, as `marco localize` and localizeOffline's callers take it). */
    std::optional<mrpt::math::TPose2D> start;
    /** s (Default=100 ms) of recorded time per step of the replay the scans are gathered
     *  from: localizeOffline's step, so both filters update at the same states. */
    double step{0.1};
};

/** The files written for pf-localization, all in one folder (where it is run). */
struct PfInputs
{
    std::string folder;        //!< the folder; the paths below are in it
    std::string map;           //!< the occupancy grid, .gridmap.gz, its likelihood options set
    std::string rawlog;        //!< observations only: odometry, then a scan, per update
    std::string ground_truth;  //!< "t x y phi" a line (UNIX s, m, rad), at every replay step
    std::string ini;           //!< the program's configuration
    /** s of the recording's played clock (as a rawlog::ReplayRobot plays it, the clock
     *  localizeOffline's samples carry) of each scan written, in order. */
    std::vector<double> scan_times;
    std::size_t particles{0};   //!< particles to start with (particles_count)
    std::size_t echoes{0};      //!< echoes in all the scans written
    std::string output_prefix;  //!< logOutput_dir: the program writes <prefix>_000_<particles>

    std::size_t scans() const { return scan_times.size(); }  //!< scans written (= updates)
};

/** A pose at a time of the recording's played clock. */
struct TimedPose
{
    double time{0};  //!< s
    mrpt::math::TPose2D pose;
};

/** What pf-localization did on a folder of inputs. */
struct PfRun
{
    /** Its estimate (the particles' weighted mean) after each update, one per scan, at the
     *  scan's time. Its log gives x and y in mm steps, the heading in 0.01 deg steps. */
    std::vector<TimedPose> estimates;
    /** s of wall-clock time of each update (its exec_times.txt: the particle filter's step,
     *  without its file output). */
    std::vector<double> update_s;
    /** Its particles after each update (KLD sampling changes their number; PF_stats.txt). */
    std::vector<std::size_t> particles;
    std::string log;         //!< its standard output, kept in the folder
    std::string output_dir;  //!< its output folder (exec_times.txt, GT_error.txt, ...)
    double wall_s{0};        //!< s the whole run took (loading the map included)

    double meanUpdate() const;  //!< s
    double maxUpdate() const;   //!< s
    double meanParticles() const;
};

/** Writes pf-localization's inputs into folder (created if need be; files of an earlier call
 *  overwritten) from a recording of ours (ODOMETRY, SONAR and GROUND_TRUTH records, as
 *  rawlog::Recorder writes them) and the map it was recorded on. The recording is replayed as
 *  localizeOffline() replays it, and the sonar rings gathered as a Localizer with params
 *  gathers them (SonarScanBuilder: the newest echo of each sonar, placed by the odometry),
 *  a scan taken wherever the Localizer would update (update_distance, update_angle). Throws
 *  core::InputError naming the file that cannot be written, or the recording (no odometry)
 *  or the folder (not a folder); core::ParamError for bad params. */
PfInputs writePfLocalizationInputs(const rawlog::ReadResult& log, const map::Raster& raster,
                                   const std::string& folder, const LocalizeParams& params = {},
                                   const PfLocalizationParams& pf = {});

/** Runs pf-localization on inputs (in their folder, standard input from /dev/null, with no
 *  display, stopped after pf.timeout) and reads back its estimates and its times per update.
 *  Throws core::InputError naming: the program when it cannot be found (install MRPT's
 *  applications: scripts/install-deps.sh, Debian package mrpt-apps); its log when it fails or
 *  times out (with its last lines) or its estimates are not one per scan; the file of its
 *  output (exec_times.txt, PF_stats.txt) that is missing, cannot be parsed, or has not a line
 *  per update. */
PfRun runPfLocalization(const PfInputs& inputs, const PfLocalizationParams& pf = {});

/** The position error (m) of estimates against the recording's ground truth: at each
 *  estimate's time, the latest GROUND_TRUTH record at or before it (on the played clock, as
 *  a replay has it then). Estimates before the first ground truth are not scored; none
 *  scored (n == 0) when the recording has none. */
ErrorStats scoreAgainstTruth(const rawlog::ReadResult& log,
                             const std::vector<TimedPose>& estimates);

/** The samples of a run localised offline at the given times (within 1 ms), for scoring both
 *  filters at the same moments: ours at pf-localization's scan times. */
std::vector<TimedPose> estimatesAt(const OfflineResult& run, const std::vector<double>& times);

}  // namespace marco::localize
