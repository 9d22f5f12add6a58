// SPDX-License-Identifier: BSD-3-Clause
#include <marco/localize/SonarScan.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/poses/CPose2D.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marco::localize
{
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
constexpr double kHistory = 1.0;  // s of odometry poses kept: a ring fires in 0.32 s
}

SonarScanBuilder::SonarScanBuilder(std::size_t rays, double max_range)
    : m_rays(rays), m_maxRange(max_range)
{
    if (rays < 16 || !(max_range > 0 && std::isfinite(max_range)))
    {
        throw std::invalid_argument(
            "sonar scan: at least 16 rays and a maximum range above 0 m are needed");
    }
}

void SonarScanBuilder::add(const robot::RobotState& state)
{
    m_pose = state.odometry;
    if (m_history.empty() || state.time > m_history.back().first)
    {
        m_history.emplace_back(state.time, state.odometry);
    }
    while (m_history.size() > 2 && m_history.front().first < state.time - kHistory)
    {
        m_history.pop_front();
    }
    for (const robot::SonarReading& r : state.sonars)
    {
        if (r.id < 0)
        {
            continue;
        }
        const auto id = static_cast<std::size_t>(r.id);
        if (id >= m_lastFired.size())
        {
            m_lastFired.resize(id + 1, -1e300);
        }
        if (!(r.time > m_lastFired[id]))
        {
            continue;  // seen already
        }
        m_lastFired[id] = r.time;
        if (!r.echo || !(r.range > 0 && r.range < m_maxRange))
        {
            continue;  // no echo: nothing to weigh (a lost echo says little about a wall)
        }
        // robot at the firing ⊕ sensor on the robot ⊕ the range along the sensor's axis
        const mrpt::poses::CPose2D sensor =
            mrpt::poses::CPose2D(poseAt(r.time)) + mrpt::poses::CPose2D(r.sensor_pose);
        const Echo echo{sensor.asTPose(), r.range, r.id};
        const auto same = std::find_if(m_echoes.begin(), m_echoes.end(),
                                       [&](const Echo& e) { return e.sonar == r.id; });
        if (same != m_echoes.end())
        {
            *same = echo;  // (its newer firing)
        }
        else
        {
            m_echoes.push_back(echo);
        }
    }
}

TPose2D SonarScanBuilder::poseAt(double t) const
{
    if (m_history.empty())
    {
        return m_pose;
    }
    if (t <= m_history.front().first)
    {
        return m_history.front().second;
    }
    if (t >= m_history.back().first)
    {
        return m_history.back().second;
    }
    const auto after = std::lower_bound(m_history.begin(), m_history.end(), t,
                                        [](const auto& h, double v) { return h.first < v; });
    const auto before = std::prev(after);
    const double s = (t - before->first) / (after->first - before->first);
    const TPose2D& a = before->second;
    const TPose2D& b = after->second;
    return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y),
            mrpt::math::wrapToPi(a.phi + s * mrpt::math::wrapToPi(b.phi - a.phi))};
}

std::vector<Echo> SonarScanBuilder::echoes() const
{
    std::vector<Echo> out;
    out.reserve(m_echoes.size());
    const mrpt::poses::CPose2D now(m_pose);
    for (const Echo& e : m_echoes)
    {
        out.push_back({(mrpt::poses::CPose2D(e.sensor) - now).asTPose(), e.range, e.sonar});
    }
    return out;
}

std::vector<TPoint2D> SonarScanBuilder::echoesInRobotFrame() const
{
    std::vector<TPoint2D> out;
    out.reserve(m_echoes.size());
    for (const Echo& e : echoes())
    {
        const mrpt::poses::CPose2D point =
            mrpt::poses::CPose2D(e.sensor) + mrpt::poses::CPose2D(e.range, 0, 0);
        out.emplace_back(point.x(), point.y());
    }
    return out;
}

mrpt::obs::CObservation2DRangeScan SonarScanBuilder::take()
{
    mrpt::obs::CObservation2DRangeScan scan;
    scan.sensorLabel = "SONAR_RING";
    scan.maxRange = static_cast<float>(m_maxRange);
    scan.rightToLeft = true;
    // n rays 2π / n apart: MRPT spreads them over the aperture from -aperture / 2, so ray i
    // points at -π + step / 2 + i step and no two point the same way
    const double step = 2 * M_PI / static_cast<double>(m_rays);
    scan.aperture = static_cast<float>(2 * M_PI - step);
    scan.resizeScanAndAssign(m_rays, scan.maxRange, false);
    for (const TPoint2D& p : echoesInRobotFrame())
    {
        const double range = std::hypot(p.x, p.y);
        if (!(range > 0 && range < m_maxRange))
        {
            continue;
        }
        const double a = std::atan2(p.y, p.x);  // -π..π
        auto i = static_cast<std::size_t>(std::max(0L, std::lround((a + M_PI) / step - 0.5)));
        if (i >= m_rays)
        {
            i = 0;  // (just short of π: next to the first ray round the turn)
        }
        if (!scan.getScanRangeValidity(i) || range < scan.getScanRange(i))
        {
            scan.setScanRange(i, static_cast<float>(range));
            scan.setScanRangeValidity(i, true);
        }
    }
    m_echoes.clear();
    return scan;
}

mrpt::obs::CObservation2DRangeScan scanForLikelihoodField(
    const mrpt::obs::CObservation2DRangeScan& sparse)
{
    // a new scan with the same geometry (a copy would share the points MRPT caches in one)
    mrpt::obs::CObservation2DRangeScan scan;
    scan.sensorLabel = sparse.sensorLabel;
    scan.timestamp = sparse.timestamp;
    scan.aperture = sparse.aperture;
    scan.rightToLeft = sparse.rightToLeft;
    scan.maxRange = sparse.maxRange;
    scan.sensorPose = sparse.sensorPose;
    scan.stdError = sparse.stdError;
    scan.beamAperture = sparse.beamAperture;
    scan.deltaPitch = sparse.deltaPitch;
    const std::size_t n = sparse.getScanSize();
    scan.resizeScanAndAssign(n, sparse.maxRange, false);
    bool first = true;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!sparse.getScanRangeValidity(i))
        {
            continue;
        }
        scan.setScanRange(i, sparse.getScanRange(i));
        scan.setScanRangeValidity(i, true);
        // (the first valid ray is always kept: a lead there would be kept too, beside it)
        if (!first && !sparse.getScanRangeValidity(i - 1))
        {
            scan.setScanRange(i - 1, sparse.getScanRange(i));
            scan.setScanRangeValidity(i - 1, true);
        }
        first = false;
    }
    return scan;
}

}  // namespace marco::localize
