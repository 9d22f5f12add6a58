// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/rawlog/Rawlog.h>
#include <marco/rawlog/ReplayRobot.h>
#include <marco/sim/Simulator.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <sys/wait.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

using namespace marco;
namespace fs = std::filesystem;

namespace
{
fs::path tempFile(const std::string& name)
{
    const fs::path dir = fs::path(::testing::TempDir()) / "marco_rawlog_tests";
    fs::create_directories(dir);
    return dir / name;
}

/** Seconds of the simulator driving 0.2 m/s, recorded; returns its last state. */
robot::RobotState recordDrive(const fs::path& file, int tenths = 50)
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 8, 6);
    sim::Simulator sim(w, {}, mrpt::math::TPose2D(2, 3, 0));
    rawlog::Recorder rec(file.string());
    sim.setVelocity(0.2);
    robot::RobotState s = sim.state();
    for (int k = 0; k < tenths; ++k)
    {
        s = sim.update(0.1);
        rec.record(s);
    }
    return s;
}
}  // namespace

TEST(Rawlog, RecordsEveryStreamAndReadsItBack)
{
    const fs::path file = tempFile("drive.rawlog");
    const robot::RobotState last = recordDrive(file);
    const rawlog::ReadResult r = rawlog::readRawlog(file.string());
    EXPECT_FALSE(r.error) << *r.error;
    EXPECT_EQ(r.counts.at("mrpt::obs::CObservationOdometry"), 50u) << "every 100 ms";
    EXPECT_EQ(r.counts.at("mrpt::obs::CObservationRobotPose"), 50u) << "the ground truth beside it";
    EXPECT_EQ(r.counts.at("mrpt::obs::CObservationRange"), 127u)
        << "the sonars at each of their firing times (every 40 ms), and the bumpers once";
    EXPECT_EQ(r.counts.at("mrpt::obs::CObservationBatteryState"), 5u);
    EXPECT_NEAR(r.duration, 4.99, 1e-3) << "from the first firing, 10 ms after the start";

    rawlog::ReplayRobot replay(r, 0);
    const robot::RobotState back = replay.update(0);
    EXPECT_TRUE(replay.finished());
    EXPECT_EQ(back.odometry, last.odometry) << "the odometry as recorded";
    ASSERT_TRUE(back.ground_truth);
    EXPECT_NEAR(back.ground_truth->x, last.ground_truth->x, 1e-6);
    EXPECT_NEAR(replay.pathLength(), 0.2 * 4.4, 0.1);
    int heard = 0;
    for (std::size_t i = 0; i < back.sonars.size(); ++i)
    {
        EXPECT_EQ(back.sonars[i].echo, last.sonars[i].echo) << i;
        if (last.sonars[i].echo)
        {
            EXPECT_NEAR(back.sonars[i].range, last.sonars[i].range, 1e-5) << i;
            ++heard;
        }
    }
    EXPECT_GT(heard, 8);
    EXPECT_NEAR(back.battery, last.battery, 1e-3) << "as of its last record, a second apart";
}

TEST(Rawlog, AKilledRecorderLeavesAReadableFile)
{
    const fs::path file = tempFile("killed.rawlog");
    recordDrive(file);
    const auto full = rawlog::readRawlog(file.string());
    const auto size = fs::file_size(file);
    for (const std::uintmax_t cut : {std::uintmax_t{7}, size / 2, size - 600})
    {
        // what a process killed in the middle of a write leaves: a prefix of the stream
        const fs::path part = tempFile("killed_part.rawlog");
        fs::copy_file(file, part, fs::copy_options::overwrite_existing);
        fs::resize_file(part, size - cut);
        const auto r = rawlog::readRawlog(part.string());
        ASSERT_TRUE(r.error) << "cut " << cut;
        EXPECT_NE(r.error->find("complete records"), std::string::npos) << *r.error;
        EXPECT_LT(r.records, full.records);
        EXPECT_GT(r.records, 0u);
        EXPECT_EQ(r.entries.size() > 0, true);
    }
    EXPECT_THROW(rawlog::readRawlog(tempFile("none.rawlog").string()), core::InputError);
}

