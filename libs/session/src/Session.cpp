// SPDX-License-Identifier: BSD-3-Clause
#include <marco/camera/SimCamera.h>
#include <marco/camera/SourceAddress.h>
#include <marco/core/Params.h>
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/follow/PurePursuit.h>
#include <marco/localize/LocalizedRobot.h>
#include <marco/map/MapLoader.h>
#include <marco/pacing/ThreadPriority.h>
#include <marco/rawlog/Rawlog.h>
#include <marco/rawlog/ReplayRobot.h>
#include <marco/session/PlanningWorker.h>
#include <marco/session/Session.h>
#include <mrpt/core/format.h>

#include <array>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <future>
#include <map>
#include <stdexcept>
#include <utility>

namespace marco::session
{
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
// the fastest the hand drives, turns and moves the head
constexpr double kMaxDriveSpeed = 1.2;  //!< m/s
constexpr double kMaxTurnSpeed = 2.1;   //!< rad/s
constexpr double kMaxHeadSpeed = 2.62;  //!< rad/s (150 deg/s)

/** A command's speed: a magnitude from 0 to max, or fallback when not given. */
double commandSpeed(const char* what, const std::optional<double>& speed, double fallback,
                    double max, const char* unit)
{
    if (!speed)
    {
        return fallback;
    }
    if (!(*speed >= 0 && *speed <= max))
    {
        throw std::invalid_argument(
            mrpt::format("%s: the speed %g %s is not from 0 to %g %s (the direction gives the "
                         "sign)",
                         what, *speed, unit, max, unit));
    }
    return *speed;
}
}  // namespace

void SessionParams::validate() const
{
    using core::requireParam;
    requireParam(rate_hz >= 1 && rate_hz <= 50, "rate_hz", "1 to 50 cycles a second");
    requireParam(speed >= 0 && std::isfinite(speed), "speed", "0 (unpaced) or more");
    requireParam(drive_speed > 0 && drive_speed <= kMaxDriveSpeed, "drive_speed",
                 "above 0 to 1.2 m/s");
    requireParam(turn_speed > 0 && turn_speed <= kMaxTurnSpeed, "turn_speed",
                 "above 0 to 2.1 rad/s");
    requireParam(pan_speed > 0 && pan_speed <= kMaxHeadSpeed, "pan_speed", "above 0 to 2.62 rad/s");
    requireParam(tilt_speed > 0 && tilt_speed <= kMaxHeadSpeed, "tilt_speed",
                 "above 0 to 2.62 rad/s");
    requireParam(trail_points >= 2, "trail_points", "2 or more");
    requireParam(message_lines >= 1, "message_lines", "1 or more");
    requireParam(event_queue >= 1, "event_queue", "1 or more");
    requireParam(particles_shown >= 1, "particles_shown", "1 or more");
    localization.validate();
    navigator.validate();
    follow.validate();
    heads.unit.validate();
    camera.head.validate();
    camera.camera.validate();
    camera.scene.validate();
}

// ---- events ----
std::vector<SessionEvent> EventQueue::take()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    std::vector<SessionEvent> out(std::make_move_iterator(m_events.begin()),
                                  std::make_move_iterator(m_events.end()));
    m_events.clear();
    return out;
}

std::uint64_t EventQueue::dropped() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_dropped;
}

void EventQueue::push(const SessionEvent& e)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_events.size() == m_capacity)
    {
        m_events.pop_front();
        ++m_dropped;
    }
    m_events.push_back(e);
}

namespace
{
/** What the user set of a behaviour, kept across robots (a reconnection rebuilds the loop). */
struct BehaviourSetting
{
    bool on{false};
    std::optional<int> priority;
    std::map<std::string, double> parameters;
};

constexpr double kTrailSpacing = 0.05;  //!< m between the trail's poses
}  // namespace

struct Session::Impl
{
    explicit Impl(SessionParams p)
        : params((p.validate(), std::move(p))),
          runner(
              runnerParams(params), [this] { return now(); },
              [this](double deadline, pacing::StopSignal& stop) { waitForCycle(deadline, stop); }),
          planning(params.planner),
          driveSpeed(params.drive_speed),
          turnSpeed(params.turn_speed),
          published(std::make_shared<const Snapshot>())
    {
        if (params.keep_timings > 0)
        {
            runner.keepTimings(true, params.keep_timings);
        }
    }

    static pacing::RunnerParams runnerParams(const SessionParams& p)
    {
        pacing::RunnerParams r;
        r.period_s = 1.0 / p.rate_hz;
        r.speed = p.stepped ? 1.0 : p.speed;  // (stepped: on its own clock, see now())
        r.overrun = pacing::Overrun::Skip;    // a late cycle is not made up: it is simply late
        return r;
    }
    double period() const { return 1.0 / params.rate_hz; }

    // ---- reporting ----
    void fanOut(const SessionEvent& e)
    {
        std::lock_guard<std::mutex> lock(listenersMutex);
        for (auto it = listeners.begin(); it != listeners.end();)
        {
            if (auto q = it->lock())
            {
                q->push(e);
                ++it;
            }
            else
            {
                it = listeners.erase(it);
            }
        }
    }
    /** Into the snapshot's list of messages (the latest message_lines of them). */
    void keep(const std::string& text)
    {
        messages.push_back(text);
        while (messages.size() > params.message_lines)
        {
            messages.pop_front();
        }
        ++messagesTotal;
        messagesChanged = true;
    }
    /** Kept, and told to every listener. */
    void message(const std::string& text)
    {
        keep(text);
        SessionEvent e;
        e.kind = SessionEvent::Kind::Message;
        e.time = robot ? robot->state().time : 0;
        e.text = text;
        fanOut(e);
    }

