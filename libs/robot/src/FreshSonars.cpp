// SPDX-License-Identifier: BSD-3-Clause
#include <marco/robot/FreshSonars.h>

#include <algorithm>

namespace marco::robot
{
std::map<double, std::vector<SonarReading>> FreshSonars::take(const RobotState& state)
{
    std::map<double, std::vector<SonarReading>> out;
    for (std::size_t i = 0; i < state.sonars.size(); ++i)
    {
        const SonarReading& r = state.sonars[i];
        if (m_lastTimes.size() <= i)
        {
            m_lastTimes.resize(i + 1, -1.0);  // (a sonar that never fired reads time -1)
        }
        if (r.time > m_lastTimes[i])
        {
            m_lastTimes[i] = r.time;
            out[std::min(r.time, state.time)].push_back(r);
        }
    }
    return out;
}

}  // namespace marco::robot
