// SPDX-License-Identifier: BSD-3-Clause
// The sonar readings new in a robot's state since the last look: RobotState::sonars holds the
// latest reading of each sonar, so whoever records or maps them takes, each cycle, those that
// fired since, grouped by firing time (the sonars of a Pioneer's two rings fire in pairs).
//
//   robot::FreshSonars fresh;
//   every cycle:  for (const auto& [time, readings] : fresh.take(robot.state())) ...
#pragma once

#include <marco/robot/Robot.h>

#include <map>
#include <vector>

namespace marco::robot
{
class FreshSonars
{
public:
    /** The readings that fired since the last call, by firing time (s, the robot's clock; a
     *  time after the state's is taken as the state's). */
    std::map<double, std::vector<SonarReading>> take(const RobotState& state);

private:
    std::vector<double> m_lastTimes;  //!< per sonar id, the firing time last taken
};

}  // namespace marco::robot
