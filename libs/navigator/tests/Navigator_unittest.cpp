// SPDX-License-Identifier: BSD-3-Clause
// The navigator against the simulator, stepped on this thread in simulated time: goals in
// sequence, replanning around an object moved into the way, cancel, pause and resume, and
// every way a navigation can fail.
#include <gtest/gtest.h>
#include <marco/core/Units.h>
#include <marco/follow/PurePursuit.h>
#include <marco/navigator/Navigator.h>
#include <marco/robot/RecordingRobot.h>
#include <marco/sim/Simulator.h>

#include <deque>

using namespace marco;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;
using navigator::NavEventKind;
using navigator::NavState;

namespace
{
constexpr double kDt = 0.1;  //!< s, the control cycle

/** A 10 m x 7 m room split by a wall at x = 5 m with two doors 1.2 m wide, at y 0.9-2.1 m
 *  and y 4.9-6.1 m; a movable box (0.2 m x 1.2 m) stands out of the way in a corner. */
map::World twoDoors()
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 10, 7);
    using map::ObjectCode;
    w.objects.push_back(map::rectangleObject("wall_a", ObjectCode::Fixed, 4.9, 0, 0.2, 0.9));
    w.objects.push_back(map::rectangleObject("wall_b", ObjectCode::Fixed, 4.9, 2.1, 0.2, 2.8));
    w.objects.push_back(map::rectangleObject("wall_c", ObjectCode::Fixed, 4.9, 6.1, 0.2, 0.9));
    w.objects.push_back(map::rectangleObject("box", ObjectCode::Movable, 9.6, 5.6, 0.2, 1.2));
    return w;
}

/** Where the box closes the lower door. */
const TPose2D kBoxInTheLowerDoor(4.9, 0.9, 0);

follow::FollowParams followParams()
{
    follow::FollowParams f;
    f.speed = 0.3;
    return f;
}

navigator::FollowSetup pursuit()
{
    navigator::FollowSetup s;
    s.make = [](const planner::PlanResult& plan)
    { return std::make_unique<follow::PurePursuit>(plan.smoothed_path, followParams()); };
    s.cruise = followParams().speed;
    return s;
}

/** The simulator, the control loop with behaviours on (keep-off and avoid-collision unless
 *  told), a planner on the map as it was at the start, and a navigator over them. */
struct Rig
{
    explicit Rig(const map::World& world, const TPose2D& start,
                 navigator::NavigatorParams params = {},
                 const std::vector<std::string>& behaviours = {"keep_off", "avoid_collision"})
        : sim(world, {}, start),
          grid(std::make_shared<const mrpt::maps::COccupancyGridMap2D>(
              map::rasterize(world, rasterParams()).grid)),
          planner(grid),
          planning(planner, grid, plannerParams()),
          loop(sim, [this](const std::string& l) { log.push_back(l); }),
          nav(loop, planning, pursuit(), params)
    {
        for (const auto& b : behaviours)
        {
            loop.addBehaviour(behaviour::makeBehaviour(b));
            loop.activate(b);
        }
    }
    static map::RasterParams rasterParams()
    {
        map::RasterParams p;
        p.resolution = 0.05;
        return p;
    }
    static planner::PlannerParams plannerParams()
    {
        planner::PlannerParams p;
        p.robot.safety_radius = 0.3;
        return p;
    }
    /** Steps until the navigator is no longer planning or following (or time_s passes). */
    std::vector<navigator::NavEvent> run(double time_s)
    {
        std::vector<navigator::NavEvent> events;
        for (double t = 0; t < time_s; t += kDt)
        {
            const auto step = nav.step(kDt);
            events.insert(events.end(), step.events.begin(), step.events.end());
            if (step.status.state != NavState::Planning && step.status.state != NavState::Following)
            {
                break;
            }
        }
        return events;
    }

    sim::Simulator sim;
    std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> grid;
    planner::Planner planner;
    navigator::PlanNow planning;
    std::vector<std::string> log;
    navigator::ControlLoop loop;
    navigator::Navigator nav;
};

