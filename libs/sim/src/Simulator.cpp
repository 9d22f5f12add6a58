// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/sim/Simulator.h>
#include <mrpt/kinematics/CVehicleSimul_DiffDriven.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/poses/CPose2D.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marco::sim
{
namespace dx = robot::pioneer2dx;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
/** A cell whose free probability is lower is an obstacle: to the body and to the sonars. */
constexpr float kObstacleBelow = map::DistanceField::kObstacleBelow;
/** MRPT 2.5.8's grid ray casting (simulateScanRay, and sonarSimulator through it) stops at 80 %
 *  of the range it is given, and a sonar that hears nothing reads 0: ask for the range / 0.8
 *  and take 0 or anything beyond the range as no echo (measured: 5 m gave 4 m). */
constexpr double kRayReach = 0.8;
constexpr double kNoiseChunk = 0.01;  //!< m of travel per draw of the odometry's error rates
/** rad: rays across a sonar's cone at most this far apart. */
constexpr double kConeRayStep = DEG2RAD(1.0);

std::string mm(double m)
{
    return core::formatNumber(m2mm(m), 0);
}
}  // namespace

Simulator::Simulator(map::World world, const SimParams& params, std::optional<TPose2D> start)
    : m_world(std::move(world)),
      m_params(params),
      m_vehicle(std::make_unique<mrpt::kinematics::CVehicleSimul_DiffDriven>()),
      m_control(params.limits(), dx::kAxleLength),
      m_rng(params.seed),
      m_sonarPoses(dx::sonarPoses())
{
    m_params.validate();
    setLimits(m_params.limits());
    rasterizeWorld();
    m_vehicle->setOdometryErrors(false);  // our own model below: MRPT's perturbs the ground truth
    const TPose2D s = start ? *start : m_world.start.value_or(TPose2D{});
    if (bodyCollides(s))
    {
        throw std::invalid_argument("the start pose (" + mm(s.x) + ", " + mm(s.y) +
                                    ") mm puts the robot inside an "
                                    "obstacle or off the map");
    }
    m_vehicle->setCurrentGTPose(s);
    m_vehicle->setCurrentOdometricPose(s);
    // the odometry starts where the robot does: on a known map it is the map's frame, until it
    // drifts
    m_odometry = s;
    for (int id = 0; id < dx::kSonarCount; ++id)
    {
        m_sonars.push_back({id, m_sonarPoses[static_cast<std::size_t>(id)],
                            m_params.sonar_max_range, false, -1.0});  // (time -1: not fired yet)
    }
    m_motors = m_params.motors_enabled;
    m_sonarsOn = m_params.sonars_enabled;
    m_battery = m_params.battery_v;
}

Simulator::~Simulator() = default;

void Simulator::rasterizeWorld()
{
    map::RasterParams rp;
    rp.resolution = m_params.resolution;
    m_raster = map::rasterize(m_world, rp);
    m_field = std::make_shared<const map::DistanceField>(m_raster, kObstacleBelow);
}

robot::RobotInfo Simulator::info() const
{
    robot::RobotInfo i;
    i.name = "MARCO";
    i.type = "Pioneer";
    i.subtype = "p2dx";
    i.sonar_poses = m_sonarPoses;
    i.sonar_max_range = m_params.sonar_max_range;
    i.sonar_cone = m_params.sonar_cone;
    i.limits = m_control.limits();
    i.top_velocity = dx::kTopVelocity;
    return i;
}

bool Simulator::accepted(const std::string& why)
{
    if (why.empty())
    {
        return true;
    }
    event(robot::RobotEventKind::CommandRefused, why);  // dropped: the previous command stands
    return false;
}

