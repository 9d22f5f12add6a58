// SPDX-License-Identifier: BSD-3-Clause
#include "HeadCamera.h"

#include <marco/connect/RobotAddress.h>
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/evaluation/Measures.h>
#include <marco/follow/PurePursuit.h>
#include <marco/follow/ReactiveFollower.h>
#include <marco/localize/LocalizedRobot.h>
#include <marco/map/MapLoader.h>
#include <marco/mapping/Frontier.h>
#include <marco/mapping/RawlogMapping.h>
#include <marco/mission/Mission.h>
#include <marco/navigator/ControlLoop.h>
#include <marco/navigator/Navigator.h>
#include <marco/planner/Planner.h>
#include <marco/rawlog/Rawlog.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/poses/CPose2D.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

namespace marco::mission
{
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
constexpr double kConnectTimeout = 10.0;  //!< s
constexpr double kFrozenClock = 10.0;  //!< s of cycles without the robot's clock moving: it is gone
constexpr double kPlaceTimeout =
    2.0;  //!< s of the robot's clock for a simulator to report it placed

/** A simulator over the network was asked to put its robot at `at`: its state once its true
 *  pose says so (SIM_SET_POSE and SIMSTAT carry mm and whole degrees), or after kPlaceTimeout. */
robot::RobotState awaitPlacement(robot::Robot& robot, const TPose2D& at, double dt)
{
    const auto there = [&](const robot::RobotState& s)
    {
        return s.ground_truth &&
               std::hypot(s.ground_truth->x - at.x, s.ground_truth->y - at.y) < 0.002 &&
               std::abs(mrpt::math::wrapToPi(s.ground_truth->phi - at.phi)) < mrpt::DEG2RAD(1.0);
    };
    robot::RobotState s = robot.update(dt);
    const double asked = s.time;
    for (int k = 0; !there(s) && s.connection == robot::ConnectionState::Connected &&
                    s.time - asked < kPlaceTimeout && k < 1000;
         ++k)
    {
        s = robot.update(dt);
    }
    return there(s) ? s : robot::RobotState{};
}

std::unique_ptr<follow::Follower> makeFollower(const MissionSpec& spec,
                                               const planner::PlanResult& plan,
                                               const robot::RobotInfo& info)
{
    if (spec.follower == "control_points")
    {
        return std::make_unique<follow::ControlPointFollower>(plan.control_points, spec.follow);
    }
    if (spec.follower == "reactive")
    {
        return std::make_unique<follow::ReactiveFollower>(plan.smoothed_path, spec.follow, info,
                                                          spec.reactive);
    }
    return std::make_unique<follow::PurePursuit>(plan.smoothed_path, spec.follow);
}

void applySettings(navigator::ControlLoop& loop, const std::string& name, const BehaviourSetting& s)
{
    if (s.priority)
    {
        loop.setPriority(name, *s.priority);
    }
    if (s.timeout)
    {
        loop.setTimeout(name, *s.timeout);
    }
    for (const auto& [k, v] : s.parameters)
    {
        loop.setParameter(name, k, v);
    }
}

/** The mission's behaviours in the loop: the listed ones switched on, those with only a
 *  [behaviour.NAME] section there but off (for the activity to switch). */
void setUpBehaviours(navigator::ControlLoop& loop, const MissionSpec& spec)
{
    for (const auto& [name, setting] : spec.behaviour_settings)
    {
        if (name != "follow_path")
        {
            loop.addBehaviour(behaviour::makeBehaviour(name));
            applySettings(loop, name, setting);
        }
    }
    for (const auto& name : spec.behaviours)
    {
        if (!spec.behaviour_settings.count(name))
        {
            loop.addBehaviour(behaviour::makeBehaviour(name));
        }
        loop.activate(name);
    }
}

/** How the legs' paths are followed: the mission's follower, and follow_path's settings. */
navigator::FollowSetup followSetup(const MissionSpec& spec, const robot::RobotInfo& info)
{
    navigator::FollowSetup f;
    f.make = [&spec, info](const planner::PlanResult& plan)
    { return makeFollower(spec, plan, info); };
    f.cruise = mm2m(spec.speed_mmps);
    const auto s = spec.behaviour_settings.find("follow_path");
    if (s != spec.behaviour_settings.end())
    {
        f.priority = s->second.priority.value_or(f.priority);
        f.timeout = s->second.timeout.value_or(f.timeout);
        for (const auto& [k, v] : s->second.parameters)
        {
            f.parameters[k] = v;
        }
    }
    return f;
}

bool near(const TPose2D& a, const TPose2D& b)
{
    return std::hypot(a.x - b.x, a.y - b.y) < 0.002 &&
           std::abs(mrpt::math::wrapToPi(a.phi - b.phi)) < mrpt::DEG2RAD(1.0);
}
/** robot.pose()'s frame (the state's odometry) to the map's, as the mapper places the robot
 *  now: at ⊕ odometry⁻¹. */
mrpt::poses::CPose2D robotToMap(const robot::RobotState& state, const TPose2D& at)
{
    mrpt::poses::CPose2D odometryInverse(state.odometry);
    odometryInverse.inverse();
    return mrpt::poses::CPose2D(at) + odometryInverse;
}

/** The activity's mapping.frontier and mapping.give_up: the way to the map's frontier, and the
 *  frontiers it no longer offers. The state and the mapper are the mission's, read at each
 *  call. */
class FrontierFunctions
{
public:
    FrontierFunctions(const robot::RobotState& state, const mapping::SonarMapper& mapper,
                      mapping::PoseSource poses)
        : m_state(state), m_mapper(mapper), m_poses(poses)
    {
    }

