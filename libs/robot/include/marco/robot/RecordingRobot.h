// SPDX-License-Identifier: BSD-3-Clause
// A Robot that only records what it is told, with a state its user sets: for tests of the
// code that commands robots, and for dry runs.
#pragma once

#include <marco/robot/Robot.h>

#include <string>
#include <vector>

namespace marco::robot
{
class RecordingRobot final : public Robot
{
public:
    struct Command
    {
        std::string name;  //!< "velocity", "rotational_velocity", "stop", ...
        double value{0};
    };
    std::vector<Command> commands;
    RobotState s;
    RobotInfo i;

    RobotInfo info() const override { return i; }
    /** Driven, and its clock is update()'s dt added up. */
    RobotCapabilities capabilities() const override
    {
        RobotCapabilities c;
        c.clock_stepped = true;
        return c;
    }
    void setVelocity(double mps) override { commands.push_back({"velocity", mps}); }
    void move(double m) override { commands.push_back({"move", m}); }
    void setRotationalVelocity(double radps) override
    {
        commands.push_back({"rotational_velocity", radps});
    }
    void setHeading(double rad) override { commands.push_back({"heading", rad}); }
    void setDeltaHeading(double rad) override { commands.push_back({"delta_heading", rad}); }
    void setWheelVelocities(double l, double r) override { commands.push_back({"wheels", l - r}); }
    void stop() override { commands.push_back({"stop", 0}); }
    void emergencyStop() override { commands.push_back({"emergency_stop", 0}); }
    void setLimits(const MotionLimits&) override { commands.push_back({"limits", 0}); }
    void enableMotors(bool on) override { commands.push_back({"motors", on ? 1.0 : 0.0}); }
    void enableSonars(bool on) override { commands.push_back({"sonars", on ? 1.0 : 0.0}); }
    void resetOdometry(const mrpt::math::TPose2D&) override
    {
        commands.push_back({"reset_odometry", 0});
    }
    RobotState update(double dt) override
    {
        s.time += dt;
        return s;
    }
    RobotState state() const override { return s; }
    std::vector<RobotEvent> takeEvents() override { return {}; }

    /** How many commands of this name were given. */
    std::size_t count(const std::string& name) const
    {
        std::size_t n = 0;
        for (const auto& c : commands)
        {
            n += c.name == name;
        }
        return n;
    }
    /** The value of the latest command of this name (0 when none). */
    double last(const std::string& name) const
    {
        for (auto it = commands.rbegin(); it != commands.rend(); ++it)
        {
            if (it->name == name)
            {
                return it->value;
            }
        }
        return 0;
    }
};

}  // namespace marco::robot
