// SPDX-License-Identifier: BSD-3-Clause
// A mission file: an INI that says which map and robot, where to go, which
// behaviours and activity, which follower, and where the report, image and rawlog go. Other
// tools write these files, so the section and key names are an interface:
//
//   [mission]  map robot start goals activity behaviours follower speed_mmps time_limit_s seed
//              report image rawlog cycle_ms activity_instruction_limit activity_memory_mb
//   [behaviour.NAME]  priority, timeout_ms and the behaviour's parameters
//   [robot] [roadmap] [search] [smoothing]  the planner's (config/planner.ini), [raster]
//   [follow]  the follower's (config/follow.ini), [reactive]  MRPT's reactive navigator's,
//   [sim]  the simulator's (config/sim.ini)
//
// Relative input paths (map, activity, a sim: map, a rawlog: robot) are looked up next to the
// mission file first, then in the working directory; outputs are relative to the working
// directory.
#pragma once

#include <marco/activity/Activity.h>
#include <marco/core/Diagnostic.h>
#include <marco/follow/PurePursuit.h>
#include <marco/follow/ReactiveFollower.h>
#include <marco/map/Rasterizer.h>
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
