// SPDX-License-Identifier: BSD-3-Clause
// Running a mission headless: the robot is opened, the goals are planned in turn
// and followed through the control loop with the mission's behaviours (and activity), or, with
// no goals, the behaviours run until the time limit (the thesis' corridor experiments). What
// happened is measured on the ground truth when simulated (on the odometry otherwise), and
// written as the report JSON, the thesis' saved image (PNG and TIFF) and a rawlog.
#pragma once

#include <marco/core/Progress.h>
#include <marco/evaluation/Measures.h>
#include <marco/follow/Failure.h>
#include <marco/mapping/MapScore.h>
#include <marco/mapping/OdometryCalibration.h>
#include <marco/mission/MissionSpec.h>
#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <memory>
#include <optional>

namespace marco::mission
{
using evaluation::BehaviourStats;
using evaluation::TrajectorySample;

struct Leg
{
    mrpt::math::TPoint2D goal;
    bool planned{false}, reached{false};
    std::string message;                      //!< the planner's; why it failed, when it did
    std::vector<mrpt::math::TPoint2D> curve;  //!< the planned, smoothed path (m): the last plan
    double planned_length_mm{0};
    double time_s{0};  //!< when reached
    int replans{0};    //!< times it was planned again around what blocked it
};

/** The camera head as the mission left it. */
struct HeadReport
{
    std::string address;     //!< ptu = as written
    std::string connection;  //!< at the end: "connected", "lost", ...
    double pan{0}, tilt{0};  //!< rad, the angles at the last cycle
    /** The head's errors during the mission: a unit's error replies, a lost link, targets
     *  refused (which are also script errors in the log). */
    std::uint64_t errors{0};
    std::string last_error;  //!< the latest of them; "" for none
};

/** What the camera gave. */
struct CameraReport
{
    std::string source;         //!< the source's description
    double fps{0};              //!< frames per second asked for
    std::uint64_t grabbed{0};   //!< frames the source gave
    std::uint64_t recorded{0};  //!< of them written to the rawlog
    std::uint64_t segmented{0};
    double mean_marked_fraction{0};  //!< of the segmented frames (floor or edges), 0 to 1
    std::uint64_t errors{0};         //!< failed opens and grabs
    std::string last_error;
};

/** How far the localiser's estimate was from the simulator's truth, at every cycle. */
struct PoseErrorReport
{
    double max_mm{0}, mean_mm{0}, rms_mm{0};
};

/** With [mapping] enabled: the map built from the sonars, and its score against the world
 *  simulated (an in-process simulator's). */
struct BuiltMapReport
{
    std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> grid;
    std::size_t echoes{0};  //!< inserted
    std::optional<mapping::MapScore> score;
    /** With poses = calibrated: the odometry's calibration the map was built by. */
    std::optional<mapping::OdometryCalibration> calibration;
};

struct MissionReport
{
    bool done{false};     //!< goals reached, or (no goals) the behaviours ran without collision
    bool reached{false};  //!< every goal reached (false with no goals)
    follow::FailureReason failure{follow::FailureReason::None};  //!< why it is not done
    std::string outcome;                                         //!< one line for people
    double time_s{0};
    double path_length_mm{0};  //!< travelled
    double max_deviation_mm{0},
        mean_deviation_mm{0};  //!< from the planned curves, after the first 0.5 m of each
    std::uint64_t collisions{0};
    std::vector<TrajectorySample> contacts;  //!< when and where (the robot's pose) it bumped
    double min_clearance_mm{0};              //!< between the robot's body and the nearest obstacle
    int braking_events{0};
    mrpt::math::TPose2D final_pose;
    bool ground_truth{false};                  //!< poses are the simulator's truth (else odometry)
    std::vector<TrajectorySample> trajectory;  //!< at 10 Hz (every cycle of 100 ms or more)
    std::vector<BehaviourStats> behaviours;
    std::vector<Leg> legs;
    std::vector<std::string> log;        //!< warnings, activity output, events
    std::optional<HeadReport> head;      //!< with ptu =
    std::optional<CameraReport> camera;  //!< with camera =
    /** With [localization] enabled on a simulator: the estimate against the truth (the
     *  deviations stay measured on the truth). */
    std::optional<PoseErrorReport> pose_error;
    /** With [localization] enabled: the estimate at 10 Hz, as `trajectory` is the truth. */
    std::vector<TrajectorySample> estimated_trajectory;
    std::optional<BuiltMapReport> built_map;
    std::shared_ptr<const map::Raster> map;  //!< the mission's map as planned on, for the image
    std::shared_ptr<const map::World>
        world;  //!< the map as loaded, for the image's forbidden zones
};

/** Runs it. Throws core::InputError for bad input found late (a map that does not load, a
 *  start off the map, an activity with a syntax error) and std::runtime_error naming the
 *  address when the robot cannot be connected; everything else is in the report. progress:
 *  simulated time over the time limit (goals done over goals when there are goals); a cancel
 *  ends the run as a lost robot would, and the report says so. */
MissionReport runMission(const MissionSpec& spec,
                         const std::function<void(const std::string&)>& log = {},
                         const core::Progress& progress = {});

nlohmann::json reportJson(const MissionReport& report);

/** The map (report.map, or spec.map loaded again when the report has none) with the planned
 *  curves (blue) and the path followed (red dots), as the thesis saved it, and the start at its
 *  heading, the numbered goals, the robot's footprint at the end, the contacts, the forbidden
 *  zones, the outcome, a scale bar and a legend. Writes `path` and the same picture in the
 *  other format (.png and .tiff). Throws std::runtime_error when it cannot be written. */
void writeMissionImage(const MissionSpec& spec, const MissionReport& report,
                       const std::string& path);

/** Where a built map goes when the mission names no built_map: beside its report,
 *  "out/r.json" -> "out/r.gridmap.gz". */
std::string builtMapBeside(const std::string& report);

/** The picture written beside a built map: "out/x.gridmap.gz" -> "out/x.gridmap.png". */
std::string builtMapPicture(const std::string& built_map);

/** Writes the outputs the spec names (report, image, the built map and its picture,
 *  builtMapPicture(); the rawlog is written while running). */
void writeOutputs(const MissionSpec& spec, const MissionReport& report);

}  // namespace marco::mission
