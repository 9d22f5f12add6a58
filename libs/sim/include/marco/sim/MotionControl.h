// SPDX-License-Identifier: BSD-3-Clause
// The robot's own two-channel controller, as ARCOS runs it on a Pioneer: translation (a
// velocity, or a distance to cover) and rotation (a velocity, or a heading to reach) are
// separate channels under acceleration limits; position targets are approached on a
// deceleration profile so that the robot arrives at rest. Pure: it only turns the odometric
// pose and the current speeds into the speeds for the next step.
#pragma once

#include <marco/robot/Robot.h>
#include <mrpt/math/TPose2D.h>

namespace marco::sim
{
class MotionControl
{
public:
    explicit MotionControl(const robot::MotionLimits& limits = {}, double axle_length = 0.33);

    void setLimits(const robot::MotionLimits& limits);
    const robot::MotionLimits& limits() const { return m_limits; }

    void setVelocity(double v);
    /** Covers `distance` (m, negative backwards) from `from`, the current odometric pose. */
    void move(double distance, const mrpt::math::TPose2D& from);
    void setRotationalVelocity(double w);
    void setHeading(double heading);
    void setWheelVelocities(double left, double right);
    void stop();
    void emergencyStop();

    struct Speeds
    {
        double v{0}, w{0};  //!< m/s, rad/s
    };
    /** Speeds for the next dt seconds. */
    Speeds step(const mrpt::math::TPose2D& odometry, const Speeds& current, double dt);

    /** The position targets are reached (or there are none). */
    bool translationDone() const { return m_trans != Translation::Position; }
    bool rotationDone() const { return m_rot != Rotation::Heading; }

private:
    enum class Translation
    {
        Velocity,
        Position
    };
    enum class Rotation
    {
        Velocity,
        Heading
    };
    robot::MotionLimits m_limits;
    double m_axle;
    Translation m_trans{Translation::Velocity};
    Rotation m_rot{Rotation::Velocity};
    double m_v{0}, m_w{0};           //!< velocity targets
    mrpt::math::TPose2D m_lastPose;  //!< Position: the odometry at the last step
    double m_moveDistance{0};        //!< Position: asked for (m, signed)
    double m_moveLeft{0};            //!< Position: still to go
    double m_heading{0};             //!< Heading: the target
    bool m_turnStarted{false};
    double m_turnTotal{0}, m_turnLeft{0};  //!< Heading: the turn to make and what is left, rad
    double m_lastHeading{0};
    bool m_emergency{false};
};

}  // namespace marco::sim
