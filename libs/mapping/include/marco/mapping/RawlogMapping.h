// SPDX-License-Identifier: BSD-3-Clause
// A map built from a recorded run: a robot that plays the recording (rawlog::ReplayRobot) is
// stepped to its end and every state fed to a SonarMapper, placed by the poses asked for: the
// wheels' odometry, the simulator's ground truth, or the sonar localiser's estimate on a known
// map, run alongside as a mission would run it live.
#pragma once

#include <marco/localize/Localizer.h>
#include <marco/mapping/OdometryCalibration.h>
#include <marco/mapping/SonarMapper.h>

#include <functional>
#include <optional>
#include <vector>

namespace marco::mapping
{
/** Where a state says the robot is, by source: the wheels' odometry (wheel_odometry when the
 *  odometry is a localiser's estimate), the ground truth, or the estimate (a state of a
 *  localize::LocalizedRobot, whose odometry it is). None when the state has no ground truth,
 *  or no estimate (no wheel_odometry beside it). */
std::optional<mrpt::math::TPose2D> poseOf(const robot::RobotState& state, PoseSource source);

/** What building from a recording did. */
struct BuildResult
{
    double duration{0};                     //!< s of the recording played
    std::size_t states{0};                  //!< states fed to the mapper
    std::size_t echoes{0};                  //!< echoes inserted
    std::size_t no_pose{0};                 //!< states left out for want of the pose asked for
    std::vector<mrpt::math::TPose2D> path;  //!< the pose of each state fed, in order
    /** With PoseSource::Calibrated: the odometry's calibration found. */
    std::optional<OdometryCalibration> calibration;
};

/** Maps a whole run's states (in order) with PoseSource::Calibrated: the odometry calibrated
 *  on their echoes (mapper's calibration params, its max_range), then every state fed to
 *  mapper at its calibrated pose, and flushed. */
BuildResult mapCalibrated(const std::vector<robot::RobotState>& run, SonarMapper& mapper);

/** Steps replay (a robot that ends) to its end in steps of step_s and feeds mapper. For
 *  PoseSource::Localized, localizer (started with track() or global()) is fed every state and
 *  its estimate places the echoes; for the other sources it is not needed. For
 *  PoseSource::Calibrated the whole recording is played first, then mapped (mapCalibrated).
 * progress, when given, is called with the share played. Throws std::invalid_argument when
 * localizer is needed and missing, or the step is not positive; core::InputError when the recording
 * has no ground truth and it was asked for. */
BuildResult buildFromRecording(robot::Robot& replay, double duration_s, SonarMapper& mapper,
                               localize::Localizer* localizer = nullptr, double step_s = 0.1,
                               const std::function<void(double)>& progress = {});

}  // namespace marco::mapping
