// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/Diagnostic.h>
#include <marco/localize/OfflineLocalization.h>
#include <marco/mapping/RawlogMapping.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marco::mapping
{
std::optional<mrpt::math::TPose2D> poseOf(const robot::RobotState& state, PoseSource source)
{
    switch (source)
    {
        case PoseSource::Odometry:
            return state.wheel_odometry.value_or(state.odometry);
        case PoseSource::GroundTruth:
            return state.ground_truth;
        case PoseSource::Localized:
            return state.wheel_odometry ? std::optional(state.odometry) : std::nullopt;
    }
    return std::nullopt;
}

BuildResult buildFromRecording(robot::Robot& replay, double duration_s, SonarMapper& mapper,
                               localize::Localizer* localizer, double step_s,
                               const std::function<void(double)>& progress)
{
    const PoseSource source = mapper.params().poses;
    if (source == PoseSource::Localized && localizer == nullptr)
    {
        throw std::invalid_argument("a map placed by the localiser's estimate needs a localiser");
    }
    if (!(step_s > 0 && std::isfinite(step_s)))
    {
        throw std::invalid_argument("the step must be a positive number of seconds");
    }
    BuildResult r;
    const double t0 = replay.state().time;
    const std::size_t before = mapper.echoesInserted();
    const auto maxSteps = static_cast<std::size_t>(std::max(0.0, duration_s) / step_s) + 10;
    localize::PlayProgress played(progress, t0, duration_s);
    for (std::size_t k = 0; k < maxSteps; ++k)
    {
        robot::RobotState s = replay.update(step_s);
        if (source == PoseSource::Localized)
        {
            localizer->update(s);
            s.wheel_odometry = s.odometry;
            s.odometry = localizer->estimate();
        }
        if (const auto pose = poseOf(s, source))
        {
            mapper.addState(s, *pose);
            ++r.states;
            r.path.push_back(*pose);
        }
        else
        {
            ++r.no_pose;
        }
        played.at(s.time);
        r.duration = s.time - t0;
        if (s.ended)
        {
            break;
        }
    }
    if (r.states == 0 && source == PoseSource::GroundTruth)
    {
        throw core::InputError("", 0,
                               "the recording has no ground truth (a simulator's GROUND_TRUTH "
                               "records) to place the echoes by: choose --poses odometry");
    }
    mapper.flush();
    played.done();
    r.echoes = mapper.echoesInserted() - before;
    return r;
}

}  // namespace marco::mapping