TEST(Rawlog, ACutAtAnyByteKeepsEveryCompleteRecord)
{
    // every prefix of a short recording: never a crash; the complete records all read back,
    // and a cut inside a record is reported
    const fs::path file = tempFile("every_cut.rawlog");
    recordDrive(file, 3);
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto full = rawlog::readRawlog(file.string());
    ASSERT_FALSE(full.error);
    std::size_t previous = 0, reported = 0;
    const fs::path part = tempFile("every_cut_part.rawlog");
    for (std::size_t n = 1; n < bytes.size(); ++n)
    {
        std::ofstream(part, std::ios::binary | std::ios::trunc)
            .write(bytes.data(), static_cast<std::streamsize>(n));
        const auto r = rawlog::readRawlog(part.string());
        EXPECT_GE(r.records, previous)
            << "a longer prefix never reads fewer records (cut at " << n << ")";
        EXPECT_LT(r.records, full.records);
        previous = r.records;
        reported += r.error.has_value();
    }
    EXPECT_EQ(previous, full.records - 1) << "one byte short: all but the last record";
    EXPECT_GT(reported, bytes.size() * 9 / 10)
        << "nearly every cut falls inside a record and says so";
}

TEST(Rawlog, ReplaysMrptsOwnDataset)
{
    const std::string dataset = MARCO_MRPT_DATASETS_DIR "/localization_demo.rawlog";
    const auto r = rawlog::readRawlog(dataset);
    EXPECT_FALSE(r.error);
    EXPECT_EQ(r.records, 74u) << "37 action collections and 37 sensory frames";
    EXPECT_EQ(r.counts.at("mrpt::obs::CActionRobotMovement2D"), 37u);
    EXPECT_EQ(r.counts.at("mrpt::obs::CObservation2DRangeScan"), 37u);
    EXPECT_NEAR(r.duration, 9.28, 0.05);
    rawlog::ReplayRobot replay(r, 1.0);
    for (int k = 0; k < 50 && !replay.finished(); ++k)
    {
        replay.update(0.1);  // five seconds of play: about half
    }
    EXPECT_FALSE(replay.finished());
    EXPECT_GT(replay.scansPlayed(), 10u);
    EXPECT_LT(replay.scansPlayed(), 30u);
    for (int k = 0; k < 100 && !replay.finished(); ++k)
    {
        replay.update(0.1);
    }
    EXPECT_TRUE(replay.finished());
    EXPECT_EQ(replay.scansPlayed(), 37u);
    ASSERT_TRUE(replay.lastScan());
    EXPECT_GT(replay.pathLength(), 1.0) << "the odometry increments, composed";
    replay.setVelocity(1.0);
    EXPECT_EQ(replay.ignoredCommands(), 1u);
}

TEST(Rawlog, MrptsRawlogEditReadsOurFiles)
{
    const std::string tool = "/usr/bin/rawlog-edit";
    // mrpt-apps is one of the dependencies `make` installs: without it the setup is broken
    ASSERT_TRUE(fs::exists(tool))
        << tool << " is missing: run scripts/install-deps.sh (Debian package mrpt-apps)";
    const fs::path file = tempFile("for_rawlog_edit.rawlog");
    recordDrive(file);
    const fs::path out = tempFile("rawlog_edit.txt");
    const int status = std::system(
        (tool + " --info -i " + file.string() + " > " + out.string() + " 2>&1").c_str());
    std::ifstream f(out);
    std::stringstream text;
    text << f.rdbuf();
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text.str();
    for (const char* label : {"ODOMETRY", "SONAR", "GROUND_TRUTH", "BUMPERS", "BATTERY"})
    {
        EXPECT_NE(text.str().find(label), std::string::npos) << label << "\n" << text.str();
    }
    EXPECT_NE(text.str().find("Overall number of objects         : 232"), std::string::npos)
        << text.str();
}