void Simulator::setVelocity(double mps)
{
    if (accepted(robot::refusal("setVelocity", {mps})))
    {
        m_control.setVelocity(mps);
    }
}
void Simulator::move(double distance_m)
{
    if (accepted(robot::refusal("move", {distance_m})))
    {
        m_control.move(distance_m, m_odometry);
    }
}
void Simulator::setRotationalVelocity(double radps)
{
    if (accepted(robot::refusal("setRotationalVelocity", {radps})))
    {
        m_control.setRotationalVelocity(radps);
    }
}
void Simulator::setHeading(double rad)
{
    if (accepted(robot::refusal("setHeading", {rad})))
    {
        m_control.setHeading(rad);
    }
}
void Simulator::setDeltaHeading(double rad)
{
    if (accepted(robot::refusal("setDeltaHeading", {rad})))
    {
        m_control.setHeading(m_odometry.phi + mrpt::math::wrapToPi(rad));
    }
}
void Simulator::setWheelVelocities(double left_mps, double right_mps)
{
    if (accepted(robot::refusal("setWheelVelocities", {left_mps, right_mps})))
    {
        m_control.setWheelVelocities(left_mps, right_mps);
    }
}
void Simulator::stop()
{
    m_control.stop();
}
void Simulator::emergencyStop()
{
    m_control.emergencyStop();
}

void Simulator::setLimits(const robot::MotionLimits& limits)
{
    if (!accepted(robot::refusal(
            "setLimits",
            {limits.max_velocity, limits.max_rotational_velocity, limits.acceleration,
             limits.deceleration, limits.rotational_acceleration, limits.rotational_deceleration})))
    {
        return;
    }
    // what the motors can do: speeds up to the top ones, accelerations that do stop the robot
    robot::MotionLimits l = limits;
    l.max_velocity = std::clamp(l.max_velocity, 0.0, dx::kTopVelocity);
    l.max_rotational_velocity =
        std::clamp(l.max_rotational_velocity, 0.0, dx::kTopRotationalVelocity);
    l.acceleration = std::clamp(l.acceleration, 0.01, 10.0);
    l.deceleration = std::clamp(l.deceleration, 0.01, 10.0);
    l.rotational_acceleration = std::clamp(l.rotational_acceleration, 0.01, 50.0);
    l.rotational_deceleration = std::clamp(l.rotational_deceleration, 0.01, 50.0);
    m_control.setLimits(l);
}

void Simulator::enableMotors(bool on)
{
    if (on != m_motors)
    {
        event(on ? robot::RobotEventKind::MotorsEnabled : robot::RobotEventKind::MotorsDisabled,
              on ? "motors on" : "motors off");
    }
    m_motors = on;
    if (!on)
    {
        m_control.stop();
    }
}

void Simulator::enableSonars(bool on)
{
    if (on && !m_sonarsOn)
    {
        m_nextFiring = m_time;
    }
    m_sonarsOn = on;
}

void Simulator::resetOdometry(const TPose2D& pose)
{
    if (accepted(robot::refusal("resetOdometry", pose)))
    {
        m_odometry = {pose.x, pose.y, mrpt::math::wrapToPi(pose.phi)};
    }
}

bool Simulator::placeAt(const TPose2D& pose)
{
    if (!accepted(robot::refusal("placeAt", pose)))
    {
        return false;
    }
    const TPose2D p(pose.x, pose.y, mrpt::math::wrapToPi(pose.phi));
    if (bodyCollides(p))
    {
        return false;  // (not refused: a place it does not fit, which the caller may well try)
    }
    setGroundTruth(p);
    m_bumpers = {};
    m_stalled = false;
    return true;
}

const TPose2D& Simulator::groundTruth() const
{
    return m_vehicle->getCurrentGTPose();
}

void Simulator::setGroundTruth(const TPose2D& pose)
{
    if (accepted(robot::refusal("setGroundTruth", pose)))
    {
        m_vehicle->setCurrentGTPose({pose.x, pose.y, mrpt::math::wrapToPi(pose.phi)});
    }
}

bool Simulator::moveObject(const std::string& name, const TPose2D& pose)
{
    for (auto& o : m_world.objects)
    {
        if (o.name == name && o.code == map::ObjectCode::Movable)
        {
            o.pose = pose;
            rasterizeWorld();
            return true;
        }
    }
    return false;
}

