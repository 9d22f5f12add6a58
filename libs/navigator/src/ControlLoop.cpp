// SPDX-License-Identifier: BSD-3-Clause
#include <marco/navigator/ControlLoop.h>
#include <mrpt/core/bits_math.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marco::navigator
{
ControlLoop::ControlLoop(robot::Robot& robot, std::function<void(const std::string&)> log,
                         const activity::ActivityParams& activity_params)
    : m_robot(robot), m_activities(robot, std::move(log), activity_params)
{
}

void ControlLoop::exposeBehavioursToActivities()
{
    auto names = m_engine.names();
    if (std::find(names.begin(), names.end(), "follow_path") == names.end())
    {
        names.push_back("follow_path");
    }
    for (const std::string& name : names)
    {
        auto none = [name](const std::vector<double>& a)
        {
            if (!a.empty())
            {
                throw std::invalid_argument(name + ": takes no arguments");
            }
        };
        m_activities.addFunction(name, "on",
                                 [this, name, none](const std::vector<double>& a)
                                 {
                                     none(a);
                                     const bool was = m_engine.isActive(name);
                                     m_engine.activate(name, m_robot.state().time);
                                     return std::vector<double>{was ? 1.0 : 0.0};
                                 });
        m_activities.addFunction(name, "off",
                                 [this, name, none](const std::vector<double>& a)
                                 {
                                     none(a);
                                     const bool was = m_engine.isActive(name);
                                     m_engine.deactivate(name);
                                     return std::vector<double>{was ? 1.0 : 0.0};
                                 });
        m_activities.addFunction(
            name, "active",
            [this, name, none](const std::vector<double>& a)
            {
                none(a);
                return std::vector<double>{m_engine.isActive(name) ? 1.0 : 0.0};
            });
        m_activities.addFunction(
            name, "priority",
            [this, name](const std::vector<double>& a)
            {
                auto& b = m_engine.get(name);
                const double before = b.priority;
                if (!a.empty())
                {
                    if (a.size() > 1 || !(a[0] >= 0 && a[0] <= 9) || a[0] != std::floor(a[0]))
                    {
                        throw std::invalid_argument(name + ".priority: a whole number 0 to 9");
                    }
                    b.priority = static_cast<int>(a[0]);
                }
                return std::vector<double>{before};
            });
        std::vector<std::string> parameters;
        if (name == "follow_path" && !m_path)
        {
            parameters = {
                "speed_mmps"};  // FollowPath's one parameter; the behaviour comes with a path
        }
        else
        {
            for (const auto& p : m_engine.get(name).parameters())
            {
                parameters.push_back(p.name);
            }
        }
        for (const std::string& parameter : parameters)
        {
            m_activities.addFunction(
                name, parameter,
                [this, name, parameter](const std::vector<double>& a)
                {
                    auto& b = m_engine.get(name);
                    const double before = b.get(parameter);
                    if (a.size() > 1)
                    {
                        throw std::invalid_argument(name + "." + parameter + ": one value at most");
                    }
                    if (!a.empty())
                    {
                        b.set(parameter, a[0]);  // throws naming the range
                    }
                    return std::vector<double>{before};
                });
        }
    }
}

void ControlLoop::followPath(std::unique_ptr<follow::Follower> follower, double cruise_mmps,
                             int priority)
{
    auto b = std::make_unique<follow::FollowPath>(std::move(follower), cruise_mmps);
    b->priority = priority;
    m_path = b.get();
    m_engine.add(std::move(b));
    m_engine.activate("follow_path", m_robot.state().time);
}

void ControlLoop::cancelPath()
{
    if (m_path)
    {
        m_engine.deactivate("follow_path");
    }
}

bool ControlLoop::following() const
{
    return m_path && m_engine.isActive("follow_path") && !m_path->done();
}

bool ControlLoop::pathDone() const
{
    return m_path && m_path->done();
}

ControlLoop::Cycle ControlLoop::step(double dt)
{
    Cycle c;
    c.state = m_robot.update(dt);
    m_activities.step(c.state.time);
    c.output = m_engine.step(c.state, c.state.time);
    if (c.output.speed_mmps)
    {
        m_robot.setVelocity(*c.output.speed_mmps / 1000.0);
    }
    else if (m_speedCommanded)
    {
        m_robot.setVelocity(0);
    }
    if (c.output.turn_dps)
    {
        m_robot.setRotationalVelocity(mrpt::DEG2RAD(*c.output.turn_dps));
    }
    else if (m_turnCommanded)
    {
        m_robot.setRotationalVelocity(0);
    }
    m_speedCommanded = c.output.speed_mmps.has_value();
    m_turnCommanded = c.output.turn_dps.has_value();
    return c;
}

}  // namespace marco::navigator
