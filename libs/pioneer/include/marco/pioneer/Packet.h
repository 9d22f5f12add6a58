// SPDX-License-Identifier: BSD-3-Clause
// Pioneer client-server packets (ARCOS/P2OS), as documented in the Pioneer manuals and as the
// open-source ARIA library speaks them; written here from those facts.
//
// Frame: 0xFA 0xFB, a count of the bytes that follow (the id, the data and the two checksum
// bytes: 3 to 200), the id, the data, and a checksum over id and data: the bytes taken in pairs
// (first byte high) and added modulo 2^16, an odd last byte XORed into the low byte; sent high
// byte first. Numbers inside packets are little-endian.
//
// Command arguments: none; an integer, after a type byte 0x3B (zero or positive) or 0x1B
// (negative, sent as its magnitude) as 2 bytes; or a string after 0x2B and a length byte.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace marco::pioneer
{
constexpr std::uint8_t kHeader1 = 0xFA, kHeader2 = 0xFB;
constexpr std::size_t kMaxCount = 200;  //!< the most bytes after the count byte
constexpr std::size_t kMaxData = kMaxCount - 3;

constexpr std::uint8_t kArgInt = 0x3B, kArgNegativeInt = 0x1B, kArgString = 0x2B;

struct Packet
{
    std::uint8_t id{0};
    std::vector<std::uint8_t> data;  //!< after the id, before the checksum
    bool operator==(const Packet& o) const { return id == o.id && data == o.data; }
};

/** The checksum of the bytes from the id to the last data byte. */
std::uint16_t checksum(const std::uint8_t* bytes, std::size_t count);

/** The whole frame. Throws std::length_error when the data exceed kMaxData bytes. */
std::vector<std::uint8_t> encode(const Packet& p);

// client -> server commands
Packet command(std::uint8_t id);
/** The largest magnitude of an integer argument: a sign and 15 bits (robot::Robot's commands
 *  are held to the same, robot::kMaxCommandArgument). */
constexpr int kMaxIntArgument = 32767;

Packet command(std::uint8_t id, int value);  //!< value clamped to ±kMaxIntArgument
Packet command(std::uint8_t id, const std::string& text);

/** A command's argument as the server reads it. */
struct Argument
{
    enum class Kind
    {
        None,
        Int,
        String,
        Invalid
    } kind{Kind::None};
    int value{0};
    std::string text;
};
Argument argument(const Packet& p);

/** Little-endian reading and writing of packet data; a reader past the end is invalid. */
class DataWriter
{
public:
    explicit DataWriter(std::vector<std::uint8_t>& out) : m_out(out) {}
    void u8(unsigned v) { m_out.push_back(static_cast<std::uint8_t>(v)); }
    void s8(int v) { u8(static_cast<unsigned>(v) & 0xFFu); }
    void u16(unsigned v);
    void s16(int v) { u16(static_cast<unsigned>(v) & 0xFFFFu); }
    void u32(std::uint32_t v);
    void s32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void str(const std::string& s);  //!< NUL-terminated

private:
    std::vector<std::uint8_t>& m_out;
};

class DataReader
{
public:
    explicit DataReader(const std::vector<std::uint8_t>& in) : m_in(in) {}
    unsigned u8();
    int s8();
    unsigned u16();
    int s16();
    std::uint32_t u32();
    std::int32_t s32() { return static_cast<std::int32_t>(u32()); }
    std::string str();
    std::size_t left() const { return m_pos <= m_in.size() ? m_in.size() - m_pos : 0; }
    /** False once a read ran past the end (such reads give 0). */
    bool ok() const { return m_ok; }

private:
    const std::vector<std::uint8_t>& m_in;
    std::size_t m_pos{0};
    bool m_ok{true};
};

/** Bad input met while parsing a byte stream: every frame that fails is dropped and counted. */
struct ParseStats
{
    std::uint64_t packets{0};  //!< good frames
    std::uint64_t bad_checksum{0};
    std::uint64_t bad_length{0};  //!< a count byte below 3 or above 200
    std::uint64_t truncated{0};   //!< a frame cut off (the stream paused or ended within it)
    std::uint64_t garbage{0};     //!< bytes skipped while looking for a header
    std::uint64_t errors() const { return bad_checksum + bad_length + truncated + garbage; }
};

/** Splits a byte stream into packets. A frame that fails its checks is dropped, and the search
 *  for the next header resumes one byte after the failed one, so a good frame right behind a
 *  broken one is not lost. */
class PacketParser
{
public:
    /** Adds bytes; returns the complete, valid packets they finish. */
    std::vector<Packet> feed(const std::uint8_t* bytes, std::size_t count);
    /** The stream paused or ended: a frame in progress is counted as truncated and dropped. */
    void expire();
    bool midFrame() const { return !m_buffer.empty(); }
    const ParseStats& stats() const { return m_stats; }

private:
    std::vector<std::uint8_t> m_buffer;  //!< from a header candidate on
    ParseStats m_stats;
};

}  // namespace marco::pioneer
