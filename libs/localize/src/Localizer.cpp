// SPDX-License-Identifier: BSD-3-Clause
#include <marco/localize/Localizer.h>
#include <marco/map/DistanceField.h>
#include <marco/pacing/RealTimeRunner.h>
#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/slam/CMonteCarloLocalization2D.h>
#include "CoarseGrid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace marco::localize
{
using mrpt::math::TPose2D;
using mrpt::poses::CPose2D;

bool hasLandmarks(const map::Raster& raster)
{
    return std::any_of(raster.classes.begin(), raster.classes.end(),
                       [](map::CellClass c)
                       { return c != map::CellClass::Free && c != map::CellClass::Unknown; });
}

void LocalizeParams::validate() const
{
    core::checkRanges(*this);
    core::requireParam(kld_max >= kld_min, "kld_max", "must be kld_min or more");
    core::requireParam(recovery_fast >= recovery_slow, "recovery_fast",
                       "must be recovery_slow or more");
}

namespace
{

/** The sonar cone model: each echo an arc of points across its cone at the range read, in
 *  the robot's frame; at a particle's pose, the distance from the arc to the map's nearest
 *  obstacle (the least over its points, from the distance map) is Gaussian, mixed with a
 *  uniform share for echoes off things the map does not hold. */
class ConeModel
{
public:
    ConeModel(const map::Raster& raster, const LocalizeParams& p)
        : m_field(raster),
          m_hit(p.field_hit),
          m_random(p.field_random),
          m_inv2s2(1.0 / (2 * p.cone_sigma * p.cone_sigma))
    {
        const std::size_t n = p.cone_points;
        for (std::size_t k = 0; k < n; ++k)
        {
            m_offsets.push_back(
                n == 1
                    ? 0.0
                    : p.cone_width * (static_cast<double>(k) / static_cast<double>(n - 1) - 0.5));
        }
    }
    /** The arcs of these echoes (robot frame), for the particles to weigh. */
    void setEchoes(const std::vector<Echo>& echoes)
    {
        m_arcs.clear();
        m_arcStart.clear();
        for (const Echo& e : echoes)
        {
            m_arcStart.push_back(m_arcs.size());
            for (const double off : m_offsets)
            {
                const double a = e.sensor.phi + off;
                m_arcs.emplace_back(e.sensor.x + e.range * std::cos(a),
                                    e.sensor.y + e.range * std::sin(a));
            }
        }
        m_arcStart.push_back(m_arcs.size());
    }
    bool empty() const { return m_arcs.empty(); }
    /** m: the std dev of an arc's distance to the map from now on. */
    void setSigma(double sigma) { m_inv2s2 = 1.0 / (2 * sigma * sigma); }
    /** The log-likelihood of the echoes set, the robot at pose (map frame). */
    double logLikelihood(const TPose2D& pose) const
    {
        const double c = std::cos(pose.phi), s = std::sin(pose.phi);
        const map::CellFrame& f = m_field.frame();
        double sum = 0;
        for (std::size_t e = 0; e + 1 < m_arcStart.size(); ++e)
        {
            float least = kFar;
            for (std::size_t k = m_arcStart[e]; k < m_arcStart[e + 1]; ++k)
            {
                const mrpt::math::TPoint2D& q = m_arcs[k];
                const double x = pose.x + c * q.x - s * q.y, y = pose.y + s * q.x + c * q.y;
                const auto i = static_cast<int>(std::floor(f.u(x)));
                const auto j = static_cast<int>(std::floor(f.v(y)));
                least = std::min(least, m_field.insideGrid(i, j) ? m_field.cells(i, j) : kFar);
            }
            const double d = static_cast<double>(least) * f.res;
            sum += std::log(m_hit * std::exp(-d * d * m_inv2s2) + m_random);
        }
        return sum;
    }

private:
    static constexpr float kFar = 1e6f;  // cells: off the map
    map::DistanceField m_field;
    double m_hit, m_random, m_inv2s2;
    std::vector<double> m_offsets;             //!< rad across the cone from its axis
    std::vector<mrpt::math::TPoint2D> m_arcs;  //!< every echo's arc points, robot frame
    std::vector<std::size_t> m_arcStart;       //!< where each echo's points start in m_arcs
};

/** MRPT's Monte Carlo localisation with the cone model's weights when one is set (the
 *  particle filter asks this for each particle's observation likelihood). */
class SonarMcl final : public mrpt::slam::CMonteCarloLocalization2D
{
public:
    const ConeModel* cone{nullptr};

    double PF_SLAM_computeObservationLikelihoodForParticle(
        const mrpt::bayes::CParticleFilter::TParticleFilterOptions& pf_options,
        const size_t particle, const mrpt::obs::CSensoryFrame& observation,
        const mrpt::poses::CPose3D& x) const override
    {
        if (cone == nullptr)
        {
            return CMonteCarloLocalization2D::PF_SLAM_computeObservationLikelihoodForParticle(
                pf_options, particle, observation, x);
        }
        return cone->logLikelihood(TPose2D(x.x(), x.y(), x.yaw()));
    }
};
}  // namespace

struct Localizer::Filter
{
    std::shared_ptr<mrpt::maps::COccupancyGridMap2D> grid;
    std::vector<mrpt::math::TPoint2D> freeCells;  //!< centres of the grid's free cells
    std::unique_ptr<ConeModel> cone;
    SonarMcl pdf;
    mrpt::bayes::CParticleFilter pf;
    mrpt::obs::CActionRobotMovement2D::TMotionModelOptions motion;
};

Localizer::Localizer(const map::Raster& raster, const LocalizeParams& params)
    : m_params((params.validate(), params)),
      m_filter(std::make_unique<Filter>()),
      m_ring(params.scan_rays, params.max_range)
{
    Filter& f = *m_filter;
    f.grid = detail::coarseGrid(raster, m_params.map_resolution);
    auto& lo = f.grid->likelihoodOptions;
    lo.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
    lo.LF_stdHit = static_cast<float>(m_params.field_sigma);
    lo.LF_zHit = static_cast<float>(m_params.field_hit);
    lo.LF_zRandom = static_cast<float>(m_params.field_random);
    lo.LF_maxRange = static_cast<float>(m_params.max_range);
    lo.LF_maxCorrsDistance = static_cast<float>(m_params.field_max_distance);
    lo.LF_decimation = 1;  // (a ring has at most 16 echoes: every one counts)
    lo.enableLikelihoodCache = true;

    f.pdf.options.metricMap = f.grid;
    for (unsigned cy = 0; cy < f.grid->getSizeY(); ++cy)
    {
        for (unsigned cx = 0; cx < f.grid->getSizeX(); ++cx)
        {
            if (f.grid->getCell(static_cast<int>(cx), static_cast<int>(cy)) > 0.7f)
            {
                f.freeCells.emplace_back(f.grid->idx2x(cx), f.grid->idx2y(cy));
            }
        }
    }
    if (m_params.likelihood == Likelihood::SonarCone)
    {
        f.cone = std::make_unique<ConeModel>(raster, m_params);
    }
    auto& kld = f.pdf.options.KLD_params;
    kld.KLD_minSampleSize = static_cast<unsigned>(m_params.kld_min);
    kld.KLD_maxSampleSize = static_cast<unsigned>(m_params.kld_max);
    kld.KLD_binSize_XY = m_params.kld_bin_xy;
    kld.KLD_binSize_PHI = m_params.kld_bin_phi;
    kld.KLD_epsilon = m_params.kld_epsilon;
    kld.KLD_delta = m_params.kld_delta;

    auto& o = f.pf.m_options;
    o.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
    // (MRPT draws a changing number of particles only by multinomial resampling)
    o.resamplingMethod = m_params.adaptive ? mrpt::bayes::CParticleFilter::prMultinomial
                                           : mrpt::bayes::CParticleFilter::prSystematic;
    o.adaptiveSampleSize = m_params.adaptive;
    o.BETA = m_params.resample_below;

    f.motion.modelSelection = mrpt::obs::CActionRobotMovement2D::mmGaussian;
    auto& g = f.motion.gaussianModel;
    g.a1 = m_params.motion_xy_per_m;
    g.a2 = m_params.motion_xy_per_rad;
    g.a3 = m_params.motion_phi_per_m;
    g.a4 = m_params.motion_phi_per_rad;
    g.minStdXY = m_params.motion_min_xy;
    g.minStdPHI = m_params.motion_min_phi;
    track(TPose2D(0, 0, 0));
}

Localizer::~Localizer() = default;

void Localizer::track(const TPose2D& pose)
{
    auto& rng = mrpt::random::getRandomGenerator();
    rng.randomize(static_cast<unsigned>(m_params.seed));
    auto& particles = m_filter->pdf.m_particles;
    particles.resize(m_params.particles);
    for (auto& p : particles)
    {
        p.d =
            TPose2D(pose.x + rng.drawGaussian1D(0, m_params.start_std_xy),
                    pose.y + rng.drawGaussian1D(0, m_params.start_std_xy),
                    mrpt::math::wrapToPi(pose.phi + rng.drawGaussian1D(0, m_params.start_std_phi)));
        p.log_w = 0;
    }
    m_cluster = mainCluster();
    m_converged = false;
    judgeConvergence();
    m_estimateAtUpdate = pose;
    m_odometryAtUpdate.reset();  // (the next state's odometry is at this pose)
    m_fitSlow = m_fitFast = 0;
}

void Localizer::global()
{
    mrpt::random::getRandomGenerator().randomize(static_cast<unsigned>(m_params.seed));
    m_filter->pdf.resetUniformFreeSpace(m_filter->grid.get(), 0.7,
                                        static_cast<int>(m_params.global_particles));
    m_cluster = mainCluster();
    m_converged = false;
    judgeConvergence();
    m_estimateAtUpdate = m_filter->pdf.getMeanVal().asTPose();
    m_odometryAtUpdate.reset();
    m_fitSlow = m_fitFast = 0;
}

bool Localizer::update(const robot::RobotState& state)
{
    m_ring.add(state);
    m_odometryNow = state.odometry;
    if (!m_odometryAtUpdate)
    {
        m_odometryAtUpdate = state.odometry;
        return false;
    }
    const CPose2D increment = CPose2D(state.odometry) - CPose2D(*m_odometryAtUpdate);
    const bool moved = increment.norm() >= m_params.update_distance ||
                       std::abs(increment.phi()) >= m_params.update_angle;
    if (!moved)
    {
        return false;
    }
    const double cpu0 = pacing::RealTimeRunner::threadCpuNow();
    mrpt::obs::CActionRobotMovement2D move;
    move.computeFromOdometry(increment, m_filter->motion);
    mrpt::obs::CActionCollection actions;
    actions.insert(move);
    mrpt::obs::CSensoryFrame sf;
    if (m_filter->cone)
    {
        m_filter->cone->setEchoes(m_ring.echoes());
        const auto c = covariance();
        const double spread = std::sqrt(std::max(c(0, 0), c(1, 1)));
        m_filter->cone->setSigma(std::max(m_params.cone_sigma, m_params.cone_anneal * spread));
        m_filter->pdf.cone = m_filter->cone.get();
    }
    auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>(m_ring.take());
    if (m_params.likelihood == Likelihood::ScanField)
    {
        // every echo kept by MRPT's likelihood field (see scanForLikelihoodField)
        scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>(scanForLikelihoodField(*scan));
    }
    std::size_t echoes = 0;
    for (std::size_t i = 0; i < scan->getScanSize(); ++i)
    {
        echoes += scan->getScanRangeValidity(i) ? 1 : 0;
    }
    if (echoes > 0)
    {
        sf.insert(scan);
    }
    mrpt::bayes::CParticleFilter::TParticleFilterStats pfStats;
    m_filter->pf.executeOn(m_filter->pdf, &actions, &sf, &pfStats);
    m_odometryAtUpdate = state.odometry;
    m_cluster = mainCluster();
    m_estimateAtUpdate = m_cluster.mean;
    ++m_stats.updates;
    m_stats.particles = m_filter->pdf.size();
    m_stats.echoes = echoes;
    m_stats.ess = pfStats.ESS_beforeResample;
    if (m_filter->cone && echoes > 0)
    {
        recover(echoes);
    }
    judgeConvergence();  // (after the recovery: the particles it threw count in the cloud)
    m_stats.cpu_s = pacing::RealTimeRunner::threadCpuNow() - cpu0;
    return true;
}

void Localizer::recover(std::size_t echoes)
{
    // the echoes' mean likelihood at the estimate, averaged fast and slow (augmented MCL; the
    // fast one below recovery_below of the slow one throws particles)
    const double fit =
        std::exp(m_filter->cone->logLikelihood(m_estimateAtUpdate) / static_cast<double>(echoes));
    m_stats.fit = fit;
    m_stats.thrown = 0;
    if (m_fitSlow == 0)
    {
        m_fitSlow = m_fitFast = fit;
    }
    m_fitSlow += m_params.recovery_slow * (fit - m_fitSlow);
    m_fitFast += m_params.recovery_fast * (fit - m_fitFast);
    const double share =
        std::min(m_params.recovery_max_share,
                 std::max(0.0, 1.0 - m_fitFast / (m_params.recovery_below * m_fitSlow)));
    auto& particles = m_filter->pdf.m_particles;
    const auto& free = m_filter->freeCells;
    if (!m_params.recovery || share <= 0 || free.empty() || particles.empty())
    {
        return;
    }
    auto& rng = mrpt::random::getRandomGenerator();
    const double half = m_filter->grid->getResolution() / 2;
    const auto thrown = static_cast<std::size_t>(share * static_cast<double>(particles.size()));
    for (std::size_t k = 0; k < thrown; ++k)
    {
        auto& p = particles[rng.drawUniform32bit() % particles.size()];
        const auto& c = free[rng.drawUniform32bit() % free.size()];
        p.d = TPose2D(c.x + rng.drawUniform(-half, half), c.y + rng.drawUniform(-half, half),
                      rng.drawUniform(-M_PI, M_PI));
    }
    m_stats.thrown = thrown;
}

Localizer::Cluster Localizer::mainCluster() const
{
    // the particles' weight by cell of kCluster m; the heaviest 3 x 3 cells' particles
    constexpr double kCluster = 0.25;
    const auto& particles = m_filter->pdf.m_particles;
    if (particles.empty())
    {
        return {m_estimateAtUpdate, 0, 0, 0, 0};
    }
    double top = -HUGE_VAL;
    for (const auto& p : particles)
    {
        top = std::max(top, p.log_w);
    }
    const auto cellOf = [](const TPose2D& d)
    {
        return std::pair(static_cast<long>(std::floor(d.x / kCluster)),
                         static_cast<long>(std::floor(d.y / kCluster)));
    };
    std::map<std::pair<long, long>, double> weight;
    double total = 0;
    for (const auto& p : particles)
    {
        const double w = std::exp(p.log_w - top);
        weight[cellOf(p.d)] += w;
        total += w;
    }
    std::pair<long, long> best{};
    double bestWeight = -1;
    for (const auto& [cell, w] : weight)
    {
        double around = 0;
        for (long dx = -1; dx <= 1; ++dx)
        {
            for (long dy = -1; dy <= 1; ++dy)
            {
                const auto it = weight.find({cell.first + dx, cell.second + dy});
                around += it != weight.end() ? it->second : 0.0;
            }
        }
        if (around > bestWeight)
        {
            bestWeight = around;
            best = cell;
        }
    }
    const auto inBest = [&](const TPose2D& d)
    {
        const auto c = cellOf(d);
        return std::abs(c.first - best.first) <= 1 && std::abs(c.second - best.second) <= 1;
    };
    double sw = 0, sx = 0, sy = 0, sc = 0, ss = 0;
    for (const auto& p : particles)
    {
        if (inBest(p.d))
        {
            const double w = std::exp(p.log_w - top);
            sw += w;
            sx += w * p.d.x;
            sy += w * p.d.y;
            sc += w * std::cos(p.d.phi);
            ss += w * std::sin(p.d.phi);
        }
    }
    Cluster c;
    c.mean = {sx / sw, sy / sw, std::atan2(ss, sc)};
    c.share = total > 0 ? sw / total : 0;
    double vx = 0, vy = 0, vphi = 0;
    for (const auto& p : particles)
    {
        if (inBest(p.d))
        {
            const double w = std::exp(p.log_w - top) / sw;
            vx += w * (p.d.x - c.mean.x) * (p.d.x - c.mean.x);
            vy += w * (p.d.y - c.mean.y) * (p.d.y - c.mean.y);
            const double dphi = mrpt::math::wrapToPi(p.d.phi - c.mean.phi);
            vphi += w * dphi * dphi;
        }
    }
    c.std_x = std::sqrt(vx);
    c.std_y = std::sqrt(vy);
    c.std_phi = std::sqrt(vphi);
    return c;
}

TPose2D Localizer::estimate() const
{
    if (!m_odometryAtUpdate)
    {
        return m_estimateAtUpdate;
    }
    const CPose2D since = CPose2D(m_odometryNow) - CPose2D(*m_odometryAtUpdate);
    return (CPose2D(m_estimateAtUpdate) + since).asTPose();
}

mrpt::math::CMatrixDouble33 Localizer::covariance() const
{
    return std::get<0>(m_filter->pdf.getCovarianceAndMean());
}

bool Localizer::converged() const
{
    return m_converged;
}

void Localizer::judgeConvergence()
{
    // to become converged the whole cloud must be tight; to stay so, its main cluster
    const auto c = covariance();
    const bool cloud = std::sqrt(c(0, 0)) < m_params.converged_xy &&
                       std::sqrt(c(1, 1)) < m_params.converged_xy &&
                       std::sqrt(c(2, 2)) < m_params.converged_phi;
    const Cluster& k = m_cluster;
    const bool cluster = k.share >= kStayConvergedShare && k.std_x < m_params.converged_xy &&
                         k.std_y < m_params.converged_xy && k.std_phi < m_params.converged_phi;
    m_converged = cloud || (m_converged && cluster);
}

std::vector<TPose2D> Localizer::particles() const
{
    std::vector<TPose2D> out;
    out.reserve(m_filter->pdf.size());
    for (const auto& p : m_filter->pdf.m_particles)
    {
        out.push_back(p.d);
    }
    return out;
}

}  // namespace marco::localize
