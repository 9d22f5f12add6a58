// SPDX-License-Identifier: BSD-3-Clause
// marco bench localize: sonar localisation on the office against the simulator's ground truth.
// The planner's office curve followed by the estimate and by the odometry at 100 and 700 mm/s
// over seeds; a long drive of the office loops (the estimate's error against the odometry's);
// global localisation's convergence over seeds; the time of a filter update; MRPT's
// pf-localization beside ours on recordings of the curve (--no-pf: not); sonar mapping of the
// office after the shipped exploration (marco bench mapping's table; --mapping-seeds 0: not).
#include "Cli.h"

#include <marco/core/Paths.h>
#include <marco/core/TextParse.h>
#include <marco/evaluation/Measures.h>
#include <marco/follow/PurePursuit.h>
#include <marco/localize/OfflineLocalization.h>
#include <marco/localize/PfLocalization.h>
#include <marco/map/MapLoader.h>
#include <marco/map/Rasterizer.h>
#include <marco/planner/Planner.h>
#include <marco/rawlog/ReplayRobot.h>
#include <marco/sim/Simulator.h>
#include <tclap/CmdLine.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace marco::cli
{
namespace
{
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

constexpr double kDt = 0.05;  // s, the control cycle

double distance(const TPose2D& a, const TPose2D& b)
{
    return std::hypot(a.x - b.x, a.y - b.y);
}

/** The office, its raster and the curve there and back. */
struct Office
{
    map::World world;
    map::Raster raster;
    std::vector<TPoint2D> there, back;
};

using localize::ErrorStats;
using localize::UpdateTimes;

/** One drive: the simulator, and the filter tracking from the true start. */
struct Drive
{
    sim::Simulator sim;
    localize::Localizer loc;
    ErrorStats estimate, odometry;
    UpdateTimes times;
    double travelled{0};

    Drive(const Office& office, std::uint64_t seed, const TPose2D& start,
          const localize::LocalizeParams& lp)
        : sim(office.world, simParams(seed), start), loc(office.raster, seeded(lp, seed))
    {
        loc.track(sim.groundTruth());
    }
    static sim::SimParams simParams(std::uint64_t seed)
    {
        sim::SimParams sp;
        sp.seed = seed;
        sp.max_velocity = 1.0;
        return sp;
    }
    static localize::LocalizeParams seeded(localize::LocalizeParams p, std::uint64_t seed)
    {
        p.seed = seed;
        return p;
    }
    /** A cycle: the robot steps, the filter updates; the state. */
    robot::RobotState step()
    {
        const TPose2D before = sim.groundTruth();
        robot::RobotState s = sim.update(kDt);
        travelled += distance(before, sim.groundTruth());
        if (loc.update(s))
        {
            times.add(loc.stats());
            estimate.add(distance(loc.estimate(), sim.groundTruth()));
            odometry.add(distance(s.odometry, sim.groundTruth()));
        }
        return s;
    }
    /** Follows a curve steering by the estimate (or the odometry); the true pose's deviation
     *  from it after skip_m, as the missions measure it. */
    double follow(const std::vector<TPoint2D>& curve, double speed, bool by_estimate)
    {
        follow::FollowParams fp;
        fp.speed = speed;
        follow::PurePursuit pp(curve, fp);
        evaluation::RunMeasures measures(nullptr, {});
        measures.startLeg(curve);
        const double t0 = sim.state().time;
        for (int k = 0; k < 20000; ++k)
        {
            const robot::RobotState s = step();
            const TPose2D steer = by_estimate ? loc.estimate() : s.odometry;
            const follow::FollowCommand c = pp.track(steer);
            if (c.done)
            {
                break;
            }
            sim.setVelocity(c.v);
            sim.setRotationalVelocity(c.w);
            evaluation::RunSample sample;
            sample.t = s.time - t0;
            sample.truth = sim.groundTruth();
            sample.odometry = steer;
            sample.commanded_speed = c.v;
            sample.following = true;
            sample.dt = kDt;
            measures.add(sample);
        }
        sim.stop();
        return measures.result(sim.state().time - t0, sim.groundTruth()).max_deviation_m;
    }
};

std::string mm(double m, int width = 8)
{
    std::ostringstream s;
    s << std::right << std::setw(width) << core::formatNumber(m * 1000, 0);
    return s.str();
}
std::string ms(double s, int width = 8)
{
    std::ostringstream o;
    o << std::right << std::setw(width) << core::formatNumber(s * 1000, 2);
    return o.str();
}

/** A folder of this process's own under the system's temporary folder, removed with it. */
struct ScratchFolder
{
    std::filesystem::path path;
    explicit ScratchFolder(const std::string& name)
        : path(std::filesystem::temp_directory_path() /
               (name + "_" + std::to_string(static_cast<long>(::getpid()))))
    {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~ScratchFolder()
    {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
};

/** The curve driven at speed by the odometry (no filter alongside), recorded to file. */
rawlog::ReadResult recordCurve(const Office& office, std::uint64_t seed, const TPose2D& start,
                               double speed, const std::string& file)
{
    sim::Simulator sim(office.world, Drive::simParams(seed), start);
    {
        rawlog::Recorder recorder(file);
        follow::FollowParams fp;
        fp.speed = speed;
        follow::PurePursuit pp(office.there, fp);
        for (int k = 0; k < 20000; ++k)
        {
            const robot::RobotState s = sim.update(kDt);
            recorder.record(s);
            const follow::FollowCommand c = pp.track(s.odometry);
            if (c.done)
            {
                break;
            }
            sim.setVelocity(c.v);
            sim.setRotationalVelocity(c.w);
        }
    }
    return rawlog::readRawlog(file);
}
}  // namespace

int benchLocalize(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Benchmark: sonar localisation on the office against the simulator's ground "
                "truth: the planner's curve followed by the estimate and by the odometry at 100 "
                "and 700 mm/s over seeds, a long drive of the office loops, global "
                "localisation's convergence over seeds, the time of a filter update, and MRPT's "
                "pf-localization beside ours on recordings of the curve (--no-pf: not), and sonar "
                "maps of the office after the shipped exploration (--mapping-seeds 0: not).",
                ' ', MARCO_VERSION);
            TCLAP::ValueArg<int> seedsArg("", "seeds", "Seeds 1 to N of the curve (default 5)",
                                          false, 5, "N", cmd);
            TCLAP::ValueArg<int> globalArg("", "global-seeds",
                                           "Seeds 1 to N of global localisation (default 10)",
                                           false, 10, "N", cmd);
            TCLAP::ValueArg<double> loopArg(
                "", "loop-m", "Length of the loop drive, m (default 200)", false, 200, "M", cmd);
            TCLAP::SwitchArg noPfArg("", "no-pf",
                                     "Leave out MRPT's pf-localization on the same recordings "
                                     "(table 5)",
                                     cmd);
            TCLAP::ValueArg<int> mappingArg(
                "", "mapping-seeds",
                "Seeds 1 to N of the exploration mapped (table 6, as marco bench mapping; "
                "default 3, 0: none)",
                false, 3, "N", cmd);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            if (mappingArg.getValue() < 0 || mappingArg.getValue() > 100)
            {
                inv.err << inv.name << ": --mapping-seeds 0 to 100\n";
                return kBadInput;
            }
            const int seeds = seedsArg.getValue(), globalSeeds = globalArg.getValue();
            const double loopM = loopArg.getValue();
            if (seeds < 1 || seeds > 100 || globalSeeds < 0 || globalSeeds > 100 ||
                !(loopM >= 0 && loopM <= 100000))
            {
                inv.err << inv.name
                        << ": --seeds 1 to 100, --global-seeds 0 to 100, --loop-m 0 to 100000\n";
                return kBadInput;
            }
            core::Diagnostics warnings;
            Office office;
            office.world = map::loadMapOrThrow(
                core::dataPath("maps", "office/office.map", MARCO_MAPS_DIR), {}, warnings);
            office.raster = map::rasterize(office.world);
            planner::Planner planner(
                std::make_shared<mrpt::maps::COccupancyGridMap2D>(office.raster.grid));
            const auto there = planner.plan({1.0, 1.0}, {7.4, 5.4}, planner::PlannerParams{});
            const auto back = planner.plan({7.4, 5.4}, {1.0, 1.0}, planner::PlannerParams{});
            if (!there.found() || !back.found())
            {
                inv.err << inv.name << ": the office plan failed\n";
                return kFailure;
            }
            office.there = there.smoothed_path;
            office.back = back.smoothed_path;
            const TPoint2D d = office.there[1] - office.there[0];
            const TPose2D start(1.0, 1.0, std::atan2(d.y, d.x));
            const localize::LocalizeParams lp;
            auto& o = inv.out;
            o << "marco bench localize: the office, the simulator's default odometry drift and "
                 "sonar model, the filter's defaults (config/localize.ini: "
              << lp.particles << " particles to start, KLD " << lp.kld_min << " to " << lp.kld_max
              << ", sonar_cone)\n\n";

            // 1. the curve, steered by the estimate and by the odometry
            o << "1. the office curve (" << core::formatNumber(there.smoothed_length, 2)
              << " m), steered by the estimate or the odometry: the true pose's largest "
                 "deviation from it after the first 0.5 m, mm, over seeds 1 to "
              << seeds << "\n";
            o << std::left << std::setw(8) << "mm/s" << std::setw(11) << "steering" << std::right
              << std::setw(8) << "worst" << std::setw(8) << "mean" << std::setw(10) << "est max"
              << std::setw(10) << "est rms"
              << "   target\n";
            struct CurveResult
            {
                double speed, worst, target;
            };
            std::vector<CurveResult> curveResults;
            for (const double speed : {0.1, 0.7})
            {
                for (const bool byEstimate : {true, false})
                {
                    double worst = 0, sum = 0;
                    ErrorStats est;
                    for (int seed = 1; seed <= seeds; ++seed)
                    {
                        Drive drive(office, static_cast<std::uint64_t>(seed), start, lp);
                        const double dev = drive.follow(office.there, speed, byEstimate);
                        worst = std::max(worst, dev);
                        sum += dev;
                        est.max = std::max(est.max, drive.estimate.max);
                        est.sum_sq += drive.estimate.sum_sq;
                        est.n += drive.estimate.n;
                    }
                    const double target = speed < 0.2 ? 0.04 : 0.08;
                    o << std::left << std::setw(8) << core::formatNumber(speed * 1000, 0)
                      << std::setw(11) << (byEstimate ? "estimate" : "odometry") << mm(worst)
                      << mm(sum / seeds) << mm(est.max, 10) << mm(est.rms(), 10) << "   "
                      << (byEstimate ? std::string("<= ") + mm(target, 0) +
                                           (worst <= target ? " met" : " NOT met")
                                     : std::string("(for comparison)"))
                      << "\n";
                    if (byEstimate)
                    {
                        curveResults.push_back({speed, worst, target});
                    }
                }
            }

            // 2. the loops
            Drive loop(office, 1, start, lp);
            int legs = 0;
            while (loop.travelled < loopM && legs < 10000)
            {
                loop.follow(legs % 2 == 0 ? office.there : office.back, 0.3, true);
                ++legs;
            }
            o << "\n2. the office loops, " << legs << " legs at 300 mm/s steered by the estimate, "
              << core::formatNumber(loop.travelled, 1) << " m (seed 1): error against the "
              << "truth at each of " << loop.estimate.n << " updates, mm\n"
              << std::left << std::setw(12) << "pose" << std::right << std::setw(8) << "rms"
              << std::setw(8) << "max"
              << "\n"
              << std::left << std::setw(12) << "estimate" << mm(loop.estimate.rms())
              << mm(loop.estimate.max)
              << "   target rms <= 50: " << (loop.estimate.rms() <= 0.05 ? "met" : "NOT met")
              << "\n"
              << std::left << std::setw(12) << "odometry" << mm(loop.odometry.rms())
              << mm(loop.odometry.max) << "   (for comparison)\n";

            // 3. global localisation
            int convergedIn10 = 0;
            if (globalSeeds > 0)
            {
                o << "\n3. global localisation: " << lp.global_particles
                  << " particles over the free space, the robot following the curve there and "
                     "back; travel until converged (and near the truth), m\n"
                  << std::left << std::setw(6) << "seed" << std::right << std::setw(12)
                  << "converged" << std::setw(10) << "error mm" << std::setw(12) << "final mm"
                  << std::setw(12) << "1st upd ms"
                  << "\n";
                for (int seed = 1; seed <= globalSeeds; ++seed)
                {
                    Drive drive(office, static_cast<std::uint64_t>(seed), start, lp);
                    drive.loc.global();
                    std::optional<double> at;
                    double errorThen = 0, firstUpdate = 0;
                    for (const auto* curve : {&office.there, &office.back})
                    {
                        follow::FollowParams fp;
                        fp.speed = 0.3;
                        follow::PurePursuit pp(*curve, fp);
                        for (int k = 0; k < 20000; ++k)
                        {
                            const std::uint64_t before = drive.loc.stats().updates;
                            const robot::RobotState s = drive.step();
                            if (drive.loc.stats().updates != before)
                            {
                                if (drive.loc.stats().updates == 1)
                                {
                                    firstUpdate = drive.loc.stats().cpu_s;
                                }
                                if (!at && drive.loc.converged())
                                {
                                    at = drive.travelled;
                                    errorThen =
                                        distance(drive.loc.estimate(), drive.sim.groundTruth());
                                }
                            }
                            const follow::FollowCommand c = pp.track(s.odometry);
                            if (c.done)
                            {
                                break;
                            }
                            drive.sim.setVelocity(c.v);
                            drive.sim.setRotationalVelocity(c.w);
                        }
                    }
                    const double finalError =
                        distance(drive.loc.estimate(), drive.sim.groundTruth());
                    const bool good = at && *at <= 10.0 && errorThen < 0.3 && finalError < 0.1;
                    convergedIn10 += good ? 1 : 0;
                    o << std::left << std::setw(6) << seed << std::right << std::setw(12)
                      << (at ? core::formatNumber(*at, 2) : std::string("never"))
                      << mm(errorThen, 10) << mm(finalError, 12) << ms(firstUpdate, 12)
                      << (good ? "" : "   (not converged on the truth within 10 m)") << "\n";
                }
                o << "converged on the truth within 10 m: " << convergedIn10 << " of "
                  << globalSeeds << "   target >= 9 of 10: "
                  << (convergedIn10 * 10 >= 9 * globalSeeds ? "met" : "NOT met") << "\n";
            }

            // 4. the time of an update with 1000 particles (KLD off) and with KLD
            localize::LocalizeParams fixed = lp;
            fixed.adaptive = false;
            fixed.particles = 1000;
            Drive timed(office, 1, start, fixed);
            timed.follow(office.there, 0.3, true);
            o << "\n4. a filter update (CPU time of the calling thread), the office curve at 300 "
                 "mm/s, ms\n"
              << std::left << std::setw(24) << "particles" << std::right << std::setw(8) << "mean"
              << std::setw(8) << "max" << std::setw(10) << "updates"
              << "\n"
              << std::left << std::setw(24) << "1000 (KLD off)" << ms(timed.times.mean())
              << ms(timed.times.max) << std::right << std::setw(10) << timed.times.n
              << "   target <= 2: "
              << (timed.times.max <= 0.002
                      ? "met"
                      : (timed.times.mean() <= 0.002 ? "met on the mean, not the max" : "NOT met"))
              << "\n"
              << std::left << std::setw(24)
              << ("KLD (mean " +
                  core::formatNumber(
                      static_cast<double>(loop.times.particles) /
                          static_cast<double>(std::max<std::size_t>(1, loop.times.n)),
                      0) +
                  ")")
              << ms(loop.times.mean()) << ms(loop.times.max) << std::right << std::setw(10)
              << loop.times.n << "   (the loops of table 2)\n";

            // 5. MRPT's pf-localization beside ours, on recordings of the curve
            if (!noPfArg.getValue())
            {
                const localize::PfLocalizationParams pp;
                o << "\n5. MRPT pf-localization on the same recordings: the office curve at 300 "
                     "mm/s steered by the odometry, recorded, then localised offline by ours and "
                     "by pf-localization (its likelihood field, a lead ray before each echo; "
                     "our particles, KLD and motion noise; seeds 1 to "
                  << seeds
                  << "): error against the truth at the same updates, mm; time per update, ms "
                     "(ours the thread's CPU time, its wall clock); particles per update "
                     "(mean, ours/its); the odometry's error at the same updates\n"
                  << std::left << std::setw(6) << "seed" << std::right << std::setw(8) << "upd"
                  << std::setw(9) << "our rms" << std::setw(8) << "max" << std::setw(9) << "our ms"
                  << std::setw(8) << "max" << std::setw(9) << "pf rms" << std::setw(8) << "max"
                  << std::setw(9) << "pf ms" << std::setw(8) << "max" << std::setw(12)
                  << "particles" << std::setw(10) << "odo rms"
                  << "\n";
                const ScratchFolder scratch("marco_bench_pf_localization");
                ErrorStats oursAll, theirsAll, odoAll;  // over the seeds' updates
                const auto merge = [](ErrorStats& all, const ErrorStats& one)
                {
                    all.max = std::max(all.max, one.max);
                    all.sum += one.sum;
                    all.sum_sq += one.sum_sq;
                    all.n += one.n;
                };
                for (int seed = 1; seed <= seeds; ++seed)
                {
                    const std::string base =
                        (scratch.path / ("seed" + std::to_string(seed))).string();
                    const rawlog::ReadResult log = recordCurve(
                        office, static_cast<std::uint64_t>(seed), start, 0.3, base + ".rawlog");
                    const localize::LocalizeParams seeded =
                        Drive::seeded(lp, static_cast<std::uint64_t>(seed));
                    rawlog::ReplayRobot replay(log);
                    localize::Localizer ours(office.raster, seeded);
                    ours.track(replay.state().odometry);
                    const localize::OfflineResult r =
                        localize::localizeOffline(replay, ours, replay.duration());
                    const localize::PfInputs in =
                        localize::writePfLocalizationInputs(log, office.raster, base, seeded, pp);
                    const localize::PfRun pf = localize::runPfLocalization(in, pp);
                    const ErrorStats mine =
                        localize::scoreAgainstTruth(log, localize::estimatesAt(r, in.scan_times));
                    const ErrorStats theirs = localize::scoreAgainstTruth(log, pf.estimates);
                    localize::OfflineResult byOdometry = r;  // (the odometry's poses instead)
                    for (auto& sample : byOdometry.samples)
                    {
                        sample.estimate = sample.odometry;
                    }
                    const ErrorStats odo = localize::scoreAgainstTruth(
                        log, localize::estimatesAt(byOdometry, in.scan_times));
                    merge(oursAll, mine);
                    merge(theirsAll, theirs);
                    merge(odoAll, odo);
                    o << std::left << std::setw(6) << seed << std::right << std::setw(8)
                      << in.scans() << mm(mine.rms(), 9) << mm(mine.max) << ms(r.times.mean(), 9)
                      << ms(r.times.max) << mm(theirs.rms(), 9) << mm(theirs.max)
                      << ms(pf.meanUpdate(), 9) << ms(pf.maxUpdate()) << std::setw(12)
                      << (core::formatNumber(
                              static_cast<double>(r.times.particles) /
                                  static_cast<double>(std::max<std::size_t>(1, r.times.n)),
                              0) +
                          "/" + core::formatNumber(pf.meanParticles(), 0))
                      << mm(odo.rms(), 10) << "\n";
                }
                o << std::left << std::setw(6) << "all" << std::right << std::setw(8) << oursAll.n
                  << mm(oursAll.rms(), 9) << mm(oursAll.max) << std::setw(26)
                  << mm(theirsAll.rms(), 9) << mm(theirsAll.max) << std::setw(39)
                  << mm(odoAll.rms(), 10) << "\n";
            }
            // 6. sonar mapping after the shipped exploration
            if (mappingArg.getValue() > 0)
            {
                o << "\n";
                benchMappingTable(o, mappingArg.getValue());
            }
            return kOk;
        });
}

}  // namespace marco::cli
