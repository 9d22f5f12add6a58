// SPDX-License-Identifier: BSD-3-Clause
#include <marco/sim/SimulatedPanTilt.h>

#include <algorithm>
#include <cmath>

namespace marco::sim
{
void SimulatedPanTilt::setVelocity(robot::Axis axis, double radps)
{
    Joint& j = at(axis);
    j.toTarget = false;
    j.velocity = std::clamp(radps, -m_limits.max_speed, m_limits.max_speed);
}

void SimulatedPanTilt::moveTo(robot::Axis axis, double rad, double speed)
{
    Joint& j = at(axis);
    j.toTarget = true;
    j.target = std::clamp(rad, m_limits.min(axis), m_limits.max(axis));
    j.speed = std::clamp(std::abs(speed), 0.0, m_limits.max_speed);
}

void SimulatedPanTilt::halt()
{
    for (Joint* j : {&m_pan, &m_tilt})
    {
        j->toTarget = false;
        j->velocity = 0;
    }
}

void SimulatedPanTilt::update(double dt)
{
    for (const robot::Axis a : {robot::Axis::Pan, robot::Axis::Tilt})
    {
        Joint& j = at(a);
        if (j.toTarget)
        {
            const double left = j.target - j.position;
            const double stepMax = j.speed * dt;
            j.velocity = std::abs(left) <= stepMax ? 0 : std::copysign(j.speed, left);
            j.position =
                std::abs(left) <= stepMax ? j.target : j.position + std::copysign(stepMax, left);
            j.toTarget = j.position != j.target;
            continue;
        }
        j.position += j.velocity * dt;
        if (j.position <= m_limits.min(a) || j.position >= m_limits.max(a))
        {
            j.position = std::clamp(j.position, m_limits.min(a), m_limits.max(a));
            j.velocity = 0;  // at its stop
        }
    }
}

}  // namespace marco::sim
