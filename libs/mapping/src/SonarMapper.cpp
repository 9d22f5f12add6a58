// SPDX-License-Identifier: BSD-3-Clause
#include <marco/mapping/SonarMapper.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <cmath>

namespace marco::mapping
{
void MappingParams::validate() const
{
    core::checkRanges(*this);
}

std::string poseSourceName(PoseSource p)
{
    return mrpt::typemeta::TEnumType<PoseSource>::value2name(p);
}

namespace
{
/** m beyond the farthest echo the grid is grown by, so that it does not grow at every step. */
constexpr double kGrowthMargin = 2.0;

mrpt::math::TPose2D interpolate(const mrpt::math::TPose2D& a, const mrpt::math::TPose2D& b,
                                double s)
{
    return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y),
            a.phi + s * mrpt::math::wrapToPi(b.phi - a.phi)};
}
}  // namespace

SonarMapper::SonarMapper(const MappingParams& params) : m_params(params)
{
    m_params.validate();
    m_grid.insertionOptions.maxDistanceInsertion =
        static_cast<float>(m_params.max_range + m_params.echo_offset + 0.1);
    m_grid.insertionOptions.maxOccupancyUpdateCertainty =
        static_cast<float>(m_params.occupied_certainty);
    m_grid.insertionOptions.maxFreenessUpdateCertainty =
        static_cast<float>(m_params.free_certainty);
}

void SonarMapper::cover(const mrpt::math::TPose2D& pose)
{
    const double reach = m_params.max_range + 0.5;
    if (!m_sized)
    {
        const auto r = static_cast<float>(reach + kGrowthMargin);
        m_grid.setSize(static_cast<float>(pose.x) - r, static_cast<float>(pose.x) + r,
                       static_cast<float>(pose.y) - r, static_cast<float>(pose.y) + r,
                       static_cast<float>(m_params.resolution), 0.5f);
        m_sized = true;
        return;
    }
    if (pose.x - reach < m_grid.getXMin() || pose.x + reach > m_grid.getXMax() ||
        pose.y - reach < m_grid.getYMin() || pose.y + reach > m_grid.getYMax())
    {
        const double g = reach + kGrowthMargin;
        m_grid.resizeGrid(static_cast<float>(std::min<double>(m_grid.getXMin(), pose.x - g)),
                          static_cast<float>(std::max<double>(m_grid.getXMax(), pose.x + g)),
                          static_cast<float>(std::min<double>(m_grid.getYMin(), pose.y - g)),
                          static_cast<float>(std::max<double>(m_grid.getYMax(), pose.y + g)), 0.5f,
                          false);
    }
}

void SonarMapper::addPose(double t, const mrpt::math::TPose2D& pose)
{
    if (m_lastPose && t < m_lastPose->first)
    {
        return;
    }
    while (!m_pending.empty() && m_pending.front().time <= t)
    {
        const Pending& p = m_pending.front();
        mrpt::math::TPose2D at = pose;
        if (m_lastPose && t > m_lastPose->first && p.time > m_lastPose->first)
        {
            at = interpolate(m_lastPose->second, pose,
                             (p.time - m_lastPose->first) / (t - m_lastPose->first));
        }
        else if (m_lastPose)
        {
            at = m_lastPose->second;  // it fired before the last pose given (or at it)
        }
        insert(p, at);
        m_pending.pop_front();
    }
    m_lastPose = {t, pose};
}

void SonarMapper::addReadings(double t, const std::vector<robot::SonarReading>& readings)
{
    Pending p{t, {}};
    for (const auto& r : readings)
    {
        if (r.echo && r.range <= m_params.max_range)
        {
            p.echoes.emplace_back(r.sensor_pose, r.range);
        }
    }
    if (p.echoes.empty())
    {
        return;
    }
    if (m_lastPose && t <= m_lastPose->first)
    {
        insert(p, m_lastPose->second);  // (a pose after it is known: the latest before it is not)
        return;
    }
    m_pending.push_back(std::move(p));
}

void SonarMapper::addReadings(double t, const mrpt::obs::CObservationRange& observation)
{
    std::vector<robot::SonarReading> readings;
    for (const auto& m : observation.sensedData)
    {
        robot::SonarReading r;
        r.id = m.sensorID;
        r.sensor_pose = {m.sensorPose.x, m.sensorPose.y, m.sensorPose.yaw};
        r.range = m.sensedDistance;
        r.echo = m.sensedDistance < observation.maxSensorDistance - 1e-6 && m.sensedDistance > 0;
        r.time = t;
        readings.push_back(r);
    }
    addReadings(t, readings);
}

void SonarMapper::addState(const robot::RobotState& state, const mrpt::math::TPose2D& pose)
{
    for (const auto& [time, readings] : m_fresh.take(state))
    {
        addReadings(time, readings);
    }
    addPose(state.time, pose);
}

void SonarMapper::flush()
{
    for (const Pending& p : m_pending)
    {
        if (m_lastPose)
        {
            insert(p, m_lastPose->second);
        }
    }
    m_pending.clear();
}

void SonarMapper::insert(const Pending& p, const mrpt::math::TPose2D& robot_pose)
{
    cover(robot_pose);
    const mrpt::poses::CPose3D robot{mrpt::poses::CPose2D(robot_pose)};
    // One observation per echo: MRPT 2.5.8 inserts every measurement of a CObservationRange
    // from the first one's sensor pose (getSensorPose), so the rear sonar's echo would be laid
    // along the front one's cone.
    mrpt::obs::CObservationRange obs;
    obs.minSensorDistance = 0;
    obs.maxSensorDistance = static_cast<float>(m_params.max_range + m_params.echo_offset + 0.1);
    obs.sensorConeApperture = static_cast<float>(m_params.cone_width);
    obs.sensedData.resize(1);
    for (const auto& [sensor, range] : p.echoes)
    {
        auto& m = obs.sensedData.front();
        m.sensorPose = mrpt::math::TPose3D(sensor.x, sensor.y, 0, sensor.phi, 0, 0);
        m.sensedDistance = static_cast<float>(range + m_params.echo_offset);
        m_grid.insertObservation(obs, robot);
    }
    m_inserted += p.echoes.size();
}

}  // namespace marco::mapping
