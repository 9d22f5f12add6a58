// SPDX-License-Identifier: BSD-3-Clause
#include <marco/localize/LocalizedRobot.h>
#include <mrpt/math/wrap2pi.h>

namespace marco::localize
{
LocalizedRobot::LocalizedRobot(robot::Robot& inner, const map::Raster& raster,
                               const LocalizeParams& params)
    : m_inner(inner)
{
    localize(raster, params, m_inner.state().odometry);
}

void LocalizedRobot::localize(const map::Raster& raster, const LocalizeParams& params,
                              const std::optional<mrpt::math::TPose2D>& pose)
{
    auto next = std::make_unique<Localizer>(raster, params);
    if (pose)
    {
        next->track(*pose);
    }
    else
    {
        next->global();
    }
    m_localizer = std::move(next);
}

void LocalizedRobot::setHeading(double rad)
{
    if (!m_localizer)
    {
        m_inner.setHeading(rad);
        return;
    }
    const robot::RobotState s = m_inner.state();
    const double correction = m_localizer->estimate().phi - s.odometry.phi;
    m_inner.setHeading(mrpt::math::wrapToPi(rad - correction));
}

void LocalizedRobot::resetOdometry(const mrpt::math::TPose2D& pose)
{
    m_inner.resetOdometry(pose);
    if (m_localizer)
    {
        m_localizer->track(pose);
    }
}

robot::RobotState LocalizedRobot::update(double dt)
{
    robot::RobotState s = m_inner.update(dt);
    if (m_localizer)
    {
        m_localizer->update(s);
    }
    return localized(std::move(s));
}

robot::RobotState LocalizedRobot::localized(robot::RobotState s) const
{
    if (!m_localizer)
    {
        return s;
    }
    s.wheel_odometry = s.odometry;
    s.odometry = m_localizer->estimate();
    s.estimate_converged = m_localizer->converged();
    return s;
}

}  // namespace marco::localize