std::vector<TPoint2D> Simulator::contacts(const TPose2D& pose, bool first_only) const
{
    const auto& g = m_raster.grid;
    const double res = g.getResolution();
    {
        // nothing within the body's circumscribed circle (and a cell's diagonal): no contact
        const int ci = g.x2idx(pose.x), cj = g.y2idx(pose.y);
        if (ci >= 0 && cj >= 0 && ci < static_cast<int>(g.getSizeX()) &&
            cj < static_cast<int>(g.getSizeY()))
        {
            const double reach =
                std::hypot(std::max(dx::kBodyFront, -dx::kBodyRear), 0.5 * dx::kWidth) + 2 * res;
            if (m_field->metres(ci, cj) > reach)
            {
                return {};
            }
        }
    }
    const mrpt::poses::CPose2D at(pose);  // (its cosine and sine once, for every point)
    // the body grown by half a cell's diagonal: a cell that overlaps it at all, however the
    // robot is turned, has its centre in there
    const double grow = 0.5 * std::sqrt(2.0) * res;
    const double x0 = dx::kBodyRear - grow, x1 = dx::kBodyFront + grow;
    const double y1 = 0.5 * dx::kWidth + grow, y0 = -y1;
    double wx0 = 1e18, wx1 = -1e18, wy0 = 1e18, wy1 = -1e18;
    for (const double lx : {x0, x1})
    {
        for (const double ly : {y0, y1})
        {
            double wx = 0, wy = 0;
            at.composePoint(lx, ly, wx, wy);
            wx0 = std::min(wx0, wx);
            wx1 = std::max(wx1, wx);
            wy0 = std::min(wy0, wy);
            wy1 = std::max(wy1, wy);
        }
    }
    const int i0 = static_cast<int>(std::floor((wx0 - g.getXMin()) / res));
    const int i1 = static_cast<int>(std::floor((wx1 - g.getXMin()) / res));
    const int j0 = static_cast<int>(std::floor((wy0 - g.getYMin()) / res));
    const int j1 = static_cast<int>(std::floor((wy1 - g.getYMin()) / res));
    // a cell centre in the robot's frame is the sum of the points level with the robot in the
    // cell's column and in its row, in that frame: one composition per column and per row
    // rather than per cell
    std::vector<TPoint2D> columnParts(static_cast<std::size_t>(i1 - i0 + 1)),
        rowParts(static_cast<std::size_t>(j1 - j0 + 1));
    for (int i = i0; i <= i1; ++i)
    {
        columnParts[static_cast<std::size_t>(i - i0)] =
            at.inverseComposePoint(TPoint2D(g.getXMin() + (i + 0.5) * res, pose.y));
    }
    for (int j = j0; j <= j1; ++j)
    {
        rowParts[static_cast<std::size_t>(j - j0)] =
            at.inverseComposePoint(TPoint2D(pose.x, g.getYMin() + (j + 0.5) * res));
    }
    std::vector<TPoint2D> out;
    for (int j = j0; j <= j1; ++j)
    {
        const TPoint2D& row = rowParts[static_cast<std::size_t>(j - j0)];
        for (int i = i0; i <= i1; ++i)
        {
            const TPoint2D& column = columnParts[static_cast<std::size_t>(i - i0)];
            const double lx = column.x + row.x, ly = column.y + row.y;
            if (lx < x0 || lx > x1 || ly < y0 || ly > y1)
            {
                continue;
            }
            // beyond the grid is an obstacle too
            const bool obstacle = !m_field->insideGrid(i, j) || m_field->obstacle(i, j);
            if (obstacle)
            {
                out.emplace_back(lx, ly);
                if (first_only)
                {
                    return out;
                }
            }
        }
    }
    return out;
}

bool Simulator::bodyCollides(const TPose2D& pose) const
{
    return !contacts(pose, true).empty();
}

