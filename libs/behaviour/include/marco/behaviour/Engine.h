// SPDX-License-Identifier: BSD-3-Clause
// The behaviour engine: the active behaviours' desirabilities are blended within a priority
// level (weighted by each one's activity) and take precedence across levels (a level as
// active as α leaves only 1 - α of the say to the levels below), then each control is
// defuzzified by its centroid. Behaviours are switched on and off, and their parameters
// changed, at any time without disturbing the others; one with a timeout switches itself off.
#pragma once

#include <marco/behaviour/Behaviour.h>

#include <optional>

namespace marco::behaviour
{
class Engine
{
public:
    /** Adds (or replaces, by name) a behaviour, switched off. */
    void add(std::unique_ptr<Behaviour> b);
    /** Switches it on at `now` (s; its timeout counts from there). Throws for an unknown name. */
    void activate(const std::string& name, double now);
    void deactivate(const std::string& name);
    bool isActive(const std::string& name) const;
    /** For its parameters, priority and timeout. Throws std::invalid_argument for an unknown name.
     */
    Behaviour& get(const std::string& name);
    const Behaviour& get(const std::string& name) const;
    /** The behaviour of that name, or nullptr. */
    const Behaviour* find(const std::string& name) const;
    std::vector<std::string> names() const;

    struct Output
    {
        std::optional<double> speed;  //!< m/s; none: no active behaviour has an opinion
        std::optional<double> turn;   //!< rad/s, anticlockwise; none: no opinion
        std::vector<std::pair<std::string, double>> activity;  //!< per active behaviour, 0 to 1
    };
    Output step(const robot::RobotState& state, double now);

private:
    struct Slot
    {
        std::unique_ptr<Behaviour> behaviour;
        bool on{false};
        double since{0};
    };
    Slot& slot(const std::string& name);
    std::vector<Slot> m_slots;
};

}  // namespace marco::behaviour
