// SPDX-License-Identifier: BSD-3-Clause
// A mission file: an INI that says which map and robot, where to go, which
// behaviours and activity, which follower, and where the report, image and rawlog go. Other
// tools write these files, so the section and key names are an interface:
//
//   [mission]  map robot ptu camera start goals activity behaviours follower speed_mmps
//              time_limit_s seed report image rawlog built_map cycle_ms
//              activity_instruction_limit activity_memory_mb
//   [behaviour.NAME]  priority, timeout_ms and the behaviour's parameters
//   [camera]  the camera's image (camera::CameraParams: width height hfov_deg fx fy cx cy fps
//             segmentation), head_config = a head.ini (its [head], [camera] and [sim_camera];
//             the keys here override its [camera]), segmented = true to segment every frame
//   [robot] [roadmap] [search] [smoothing]  the planner's (config/planner.ini), [raster]
//   [follow]  the follower's (config/follow.ini), [reactive]  MRPT's reactive navigator's,
//   [sim]  the simulator's (config/sim.ini), [localization]  the sonar localiser's
//   (config/localize.ini), [mapping]  the sonar map's (config/mapping.ini)
//
// The camera head: `ptu = ADDRESS` (marco::connect::HeadAddress; with a simulated robot, sim is
// the simulator's head) is updated every cycle in the mission's time and driven by the
// activity (ptu.pan, ptu.tilt, ...); `camera = SOURCE` (camera::SourceAddress; sim renders the
// map the robot is simulated in from its true pose and the head's angles) is grabbed in the
// mission's time at [camera] fps. With a rawlog, every frame is recorded as "CAMERA" (and its
// segmented picture as "CAMERA_SEGMENTED") with the camera's pose on the robot, and the head's
// angles as "PTU". Without a head, the camera looks straight ahead (pan and tilt 0).
//
// Relative input paths (map, activity, a sim: map, a rawlog: robot, head_config, a file: or
// dir: camera) are looked up next to the mission file first, then in the working directory;
// outputs are relative to the working directory.
#pragma once

#include <marco/activity/Activity.h>
#include <marco/camera/CameraParams.h>
#include <marco/core/Diagnostic.h>
#include <marco/follow/PurePursuit.h>
#include <marco/follow/ReactiveFollower.h>
#include <marco/localize/LocalizeParams.h>
#include <marco/map/Rasterizer.h>
#include <marco/mapping/MappingParams.h>
#include <marco/navigator/Navigator.h>
#include <marco/planner/PlannerParams.h>
#include <marco/sim/SimParams.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace marco::mission
{
/** [behaviour.NAME]: what the mission changes of a behaviour (checked against its ranges). */
struct BehaviourSetting
{
    std::optional<int> priority;
    std::optional<double> timeout;  //!< s (the file's timeout_ms, converted at load)
    std::vector<std::pair<std::string, double>> parameters;
};

struct MissionSpec
{
    std::string source;        //!< the mission file, for messages
    std::string map;           //!< the map file (resolved)
    std::string robot{"sim"};  //!< a robot address (see marco::connect), paths resolved
    std::string ptu;           //!< a head address (see marco::connect); empty: no head
    std::string camera;        //!< a camera source address, paths resolved; empty: no camera
    /** The head's geometry, the camera's image and the simulated camera's scene: the code's
     *  defaults, then [camera] head_config's file, then the [camera] keys. */
    camera::HeadConfig head;
    std::string head_config;  //!< [camera] head_config (resolved), or none
    bool segmented{false};    //!< [camera] segmented: each frame segmented by head.camera's method
    std::optional<mrpt::math::TPose2D> start;  //!< m, m, rad; none: the map's start pose
    std::vector<mrpt::math::TPoint2D> goals;   //!< m, visited in order (names resolved on the map)
    std::string activity;                      //!< a Lua file (resolved), or none
    activity::ActivityParams
        activity_params;  //!< its limits: activity_instruction_limit, activity_memory_mb
    std::vector<std::string> behaviours;   //!< active from the start
    std::string follower{"pure_pursuit"};  //!< pure_pursuit | control_points | reactive
    double speed_mmps{300};                //!< following speed (overrides [follow] speed_mmps)
    double time_limit_s{300};              //!< of the robot's time
    std::uint64_t seed{1};                 //!< of the simulation and the planner's sampling
    double cycle_ms{100};                  //!< control cycle (Saphira's was 100 ms)
    std::string report, image, rawlog;     //!< outputs; empty: not written
    std::map<std::string, BehaviourSetting> behaviour_settings;
    planner::PlannerParams planner;
    map::RasterParams raster;
    follow::FollowParams follow;
    follow::ReactiveParams reactive;       //!< for follower = reactive
    navigator::NavigatorParams navigator;  //!< replanning; goal_tolerance_m is [follow]'s
    sim::SimParams sim;
    /** [localization]: with enabled = true, the followers and behaviours steer by the sonar
     *  localiser's estimate, not the odometry. */
    localize::LocalizeParams localization;
    /** [mapping]: with enabled = true, an occupancy grid built from the sonars as the mission
     *  runs, written to built_map (by default beside the report, as REPORT.gridmap.gz). */
    mapping::MappingParams mapping;
    std::string built_map;  //!< [mission] built_map, an output
};

/** The followers a mission can use. */
const std::vector<std::string>& followerNames();
/** The same for messages: "pure_pursuit, control_points or reactive". */
std::string followerChoices();

/** Reads and checks a mission file. Throws core::InputError naming the file, the line and the
 *  key for anything wrong (a missing map, an unknown behaviour, a parameter out of its range,
 *  a goal that is neither two numbers nor the name of one of the map's goals...). A key a
 *  section does not have and a key given twice are errors too (the message suggests the
 *  nearest key); a section nobody reads is a warning, unless it misspells a known one
 *  ([mision], [behavior.stop]): see marco/core/IniFile.h. */
MissionSpec loadMission(const std::string& path, core::Diagnostics& warnings);

/** Refuses, before anything runs, outputs that would destroy or lose something: an output
 *  (report, image and its other format, rawlog) that is an input (the mission file, the map
 *  and the files it reads: a ROS map's image, a thesis map's objects folder; the activity, a
 *  rawlog or sim map robot), two outputs that are one file, and a folder given as an output.
 *  Paths are compared canonically (./x, ../dir/x and symbolic links are the same file). Also
 *  makes missing output folders and checks the image's extension. Throws core::InputError
 *  naming the mission file's key. */
void checkOutputs(const MissionSpec& spec);

/** Empty when p (m) is on the raster's grid, else "(x, y) mm is off the map (x a to b mm,
 *  y c to d mm)": a goal or start there is bad input, not a path that cannot be found. */
std::string offTheMap(const map::Raster& raster, const mrpt::math::TPoint2D& p);

}  // namespace marco::mission
