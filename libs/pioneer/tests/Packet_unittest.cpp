// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/pioneer/Packet.h>
#include <marco/pioneer/Protocol.h>

#include <random>

using namespace marco::pioneer;
using Bytes = std::vector<std::uint8_t>;

// Frames worked out by hand from the checksum rule (pairs high byte first, summed mod 2^16,
// an odd last byte XORed in, sent high byte first).
TEST(Packet, ChecksumVectors)
{
    EXPECT_EQ(encode(command(cmd::SYNC0)), (Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}));
    EXPECT_EQ(encode(command(cmd::SYNC2)), (Bytes{0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02}));
    EXPECT_EQ(encode(command(cmd::VEL, 200)),
              (Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xC8, 0x00, 0xD3, 0x3B}));
    EXPECT_EQ(encode(command(cmd::VEL, -200)),
              (Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x1B, 0xC8, 0x00, 0xD3, 0x1B}));
    EXPECT_EQ(encode(command(cmd::VEL, 1000)),
              (Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xE8, 0x03, 0xF3, 0x3E}));
    EXPECT_EQ(encode(command(cmd::RVEL, -15)),
              (Bytes{0xFA, 0xFB, 0x06, 0x15, 0x1B, 0x0F, 0x00, 0x24, 0x1B}));
    EXPECT_EQ(encode(command(cmd::OPEN, 1)),
              (Bytes{0xFA, 0xFB, 0x06, 0x01, 0x3B, 0x01, 0x00, 0x02, 0x3B}));
    // an odd number of checksummed bytes: the last one is XORed into the low byte
    EXPECT_EQ(encode(Packet{cmd::SAY, {0x2B, 0x02, 0x0A, 0x40}}),
              (Bytes{0xFA, 0xFB, 0x07, 0x0F, 0x2B, 0x02, 0x0A, 0x40, 0x11, 0x75}));
    const Bytes sync2 = {0xFA, 0xFB, 0x16, 0x02, 0x4D, 0x79, 0x42, 0x6F, 0x74,
                         0x00, 0x50, 0x69, 0x6F, 0x6E, 0x65, 0x65, 0x72, 0x00,
                         0x70, 0x33, 0x64, 0x78, 0x00, 0xD4, 0x6D};
    EXPECT_EQ(encode(sync2Reply({"MyBot", "Pioneer", "p3dx"})), sync2);
}

TEST(Packet, ArgumentsRoundTrip)
{
    for (const int v : {0, 1, -1, 200, -200, 32767, -32767})
    {
        const Argument a = argument(command(cmd::VEL, v));
        EXPECT_EQ(a.kind, Argument::Kind::Int);
        EXPECT_EQ(a.value, v);
    }
    EXPECT_EQ(argument(command(cmd::VEL, 100000)).value, 32767) << "clamped";
    EXPECT_EQ(argument(command(cmd::PULSE)).kind, Argument::Kind::None);
    const Argument s = argument(command(cmd::SAY, std::string("hello")));
    EXPECT_EQ(s.kind, Argument::Kind::String);
    EXPECT_EQ(s.text, "hello");
    EXPECT_EQ(argument(Packet{cmd::VEL, {0x3B, 0x01}}).kind, Argument::Kind::Invalid)
        << "cut short";
    EXPECT_EQ(argument(Packet{cmd::VEL, {0x77, 0x01, 0x00}}).kind, Argument::Kind::Invalid)
        << "unknown type";
    EXPECT_THROW(encode(Packet{1, Bytes(kMaxData + 1, 0)}), std::length_error);
}

TEST(Packet, SipRoundTripAndLayout)
{
    StandardSip s;
    s.x = 1000;
    s.y = 500;
    s.heading = 1024;
    s.left_velocity = s.right_velocity = 100;
    s.battery = 130;
    s.front_bumpers = 0b00100;
    s.right_stall = true;
    s.flags = kFlagMotors | kFlagSonars;
    s.sonars = {{3, 1500}, {11, 4000}};
    s.battery_x10 = 130;
    s.rotational_velocity = -125;
    const Packet p = encodeSip(s);
    EXPECT_EQ(p.id, sip::STANDARD);
    // x, y, heading, wheels, battery little-endian, then stall and bumpers
    EXPECT_EQ(p.data[0], 0xE8);
    EXPECT_EQ(p.data[1], 0x03);
    EXPECT_EQ(p.data[10], 130);
    EXPECT_EQ(p.data[11], 0x00) << "low byte: left stall, rear bumpers";
    EXPECT_EQ(p.data[12], 0x09) << "high byte: right stall (bit 0), front bumper 2 (bit 3)";
    const auto back = decodeSip(p);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->x, 1000u);
    EXPECT_EQ(back->heading, 1024);
    EXPECT_EQ(back->front_bumpers, 0b00100);
    EXPECT_TRUE(back->right_stall);
    EXPECT_FALSE(back->left_stall);
    ASSERT_EQ(back->sonars.size(), 2u);
    EXPECT_EQ(back->sonars[1].number, 11);
    EXPECT_EQ(back->sonars[1].range, 4000u);
    EXPECT_EQ(back->rotational_velocity, -125);
    Packet cut = p;
    cut.data.resize(20);
    EXPECT_FALSE(decodeSip(cut)) << "sonar readings cut off";
    EXPECT_FALSE(decodeSip(command(cmd::VEL, 3)));
}