    // ---- the robot and what stands on it ----
    void attach(std::shared_ptr<robot::Robot> r, const std::string& name)
    {
        detach();
        robot = std::move(r);
        robotName = name;
        lastConnection = robot->state().connection;
        // what steers reads the robot through the localiser, which stands off until started
        localized = std::make_unique<localize::LocalizedRobot>(*robot);
        loop = std::make_unique<navigator::ControlLoop>(
            *localized, [this](const std::string& l) { message(l); }, params.activities,
            params.control);
        loop->setHead(head.get());
        for (const auto& b : behaviour::behaviourNames())
        {
            loop->addBehaviour(behaviour::makeBehaviour(b));
            const auto s = settings.find(b);
            if (s == settings.end())
            {
                continue;
            }
            if (s->second.priority)
            {
                loop->setPriority(b, *s->second.priority);
            }
            for (const auto& [k, v] : s->second.parameters)
            {
                loop->setParameter(b, k, v);
            }
            if (s->second.on)
            {
                loop->activate(b);
            }
        }
        loop->exposeBehavioursToActivities();
        navigator::FollowSetup f;
        f.make = [follow = params.follow](const planner::PlanResult& plan)
        { return std::make_unique<follow::PurePursuit>(plan.smoothed_path, follow); };
        f.cruise = params.follow.speed;
        nav = std::make_unique<navigator::Navigator>(*loop, planning, f, params.navigator);
        robot->enableMotors(true);
        robot->enableSonars(true);
        // a robot on a link starts counting its odometry where it was switched on: it stands
        // where a simulator says it truly is (marco-sim's SIMSTAT: robot k of a fleet stands
        // beside the start), else at the map's start pose, as the thesis placed it
        alignOdometry = !robot->capabilities().clock_stepped && mapWorld;
        trail = std::make_shared<std::vector<TPose2D>>();
        message("connected to " + name);
        if (params.localization.enabled && mapRaster && localize::hasLandmarks(*mapRaster))
        {
            startLocalizing(robot->state().odometry);
        }
    }
    void detach()
    {
        if (headCameWithRobot)
        {
            detachHead();
        }
        if (!robot)
        {
            return;
        }
        nav.reset();
        if (loop)
        {
            loop->activities().closeAll();
        }
        loop.reset();
        localized.reset();
        particlesView.reset();
        recorder.reset();
        robot->stop();
        robot->update(0);
        robot.reset();
        path.reset();
        message("disconnected from " + robotName);
        robotName.clear();
    }
    // ---- the head ----
    void attachHead(std::shared_ptr<robot::PanTilt> h, const std::string& name,
                    bool with_robot = false)
    {
        detachHead();
        head = std::move(h);
        headName = name;
        headCameWithRobot = with_robot;
        lastHeadConnection = head->state().connection;
        lastHeadError = head->state().error;
        if (loop)
        {
            loop->setHead(head.get());
        }
        message("head: " + name);
    }
    void detachHead()
    {
        if (!head)
        {
            return;
        }
        head->halt();
        head->update(period());  // (a unit's driver sends the halt in its update)
        if (loop)
        {
            loop->setHead(nullptr);
        }
        head.reset();
        headKeySince = {};
        message("head detached: " + std::exchange(headName, {}));
    }
    robot::PanTilt& needHead(const char* what)
    {
        if (!head)
        {
            throw std::invalid_argument(std::string(what) + ": there is no head");
        }
        return *head;
    }
    double headSpeed(robot::Axis a) const
    {
        return a == robot::Axis::Pan ? params.pan_speed : params.tilt_speed;
    }
    /** Session time, s: cycles times the period (for the head keys' timeout). */
    double sessionTime() const { return static_cast<double>(cycleCount) * period(); }
    /** Time passes for the head; a key not repeated within the hold timeout lets go. */
    void stepHead(Snapshot& snap)
    {
        for (const robot::Axis a : {robot::Axis::Pan, robot::Axis::Tilt})
        {
            auto& since = headKeySince[static_cast<int>(a)];
            if (since && params.control.hold_timeout_s > 0 &&
                sessionTime() - *since > params.control.hold_timeout_s)
            {
                head->setVelocity(a, 0);
                since.reset();
            }
        }
        head->update(period());
        HeadView v;
        v.name = headName;
        v.state = head->state();
        v.limits = head->limits();
        if (v.state.error != lastHeadError && !v.state.error.empty())
        {
            message("head: " + v.state.error);
        }
        lastHeadError = v.state.error;
        if (v.state.connection != lastHeadConnection)
        {
            message("the head's connection is " + robot::connectionStateName(v.state.connection));
            lastHeadConnection = v.state.connection;
        }
        if (recorder && robot)
        {
            recorder->recordHead(v.state, robot->state().time);
        }
        snap.head = v;
    }

    navigator::ControlLoop& needLoop(const char* what)
    {
        if (!loop)
        {
            throw std::invalid_argument(std::string(what) + ": no robot is connected");
        }
        return *loop;
    }