TEST(ReplayRobot, PlaysInTimestampOrderAndCapsLongSilences)
{
    // odometry at x = 1, 2, 3 m stamped 0, 1 and 2 s; first in the file a record stamped a
    // year later (as test_rtk_path.rawlog's comment): it must not hold the others back
    rawlog::ReadResult log;
    const auto odometry = [](double t, double x)
    {
        auto o = mrpt::obs::CObservationOdometry::Create();
        o->odometry = mrpt::poses::CPose2D(x, 0, 0);
        return rawlog::Entry{t, o, nullptr};
    };
    const double year = 365.25 * 86400;
    log.entries = {odometry(year, 9), odometry(0, 1), odometry(1, 2), odometry(2, 3)};
    log.duration = year;
    rawlog::ReplayRobot robot(std::move(log), 1.0, 5.0);
    ASSERT_EQ(robot.gaps().size(), 1u);
    EXPECT_EQ(robot.gaps()[0].from, 2.0);
    EXPECT_EQ(robot.gaps()[0].to, year);
    EXPECT_EQ(robot.duration(), 7.0) << "2 s of records and the year played as 5 s";
    EXPECT_NEAR(robot.update(1.5).odometry.x, 2.0, 1e-9) << "the early records play first";
    EXPECT_NEAR(robot.update(1.0).odometry.x, 3.0, 1e-9);
    EXPECT_NEAR(robot.update(4.0).odometry.x, 3.0, 1e-9) << "the silence";
    EXPECT_FALSE(robot.finished());
    EXPECT_NEAR(robot.update(0.6).odometry.x, 9.0, 1e-9);
    EXPECT_TRUE(robot.finished());
    EXPECT_THROW(rawlog::ReplayRobot(rawlog::ReadResult{}, 1.0, 0.0), std::invalid_argument);
}

TEST(Rawlog, HeadAnglesAndCameraFramesAreRecordedReplayedAndReadByRawlogEdit)
{
    const fs::path file = tempFile("head_camera.rawlog");
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 8, 6);
    sim::Simulator sim(w, {}, mrpt::math::TPose2D(2, 3, 0));
    robot::PanTiltState head;
    head.connection = robot::ConnectionState::Connected;
    mrpt::img::TCamera intrinsics;
    intrinsics.ncols = 64;
    intrinsics.nrows = 48;
    {
        rawlog::Recorder rec(file.string());
        for (int k = 0; k < 20; ++k)
        {
            const robot::RobotState s = sim.update(0.1);
            rec.record(s);
            // the head pans at 0.5 rad/s for a second, then rests
            head.pan.velocity = k < 10 ? 0.5 : 0.0;
            head.pan.position = 0.05 * std::min(k + 1, 10);
            rec.recordHead(head, s.time);
            if (k % 5 == 4)
            {
                mrpt::img::CImage image(64, 48, mrpt::img::CH_RGB);
                image.filledRectangle(0, 0, 63, 47, mrpt::img::TColor(20 * k, 0, 0));
                rec.recordImage(image, mrpt::poses::CPose3D(0.1, 0, 0.4, head.pan.position, 0, 0),
                                intrinsics, s.time);
            }
        }
    }
    const rawlog::ReadResult r = rawlog::readRawlog(file.string());
    ASSERT_FALSE(r.error) << *r.error;
    EXPECT_EQ(r.counts.at("mrpt::obs::CObservationImage"), 4u);
    EXPECT_EQ(r.counts.at("mrpt::obs::CObservationRawDAQ"), 11u)
        << "each tenth while it moved, once on coming to rest, then nothing";

    rawlog::ReplayRobot replay(r, 0);
    replay.update(0);
    EXPECT_EQ(replay.imagesPlayed(), 4u);
    ASSERT_TRUE(replay.lastImage());
    EXPECT_EQ(replay.lastImage()->sensorLabel, "CAMERA");
    EXPECT_NEAR(replay.lastImage()->cameraPose.yaw(), 0.5, 1e-9) << "the pan of that moment";
    EXPECT_EQ(replay.lastImage()->image.getWidth(), 64u);
    EXPECT_EQ(replay.lastImage()->cameraParams.ncols, 64u);
    ASSERT_TRUE(replay.head());
    EXPECT_DOUBLE_EQ(replay.head()->pan.position, 0.5);
    EXPECT_EQ(replay.head()->pan.velocity, 0.0);

    const fs::path out = tempFile("head_camera_info.txt");
    const int status = std::system(
        ("/usr/bin/rawlog-edit --info -i " + file.string() + " > " + out.string() + " 2>&1")
            .c_str());
    std::ifstream f(out);
    std::stringstream text;
    text << f.rdbuf();
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text.str();
    for (const char* label : {"PTU", "CAMERA", "ODOMETRY"})
    {
        EXPECT_NE(text.str().find(label), std::string::npos) << label << "\n" << text.str();
    }
}

