// SPDX-License-Identifier: BSD-3-Clause
// cmd_vel's watchdog: a velocity holds while commands keep coming, and the robot is stopped
// once they stop for longer than the timeout (a node that died, a link that dropped), as
// ROS drivers do (RosAria's cmd_vel_timeout). Time is whatever clock the caller uses.
#pragma once

#include <optional>

namespace marco::rosbridge
{
class VelocityWatchdog
{
public:
    /** timeout_s > 0 (std::invalid_argument otherwise). */
    explicit VelocityWatchdog(double timeout_s = 0.5);

    /** A velocity command at time t. */
    void command(double t);
    /** At time t: true once, when the last command is older than the timeout (the robot is to
     *  be stopped); false otherwise, and again until a new command. */
    bool expired(double t);
    /** A command holds now. */
    bool holding() const { return m_last.has_value(); }

private:
    double m_timeout;
    std::optional<double> m_last;
};

}  // namespace marco::rosbridge
