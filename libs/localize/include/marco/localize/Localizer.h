// SPDX-License-Identifier: BSD-3-Clause
// Monte Carlo localisation on a known map with MRPT's particle filter
// (mrpt::slam::CMonteCarloLocalization2D driven by mrpt::bayes::CParticleFilter): the
// odometry's increments as CActionRobotMovement2D with a Gaussian noise model, the newest echo
// of each sonar weighed as an arc across its cone against the map's distance field
// (Likelihood::SonarCone; or as a sparse 2D scan through MRPT's likelihood field,
// Likelihood::ScanField). The filter updates after
// update_distance of travel or update_angle of turn; between updates the estimate follows the
// odometry from the last one.
//
//   localize::Localizer loc(raster, params);
//   loc.track(startPose);                        // or loc.global(): particles over the free space
//   every cycle:  loc.update(robot.state());
//                 const TPose2D where = loc.estimate();   // in the map's frame
//                 if (loc.converged()) ...
#pragma once

#include <marco/localize/LocalizeParams.h>
#include <marco/localize/SonarScan.h>
#include <marco/map/Rasterizer.h>
#include <marco/robot/Robot.h>
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/math/TPose2D.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace marco::localize
{
/** What the filter did in its latest update. */
struct UpdateStats
{
    std::uint64_t updates{0};  //!< updates so far
    std::size_t particles{0};  //!< particles after the latest one
    std::size_t echoes{0};     //!< echoes the latest one weighed
    double cpu_s{0};           //!< s of the calling thread's CPU time the latest one took
    double ess{0};             //!< effective sample size before its resampling, as a share
    double fit{0};             //!< the echoes' mean likelihood at the estimate (cone model)
    std::size_t thrown{0};     //!< particles thrown anew over the free space (recovery)
};

/** The map has something to localise against: an obstacle cell of any kind (a blank map has
 *  none, and a localiser on it would only follow the odometry with noise). */
bool hasLandmarks(const map::Raster& raster);

class Localizer
{
public:
    /** On the map's occupancy grid, resampled to params.map_resolution (an obstacle anywhere in
     *  a cell makes it one). Throws core::ParamError for bad params. */
    Localizer(const map::Raster& raster, const LocalizeParams& params = {});
    ~Localizer();
    Localizer(const Localizer&) = delete;
    Localizer& operator=(const Localizer&) = delete;

    /** Tracking from a known pose (in the map's frame): params.particles round it, with the
     *  start spreads. The next update() takes its odometry as being at that pose. */
    void track(const mrpt::math::TPose2D& pose);
    /** Global localisation: params.global_particles spread over the free space. */
    void global();

    /** A state of the robot, every cycle: its sonar echoes are gathered, and after enough
     *  travel or turn by its odometry the filter updates. Returns whether it did. */
    bool update(const robot::RobotState& state);

    /** Where the robot is, in the map's frame: the main cluster's mean at the latest update
     *  moved on by the odometry since. */
    mrpt::math::TPose2D estimate() const;
    /** The particles' covariance at the latest update (x, y in m, heading in rad). */
    mrpt::math::CMatrixDouble33 covariance() const;
    /** (Default=0.5) the share of the particles' weight the main cluster must keep for the
     *  filter to stay converged. */
    static constexpr double kStayConvergedShare = 0.5;
    /** Localised, with a hysteresis: it becomes converged when the whole cloud's spread is
     *  within converged_xy and converged_phi, and stays so while its main cluster (where
     *  estimate() is) keeps kStayConvergedShare of the weight within that spread, so the
     *  particles the recovery throws anew do not make a tracked robot lost. */
    bool converged() const;
    /** The particles (in the map's frame), for drawing. */
    std::vector<mrpt::math::TPose2D> particles() const;
    const UpdateStats& stats() const { return m_stats; }
    const LocalizeParams& params() const { return m_params; }

private:
    /** Augmented MCL: while the fit falls, a share of the particles thrown anew. */
    void recover(std::size_t echoes);
    /** The heaviest cluster of particles (3 x 3 cells of 0.25 m): its weighted mean is the
     *  estimate, which particles elsewhere (thrown anew, a second guess) do not pull away. */
    struct Cluster
    {
        mrpt::math::TPose2D mean;
        double share{0};                        //!< of the particles' weight
        double std_x{0}, std_y{0}, std_phi{0};  //!< m, m, rad: its spread
    };
    Cluster mainCluster() const;
    /** converged() anew, after an update (or a start). */
    void judgeConvergence();

    struct Filter;
    LocalizeParams m_params;
    std::unique_ptr<Filter> m_filter;
    SonarScanBuilder m_ring;
    /** The odometry pose at the latest update (none before the first state). */
    std::optional<mrpt::math::TPose2D> m_odometryAtUpdate;
    mrpt::math::TPose2D m_estimateAtUpdate;
    Cluster m_cluster;  //!< at the latest update (track() and global() set it)
    bool m_converged{false};
    mrpt::math::TPose2D m_odometryNow;
    UpdateStats m_stats;
    double m_fitSlow{0}, m_fitFast{0};  //!< the fit's slow and fast averages (0: none yet)
};

}  // namespace marco::localize
