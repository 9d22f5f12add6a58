// SPDX-License-Identifier: BSD-3-Clause
// A pan-tilt head: the Directed Perception PTU-46-17.5 of the thesis, or a
// simulated one. SI units (rad, rad/s); transport lives in the concrete drivers. Two modes
// per axis, as the real head has: velocity (move until told otherwise or a limit is met) and
// position (go to an angle at the set speed).
#pragma once

#include <mrpt/core/bits_math.h>

namespace marco::robot
{
enum class Axis
{
    Pan,  //!< positive anticlockwise seen from above (to the robot's left)
    Tilt  //!< positive up
};

struct PanTiltLimits
{
    double pan_min{mrpt::DEG2RAD(-139.8)}, pan_max{mrpt::DEG2RAD(139.8)};    //!< rad
    double tilt_min{mrpt::DEG2RAD(-47.33)}, tilt_max{mrpt::DEG2RAD(31.54)};  //!< rad
    double max_speed{mrpt::DEG2RAD(150.0)};                                  //!< rad/s
    double min(Axis a) const { return a == Axis::Pan ? pan_min : tilt_min; }
    double max(Axis a) const { return a == Axis::Pan ? pan_max : tilt_max; }
};

class PanTilt
{
public:
    virtual ~PanTilt() = default;
    virtual PanTiltLimits limits() const = 0;
    /** Velocity mode: moves at radps until halted, given another command, or at a limit. */
    virtual void setVelocity(Axis axis, double radps) = 0;
    /** Position mode: to an absolute angle (clamped to the limits) at `speed` rad/s. */
    virtual void moveTo(Axis axis, double rad, double speed) = 0;
    virtual void halt() = 0;
    virtual double position(Axis axis) const = 0;
    virtual double velocity(Axis axis) const = 0;
    /** Time passes (a simulated head moves; a real one reads its replies). */
    virtual void update(double dt) = 0;
};

}  // namespace marco::robot