    // ---- commands ----
    void carryOut(Command& c)
    {
        std::visit([this](auto& cmd) { carryOut(cmd); }, c);
    }
    /** Work longer than a cycle, on a thread of its own: the task returns what to do with its
     *  result on the loop's thread. The loop goes on meanwhile, and the commands posted after
     *  it wait for it (see cycle()). The task sees copies only, never the session. */
    void startPending(std::string failure, bool opens_robot,
                      std::function<std::function<void()>()> task)
    {
        pending = Pending{std::move(failure), opens_robot,
                          std::async(std::launch::async,
                                     [task = std::move(task)]
                                     {
                                         pacing::lowerThisThreadPriority();  // below the loop
                                         return task();
                                     })};
    }
    /** Opens the robot (a simulator rasterises its world, a replay reads its log); with no
     *  map loaded, a blank one is made to plan on (and to simulate). */
    void carryOut(command::Connect& c)
    {
        connect::OpenOptions o = params.open;
        if (o.map.empty())
        {
            o.map = mapPath;
        }
        if (!o.world)
        {
            o.world = mapWorld;  // (a bare sim simulates the map loaded, not read again)
        }
        const connect::RobotAddress address = connect::parseRobotAddress(c.address);
        startPending(
            "could not connect to " + c.address + ": ", true,
            [this, address, o, blank = !mapWorld, name = c.address, raster = params.raster,
             budget = params.planner.planner]() mutable -> std::function<void()>
            {
                std::pair<std::shared_ptr<const map::World>, std::shared_ptr<const map::Raster>>
                    blankOne;
                if (blank)
                {
                    blankOne = blankMap(raster.blank_size, raster, budget);
                    o.world = o.world ? o.world : blankOne.first;
                }
                core::Diagnostics warnings;
                auto opened = std::make_shared<connect::OpenedRobot>(
                    connect::openRobot(address, o, &warnings));
                return [this, opened, warnings, name, blankOne = std::move(blankOne)]() mutable
                {
                    for (const auto& w : warnings)
                    {
                        message(w.str());
                    }
                    if (blankOne.first && !mapWorld)
                    {
                        installMap(std::move(blankOne.first), std::move(blankOne.second), "blank");
                    }
                    attach(std::shared_ptr<robot::Robot>(std::move(opened->robot)), name);
                    if (opened->head && !head)  // (a head connected on its own stays)
                    {
                        attachHead(std::move(opened->head), name + " head", true);
                    }
                };
            });
    }
    void carryOut(command::AttachHead& c)
    {
        if (!c.head)
        {
            throw std::invalid_argument("attach head: no head");
        }
        attachHead(std::move(c.head), c.name.empty() ? "a head" : c.name);
    }
    void carryOut(command::ConnectHead& c)
    {
        const connect::HeadAddress address = connect::parseHeadAddress(c.address);
        attachHead(connect::openHead(address, params.heads), c.address);
    }
    void carryOut(command::DisconnectHead&)
    {
        if (!head)
        {
            throw std::invalid_argument("disconnect head: there is no head");
        }
        detachHead();
    }
    void carryOut(command::ConnectCamera& c)
    {
        const double fps = c.fps.value_or(params.camera.camera.fps);
        camera::validateFps(fps);
        const camera::SourceAddress address = camera::parseSourceAddress(c.source);
        camera::SourceOptions o;
        o.camera = params.camera.camera;
        o.head = params.camera.head;
        o.scene = params.camera.scene;
        o.world = mapWorld;
        if (address.kind == camera::SourceKind::Sim && !mapWorld)
        {
            throw std::invalid_argument("camera sim: load a map first (it draws the map)");
        }
        auto source = camera::makeSource(address, o);
        if (auto* simulated = dynamic_cast<camera::SimCamera*>(source.get()))
        {
            // asked on the grabbing thread: the pose the loop last published
            simulated->setPoseSource([shared = cameraPose](double) { return shared->get(); });
        }
        detachCamera();
        grabber = std::make_unique<camera::FrameGrabber>(
            std::move(source), fps,
            c.segmented ? std::optional(params.camera.camera.segmentation) : std::nullopt);
        grabber->start();
        cameraSource = c.source;
        message("camera: " + c.source);
    }
    void carryOut(command::DisconnectCamera&)
    {
        if (!grabber)
        {
            throw std::invalid_argument("disconnect camera: there is no camera");
        }
        detachCamera();
    }
    void detachCamera()
    {
        if (!grabber)
        {
            return;
        }
        grabber.reset();  // (stops its thread, closes the source on it)
        lastRecordedFrame.reset();
        message("camera stopped: " + std::exchange(cameraSource, {}));
    }
    /** Where the simulated camera looks from, for its thread; and the camera this cycle. */
    void stepCamera(Snapshot& snap)
    {
        camera::HeadPose pose;
        if (robot)
        {
            const robot::RobotState& s = snap.robot;
            pose.robot = s.ground_truth.value_or(s.odometry);
        }
        if (snap.head)
        {
            pose.pan = snap.head->state.pan.position;
            pose.tilt = snap.head->state.tilt.position;
        }
        cameraPose->set(pose);
        if (!grabber)
        {
            return;
        }
        CameraView v;
        v.source = cameraSource;
        v.latest = grabber->latest();
        v.stats = grabber->stats();
        v.fps = grabber->fps();
        if (recorder && robot && v.latest && v.latest != lastRecordedFrame)
        {
            lastRecordedFrame = v.latest;
            recorder->recordImage(mrpt::img::CImage(v.latest->frame.image, mrpt::img::SHALLOW_COPY),
                                  params.camera.head.cameraOnRobot(pose.pan, pose.tilt),
                                  params.camera.camera.intrinsics().asTCamera(),
                                  robot->state().time);
        }
        snap.camera = std::move(v);
    }
    void carryOut(command::DriveHead& c)
    {
        auto& h = needHead("head key");
        auto& since = headKeySince[static_cast<int>(c.axis)];
        if (c.direction == 0)
        {
            h.setVelocity(c.axis, 0);
            since.reset();
            return;
        }
        const double speed =
            commandSpeed("head key", c.speed, headSpeed(c.axis), kMaxHeadSpeed, "rad/s");
        h.setVelocity(c.axis, (c.direction > 0 ? 1.0 : -1.0) * speed);
        since = sessionTime();
    }
    void carryOut(command::PointHead& c)
    {
        auto& h = needHead("point head");
        if (!std::isfinite(c.pan) || !std::isfinite(c.tilt))
        {
            throw std::invalid_argument("point head: the angles must be numbers");
        }
        headKeySince = {};
        for (const auto& [axis, angle] :
             {std::pair{robot::Axis::Pan, c.pan}, std::pair{robot::Axis::Tilt, c.tilt}})
        {
            robot::HeadResult r = h.setSpeed(axis, headSpeed(axis));
            if (r.ok())
            {
                r = h.moveTo(axis, angle);
            }
            if (!r.ok())
            {
                throw std::invalid_argument("point head: " + r.refusal);
            }
        }
    }
    /** Loads and rasterises a map (a large building takes a good part of a second). */
    void carryOut(command::LoadMap& c)
    {
        startPending("", false,
                     [this, path = c.path, raster = params.raster,
                      budget = params.planner.planner]() -> std::function<void()>
                     {
                         core::Diagnostics warnings;
                         auto world = std::make_shared<const map::World>(
                             map::loadMapOrThrow(path, {}, warnings));
                         auto cells = prepareMap(*world, raster, budget);
                         return [this, path, cells = std::move(cells), world = std::move(world),
                                 warnings]() mutable
                         {
                             for (const auto& w : warnings)
                             {
                                 message(w.str());
                             }
                             installMap(std::move(world), std::move(cells), path);
                         };
                     });
    }
    void carryOut(command::NewBlankMap& c)
    {
        if (!(c.side > 0.1 && c.side <= 1000))
        {
            throw std::invalid_argument(
                "new blank map: the side must be above 0.1 m, at most "
                "1000 m");
        }
        startPending("", false,
                     [this, side = c.side, raster = params.raster,
                      budget = params.planner.planner]() -> std::function<void()>
                     {
                         auto blank = blankMap(side, raster, budget);
                         return [this, blank = std::move(blank)]() mutable
                         { installMap(std::move(blank.first), std::move(blank.second), "blank"); };
                     });
    }
    void carryOut(command::CloseMap&)
    {
        if (!mapWorld)
        {
            throw std::invalid_argument("close map: there is no map");
        }
        installMap(nullptr, nullptr, "");
    }
    /** A world with nothing on it, rasterised as a square of side m. */
    static std::pair<std::shared_ptr<const map::World>, std::shared_ptr<const map::Raster>>
    blankMap(double side, map::RasterParams raster, const planner::PreparationParams& budget)
    {
        auto world = std::make_shared<map::World>();
        world->source = "blank";
        raster.blank_size = side;
        auto cells = prepareMap(*world, raster, budget);
        return {std::move(world), std::move(cells)};
    }
    /** The map's cells, once the planner's memory budget allows them. */
    static std::shared_ptr<const map::Raster> prepareMap(const map::World& world,
                                                         const map::RasterParams& raster,
                                                         const planner::PreparationParams& budget)
    {
        const map::CellFrame cells = map::rasterFrame(world, raster);
        planner::requireWithinBudget(cells.nx, cells.ny, cells.res, budget);
        return std::make_shared<const map::Raster>(map::rasterize(world, raster));
    }
    /** The map planned on and shown from now on (none: null world). Whatever was planned on
     *  the map before goes. */
    void installMap(std::shared_ptr<const map::World> world,
                    std::shared_ptr<const map::Raster> cells, const std::string& source)
    {
        if (nav)
        {
            nav->cancel();
        }
        // (the grid lives as long as its raster does)
        planning.setMap(
            cells ? std::shared_ptr<const mrpt::maps::COccupancyGridMap2D>(cells, &cells->grid)
                  : nullptr);
        if (localized && localized->localizing())
        {
            localized->stopLocalizing();
            particlesView.reset();
            message("localisation stopped: the map changed");
        }
        mapWorld = std::move(world);
        mapRaster = std::move(cells);
        preview = false;
        this->path.reset();
        lastPlan.reset();
        plannedGoal.reset();
        mapPath = source;
        message(mapWorld ? "map " + source : "map closed");
    }
    void carryOut(command::SetPlannerParams& c)
    {
        planning.setParams(c.params);  // (throws core::ParamError naming the field)
        params.planner = c.params;
        message("planner settings applied");
    }
    void carryOut(command::SetHeadSpeeds& c)
    {
        SessionParams checked = params;
        checked.pan_speed = c.pan;
        checked.tilt_speed = c.tilt;
        checked.validate();
        params.pan_speed = c.pan;
        params.tilt_speed = c.tilt;
    }
    /** The pending work, once done: its result applied (or its failure said), and the commands
     *  that waited for it carried out. */
    void finishPending()
    {
        if (!pending)
        {
            return;
        }
        // unpaced (tests, batch runs) the loop waits for it: spinning would gain nothing, and
        // the commands after it keep their place in the robot's time
        if (!params.stepped && params.speed > 0 &&
            pending->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
        {
            return;
        }
        Pending done = std::move(*pending);
        pending.reset();
        try
        {
            done.result.get()();
        }
        catch (const std::exception& e)  // a map that does not load, a bad start pose, ...
        {
            message(done.failure + e.what());
        }
    }
    void carryOut(command::Attach& c)
    {
        if (!c.robot)
        {
            throw std::invalid_argument("attach: no robot");
        }
        attach(std::move(c.robot), c.name.empty() ? "a robot" : c.name);
    }
    void carryOut(command::Disconnect&)
    {
        if (pending && pending->opens_robot)
        {
            pending->result.wait();  // (a robot being opened is closed as soon as it is)
            pending.reset();
        }
        detach();
    }
    void carryOut(command::Drive& c)
    {
        auto& l = needLoop("drive");
        if (c.direction == 0)
        {
            l.release(c.channel);
            return;
        }
        const bool translation = c.channel == navigator::Channel::Translation;
        const double speed = translation
                                 ? commandSpeed("drive", c.speed, driveSpeed, kMaxDriveSpeed, "m/s")
                                 : commandSpeed("turn", c.speed, turnSpeed, kMaxTurnSpeed, "rad/s");
        l.hold(c.channel, (c.direction > 0 ? 1.0 : -1.0) * speed);
    }
    void carryOut(command::SetDriveSpeeds& c)
    {
        SessionParams checked = params;
        checked.drive_speed = c.drive;
        checked.turn_speed = c.turn;
        checked.validate();
        driveSpeed = c.drive;
        turnSpeed = c.turn;
    }
    void carryOut(command::SwitchBehaviour& c)
    {
        (void)behaviour::makeBehaviour(c.name);  // (throws naming the known ones)
        if (loop)
        {
            c.on ? loop->activate(c.name) : loop->deactivate(c.name);
        }
        settings[c.name].on = c.on;
        message(c.name + (c.on ? " on" : " off"));
    }
    void carryOut(command::SetBehaviourParameter& c)
    {
        behaviour::makeBehaviour(c.name)->set(c.parameter, c.value);  // (throws naming the range)
        if (loop)
        {
            loop->setParameter(c.name, c.parameter, c.value);
        }
        settings[c.name].parameters[c.parameter] = c.value;
    }
    void carryOut(command::SetBehaviourPriority& c)
    {
        if (loop)
        {
            loop->setPriority(c.name, c.priority);
        }
        else if (c.priority < 0 || c.priority > 9)
        {
            throw std::invalid_argument(c.name + ".priority: a whole number 0 to 9");
        }
        settings[c.name].priority = c.priority;
    }
    void carryOut(command::LoadActivity& c)
    {
        const std::string name = needLoop("load activity").activities().load(c.path);
        message("activity " + name + " started");
    }
    void carryOut(command::ControlActivity& c)
    {
        auto& a = needLoop("activity").activities();
        const bool done = c.action == command::ActivityAction::Pause    ? a.pause(c.name)
                          : c.action == command::ActivityAction::Resume ? a.resume(c.name)
                                                                        : a.remove(c.name);
        if (!done)
        {
            throw std::invalid_argument("no activity called '" + c.name + "' to " +
                                        (c.action == command::ActivityAction::Pause    ? "pause"
                                         : c.action == command::ActivityAction::Resume ? "resume"
                                                                                       : "remove"));
        }
    }
    void carryOut(command::PlanTo& c)
    {
        needLoop("plan");
        nav->cancel();
        const TPose2D here = localized->state().odometry;  // (the estimate, when localising)
        planning.request({TPoint2D(here.x, here.y), c.goal, {}, c.seed});
        preview = true;
        plannedGoal = c.goal;
    }
    void carryOut(command::Follow&)
    {
        if (!plannedGoal)
        {
            throw std::invalid_argument("follow: plan a path first");
        }
        needLoop("follow");
        preview = false;
        nav->navigate({*plannedGoal});
    }
    void carryOut(command::NavigateTo& c)
    {
        needLoop("navigate");
        preview = false;
        nav->navigate(c.goals);
    }
    void carryOut(command::CancelNavigation&)
    {
        preview = false;
        planning.cancel();
        if (nav)
        {
            nav->cancel();
        }
    }
    void carryOut(command::PauseNavigation&)
    {
        needLoop("pause");
        nav->pause();
    }
    void carryOut(command::ResumeNavigation&)
    {
        needLoop("resume");
        nav->resume();
    }
    void carryOut(command::StartRecording& c)
    {
        needLoop("record");
        rawlog::RecorderParams p;
        p.sonar_max_range = robot->info().sonar_max_range;
        p.sonar_cone = robot->info().sonar_cone;
        recorder = std::make_unique<rawlog::Recorder>(c.path, p);
        message("recording to " + c.path);
    }
    /** The localiser on the map, tracking from pose (none: global). */
    void startLocalizing(const std::optional<TPose2D>& pose)
    {
        localized->localize(*mapRaster, params.localization, pose);  // (ParamError: as it was)
        particlesView.reset();
        particlesAt = ~std::uint64_t{0};
        message(pose ? "localising from (" + core::formatNumber(pose->x * 1000, 0) + ", " +
                           core::formatNumber(pose->y * 1000, 0) + ") mm, " +
                           core::formatNumber(mrpt::RAD2DEG(pose->phi), 1) + " deg"
                     : std::string("localising globally: particles over the free space"));
    }
    void carryOut(command::Localize& c)
    {
        needLoop("localise");
        if (!mapRaster)
        {
            throw std::invalid_argument("localise: load a map first, to localise on");
        }
        if (!localize::hasLandmarks(*mapRaster))
        {
            throw std::invalid_argument("localise: the map has no obstacle to localise against");
        }
        startLocalizing(c.pose);
    }
    void carryOut(command::SetLocalizeParams& c)
    {
        c.params.validate();
        params.localization = c.params;
    }
    void carryOut(command::StopLocalizing&)
    {
        if (localized && localized->localizing())
        {
            localized->stopLocalizing();
            particlesView.reset();
            message("localisation stopped: the robot's pose is its odometry");
        }
    }
    /** The localiser's part of the snapshot (its particles anew after each update only). */
    void showLocalization(Snapshot& snap, const robot::RobotState& s)
    {
        const localize::Localizer* loc = localized ? localized->localizer() : nullptr;
        if (!loc)
        {
            return;
        }
        const localize::UpdateStats& stats = loc->stats();
        if (!particlesView || particlesAt != stats.updates)
        {
            const std::vector<TPose2D> all = loc->particles();
            const std::size_t every =
                std::max<std::size_t>(1, (all.size() + params.particles_shown - 1) /
                                             std::max<std::size_t>(1, params.particles_shown));
            auto shown = std::make_shared<std::vector<TPose2D>>();
            for (std::size_t i = 0; i < all.size(); i += every)
            {
                shown->push_back(all[i]);
            }
            particlesView = std::move(shown);
            particlesAt = stats.updates;
            particleCount = all.size();
        }
        LocalizationView v;
        v.estimate = s.odometry;
        v.wheels = s.wheels();
        v.converged = loc->converged();
        v.particles = particlesView;
        v.particle_count = particleCount;
        v.updates = stats.updates;
        v.update_ms = stats.cpu_s * 1000;
        snap.localization = std::move(v);
    }
    /** The robot, when it replays a rawlog. */
    rawlog::ReplayRobot* replayRobot() const
    {
        return dynamic_cast<rawlog::ReplayRobot*>(robot.get());
    }
    void carryOut(command::ControlReplay& c)
    {
        rawlog::ReplayRobot* replay = replayRobot();
        if (!replay)
        {
            throw std::invalid_argument(robot ? "replay: " + robotName + " is not a replay"
                                              : std::string("replay: no robot is connected"));
        }
        switch (c.action)
        {
            case command::ReplayAction::Play:
                replay->setPaused(false);
                break;
            case command::ReplayAction::Pause:
                replay->setPaused(true);
                break;
            case command::ReplayAction::SetSpeed:
                if (!(c.value > 0 && std::isfinite(c.value)))
                {
                    throw std::invalid_argument(
                        mrpt::format("replay: the speed %g is not a number above 0 (pause to "
                                     "hold the replay)",
                                     c.value));
                }
                replay->setSpeed(c.value);
                break;
            case command::ReplayAction::Seek:
                replay->seek(c.value);  // (throws when it is not a number)
                trail = std::make_shared<std::vector<TPose2D>>();
                break;
        }
    }
    void carryOut(command::StopRecording&)
    {
        if (recorder)
        {
            message("recorded " + std::to_string(recorder->records()) + " record(s) to " +
                    recorder->path());
            recorder.reset();
        }
    }

    // ---- one cycle ----
    void cycle()
    {
        const auto started = std::chrono::steady_clock::now();
        {
            std::lock_guard<std::mutex> lock(commandsMutex);
            for (Command& c : commands)
            {
                waiting.push_back(std::move(c));
            }
            commands.clear();
        }
        finishPending();
        // in the order posted; while work is pending, what comes after waits for it (a
        // disconnect does not wait for a robot being opened: it gives that robot up)
        while (!waiting.empty() &&
               (!pending || (pending->opens_robot &&
                             std::holds_alternative<command::Disconnect>(waiting.front()))))
        {
            Command c = std::move(waiting.front());
            waiting.pop_front();
            try
            {
                carryOut(c);
            }
            catch (const std::exception& e)  // bad input from whoever posted it: said, not fatal
            {
                message(e.what());
            }
        }
        auto snap = std::make_shared<Snapshot>();
        snap->cycle = ++cycleCount;
        if (robot)
        {
            stepRobot(*snap);
        }
        if (head)
        {
            stepHead(*snap);
        }
        stepCamera(*snap);
        if (preview)
        {
            if (auto result = planning.poll())
            {
                preview = false;
                message(result->message);
                lastPlan = std::make_shared<const planner::PlanResult>(*result);
                path = result->found()
                           ? std::make_shared<const std::vector<TPoint2D>>(result->smoothed_path)
                           : nullptr;
            }
        }
        snap->robot_name = robotName;
        snap->path = path;
        snap->plan = lastPlan;
        snap->planning = planning.busy() || snap->navigation.state == navigator::NavState::Planning;
        snap->world = mapWorld;
        snap->raster = mapRaster;
        snap->trail = trailView;
        if (messagesChanged)
        {
            messagesView =
                std::make_shared<const std::vector<std::string>>(messages.begin(), messages.end());
            messagesChanged = false;
        }
        snap->messages = messagesView;
        snap->messages_total = messagesTotal;
        snap->map = mapPath;
        snap->recording = recorder ? recorder->path() : "";
        snap->work_s = lastWork;
        snap->wall_time =
            std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                .count();
        std::atomic_store(&published, std::shared_ptr<const Snapshot>(std::move(snap)));
        cycles.store(cycleCount);
        lastWork =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    }

    void stepRobot(Snapshot& snap)
    {
        const double dt = robot->capabilities().clock_stepped ? period() : 0.0;
        const navigator::Navigator::Step step = nav->step(dt);
        const robot::RobotState& s = step.cycle.state;
        for (const auto& e : robot->takeEvents())
        {
            SessionEvent out;
            out.kind = SessionEvent::Kind::Robot;
            out.time = e.time;
            out.text = robot::eventKindName(e.kind) + (e.message.empty() ? "" : ": " + e.message);
            out.robot = e;
            fanOut(out);
        }
        for (const auto& e : step.events)
        {
            if (e.kind == navigator::NavEventKind::Planned && e.plan)
            {
                lastPlan = e.plan;
            }
            if (e.kind == navigator::NavEventKind::Planned && e.plan && e.plan->found())
            {
                path = std::make_shared<const std::vector<TPoint2D>>(e.plan->smoothed_path);
            }
            SessionEvent out;
            out.kind = SessionEvent::Kind::Navigation;
            out.time = e.time;
            out.text = e.message;
            out.navigation = e;
            fanOut(out);
            keep(e.message);  // (told as a navigation event already)
        }
        if (s.connection != lastConnection)
        {
            message("the robot's connection is " + robot::connectionStateName(s.connection));
            lastConnection = s.connection;
            if (s.connection == robot::ConnectionState::Connected && alignOdometry && mapWorld &&
                (s.ground_truth || mapWorld->start))
            {
                alignOdometry = false;
                const TPose2D p = s.ground_truth ? *s.ground_truth : *mapWorld->start;
                localized->resetOdometry(p);  // (and tracking starts there)
                message(
                    std::string("odometry set to ") +
                    (s.ground_truth ? "the simulator's true pose (" : "the map's start pose (") +
                    core::formatNumber(p.x * 1000, 0) + ", " + core::formatNumber(p.y * 1000, 0) +
                    ") mm, " + core::formatNumber(mrpt::RAD2DEG(p.phi), 1) + " deg");
            }
        }
        if (recorder)
        {
            recorder->record(s);
        }
        if (trail->empty() || std::hypot(s.odometry.x - trail->back().x,
                                         s.odometry.y - trail->back().y) >= kTrailSpacing)
        {
            // copied on change: snapshots already out keep the trail they had
            auto next = std::make_shared<std::vector<TPose2D>>(*trail);
            next->push_back(s.odometry);
            if (next->size() > params.trail_points)
            {
                next->erase(next->begin(),
                            next->begin() + static_cast<long>(next->size() - params.trail_points));
            }
            trail = next;
            trailView = next;
        }
        snap.robot = s;
        showLocalization(snap, s);
        snap.drivers = step.cycle.drivers;
        snap.navigation = step.status;
        const behaviour::Engine& engine = loop->engine();
        for (const auto& name : engine.names())
        {
            const behaviour::Behaviour& b = engine.get(name);
            BehaviourView v{name, engine.isActive(name), 0, b.priority, b.timeout, b.parameters()};
            for (const auto& [n, a] : step.cycle.output.activity)
            {
                if (n == name)
                {
                    v.activity = a;
                }
            }
            snap.behaviours.push_back(std::move(v));
        }
        snap.activities = loop->activities().list();
        if (const rawlog::ReplayRobot* replay = replayRobot())
        {
            snap.replay = ReplayView{replay->clock(), replay->duration(), replay->speed(),
                                     replay->paused(), replay->finished()};
        }
    }

    SessionParams params;
    pacing::RealTimeRunner runner;
    // commands and listeners: any thread
    std::mutex commandsMutex;
    std::vector<Command> commands;
    bool stopped{false};  //!< guarded by commandsMutex
    std::mutex listenersMutex;
    std::vector<std::weak_ptr<EventQueue>> listeners;
    std::atomic<std::uint64_t> cycles{0};
    // the loop's thread only (declared so that the navigator goes before the planning worker,
    // the loop before the robot)
    PlanningWorker planning;
    std::shared_ptr<robot::Robot> robot;
    /** The robot as the loop reads it: through the sonar localiser (off until started). */
    std::unique_ptr<localize::LocalizedRobot> localized;
    std::shared_ptr<const std::vector<TPose2D>> particlesView;  //!< shown, after an update
    std::uint64_t particlesAt{0};                               //!< the update they are of
    std::size_t particleCount{0};
    std::string robotName;
    robot::ConnectionState lastConnection{robot::ConnectionState::Disconnected};
    std::unique_ptr<navigator::ControlLoop> loop;
    std::unique_ptr<navigator::Navigator> nav;
    std::unique_ptr<rawlog::Recorder> recorder;
    std::map<std::string, BehaviourSetting> settings;
    struct Pending
    {
        std::string failure;  //!< what a failure's message starts with
        bool opens_robot{false};
        std::future<std::function<void()>> result;
    };
    std::shared_ptr<robot::PanTilt> head;
    std::string headName;
    bool headCameWithRobot{false};
    std::string lastHeadError;
    robot::ConnectionState lastHeadConnection{robot::ConnectionState::Disconnected};
    /** The pose the simulated camera draws from: set by the loop, read by the grabbing
     *  thread. */
    class SharedHeadPose
    {
    public:
        void set(const camera::HeadPose& p)
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_pose = p;
        }
        camera::HeadPose get() const
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            return m_pose;
        }

