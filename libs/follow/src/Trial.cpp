// SPDX-License-Identifier: BSD-3-Clause
#include <marco/follow/Braking.h>
#include <marco/follow/Trial.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marco::follow
{
using mrpt::math::TPoint2D;

double distanceToPath(const std::vector<TPoint2D>& path, const TPoint2D& p)
{
    return projectOntoPath(path, p).distance;
}

TrialResult runTrial(sim::Simulator& sim, Follower& follower, const std::vector<TPoint2D>& path,
                     double skip, double dt, double time_limit)
{
    TrialResult r;
    double travelled = 0, sum = 0;
    PathBrakingCounter braking(path);
    int samples = 0;
    auto last = sim.groundTruth();
    for (double t = 0; t < time_limit; t += dt)
    {
        const auto s = sim.update(dt);
        const FollowCommand c = follower.step(s);
        if (c.done)
        {
            r.done = true;
            break;
        }
        const auto g = sim.groundTruth();
        braking.add(c.v, {g.x, g.y});
        sim.setVelocity(c.v);
        sim.setRotationalVelocity(c.w);
        travelled += std::hypot(g.x - last.x, g.y - last.y);
        last = g;
        if (travelled > skip)
        {
            const double dev = distanceToPath(path, {g.x, g.y});
            r.max_deviation = std::max(r.max_deviation, dev);
            r.max_tracking =
                std::max(r.max_tracking, distanceToPath(path, {s.odometry.x, s.odometry.y}));
            sum += dev;
            ++samples;
        }
    }
    r.time = sim.state().time;
    r.mean_deviation = samples ? sum / samples : 0;
    r.contacts = sim.collisions();
    r.braking = braking.count();
    return r;
}

}  // namespace marco::follow
