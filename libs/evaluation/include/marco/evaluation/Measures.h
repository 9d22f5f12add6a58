// SPDX-License-Identifier: BSD-3-Clause
// What a run of the robot is measured by, cycle by cycle: the trajectory, the distance
// travelled, the deviation from the planned curves (on the true pose when simulated), the
// follower's own tracking error (on the odometry), braking events the path does not explain,
// the body's clearance from the obstacles (the Pioneer 2-DX's outline, 20 mm apart), and
// each behaviour's share. The missions and the
// follow benchmark measure with this one class.
#pragma once

#include <marco/follow/Braking.h>
#include <marco/map/DistanceField.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace marco::evaluation
{
struct TrajectorySample
{
    double t;                  //!< s since the start
    mrpt::math::TPose2D pose;  //!< m, m, rad: ground truth when simulated
};

/** How one behaviour took part: the time it was on, and the spells it was engaged (its
 *  activity above MeasureParams::engaged_activity: avoid-collision actually turning, keep-off
 *  actually slowing). */
struct BehaviourStats
{
    std::string name;
    double active_s{0};
    double max_activity{0};
    double mean_activity{0};                         //!< over the time it was on
    std::vector<std::pair<double, double>> engaged;  //!< [from, to] s
};

struct MeasureParams
{
    double skip_m{0.5};  //!< m of each leg before deviation counts (the start transient)
    double trajectory_period_s{0.1};  //!< s between trajectory samples (10 Hz)
    double engaged_activity{0.1};     //!< a behaviour this active is doing something
    /** What the braking counter forgives: slowing for bends (lateral acceleration, m/s²) and
     *  for the goal (deceleration, m/s²), as follow::PathBrakingCounter. */
    double lateral_accel_mps2{0.4}, deceleration_mps2{0.3};
};

/** One cycle of a run. */
struct RunSample
{
    double t{0};                   //!< s since the start
    mrpt::math::TPose2D truth;     //!< where it is (ground truth when simulated)
    mrpt::math::TPose2D odometry;  //!< where it thinks it is
    double commanded_speed{0};     //!< m/s, what was commanded this cycle
    bool following{false};         //!< a leg's path is being followed
    const std::vector<std::pair<std::string, double>>* activity{nullptr};  //!< per active behaviour
    double dt{0};                                                          //!< s this cycle lasted
};

struct Measurements
{
    double travelled_m{0};
    std::vector<TrajectorySample> trajectory;
    double max_deviation_m{0},
        mean_deviation_m{0};   //!< truth from the curves, after skip_m of each
    double max_tracking_m{0};  //!< odometry from the curves, after skip_m of each
    int braking_events{0};
    std::optional<double> min_clearance_m;  //!< none without a grid to measure on
    std::vector<BehaviourStats> behaviours;
};

class RunMeasures
{
public:
    /** world: the obstacles the body's clearance is measured from (the simulator's own field
     *  when simulated in this process; nullptr: no clearance). */
    explicit RunMeasures(std::shared_ptr<const map::DistanceField> world,
                         MeasureParams params = {});

    /** A new leg: deviation counts again after its first skip_m metres; braking along its
     *  curve (m). */
    void startLeg(const std::vector<mrpt::math::TPoint2D>& curve);
    void add(const RunSample& sample);
    /** Everything so far; t: s since the start (open behaviour spells end there), final_pose
     *  for the clearance when no sample came. */
    Measurements result(double t, const mrpt::math::TPose2D& final_pose) const;

private:
    MeasureParams m_params;
    std::shared_ptr<const map::DistanceField> m_world;
    std::vector<mrpt::math::TPoint2D> m_outline;  //!< the Pioneer 2-DX's body, 20 mm apart
    std::vector<mrpt::math::TPoint2D> m_curve;
    std::optional<mrpt::math::TPose2D> m_last;
    std::vector<TrajectorySample> m_trajectory;
    double m_travelled{0}, m_legTravelled{0}, m_minClearance{1e9};
    double m_maxDeviation{0}, m_deviationSum{0}, m_maxTracking{0};
    int m_deviationSamples{0};
    std::optional<follow::PathBrakingCounter> m_braking;  //!< the current leg's
    int m_brakingBefore{0};                               //!< the earlier legs'
    // behaviours
    std::vector<BehaviourStats> m_behaviours;
    std::map<std::string, double> m_activitySum;
    std::map<std::string, std::optional<double>> m_spell;  //!< engaged since
};

}  // namespace marco::evaluation
