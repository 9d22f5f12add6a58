// SPDX-License-Identifier: BSD-3-Clause
// A recorded run localised after the fact: a robot that plays a recording (a
// rawlog::ReplayRobot) is stepped to its end and every state fed to a Localizer, as a mission
// feeds it live; the estimates are sampled and, where the recording carries the truth, scored
// against it beside the odometry.
//
//   rawlog::ReplayRobot replay(rawlog::readRawlog(path));
//   localize::Localizer loc(raster, params);
//   loc.track(replay.state().odometry);               // or loc.global()
//   const auto run = localize::localizeOffline(replay, loc, {}, progress);
#pragma once

#include <marco/localize/Localizer.h>

#include <functional>
#include <optional>
#include <vector>

namespace marco::localize
{
/** A distance (m) gathered sample by sample: its largest, mean and root mean square. */
struct ErrorStats
{
    double max{0}, sum{0}, sum_sq{0};
    std::size_t n{0};
    void add(double e);
    double mean() const { return n > 0 ? sum / static_cast<double>(n) : 0.0; }
    double rms() const;
};

/** The CPU time of the filter's updates. */
struct UpdateTimes
{
    double sum{0}, max{0};  //!< s
    std::size_t n{0}, particles{0};
    void add(const UpdateStats& s);
    double mean() const { return n > 0 ? sum / static_cast<double>(n) : 0.0; }  //!< s
};

/** The share of a recording played, reported to a callback once per whole percent. */
class PlayProgress
{
public:
    /** report may be empty (nothing is reported); t0 and duration_s in the recording's clock. */
    PlayProgress(std::function<void(double)> report, double t0, double duration_s)
        : m_report(std::move(report)), m_t0(t0), m_duration(duration_s)
    {
    }
    /** Played up to t (s). */
    void at(double t);
    /** All played: reports 1. */
    void done();

private:
    std::function<void(double)> m_report;
    double m_t0, m_duration;
    int m_lastPercent{-1};
};

/** One sample of a run localised offline. */
struct EstimateSample
{
    double time{0};                            //!< s, the recording's clock
    mrpt::math::TPose2D estimate;              //!< in the map's frame
    mrpt::math::TPose2D odometry;              //!< the wheels'
    std::optional<mrpt::math::TPose2D> truth;  //!< where the recording carries it
    bool converged{false};
};

struct OfflineOptions
{
    /** s (Default=100 ms) of recorded time per step, as a mission's cycle. */
    double step{0.1};
    /** s (Default=100 ms) between two samples of the result. */
    double sample_period{0.1};
};

struct OfflineResult
{
    std::vector<EstimateSample> samples;
    UpdateTimes times;
    /** Against the truth, at every sample that has it (n == 0: none had it). */
    ErrorStats estimate_error, odometry_error;
    /** s of the recording's clock at which the particles first converged (none: never). */
    std::optional<double> converged_at;
};

/** Steps replay (a robot that ends: capabilities().ends) until its state says ended, feeding
 *  every state to localizer (already started with track() or global()). progress, when given,
 *  is called with the share played (0 to 1) about every percent. Throws std::invalid_argument
 *  for a step or sample period that is not a positive number, or a robot that does not end. */
OfflineResult localizeOffline(robot::Robot& replay, Localizer& localizer, double duration_s,
                              const OfflineOptions& options = {},
                              const std::function<void(double)>& progress = {});

}  // namespace marco::localize
