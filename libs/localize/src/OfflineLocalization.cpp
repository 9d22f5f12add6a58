// SPDX-License-Identifier: BSD-3-Clause
#include <marco/localize/OfflineLocalization.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace marco::localize
{
void ErrorStats::add(double e)
{
    max = std::max(max, e);
    sum += e;
    sum_sq += e * e;
    ++n;
}

double ErrorStats::rms() const
{
    return n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
}

void UpdateTimes::add(const UpdateStats& s)
{
    sum += s.cpu_s;
    max = std::max(max, s.cpu_s);
    particles += s.particles;
    ++n;
}

void PlayProgress::at(double t)
{
    if (!m_report || !(m_duration > 0))
    {
        return;
    }
    const int percent = static_cast<int>(std::clamp((t - m_t0) / m_duration, 0.0, 1.0) * 100);
    if (percent != m_lastPercent)
    {
        m_lastPercent = percent;
        m_report(percent / 100.0);
    }
}

void PlayProgress::done()
{
    if (m_report)
    {
        m_report(1.0);
    }
}

namespace
{
double distance(const mrpt::math::TPose2D& a, const mrpt::math::TPose2D& b)
{
    return std::hypot(a.x - b.x, a.y - b.y);
}
}  // namespace

OfflineResult localizeOffline(robot::Robot& replay, Localizer& localizer, double duration_s,
                              const OfflineOptions& options,
                              const std::function<void(double)>& progress)
{
    if (!(options.step > 0 && std::isfinite(options.step)) ||
        !(options.sample_period > 0 && std::isfinite(options.sample_period)))
    {
        throw std::invalid_argument("the offline step and sample period must be positive (got " +
                                    std::to_string(options.step) + " and " +
                                    std::to_string(options.sample_period) + " s)");
    }
    if (!replay.capabilities().ends)
    {
        throw std::invalid_argument("offline localisation needs a recording, a robot that ends");
    }
    OfflineResult r;
    const double t0 = replay.state().time;
    double nextSample = t0;
    PlayProgress played(progress, t0, duration_s);
    // a recording ends; the bound only keeps a robot that never says so from running forever
    const auto maxSteps = static_cast<std::size_t>(std::max(0.0, duration_s) / options.step) + 10;
    for (std::size_t k = 0; k < maxSteps; ++k)
    {
        const robot::RobotState s = replay.update(options.step);
        if (localizer.update(s))
        {
            r.times.add(localizer.stats());
            if (!r.converged_at && localizer.converged())
            {
                r.converged_at = s.time;
            }
        }
        if (s.time >= nextSample - 1e-9 || s.ended)
        {
            nextSample = s.time + options.sample_period;
            EstimateSample e{s.time, localizer.estimate(), s.odometry, s.ground_truth,
                             localizer.converged()};
            if (e.truth)
            {
                r.estimate_error.add(distance(e.estimate, *e.truth));
                r.odometry_error.add(distance(e.odometry, *e.truth));
            }
            r.samples.push_back(e);
        }
        played.at(s.time);
        if (s.ended)
        {
            break;
        }
    }
    played.done();
    return r;
}

}  // namespace marco::localize
