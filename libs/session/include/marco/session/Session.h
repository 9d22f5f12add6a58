// SPDX-License-Identifier: BSD-3-Clause
// A navigator session: the robot connection, the control loop with its behaviours and
// activities, the navigator and a planning worker, the camera head (pan-tilt unit and a camera
// grabbed on a thread of its own), run on a thread of their own at a fixed
// rate (10 Hz by default, ARIA's 100 ms cycle; up to 50 Hz). Anything (a window, a ROS node,
// a script, a test) talks to it in two ways only:
//   - commands, through one thread-safe queue (post()), carried out at the start of the next
//     cycle, in the order posted; what they did, or why not, comes back as messages;
//   - what it sees: an immutable Snapshot published every cycle (snapshot(), a shared pointer
//     any number of readers hold as long as they like, never blocking the loop), and events
//     (robot events, navigation events, messages) fanned out to every listener's own queue.
// A robot whose clock is stepped (the simulator in this process, a replay) runs in its own
// time: each cycle is one period of it, paced against the wall clock at RunnerParams::speed
// (0: as fast as it goes, for tests and batch runs). A connection runs on the wall clock.
#pragma once

#include <marco/camera/CameraParams.h>
#include <marco/connect/HeadAddress.h>
#include <marco/connect/RobotAddress.h>
#include <marco/follow/PurePursuit.h>
#include <marco/localize/LocalizeParams.h>
#include <marco/map/Rasterizer.h>
#include <marco/navigator/Navigator.h>
#include <marco/pacing/RealTimeRunner.h>
#include <marco/session/Snapshot.h>
#include <mrpt/core/bits_math.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <variant>
#include <vector>

namespace marco::session
{
struct SessionParams
{
    double rate_hz{10};  //!< control cycles a second, 1 to 50
    /** Pacing against the wall clock (speed 0: unpaced; the period is 1 / rate_hz). */
    double speed{1.0};
    double drive_speed{0.2};                 //!< m/s a drive key commands
    double turn_speed{0.35};                 //!< rad/s a turn key commands (20 deg/s)
    double pan_speed{mrpt::DEG2RAD(30.0)};   //!< rad/s a pan key commands, and pointing pans at
    double tilt_speed{mrpt::DEG2RAD(20.0)};  //!< rad/s a tilt key commands, and pointing tilts at
    navigator::ControlLoopParams control;
    navigator::NavigatorParams navigator;
    activity::ActivityParams activities;
    planner::PlannerParams planner;
    map::RasterParams raster;
    follow::FollowParams follow;  //!< pure pursuit, at follow.speed
    connect::OpenOptions open;    //!< how robots are opened (the simulator's parameters, ...)
    connect::HeadOptions heads;   //!< how heads are opened (the unit driver's parameters, ...)
    /** The head's geometry, the camera's image and rate, the simulated camera's scene. */
    camera::HeadConfig camera;
    /** The sonar localiser's: with enabled (off by default here, unlike missions: the window's
     *  user starts it, or its settings do), it starts tracking from the robot's odometry when
     *  a robot is connected on a map (command::Localize starts it at any time). */
    localize::LocalizeParams localization = localize::LocalizeParams::switchedOff();
    /** (Default=2000) the snapshot shows at most this many of its particles. */
    std::size_t particles_shown{2000};
    std::size_t trail_points{2000};  //!< the trail keeps this many poses, 50 mm apart
    std::size_t message_lines{200};  //!< the snapshot keeps this many messages
    std::size_t event_queue{1000};   //!< events a listener's queue holds before the oldest go
    /** Cycles whose timing is kept for timing()'s spreads (a benchmark's jitter; 0: none). */
    std::size_t keep_timings{0};
    /** Each cycle waits until Session::runCycles() grants it, then runs at once: a test looks
     *  at every cycle's snapshot, with no race against a loop running free (speed is not
     *  used; work off the loop, as a map loading, is waited for as unpaced). */
    bool stepped{false};

