// SPDX-License-Identifier: BSD-3-Clause
// A simulated PTU-46-17.5: each axis in velocity or position mode, stopped at its limits.
#pragma once

#include <marco/robot/PanTilt.h>

namespace marco::sim
{
class SimulatedPanTilt final : public robot::PanTilt
{
public:
    explicit SimulatedPanTilt(const robot::PanTiltLimits& limits = {}) : m_limits(limits) {}
    robot::PanTiltLimits limits() const override { return m_limits; }
    void setVelocity(robot::Axis axis, double radps) override;
    void moveTo(robot::Axis axis, double rad, double speed) override;
    void halt() override;
    double position(robot::Axis axis) const override { return at(axis).position; }
    double velocity(robot::Axis axis) const override { return at(axis).velocity; }
    void update(double dt) override;

private:
    struct Joint
    {
        double position{0}, velocity{0};
        bool toTarget{false};
        double target{0}, speed{0};
    };
    Joint& at(robot::Axis a) { return a == robot::Axis::Pan ? m_pan : m_tilt; }
    const Joint& at(robot::Axis a) const { return a == robot::Axis::Pan ? m_pan : m_tilt; }
    robot::PanTiltLimits m_limits;
    Joint m_pan, m_tilt;
};

}  // namespace marco::sim