    /** mapping.frontier([x, y]): the way to the nearest unseen floor on the map being built,
     *  as x1, y1, x2, y2... (mm) in robot.pose()'s frame; nothing when there is none. x, y:
     *  the end of the way it is on, kept to while that frontier lasts. */
    std::vector<double> frontier(const std::vector<double>& args) const
    {
        if (args.size() != 0 && args.size() != 2)
        {
            throw std::invalid_argument(
                "mapping.frontier takes no argument, or the x, y (mm) it is heading for");
        }
        std::vector<double> out;
        const auto at = mapping::poseOf(m_state, m_poses);
        if (!at)
        {
            return out;
        }
        const mrpt::poses::CPose2D toMap = robotToMap(m_state, *at);
        mrpt::poses::CPose2D toRobot = toMap;
        toRobot.inverse();
        std::optional<mrpt::math::TPoint2D> headingFor;
        if (args.size() == 2)
        {
            double x = 0, y = 0;
            toMap.composePoint(args[0] / 1000, args[1] / 1000, x, y);
            headingFor = mrpt::math::TPoint2D(x, y);
        }
        const auto way = mapping::wayToFrontier(m_mapper.grid(), at->translation(),
                                                mapping::FrontierParams{}, headingFor, m_givenUp);
        if (!way)
        {
            return out;
        }
        for (const auto& p : way->points)
        {
            double x = 0, y = 0;
            toRobot.composePoint(p.x, p.y, x, y);
            out.push_back(x * 1000);
            out.push_back(y * 1000);
        }
        return out;
    }

    /** mapping.give_up(x, y): the frontier at x, y (mm, robot.pose()'s frame) could not be
     *  reached; mapping.frontier offers none within FrontierParams::given_up_radius of it
     *  for the rest of the mission. A point given up already adds nothing; more than
     *  kMaxGivenUp points is a script error (each frontier search looks at them all). */
    std::vector<double> giveUp(const std::vector<double>& args)
    {
        if (args.size() != 2)
        {
            throw std::invalid_argument(
                "mapping.give_up takes the x, y (mm) of the frontier it could not reach");
        }
        const auto at = mapping::poseOf(m_state, m_poses);
        if (!at)
        {
            return {};
        }
        double x = 0, y = 0;
        robotToMap(m_state, *at).composePoint(args[0] / 1000, args[1] / 1000, x, y);
        const mrpt::math::TPoint2D p(x, y);
        if (std::none_of(m_givenUp.begin(), m_givenUp.end(),
                         [&](const mrpt::math::TPoint2D& q) { return (q - p).norm() < 1e-6; }))
        {
            if (m_givenUp.size() >= kMaxGivenUp)
            {
                throw std::invalid_argument("mapping.give_up: at most " +
                                            std::to_string(kMaxGivenUp) +
                                            " frontiers can be given up on in a mission");
            }
            m_givenUp.push_back(p);
        }
        return {};
    }