void Simulator::event(robot::RobotEventKind kind, std::string message)
{
    m_events.push_back({m_time, kind, std::move(message)});
}

void Simulator::fireSonar(int id)
{
    const TPose2D gt = groundTruth();
    const TPose2D& sp = m_sonarPoses[static_cast<std::size_t>(id)];
    const double minRange = m_params.sonar_min_range, maxRange = m_params.sonar_max_range;

    // the cone: a fan of MRPT's grid rays at most 1 degree apart, the nearest hit answering.
    // (MRPT's own sonarSimulator keeps a reading only when the cone's first ray hits, so a
    // post straight ahead in an open room read "no echo".)
    const TPoint2D sensor = gt.composePoint({sp.x, sp.y});
    const double sx = sensor.x, sy = sensor.y, heading = gt.phi + sp.phi;
    const double half = 0.5 * m_params.sonar_cone;
    // (less a hair: a whole number of degrees, in radians, may come out a last bit above it)
    const int rays =
        std::max(3, static_cast<int>(std::ceil(m_params.sonar_cone / kConeRayStep - 1e-9)) + 1);
    m_fanHits.resize(static_cast<std::size_t>(rays));
    m_fanRanges.assign(static_cast<std::size_t>(rays), -1.0);
    int best = -1;
    const auto angleOf = [&](int k) { return heading - half + 2.0 * half * k / (rays - 1); };
    for (int k = 0; k < rays; ++k)
    {
        const double angle = angleOf(k);
        float r = 0;
        bool valid = false;
        m_raster.grid.simulateScanRay(sx, sy, angle, r, valid, maxRange / kRayReach, kObstacleBelow,
                                      0, 0);
        if (valid && r < maxRange)
        {
            m_fanRanges[static_cast<std::size_t>(k)] = r;
            m_fanHits[static_cast<std::size_t>(k)] = {sx + r * std::cos(angle),
                                                      sy + r * std::sin(angle)};
            if (best < 0 || r < m_fanRanges[static_cast<std::size_t>(best)])
            {
                best = k;
            }
        }
    }
    bool echo = best >= 0;
    double range = echo ? m_fanRanges[static_cast<std::size_t>(best)] : maxRange;

    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    if (echo)
    {
        // the surface that answered, from the hits beside it: met at a grazing angle, the
        // sound glances off and never comes back
        const int a = std::max(0, best - 1), b = std::min(rays - 1, best + 1);
        const double ra = m_fanRanges[static_cast<std::size_t>(a)],
                     rb = m_fanRanges[static_cast<std::size_t>(b)];
        const double rk = m_fanRanges[static_cast<std::size_t>(best)];
        if (ra > 0 && rb > 0 && std::abs(ra - rk) < 0.25 * rk + 0.05 &&
            std::abs(rb - rk) < 0.25 * rk + 0.05)
        {
            const TPoint2D d =
                m_fanHits[static_cast<std::size_t>(b)] - m_fanHits[static_cast<std::size_t>(a)];
            const double len = d.norm();
            const double angle = angleOf(best);
            if (len > 1e-9)
            {
                const double along = std::abs(std::cos(angle) * d.x + std::sin(angle) * d.y) / len;
                if (std::acos(std::min(1.0, along)) <= m_params.sonar_grazing)
                {
                    echo = false;
                }
            }
        }
    }
    if (echo && unit(m_rng) < m_params.sonar_multibounce)
    {
        range *= 1.5 + 1.5 * unit(m_rng);  // back over a longer, multi-bounce path
        echo = range < maxRange;
    }
    if (echo)
    {
        range += normal(m_rng) * (m_params.sonar_noise + m_params.sonar_noise_relative * range);
        range = std::max(range, minRange);
        echo = range < maxRange;
    }
    m_sonars[static_cast<std::size_t>(id)] = {id, sp, echo ? range : maxRange, echo, m_time};
}