    /** Throws core::ParamError naming the field. */
    void validate() const;
};

// ---- commands ----
namespace command
{
/** Opens the robot on a thread of its own (the loop goes on); the commands posted after it
 *  are carried out once it is attached, or once opening it failed (said in a message). With
 *  no map loaded, a blank one (NewBlankMap's) is made for it to plan on. */
struct Connect
{
    std::string address;  //!< sim, sim:MAP, tcp://HOST:PORT, serial://DEV, rawlog:FILE
};
/** A robot made elsewhere (tests, tools): the session owns it from now on. */
struct Attach
{
    std::shared_ptr<robot::Robot> robot;
    std::string name;
};
/** Gives up the robot, and the head that came with it (a simulated robot's). */
struct Disconnect
{
};
/** Opens the pan-tilt head at an address (sim, tcp://HOST:PORT, serial://DEV?baud=N) in place
 *  of the head there was; a unit connects in the cycles that follow (its state says how it
 *  goes). It stays when the robot is given up. */
struct ConnectHead
{
    std::string address;
};
/** Gives up the head, whatever brought it. */
struct DisconnectHead
{
};
/** Starts grabbing from a camera (sim, /dev/video0, file:PATH, dir:PATH, http://...) on a
 *  thread of its own, in place of the camera there was. The simulated camera renders the map
 *  loaded from where the robot truly is (its odometry where it has no ground truth), through
 *  the head's pan and tilt. */
struct ConnectCamera
{
    explicit ConnectCamera(std::string source_, std::optional<double> fps_ = std::nullopt,
                           bool segmented_ = true)
        : source(std::move(source_)), fps(fps_), segmented(segmented_)
    {
    }
    std::string source;
    std::optional<double> fps;  //!< 5 to 60; the configured camera's rate when not given
    bool segmented{true};       //!< compute the segmented image of every frame
};
struct DisconnectCamera
{
};
/** A pan-tilt head made elsewhere (a PTU on a port of its own, tests): the session owns it
 *  from now on, in place of the head it had. A simulated robot brings its own. */
struct AttachHead
{
    std::shared_ptr<robot::PanTilt> head;
    std::string name;
};
/** A head key pressed (direction +1 left / up, -1 right / down) or released (0): the axis
 *  moves at the speed given, or the session's pan or tilt speed, while pressed, and halts when
 *  released. */
struct DriveHead
{
    explicit DriveHead(robot::Axis axis_ = robot::Axis::Pan, int direction_ = 0,
                       std::optional<double> speed_ = std::nullopt)
        : axis(axis_), direction(direction_), speed(speed_)
    {
    }
    robot::Axis axis{robot::Axis::Pan};
    int direction{0};
    /** rad/s, a magnitude (the direction gives the sign), 0 to 2.62; when not given, the
     *  session's pan_speed or tilt_speed. A speed out of range is refused (said in a message). */
    std::optional<double> speed;
};
/** Points the head (rad) at the session's pan and tilt speeds; an angle beyond the head's
 *  limits is refused (said in a message naming the axis, the value and the limit). */
struct PointHead
{
    double pan{0}, tilt{0};
};
struct LoadMap
{
    std::string path;  //!< any map format marco reads
};
/** A blank map: nothing on it, everything free, a square of side m centred on the origin. */
struct NewBlankMap
{
    double side{10.0};  //!< m
};
/** Gives up the map (a plan being made is cancelled; the robot stays). */
struct CloseMap
{
};
/** The planner's parameters from the next plan on (the map is prepared again where they
 *  change what it is prepared for: the safety radius, the passages, ...). */
struct SetPlannerParams
{
    planner::PlannerParams params;
};
/** The speeds the head keys and pointing move the head at, rad/s. */
struct SetHeadSpeeds
{
    double pan{0.52}, tilt{0.35};
};
/** A drive key pressed (direction +1 forward / anticlockwise, -1 back / clockwise) or
 *  released (0): the channel is the hand's while pressed, at the speed given or the session's
 *  drive or turn speed. */
struct Drive
{
    explicit Drive(navigator::Channel channel_ = navigator::Channel::Translation,
                   int direction_ = 0, std::optional<double> speed_ = std::nullopt)
        : channel(channel_), direction(direction_), speed(speed_)
    {
    }
    navigator::Channel channel{navigator::Channel::Translation};
    int direction{0};
    /** A magnitude (the direction gives the sign): m/s, 0 to 1.2, for the translation; rad/s,
     *  0 to 2.1, for the rotation. When not given, the session's drive or turn speed (as
     *  SetDriveSpeeds last set them). A speed out of range is refused (said in a message). */
    std::optional<double> speed;
};
struct SetDriveSpeeds
{
    double drive{0.2}, turn{0.35};  //!< m/s, rad/s
};
struct SwitchBehaviour
{
    std::string name;
    bool on{true};
};
struct SetBehaviourParameter
{
    std::string name, parameter;
    double value{0};
};
struct SetBehaviourPriority
{
    std::string name;
    int priority{0};
};
struct LoadActivity
{
    std::string path;
};
enum class ActivityAction
{
    Pause,
    Resume,
    Remove
};
struct ControlActivity
{
    std::string name;
    ActivityAction action{ActivityAction::Pause};
};
/** Plans from where the robot is to the goal and shows the path, without driving. */
struct PlanTo
{
    explicit PlanTo(const mrpt::math::TPoint2D& goal_, std::optional<std::uint64_t> seed_ = {})
        : goal(goal_), seed(seed_)
    {
    }
    mrpt::math::TPoint2D goal;
    /** The roadmap's seed for this plan only (the planner's when not given): planning again
     *  with another seed gives another roadmap. */
    std::optional<std::uint64_t> seed;
};
/** Drives to the goal last planned (planning again from where the robot is then). */
struct Follow
{
};
struct NavigateTo
{
    std::vector<mrpt::math::TPoint2D> goals;
};
struct CancelNavigation
{
};
struct PauseNavigation
{
};
struct ResumeNavigation
{
};
/** Records the robot, the head's angles and the camera's frames (each with the camera's pose
 *  on the robot then) into an MRPT rawlog. */
struct StartRecording
{
    std::string path;  //!< an MRPT rawlog
};
struct StopRecording
{
};
/** The sonar localiser on the map, from now on: tracking from `pose` (the map's frame; "set
 *  pose here"), or globally (none: particles over the free space). Whatever steers by the
 *  robot's pose (keys aside: the navigator, the behaviours, the activities) steers by its
 *  estimate. Refused, in a message, without a robot or a map. */
struct Localize
{
    std::optional<mrpt::math::TPose2D> pose;
};
/** The localiser off: the robot's pose is its odometry again. */
struct StopLocalizing
{
};
/** The localiser's parameters from its next start (throws core::ParamError naming the field:
 *  said in a message, the old ones kept). */
struct SetLocalizeParams
{
    localize::LocalizeParams params;
};
enum class ReplayAction
{
    Play,
    Pause,
    SetSpeed,  //!< value: recorded seconds per second, above 0 (Pause holds it)
    Seek       //!< value: s of the recording's played time (clamped to its start and end)
};
/** Plays, pauses, sets the speed of or seeks the rawlog the robot replays (Snapshot::replay
 *  shows where it is); refused, in a message, when the robot is not a replay. A seek starts
 *  the trail again from where the replay is then. */
struct ControlReplay
{
    ReplayAction action{ReplayAction::Play};
    double value{0};
};
}  // namespace command

using Command =
    std::variant<command::Connect, command::Attach, command::Disconnect, command::AttachHead,
                 command::ConnectHead, command::DisconnectHead, command::ConnectCamera,
                 command::DisconnectCamera, command::DriveHead, command::PointHead,
                 command::LoadMap, command::NewBlankMap, command::CloseMap,
                 command::SetPlannerParams, command::SetHeadSpeeds, command::Drive,
                 command::SetDriveSpeeds, command::SwitchBehaviour, command::SetBehaviourParameter,
                 command::SetBehaviourPriority, command::LoadActivity, command::ControlActivity,
                 command::PlanTo, command::Follow, command::NavigateTo, command::CancelNavigation,
                 command::PauseNavigation, command::ResumeNavigation, command::StartRecording,
                 command::StopRecording, command::ControlReplay, command::Localize,
                 command::StopLocalizing, command::SetLocalizeParams>;

// ---- events ----
struct SessionEvent
{
    enum class Kind
    {
        Robot,       //!< robot: what the robot said
        Navigation,  //!< navigation: what the navigator did
        Message      //!< text: a command's outcome, an activity's line, an error
    };
    Kind kind{Kind::Message};
    double time{0};    //!< s, robot clock
    std::string text;  //!< for people, whatever the kind
    std::optional<robot::RobotEvent> robot;
    std::optional<navigator::NavEvent> navigation;
};

/** One listener's events, oldest first; take() from any thread. */
class EventQueue
{
public:
    explicit EventQueue(std::size_t capacity) : m_capacity(capacity) {}
    std::vector<SessionEvent> take();
    std::uint64_t dropped() const;  //!< the oldest, dropped when the queue was full
    void push(const SessionEvent& e);

private:
    mutable std::mutex m_mutex;
    std::size_t m_capacity;
    std::deque<SessionEvent> m_events;
    std::uint64_t m_dropped{0};
};

class PlanningWorker;

class Session
{
public:
    /** Starts the thread. Throws core::ParamError for bad params. */
    explicit Session(SessionParams params = {});
    /** Stops the thread (a plan being made is cancelled), closes the activities and the
     *  recording, stops the robot. */
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    /** From any thread; carried out at the start of the next cycle. */
    void post(Command command);
    /** The latest snapshot (never null: before the first cycle, an empty one). */
    std::shared_ptr<const Snapshot> snapshot() const;
    /** A queue that gets every event from now on, until the listener drops it. */
    std::shared_ptr<EventQueue> listen();
    /** Cycles run so far. */
    std::uint64_t cycles() const;
    /** A stepped session (SessionParams::stepped) runs n more cycles; returns once they have
     *  run, their snapshot published (or the session stopped). Throws std::logic_error if the
     *  session is not stepped. */
    void runCycles(std::uint64_t n = 1);
    /** Stops the loop's thread for good (commands posted later are not carried out). */
    void stop();
    /** The loop's timing (cycles, overruns, and with keep_timings the spreads of the period
     *  and of the work), once stopped. */
    pacing::RunStats timing() const;
    /** Every cycle's timing, with keep_timings, once stopped (the slowest ones say which work
     *  was slow). */
    std::vector<pacing::CycleTiming> cycleTimings() const;

    struct Impl;

private:
    std::unique_ptr<Impl> m;
};

}  // namespace marco::session