    private:
        mutable std::mutex m_mutex;
        camera::HeadPose m_pose;
    };
    std::shared_ptr<SharedHeadPose> cameraPose{std::make_shared<SharedHeadPose>()};
    std::unique_ptr<camera::FrameGrabber> grabber;
    std::string cameraSource;
    std::shared_ptr<const camera::Capture> lastRecordedFrame;
    std::shared_ptr<const map::World> mapWorld;
    std::shared_ptr<const map::Raster> mapRaster;
    bool alignOdometry{false};  //!< a robot on a link: its odometry to where it is, once up
    std::shared_ptr<const planner::PlanResult> lastPlan;
    std::array<std::optional<double>, 2> headKeySince;  //!< per axis: when its key was pressed
    std::optional<Pending> pending;  //!< a robot being opened, a map being loaded
    std::deque<Command> waiting;     //!< commands not carried out yet, oldest first
    std::optional<TPoint2D> plannedGoal;
    /** The runner's clock: the steady clock; stepped, a clock of the loop's own that stands
     *  still in a cycle and jumps to the next cycle's time when runCycles() grants it. */
    double now() const
    {
        return params.stepped ? steppedClock : pacing::RealTimeRunner::steadyNow();
    }
    /** Until the next cycle is due: on the clock, or stepped, until runCycles() grants it. */
    void waitForCycle(double deadline, pacing::StopSignal& stop)
    {
        if (!params.stepped)
        {
            pacing::RealTimeRunner::sleepOnSteadyClock(deadline, stop);
            return;
        }
        std::unique_lock<std::mutex> lock(gateMutex);
        gateChanged.wait(lock, [&] { return granted > ran || gateClosed; });
        steppedClock = deadline;
    }
    void cycleRan()
    {
        if (params.stepped)
        {
            std::lock_guard<std::mutex> lock(gateMutex);
            ++ran;
            gateChanged.notify_all();
        }
    }

    bool preview{false};
    std::shared_ptr<const std::vector<TPoint2D>> path;
    std::shared_ptr<std::vector<TPose2D>> trail{std::make_shared<std::vector<TPose2D>>()};
    std::shared_ptr<const std::vector<TPose2D>> trailView;
    std::deque<std::string> messages;
    std::shared_ptr<const std::vector<std::string>> messagesView;
    std::uint64_t messagesTotal{0};
    bool messagesChanged{false};
    std::string mapPath;
    double driveSpeed, turnSpeed;
    std::uint64_t cycleCount{0};
    double lastWork{0};
    // published: read by any thread with std::atomic_load
    std::shared_ptr<const Snapshot> published;
    // stepped: the cycles runCycles() granted and those that ran (the first runs ungranted)
    std::mutex gateMutex;
    std::condition_variable gateChanged;
    std::uint64_t granted{0}, ran{0};
    bool gateClosed{false};
    double steppedClock{0};  //!< s, stepped: the loop's own clock (its thread's only)
    std::thread thread;
};