void Simulator::stepOnce(double h)
{
    const TPose2D before = groundTruth();
    const MotionControl::Speeds command =
        m_motors ? m_control.step(m_odometry, m_speeds, h) : MotionControl::Speeds{};
    m_vehicle->movementCommand(command.v, command.w);
    // MRPT 2.5.8's vehicle integrates in 0.5 ms sub-steps against its own clock, which drifts
    // ahead (100 calls of 10 ms integrated 1.0445 s): ask each time for what its clock still
    // lacks, so that the total is exact (measured: within one sub-step per step)
    m_vehicleClock += h;
    m_vehicle->simulateOneTimeStep(std::max(0.0, m_vehicleClock - m_vehicle->getTime()));
    TPose2D after = groundTruth();
    const auto between = [&](double t)
    {
        return TPose2D(
            before.x + t * (after.x - before.x), before.y + t * (after.y - before.y),
            mrpt::math::wrapToPi(before.phi + t * mrpt::math::wrapToPi(after.phi - before.phi)));
    };
    // contact is looked for along the step, at poses where no point of the body has moved
    // more than half a cell (a corner must not jump past a thin post); when the robot already
    // overlaps something (put there, or an object moved onto it), any motion that does not
    // make the overlap worse is allowed
    const double res = m_raster.grid.getResolution();
    const double reach = std::hypot(std::max(dx::kBodyFront, -dx::kBodyRear), 0.5 * dx::kWidth);
    const double travel = std::hypot(after.x - before.x, after.y - before.y) +
                          std::abs(mrpt::math::wrapToPi(after.phi - before.phi)) * reach;
    const int checks = std::max(1, static_cast<int>(std::ceil(travel / (0.5 * res))));
    const std::size_t overlapBefore = bodyCollides(before) ? contacts(before, false).size() : 0;
    const auto blocked = [&](double t)
    {
        return overlapBefore == 0 ? bodyCollides(between(t))
                                  : contacts(between(t), false).size() > overlapBefore;
    };
    double free = 0, stop = 1;  // the last pose that fits, and the first that does not
    bool hit = false;
    for (int k = 1; k <= checks && !hit; ++k)
    {
        const double t = static_cast<double>(k) / checks;
        if (blocked(t))
        {
            // the robot goes only as far as it fits: bisection within this sub-step
            stop = t;
            for (int it = 0; it < 8; ++it)
            {
                const double mid = 0.5 * (free + stop);
                (blocked(mid) ? stop : free) = mid;
            }
            hit = true;
        }
        else
        {
            free = t;
        }
    }
    const auto touch = hit ? contacts(between(stop), false) : std::vector<TPoint2D>{};
    if (hit)
    {
        after = between(free);
        m_vehicle->setCurrentGTPose(after);
        const bool wasTouching = m_bumpers.any();
        m_bumpers = {};
        for (const auto& p : touch)
        {
            const int segment =
                std::clamp(static_cast<int>(std::floor((0.5 * dx::kWidth - p.y) / dx::kWidth *
                                                       dx::kBumperSegments)),
                           0, dx::kBumperSegments - 1);
            (p.x >= 0 ? m_bumpers.front : m_bumpers.rear) |=
                static_cast<std::uint8_t>(1u << segment);
        }
        ++m_contactSteps;
        if (!wasTouching)
        {
            ++m_collisions;
            event(robot::RobotEventKind::Bumped, std::string(m_bumpers.front ? "front" : "rear") +
                                                     " bumper at (" + mm(before.x) + ", " +
                                                     mm(before.y) + ") mm");
        }
        const bool stalled = command.v != 0 || command.w != 0;
        if (stalled && !m_stalled)
        {
            event(robot::RobotEventKind::Stalled, "wheels stalled");
        }
        m_stalled = stalled;
        m_speeds = {};
    }
    else
    {
        m_bumpers = {};
        m_stalled = false;
        m_speeds = command;
    }

    // odometry: the true wheel motion, measured with a scale error and random walks
    const double forward = before.inverseComposePoint(after.translation()).x;
    const double turn = mrpt::math::wrapToPi(after.phi - before.phi);
    double measured = forward * (1.0 + m_params.odometry_distance_bias);
    double measuredTurn = turn * (1.0 + m_params.odometry_turn_bias);
    // random walks in distance and heading: variance grows with the distance travelled. The
    // error rates are drawn afresh every kNoiseChunk of travel and applied in proportion to
    // each step's motion, so a creeping robot's odometry does not jitter (a walk drawn per
    // step would be as large as the step itself at a few mm/s)
    for (double left = std::abs(forward); left > 0;)
    {
        if (m_noiseChunkLeft <= 0)
        {
            std::normal_distribution<double> normal(0.0, 1.0);
            const double perChunk = 1.0 / std::sqrt(kNoiseChunk);
            m_distanceErrorRate = normal(m_rng) * m_params.odometry_distance_noise * perChunk;
            m_headingErrorRate = normal(m_rng) * m_params.odometry_heading_noise * perChunk;
            m_noiseChunkLeft = kNoiseChunk;
        }
        const double part = std::min(left, m_noiseChunkLeft);
        measured += m_distanceErrorRate * part * (forward < 0 ? -1.0 : 1.0);
        measuredTurn += m_headingErrorRate * part;
        m_noiseChunkLeft -= part;
        left -= part;
    }
    const double mid = m_odometry.phi + 0.5 * measuredTurn;
    m_odometry.x += measured * std::cos(mid);
    m_odometry.y += measured * std::sin(mid);
    m_odometry.phi = mrpt::math::wrapToPi(m_odometry.phi + measuredTurn);

    m_time += h;
    if (m_sonarsOn)
    {
        const double period = m_params.sonar_period;
        while (m_time + 1e-12 >= m_nextFiring)
        {
            // both rings together, each in ring order
            fireSonar(m_ringIndex);
            fireSonar(dx::kSonarCount / 2 + m_ringIndex);
            m_ringIndex = (m_ringIndex + 1) % (dx::kSonarCount / 2);
            m_nextFiring += period;
        }
    }
    m_battery -= m_params.battery_drain * h;
    if (m_battery < m_params.battery_low_v && !m_lowBatteryReported)
    {
        m_lowBatteryReported = true;
        event(robot::RobotEventKind::LowBattery,
              "battery at " + core::formatNumber(m_battery, 1) + " V");
    }
}

