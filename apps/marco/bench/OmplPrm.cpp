// SPDX-License-Identifier: BSD-3-Clause
// The only translation unit that includes OMPL.
#include "Baselines.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <chrono>

namespace marco::cli::bench
{
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
mrpt::math::TPoint2D toPoint(const ob::State* s)
{
    const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
    return {r->values[0], r->values[1]};
}

/** Motions checked exactly as the planner checks its links. */
class SegmentValidator : public ob::MotionValidator
{
public:
    SegmentValidator(const ob::SpaceInformationPtr& si, const planner::CollisionMap& map)
        : ob::MotionValidator(si), m_map(map)
    {
    }
    bool checkMotion(const ob::State* s1, const ob::State* s2) const override
    {
        const bool ok = m_map.segmentFree(toPoint(s1), toPoint(s2));
        ok ? ++valid_ : ++invalid_;
        return ok;
    }
    bool checkMotion(const ob::State* s1, const ob::State* s2,
                     std::pair<ob::State*, double>& lastValid) const override
    {
        if (checkMotion(s1, s2))
        {
            return true;
        }
        // the last free point, by bisection on the segment
        double lo = 0, hi = 1;
        const auto a = toPoint(s1), b = toPoint(s2);
        for (int i = 0; i < 20; ++i)
        {
            const double mid = 0.5 * (lo + hi);
            (m_map.segmentFree(a, a + (b - a) * mid) ? lo : hi) = mid;
        }
        if (lastValid.first)
        {
            si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
        }
        lastValid.second = lo;
        return false;
    }

private:
    const planner::CollisionMap& m_map;
};
}  // namespace

void seedOmpl(unsigned seed)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
}

BaselineResult omplPrm(const planner::CollisionMap& map, const mrpt::math::TPoint2D& start,
                       const mrpt::math::TPoint2D& goal, std::size_t samples, unsigned k,
                       double time_limit_s)
{
    const auto& f = map.frame();
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, f.x0);
    bounds.setHigh(0, f.x0 + f.nx * f.res);
    bounds.setLow(1, f.y0);
    bounds.setHigh(1, f.y0 + f.ny * f.res);
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    const auto si = ss.getSpaceInformation();
    ss.setStateValidityChecker([&map](const ob::State* s) { return map.pointFree(toPoint(s)); });
    si->setMotionValidator(std::make_shared<SegmentValidator>(si, map));
    auto prm = std::make_shared<og::PRM>(si);
    prm->setMaxNearestNeighbors(k);
    ss.setPlanner(prm);
    ob::ScopedState<> s(space), g(space);
    s[0] = start.x;
    s[1] = start.y;
    g[0] = goal.x;
    g[1] = goal.y;
    ss.setStartAndGoalStates(s, g);
    ss.setup();

    BaselineResult r;
    const auto t0 = std::chrono::steady_clock::now();
    const auto deadline = t0 + std::chrono::duration<double>(time_limit_s);
    const ob::PlannerTerminationCondition ptc(
        [&]
        {
            return (samples > 0 && prm->milestoneCount() >= samples) ||
                   std::chrono::steady_clock::now() > deadline;
        });
    const ob::PlannerStatus status = ss.solve(ptc);
    r.found = status == ob::PlannerStatus::EXACT_SOLUTION;
    if (r.found)
    {
        ss.simplifySolution();
        r.length = ss.getSolutionPath().length();
    }
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    r.samples = prm->milestoneCount();
    return r;
}

}  // namespace marco::cli::bench
