// SPDX-License-Identifier: BSD-3-Clause
// Monte Carlo localisation on the known map from the odometry and the sonar ring: how many
// particles, how the odometry is trusted, how a ring's echoes are weighed, when the filter
// updates and when it counts as converged. INI section [localization] (config/localize.ini).
#pragma once

#include <marco/core/Params.h>
#include <marco/core/Units.h>
#include <mrpt/typemeta/TEnumType.h>

#include <cstddef>
#include <cstdint>

namespace marco::localize
{
/** How a ring of echoes is weighed against the map. */
enum class Likelihood
{
    /** Each echo an arc across its sonar's cone at the range read: the nearest obstacle to the
     *  arc (the project's distance map) should be on it. A sonar's echo comes from the nearest
     *  surface anywhere in its cone, seldom from its axis. */
    SonarCone,
    /** The echoes as a sparse 2D scan (a point on each sonar's axis) through MRPT's grid
     *  likelihood field (Thrun's). */
    ScanField
};

struct LocalizeParams
{
    /** (Default=true) missions steer by the estimate (on since `marco bench localize` meets
     *  issue 14's figures; a map with no obstacle to localise against leaves it off). */
    bool enabled{true};
    /** (Default=1000) particles when tracking from a known pose. */
    std::size_t particles{1000};
    /** (Default=20000) particles spread over the free space for global localisation. */
    std::size_t global_particles{20000};
    /** (Default=1) seed of the filter's random numbers. */
    std::uint64_t seed{1};

    // the start of tracking: particles round the pose given
    double start_std_xy{0.05};           //!< m (Default=50 mm) standard deviation in x and y
    double start_std_phi{DEG2RAD(3.0)};  //!< rad (Default=3 deg) in the heading

    // the odometry's noise (MRPT's Gaussian motion model): standard deviations that grow with
    // the distance and the turn of each increment
    double motion_xy_per_m{0.05};           //!< (Default=5 %) m of position per m driven
    double motion_xy_per_rad{0.02};         //!< m (Default=20 mm) of position per rad turned
    double motion_phi_per_m{DEG2RAD(2.0)};  //!< rad (Default=2 deg) of heading per m driven
    double motion_phi_per_rad{0.05};        //!< (Default=5 %) rad of heading per rad turned
    double motion_min_xy{0.005};            //!< m (Default=5 mm) at least, per update
    double motion_min_phi{DEG2RAD(0.5)};    //!< rad (Default=0.5 deg) at least, per update

    // when the filter updates: after this much travel or turn (by the odometry)
    double update_distance{0.10};       //!< m (Default=100 mm)
    double update_angle{DEG2RAD(5.0)};  //!< rad (Default=5 deg)
    /** (Default=0.5) resample when the effective sample size falls below this share of the
     *  particles. */
    double resample_below{0.5};

    // adaptive sample size (KLD), as MRPT offers it
    bool adaptive{true};               //!< (Default=true) KLD sampling on
    std::size_t kld_min{200};          //!< (Default=200) particles at least
    std::size_t kld_max{20000};        //!< (Default=20000) particles at most
    double kld_bin_xy{0.10};           //!< m (Default=100 mm) histogram bin in x and y
    double kld_bin_phi{DEG2RAD(5.0)};  //!< rad (Default=5 deg) histogram bin in heading
    double kld_epsilon{0.02};          //!< (Default=0.02) KLD error bound
    double kld_delta{0.02};            //!< (Default=0.02) KLD probability bound

