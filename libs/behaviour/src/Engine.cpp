// SPDX-License-Identifier: BSD-3-Clause
#include <marco/behaviour/Engine.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace marco::behaviour
{
void Engine::add(std::unique_ptr<Behaviour> b)
{
    for (auto& s : m_slots)
    {
        if (s.behaviour->name() == b->name())
        {
            s = Slot{std::move(b), false, 0};
            return;
        }
    }
    m_slots.push_back(Slot{std::move(b), false, 0});
}

Engine::Slot& Engine::slot(const std::string& name)
{
    for (auto& s : m_slots)
    {
        if (s.behaviour->name() == name)
        {
            return s;
        }
    }
    throw std::invalid_argument("no behaviour called '" + name + "' is loaded");
}

void Engine::activate(const std::string& name, double now)
{
    Slot& s = slot(name);
    s.on = true;
    s.since = now;
}

void Engine::deactivate(const std::string& name)
{
    slot(name).on = false;
}

bool Engine::isActive(const std::string& name) const
{
    for (const auto& s : m_slots)
    {
        if (s.behaviour->name() == name)
        {
            return s.on;
        }
    }
    return false;
}

Behaviour& Engine::get(const std::string& name)
{
    return *slot(name).behaviour;
}

const Behaviour& Engine::get(const std::string& name) const
{
    if (const Behaviour* b = find(name))
    {
        return *b;
    }
    throw std::invalid_argument("no behaviour called '" + name + "' is loaded");
}

const Behaviour* Engine::find(const std::string& name) const
{
    for (const auto& s : m_slots)
    {
        if (s.behaviour->name() == name)
        {
            return s.behaviour.get();
        }
    }
    return nullptr;
}

std::vector<std::string> Engine::names() const
{
    std::vector<std::string> out;
    for (const auto& s : m_slots)
    {
        out.push_back(s.behaviour->name());
    }
    return out;
}

namespace
{
/** Blends one control: levels by priority, weighted blending within, precedence across. */
std::optional<double> blend(
    const std::map<int, std::vector<std::pair<double, const FuzzySet*>>>& levels,
    const Domain& domain)
{
    FuzzySet total(domain);
    double remaining = 1, said = 0;
    for (const auto& [priority, opinions] : levels)
    {
        double alpha = 0, weights = 0;
        for (const auto& [a, set] : opinions)
        {
            alpha = std::max(alpha, a);
            weights += a;
        }
        if (alpha <= 0)
        {
            continue;
        }
        const double w = remaining * alpha;
        for (int i = 0; i < domain.points; ++i)
        {
            double level = 0;
            for (const auto& [a, set] : opinions)
            {
                level += a * (*set)[i];
            }
            total[i] += w * level / weights;
        }
        said += w;
        remaining *= 1 - alpha;
    }
    if (said <= 1e-9 || total.empty())
    {
        return std::nullopt;
    }
    return total.centroid();
}
}  // namespace

Engine::Output Engine::step(const robot::RobotState& state, double now)
{
    const Perception p = Perception::from(state);
    Output out;
    std::vector<Desire> desires;
    desires.reserve(m_slots.size());
    std::map<int, std::vector<std::pair<double, const FuzzySet*>>> speed, turn;
    for (auto& s : m_slots)
    {
        if (s.on && s.behaviour->timeout > 0 && now - s.since >= s.behaviour->timeout)
        {
            s.on = false;  // its time is up
        }
        if (!s.on)
        {
            continue;
        }
        desires.push_back(s.behaviour->evaluate(p));
        const Desire& d = desires.back();
        speed[s.behaviour->priority].emplace_back(d.speed_activity, &d.speed);
        turn[s.behaviour->priority].emplace_back(d.turn_activity, &d.turn);
        out.activity.emplace_back(s.behaviour->name(), std::max(d.speed_activity, d.turn_activity));
    }
    out.speed = blend(speed, speedDomain());
    out.turn = blend(turn, turnDomain());
    return out;
}

}  // namespace marco::behaviour
