// SPDX-License-Identifier: BSD-3-Clause
// The messages of the Pioneer protocol: command numbers, the standard server information
// packet (SIP) sent every 100 ms, the CONFIG reply, and the unit conversions a client applies
// for each robot subtype.
#pragma once

#include <marco/pioneer/Packet.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace marco::pioneer
{
/** Command numbers (client -> server). The three sync packets share 0, 1 and 2 with PULSE,
 *  OPEN and CLOSE: the connection's state tells them apart. */
namespace cmd
{
constexpr std::uint8_t SYNC0 = 0, SYNC1 = 1, SYNC2 = 2;
constexpr std::uint8_t PULSE = 0, OPEN = 1, CLOSE = 2, POLLING = 3, ENABLE = 4, SETA = 5, SETV = 6,
                       SETO = 7, MOVE = 8, ROTATE = 9, SETRV = 10, VEL = 11, HEAD = 12, DHEAD = 13,
                       SAY = 15, CONFIG = 18, ENCODER = 19, RVEL = 21, SETRA = 23, SONAR = 28,
                       STOP = 29, VEL2 = 32, BUMPSTALL = 44, ESTOP = 55, BATTERYINFO = 62,
                       SIM_SET_POSE = 224, SIM_RESET = 225, SIM_STAT = 237;
}  // namespace cmd

/** Packet ids (server -> client). */
namespace sip
{
constexpr std::uint8_t STANDARD = 0x32, STANDARD_MOVING = 0x33, CONFIG = 0x20, SIMSTAT = 0x62;
}

/** What the raw numbers of a SIP mean for a robot subtype (the client multiplies). */
struct Conversions
{
    double distance{1.0};       //!< mm per position unit
    double angle{0.001534};     //!< rad per heading unit (2π/4096)
    double velocity{1.0};       //!< mm/s per wheel-speed unit
    double range{1.0};          //!< mm per sonar range unit
    double vel2_divisor{20.0};  //!< mm/s per VEL2 unit
    double diff{0.0056};        //!< rad/s per mm/s of wheel speed difference, halved
};

/** The conversions for a subtype, as ARIA's parameter tables give them ("p2dx", "p3dx",
 *  "p3dx-sh", ...), or the unit conversions when unknown. */
Conversions conversionsFor(const std::string& subtype);

/** The identity the server reports in its answer to SYNC2. */
struct Identity
{
    std::string name{"MARCO"};
    std::string type{"Pioneer"};
    std::string subtype{"p2dx"};
};
Packet sync2Reply(const Identity& id);
/** The three strings of a SYNC2 answer; nullopt when malformed. */
std::optional<Identity> parseSync2Reply(const Packet& p);

/** The standard SIP, in raw units (see Conversions). */
struct StandardSip
{
    bool moving{false};   //!< id 0x33 instead of 0x32
    unsigned x{0}, y{0};  //!< 15 bits, wrapping
    int heading{0};       //!< angle units, -2048 to 2047
    int left_velocity{0}, right_velocity{0};
    unsigned battery{130};  //!< decivolts
    bool left_stall{false}, right_stall{false};
    std::uint8_t front_bumpers{0}, rear_bumpers{0};  //!< 7 bits each
    int control{0};
    unsigned flags{0};  //!< bit 0 motors on, bits 1-4 sonar arrays on
    unsigned compass{0};
    struct Sonar
    {
        int number{0};
        unsigned range{0};
    };
    std::vector<Sonar> sonars;
    // the optional tail, as far as this project sends it
    unsigned battery_x10{0};              //!< decivolts again (the "real" voltage)
    int rotational_velocity{0};           //!< 0.1 deg/s
    bool has_rotational_velocity{false};  //!< decoded: the SIP carried it (older ones do not)
};
constexpr unsigned kFlagMotors = 0x01, kFlagSonars = 0x1E;

Packet encodeSip(const StandardSip& s);
/** nullopt when the packet is not a standard SIP or is cut short. */
std::optional<StandardSip> decodeSip(const Packet& p);

/** The CONFIG reply (0x20), the fields a client needs; the others are sent as zeros. */
struct ConfigReply
{
    std::string type{"Pioneer"}, subtype{"p2dx"}, serial{"MARCO-SIM"}, name{"MARCO"};
    unsigned rot_vel_top{360}, trans_vel_top{1600}, rot_accel_top{300},
        trans_accel_top{1000};  //!< deg/s, mm/s
    unsigned sip_cycle_ms{100};
    bool front_sonar{true}, rear_sonar{true};
    unsigned low_battery_dv{115};
    unsigned watchdog_ms{2000};
    unsigned rot_vel_max{100}, trans_vel_max{750};
    unsigned rot_accel{100}, rot_decel{100}, trans_accel{300}, trans_decel{300};
};
Packet encodeConfig(const ConfigReply& c);
std::optional<ConfigReply> decodeConfig(const Packet& p);

/** The serial number MobileSim (and marco-sim) put in the CONFIG reply: a client tells a
 *  simulator from a real robot by it, as MobileSim's manual suggests. */
constexpr const char* kSimulatorSerial = "SIM";

/** MobileSim's simulator commands and packets, as its manual and ARIA's ArCommands define
 *  them. SIM_SET_POSE (224): a type byte (ignored), then the true pose as three 4-byte
 *  integers, x and y in mm and the heading in degrees; the odometry does not change.
 *  SIM_STAT (237): none or 1 asks for one SIMSTAT packet, 2 for one before every SIP, 0 stops.
 *  SIMSTAT (0x62): two reserved bytes, 4 bytes of flags (bit 0: a map), the simulated, real and
 *  last measured loop intervals (ms, 2 bytes each), the true x, y, z (mm) and heading (degrees),
 *  4 bytes each, then geographic position and odometry error fields (sent as zeros). */
struct SimPose
{
    std::int32_t x_mm{0}, y_mm{0}, theta_deg{0};
};
Packet simSetPose(const SimPose& pose);
/** nullopt when not SIM_SET_POSE or cut short. */
std::optional<SimPose> parseSimSetPose(const Packet& p);

struct SimStat
{
    std::uint32_t flags{1};
    unsigned sim_interval_ms{10}, real_interval_ms{10}, last_interval_ms{10};
    SimPose truth;  //!< the robot's true pose
    std::int32_t z_mm{0};
};
Packet encodeSimStat(const SimStat& s);
/** nullopt when not a SIMSTAT packet or cut short before the true pose. */
std::optional<SimStat> decodeSimStat(const Packet& p);

}  // namespace marco::pioneer
