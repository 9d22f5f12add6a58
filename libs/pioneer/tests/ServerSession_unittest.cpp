// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/pioneer/ServerSession.h>
#include <marco/sim/Simulator.h>

#include <random>

using namespace marco;
using namespace marco::pioneer;
using Bytes = std::vector<std::uint8_t>;

namespace
{
map::World room()
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 10, 10);
    return w;
}

/** A simulator and the server session in front of it, stepped together. */
struct Rig
{
    sim::Simulator sim{room(), {}, mrpt::math::TPose2D(5, 5, 0)};
    ServerSession session{sim};
    std::vector<Packet> received;  // what the server sent, parsed
    PacketParser parser;

    void feed(const Packet& p) { feed(encode(p)); }
    void feed(const Bytes& b)
    {
        session.receive(b.data(), b.size(), sim.state().time);
        drain();
    }
    void drain()
    {
        const Bytes out = session.takeOutput();
        const auto got = parser.feed(out.data(), out.size());
        received.insert(received.end(), got.begin(), got.end());
    }
    /** Simulated seconds; a talking client sends PULSE every half second, as ARIA does. */
    void run(double seconds, bool client_talks = true)
    {
        for (int k = 0; k < static_cast<int>(std::lround(seconds / 0.01)); ++k)
        {
            if (client_talks && k % 50 == 49)
            {
                feed(command(cmd::PULSE));
            }
            sim.update(0.01);
            session.tick(sim.state().time);
            drain();
        }
    }
    void open()
    {
        feed(command(cmd::SYNC0));
        feed(command(cmd::SYNC1));
        feed(command(cmd::SYNC2));
        feed(command(cmd::OPEN, 1));
    }
    std::optional<StandardSip> lastSip() const
    {
        for (auto it = received.rbegin(); it != received.rend(); ++it)
        {
            if (auto s = decodeSip(*it))
            {
                return s;
            }
        }
        return std::nullopt;
    }
};
}  // namespace

TEST(ServerSession, HandshakeThenSipsEveryCycle)
{
    Rig r;
    r.feed(command(cmd::SYNC0));
    ASSERT_EQ(r.received.size(), 1u);
    EXPECT_EQ(r.received[0], command(cmd::SYNC0)) << "echoed";
    r.feed(command(cmd::SYNC1));
    r.feed(command(cmd::SYNC2));
    ASSERT_EQ(r.received.size(), 3u);
    const auto id = parseSync2Reply(r.received[2]);
    ASSERT_TRUE(id);
    EXPECT_EQ(id->type, "Pioneer");
    EXPECT_EQ(id->subtype, "p2dx");
    r.run(0.5);
    EXPECT_EQ(r.session.sipsSent(), 0u) << "no SIP before OPEN";
    r.feed(command(cmd::OPEN, 1));
    EXPECT_EQ(r.session.state(), ServerSession::State::Open);
    r.run(1.0);
    EXPECT_NEAR(static_cast<double>(r.session.sipsSent()), 10.0, 1.0) << "every 100 ms";
    const auto sip = r.lastSip();
    ASSERT_TRUE(sip);
    EXPECT_TRUE(sip->flags & kFlagMotors);
    EXPECT_GT(sip->sonars.size(), 0u) << "the sonars that fired since the last SIP";
    EXPECT_LE(sip->sonars.size(), 8u);
}

TEST(ServerSession, CommandsDriveTheRobot)
{
    Rig r;
    r.open();
    r.feed(command(cmd::VEL, 300));
    r.run(2.0);
    auto sip = r.lastSip();
    ASSERT_TRUE(sip);
    EXPECT_EQ(sip->left_velocity, 300);
    EXPECT_EQ(sip->right_velocity, 300);
    r.feed(command(cmd::STOP));
    r.feed(command(cmd::RVEL, -30));
    r.run(2.0);
    sip = r.lastSip();
    EXPECT_NEAR(sip->rotational_velocity, -300, 5) << "0.1 deg/s units";
    EXPECT_GT(sip->left_velocity, 0) << "turning clockwise on the spot";
    EXPECT_EQ(sip->left_velocity, -sip->right_velocity);
    r.feed(command(cmd::CONFIG, 1));
    bool config = false;
    for (const auto& p : r.received)
    {
        if (const auto c = decodeConfig(p))
        {
            config = true;
            EXPECT_EQ(c->trans_vel_max, 750u);
            EXPECT_EQ(c->watchdog_ms, 2000u);
        }
    }
    EXPECT_TRUE(config);
    r.feed(command(cmd::ENABLE, 0));
    r.run(0.2);
    EXPECT_FALSE(r.lastSip()->flags & kFlagMotors);
}

