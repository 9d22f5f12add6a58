// SPDX-License-Identifier: BSD-3-Clause
#include <marco/pioneer/Protocol.h>

#include <algorithm>
#include <cctype>

namespace marco::pioneer
{
Conversions conversionsFor(const std::string& subtype)
{
    std::string s = subtype;
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    Conversions c;
    // ARIA's built-in tables for the Pioneer 2 and 3 families
    if (s == "p2dx" || s == "p2de" || s == "p2ce" || s == "p2df")
    {
        c.distance = s == "p2dx" ? 0.84 : s == "p2de" ? 0.969 : s == "p2ce" ? 0.826 : 0.485;
        c.range = 0.268;
    }
    else if (s == "p3dx" || s == "p2d8")
    {
        c.distance = 0.485;
    }
    return c;
}

Packet sync2Reply(const Identity& id)
{
    Packet p{cmd::SYNC2, {}};
    DataWriter w(p.data);
    w.str(id.name);
    w.str(id.type);
    w.str(id.subtype);
    return p;
}

std::optional<Identity> parseSync2Reply(const Packet& p)
{
    if (p.id != cmd::SYNC2)
    {
        return std::nullopt;
    }
    DataReader r(p.data);
    Identity id;
    id.name = r.str();
    id.type = r.str();
    id.subtype = r.str();
    if (!r.ok())
    {
        return std::nullopt;
    }
    return id;
}

Packet encodeSip(const StandardSip& s)
{
    Packet p{s.moving ? sip::STANDARD_MOVING : sip::STANDARD, {}};
    DataWriter w(p.data);
    w.u16(s.x & 0x7FFFu);
    w.u16(s.y & 0x7FFFu);
    w.s16(s.heading);
    w.s16(s.left_velocity);
    w.s16(s.right_velocity);
    w.u8(std::min(s.battery, 255u));
    // low byte: left stall, rear bumpers; high byte: right stall, front bumpers
    w.u8((s.left_stall ? 1u : 0u) | (static_cast<unsigned>(s.rear_bumpers) & 0x7Fu) << 1);
    w.u8((s.right_stall ? 1u : 0u) | (static_cast<unsigned>(s.front_bumpers) & 0x7Fu) << 1);
    w.s16(s.control);
    w.u16(s.flags);
    w.u8(s.compass);
    const std::size_t n = std::min<std::size_t>(s.sonars.size(), 32);
    w.u8(static_cast<unsigned>(n));
    for (std::size_t k = 0; k < n; ++k)
    {
        w.u8(static_cast<unsigned>(s.sonars[k].number));
        w.u16(std::min(s.sonars[k].range, 0xFFFFu));
    }
    // optional tail: analog and digital ports (none), the battery again, charge state, turn
    // rate, fault flags
    for (int k = 0; k < 5; ++k)
    {
        w.u8(0);
    }
    w.u16(s.battery_x10);
    w.u8(0);
    w.s16(s.rotational_velocity);
    w.u16(0);
    return p;
}

std::optional<StandardSip> decodeSip(const Packet& p)
{
    if (p.id != sip::STANDARD && p.id != sip::STANDARD_MOVING)
    {
        return std::nullopt;
    }
    StandardSip s;
    s.moving = p.id == sip::STANDARD_MOVING;
    DataReader r(p.data);
    s.x = r.u16() & 0x7FFFu;
    s.y = r.u16() & 0x7FFFu;
    s.heading = r.s16();
    s.left_velocity = r.s16();
    s.right_velocity = r.s16();
    s.battery = r.u8();
    const unsigned low = r.u8(), high = r.u8();
    s.left_stall = low & 1u;
    s.rear_bumpers = static_cast<std::uint8_t>(low >> 1);
    s.right_stall = high & 1u;
    s.front_bumpers = static_cast<std::uint8_t>(high >> 1);
    s.control = r.s16();
    s.flags = r.u16();
    s.compass = r.u8();
    const int n = r.s8();
    for (int k = 0; k < n && r.ok(); ++k)
    {
        StandardSip::Sonar sonar;
        sonar.number = r.u8();
        sonar.range = r.u16();
        s.sonars.push_back(sonar);
    }
    if (!r.ok() || n < 0)
    {
        return std::nullopt;
    }
    // each group of the tail is there whole or not at all
    if (r.left() >= 5)
    {
        for (int k = 0; k < 5; ++k)
        {
            r.u8();
        }
        if (r.left() >= 2)
        {
            s.battery_x10 = r.u16();
            if (r.left() >= 1)
            {
                r.u8();
                if (r.left() >= 2)
                {
                    s.rotational_velocity = r.s16();
                    s.has_rotational_velocity = true;
                }
            }
        }
    }
    return s;
}

Packet encodeConfig(const ConfigReply& c)
{
    Packet p{sip::CONFIG, {}};
    DataWriter w(p.data);
    w.str(c.type);
    w.str(c.subtype);
    w.str(c.serial);
    w.u8(0);
    w.u16(c.rot_vel_top);
    w.u16(c.trans_vel_top);
    w.u16(c.rot_accel_top);
    w.u16(c.trans_accel_top);
    w.u16(0);  // PWM maximum
    w.str(c.name);
    w.u8(c.sip_cycle_ms);
    w.u8(0);   // host baud
    w.u8(0);   // aux 1 baud
    w.u16(0);  // gripper
    w.u16(c.front_sonar ? 1 : 0);
    w.u8(c.rear_sonar ? 1 : 0);
    w.u16(c.low_battery_dv);
    w.u16(0);  // revolution count
    w.u16(c.watchdog_ms);
    w.u8(0);   // normal motor packets
    w.u16(0);  // stall value
    w.u16(0);  // stall count
    w.u16(0);  // joystick velocity
    w.u16(0);  // joystick turn rate
    w.u16(c.rot_vel_max);
    w.u16(c.trans_vel_max);
    w.u16(c.rot_accel);
    w.u16(c.rot_decel);
    w.u16(0);  // rotation PID
    w.u16(0);
    w.u16(0);
    w.u16(c.trans_accel);
    w.u16(c.trans_decel);
    w.u16(0);  // translation PID
    w.u16(0);
    w.u16(0);
    w.u8(5);   // front bumper segments
    w.u8(5);   // rear
    w.u8(0);   // charger
    w.u8(40);  // sonar cycle, ms
    w.u8(0);   // reset baud
    w.u8(0);   // gyro
    w.s16(0);  // drift factor
    w.u8(0);   // aux 2 baud
    w.u8(0);   // aux 3 baud
    w.u16(0);  // ticks per mm
    w.u16(0);  // shutdown voltage
    w.str("MARCO-1");
    return p;
}

std::optional<ConfigReply> decodeConfig(const Packet& p)
{
    if (p.id != sip::CONFIG)
    {
        return std::nullopt;
    }
    DataReader r(p.data);
    ConfigReply c;
    c.type = r.str();
    c.subtype = r.str();
    c.serial = r.str();
    r.u8();
    c.rot_vel_top = r.u16();
    c.trans_vel_top = r.u16();
    c.rot_accel_top = r.u16();
    c.trans_accel_top = r.u16();
    r.u16();
    c.name = r.str();
    c.sip_cycle_ms = r.u8();
    r.u8();
    r.u8();
    r.u16();
    c.front_sonar = r.u16() != 0;
    c.rear_sonar = r.u8() != 0;
    c.low_battery_dv = r.u16();
    r.u16();
    c.watchdog_ms = r.u16();
    r.u8();
    for (int k = 0; k < 4; ++k)
    {
        r.u16();
    }
    c.rot_vel_max = r.u16();
    c.trans_vel_max = r.u16();
    c.rot_accel = r.u16();
    c.rot_decel = r.u16();
    for (int k = 0; k < 3; ++k)
    {
        r.u16();
    }
    c.trans_accel = r.u16();
    c.trans_decel = r.u16();
    if (!r.ok())
    {
        return std::nullopt;
    }
    return c;
}

Packet simSetPose(const SimPose& pose)
{
    Packet p{cmd::SIM_SET_POSE, {}};
    DataWriter w(p.data);
    w.u8(0);  // the argument type, which MobileSim ignores
    w.s32(pose.x_mm);
    w.s32(pose.y_mm);
    w.s32(pose.theta_deg);
    return p;
}

std::optional<SimPose> parseSimSetPose(const Packet& p)
{
    if (p.id != cmd::SIM_SET_POSE)
    {
        return std::nullopt;
    }
    DataReader r(p.data);
    r.u8();
    SimPose pose;
    pose.x_mm = r.s32();
    pose.y_mm = r.s32();
    pose.theta_deg = r.s32();
    if (!r.ok())
    {
        return std::nullopt;
    }
    return pose;
}

Packet encodeSimStat(const SimStat& s)
{
    Packet p{sip::SIMSTAT, {}};
    DataWriter w(p.data);
    w.u8(0);
    w.u8(0);
    w.u32(s.flags);
    w.u16(s.sim_interval_ms);
    w.u16(s.real_interval_ms);
    w.u16(s.last_interval_ms);
    w.s32(s.truth.x_mm);
    w.s32(s.truth.y_mm);
    w.s32(s.z_mm);
    w.s32(s.truth.theta_deg);
    w.s32(0);   // latitude,
    w.s32(0);   // longitude,
    w.s32(0);   // altitude: no georeference
    w.s32(-1);  // no simulated GPS
    for (int k = 0; k < 3; ++k)
    {
        w.s32(0);  // odometry error (flag bit 2 off: not given)
    }
    return p;
}

std::optional<SimStat> decodeSimStat(const Packet& p)
{
    if (p.id != sip::SIMSTAT)
    {
        return std::nullopt;
    }
    DataReader r(p.data);
    r.u8();
    r.u8();
    SimStat s;
    s.flags = r.u32();
    s.sim_interval_ms = r.u16();
    s.real_interval_ms = r.u16();
    s.last_interval_ms = r.u16();
    s.truth.x_mm = r.s32();
    s.truth.y_mm = r.s32();
    s.z_mm = r.s32();
    s.truth.theta_deg = r.s32();
    if (!r.ok())
    {
        return std::nullopt;
    }
    return s;
}

}  // namespace marco::pioneer