    // the observation
    Likelihood likelihood{Likelihood::SonarCone};  //!< (Default=sonar_cone)
    double cone_width{DEG2RAD(25.0)};              //!< rad (Default=25 deg) a sonar's full cone
    std::size_t cone_points{5};                    //!< (Default=5) points across an echo's arc
    double cone_sigma{0.05};  //!< m (Default=50 mm) std dev of an arc's distance
    /** (Default=0.3) while the particles are spread (global localisation), an arc's std dev is
     *  at least this share of their spread in x and y: a wide basin first, so the filter does
     *  not settle on the first place that half fits. */
    double cone_anneal{0.3};
    double map_resolution{0.05};     //!< m (Default=50 mm) cell of the scan's grid
    std::size_t scan_rays{720};      //!< (Default=720) rays round the sparse scan
    double max_range{5.0};           //!< m (Default=5000 mm) echoes beyond are not used
    double field_sigma{0.15};        //!< m (Default=150 mm) likelihood field's std dev
    double field_max_distance{0.5};  //!< m (Default=500 mm) farthest correspondence
    double field_hit{0.9};           //!< (Default=0.9) weight of a hit
    double field_random{0.1};        //!< (Default=0.1) weight of a random reading

    // a kidnapped robot: while the fit of the echoes at the estimate falls (its fast average
    // below its slow one), a share of the particles is thrown anew over the free space
    bool recovery{true};             //!< (Default=true) (the sonar cone model only)
    double recovery_slow{0.02};      //!< (Default=0.02) the slow average's rate a update
    double recovery_fast{0.3};       //!< (Default=0.3) the fast average's rate a update
    double recovery_max_share{0.2};  //!< (Default=20 %) of the particles at most a update
    /** (Default=1) particles are thrown while the fast average is below this share of the slow
     *  one (1: Thrun's augmented MCL, any dip throws some; the estimate is the main cluster's
     *  mean, so a few thrown far away do not move it). */
    double recovery_below{1.0};

    // converged: the particles' spread
    double converged_xy{0.15};            //!< m (Default=150 mm) std dev in x and in y below
    double converged_phi{DEG2RAD(10.0)};  //!< rad (Default=10 deg) std dev in heading below

