// SPDX-License-Identifier: BSD-3-Clause
// The simulated Pioneer 2-DX: stepping, odometry error, sonar model, battery and the
// motion limits its controller starts with. INI section [sim].
#pragma once

#include <marco/core/Params.h>
#include <marco/robot/Robot.h>

#include <cstdint>

namespace marco::sim
{
struct SimParams
{
    /** (Default=10 ms) fixed integration step. */
    double step_ms{10.0};
    /** (Default=1) seed of every random number of the simulation. */
    std::uint64_t seed{1};
    /** (Default=10 mm) cell size of the simulated world (grid maps keep their own). */
    double resolution_mm{10.0};

    // odometry: the wheels' dead reckoning drifts from the ground truth
    /** (Default=0.5 %) systematic error of the distance the odometry measures. */
    double odometry_distance_bias_percent{0.5};
    /** (Default=5 mm) random distance error per square root of a metre travelled. */
    double odometry_distance_noise_mm{5.0};
    /** (Default=0.5 %) systematic error of the turns the odometry measures. */
    double odometry_turn_bias_percent{0.5};
    /** (Default=0.3 deg) random heading error per square root of a metre travelled: about
     *  1 degree in 10 m, hence about 17 mm of position error per metre after it. */
    double odometry_heading_noise_deg{0.3};

    // sonars
    /** (Default=true) sonars fire from the start. */
    bool sonars_enabled{true};
    /** (Default=25 deg) full width of a sonar's cone. */
    double sonar_cone_deg{25.0};
    /** (Default=40 ms) between two firings in one ring (25 Hz): one transducer of each ring
     *  fires, in ring order, so a ring's cycle is 8 of these (320 ms). */
    double sonar_period_ms{40.0};
    /** (Default=100 mm) nearer echoes read this. */
    double sonar_min_range_mm{100.0};
    /** (Default=5000 mm) no echo within this reads "no echo". */
    double sonar_max_range_mm{5000.0};
    /** (Default=10 mm) range noise, standard deviation, plus sonar_noise_percent. */
    double sonar_noise_mm{10.0};
    /** (Default=1 %) range noise proportional to the range, standard deviation. */
    double sonar_noise_percent{1.0};
    /** (Default=30 deg) a surface met at this angle to the beam or less returns no echo. */
    double sonar_grazing_deg{30.0};
    /** (Default=2 %) share of echoes that come back over a longer, multi-bounce path. */
    double sonar_multibounce_percent{2.0};

    // power
    /** (Default=13.0 V) battery at the start. */
    double battery_v{13.0};
    /** (Default=0.5 V) battery drop per hour, standing. */
    double battery_drain_v_per_hour{0.5};
    /** (Default=11.5 V) below this a low-battery event is raised (once). */
    double battery_low_v{11.5};

    // the controller's limits at power-up (the ARCOS defaults)
    double max_velocity_mmps{750.0};             //!< (Default=750 mm/s)
    double max_rotational_velocity_dps{100.0};   //!< (Default=100 deg/s)
    double acceleration_mmps2{300.0};            //!< (Default=300 mm/s²)
    double deceleration_mmps2{300.0};            //!< (Default=300 mm/s²)
    double rotational_acceleration_dps2{100.0};  //!< (Default=100 deg/s²)
    double rotational_deceleration_dps2{100.0};  //!< (Default=100 deg/s²)
    /** (Default=true) motors are on at power-up (a real Pioneer waits for ENABLE). */
    bool motors_enabled{true};

    template <class Self, class V>
    static void forEachField(Self& s, V& v)
    {
        v("step_ms", s.step_ms, "Fixed integration step, ms");
        v("seed", s.seed, "Seed of every random number of the simulation");
        v("resolution_mm", s.resolution_mm,
          "Cell size of the simulated world, mm (grid maps keep theirs)");
        v("odometry_distance_bias_percent", s.odometry_distance_bias_percent,
          "Systematic error of the distance the odometry measures, %");
        v("odometry_distance_noise_mm", s.odometry_distance_noise_mm,
          "Random distance error per square root of a metre travelled, mm");
        v("odometry_turn_bias_percent", s.odometry_turn_bias_percent,
          "Systematic error of the turns the odometry measures, %");
        v("odometry_heading_noise_deg", s.odometry_heading_noise_deg,
          "Random heading error per square root of a metre travelled, deg");
        v("sonars_enabled", s.sonars_enabled, "Sonars fire from the start (true/false)");
        v("sonar_cone_deg", s.sonar_cone_deg, "Full width of a sonar's cone, deg");
        v("sonar_period_ms", s.sonar_period_ms,
          "Time between two firings in one ring, ms (one transducer of each ring; a cycle is 8 of "
          "these)");
        v("sonar_min_range_mm", s.sonar_min_range_mm, "Nearer echoes read this, mm");
        v("sonar_max_range_mm", s.sonar_max_range_mm, "No echo within this reads as no echo, mm");
        v("sonar_noise_mm", s.sonar_noise_mm, "Range noise (standard deviation), mm");
        v("sonar_noise_percent", s.sonar_noise_percent,
          "Range noise proportional to the range (standard deviation), %");
        v("sonar_grazing_deg", s.sonar_grazing_deg,
          "A surface at this angle to the beam or less returns no echo, deg");
        v("sonar_multibounce_percent", s.sonar_multibounce_percent,
          "Share of echoes that come back over a longer multi-bounce path, %");
        v("battery_v", s.battery_v, "Battery at the start, V");
        v("battery_drain_v_per_hour", s.battery_drain_v_per_hour,
          "Battery drop per hour standing, V");
        v("battery_low_v", s.battery_low_v, "Below this a low-battery event is raised, V");
        v("max_velocity_mmps", s.max_velocity_mmps, "Controller's top speed at power-up, mm/s");
        v("max_rotational_velocity_dps", s.max_rotational_velocity_dps,
          "Controller's top turn rate at power-up, deg/s");
        v("acceleration_mmps2", s.acceleration_mmps2, "Translational acceleration, mm/s2");
        v("deceleration_mmps2", s.deceleration_mmps2, "Translational deceleration, mm/s2");
        v("rotational_acceleration_dps2", s.rotational_acceleration_dps2,
          "Rotational acceleration, deg/s2");
        v("rotational_deceleration_dps2", s.rotational_deceleration_dps2,
          "Rotational deceleration, deg/s2");
        v("motors_enabled", s.motors_enabled, "Motors on at power-up (true/false)");
    }
    void validate() const;
    /** The controller limits in SI units. */
    robot::MotionLimits limits() const;
};

}  // namespace marco::sim
