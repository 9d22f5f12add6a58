// SPDX-License-Identifier: BSD-3-Clause
// A robot that plays a rawlog: its odometry (CObservationOdometry, or the odometry increments
// of the older action / sensory-frame format), its sonars and its laser scans, in recorded
// time at any speed, paused, resumed and sought like a player. Before its first record the
// robot is where the recording's first odometry says it is. Commands are accepted and
// ignored: a recording cannot be driven.
#pragma once

#include <marco/rawlog/Rawlog.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>

namespace marco::rawlog
{
class ReplayRobot final : public robot::Robot
{
public:
    /** (Default=5 s) a longer silence between records is played as this long, like rosbag
     *  play's --skip-empty: a record stamped years before the rest must not stall the replay. */
    static constexpr double kDefaultMaxGap = 5.0;

    /** A silence longer than the cap: s of recorded time since the first record. */
    struct Gap
    {
        double from{0}, to{0};
    };

    /** speed: recorded seconds per second of update() time (0: everything at the first call;
     *  setSpeed(0) later holds the clock instead).
     *  The records play in the order of their timestamps (a file's order where they tie);
     *  a silence longer than max_gap_s (> 0) plays as max_gap_s. The entries' times and
     *  duration() are then played time. */
    ReplayRobot(ReadResult log, double speed = 1.0, double max_gap_s = kDefaultMaxGap);

    robot::RobotInfo info() const override;
    /** Not driven, and it ends: state().ended once the whole log has played. */
    robot::RobotCapabilities capabilities() const override
    {
        return {/*simulated=*/false,
                /*placeable=*/false,
                /*driven=*/false,
                /*ends=*/true,
                /*counts_collisions=*/false,
                /*clock_stepped=*/true};
    }
    void setVelocity(double) override { ++m_ignored; }
    void move(double) override { ++m_ignored; }
    void setRotationalVelocity(double) override { ++m_ignored; }
    void setHeading(double) override { ++m_ignored; }
    void setDeltaHeading(double) override { ++m_ignored; }
    void setWheelVelocities(double, double) override { ++m_ignored; }
    void stop() override { ++m_ignored; }
    void emergencyStop() override { ++m_ignored; }
    void setLimits(const robot::MotionLimits&) override { ++m_ignored; }
    void enableMotors(bool) override { ++m_ignored; }
    void enableSonars(bool) override { ++m_ignored; }
    void resetOdometry(const mrpt::math::TPose2D& pose = {}) override;
    robot::RobotState update(double dt) override;
    robot::RobotState state() const override { return m_state; }
    std::vector<robot::RobotEvent> takeEvents() override;

    /** Recorded seconds per second of update() time from now on: finite, 0 or more (0 holds
     *  the clock). Throws std::invalid_argument otherwise. */
    void setSpeed(double speed);
    double speed() const { return m_speed; }
    /** Paused, update() lets no recorded time pass (the speed stays as it was). */
    void setPaused(bool paused) { m_paused = paused; }
    bool paused() const { return m_paused; }
    /** Plays to t_s (s of played time, clamped to 0 to duration()): forwards, the records up to
     *  it; backwards, from the first record again. The state is then what playing to t_s gives
     *  (pose, sensors, path length, scans, images, head); no events are raised, and the frame
     *  resetOdometry() set stays. Throws std::invalid_argument when t_s is not a number. */
    void seek(double t_s);
    /** s of played time so far, 0 to duration(). */
    double clock() const { return m_clock; }

    bool finished() const { return m_next >= m_log.entries.size(); }
    double duration() const { return m_log.duration; }  //!< s of played time, gaps capped
    /** The silences longer than the cap, in order. */
    const std::vector<Gap>& gaps() const { return m_gaps; }
    std::size_t played() const { return m_next; }
    /** The latest laser scan played, if the log has any. */
    const mrpt::obs::CObservation2DRangeScan::Ptr& lastScan() const { return m_scan; }
    std::size_t scansPlayed() const { return m_scans; }
    /** The latest camera frame played (its cameraPose has the head's pan and tilt of then). */
    const mrpt::obs::CObservationImage::Ptr& lastImage() const { return m_image; }
    std::size_t imagesPlayed() const { return m_images; }
    /** The pan-tilt head as last recorded ("PTU" records), if the log has one. */
    const std::optional<robot::PanTiltState>& head() const { return m_head; }
    double pathLength() const { return m_path; }  //!< m of odometry travelled so far
    std::size_t ignoredCommands() const { return m_ignored; }

private:
    void apply(const Entry& e);
    /** Applies the records up to the clock. */
    void playToClock();

    ReadResult m_log;
    double m_speed;
    bool m_allAtOnce;  //!< speed 0 at construction: the first update plays everything
    bool m_paused{false};
    double m_clock{0};
    std::size_t m_next{0};
    robot::RobotState m_state;
    robot::RobotState m_initial;     //!< the state before the first record, for seek()
    mrpt::math::TPose2D m_frame;     //!< resetOdometry's frame on the recorded odometry
    mrpt::math::TPose2D m_recorded;  //!< the recorded odometry
    /** The recorded odometry before the first record: the first CObservationOdometry's pose
     *  (a robot is where it first says it is), or zero for odometry increments. */
    mrpt::math::TPose2D m_firstRecorded;
    bool m_haveOdometry{false};
    mrpt::obs::CObservation2DRangeScan::Ptr m_scan;
    mrpt::obs::CObservationImage::Ptr m_image;
    std::optional<robot::PanTiltState> m_head;
    std::size_t m_scans{0}, m_images{0}, m_ignored{0};
    double m_path{0};
    std::vector<robot::RobotEvent> m_events;
    std::vector<Gap> m_gaps;
};

}  // namespace marco::rawlog