    template <class Self, class V>
    static void forEachField(Self& s, V& v)
    {
        using namespace core::file_unit;
        using core::Range;
        v("enabled", s.enabled, "Missions steer by the estimate (true/false)");
        v("particles", s.particles, "Particles when tracking from a known pose", Range{1, 1000000});
        v("global_particles", s.global_particles,
          "Particles spread over the free space for global localisation", Range{1, 1000000});
        v("seed", s.seed, "Seed of the filter's random numbers", Range{0, 1e18});
        v("start_std_xy_mm", s.start_std_xy, "Tracking starts this spread in x and y, mm", mm,
          Range{0, 100000});
        v("start_std_phi_deg", s.start_std_phi, "Tracking starts this spread in heading, deg", deg,
          Range{0, 180});
        v("motion_xy_per_m", s.motion_xy_per_m,
          "Odometry noise: position std dev per metre driven, m/m", Range{0, 10});
        v("motion_xy_per_rad_mm", s.motion_xy_per_rad,
          "Odometry noise: position std dev per radian turned, mm/rad", mm, Range{0, 10000});
        v("motion_phi_per_m_deg", s.motion_phi_per_m,
          "Odometry noise: heading std dev per metre driven, deg/m", deg, Range{0, 180});
        v("motion_phi_per_rad", s.motion_phi_per_rad,
          "Odometry noise: heading std dev per radian turned, rad/rad", Range{0, 10});
        v("motion_min_xy_mm", s.motion_min_xy, "Odometry noise: position std dev at least, mm", mm,
          Range{0, 10000});
        v("motion_min_phi_deg", s.motion_min_phi, "Odometry noise: heading std dev at least, deg",
          deg, Range{0, 180});
        v("update_distance_mm", s.update_distance, "The filter updates after this travel, mm", mm,
          Range{0, 100000});
        v("update_angle_deg", s.update_angle, "The filter updates after this turn too, deg", deg,
          Range{0, 360});
        v("resample_below", s.resample_below,
          "Resample below this effective share of the particles", Range{0, 1});
        v("adaptive", s.adaptive, "Adaptive sample size (KLD) (true/false)");
        v("kld_min", s.kld_min, "KLD: particles at least", Range{1, 1000000});
        v("kld_max", s.kld_max, "KLD: particles at most, kld_min or more", Range{1, 1000000});
        v("kld_bin_xy_mm", s.kld_bin_xy, "KLD: histogram bin in x and y, mm", mm,
          Range::aboveTo(0, 100000));
        v("kld_bin_phi_deg", s.kld_bin_phi, "KLD: histogram bin in heading, deg", deg,
          Range::aboveTo(0, 180));
        v("kld_epsilon", s.kld_epsilon, "KLD: error bound", Range::aboveTo(0, 1));
        v("kld_delta", s.kld_delta, "KLD: probability bound", Range::aboveTo(0, 1));
        v("likelihood", s.likelihood,
          "How echoes are weighed: sonar_cone (an arc across the cone) or scan_field (a sparse "
          "scan through MRPT's likelihood field)");
        v("cone_width_deg", s.cone_width, "Sonar cone: full width, deg", deg,
          Range::aboveTo(0, 180));
        v("cone_points", s.cone_points, "Sonar cone: points across an echo's arc", Range{1, 101});
        v("cone_sigma_mm", s.cone_sigma, "Sonar cone: std dev of an arc's distance to the map, mm",
          mm, Range::aboveTo(0, 10000));
        v("cone_anneal", s.cone_anneal,
          "Sonar cone: the std dev is at least this share of the particles' spread", Range{0, 10});
        v("map_resolution_mm", s.map_resolution, "Scan field: cell of its grid, mm", mm,
          Range::aboveTo(0, 10000));
        v("scan_rays", s.scan_rays, "Rays round the sparse scan a ring becomes", Range{16, 100000});
        v("max_range_mm", s.max_range, "Echoes beyond this are not used, mm", mm,
          Range::aboveTo(0, 100000));
        v("field_sigma_mm", s.field_sigma, "Likelihood field: std dev of a hit, mm", mm,
          Range::aboveTo(0, 10000));
        v("field_max_distance_mm", s.field_max_distance,
          "Likelihood field: farthest correspondence, mm", mm, Range::aboveTo(0, 100000));
        v("field_hit", s.field_hit, "Likelihood field: weight of a hit", Range{0, 1});
        v("field_random", s.field_random, "Likelihood field: weight of a random reading",
          Range{0, 1});
        v("recovery", s.recovery,
          "A kidnapped robot: particles thrown anew while the fit falls (true/false)");
        v("recovery_slow", s.recovery_slow, "Recovery: the slow average's rate per update",
          Range::aboveTo(0, 1));
        v("recovery_fast", s.recovery_fast,
          "Recovery: the fast average's rate per update, recovery_slow or more",
          Range::aboveTo(0, 1));
        v("recovery_below", s.recovery_below,
          "Recovery: particles are thrown only while the fast average is below this share of "
          "the slow one",
          Range::aboveTo(0, 1));
        v("recovery_max_share", s.recovery_max_share,
          "Recovery: share of the particles thrown anew per update at most", percent,
          Range{0, 100});
        v("converged_xy_mm", s.converged_xy, "Converged: std dev in x and in y below, mm", mm,
          Range::aboveTo(0, 100000));
        v("converged_phi_deg", s.converged_phi, "Converged: std dev in heading below, deg", deg,
          Range::aboveTo(0, 360));
    }
    /** Throws core::ParamError for a value out of its range or kld_max below kld_min. */
    void validate() const;
    /** The defaults with enabled off: the navigator window's, whose user starts the
     *  localiser (Set pose here) unless its settings say otherwise. */
    static LocalizeParams switchedOff()
    {
        LocalizeParams p;
        p.enabled = false;
        return p;
    }
};

}  // namespace marco::localize

MRPT_ENUM_TYPE_BEGIN(marco::localize::Likelihood)
MRPT_FILL_ENUM_CUSTOM_NAME(marco::localize::Likelihood::SonarCone, "sonar_cone");
MRPT_FILL_ENUM_CUSTOM_NAME(marco::localize::Likelihood::ScanField, "scan_field");
MRPT_ENUM_TYPE_END()