    static constexpr std::size_t kMaxGivenUp = 1000;

private:
    const robot::RobotState& m_state;
    const mapping::SonarMapper& m_mapper;
    mapping::PoseSource m_poses;
    std::vector<mrpt::math::TPoint2D> m_givenUp;  //!< m, the map's frame
};
}  // namespace

MissionReport runMission(const MissionSpec& spec,
                         const std::function<void(const std::string&)>& logFn,
                         const core::Progress& progress)
{
    checkOutputs(spec);
    MissionReport r;
    auto say = [&](const std::string& line)
    {
        r.log.push_back(line);
        if (logFn)
        {
            logFn(line);
        }
    };

    core::Diagnostics warnings;
    const map::World world = map::loadMapOrThrow(spec.map, {}, warnings);
    for (const auto& w : warnings)
    {
        say(w.str());
    }
    if (!spec.goals.empty())
    {
        // the planner's budget before any cell is made (the raster alone can be large)
        const map::CellFrame cells = map::rasterFrame(world, spec.raster);
        try
        {
            planner::requireWithinBudget(cells.nx, cells.ny, cells.res, spec.planner.planner);
        }
        catch (const core::InputError& e)
        {
            throw core::InputError(spec.source, core::findIniLine(spec.source, "mission", "map"),
                                   "[mission] map: " + e.diagnostic().message);
        }
    }
    r.map = std::make_shared<const map::Raster>(map::rasterize(world, spec.raster));
    r.world = std::make_shared<const map::World>(world);
    const map::Raster& raster = *r.map;
    const auto planningGrid = std::make_shared<const mrpt::maps::COccupancyGridMap2D>(raster.grid);
    planner::Planner planner(planningGrid);
    const std::optional<TPose2D> start = spec.start ? spec.start : world.start;
    if (!start)
    {
        throw core::InputError(
            spec.source, core::findIniLine(spec.source, "mission", "map"),
            "the map has no start pose: give [mission] start = x_mm y_mm heading_deg");
    }

    for (std::size_t i = 0; i < spec.goals.size(); ++i)
    {
        if (const std::string off = offTheMap(raster, spec.goals[i]); !off.empty())
        {
            throw core::InputError(spec.source, core::findIniLine(spec.source, "mission", "goals"),
                                   "[mission] goals: goal " + std::to_string(i + 1) + " " + off);
        }
    }
    // The map is prepared for planning before the robot is connected: a map over the planner's
    // memory budget is bad input found now (not after the robot drove off), and a long
    // preparation shows its progress. A cancel here ends the run at the loop's first check.
    if (!spec.goals.empty())
    {
        try
        {
            planner.prepared(spec.planner, nullptr, progress);
        }
        catch (const core::InputError& e)
        {
            throw core::InputError(spec.source, core::findIniLine(spec.source, "mission", "map"),
                                   "[mission] map: " + e.diagnostic().message);
        }
        catch (const planner::PreparationCancelled&)
        {
        }
    }
    connect::RobotAddress address;
    try
    {
        address = connect::parseRobotAddress(spec.robot);
    }
    catch (const std::invalid_argument& e)
    {
        throw core::InputError(spec.source, core::findIniLine(spec.source, "mission", "robot"),
                               std::string("[mission] robot: ") + e.what());
    }
    connect::OpenOptions options;
    options.map = spec.map;
    options.sim = spec.sim;
    options.start = *start;
    core::Diagnostics robotWarnings;
    connect::OpenedRobot opened;
    try
    {
        opened = connect::openRobot(address, options, &robotWarnings);
    }
    catch (const std::invalid_argument& e)  // a start pose the simulated robot does not fit at, ...
    {
        const char* key = spec.start ? "start" : "robot";
        throw core::InputError(spec.source, core::findIniLine(spec.source, "mission", key),
                               std::string("[mission] ") + key + ": " + e.what());
    }
    robot::Robot& wheels = *opened.robot;
    for (const auto& w : robotWarnings)
    {
        say(w.str());
    }
    const double dt = spec.cycle_ms / 1000.0;

    // connect (a network robot), then start it where the mission says
    robot::RobotState state = wheels.update(0);
    for (double waited = 0;
         state.connection != robot::ConnectionState::Connected && waited < kConnectTimeout;
         waited += dt)
    {
        state = wheels.update(dt);
    }
    if (state.connection != robot::ConnectionState::Connected)
    {
        // not the mission's fault nor its input's: nothing ran, so there is nothing to report
        throw std::runtime_error("could not connect to the robot at " + spec.robot + " (" +
                                 robot::connectionStateName(state.connection) + ")");
    }
    wheels.enableMotors(true);
    wheels.enableSonars(true);
    const robot::RobotCapabilities can = wheels.capabilities();  // (known once connected)
    if (can.driven)  // (a replay is where its recording was)
    {
        // a simulator is put where the mission starts and measured on its true pose; a real
        // robot's poses are its odometry
        const bool there = state.ground_truth && near(*state.ground_truth, *start);
        if (can.placeable && !there)
        {
            if (!wheels.placeAt(*start) || !awaitPlacement(wheels, *start, dt).ground_truth)
            {
                const char* key = spec.start ? "start" : "robot";
                throw core::InputError(spec.source, core::findIniLine(spec.source, "mission", key),
                                       std::string("[mission] ") + key + ": the simulator at " +
                                           spec.robot +
                                           " did not put the robot at the start (its body does "
                                           "not fit there?)");
            }
        }
        else if (!can.simulated)
        {
            say("the robot is not a simulator: poses and measures are its odometry");
        }
        wheels.resetOdometry(*start);  // the odometric frame is the map's, from here on
    }
    // with localisation, whatever steers reads the estimate as the robot's odometry
    std::unique_ptr<localize::LocalizedRobot> localized;
    const bool landmarks = localize::hasLandmarks(raster);
    if (spec.localization.enabled && !landmarks)
    {
        say("localisation off: the map has no obstacle to localise against");
    }
    if (spec.localization.enabled && landmarks)
    {
        localized = std::make_unique<localize::LocalizedRobot>(wheels, raster, spec.localization);
        localized->resetOdometry(wheels.state().odometry);  // (tracking from the start)
        say("localisation on: the robot steers by the sonar localiser's estimate");
    }
    robot::Robot& robot = localized ? static_cast<robot::Robot&>(*localized) : wheels;
    std::optional<mapping::SonarMapper> mapper;
    // poses = calibrated: the map the run is explored on is placed by the odometry as it is,
    // and the map written is built at the end, from every state, by the odometry calibrated
    const bool calibrated = spec.mapping.poses == mapping::PoseSource::Calibrated;
    std::vector<robot::RobotState> run;
    if (spec.mapping.enabled)
    {
        mapper.emplace(spec.mapping);
        say("mapping on: a map is built from the sonars, placed by " +
            mapping::poseSourceName(spec.mapping.poses) +
            (calibrated ? " (the odometry while the mission runs, calibrated at its end)" : ""));
    }
    double poseErrorMax = 0, poseErrorSum = 0, poseErrorSq = 0;
    std::size_t poseErrors = 0;
    state = robot.update(dt);
    const auto truth = [&](const robot::RobotState& s)
    { return s.ground_truth ? *s.ground_truth : s.odometry; };

    // the simulated camera sees the world the robot is simulated in
    std::shared_ptr<const map::World> seen = r.world;
    if (spec.camera == "sim" && address.kind == connect::RobotAddress::Kind::Sim &&
        !address.map.empty())
    {
        core::Diagnostics ignored;  // the simulator said them already
        seen = std::make_shared<const map::World>(map::loadMapOrThrow(address.map, {}, ignored));
    }
    if (spec.camera == "sim" && !state.ground_truth)
    {
        say("the robot is not a simulator: the simulated camera renders from its odometry");
    }
    // (made before the loop, which drives the head, and gone after it)
    HeadCamera headCamera(spec, std::move(opened.head), seen, say);

    navigator::ControlLoop loop(
        robot, [&](const std::string& line) { say(line); }, spec.activity_params);
    loop.setHead(headCamera.head());
    setUpBehaviours(loop, spec);
    loop.exposeBehavioursToActivities();
    if (mapper)
    {
        auto frontiers = std::make_shared<FrontierFunctions>(state, *mapper, spec.mapping.poses);
        loop.activities().addFunction("mapping", "frontier",
                                      [frontiers](const std::vector<double>& args)
                                      { return frontiers->frontier(args); });
        loop.activities().addFunction("mapping", "give_up",
                                      [frontiers](const std::vector<double>& args)
                                      { return frontiers->giveUp(args); });
    }
    if (!spec.activity.empty())
    {
        loop.activities().load(spec.activity);
    }
    navigator::PlanNow planning(planner, planningGrid, spec.planner);
    navigator::NavigatorParams navParams = spec.navigator;
    navParams.goal_tolerance_m = spec.follow.goal_tolerance;
    navigator::Navigator nav(loop, planning, followSetup(spec, robot.info()), navParams);

    std::unique_ptr<rawlog::Recorder> recorder;
    if (!spec.rawlog.empty())
    {
        recorder = std::make_unique<rawlog::Recorder>(spec.rawlog);
    }
    evaluation::MeasureParams measureParams;
    measureParams.lateral_accel_mps2 = spec.follow.lateral_accel;
    measureParams.deceleration_mps2 = spec.follow.deceleration;
    evaluation::RunMeasures measures(opened.simulated_world
                                         ? opened.simulated_world
                                         : std::make_shared<const map::DistanceField>(raster),
                                     measureParams);
    const std::uint64_t collisionsBefore = state.collisions.value_or(0);
    std::uint64_t bumps = 0;
    r.ground_truth = state.ground_truth.has_value();
    const double t0 = state.time;
    follow::Failure failed;  // why the navigation failed, if it did
    follow::Failure lost;    // why the robot went away, if it did
    std::string ended;       // why the run ended before the time limit (a replay's end)
    int frozen = 0;          // cycles the robot's clock did not move
    const auto at = [&](double t) { return core::formatNumber(t - t0, 1) + " s"; };
    const auto legOf = [&](std::size_t goal) -> Leg&
    {
        while (r.legs.size() <= goal)
        {
            Leg leg;
            leg.goal = spec.goals[r.legs.size()];
            r.legs.push_back(leg);
        }
        return r.legs[goal];
    };
    if (!spec.goals.empty())
    {
        nav.navigate(spec.goals);
    }
    while (state.time - t0 < spec.time_limit_s)
    {
        const navigator::NavigatorStatus& status = nav.status();
        if (spec.goals.empty())
        {
            progress.report("mission", (state.time - t0) / spec.time_limit_s);
        }
        else
        {
            progress.report(
                "mission: goal " + std::to_string(std::min(status.goal + 1, spec.goals.size())) +
                    " of " + std::to_string(spec.goals.size()),
                static_cast<double>(status.goal) / static_cast<double>(spec.goals.size()));
        }
        if (progress.cancelled())
        {
            lost = {follow::FailureReason::Cancelled, "cancelled at " + at(state.time)};
            say(lost.message);
            break;
        }
        const double before = state.time;
        const navigator::Navigator::Step step = nav.step(dt);
        state = step.cycle.state;
        for (const navigator::NavEvent& e : step.events)
        {
            const std::string goal = "goal " + std::to_string(e.goal + 1) + ": ";
            switch (e.kind)
            {
                case navigator::NavEventKind::Planned:
                {
                    Leg& leg = legOf(e.goal);
                    leg.planned = e.plan->found();
                    leg.message = e.plan->message;
                    leg.curve = e.plan->smoothed_path;
                    leg.planned_length_mm = e.plan->smoothed_length * 1000;
                    if (leg.planned)
                    {
                        measures.startLeg(leg.curve);
                    }
                    break;
                }
                case navigator::NavEventKind::LegReached:
                {
                    Leg& leg = legOf(e.goal);
                    if (!leg.planned)  // reached where it stood
                    {
                        leg.planned = true;
                        leg.message = e.message;
                        say(goal + "already there");
                    }
                    else
                    {
                        say(e.message);
                    }
                    leg.reached = true;
                    leg.time_s = e.time - t0;
                    break;
                }
                case navigator::NavEventKind::Replanning:
                    ++legOf(e.goal).replans;
                    say(e.message);
                    break;
                case navigator::NavEventKind::Failed:
                    failed = nav.status().failure;
                    if (failed.reason == follow::FailureReason::FollowerGaveUp)
                    {
                        legOf(e.goal).message =
                            spec.follower + ": " + failed.message.substr(goal.size());
                    }
                    else if (failed.reason != follow::FailureReason::RobotLost)
                    {
                        legOf(e.goal).message = failed.message.substr(goal.size());
                    }
                    say(failed.message);
                    break;
                default:
                    break;
            }
        }
        if (state.ended)
        {
            ended = "the rawlog ended at " + at(state.time);
            say(ended);
            break;
        }
        // a robot whose clock stands still would never reach the time limit
        frozen = state.time > before ? 0 : frozen + 1;
        if (frozen * dt > kFrozenClock)
        {
            lost = {
                follow::FailureReason::RobotClockStopped,
                "the robot's clock stood still for " + core::formatNumber(kFrozenClock, 0) + " s"};
            say(lost.message);
            break;
        }
        if (state.connection != robot::ConnectionState::Connected)
        {
            lost = {follow::FailureReason::RobotLost,
                    "the robot's connection was " + robot::connectionStateName(state.connection) +
                        " at " + at(state.time)};
            say(lost.message);
            break;
        }
        if (failed)
        {
            break;
        }
        if (recorder)
        {
            recorder->record(state);
        }
        if (mapper)
        {
            if (const auto pose = mapping::poseOf(state, spec.mapping.poses))
            {
                mapper->addState(state, *pose);
            }
            if (calibrated)
            {
                run.push_back(state);
            }
        }
        headCamera.step(dt, state.time - t0, state.time, truth(state), recorder.get());
        for (const auto& e : robot.takeEvents())
        {
            if (e.kind == robot::RobotEventKind::Bumped)
            {
                ++bumps;
                r.contacts.push_back({e.time - t0, truth(state)});
            }
            say(core::formatNumber(std::max(0.0, e.time - t0), 1) + " s: " +
                robot::eventKindName(e.kind) + (e.message.empty() ? "" : ": " + e.message));
        }
        if (localized && state.ground_truth)
        {
            const double e = std::hypot(state.odometry.x - state.ground_truth->x,
                                        state.odometry.y - state.ground_truth->y);
            poseErrorMax = std::max(poseErrorMax, e);
            poseErrorSum += e;
            poseErrorSq += e * e;
            ++poseErrors;
        }
        if (localized && (r.estimated_trajectory.empty() ||
                          state.time - t0 >= r.estimated_trajectory.back().t + 0.1 - 1e-6))
        {
            r.estimated_trajectory.push_back({state.time - t0, state.odometry});
        }
        evaluation::RunSample sample;
        sample.t = state.time - t0;
        sample.truth = truth(state);
        sample.odometry = state.odometry;
        sample.commanded_speed = step.cycle.output.speed.value_or(0);
        sample.following = loop.following();
        sample.activity = &step.cycle.output.activity;
        sample.dt = dt;
        measures.add(sample);
        if (nav.status().state == navigator::NavState::Arrived && !spec.goals.empty())
        {
            break;
        }
    }
    loop.activities().closeAll();  // its finalizers run now, under the limits, their lines logged
    robot.stop();
    robot.update(dt);
    headCamera.finish(dt, r);

    if (mapper)
    {
        mapper->flush();
        BuiltMapReport built;
        if (calibrated)
        {
            mapper.emplace(spec.mapping);
            built.calibration = mapping::mapCalibrated(run, *mapper).calibration;
            say("mapping: the odometry measured its turns " +
                core::formatNumber((built.calibration->turn_scale - 1) * 100, 2) +
                " % too large, by its " + std::to_string(built.calibration->echoes) + " echoes");
        }
        built.grid = std::make_shared<const mrpt::maps::COccupancyGridMap2D>(mapper->finalMap());
        built.echoes = mapper->echoesInserted();
        if (built.echoes == 0)
        {
            say("mapping: no echo was placed (no " + mapping::poseSourceName(spec.mapping.poses) +
                " poses?): the built map is empty");
        }
        else if (address.kind == connect::RobotAddress::Kind::Sim)
        {
            // scored against the world as simulated, from where the robot started
            std::shared_ptr<const map::Raster> simulated = r.map;
            if (!address.map.empty())
            {
                core::Diagnostics ignored;  // the simulator said them already
                simulated = std::make_shared<const map::Raster>(
                    map::rasterize(map::loadMapOrThrow(address.map, {}, ignored), spec.raster));
            }
            try
            {
                built.score = mapping::scoreMap(*built.grid, *simulated, start->translation());
            }
            catch (const std::invalid_argument& e)
            {
                say(std::string("built map: not scored: ") + e.what());
            }
        }
        if (built.score)
        {
            say("built map: walls found " + core::formatNumber(built.score->wallShare() * 100, 1) +
                " %, free floor marked "
                "occupied " +
                core::formatNumber(built.score->falseShare() * 100, 1) + " %, floor explored " +
                core::formatNumber(built.score->exploredShare() * 100, 1) + " %");
        }
        r.built_map = std::move(built);
    }
    const std::size_t reached = nav.status().goal;
    r.time_s = state.time - t0;
    r.final_pose = truth(state);
    r.collisions = can.counts_collisions ? state.collisions.value_or(0) - collisionsBefore : bumps;
    const evaluation::Measurements m = measures.result(r.time_s, r.final_pose);
    r.path_length_mm = m.travelled_m * 1000;
    r.trajectory = m.trajectory;
    r.max_deviation_mm = m.max_deviation_m * 1000;
    r.mean_deviation_mm = m.mean_deviation_m * 1000;
    r.braking_events = m.braking_events;
    if (poseErrors > 0)
    {
        const auto n = static_cast<double>(poseErrors);
        r.pose_error = PoseErrorReport{poseErrorMax * 1000, poseErrorSum / n * 1000,
                                       std::sqrt(poseErrorSq / n) * 1000};
    }
    r.min_clearance_mm = m.min_clearance_m.value_or(0) * 1000;
    r.behaviours = m.behaviours;
    if (r.collisions > 0)
    {
        r.min_clearance_mm = 0;  // it touched (the grid's clearance is good to half a cell)
    }
    const std::string notReached = "goal " + std::to_string(reached + 1) + " not reached: ";
    if (lost)
    {
        r.failure = lost.reason;
        r.outcome = lost.message;
    }
    else if (spec.goals.empty())
    {
        r.done = r.collisions == 0;
        r.failure = r.done ? follow::FailureReason::None : follow::FailureReason::Collision;
        r.outcome = r.done ? (ended.empty() ? "" : ended + ": ") + "the behaviours ran " +
                                 core::formatNumber(r.time_s, 1) + " s without a collision"
                           : std::to_string(r.collisions) + " collision(s) in " +
                                 core::formatNumber(r.time_s, 1) + " s";
    }
    else
    {
        r.reached = reached == spec.goals.size();
        r.done = r.reached;
        if (r.reached)
        {
            r.outcome = "reached " + std::to_string(spec.goals.size()) + " goal(s) in " +
                        core::formatNumber(r.time_s, 1) + " s";
        }
        else if (failed)
        {
            r.failure = failed.reason;
            r.outcome = notReached + r.legs.back().message;
        }
        else if (!ended.empty())
        {
            r.failure = follow::FailureReason::LogEnded;
            r.outcome = notReached + ended;
        }
        else
        {
            r.failure = follow::FailureReason::TimeLimit;
            r.outcome = "goal " + std::to_string(reached + 1) + " not reached in the time limit (" +
                        core::formatNumber(spec.time_limit_s, 1) + " s)";
        }
    }
    say(r.outcome);
    return r;
}

}  // namespace marco::mission
