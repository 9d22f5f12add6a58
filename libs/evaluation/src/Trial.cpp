// SPDX-License-Identifier: BSD-3-Clause
#include <marco/evaluation/Measures.h>
#include <marco/evaluation/Trial.h>

namespace marco::evaluation
{
TrialResult runTrial(robot::Robot& robot, follow::Follower& follower,
                     const std::vector<mrpt::math::TPoint2D>& path, const TrialParams& params)
{
    MeasureParams mp;
    mp.skip_m = params.skip_m;
    RunMeasures measures(nullptr, mp);
    measures.startLeg(path);
    TrialResult r;
    const robot::RobotState first = robot.state();
    const double t0 = first.time;
    const std::uint64_t contactsBefore = first.collisions.value_or(0);
    robot::RobotState s = first;
    for (double t = 0; t < params.time_limit_s; t += params.dt)
    {
        s = robot.update(params.dt);
        const follow::FollowCommand c = follower.step(s);
        if (c.done)
        {
            r.done = true;
            break;
        }
        robot.setVelocity(c.v);
        robot.setRotationalVelocity(c.w);
        RunSample sample;
        sample.t = s.time - t0;
        sample.truth = s.ground_truth.value_or(s.odometry);
        sample.odometry = s.odometry;
        sample.commanded_speed = c.v;
        sample.following = true;
        sample.dt = params.dt;
        measures.add(sample);
    }
    const Measurements m = measures.result(s.time - t0, s.ground_truth.value_or(s.odometry));
    r.time = robot.state().time;
    r.max_deviation = m.max_deviation_m;
    r.mean_deviation = m.mean_deviation_m;
    r.max_tracking = m.max_tracking_m;
    r.braking = m.braking_events;
    r.contacts = robot.state().collisions.value_or(0) - contactsBefore;
    return r;
}

}  // namespace marco::evaluation