Session::Session(SessionParams params) : m(std::make_unique<Impl>(std::move(params)))
{
    m->thread = std::thread(
        [this]
        {
            m->runner.run(
                [this](const pacing::CycleTiming&)
                {
                    m->cycle();
                    m->cycleRan();
                });
        });
}

Session::~Session()
{
    stop();
    m->detachCamera();
    m->detach();
    m->detachHead();
}

void Session::stop()
{
    {
        std::lock_guard<std::mutex> lock(m->commandsMutex);
        m->stopped = true;
    }
    m->runner.requestStop();
    {
        std::lock_guard<std::mutex> lock(m->gateMutex);
        m->gateClosed = true;  // (a stepped loop waiting for its next cycle sees the stop)
        m->gateChanged.notify_all();
    }
    m->planning.cancel();  // (a plan being made stops at its next check)
    if (m->thread.joinable())
    {
        m->thread.join();
    }
}

void Session::post(Command command)
{
    std::lock_guard<std::mutex> lock(m->commandsMutex);
    if (!m->stopped)
    {
        m->commands.push_back(std::move(command));
    }
}

std::shared_ptr<const Snapshot> Session::snapshot() const
{
    return std::atomic_load(&m->published);
}

std::shared_ptr<EventQueue> Session::listen()
{
    auto q = std::make_shared<EventQueue>(m->params.event_queue);
    std::lock_guard<std::mutex> lock(m->listenersMutex);
    m->listeners.push_back(q);
    return q;
}

std::uint64_t Session::cycles() const
{
    return m->cycles.load();
}

void Session::runCycles(std::uint64_t n)
{
    if (!m->params.stepped)
    {
        throw std::logic_error("Session::runCycles: the session is not stepped");
    }
    std::unique_lock<std::mutex> lock(m->gateMutex);
    m->granted = std::max(m->granted, m->ran) + n;
    m->gateChanged.notify_all();
    m->gateChanged.wait(lock, [&] { return m->ran >= m->granted || m->gateClosed; });
}

pacing::RunStats Session::timing() const
{
    return m->runner.stats();
}

std::vector<pacing::CycleTiming> Session::cycleTimings() const
{
    return m->runner.timings();
}

}  // namespace marco::session
