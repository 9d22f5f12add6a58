// SPDX-License-Identifier: BSD-3-Clause
#include <marco/sim/SimParams.h>
#include <mrpt/core/bits_math.h>

namespace marco::sim
{
using core::requireParam;

void SimParams::validate() const
{
    requireParam(step_ms > 0 && step_ms <= 100, "step_ms", "must be more than 0 and at most 100");
    requireParam(resolution_mm > 0, "resolution_mm", "must be positive");
    requireParam(odometry_distance_noise_mm >= 0, "odometry_distance_noise_mm",
                 "cannot be negative");
    requireParam(odometry_heading_noise_deg >= 0, "odometry_heading_noise_deg",
                 "cannot be negative");
    requireParam(odometry_distance_bias_percent > -50 && odometry_distance_bias_percent < 50,
                 "odometry_distance_bias_percent", "must be between -50 and 50");
    requireParam(odometry_turn_bias_percent > -50 && odometry_turn_bias_percent < 50,
                 "odometry_turn_bias_percent", "must be between -50 and 50");
    requireParam(sonar_cone_deg > 0 && sonar_cone_deg < 180, "sonar_cone_deg",
                 "must be between 0 and 180");
    requireParam(sonar_period_ms > 0, "sonar_period_ms", "must be positive");
    requireParam(sonar_min_range_mm >= 0, "sonar_min_range_mm", "cannot be negative");
    requireParam(sonar_max_range_mm > sonar_min_range_mm, "sonar_max_range_mm",
                 "must be above sonar_min_range_mm");
    requireParam(sonar_noise_mm >= 0, "sonar_noise_mm", "cannot be negative");
    requireParam(sonar_noise_percent >= 0, "sonar_noise_percent", "cannot be negative");
    requireParam(sonar_grazing_deg >= 0 && sonar_grazing_deg < 90, "sonar_grazing_deg",
                 "must be between 0 and 90");
    requireParam(sonar_multibounce_percent >= 0 && sonar_multibounce_percent <= 100,
                 "sonar_multibounce_percent", "must be between 0 and 100");
    requireParam(battery_drain_v_per_hour >= 0, "battery_drain_v_per_hour", "cannot be negative");
    requireParam(max_velocity_mmps > 0 && max_velocity_mmps <= 1600, "max_velocity_mmps",
                 "must be more than 0 and at most 1600 (the Pioneer 2-DX's top speed)");
    requireParam(max_rotational_velocity_dps > 0, "max_rotational_velocity_dps",
                 "must be positive");
    requireParam(acceleration_mmps2 > 0, "acceleration_mmps2", "must be positive");
    requireParam(deceleration_mmps2 > 0, "deceleration_mmps2", "must be positive");
    requireParam(rotational_acceleration_dps2 > 0, "rotational_acceleration_dps2",
                 "must be positive");
    requireParam(rotational_deceleration_dps2 > 0, "rotational_deceleration_dps2",
                 "must be positive");
}

robot::MotionLimits SimParams::limits() const
{
    robot::MotionLimits l;
    l.max_velocity = max_velocity_mmps / 1000.0;
    l.max_rotational_velocity = mrpt::DEG2RAD(max_rotational_velocity_dps);
    l.acceleration = acceleration_mmps2 / 1000.0;
    l.deceleration = deceleration_mmps2 / 1000.0;
    l.rotational_acceleration = mrpt::DEG2RAD(rotational_acceleration_dps2);
    l.rotational_deceleration = mrpt::DEG2RAD(rotational_deceleration_dps2);
    return l;
}

}  // namespace marco::sim
