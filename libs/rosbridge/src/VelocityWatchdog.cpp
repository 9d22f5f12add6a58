// SPDX-License-Identifier: BSD-3-Clause
#include <marco/rosbridge/VelocityWatchdog.h>

#include <cmath>
#include <stdexcept>

namespace marco::rosbridge
{
VelocityWatchdog::VelocityWatchdog(double timeout_s) : m_timeout(timeout_s)
{
    if (!(timeout_s > 0) || !std::isfinite(timeout_s))
    {
        throw std::invalid_argument("the cmd_vel timeout must be a positive number of seconds");
    }
}

void VelocityWatchdog::command(double t)
{
    m_last = t;
}

bool VelocityWatchdog::expired(double t)
{
    if (m_last && t - *m_last > m_timeout)
    {
        m_last.reset();
        return true;
    }
    return false;
}

}  // namespace marco::rosbridge