TEST(Packet, ConfigAndIdentityRoundTrip)
{
    ConfigReply c;
    c.trans_vel_max = 900;
    c.rot_decel = 77;
    const auto back = decodeConfig(encodeConfig(c));
    ASSERT_TRUE(back);
    EXPECT_EQ(back->subtype, "p2dx");
    EXPECT_EQ(back->trans_vel_max, 900u);
    EXPECT_EQ(back->rot_decel, 77u);
    EXPECT_EQ(back->watchdog_ms, 2000u);
    const auto id = parseSync2Reply(sync2Reply({"A", "B", "C"}));
    ASSERT_TRUE(id);
    EXPECT_EQ(id->subtype, "C");
    EXPECT_FALSE(parseSync2Reply(Packet{cmd::SYNC2, {'A', 0, 'B'}})) << "a string without its end";
}

TEST(Packet, ConversionsPerSubtype)
{
    EXPECT_DOUBLE_EQ(conversionsFor("p2dx").distance, 0.84);
    EXPECT_DOUBLE_EQ(conversionsFor("P2DX").range, 0.268);
    EXPECT_DOUBLE_EQ(conversionsFor("p3dx").distance, 0.485);
    EXPECT_DOUBLE_EQ(conversionsFor("p3dx").range, 1.0);
    EXPECT_DOUBLE_EQ(conversionsFor("unknown").distance, 1.0);
}

TEST(PacketParser, SplitsAStreamFedInPieces)
{
    Bytes stream;
    for (int v = -3; v <= 3; ++v)
    {
        const Bytes f = encode(command(cmd::VEL, 100 * v));
        stream.insert(stream.end(), f.begin(), f.end());
    }
    PacketParser parser;
    std::vector<Packet> got;
    for (std::size_t k = 0; k < stream.size(); k += 3)  // three bytes at a time
    {
        const auto part =
            parser.feed(stream.data() + k, std::min<std::size_t>(3, stream.size() - k));
        got.insert(got.end(), part.begin(), part.end());
    }
    ASSERT_EQ(got.size(), 7u);
    EXPECT_EQ(argument(got[0]).value, -300);
    EXPECT_EQ(argument(got[6]).value, 300);
    EXPECT_EQ(parser.stats().errors(), 0u);
}

TEST(PacketParser, DropsAndCountsBadFramesKeepingTheGoodOnesBehind)
{
    const Bytes good = encode(command(cmd::VEL, 250));
    Bytes badSum = good;
    badSum.back() ^= 0x01;
    Bytes badLength = good;
    badLength[2] = 250;
    Bytes truncated(good.begin(), good.begin() + 5);
    Bytes stream = {0x00, 0x13, 0xFA, 0x42};  // garbage, and a header byte not followed by 0xFB
    for (const Bytes* part : std::initializer_list<const Bytes*>{&good, &badSum, &good, &badLength,
                                                                 &good, &truncated, &good})
    {
        stream.insert(stream.end(), part->begin(), part->end());
    }
    PacketParser parser;
    const auto got = parser.feed(stream.data(), stream.size());
    EXPECT_EQ(got.size(), 4u) << "every good frame, even right behind a broken one";
    for (const auto& p : got)
    {
        EXPECT_EQ(argument(p).value, 250);
    }
    const ParseStats& s = parser.stats();
    EXPECT_EQ(s.packets, 4u);
    EXPECT_GE(s.bad_checksum, 1u);
    EXPECT_EQ(s.bad_length, 1u);
    EXPECT_GE(s.garbage, 3u);
    // a frame cut off at the end of the stream
    parser.feed(truncated.data(), truncated.size());
    EXPECT_TRUE(parser.midFrame());
    parser.expire();
    EXPECT_EQ(parser.stats().truncated, 1u);
}

TEST(PacketParser, RandomBytesNeverMakePacketsByAccidentOften)
{
    // 1 MB of seeded noise: the parser survives, and what it accepts passed the checksum
    std::mt19937 rng(3);
    Bytes noise(1 << 20);
    for (auto& b : noise)
    {
        b = static_cast<std::uint8_t>(rng());
    }
    PacketParser parser;
    const auto got = parser.feed(noise.data(), noise.size());
    EXPECT_LT(got.size(), 20u);
    for (const auto& p : got)
    {
        const Bytes frame = encode(p);
        EXPECT_EQ(checksum(frame.data() + 3, frame.size() - 5),
                  static_cast<std::uint16_t>(frame[frame.size() - 2] << 8 | frame.back()));
    }
    EXPECT_GT(parser.stats().garbage, noise.size() / 2);
}