std::vector<NavEventKind> kinds(const std::vector<navigator::NavEvent>& events)
{
    std::vector<NavEventKind> out;
    for (const auto& e : events)
    {
        out.push_back(e.kind);
    }
    return out;
}

double distance(const TPose2D& p, const TPoint2D& q)
{
    return std::hypot(p.x - q.x, p.y - q.y);
}

/** Planning as scripted: each request is answered by the next result, after `delay` polls. */
class ScriptedPlanning final : public navigator::PathPlanning
{
public:
    std::deque<planner::PlanResult> results;
    int delay{0};
    int requests{0};
    void request(navigator::PlanRequest) override
    {
        ++requests;
        m_wait = delay;
        m_pending = true;
    }
    std::optional<planner::PlanResult> poll() override
    {
        if (!m_pending || m_wait-- > 0 || results.empty())
        {
            return std::nullopt;
        }
        m_pending = false;
        auto r = results.front();
        results.pop_front();
        return r;
    }
    void cancel() override { m_pending = false; }

private:
    bool m_pending{false};
    int m_wait{0};
};

planner::PlanResult straightPlan(const TPoint2D& a, const TPoint2D& b,
                                 planner::PlanStatus status = planner::PlanStatus::Found)
{
    planner::PlanResult r;
    r.status = status;
    r.message = planner::statusKey(status);
    if (status == planner::PlanStatus::Found)
    {
        r.smoothed_path = {a, b};
        r.smoothed_length = (b - a).norm();
    }
    return r;
}

/** A follower that drives on and gives up after `steps` steps. */
class GivingUp final : public follow::Follower
{
public:
    explicit GivingUp(int steps) : m_left(steps) {}
    follow::FollowCommand step(const robot::RobotState&) override
    {
        --m_left;
        return {m_left > 0 ? 0.2 : 0.0, 0, false, 0};
    }
    follow::Failure failure() const override
    {
        return m_left > 0 ? follow::Failure{}
                          : follow::Failure{follow::FailureReason::FollowerGaveUp, "no way on"};
    }

private:
    int m_left;
};
}  // namespace

