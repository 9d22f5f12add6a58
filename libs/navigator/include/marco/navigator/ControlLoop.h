// SPDX-License-Identifier: BSD-3-Clause
// The navigator's control cycle, with no GUI in it: every cycle the robot's time
// passes, the activities take their step, the behaviour engine blends the active behaviours
// (a path being followed is one of them: follow_path) and its speeds go to the robot. The GUI,
// the missions and the tests all drive a robot through this one loop.
#pragma once

#include <marco/activity/Activity.h>
#include <marco/behaviour/Engine.h>
#include <marco/follow/FollowPath.h>
#include <marco/robot/Robot.h>

#include <functional>
#include <memory>
#include <string>

namespace marco::navigator
{
class ControlLoop
{
public:
    /** log gets the activities' lines and errors. */
    ControlLoop(robot::Robot& robot, std::function<void(const std::string&)> log,
                const activity::ActivityParams& activity_params = {});

    robot::Robot& robot() { return m_robot; }
    behaviour::Engine& engine() { return m_engine; }
    activity::Activities& activities() { return m_activities; }

    /** Makes every behaviour the engine has now (and follow_path) scriptable, for the
     *  activities loaded afterwards: NAME.on(), NAME.off(), NAME.active() -> 1 or 0,
     *  NAME.priority([p]) and NAME.PARAMETER([value]), each returning the value before (a
     *  bad value is a script error naming the parameter and its range). */
    void exposeBehavioursToActivities();

    /** Follows a path: the follower becomes the behaviour follow_path (replacing the one
     *  before), switched on at the robot's time now. cruise_mmps: the speed it was made for. */
    void followPath(std::unique_ptr<follow::Follower> follower, double cruise_mmps,
                    int priority = 2);
    /** Switches following off: follow_path is deactivated (path() and pathDone() still tell
     *  about the last path until the next followPath()). */
    void cancelPath();
    /** A path is being followed and its end is not reached yet. */
    bool following() const;
    /** The path's follower said it is at the end. */
    bool pathDone() const;
    /** The follow_path behaviour, while there is one. */
    const follow::FollowPath* path() const { return m_path; }

    struct Cycle
    {
        robot::RobotState state;           //!< after the robot's update
        behaviour::Engine::Output output;  //!< what the engine made of it
    };
    /** One control cycle of dt seconds of the robot's time. A channel (speed, turn) the engine
     *  has an opinion about is commanded; one it stops having an opinion about is stopped
     *  once, then left to the activities and the user. */
    Cycle step(double dt);

private:
    robot::Robot& m_robot;
    behaviour::Engine m_engine;
    activity::Activities m_activities;
    follow::FollowPath* m_path{nullptr};  //!< owned by the engine
    bool m_speedCommanded{false}, m_turnCommanded{false};
};

}  // namespace marco::navigator
