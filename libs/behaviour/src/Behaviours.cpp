// SPDX-License-Identifier: BSD-3-Clause
#include <marco/behaviour/Behaviour.h>
#include <marco/core/Params.h>
#include <marco/core/TextParse.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marco::behaviour
{
using namespace mrpt::literals;  // _deg: degrees (and deg/s) to radians (rad/s)

const Domain& speedDomain()
{
    static const Domain d{-0.3, 1.2, 301};  // 5 mm/s apart
    return d;
}

const Domain& turnDomain()
{
    static const Domain d{-120.0_deg, 120.0_deg, 241};  // 1 deg/s apart
    return d;
}

Perception Perception::from(const robot::RobotState& s)
{
    Perception p;
    p.speed = s.velocity;
    p.pose = s.odometry;
    p.state = s;
    for (const auto& r : s.sonars)
    {
        if (!r.echo)
        {
            continue;
        }
        const double bearing = r.sensor_pose.phi;  // the sensor's heading on the robot
        double* sector = &p.back;
        if (std::abs(bearing) <= 20.0_deg)
        {
            sector = &p.front;
        }
        else if (bearing > 20.0_deg && bearing <= 60.0_deg)
        {
            sector = &p.front_left;
        }
        else if (bearing < -20.0_deg && bearing >= -60.0_deg)
        {
            sector = &p.front_right;
        }
        else if (bearing > 60.0_deg && bearing <= 120.0_deg)
        {
            sector = &p.left;
        }
        else if (bearing < -60.0_deg && bearing >= -120.0_deg)
        {
            sector = &p.right;
        }
        *sector = std::min(*sector, r.range);
    }
    return p;
}

namespace
{
/** The unit, as the parameter files have it. */
core::FileUnit fileUnit(const std::string& unit)
{
    if (unit == "mm" || unit == "mm/s")
    {
        return core::file_unit::mm;
    }
    if (unit == "deg" || unit == "deg/s")
    {
        return core::file_unit::deg;
    }
    if (unit.empty())
    {
        return core::file_unit::si;
    }
    throw std::invalid_argument(
        "a behaviour parameter's unit is mm, mm/s, deg, deg/s or none, not '" + unit + "'");
}
}  // namespace

Parameter::Parameter(std::string name_, double value_, double min_, double max_, std::string unit_)
    : name(std::move(name_)),
      value(value_),
      min(min_),
      max(max_),
      unit(std::move(unit_)),
      in_unit(fileUnit(unit)),
      si(in_unit.toSI(value))
{
    if (!(value >= min && value <= max))
    {
        throw std::invalid_argument("behaviour parameter " + name + ": the default " +
                                    core::formatNumber(value, 3) + " is outside its range");
    }
}

void Behaviour::set(const std::string& parameter, double value)
{
    for (auto& p : m_params)
    {
        if (p.name == parameter)
        {
            core::requireParam(
                value >= p.min && value <= p.max && std::isfinite(value), p.name.c_str(),
                core::formatNumber(value, 3) + " is outside " + core::formatNumber(p.min, 3) +
                    " to " + core::formatNumber(p.max, 3) + (p.unit.empty() ? "" : " " + p.unit));
            p.value = value;
            p.si = p.in_unit.toSI(value);
            return;
        }
    }
    throw core::ParamError(parameter, name() + " has no such parameter");
}

double Behaviour::get(const std::string& parameter) const
{
    for (const auto& p : m_params)
    {
        if (p.name == parameter)
        {
            return p.value;
        }
    }
    throw core::ParamError(parameter, name() + " has no such parameter");
}

namespace
{
/** Goes at a constant speed (the thesis: 100 mm/s, priority 2). */
class ConstantVelocity final : public Behaviour
{
public:
    ConstantVelocity() : Behaviour(2, {{"speed_mmps", 100, -300, 1200, "mm/s"}}) {}
    std::string name() const override { return "constant_velocity"; }
    Desire evaluate(const Perception&) override
    {
        Desire d;
        d.speed.addRule(1, FuzzySet::triangle(speedDomain(), si(0), 0.020));
        d.speed_activity = 1;
        return d;
    }
};

/** Turns away from obstacles ahead and to the front sides, and slows before what is dead
 *  ahead (the thesis: priority 0; sensitivities 0.5 = not sensitive to 3 = very; turn gain
 *  4 = slow to 10 = fast; safety radius 100 mm). A sensitivity scales how far away an
 *  obstacle starts to matter: sensitivity × 400 mm beyond the safety radius. */
class AvoidCollision final : public Behaviour
{
public:
    AvoidCollision()
        : Behaviour(0, {{"front_sensitivity", 2.0, 0.5, 3.0, ""},
                        {"side_sensitivity", 2.0, 0.5, 3.0, ""},
                        {"turn_gain", 5.0, 4.0, 10.0, ""},
                        {"safety_radius_mm", 100, 0, 1000, "mm"}})
    {
    }
    std::string name() const override { return "avoid_collision"; }
    Desire evaluate(const Perception& p) override
    {
        const double r = si(3);
        const double frontReach = r + si(0) * 0.4, sideReach = r + si(1) * 0.4;
        const double turn = si(2) * 8.0_deg;  // rad/s at full truth: 8 deg/s per unit of gain
        const double ahead = near(p.front, r, frontReach);
        const double fl = near(p.front_left, r, frontReach),
                     fr = near(p.front_right, r, frontReach);
        const double sl = near(p.left, r, sideReach), sr = near(p.right, r, sideReach);
        Desire d;
        // obstacle to the front left: turn right; to the front right: turn left
        d.turn.addRule(std::max(fl, 0.5 * sl), FuzzySet::triangle(turnDomain(), -turn, 0.5 * turn));
        d.turn.addRule(std::max(fr, 0.5 * sr), FuzzySet::triangle(turnDomain(), turn, 0.5 * turn));
        // dead ahead: turn to the freer side, and slow down
        const bool leftFreer = std::min(p.front_left, p.left) >= std::min(p.front_right, p.right);
        d.turn.addRule(ahead,
                       FuzzySet::triangle(turnDomain(), leftFreer ? turn : -turn, 0.5 * turn));
        d.speed.addRule(ahead, FuzzySet::triangle(speedDomain(), 0, 0.040));
        d.turn_activity = std::max({ahead, fl, fr, 0.5 * sl, 0.5 * sr});
        d.speed_activity = ahead;
        return d;
    }
};

/** Keeps its distance: near anything ahead, goes no faster than the caution speed (the
 *  thesis: priority 1, caution speed 30 mm/s, sensitivity 0.2 to 2.0; the sensitivity × 1 m
 *  is how far away obstacles start to count). */
class KeepOff final : public Behaviour
{
public:
    KeepOff()
        : Behaviour(
              1, {{"caution_speed_mmps", 30, 0, 500, "mm/s"}, {"sensitivity", 2.0, 0.2, 2.0, ""}})
    {
    }
    std::string name() const override { return "keep_off"; }
    Desire evaluate(const Perception& p) override
    {
        const double nearest = std::min({p.front, p.front_left, p.front_right});
        const double truth = near(nearest, 0.3, 0.3 + si(1) * 1.0);
        Desire d;
        d.speed.addRule(truth, FuzzySet::triangle(speedDomain(), si(0), 0.015));
        d.speed_activity = truth;
        return d;
    }
};

/** Halts the translation (the thesis: priority 0); says nothing about turning, so the robot
 *  may still be turned by hand. */
class Stop final : public Behaviour
{
public:
    Stop() : Behaviour(0, {}) {}
    std::string name() const override { return "stop"; }
    Desire evaluate(const Perception&) override
    {
        Desire d;
        d.speed.addRule(1, FuzzySet::triangle(speedDomain(), 0, 0.010));
        d.speed_activity = 1;
        return d;
    }
};
/** Stops gently before an obstacle ahead, without turning (Saphira's stop-collision). */
class StopCollision final : public Behaviour
{
public:
    StopCollision() : Behaviour(0, {{"stop_distance_mm", 400, 100, 2000, "mm"}}) {}
    std::string name() const override { return "stop_collision"; }
    Desire evaluate(const Perception& p) override
    {
        const double stop = si(0);
        const double truth =
            near(std::min({p.front, p.front_left, p.front_right}), stop, stop + 0.3);
        Desire d;
        d.speed.addRule(truth, FuzzySet::triangle(speedDomain(), 0, 0.010));
        d.speed_activity = truth;
        return d;
    }
};

/** Goes to a point: turns towards it, drives there slowing on the last stretch, and (go_to_pos)
 *  lets go when there, or (attend_at_pos) stays. */
class GoToPos final : public Behaviour
{
public:
    explicit GoToPos(bool attend)
        : Behaviour(2, {{"x_mm", 0, -1e6, 1e6, "mm"},
                        {"y_mm", 0, -1e6, 1e6, "mm"},
                        {"speed_mmps", 200, 0, 1200, "mm/s"},
                        {"tolerance_mm", 100, 10, 2000, "mm"}}),
          m_attend(attend)
    {
    }
    std::string name() const override { return m_attend ? "attend_at_pos" : "go_to_pos"; }
    Desire evaluate(const Perception& p) override
    {
        const double dx = si(0) - p.pose.x, dy = si(1) - p.pose.y;
        const double distance = std::hypot(dx, dy);
        const double error = mrpt::math::wrapToPi(std::atan2(dy, dx) - p.pose.phi);
        Desire d;
        const double arrived = near(distance, si(3), 2 * si(3));  // 1 when there
        if (arrived >= 1)
        {
            if (m_attend)
            {
                d.speed.addRule(1, FuzzySet::triangle(speedDomain(), 0, 0.010));
                d.speed_activity = 1;
            }
            return d;
        }
        // facing it: full speed; sideways or behind: turn first; the last 0.5 m: slower
        const double facing = 1 - std::min(1.0, std::abs(error) / 60.0_deg);
        const double slow = std::min(1.0, distance / 0.5);
        d.speed.addRule(1, FuzzySet::triangle(speedDomain(), si(2) * facing * slow, 0.020));
        d.turn.addRule(
            1, FuzzySet::triangle(turnDomain(), std::clamp(1.5 * error, -60.0_deg, 60.0_deg),
                                  10.0_deg));
        d.speed_activity = d.turn_activity = 1 - arrived;
        return d;
    }

private:
    bool m_attend;
};

/** Turns on the spot to a heading (odometric frame). */
class TurnTo final : public Behaviour
{
public:
    TurnTo()
        : Behaviour(2, {{"heading_deg", 0, -180, 180, "deg"}, {"turn_dps", 30, 1, 120, "deg/s"}})
    {
    }
    std::string name() const override { return "turn_to"; }
    Desire evaluate(const Perception& p) override
    {
        const double error = mrpt::math::wrapToPi(si(0) - p.pose.phi);
        Desire d;
        if (std::abs(error) < 1.0_deg)
        {
            return d;  // there
        }
        d.turn.addRule(
            1, FuzzySet::triangle(turnDomain(), std::clamp(2.0 * error, -si(1), si(1)), 5.0_deg));
        d.speed.addRule(1, FuzzySet::triangle(speedDomain(), 0, 0.010));
        d.turn_activity = d.speed_activity = 1;
        return d;
    }
};
}  // namespace

std::unique_ptr<Behaviour> makeBehaviour(const std::string& name)
{
    if (name == "stop_collision")
    {
        return std::make_unique<StopCollision>();
    }
    if (name == "go_to_pos" || name == "attend_at_pos")
    {
        return std::make_unique<GoToPos>(name == "attend_at_pos");
    }
    if (name == "turn_to")
    {
        return std::make_unique<TurnTo>();
    }
    if (name == "constant_velocity")
    {
        return std::make_unique<ConstantVelocity>();
    }
    if (name == "avoid_collision")
    {
        return std::make_unique<AvoidCollision>();
    }
    if (name == "keep_off")
    {
        return std::make_unique<KeepOff>();
    }
    if (name == "stop")
    {
        return std::make_unique<Stop>();
    }
    std::string known;
    for (const auto& n : behaviourNames())
    {
        known += (known.empty() ? "" : ", ") + n;
    }
    throw std::invalid_argument("no behaviour called '" + name + "' (there are " + known + ")");
}

const std::vector<std::string>& behaviourNames()
{
    static const std::vector<std::string> names{
        "constant_velocity", "avoid_collision", "keep_off",      "stop",
        "stop_collision",    "go_to_pos",       "attend_at_pos", "turn_to"};
    return names;
}

}  // namespace marco::behaviour
