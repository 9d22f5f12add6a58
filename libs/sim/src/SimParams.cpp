// SPDX-License-Identifier: BSD-3-Clause
#include <marco/sim/SimParams.h>

#include <cmath>

namespace marco::sim
{
using core::requireParam;

void SimParams::validate() const
{
    requireParam(step > 0 && step <= 0.1, "step_ms", "must be more than 0 and at most 100");
    requireParam(resolution > 0, "resolution_mm", "must be positive");
    requireParam(odometry_distance_noise >= 0, "odometry_distance_noise_mm", "cannot be negative");
    requireParam(odometry_heading_noise >= 0, "odometry_heading_noise_deg", "cannot be negative");
    requireParam(odometry_distance_bias > -0.5 && odometry_distance_bias < 0.5,
                 "odometry_distance_bias_percent", "must be between -50 and 50");
    requireParam(odometry_turn_bias > -0.5 && odometry_turn_bias < 0.5,
                 "odometry_turn_bias_percent", "must be between -50 and 50");
    requireParam(sonar_cone > 0 && sonar_cone < M_PI, "sonar_cone_deg",
                 "must be between 0 and 180");
    requireParam(sonar_period > 0, "sonar_period_ms", "must be positive");
    requireParam(sonar_min_range >= 0, "sonar_min_range_mm", "cannot be negative");
    requireParam(sonar_max_range > sonar_min_range, "sonar_max_range_mm",
                 "must be above sonar_min_range_mm");
    requireParam(sonar_noise >= 0, "sonar_noise_mm", "cannot be negative");
    requireParam(sonar_noise_relative >= 0, "sonar_noise_percent", "cannot be negative");
    requireParam(sonar_grazing >= 0 && sonar_grazing < M_PI / 2, "sonar_grazing_deg",
                 "must be between 0 and 90");
    requireParam(sonar_multibounce >= 0 && sonar_multibounce <= 1, "sonar_multibounce_percent",
                 "must be between 0 and 100");
    requireParam(battery_drain >= 0, "battery_drain_v_per_hour", "cannot be negative");
    requireParam(max_velocity > 0 && max_velocity <= 1.6, "max_velocity_mmps",
                 "must be more than 0 and at most 1600 (the Pioneer 2-DX's top speed)");
    requireParam(max_rotational_velocity > 0, "max_rotational_velocity_dps", "must be positive");
    requireParam(acceleration > 0, "acceleration_mmps2", "must be positive");
    requireParam(deceleration > 0, "deceleration_mmps2", "must be positive");
    requireParam(rotational_acceleration > 0, "rotational_acceleration_dps2", "must be positive");
    requireParam(rotational_deceleration > 0, "rotational_deceleration_dps2", "must be positive");
}

robot::MotionLimits SimParams::limits() const
{
    robot::MotionLimits l;
    l.max_velocity = max_velocity;
    l.max_rotational_velocity = max_rotational_velocity;
    l.acceleration = acceleration;
    l.deceleration = deceleration;
    l.rotational_acceleration = rotational_acceleration;
    l.rotational_deceleration = rotational_deceleration;
    return l;
}

}  // namespace marco::sim
