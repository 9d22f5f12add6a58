// SPDX-License-Identifier: BSD-3-Clause
// The robot's side of one Pioneer connection, serving any Robot (the simulator in marco-sim):
// the SYNC0/SYNC1/SYNC2 handshake, OPEN and CLOSE, the motion, configuration and sonar
// commands, a standard SIP every 100 ms of robot time with the sonar readings that changed,
// and the watchdog that stops the robot when the client falls silent. No transport and no
// clock of its own: bytes go in and out as values and time is the robot's, so it can be
// tested in lockstep.
//
// As MobileSim does (ServerParams::simulator): the CONFIG reply's serial number is "SIM",
// SIM_SET_POSE places the robot (Robot::placeAt; the odometry does not notice) and SIM_STAT
// asks for SIMSTAT packets with its true pose.
//
// Bad bytes (checksums, lengths, truncation, garbage) and bad arguments (malformed, beyond the
// protocol's 16-bit range, a placement beyond robot::kMaxCoordinate) are counted and dropped;
// they never move the robot. A client that sends max_garbage_bytes without one good packet is
// no Pioneer client (a flood): its session ends, so the robot is free for the next one.
#pragma once

#include <marco/pioneer/Packet.h>
#include <marco/pioneer/Protocol.h>
#include <marco/robot/Robot.h>

#include <cstdint>
#include <vector>

namespace marco::pioneer
{
struct ServerParams
{
    Identity identity;       //!< what SYNC2 answers (name, type, subtype)
    double sip_period{0.1};  //!< s of robot time between SIPs
    double watchdog{2.0};    //!< s without any packet before the robot is stopped
    double client_timeout{
        8.0};                   //!< s without any packet before the session ends (ARIA's own limit)
    double frame_timeout{0.1};  //!< s: a frame with a gap this long is dropped as truncated
    /** Bytes received without one good packet before the session ends as a flood (64 KiB: a
     *  serial link's noise is a few bytes; ARIA sends a packet every 100 ms or so). */
    std::size_t max_garbage_bytes{65536};
    /** TcpServer: bytes read from a client per poll at most (4 KiB; a flood is throttled to
     *  this per poll, so the simulation and its timers keep running). */
    std::size_t max_read_per_poll{4096};
    /** TcpServer: bytes that may wait for a client that does not read before it is dropped
     *  (64 KiB, about a minute of SIPs; the server never waits for a client to read). */
    std::size_t max_unsent_bytes{65536};
    /** Answer as a simulator (MobileSim's CONFIG serial "SIM", SIM_SET_POSE, SIM_STAT). */
    bool simulator{true};
    /** ms, what SIMSTAT reports: simulated and wall-clock time of one simulation step. */
    unsigned sim_interval_ms{10}, real_interval_ms{10};
};

class ServerSession
{
public:
    enum class State
    {
        Syncing,  //!< before SYNC2 was answered
        Synced,   //!< waiting for OPEN
        Open,     //!< SIPs flow
        Closed
    };

    ServerSession(robot::Robot& robot, const ServerParams& params = {});

    /** Bytes from the client, arrived at robot time `now` (s). */
    void receive(const std::uint8_t* bytes, std::size_t count, double now);
    /** Time passes: SIPs when due, the watchdog, and the end of a session whose client has
     *  said nothing for client_timeout. */
    void tick(double now);
    /** What to send to the client, since the last call. */
    std::vector<std::uint8_t> takeOutput();

    State state() const { return m_state; }
    const ParseStats& parseStats() const { return m_parser.stats(); }
    std::uint64_t badCommands() const { return m_badCommands; }          //!< malformed arguments
    std::uint64_t ignoredCommands() const { return m_ignoredCommands; }  //!< unknown numbers
    std::uint64_t watchdogStops() const { return m_watchdogStops; }
    std::uint64_t sipsSent() const { return m_sips; }
    std::uint64_t simStatsSent() const { return m_simStats; }
    /** The session ended because the client flooded it with bytes that are no packets. */
    bool flooded() const { return m_flooded; }

private:
    void handle(const Packet& p, double now);
    void execute(const Packet& p);
    void send(const Packet& p);
    StandardSip makeSip();
    void sendSimStat();

    robot::Robot& m_robot;
    ServerParams m_params;
    Conversions m_conv;
    PacketParser m_parser;
    State m_state{State::Syncing};
    std::vector<std::uint8_t> m_out;
    double m_lastPacket{0}, m_lastBytes{0}, m_nextSip{0}, m_lastSipTime{-1};
    bool m_watchdogTripped{false};
    bool m_ticked{false};
    int m_bumpStall{0};             //!< BUMPSTALL: 1 front, 2 rear, 3 both
    bool m_simStatEverySip{false};  //!< SIM_STAT 2
    std::size_t m_bytesWithoutPacket{0};
    bool m_flooded{false};
    std::uint64_t m_badCommands{0}, m_ignoredCommands{0}, m_watchdogStops{0}, m_sips{0},
        m_simStats{0};
};

}  // namespace marco::pioneer
