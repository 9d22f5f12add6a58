// SPDX-License-Identifier: BSD-3-Clause
#include <marco/mapping/SonarMapper.h>
#include <mrpt/maps/logoddscell_traits.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/poses/CPose2D.h>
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

using Cell = mrpt::maps::COccupancyGridMap2D::cellType;
using CellLimits = mrpt::maps::detail::logoddscell_traits<Cell>;

/** The cells a sector can touch: the box round its apex, its arc's ends, and the points of its
 *  circle that lie between them at the compass points. */
struct CellBox
{
    int x0{0}, x1{-1}, y0{0}, y1{-1};
};

CellBox sectorBox(const mrpt::maps::COccupancyGridMap2D& grid, const mrpt::math::TPose2D& apex,
                  double radius, double half_width)
{
    double xmin = apex.x, xmax = apex.x, ymin = apex.y, ymax = apex.y;
    const auto take = [&](double a)
    {
        const double x = apex.x + radius * std::cos(a), y = apex.y + radius * std::sin(a);
        xmin = std::min(xmin, x);
        xmax = std::max(xmax, x);
        ymin = std::min(ymin, y);
        ymax = std::max(ymax, y);
    };
    take(apex.phi - half_width);
    take(apex.phi + half_width);
    for (int k = -4; k <= 4; ++k)  // the compass points within the sector
    {
        const double a = k * M_PI / 2;
        if (std::abs(mrpt::math::wrapToPi(a - apex.phi)) <= half_width)
        {
            take(a);
        }
    }
    CellBox b;
    b.x0 = std::max(0, grid.x2idx(xmin));
    b.x1 = std::min(static_cast<int>(grid.getSizeX()) - 1, grid.x2idx(xmax));
    b.y0 = std::max(0, grid.y2idx(ymin));
    b.y1 = std::min(static_cast<int>(grid.getSizeY()) - 1, grid.y2idx(ymax));
    return b;
}

/** A log-odds step as an int cell holds it, kept within its range. */
Cell logOddsStep(double steps)
{
    return static_cast<Cell>(std::clamp(std::lround(steps), 1L, long{CellLimits::CELLTYPE_MAX}));
}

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
        if (m_params.refine_arcs)
        {
            const mrpt::poses::CPose2D placed =
                mrpt::poses::CPose2D(robot_pose) + mrpt::poses::CPose2D(sensor);
            m_placed.push_back({placed.asTPose(), range + m_params.echo_offset});
        }
    }
    m_inserted += p.echoes.size();
}

mrpt::maps::COccupancyGridMap2D SonarMapper::finalMap() const
{
    if (!m_params.refine_arcs || m_placed.empty())
    {
        return m_grid;
    }
    mrpt::maps::COccupancyGridMap2D out = m_grid;  // (the same cells)
    out.fill(0.5f);
    for (const PlacedEcho& e : m_placed)
    {
        relay(e, out);
    }
    return out;
}

void SonarMapper::relay(const PlacedEcho& echo, mrpt::maps::COccupancyGridMap2D& out) const
{
    // Stepped as MRPT's sonar insertion steps (COccupancyGridMap2D::insertObservation of a
    // CObservationRange): the cone freed by the log-odds of free_certainty up to the arc, the
    // arc's cells made occupied by three times the log-odds of occupied_certainty, the cells
    // saturating as there. Which of the arc's cells is what is chosen here.
    const double res = out.getResolution();
    const double coneHalf = m_params.cone_width / 2;
    const double arcHalf = std::max(coneHalf, m_params.refined_arc_width / 2);
    const double r = echo.range;
    const Cell freeStep = logOddsStep(
        mrpt::maps::COccupancyGridMap2D::p2l(static_cast<float>(m_params.free_certainty)));
    const Cell occupiedStep =
        logOddsStep(3.0 * mrpt::maps::COccupancyGridMap2D::p2l(
                              static_cast<float>(m_params.occupied_certainty)));
    const Cell freeLimit = static_cast<Cell>(CellLimits::CELLTYPE_MAX - freeStep);
    const Cell occupiedLimit = static_cast<Cell>(CellLimits::CELLTYPE_MIN + occupiedStep);
    Cell* cells = out.getRow(0);
    const auto sizeX = static_cast<unsigned>(out.getSizeX());

    struct ArcCell
    {
        unsigned x, y;
        bool inCone, explains;
    };
    std::vector<ArcCell> arc;
    bool explained = false;
    const CellBox box = sectorBox(out, echo.sensor, r + res, arcHalf);
    for (int cy = box.y0; cy <= box.y1; ++cy)
    {
        const double dy = out.idx2y(cy) - echo.sensor.y;
        for (int cx = box.x0; cx <= box.x1; ++cx)
        {
            const double dx = out.idx2x(cx) - echo.sensor.x;
            const double d = std::hypot(dx, dy);
            if (d > r + res / 2)
            {
                continue;
            }
            const double off = std::abs(mrpt::math::wrapToPi(std::atan2(dy, dx) - echo.sensor.phi));
            const auto x = static_cast<unsigned>(cx), y = static_cast<unsigned>(cy);
            if (d < r - res / 2)
            {
                if (off <= coneHalf)
                {
                    mrpt::maps::COccupancyGridMap2D::updateCell_fast_free(x, y, freeStep, freeLimit,
                                                                          cells, sizeX);
                }
            }
            else if (off <= arcHalf)
            {
                const bool explains = 1.0 - m_grid.getCell(cx, cy) > m_params.explaining_occupancy;
                explained = explained || explains;
                arc.push_back({x, y, off <= coneHalf, explains});
            }
        }
    }
    for (const ArcCell& c : arc)
    {
        if (explained ? c.explains : c.inCone)
        {
            mrpt::maps::COccupancyGridMap2D::updateCell_fast_occupied(c.x, c.y, occupiedStep,
                                                                      occupiedLimit, cells, sizeX);
        }
    }
}

}  // namespace marco::mapping