TEST(Navigator, VisitsTheGoalsInTurnAndArrives)
{
    const std::vector<TPoint2D> goals{{3.0, 5.5}, {8.0, 5.5}, {8.0, 1.5}};
    Rig rig(twoDoors(), TPose2D(2.0, 1.5, 0));
    rig.nav.navigate(goals);
    const auto events = rig.run(300);
    ASSERT_EQ(rig.nav.status().state, NavState::Arrived) << rig.nav.status().failure.message;
    std::vector<std::size_t> reached;
    for (const auto& e : events)
    {
        if (e.kind == NavEventKind::LegReached)
        {
            reached.push_back(e.goal);
        }
    }
    EXPECT_EQ(reached, (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(kinds(events).back(), NavEventKind::Arrived);
    EXPECT_EQ(rig.nav.status().goal, 3u);
    EXPECT_LT(distance(rig.sim.groundTruth(), goals.back()), 0.15);
    EXPECT_EQ(rig.sim.collisions(), 0u);
    EXPECT_FALSE(rig.loop.following());
}

TEST(Navigator, ABoxMovedIntoTheDoorIsPlannedAroundThroughTheOtherDoor)
{
    Rig rig(twoDoors(), TPose2D(2.0, 1.5, 0));
    const TPoint2D goal(8.0, 1.5);
    rig.nav.navigate({goal});
    rig.nav.step(kDt);
    ASSERT_EQ(rig.nav.status().state, NavState::Following);
    for (const auto& p : rig.nav.plan()->smoothed_path)
    {
        ASSERT_LT(p.y, 3.0) << "the first plan goes through the lower door";
    }
    ASSERT_TRUE(rig.sim.moveObject("box", kBoxInTheLowerDoor));
    const auto events = rig.run(300);
    ASSERT_EQ(rig.nav.status().state, NavState::Arrived) << rig.nav.status().failure.message;
    EXPECT_EQ(rig.sim.collisions(), 0u);
    int replans = 0;
    for (const auto& e : events)
    {
        replans += e.kind == NavEventKind::Replanning;
    }
    EXPECT_GE(replans, 1) << "blocked at the box, it planned again";
    double highest = 0;
    for (const auto& p : rig.nav.plan()->smoothed_path)
    {
        highest = std::max(highest, p.y);
    }
    EXPECT_GT(highest, 4.9) << "the last plan goes through the upper door";
    EXPECT_LT(distance(rig.sim.groundTruth(), goal), 0.15);
}

TEST(Navigator, CancelStopsTheRobotAndGoesIdle)
{
    // (no behaviours: keep-off, on, would go on driving at its caution speed)
    Rig rig(twoDoors(), TPose2D(2.0, 1.5, 0), {}, {});
    rig.nav.navigate({{8.0, 1.5}});
    for (int k = 0; k < 30; ++k)
    {
        rig.nav.step(kDt);
    }
    ASSERT_EQ(rig.nav.status().state, NavState::Following);
    ASSERT_GT(rig.sim.state().velocity, 0.1);
    rig.nav.cancel();
    const auto step = rig.nav.step(kDt);
    EXPECT_EQ(kinds(step.events), (std::vector<NavEventKind>{NavEventKind::Cancelled}));
    EXPECT_EQ(step.status.state, NavState::Idle);
    EXPECT_FALSE(step.status.failure) << "a cancel is not a failure";
    for (int k = 0; k < 30; ++k)
    {
        rig.nav.step(kDt);
    }
    EXPECT_NEAR(rig.sim.state().velocity, 0, 1e-9) << "it came to rest";
    EXPECT_FALSE(rig.loop.following());
}

TEST(Navigator, PauseHoldsTheRobotAndResumePlansFromWhereItIs)
{
    Rig rig(twoDoors(), TPose2D(2.0, 1.5, 0));
    const TPoint2D goal(8.0, 1.5);
    rig.nav.navigate({goal});
    for (int k = 0; k < 30; ++k)
    {
        rig.nav.step(kDt);
    }
    rig.nav.pause();
    EXPECT_EQ(rig.nav.status().state, NavState::Suspended);
    for (int k = 0; k < 30; ++k)  // 3 s to come to rest
    {
        rig.nav.step(kDt);
    }
    const TPose2D rest = rig.sim.groundTruth();
    for (int k = 0; k < 100; ++k)  // 10 s paused
    {
        EXPECT_EQ(rig.nav.step(kDt).status.state, NavState::Suspended);
    }
    EXPECT_LT(distance(rig.sim.groundTruth(), {rest.x, rest.y}), 1e-6) << "it waited";
    rig.nav.resume();
    const auto events = rig.run(200);
    ASSERT_EQ(rig.nav.status().state, NavState::Arrived);
    EXPECT_EQ(kinds(events).front(), NavEventKind::Resumed);
    EXPECT_EQ(kinds(events)[1], NavEventKind::Planned) << "planned again from where it rested";
    EXPECT_LT(distance(rig.sim.groundTruth(), goal), 0.15);
}

TEST(Navigator, PlanningFailuresAreTheirReasons)
{
    struct Case
    {
        const char* what;
        TPose2D start;
        TPoint2D goal;
        follow::FailureReason reason;
    };
    // a closed 1 m box of thin walls in the right half: a free region of its own
    map::World world = twoDoors();
    using map::ObjectCode;
    for (const auto& [x, y, w, h] : {std::array<double, 4>{7.0, 3.0, 1.5, 0.05},
                                     {7.0, 4.5, 1.5, 0.05},
                                     {7.0, 3.0, 0.05, 1.55},
                                     {8.45, 3.0, 0.05, 1.55}})
    {
        world.objects.push_back(map::rectangleObject("pen", ObjectCode::Fixed, x, y, w, h));
    }
    const Case cases[] = {
        {"a start too near the wall",
         TPose2D(0.27, 1.5, M_PI / 2),
         {3, 1.5},
         follow::FailureReason::StartBlocked},
        {"a goal in the wall",
         TPose2D(2.0, 1.5, 0),
         {5.0, 3.5},
         follow::FailureReason::GoalBlocked},
        {"a goal in a closed pen",
         TPose2D(2.0, 1.5, 0),
         {7.75, 3.75},
         follow::FailureReason::NoPath},
    };
    for (const Case& c : cases)
    {
        Rig rig(world, c.start);
        rig.nav.navigate({c.goal});
        const auto events = rig.run(10);
        EXPECT_EQ(rig.nav.status().state, NavState::Failed) << c.what;
        EXPECT_EQ(rig.nav.status().failure.reason, c.reason)
            << c.what << ": " << rig.nav.status().failure.message;
        EXPECT_NE(rig.nav.status().failure.message.find("goal 1: "), std::string::npos)
            << rig.nav.status().failure.message;
        EXPECT_EQ(kinds(events),
                  (std::vector<NavEventKind>{NavEventKind::Planned, NavEventKind::Failed}))
            << c.what;
    }
}

TEST(Navigator, APlanNotFoundIsItsReasonAndTheRobotWaitsWhilePlanning)
{
    robot::RecordingRobot robot;
    robot.s.connection = robot::ConnectionState::Connected;
    navigator::ControlLoop loop(robot, [](const std::string&) {});
    ScriptedPlanning planning;
    planning.delay = 5;
    planning.results.push_back(straightPlan({0, 0}, {3, 0}, planner::PlanStatus::NotFound));
    navigator::Navigator nav(loop, planning, pursuit());
    nav.navigate({{3, 0}});
    for (int k = 0; k < 5; ++k)
    {
        EXPECT_EQ(nav.step(kDt).status.state, NavState::Planning);
    }
    EXPECT_EQ(robot.count("velocity"), 0u) << "nothing drives while the plan is awaited";
    EXPECT_EQ(nav.step(kDt).status.state, NavState::Failed);
    EXPECT_EQ(nav.status().failure.reason, follow::FailureReason::PathNotFound);
    EXPECT_EQ(planning.requests, 1);
}

TEST(Navigator, AFollowerThatGivesUpIsReplannedThenFails)
{
    robot::RecordingRobot robot;
    robot.s.connection = robot::ConnectionState::Connected;
    navigator::ControlLoop loop(robot, [](const std::string&) {});
    ScriptedPlanning planning;
    for (int k = 0; k < 3; ++k)
    {
        planning.results.push_back(straightPlan({0, 0}, {3, 0}));
    }
    navigator::FollowSetup giveUp = pursuit();
    giveUp.make = [](const planner::PlanResult&) { return std::make_unique<GivingUp>(5); };
    navigator::NavigatorParams params;
    params.max_replans = 2;
    params.backoff_m = 0;  // (the recording robot does not move)
    navigator::Navigator nav(loop, planning, giveUp, params);
    nav.navigate({{3, 0}});
    std::vector<navigator::NavEvent> events;
    for (int k = 0; k < 100 && nav.status().state != NavState::Failed; ++k)
    {
        const auto step = nav.step(kDt);
        events.insert(events.end(), step.events.begin(), step.events.end());
    }
    ASSERT_EQ(nav.status().state, NavState::Failed);
    EXPECT_EQ(nav.status().failure.reason, follow::FailureReason::FollowerGaveUp);
    EXPECT_NE(nav.status().failure.message.find("no way on"), std::string::npos);
    EXPECT_EQ(planning.requests, 3) << "the first plan and two more";
    EXPECT_EQ(kinds(events),
              (std::vector<NavEventKind>{NavEventKind::Planned, NavEventKind::Replanning,
                                         NavEventKind::Planned, NavEventKind::Replanning,
                                         NavEventKind::Planned, NavEventKind::Failed}));
}

TEST(Navigator, AFollowerThatCannotStartIsAFailure)
{
    robot::RecordingRobot robot;
    robot.s.connection = robot::ConnectionState::Connected;
    navigator::ControlLoop loop(robot, [](const std::string&) {});
    ScriptedPlanning planning;
    planning.results.push_back(straightPlan({0, 0}, {3, 0}));
    navigator::FollowSetup refuses = pursuit();
    refuses.make = [](const planner::PlanResult&) -> std::unique_ptr<follow::Follower>
    { throw std::invalid_argument("a path of one point"); };
    navigator::Navigator nav(loop, planning, refuses);
    nav.navigate({{3, 0}});
    nav.step(kDt);
    EXPECT_EQ(nav.status().state, NavState::Failed);
    EXPECT_EQ(nav.status().failure.reason, follow::FailureReason::FollowerGaveUp);
    EXPECT_NE(nav.status().failure.message.find("a path of one point"), std::string::npos);
}

TEST(Navigator, BlockedWithNoReplanningLeftIsBlocked)
{
    navigator::NavigatorParams params;
    params.blocked_after_s = 5;
    params.max_replans = 0;
    Rig rig(twoDoors(), TPose2D(2.0, 1.5, 0), params);
    rig.nav.navigate({{8.0, 1.5}});
    rig.nav.step(kDt);
    ASSERT_TRUE(rig.sim.moveObject("box", kBoxInTheLowerDoor));
    rig.run(200);
    EXPECT_EQ(rig.nav.status().state, NavState::Failed);
    EXPECT_EQ(rig.nav.status().failure.reason, follow::FailureReason::Blocked)
        << rig.nav.status().failure.message;
}

TEST(Navigator, ALostRobotFailsTheNavigation)
{
    robot::RecordingRobot robot;
    robot.s.connection = robot::ConnectionState::Connected;
    navigator::ControlLoop loop(robot, [](const std::string&) {});
    ScriptedPlanning planning;
    planning.results.push_back(straightPlan({0, 0}, {3, 0}));
    navigator::Navigator nav(loop, planning, pursuit());
    nav.navigate({{3, 0}});
    for (int k = 0; k < 5; ++k)
    {
        nav.step(kDt);
    }
    ASSERT_EQ(nav.status().state, NavState::Following);
    robot.s.connection = robot::ConnectionState::Lost;
    nav.step(kDt);
    EXPECT_EQ(nav.status().state, NavState::Failed);
    EXPECT_EQ(nav.status().failure.reason, follow::FailureReason::RobotLost);
    EXPECT_NE(nav.status().failure.message.find("lost"), std::string::npos)
        << nav.status().failure.message;
}

TEST(Navigator, AGoalWhereTheRobotStandsIsReachedWithoutPlanning)
{
    robot::RecordingRobot robot;
    robot.s.connection = robot::ConnectionState::Connected;
    robot.s.odometry = TPose2D(1, 1, 0);
    navigator::ControlLoop loop(robot, [](const std::string&) {});
    ScriptedPlanning planning;
    navigator::Navigator nav(loop, planning, pursuit());
    nav.navigate({{1.01, 1.0}});
    const auto step = nav.step(kDt);
    EXPECT_EQ(step.status.state, NavState::Arrived);
    EXPECT_EQ(kinds(step.events),
              (std::vector<NavEventKind>{NavEventKind::LegReached, NavEventKind::Arrived}));
    EXPECT_EQ(planning.requests, 0);
}

TEST(Navigator, BadParametersAreRefusedNamingTheField)
{
    robot::RecordingRobot robot;
    navigator::ControlLoop loop(robot, [](const std::string&) {});
    ScriptedPlanning planning;
    navigator::NavigatorParams params;
    params.blocked_after_s = 0;
    try
    {
        navigator::Navigator nav(loop, planning, pursuit(), params);
        FAIL() << "accepted blocked_after_s = 0";
    }
    catch (const core::ParamError& e)
    {
        EXPECT_EQ(e.key(), "blocked_after_s");
    }
}
