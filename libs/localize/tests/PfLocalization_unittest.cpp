// SPDX-License-Identifier: BSD-3-Clause
// MRPT's pf-localization beside our Localizer on one recording: a seeded simulator run along
// the office curve is recorded, localised offline by ours, and turned into pf-localization's
// inputs and run through it; both are scored against the recording's ground truth at the same
// updates. The lead rays that keep a sparse ring's echoes in MRPT's likelihood field, and the
// errors that name the program, its log or its output.
#include <gtest/gtest.h>
#include <marco/core/Diagnostic.h>
#include <marco/core/TextParse.h>
#include <marco/follow/PurePursuit.h>
#include <marco/localize/PfLocalization.h>
#include <marco/map/MapLoader.h>
#include <marco/planner/Planner.h>
#include <marco/rawlog/ReplayRobot.h>
#include <marco/sim/Simulator.h>
#include <mrpt/maps/CSimplePointsMap.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace marco;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;
namespace fs = std::filesystem;

namespace
{
struct Office
{
    map::World world;
    map::Raster raster;
    std::vector<TPoint2D> curve;
    TPose2D start;
};

Office office()
{
    core::Diagnostics warnings;
    Office o;
    o.world = map::loadMapOrThrow(MARCO_MAPS_DIR "/office/office.map", {}, warnings);
    o.raster = map::rasterize(o.world);
    planner::Planner planner(std::make_shared<mrpt::maps::COccupancyGridMap2D>(o.raster.grid));
    const auto path = planner.plan({1.0, 1.0}, {7.4, 5.4}, planner::PlannerParams{});
    if (!path.found())
    {
        throw std::runtime_error("the office plan failed");
    }
    o.curve = path.smoothed_path;
    const TPoint2D d = o.curve[1] - o.curve[0];
    o.start = TPose2D(1.0, 1.0, std::atan2(d.y, d.x));
    return o;
}

/** The simulator driven along the curve at 300 mm/s (at most max_steps of 100 ms), recorded. */
rawlog::ReadResult recordDrive(const Office& o, const std::string& file, std::uint64_t seed,
                               int max_steps = 2000)
{
    sim::SimParams sp;
    sp.seed = seed;
    sp.odometry_distance_bias = 0.02;  // (a worn robot: the drift shows within one crossing)
    sp.odometry_turn_bias = 0.02;
    sim::Simulator sim(o.world, sp, o.start);
    {
        rawlog::Recorder recorder(file);
        follow::FollowParams fp;
        fp.speed = 0.3;
        follow::PurePursuit pp(o.curve, fp);
        for (int k = 0; k < max_steps; ++k)
        {
            const robot::RobotState s = sim.update(0.1);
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

/** A folder of this test process's own (the tests of several builds may run at once). */
std::string scratchFolder(const std::string& name)
{
    const fs::path p = fs::path(::testing::TempDir()) /
                       ("marco_" + name + "_" + std::to_string(static_cast<long>(::getpid())));
    fs::remove_all(p);
    return p.string();
}

std::size_t validRays(const mrpt::obs::CObservation2DRangeScan& scan)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < scan.getScanSize(); ++i)
    {
        n += scan.getScanRangeValidity(i) ? 1 : 0;
    }
    return n;
}
}  // namespace

TEST(PfLocalization, ALeadBeforeEachEchoKeepsEveryEchoInMrptsLikelihoodField)
{
    // a ring of 8 echoes on 720 rays, as SonarScanBuilder makes it
    mrpt::obs::CObservation2DRangeScan sparse;
    sparse.rightToLeft = true;
    sparse.maxRange = 5.0f;
    sparse.aperture = static_cast<float>(2 * M_PI - 2 * M_PI / 720);
    sparse.resizeScanAndAssign(720, 5.0f, false);
    for (std::size_t k = 0; k < 8; ++k)
    {
        sparse.setScanRange(10 + 90 * k, 1.0f + 0.25f * static_cast<float>(k));
        sparse.setScanRangeValidity(10 + 90 * k, true);
    }
    // the points MRPT's likelihood field weighs: the scan loaded with half a 50 mm cell between
    // consecutive points, as computeObservationLikelihood_likelihoodField_Thrun loads it
    const auto pointsOf = [](const mrpt::obs::CObservation2DRangeScan& scan)
    {
        auto points = std::make_shared<mrpt::maps::CSimplePointsMap>();
        points->insertionOptions.minDistBetweenLaserPoints = 0.025f;
        points->insertionOptions.isPlanarMap = true;
        points->loadFromRangeScan(scan);
        return points;
    };
    EXPECT_EQ(pointsOf(sparse)->size(), 1u)
        << "MRPT keeps only the first echo of a sparse scan: if this changed, the lead rays are "
           "no longer needed";
    const auto led = localize::scanForLikelihoodField(sparse);
    EXPECT_EQ(validRays(led), 15u) << "a lead before each echo but the first";
    const auto points = pointsOf(led);
    ASSERT_EQ(points->size(), 8u) << "every echo, once";
    for (std::size_t k = 0; k < points->size(); ++k)
    {
        float x = 0, y = 0;
        points->getPoint(k, x, y);
        // on the echo's own ray, at its range
        EXPECT_NEAR(std::hypot(x, y), 1.0 + 0.25 * static_cast<double>(k), 1e-4);
        EXPECT_NEAR(std::atan2(y, x), sparse.getScanAngle(10 + 90 * k), 1e-4);
    }
}

TEST(PfLocalization, RunsOnTheRecordingOurLocaliserLocalisesAndIsScoredBesideIt)
{
    const Office o = office();
    const std::string folder = scratchFolder("pf_localization");
    fs::create_directories(folder);
    const rawlog::ReadResult log = recordDrive(o, folder + "/office_curve.rawlog", 3);
    ASSERT_FALSE(log.error) << *log.error;

    // ours, offline, as `marco localize` runs it
    localize::LocalizeParams lp;
    lp.seed = 3;
    rawlog::ReplayRobot replay(log);
    localize::Localizer ours(o.raster, lp);
    ours.track(replay.state().odometry);
    const localize::OfflineResult r = localize::localizeOffline(replay, ours, replay.duration());

    // pf-localization on the same recording
    const localize::PfInputs in =
        localize::writePfLocalizationInputs(log, o.raster, folder + "/pf", lp);
    ASSERT_GT(in.scans(), 50u);
    EXPECT_EQ(in.scans(), r.times.n) << "one scan per update of ours";
    EXPECT_GT(in.echoes, 4 * in.scans()) << "the rings' echoes are in the scans";
    localize::PfRun pf;
    try
    {
        pf = localize::runPfLocalization(in);
    }
    catch (const std::exception& e)
    {
        FAIL() << e.what();  // (a missing program says: run scripts/install-deps.sh)
    }
    ASSERT_EQ(pf.estimates.size(), in.scans()) << "an estimate per scan written";
    ASSERT_EQ(pf.update_s.size(), in.scans()) << "a time per update";
    ASSERT_EQ(pf.particles.size(), in.scans()) << "a count of particles per update";
    EXPECT_GE(pf.meanParticles(), static_cast<double>(lp.kld_min));
    EXPECT_GT(pf.meanUpdate(), 0.0);
    EXPECT_GE(pf.maxUpdate(), pf.meanUpdate());

    const localize::ErrorStats theirs = localize::scoreAgainstTruth(log, pf.estimates);
    const auto oursAtScans = localize::estimatesAt(r, in.scan_times);
    ASSERT_EQ(oursAtScans.size(), in.scans()) << "ours sampled at every scan's time";
    const localize::ErrorStats mine = localize::scoreAgainstTruth(log, oursAtScans);
    ASSERT_EQ(theirs.n, in.scans()) << "every estimate has the truth beside it";
    ASSERT_EQ(mine.n, theirs.n);
    const auto mm = [](double m) { return std::lround(m * 1000); };
    std::ostringstream both;
    both << "ours rms " << mm(mine.rms()) << " mm, max " << mm(mine.max) << " mm, "
         << core::formatNumber(r.times.mean() * 1000, 2) << " ms per update; pf-localization rms "
         << mm(theirs.rms()) << " mm, max " << mm(theirs.max) << " mm, "
         << core::formatNumber(pf.meanUpdate() * 1000, 2) << " ms per update, "
         << std::lround(pf.meanParticles()) << " particles; odometry rms "
         << mm(r.odometry_error.rms()) << " mm (" << in.scans() << " updates)";
    RecordProperty("our_rms_mm", static_cast<int>(mm(mine.rms())));
    RecordProperty("our_max_mm", static_cast<int>(mm(mine.max)));
    RecordProperty("pf_localization_rms_mm", static_cast<int>(mm(theirs.rms())));
    RecordProperty("pf_localization_max_mm", static_cast<int>(mm(theirs.max)));
    RecordProperty("our_ms_per_update", core::formatNumber(r.times.mean() * 1000, 3));
    RecordProperty("pf_localization_ms_per_update", core::formatNumber(pf.meanUpdate() * 1000, 3));
    std::cout << "[ measured ] " << both.str() << "\n";
    EXPECT_TRUE(std::isfinite(mine.rms()) && std::isfinite(theirs.rms())) << both.str();
    // the project's target for ours
    EXPECT_LE(mine.rms(), 0.05) << both.str();
    // pf-localization seeds its random numbers from the clock: over 30 runs on seeds 1 to 3 its
    // rms was 61 to 75 mm; the bound pins only that every echo is weighed (without the lead
    // rays, one echo a scan: 155 to 323 mm)
    EXPECT_LE(theirs.rms(), 0.15) << both.str();
    EXPECT_LE(r.estimate_error.rms(), 0.05) << "ours at every 100 ms sample; " << both.str();
    fs::remove_all(folder);
}

TEST(PfLocalization, FailuresNameTheProgramItsLogOrTheRecording)
{
    const Office o = office();
    const std::string folder = scratchFolder("pf_localization_failures");
    fs::create_directories(folder);
    const rawlog::ReadResult log = recordDrive(o, folder + "/short.rawlog", 1, 40);
    const localize::PfInputs in = localize::writePfLocalizationInputs(log, o.raster, folder);
    ASSERT_GT(in.scans(), 3u);

    const auto messageOf = [&](const std::string& program)
    {
        localize::PfLocalizationParams p;
        p.program = program;
        try
        {
            localize::runPfLocalization(in, p);
        }
        catch (const core::InputError& e)
        {
            return std::make_pair(e.diagnostic().file, std::string(e.what()));
        }
        return std::make_pair(std::string(), std::string("no error"));
    };
    const auto missing = messageOf("marco-no-such-pf-localization");
    EXPECT_EQ(missing.first, "marco-no-such-pf-localization");
    EXPECT_NE(missing.second.find("scripts/install-deps.sh"), std::string::npos) << missing.second;
    EXPECT_NE(missing.second.find("mrpt-apps"), std::string::npos) << missing.second;

    const auto failed = messageOf("/bin/false");
    EXPECT_EQ(fs::path(failed.first).filename(), "pf-localization.log");
    EXPECT_NE(failed.second.find("exit status 1"), std::string::npos) << failed.second;

    const auto silent = messageOf("/bin/true");  // (succeeds, and says nothing)
    EXPECT_NE(silent.second.find("0 estimates for the " + std::to_string(in.scans())),
              std::string::npos)
        << silent.second;

    rawlog::ReadResult empty;
    EXPECT_THROW(localize::writePfLocalizationInputs(empty, o.raster, folder), core::InputError)
        << "a recording with no odometry";
    std::ofstream(folder + "/a_file") << "x";
    try
    {
        localize::writePfLocalizationInputs(log, o.raster, folder + "/a_file");
        ADD_FAILURE() << "a file taken for a folder";
    }
    catch (const core::InputError& e)
    {
        EXPECT_EQ(e.diagnostic().file, folder + "/a_file");
    }
    fs::remove_all(folder);
}
