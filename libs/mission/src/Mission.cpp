// SPDX-License-Identifier: BSD-3-Clause
#include <marco/connect/RobotAddress.h>
#include <marco/core/TextParse.h>
#include <marco/follow/PurePursuit.h>
#include <marco/follow/ReactiveFollower.h>
#include <marco/follow/Trial.h>
#include <marco/map/MapLoader.h>
#include <marco/mission/Mission.h>
#include <marco/navigator/ControlLoop.h>
#include <marco/planner/CollisionMap.h>
#include <marco/planner/Planner.h>
#include <marco/rawlog/Rawlog.h>
#include <marco/rawlog/ReplayRobot.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/sim/Simulator.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/math/wrap2pi.h>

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
constexpr double kEngaged = 0.1;  //!< activity above this: the behaviour is doing something
constexpr double kSkip = 0.5;     //!< m of each leg before deviation counts (the start transient)
constexpr double kConnectTimeout = 10.0;   //!< s
constexpr double kTrajectoryPeriod = 0.1;  //!< s: the trajectory at 10 Hz, whatever the cycle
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

/** The robot body's clearance from the obstacles of a grid: the distance from the nearest
 *  obstacle cell to points 20 mm apart round the body's outline. */
class Clearance
{
public:
    explicit Clearance(const mrpt::maps::COccupancyGridMap2D& grid) : m_map(grid, 0.0)
    {
        using namespace robot::pioneer2dx;
        const double hw = kWidth / 2;
        const TPoint2D corners[] = {
            {kBodyFront, hw}, {kBodyRear, hw}, {kBodyRear, -hw}, {kBodyFront, -hw}};
        for (int c = 0; c < 4; ++c)
        {
            const TPoint2D a = corners[c], b = corners[(c + 1) % 4];
            const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.02)));
            for (int k = 0; k < n; ++k)
            {
                m_outline.push_back(a + (b - a) * (static_cast<double>(k) / n));
            }
        }
    }
    double at(const TPose2D& pose) const
    {
        const auto& f = m_map.frame();
        double best = 1e9;
        const double c = std::cos(pose.phi), s = std::sin(pose.phi);
        for (const auto& p : m_outline)
        {
            const TPoint2D w(pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y);
            const int i = static_cast<int>(std::floor(f.u(w.x))),
                      j = static_cast<int>(std::floor(f.v(w.y)));
            if (i < 0 || j < 0 || i >= f.nx || j >= f.ny)
            {
                return 0;  // off the grid: as good as touching its edge
            }
            best = std::min(best, std::max(0.0, (m_map.obstacleDistance(i, j) - 0.5) * f.res));
        }
        return best;
    }

private:
    planner::CollisionMap m_map;
    std::vector<TPoint2D> m_outline;
};

/** Tracks each behaviour's share of the mission. */
class BehaviourLog
{
public:
    void add(const behaviour::Engine::Output& out, double t, double dt)
    {
        for (const auto& [name, a] : out.activity)
        {
            auto& s = stats(name);
            s.active_s += dt;
            s.max_activity = std::max(s.max_activity, a);
            m_sum[name] += a * dt;
            auto& spell = m_open[name];
            if (a > kEngaged && !spell)
            {
                spell = t;
            }
            else if (a <= kEngaged && spell)
            {
                s.engaged.emplace_back(*spell, t);
                spell.reset();
            }
        }
    }
    std::vector<BehaviourStats> finish(double t)
    {
        for (auto& s : m_stats)
        {
            if (auto& spell = m_open[s.name])
            {
                s.engaged.emplace_back(*spell, t);
            }
            s.mean_activity = s.active_s > 0 ? m_sum[s.name] / s.active_s : 0;
        }
        return m_stats;
    }

private:
    BehaviourStats& stats(const std::string& name)
    {
        for (auto& s : m_stats)
        {
            if (s.name == name)
            {
                return s;
            }
        }
        BehaviourStats s;
        s.name = name;
        m_stats.push_back(s);
        return m_stats.back();
    }
    std::vector<BehaviourStats> m_stats;
    std::map<std::string, double> m_sum;
    std::map<std::string, std::optional<double>> m_open;
};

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

void applySettings(behaviour::Behaviour& b, const BehaviourSetting& s)
{
    if (s.priority)
    {
        b.priority = *s.priority;
    }
    if (s.timeout_ms)
    {
        b.timeout_ms = *s.timeout_ms;
    }
    for (const auto& [k, v] : s.parameters)
    {
        b.set(k, v);
    }
}