TEST(ServerSession, GarbageAndBadFramesNeverMoveTheRobot)
{
    Rig r;
    r.open();
    std::mt19937 rng(11);
    Bytes noise(20000);
    for (auto& b : noise)
    {
        b = static_cast<std::uint8_t>(rng());
    }
    Bytes badVel = encode(command(cmd::VEL, 500));
    badVel.back() ^= 0x5A;  // wrong checksum
    Bytes shortVel = encode(command(cmd::VEL, 500));
    shortVel.resize(6);  // truncated
    r.feed(noise);
    r.feed(badVel);
    r.feed(shortVel);
    r.run(0.5);                                           // (the pause lets the cut frame expire)
    r.feed(Packet{cmd::VEL, {kArgString, 3, 'a', 'b'}});  // a malformed argument
    r.feed(Packet{cmd::VEL, {kArgString, 1, 'x', 0}});    // a string where a number belongs
    r.run(1.0);
    EXPECT_NEAR(r.sim.groundTruth().x, 5.0, 1e-9) << "not a millimetre";
    EXPECT_GT(r.session.parseStats().garbage, 1000u);
    EXPECT_GE(r.session.parseStats().bad_checksum, 1u);
    EXPECT_EQ(r.session.badCommands(), 2u);
    // and it still obeys good commands
    r.feed(command(cmd::VEL, 200));
    r.run(1.0);
    EXPECT_GT(r.sim.groundTruth().x, 5.05);
}

TEST(ServerSession, WatchdogStopsASilentClient)
{
    Rig r;
    r.open();
    r.feed(command(cmd::VEL, 300));
    r.run(1.5);
    EXPECT_GT(r.sim.state().velocity, 0.25);
    r.run(3.0, /*client_talks=*/false);
    EXPECT_EQ(r.session.watchdogStops(), 1u);
    EXPECT_NEAR(r.sim.state().velocity, 0.0, 1e-9);
    r.feed(command(cmd::PULSE));
    r.feed(command(cmd::VEL, 300));
    r.run(1.5);
    EXPECT_GT(r.sim.state().velocity, 0.25) << "obeys again once it speaks";
}

TEST(ServerSession, Vel2CarriesBothWheels)
{
    Rig r;
    r.open();
    // left 10 units (200 mm/s) in the high byte, right 5 (100 mm/s) in the low byte
    r.feed(command(cmd::VEL2, (10 << 8) | 5));
    r.run(2.0);
    auto sip = r.lastSip();
    EXPECT_NEAR(sip->left_velocity, 200, 1);
    EXPECT_NEAR(sip->right_velocity, 100, 1);
    // left -10: the whole value is negative and travels as its magnitude
    r.feed(
        command(cmd::VEL2, static_cast<std::int16_t>(static_cast<std::uint16_t>((0xF6 << 8) | 5))));
    r.run(3.0);
    sip = r.lastSip();
    EXPECT_NEAR(sip->left_velocity, -200, 1);
    EXPECT_NEAR(sip->right_velocity, 100, 1);
}

