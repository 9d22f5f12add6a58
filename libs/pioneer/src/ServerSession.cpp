// SPDX-License-Identifier: BSD-3-Clause
#include <marco/pioneer/ServerSession.h>
#include <mrpt/core/bits_math.h>

#include <algorithm>
#include <cmath>

namespace marco::pioneer
{
namespace
{
/** Rounded to an int, whatever the robot reports (a pose that is not finite sends 0). */
int rounded(double v)
{
    return std::isfinite(v) ? static_cast<int>(std::lround(std::clamp(v, -2e9, 2e9))) : 0;
}

}  // namespace

ServerSession::ServerSession(robot::Robot& robot, const ServerParams& params)
    : m_robot(robot), m_params(params), m_conv(conversionsFor(params.identity.subtype))
{
}

void ServerSession::send(const Packet& p)
{
    const auto frame = encode(p);
    m_out.insert(m_out.end(), frame.begin(), frame.end());
}

std::vector<std::uint8_t> ServerSession::takeOutput()
{
    std::vector<std::uint8_t> out;
    out.swap(m_out);
    return out;
}

void ServerSession::receive(const std::uint8_t* bytes, std::size_t count, double now)
{
    if (m_state == State::Closed || count == 0)
    {
        return;
    }
    if (m_parser.midFrame() && now - m_lastBytes > m_params.frame_timeout)
    {
        m_parser.expire();
    }
    m_lastBytes = now;
    const auto packets = m_parser.feed(bytes, count);
    m_bytesWithoutPacket = packets.empty() ? m_bytesWithoutPacket + count : 0;
    for (const Packet& p : packets)
    {
        handle(p, now);
        if (m_state == State::Closed)
        {
            return;
        }
    }
    if (m_bytesWithoutPacket >= m_params.max_garbage_bytes)
    {
        // no Pioneer client sends this much without one good packet: free the robot
        m_flooded = true;
        m_robot.stop();
        m_state = State::Closed;
    }
}

void ServerSession::handle(const Packet& p, double now)
{
    m_lastPacket = now;
    m_watchdogTripped = false;
    const bool hasArgument = !p.data.empty();
    switch (m_state)
    {
        case State::Syncing:
        case State::Synced:
            // follow the client's numbering: each sync packet is echoed, SYNC2 with who we are
            if (p.id == cmd::SYNC0 && !hasArgument)
            {
                send(command(cmd::SYNC0));
            }
            else if (p.id == cmd::SYNC1 && !hasArgument)
            {
                send(command(cmd::SYNC1));
            }
            else if (p.id == cmd::SYNC2 && !hasArgument)
            {
                send(sync2Reply(m_params.identity));
                m_state = State::Synced;
            }
            else if (p.id == cmd::OPEN && m_state == State::Synced)
            {
                m_state = State::Open;
                m_nextSip = now;
                m_lastSipTime = -1;
            }
            else if (p.id == cmd::CLOSE && hasArgument)
            {
                m_state = State::Closed;
            }
            return;
        case State::Open:
            execute(p);
            return;
        case State::Closed:
            return;
    }
}

void ServerSession::execute(const Packet& p)
{
    if (p.id == cmd::SIM_SET_POSE)
    {
        if (!m_params.simulator)
        {
            ++m_ignoredCommands;  // not a simulator: as a real robot would
            return;
        }
        // (its own argument layout: a type byte and three 4-byte integers)
        const auto pose = parseSimSetPose(p);
        const mrpt::math::TPose2D where =
            pose ? mrpt::math::TPose2D(pose->x_mm / 1000.0, pose->y_mm / 1000.0,
                                       mrpt::DEG2RAD(static_cast<double>(pose->theta_deg)))
                 : mrpt::math::TPose2D();
        if (!pose || !robot::refusal("SIM_SET_POSE", where).empty())
        {
            ++m_badCommands;
            return;
        }
        m_robot.placeAt(where);  // (where the body does not fit, it stays: SIMSTAT tells)
        return;
    }
    const Argument a = argument(p);
    // VEL2 carries 16 raw bits, so -32768 too; every other integer is within ±32767
    if (a.kind == Argument::Kind::Invalid ||
        (a.kind == Argument::Kind::Int &&
         (a.value > kMaxIntArgument || a.value < -kMaxIntArgument - (p.id == cmd::VEL2))))
    {
        ++m_badCommands;
        return;
    }
    const bool isInt = a.kind == Argument::Kind::Int;
    const auto needInt = [&]()
    {
        if (!isInt)
        {
            ++m_badCommands;
        }
        return isInt;
    };
    robot::MotionLimits limits = m_robot.info().limits;
    switch (p.id)
    {
        case cmd::PULSE:
        case cmd::OPEN:
        case cmd::BATTERYINFO:
        case cmd::ENCODER:
            return;
        case cmd::CLOSE:
            m_robot.stop();
            m_state = State::Closed;
            return;
        case cmd::ENABLE:
            if (needInt())
            {
                m_robot.enableMotors(a.value != 0);
            }
            return;
        case cmd::SONAR:
            if (needInt())
            {
                m_robot.enableSonars(a.value != 0);
            }
            return;
        case cmd::SETA:
        case cmd::SETRA:
            if (needInt() && a.value != 0)
            {
                const bool rot = p.id == cmd::SETRA;
                const double v = std::abs(a.value) * (rot ? M_PI / 180.0 : 0.001);
                double& field = rot ? (a.value > 0 ? limits.rotational_acceleration
                                                   : limits.rotational_deceleration)
                                    : (a.value > 0 ? limits.acceleration : limits.deceleration);
                field = v;
                m_robot.setLimits(limits);
            }
            return;
        case cmd::SETV:
            if (needInt() && a.value > 0)
            {
                limits.max_velocity = a.value / 1000.0;
                m_robot.setLimits(limits);
            }
            return;
        case cmd::SETRV:
            if (needInt() && a.value > 0)
            {
                limits.max_rotational_velocity = mrpt::DEG2RAD(static_cast<double>(a.value));
                m_robot.setLimits(limits);
            }
            return;
        case cmd::SETO:
            m_robot.resetOdometry({});
            return;
        case cmd::MOVE:
            if (needInt())
            {
                m_robot.move(a.value / 1000.0);
            }
            return;
        case cmd::VEL:
            if (needInt())
            {
                m_robot.setVelocity(a.value / 1000.0);
            }
            return;
        case cmd::ROTATE:
        case cmd::RVEL:
            if (needInt())
            {
                m_robot.setRotationalVelocity(mrpt::DEG2RAD(static_cast<double>(a.value)));
            }
            return;
        case cmd::HEAD:
            if (needInt())
            {
                m_robot.setHeading(mrpt::DEG2RAD(static_cast<double>(a.value)));
            }
            return;
        case cmd::DHEAD:
            if (needInt())
            {
                m_robot.setDeltaHeading(mrpt::DEG2RAD(static_cast<double>(a.value)));
            }
            return;
        case cmd::VEL2:
            if (needInt())
            {
                // one signed 16-bit value: the right wheel in the low byte, the left in the high
                const auto v = static_cast<std::uint16_t>(static_cast<std::int16_t>(a.value));
                const int right = static_cast<std::int8_t>(v & 0xFF),
                          left = static_cast<std::int8_t>(v >> 8);
                m_robot.setWheelVelocities(left * m_conv.vel2_divisor / 1000.0,
                                           right * m_conv.vel2_divisor / 1000.0);
            }
            return;
        case cmd::STOP:
            m_robot.stop();
            return;
        case cmd::ESTOP:
            m_robot.emergencyStop();
            return;
        case cmd::BUMPSTALL:
            if (needInt())
            {
                m_bumpStall = std::clamp(a.value, 0, 3);
            }
            return;
        case cmd::SIM_STAT:
            if (!m_params.simulator || !m_robot.state().ground_truth)
            {
                ++m_ignoredCommands;  // not a simulator: as a real robot would
            }
            else if (a.kind == Argument::Kind::None || (isInt && a.value == 1))
            {
                sendSimStat();
            }
            else if (isInt && (a.value == 0 || a.value == 2))
            {
                m_simStatEverySip = a.value == 2;
            }
            else
            {
                ++m_badCommands;
            }
            return;
        case cmd::CONFIG:
        {
            const robot::RobotInfo info = m_robot.info();
            ConfigReply c;
            c.type = m_params.identity.type;
            c.subtype = m_params.identity.subtype;
            c.name = m_params.identity.name;
            c.serial = m_params.simulator ? kSimulatorSerial : "MARCO";
            c.trans_vel_top = static_cast<unsigned>(rounded(info.top_velocity * 1000));
            c.sip_cycle_ms = static_cast<unsigned>(rounded(m_params.sip_period * 1000));
            c.watchdog_ms = static_cast<unsigned>(rounded(m_params.watchdog * 1000));
            c.trans_vel_max = static_cast<unsigned>(rounded(info.limits.max_velocity * 1000));
            c.rot_vel_max =
                static_cast<unsigned>(rounded(mrpt::RAD2DEG(info.limits.max_rotational_velocity)));
            c.trans_accel = static_cast<unsigned>(rounded(info.limits.acceleration * 1000));
            c.trans_decel = static_cast<unsigned>(rounded(info.limits.deceleration * 1000));
            c.rot_accel =
                static_cast<unsigned>(rounded(mrpt::RAD2DEG(info.limits.rotational_acceleration)));
            c.rot_decel =
                static_cast<unsigned>(rounded(mrpt::RAD2DEG(info.limits.rotational_deceleration)));
            send(encodeConfig(c));
            return;
        }
        default:
            ++m_ignoredCommands;  // as the firmware does
            return;
    }
}

StandardSip ServerSession::makeSip()
{
    const robot::RobotState s = m_robot.state();
    StandardSip sip;
    // positions wrap at 15 bits: the client follows the differences between SIPs
    sip.x = static_cast<unsigned>(rounded(s.odometry.x * 1000.0 / m_conv.distance)) & 0x7FFFu;
    sip.y = static_cast<unsigned>(rounded(s.odometry.y * 1000.0 / m_conv.distance)) & 0x7FFFu;
    sip.heading = std::clamp(rounded(s.odometry.phi / m_conv.angle), -2048, 2047);
    sip.left_velocity = rounded(s.left_wheel * 1000.0 / m_conv.velocity);
    sip.right_velocity = rounded(s.right_wheel * 1000.0 / m_conv.velocity);
    sip.battery = static_cast<unsigned>(std::clamp(rounded(s.battery * 10.0), 0, 255));
    sip.battery_x10 = sip.battery;
    sip.left_stall = s.left_stalled;
    sip.right_stall = s.right_stalled;
    sip.front_bumpers = s.bumpers.front;
    sip.rear_bumpers = s.bumpers.rear;
    sip.flags = (s.motors_enabled ? kFlagMotors : 0u) | (s.sonars_enabled ? kFlagSonars : 0u);
    sip.rotational_velocity = rounded(mrpt::RAD2DEG(s.rotational_velocity) * 10.0);
    const double maxRange = m_robot.info().sonar_max_range;
    for (const auto& r : s.sonars)
    {
        if (r.time > m_lastSipTime)  // fired since the last SIP
        {
            sip.sonars.push_back(
                {r.id, static_cast<unsigned>(
                           rounded((r.echo ? r.range : maxRange) * 1000.0 / m_conv.range))});
        }
    }
    m_lastSipTime = s.time;
    return sip;
}

void ServerSession::sendSimStat()
{
    const auto truth = m_robot.state().ground_truth;
    if (!truth)
    {
        return;
    }
    SimStat s;
    s.sim_interval_ms = m_params.sim_interval_ms;
    s.real_interval_ms = s.last_interval_ms = m_params.real_interval_ms;
    s.truth = {rounded(truth->x * 1000.0), rounded(truth->y * 1000.0),
               rounded(mrpt::RAD2DEG(truth->phi))};
    send(encodeSimStat(s));
    ++m_simStats;
}

void ServerSession::tick(double now)
{
    if (!m_ticked)
    {
        m_ticked = true;
        m_lastPacket = std::max(m_lastPacket, now);  // the clock starts with the session
    }
    if (m_state != State::Closed && now - m_lastPacket > m_params.client_timeout)
    {
        m_robot.stop();
        m_state = State::Closed;  // gone, or never was a Pioneer client: free the robot
        return;
    }
    if (m_state != State::Open)
    {
        return;
    }
    if (!m_watchdogTripped && now - m_lastPacket > m_params.watchdog)
    {
        // the client fell silent: stop, and wait for it
        m_watchdogTripped = true;
        ++m_watchdogStops;
        m_robot.stop();
    }
    if (now + 1e-9 >= m_nextSip)
    {
        const StandardSip sip = makeSip();
        if ((m_bumpStall & 1 && sip.front_bumpers) || (m_bumpStall & 2 && sip.rear_bumpers))
        {
            m_robot.stop();
        }
        if (m_simStatEverySip)
        {
            sendSimStat();  // before each SIP, as MobileSim does
        }
        send(encodeSip(sip));
        ++m_sips;
        m_nextSip += m_params.sip_period;
        if (m_nextSip + 1e-9 < now)
        {
            m_nextSip = now + m_params.sip_period;  // fell behind: one SIP now, not a burst
        }
    }
}

}  // namespace marco::pioneer