robot::RobotState Simulator::update(double dt)
{
    if (!(dt >= 0) || !std::isfinite(dt))
    {
        throw std::invalid_argument("the simulator steps a finite, non-negative time");
    }
    const double h = m_params.step;
    m_pending += dt;
    const auto steps = static_cast<long long>(std::floor(m_pending / h + 1e-9));
    for (long long k = 0; k < steps; ++k)
    {
        stepOnce(h);
    }
    m_pending = std::max(0.0, m_pending - static_cast<double>(steps) * h);
    return state();
}

robot::RobotState Simulator::state() const
{
    robot::RobotState st;
    st.time = m_time;
    st.odometry = m_odometry;
    st.velocity = m_speeds.v;
    st.rotational_velocity = m_speeds.w;
    st.left_wheel = m_speeds.v - 0.5 * dx::kAxleLength * m_speeds.w;
    st.right_wheel = m_speeds.v + 0.5 * dx::kAxleLength * m_speeds.w;
    st.sonars = m_sonars;
    st.bumpers = m_bumpers;
    st.left_stalled = st.right_stalled = m_stalled;
    st.battery = m_battery;
    st.motors_enabled = m_motors;
    st.sonars_enabled = m_sonarsOn;
    st.connection = robot::ConnectionState::Connected;
    st.ground_truth = groundTruth();
    st.collisions = m_collisions;
    return st;
}

std::vector<robot::RobotEvent> Simulator::takeEvents()
{
    std::vector<robot::RobotEvent> out;
    out.swap(m_events);
    return out;
}

}  // namespace marco::sim