/** What the report says of the run, sample by sample (every control cycle). */
class Measures
{
public:
    Measures(const mrpt::maps::COccupancyGridMap2D& world, const MissionSpec& spec)
        : m_clearance(world), m_spec(spec)
    {
    }

    /** A new leg: deviation counts again after its first kSkip metres; braking along its curve. */
    void startLeg(const std::vector<TPoint2D>& curve)
    {
        m_curve = curve;
        m_legTravelled = 0;
        m_brakingBefore += m_braking ? m_braking->count() : 0;
        m_braking.emplace(curve, m_spec.follow.lateral_accel_mmps2 / 1000.0,
                          m_spec.follow.deceleration_mmps2 / 1000.0);
    }
    /** t: s since the start; here: the pose (ground truth when simulated); following: a leg's
     *  path is being followed. */
    void add(double t, const TPose2D& here, const behaviour::Engine::Output& output, bool following)
    {
        if (m_last)
        {
            const double step = std::hypot(here.x - m_last->x, here.y - m_last->y);
            m_travelled += step;
            m_legTravelled += step;
        }
        m_last = here;
        if (m_trajectory.empty() || t >= m_trajectory.back().t + kTrajectoryPeriod - 1e-6)
        {
            m_trajectory.push_back({t, here});
        }
        m_minClearance = std::min(m_minClearance, m_clearance.at(here));
        m_behaviours.add(output, t, m_spec.cycle_ms / 1000.0);
        if (following && m_braking)
        {
            if (m_legTravelled > kSkip)
            {
                const double d = follow::distanceToPath(m_curve, {here.x, here.y});
                m_maxDeviation = std::max(m_maxDeviation, d);
                m_deviationSum += d;
                ++m_deviationSamples;
            }
            m_braking->add(output.speed_mmps.value_or(0) / 1000.0, {here.x, here.y});
        }
    }
    void fill(MissionReport& r, double t)
    {
        r.path_length_mm = m_travelled * 1000;
        r.trajectory = std::move(m_trajectory);
        r.max_deviation_mm = m_maxDeviation * 1000;
        r.mean_deviation_mm = m_deviationSamples ? m_deviationSum / m_deviationSamples * 1000 : 0;
        r.braking_events = m_brakingBefore + (m_braking ? m_braking->count() : 0);
        r.min_clearance_mm = (m_last ? m_minClearance : m_clearance.at(r.final_pose)) * 1000;
        r.behaviours = m_behaviours.finish(t);
    }

private:
    Clearance m_clearance;
    const MissionSpec& m_spec;
    std::vector<TPoint2D> m_curve;
    std::optional<TPose2D> m_last;
    std::vector<TrajectorySample> m_trajectory;
    double m_travelled{0}, m_legTravelled{0}, m_minClearance{1e9};
    double m_maxDeviation{0}, m_deviationSum{0};
    int m_deviationSamples{0};
    std::optional<follow::PathBrakingCounter> m_braking;  //!< the current leg's
    int m_brakingBefore{0};                               //!< the earlier legs'
    BehaviourLog m_behaviours;
};

/** The mission's behaviours in the engine: the listed ones switched on, those with only a
 *  [behaviour.NAME] section there but off (for the activity to switch). */
