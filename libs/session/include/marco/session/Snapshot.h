// SPDX-License-Identifier: BSD-3-Clause
// What a session shows at one cycle: an immutable value, published whole every cycle. The
// parts that change seldom and are large (the path, the trail, the messages) are shared
// between snapshots, so a copy costs little.
#pragma once

#include <marco/activity/Activity.h>
#include <marco/behaviour/Behaviour.h>
#include <marco/camera/FrameGrabber.h>
#include <marco/map/Rasterizer.h>
#include <marco/navigator/ControlLoop.h>
#include <marco/navigator/Navigator.h>
#include <marco/robot/PanTilt.h>
#include <marco/robot/Robot.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace marco::session
{
struct BehaviourView
{
    std::string name;
    bool active{false};
    double activity{0};  //!< 0 to 1, this cycle (0 when off)
    int priority{0};
    double timeout{0};  //!< s (0: none)
    /** As users set them (value, min and max in each one's unit, mm, deg, ...), each with
     *  its value in SI. */
    std::vector<behaviour::Parameter> parameters;
};

/** The pan-tilt head, as it was this cycle. */
struct HeadView
{
    std::string name;  //!< the address connected to, or what brought it ("sim head")
    /** Connection, angles (rad, positive left and up), rates (rad/s), speeds, targets and the
     *  latest error. */
    robot::PanTiltState state;
    robot::PanTiltLimits limits;
};

/** The camera, as it was this cycle. */
struct CameraView
{
    std::string source;  //!< as connected ("sim", a device, a file, a URL)
    /** The newest frame the grabbing thread has, with its segmented image; null before the
     *  first. Shared, never copied: a frame stays as long as a reader holds it. */
    std::shared_ptr<const camera::Capture> latest;
    camera::GrabberStats stats;  //!< frames grabbed and dropped, errors, the rate achieved
    double fps{0};               //!< the rate asked for
};

/** The rawlog being replayed, as it was this cycle. */
struct ReplayView
{
    double time_s{0};      //!< s of the recording played so far
    double duration_s{0};  //!< s it lasts (long silences capped, as they are played)
    double speed{1};       //!< recorded seconds per second
    bool paused{false};
    bool ended{false};  //!< played to its end
};

/** The sonar localiser, as it was this cycle. */
struct LocalizationView
{
    mrpt::math::TPose2D estimate;  //!< in the map's frame (also the robot's odometry now)
    mrpt::math::TPose2D wheels;    //!< the wheels' own odometry
    bool converged{false};         //!< localised (else lost: the particles are spread)
    /** Some of its particles (at most SessionParams::particles_shown), shared: a new list
     *  after each filter update only. */
    std::shared_ptr<const std::vector<mrpt::math::TPose2D>> particles;
    std::size_t particle_count{0};  //!< all of them
    std::uint64_t updates{0};       //!< filter updates so far
    double update_ms{0};            //!< CPU time the latest one took
};

struct Snapshot
{
    std::uint64_t cycle{0};  //!< 0: before the first
    std::string robot_name;  //!< the address connected to ("" with no robot)
    /** Pose (odometry), speeds, sonar readings with their times, bumpers, battery, motors,
     *  the connection's state, and the true pose when simulated. */
    robot::RobotState robot;
    navigator::Drivers drivers;                    //!< who drove each channel this cycle
    std::optional<HeadView> head;                  //!< none without a head
    std::optional<CameraView> camera;              //!< none without a camera
    std::optional<ReplayView> replay;              //!< none unless the robot replays a rawlog
    std::optional<LocalizationView> localization;  //!< none while the localiser is off
    navigator::NavigatorStatus navigation;
    std::shared_ptr<const std::vector<mrpt::math::TPoint2D>> path;  //!< planned (m), or null
    /** The latest plan made (its roadmap, search, pruned and smoothed paths), found or not;
     *  null before the first and once the map changes. */
    std::shared_ptr<const planner::PlanResult> plan;
    /** A plan is being made (PlanTo's, or a navigation's leg). */
    bool planning{false};
    std::shared_ptr<const std::vector<mrpt::math::TPose2D>> trail;  //!< where it went, oldest first
    std::vector<BehaviourView> behaviours;
    std::vector<activity::Activities::Info> activities;
    std::shared_ptr<const std::vector<std::string>> messages;  //!< the latest, oldest first
    std::uint64_t messages_total{0};          //!< every message so far (the list keeps the latest)
    std::string map;                          //!< the map planned on ("" without one)
    std::shared_ptr<const map::World> world;  //!< the map's geometry, or null
    std::shared_ptr<const map::Raster> raster;  //!< the map's cells as planned on, or null
    std::string recording;                      //!< the rawlog being written ("" when not)
    double work_s{0};                           //!< what the last cycle took, s of wall time
    /** s since the UNIX epoch (the system clock) when this snapshot was made, just after the
     *  robot's update: what a ROS message of it is stamped with. */
    double wall_time{0};
};

}  // namespace marco::session
