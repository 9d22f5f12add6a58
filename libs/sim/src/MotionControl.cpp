// SPDX-License-Identifier: BSD-3-Clause
#include <marco/sim/MotionControl.h>
#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>

namespace marco::sim
{
namespace
{
/** From current towards target by at most accel·dt when speeding up, decel·dt when slowing. */
double ramp(double current, double target, double accel, double decel, double dt)
{
    const bool slowing = std::abs(target) < std::abs(current) || target * current < 0;
    const double limit = (slowing ? decel : accel) * dt;
    return current + std::clamp(target - current, -limit, limit);
}

/** The speed that, held for one more step of dt and then braked at `decel`, still stops
 *  within `remaining`: v·dt + v²/(2·decel) = remaining. Capped. */
double approach(double remaining, double decel, double cap, double dt)
{
    const double a = decel * dt;
    const double v = -a + std::sqrt(a * a + 2.0 * decel * std::abs(remaining));
    return std::copysign(std::min(cap, v), remaining);
}

constexpr double kDistanceTolerance = 0.002;  //!< m: a move is done this close
constexpr double kHeadingTolerance = 0.002;   //!< rad
}  // namespace

MotionControl::MotionControl(const robot::MotionLimits& limits, double axle_length)
    : m_limits(limits), m_axle(axle_length)
{
}

void MotionControl::setLimits(const robot::MotionLimits& limits)
{
    m_limits = limits;
}

void MotionControl::setVelocity(double v)
{
    m_emergency = false;
    m_trans = Translation::Velocity;
    m_v = v;
}

void MotionControl::move(double distance, const mrpt::math::TPose2D& from)
{
    m_emergency = false;
    m_trans = Translation::Position;
    m_lastPose = from;
    m_moveDistance = distance;
    m_moveLeft = distance;
}

void MotionControl::setRotationalVelocity(double w)
{
    m_emergency = false;
    m_rot = Rotation::Velocity;
    m_w = w;
}

void MotionControl::setHeading(double heading)
{
    m_emergency = false;
    m_rot = Rotation::Heading;
    m_heading = mrpt::math::wrapToPi(heading);
    m_turnStarted = false;  // the turn to make is measured at the first step
}

void MotionControl::setWheelVelocities(double left, double right)
{
    setVelocity(0.5 * (left + right));
    setRotationalVelocity((right - left) / m_axle);
}

void MotionControl::stop()
{
    setVelocity(0);
    setRotationalVelocity(0);
}

void MotionControl::emergencyStop()
{
    stop();
    m_emergency = true;
}

MotionControl::Speeds MotionControl::step(const mrpt::math::TPose2D& odometry,
                                          const Speeds& current, double dt)
{
    if (m_emergency)
    {
        return {};
    }
    const auto& L = m_limits;
    double vTarget = std::clamp(m_v, -L.max_velocity, L.max_velocity);
    if (m_trans == Translation::Position)
    {
        // distance still to go: the distance actually travelled (forward positive) is taken off,
        // so a turn during the move does not change how far it goes
        m_moveLeft -= m_lastPose.inverseComposePoint(odometry.translation()).x;
        m_lastPose = odometry;
        // done when there, or past it (then brake rather than back up)
        if (m_moveLeft * std::copysign(1.0, m_moveDistance) < kDistanceTolerance)
        {
            m_trans = Translation::Velocity;
            m_v = 0;
            vTarget = 0;
        }
        else
        {
            vTarget = approach(m_moveLeft, L.deceleration, L.max_velocity, dt);
        }
    }
    double wTarget = std::clamp(m_w, -L.max_rotational_velocity, L.max_rotational_velocity);
    if (m_rot == Rotation::Heading)
    {
        // the angle still to turn, kept by adding up the turning done (not re-measured against
        // the target, which flips sign across ±180 degrees)
        if (!m_turnStarted)
        {
            m_turnStarted = true;
            m_turnTotal = m_turnLeft = mrpt::math::wrapToPi(m_heading - odometry.phi);
        }
        else
        {
            m_turnLeft -= mrpt::math::wrapToPi(odometry.phi - m_lastHeading);
        }
        m_lastHeading = odometry.phi;
        if (std::abs(m_turnLeft) < kHeadingTolerance || m_turnLeft * m_turnTotal < 0)
        {
            m_rot = Rotation::Velocity;
            m_w = 0;
            wTarget = 0;
        }
        else
        {
            wTarget =
                approach(m_turnLeft, L.rotational_deceleration, L.max_rotational_velocity, dt);
        }
    }
    return {ramp(current.v, vTarget, L.acceleration, L.deceleration, dt),
            ramp(current.w, wTarget, L.rotational_acceleration, L.rotational_deceleration, dt)};
}

}  // namespace marco::sim
