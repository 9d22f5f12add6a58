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
        case PoseSource::Calibrated:  // (as measured: calibrated once the whole run is known)
            return state.wheels();
        case PoseSource::GroundTruth:
            return state.ground_truth;
        case PoseSource::Localized:
            return state.wheel_odometry ? std::optional(state.odometry) : std::nullopt;
    }
    return std::nullopt;
}

BuildResult mapCalibrated(const std::vector<robot::RobotState>& run, SonarMapper& mapper)
{
    BuildResult r;
    CalibrationParams params = mapper.params().calibration;
    params.max_range = mapper.params().max_range;
    r.calibration = calibrateOdometry(run, params);
    std::vector<mrpt::math::TPose2D> odometry;
    odometry.reserve(run.size());
    for (const auto& s : run)
    {
        odometry.push_back(s.wheels());
    }
    const std::size_t before = mapper.echoesInserted();
    r.path = recalibrated(odometry, *r.calibration);
    for (std::size_t k = 0; k < run.size(); ++k)
    {
        mapper.addState(run[k], r.path[k]);
    }
    mapper.flush();
    r.states = run.size();
    r.echoes = mapper.echoesInserted() - before;
    if (!run.empty())
    {
        r.duration = run.back().time - run.front().time;
    }
    return r;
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
    std::vector<robot::RobotState> run;  // PoseSource::Calibrated: mapped once calibrated
    for (std::size_t k = 0; k < maxSteps; ++k)
    {
        robot::RobotState s = replay.update(step_s);
        if (source == PoseSource::Localized)
        {
            localizer->update(s);
            s.wheel_odometry = s.odometry;
            s.odometry = localizer->estimate();
        }
        if (source == PoseSource::Calibrated)
        {
            run.push_back(s);
        }
        else if (const auto pose = poseOf(s, source))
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
    if (source == PoseSource::Calibrated)
    {
        const BuildResult mapped = mapCalibrated(run, mapper);
        r.states = mapped.states;
        r.path = mapped.path;
        r.calibration = mapped.calibration;
    }
    mapper.flush();
    played.done();
    r.echoes = mapper.echoesInserted() - before;
    return r;
}

}  // namespace marco::mapping