void setUpBehaviours(behaviour::Engine& engine, const MissionSpec& spec, double now)
{
    for (const auto& [name, setting] : spec.behaviour_settings)
    {
        if (name != "follow_path")
        {
            engine.add(behaviour::makeBehaviour(name));
            applySettings(engine.get(name), setting);
        }
    }
    for (const auto& name : spec.behaviours)
    {
        if (!spec.behaviour_settings.count(name))
        {
            engine.add(behaviour::makeBehaviour(name));
        }
        engine.activate(name, now);
    }
}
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
    planner::Planner planner(std::make_shared<mrpt::maps::COccupancyGridMap2D>(raster.grid));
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
    std::unique_ptr<robot::Robot> robot;
    try
    {
        robot = connect::openRobot(address, options, &robotWarnings);
    }
    catch (const std::invalid_argument& e)  // a start pose the simulated robot does not fit at, ...
    {
        const char* key = spec.start ? "start" : "robot";
        throw core::InputError(spec.source, core::findIniLine(spec.source, "mission", key),
                               std::string("[mission] ") + key + ": " + e.what());
    }
    for (const auto& w : robotWarnings)
    {
        say(w.str());
    }
    auto* sim = dynamic_cast<sim::Simulator*>(robot.get());
    const double dt = spec.cycle_ms / 1000.0;

    // connect (a network robot), then start it where the mission says
    robot::RobotState state = robot->update(0);
    for (double waited = 0;
         state.connection != robot::ConnectionState::Connected && waited < kConnectTimeout;
         waited += dt)
    {
        state = robot->update(dt);
    }
    if (state.connection != robot::ConnectionState::Connected)
    {
        // not the mission's fault nor its input's: nothing ran, so there is nothing to report
        throw std::runtime_error("could not connect to the robot at " + spec.robot + " (" +
                                 robot::connectionStateName(state.connection) + ")");
    }
    robot->enableMotors(true);
    robot->enableSonars(true);
    if (!sim && address.kind != connect::RobotAddress::Kind::Rawlog)
    {
        // a simulator over the network (marco-sim, MobileSim) is put where the mission starts
        // and measured on its true pose, as in-process; a real robot's poses are its odometry
        if (robot->placeAt(*start))
        {
            if (!awaitPlacement(*robot, *start, dt).ground_truth)
            {
                const char* key = spec.start ? "start" : "robot";
                throw core::InputError(
                    spec.source, core::findIniLine(spec.source, "mission", key),
                    std::string("[mission] ") + key + ": the simulator at " + spec.robot +
                        " did not put the robot at the start (its body does not fit there?)");
            }
        }
        else
        {
            say("the robot is not a simulator: poses and measures are its odometry");
        }
        robot->resetOdometry(*start);  // the odometric frame is the map's, from here on
    }
    state = robot->update(dt);

    navigator::ControlLoop loop(
        *robot, [&](const std::string& line) { say(line); }, spec.activity_params);
    setUpBehaviours(loop.engine(), spec, state.time);
    loop.exposeBehavioursToActivities();
    if (!spec.activity.empty())
    {
        loop.activities().load(spec.activity);
    }

    std::unique_ptr<rawlog::Recorder> recorder;
    if (!spec.rawlog.empty())
    {
        recorder = std::make_unique<rawlog::Recorder>(spec.rawlog);
    }
    Measures measures(sim ? sim->grid() : raster.grid, spec);
    const std::uint64_t collisionsBefore = sim ? sim->collisions() : 0;
    std::uint64_t bumps = 0;
    const auto truth = [&](const robot::RobotState& s)
    { return s.ground_truth ? *s.ground_truth : s.odometry; };
    r.ground_truth = state.ground_truth.has_value();
    const double t0 = state.time;
    std::size_t next = 0;  // the goal being driven to
    bool failed = false;
    std::string lost;   // why the robot went away, if it did
    std::string ended;  // why the run ended before the time limit (a replay's end)
    int frozen = 0;     // cycles the robot's clock did not move
    auto* replay = dynamic_cast<rawlog::ReplayRobot*>(robot.get());
    const int followPriority = spec.behaviour_settings.count("follow_path") &&
                                       spec.behaviour_settings.at("follow_path").priority
                                   ? *spec.behaviour_settings.at("follow_path").priority
                                   : 2;
    bool legOpen = false;  // the current goal is planned and being followed
    while (state.time - t0 < spec.time_limit_s)
    {
        if (spec.goals.empty())
        {
            progress.report("mission", (state.time - t0) / spec.time_limit_s);
        }
        else
        {
            progress.report("mission: goal " +
                                std::to_string(std::min(next + 1, spec.goals.size())) + " of " +
                                std::to_string(spec.goals.size()),
                            static_cast<double>(next) / static_cast<double>(spec.goals.size()));
        }
        if (progress.cancelled())
        {
            lost = "cancelled at " + core::formatNumber(state.time - t0, 1) + " s";
            say(lost);
            break;
        }
        if (legOpen && loop.pathDone())
        {
            r.legs.back().reached = true;
            r.legs.back().time_s = state.time - t0;
            say("reached goal " + std::to_string(next + 1) + " at " +
                core::formatNumber(state.time - t0, 1) + " s");
            loop.cancelPath();
            legOpen = false;
            ++next;
        }
        if (!legOpen && next < spec.goals.size())
        {
            Leg leg;
            leg.goal = spec.goals[next];
            if ((leg.goal - TPoint2D(state.odometry.x, state.odometry.y)).norm() <=
                spec.follow.goal_tolerance_mm / 1000.0)
            {
                leg.planned = leg.reached = true;  // already there
                leg.message = "already at the goal";
                leg.time_s = state.time - t0;
                r.legs.push_back(leg);
                say("goal " + std::to_string(next + 1) + ": already there");
                ++next;
                continue;
            }
            const planner::PlanResult plan =
                planner.plan({state.odometry.x, state.odometry.y}, leg.goal, spec.planner);
            leg.planned = plan.found();
            leg.message = plan.message;
            leg.curve = plan.smoothed_path;
            leg.planned_length_mm = plan.smoothed_length * 1000;
            r.legs.push_back(leg);
            try
            {
                if (!plan.found())
                {
                    throw std::runtime_error(plan.message);
                }
                loop.followPath(makeFollower(spec, plan, robot->info()), spec.speed_mmps,
                                followPriority);
                if (spec.behaviour_settings.count("follow_path"))
                {
                    applySettings(loop.engine().get("follow_path"),
                                  spec.behaviour_settings.at("follow_path"));
                }
                measures.startLeg(leg.curve);
            }
            catch (const std::exception& e)  // no path, or a follower that cannot start on it
            {
                r.legs.back().message = e.what();
                say("goal " + std::to_string(next + 1) + ": " + e.what());
                failed = true;
                break;
            }
            legOpen = true;
        }
        if (next == spec.goals.size() && !spec.goals.empty())
        {
            break;
        }
        if (loop.path() && !loop.path()->failure().empty())
        {
            r.legs.back().message = spec.follower + ": " + loop.path()->failure();
            say("goal " + std::to_string(next + 1) + ": " + r.legs.back().message);
            loop.cancelPath();
            failed = true;
            break;
        }
        const double before = state.time;
        const auto cycle = loop.step(dt);
        state = cycle.state;
        if (replay && replay->finished())
        {
            ended = "the rawlog ended at " + core::formatNumber(state.time - t0, 1) + " s";
            say(ended);
            break;
        }
        // a robot whose clock stands still would never reach the time limit
        frozen = state.time > before ? 0 : frozen + 1;
        if (frozen * dt > kFrozenClock)
        {
            lost =
                "the robot's clock stood still for " + core::formatNumber(kFrozenClock, 0) + " s";
            say(lost);
            break;
        }
        if (state.connection != robot::ConnectionState::Connected)
        {
            lost = "the robot's connection was " + robot::connectionStateName(state.connection) +
                   " at " + core::formatNumber(state.time - t0, 1) + " s";
            say(lost);
            break;
        }
        if (recorder)
        {
            recorder->record(state);
        }
        for (const auto& e : robot->takeEvents())
        {
            if (e.kind == robot::RobotEventKind::Bumped)
            {
                ++bumps;
                r.contacts.push_back({e.time - t0, truth(state)});
            }
            say(core::formatNumber(std::max(0.0, e.time - t0), 1) + " s: " +
                robot::eventKindName(e.kind) + (e.message.empty() ? "" : ": " + e.message));
        }
        measures.add(state.time - t0, truth(state), cycle.output, loop.following());
    }
    if (legOpen && loop.pathDone())
    {
        r.legs.back().reached = true;
        r.legs.back().time_s = state.time - t0;
        ++next;
    }
    loop.activities().closeAll();  // its finalizers run now, under the limits, their lines logged
    robot->stop();
    robot->update(dt);

    r.time_s = state.time - t0;
    r.final_pose = truth(state);
    r.collisions = sim ? sim->collisions() - collisionsBefore : bumps;
    measures.fill(r, r.time_s);
    if (r.collisions > 0)
    {
        r.min_clearance_mm = 0;  // it touched (the grid's clearance is good to half a cell)
    }
    if (!lost.empty())
    {
        r.outcome = lost;
    }
    else if (spec.goals.empty())
    {
        r.done = r.collisions == 0;
        r.outcome = r.done ? (ended.empty() ? "" : ended + ": ") + "the behaviours ran " +
                                 core::formatNumber(r.time_s, 1) + " s without a collision"
                           : std::to_string(r.collisions) + " collision(s) in " +
                                 core::formatNumber(r.time_s, 1) + " s";
    }
    else
    {
        r.reached = next == spec.goals.size();
        r.done = r.reached;
        r.outcome =
            r.reached ? "reached " + std::to_string(spec.goals.size()) + " goal(s) in " +
                            core::formatNumber(r.time_s, 1) + " s"
            : failed ? "goal " + std::to_string(next + 1) + " not reached: " + r.legs.back().message
            : !ended.empty()
                ? "goal " + std::to_string(next + 1) + " not reached: " + ended
                : "goal " + std::to_string(next + 1) + " not reached in the time limit (" +
                      core::formatNumber(spec.time_limit_s, 1) + " s)";
    }
    say(r.outcome);
    return r;
}

}  // namespace marco::mission
