// SPDX-License-Identifier: BSD-3-Clause
// Fuzzy behaviours, as Saphira had them: each a set of rules "if context then
// control" over sonar-derived contexts, giving a desirability over the translational speed
// (m/s) and over the turn rate (rad/s, positive anticlockwise), and how active it is.
// Their parameters are set and read in the thesis' units (mm, mm/s, deg, deg/s); the
// behaviours work with them in SI.
#pragma once

#include <marco/behaviour/Fuzzy.h>
#include <marco/core/Params.h>
#include <marco/robot/Robot.h>

#include <memory>
#include <string>
#include <vector>

namespace marco::behaviour
{
/** The control variables' domains. */
const Domain& speedDomain();  //!< -0.3 to 1.2 m/s (-300 to 1200 mm/s), 5 mm/s apart
const Domain& turnDomain();   //!< -120 to 120 deg/s in rad/s, 1 deg/s apart

/** What the sonars say, by sector round the robot: the nearest echo's range from its sensor
 *  (m; infinity when nothing answered). */
struct Perception
{
    double front{1e9}, front_left{1e9}, front_right{1e9}, left{1e9}, right{1e9}, back{1e9};
    double speed{0};           //!< m/s, now
    mrpt::math::TPose2D pose;  //!< the robot's odometry (goals are in its frame)
    robot::RobotState state;   //!< what it was made from, a copy (for behaviours that need more)
    static Perception from(const robot::RobotState& s);
};

/** One behaviour's opinion this cycle. */
struct Desire
{
    FuzzySet speed{speedDomain()};
    FuzzySet turn{turnDomain()};
    double speed_activity{0}, turn_activity{0};  //!< how strongly it holds each opinion, 0 to 1
};

/** A behaviour parameter, with its default and range, in the unit users set it in. */
struct Parameter
{
    /** unit: "mm", "mm/s", "deg", "deg/s" or "" (none). Throws std::invalid_argument for
     *  another unit or a default outside the range. */
    Parameter(std::string name, double value, double min, double max, std::string unit);

    std::string name;
    double value, min, max;  //!< in unit
    std::string unit;
    core::FileUnit in_unit;  //!< what one unit is in SI: mm (and mm/s), deg (and deg/s), or 1
    double si;               //!< value in SI (m, m/s, rad, rad/s), converted as files are
};

class Behaviour
{
public:
    virtual ~Behaviour() = default;
    virtual std::string name() const = 0;
    /** Its opinion this cycle. Not const: a behaviour may keep state (a path follower's
     *  progress along its path). */
    virtual Desire evaluate(const Perception& p) = 0;

    /** value in the parameter's unit (mm, deg, ...); throws core::ParamError naming the
     *  parameter and its range when out of range. */
    void set(const std::string& parameter, double value);
    /** In the parameter's unit, as set. */
    double get(const std::string& parameter) const;
    const std::vector<Parameter>& parameters() const { return m_params; }

    int priority{0};    //!< lower = higher priority
    double timeout{0};  //!< s active before it switches itself off (0: until deactivated)

protected:
    Behaviour(int default_priority, std::vector<Parameter> params)
        : priority(default_priority), m_params(std::move(params))
    {
    }
    /** Parameter i in SI (m, m/s, rad, rad/s; as set when it has no unit). */
    double si(std::size_t i) const { return m_params[i].si; }

private:
    std::vector<Parameter> m_params;
};

/** A behaviour by name, with the thesis' defaults and ranges: the navigator's four
 *  (constant_velocity, avoid_collision, keep_off, stop) and Saphira's stop_collision,
 *  go_to_pos, attend_at_pos and turn_to. Throws std::invalid_argument for another name. */
std::unique_ptr<Behaviour> makeBehaviour(const std::string& name);
/** Every name makeBehaviour() knows, the navigator's four first. */
const std::vector<std::string>& behaviourNames();

}  // namespace marco::behaviour