TEST(Rawlog, ColourFramesAreStoredAsJpeg)
{
    const fs::path file = tempFile("one_frame.rawlog");
    mrpt::img::CImage image(320, 240, mrpt::img::CH_RGB);
    for (int y = 0; y < 240; y += 40)
    {
        image.filledRectangle(0, y, 319, y + 39, mrpt::img::TColor(40 * (y / 40), 90, 200));
    }
    {
        rawlog::Recorder rec(file.string());
        rec.recordImage(image, mrpt::poses::CPose3D(), mrpt::img::TCamera(), 0.0);
    }
    EXPECT_LT(fs::file_size(file), 320u * 240u * 3u / 10u) << "a tenth of the raw frame at most";
    const rawlog::ReadResult r = rawlog::readRawlog(file.string());
    ASSERT_FALSE(r.error) << *r.error;
    ASSERT_EQ(r.entries.size(), 1u);
    const auto back =
        std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(r.entries[0].observation);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->image.getWidth(), 320u);
    EXPECT_TRUE(back->image.isColor());
    const auto px = back->image.asCvMat<cv::Mat>(mrpt::img::SHALLOW_COPY).at<cv::Vec3b>(100, 100);
    EXPECT_NEAR(px[0], 200, 8);  // blue, in OpenCV's order
    EXPECT_NEAR(px[1], 90, 8);
    EXPECT_NEAR(px[2], 80, 8);
}

namespace
{
/** What a replay shows of its recording at one moment. */
void expectSameState(const rawlog::ReplayRobot& a, const rawlog::ReplayRobot& b,
                     const std::string& what)
{
    const robot::RobotState sa = a.state(), sb = b.state();
    EXPECT_NEAR(sa.time, sb.time, 1e-9) << what;
    EXPECT_EQ(sa.odometry, sb.odometry) << what;
    EXPECT_EQ(sa.velocity, sb.velocity) << what;
    ASSERT_EQ(sa.ground_truth.has_value(), sb.ground_truth.has_value()) << what;
    if (sa.ground_truth)
    {
        EXPECT_EQ(*sa.ground_truth, *sb.ground_truth) << what;
    }
    EXPECT_EQ(sa.battery, sb.battery) << what;
    EXPECT_EQ(sa.bumpers, sb.bumpers) << what;
    ASSERT_EQ(sa.sonars.size(), sb.sonars.size()) << what;
    for (std::size_t i = 0; i < sa.sonars.size(); ++i)
    {
        EXPECT_EQ(sa.sonars[i].range, sb.sonars[i].range) << what << ", sonar " << i;
        EXPECT_EQ(sa.sonars[i].echo, sb.sonars[i].echo) << what << ", sonar " << i;
        EXPECT_EQ(sa.sonars[i].time, sb.sonars[i].time) << what << ", sonar " << i;
    }
    EXPECT_EQ(sa.ended, sb.ended) << what;
    EXPECT_EQ(a.played(), b.played()) << what;
    EXPECT_DOUBLE_EQ(a.pathLength(), b.pathLength()) << what;
}
}  // namespace