// The bytes an ARIA client sends when it connects and drives, as documented for its
// ArRobot connection handler and state reflector: bare SYNC0, SYNC1, SYNC2; OPEN with int 1;
// CONFIG 1; BATTERYINFO 1; ENABLE 1 (when the user enables the motors); then VEL, RVEL and
// HEAD (possibly negative) and PULSE when idle. The server's answers, byte for byte.
TEST(ServerSession, AnswersAriasConnectionSequence)
{
    Rig r;
    const auto wire = [&](const Bytes& b)
    {
        r.received.clear();
        r.feed(b);
    };
    wire({0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00});
    ASSERT_EQ(r.received.size(), 1u);
    EXPECT_EQ(encode(r.received[0]), (Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}));
    wire({0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01});
    ASSERT_EQ(r.received.size(), 1u);
    EXPECT_EQ(encode(r.received[0]), (Bytes{0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01}));
    wire({0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02});
    ASSERT_EQ(r.received.size(), 1u);
    // name, type and subtype, each NUL-terminated; the subtype must be one ARIA has
    // parameters for
    EXPECT_EQ(r.received[0].data, (Bytes{'M', 'A', 'R', 'C', 'O', 0, 'P', 'i', 'o', 'n', 'e', 'e',
                                         'r', 0, 'p', '2', 'd', 'x', 0}));
    r.run(0.3);
    EXPECT_EQ(r.session.sipsSent(), 0u) << "a SIP during the sync would make ARIA start again";
    wire({0xFA, 0xFB, 0x06, 0x01, 0x3B, 0x01, 0x00, 0x02, 0x3B});  // OPEN 1
    wire({0xFA, 0xFB, 0x06, 0x12, 0x3B, 0x01, 0x00, 0x13, 0x3B});  // CONFIG 1
    ASSERT_EQ(r.received.size(), 1u);
    const auto config = decodeConfig(r.received[0]);
    ASSERT_TRUE(config);
    EXPECT_GT(config->trans_vel_max, 0u) << "zero limits would make ARIA clamp every command to 0";
    EXPECT_GT(config->rot_vel_top, 0u);
    wire(encode(command(cmd::BATTERYINFO, 1)));
    wire({0xFA, 0xFB, 0x06, 0x04, 0x3B, 0x01, 0x00, 0x05, 0x3B});  // ENABLE 1
    r.run(0.25);
    auto sip = r.lastSip();
    ASSERT_TRUE(sip);
    EXPECT_EQ(r.received.back().id, 0x32);
    EXPECT_EQ(sip->flags & kFlagSonars, kFlagSonars) << "ARIA assumes sonar on from the start";
    EXPECT_TRUE(sip->flags & kFlagMotors);
    wire({0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xC8, 0x00, 0xD3, 0x3B});  // VEL 200
    r.run(1.0);
    EXPECT_EQ(r.lastSip()->left_velocity, static_cast<int>(std::lround(200 / 1.0)));
    wire({0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00});                    // PULSE
    wire({0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0x00, 0x00, 0x0B, 0x3B});  // VEL 0
    wire(encode(command(cmd::HEAD, -90)));                         // a negative heading
    r.run(3.0);
    EXPECT_NEAR(r.sim.state().odometry.phi, -M_PI / 2, mrpt::DEG2RAD(1.0));
    // positions in the p2dx units ARIA will convert with (0.84 mm each)
    sip = r.lastSip();
    const double xMm = r.sim.state().odometry.x * 1000;
    EXPECT_NEAR(sip->x, static_cast<unsigned>(std::lround(xMm / 0.84)) & 0x7FFFu, 1.0);
    wire(encode(command(cmd::CLOSE, 1)));
    EXPECT_EQ(r.session.state(), ServerSession::State::Closed);
}

TEST(ServerSession, EndsTheSessionOfAClientGoneSilent)
{
    Rig r;
    r.open();
    r.feed(command(cmd::VEL, 300));
    r.run(1.0);
    r.run(9.0, /*client_talks=*/false);  // past the 8 s ARIA itself would wait
    EXPECT_EQ(r.session.state(), ServerSession::State::Closed)
        << "the robot is free for the next client";
    EXPECT_NEAR(r.sim.state().velocity, 0.0, 1e-9);

    Rig stranger;  // connects and never speaks the protocol
    stranger.run(9.0, /*client_talks=*/false);
    EXPECT_EQ(stranger.session.state(), ServerSession::State::Closed);
}