TEST(ReplayRobot, SeekingBackAndForthGivesTheStateOfPlayingToThatTime)
{
    const fs::path file = tempFile("seek.rawlog");
    recordDrive(file);
    const rawlog::ReadResult log = rawlog::readRawlog(file.string());
    rawlog::ReplayRobot sought(log, 1.0);
    sought.resetOdometry({1, 1, 0});
    for (int k = 0; k < 40; ++k)
    {
        sought.update(0.1);
    }
    for (const double t : {2.35, 0.0, 4.0, 1.05, 4.9, 3.3})
    {
        sought.seek(t);
        // (the recording's duration is 4.9 s to the stamps' precision: the last seek is clamped)
        EXPECT_NEAR(sought.clock(), std::min(t, sought.duration()), 1e-12);
        rawlog::ReplayRobot played(log, 1.0);
        played.resetOdometry({1, 1, 0});
        played.update(t);
        expectSameState(sought, played, "at " + std::to_string(t) + " s");
    }
    EXPECT_TRUE(sought.takeEvents().empty()) << "seeking raises no events";
    sought.seek(-3);
    EXPECT_EQ(sought.clock(), 0.0) << "clamped to the start";
    sought.seek(1e9);
    EXPECT_EQ(sought.clock(), sought.duration()) << "clamped to the end";
    EXPECT_TRUE(sought.finished());
    EXPECT_TRUE(sought.state().ended);
    sought.seek(0.5);
    EXPECT_FALSE(sought.state().ended) << "sought back from the end, it plays on";
    EXPECT_THROW(sought.seek(std::nan("")), std::invalid_argument);
}

TEST(ReplayRobot, PausedItsClockHoldsAndResumedItPlaysOn)
{
    const fs::path file = tempFile("pause.rawlog");
    recordDrive(file);
    rawlog::ReplayRobot replay(rawlog::readRawlog(file.string()), 1.0);
    replay.update(1.0);
    const robot::RobotState before = replay.state();
    replay.setPaused(true);
    EXPECT_TRUE(replay.paused());
    for (int k = 0; k < 100; ++k)
    {
        replay.update(0.1);
    }
    EXPECT_EQ(replay.clock(), 1.0);
    EXPECT_EQ(replay.state().time, before.time);
    EXPECT_EQ(replay.state().odometry, before.odometry);
    replay.seek(2.0);
    EXPECT_EQ(replay.clock(), 2.0) << "a paused replay can be sought";
    replay.update(0.5);
    EXPECT_EQ(replay.clock(), 2.0) << "and stays paused";
    replay.setPaused(false);
    replay.update(0.5);
    EXPECT_NEAR(replay.clock(), 2.5, 1e-12);
    EXPECT_GT(replay.state().odometry.x, before.odometry.x);
}

TEST(ReplayRobot, AtSpeedTwoItPlaysTwiceAsFast)
{
    const fs::path file = tempFile("speed.rawlog");
    recordDrive(file);
    const rawlog::ReadResult log = rawlog::readRawlog(file.string());
    rawlog::ReplayRobot fast(log, 1.0), normal(log, 1.0);
    fast.setSpeed(2.0);
    EXPECT_EQ(fast.speed(), 2.0);
    for (int k = 0; k < 10; ++k)
    {
        fast.update(0.1);
    }
    for (int k = 0; k < 20; ++k)
    {
        normal.update(0.1);
    }
    EXPECT_NEAR(fast.clock(), 2.0, 1e-9) << "a second of updates: two of the recording";
    expectSameState(fast, normal, "two seconds in");
    fast.setSpeed(0);
    fast.update(1.0);
    EXPECT_NEAR(fast.clock(), 2.0, 1e-9) << "speed 0, once playing, holds the clock";
    EXPECT_FALSE(fast.finished());
    EXPECT_THROW(fast.setSpeed(-1), std::invalid_argument);
    EXPECT_THROW(fast.setSpeed(std::numeric_limits<double>::infinity()), std::invalid_argument);
    EXPECT_EQ(fast.speed(), 0.0) << "a refused speed leaves the one there was";
}
