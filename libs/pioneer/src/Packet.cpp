// SPDX-License-Identifier: BSD-3-Clause
#include <marco/pioneer/Packet.h>

#include <algorithm>
#include <stdexcept>

namespace marco::pioneer
{
std::uint16_t checksum(const std::uint8_t* bytes, std::size_t count)
{
    unsigned sum = 0;
    std::size_t i = 0;
    for (; i + 1 < count; i += 2)
    {
        sum = (sum + (static_cast<unsigned>(bytes[i]) << 8 | bytes[i + 1])) & 0xFFFFu;
    }
    if (i < count)
    {
        sum ^= bytes[i];
    }
    return static_cast<std::uint16_t>(sum);
}

std::vector<std::uint8_t> encode(const Packet& p)
{
    if (p.data.size() > kMaxData)
    {
        throw std::length_error("a Pioneer packet carries at most " + std::to_string(kMaxData) +
                                " data bytes, not " + std::to_string(p.data.size()));
    }
    // header, byte count, id, data, checksum: allocated once at its final size
    const std::size_t n = p.data.size();
    std::vector<std::uint8_t> frame(n + 6);
    frame[0] = kHeader1;
    frame[1] = kHeader2;
    frame[2] = static_cast<std::uint8_t>(n + 3);
    frame[3] = p.id;
    std::copy(p.data.begin(), p.data.end(), frame.begin() + 4);
    const std::uint16_t sum = checksum(frame.data() + 3, n + 1);
    frame[n + 4] = static_cast<std::uint8_t>(sum >> 8);
    frame[n + 5] = static_cast<std::uint8_t>(sum & 0xFF);
    return frame;
}

Packet command(std::uint8_t id)
{
    return {id, {}};
}

Packet command(std::uint8_t id, int value)
{
    value = std::clamp(value, -kMaxIntArgument, kMaxIntArgument);
    Packet p{id, {value < 0 ? kArgNegativeInt : kArgInt}};
    DataWriter(p.data).u16(static_cast<unsigned>(value < 0 ? -value : value));
    return p;
}

Packet command(std::uint8_t id, const std::string& text)
{
    const std::string t = text.substr(0, kMaxData - 3);
    Packet p{id, {kArgString, static_cast<std::uint8_t>(t.size())}};
    p.data.insert(p.data.end(), t.begin(), t.end());
    p.data.push_back(0);
    return p;
}

Argument argument(const Packet& p)
{
    Argument a;
    if (p.data.empty())
    {
        return a;
    }
    DataReader r(p.data);
    const unsigned type = r.u8();
    if (type == kArgInt || type == kArgNegativeInt)
    {
        const int magnitude = static_cast<int>(r.u16());
        a.kind = r.ok() ? Argument::Kind::Int : Argument::Kind::Invalid;
        a.value = type == kArgInt ? magnitude : -magnitude;
        return a;
    }
    if (type == kArgString)
    {
        const unsigned n = r.u8();
        if (!r.ok() || r.left() < n)
        {
            a.kind = Argument::Kind::Invalid;
            return a;
        }
        a.kind = Argument::Kind::String;
        for (unsigned k = 0; k < n; ++k)
        {
            a.text.push_back(static_cast<char>(r.u8()));
        }
        return a;
    }
    a.kind = Argument::Kind::Invalid;
    return a;
}

void DataWriter::u16(unsigned v)
{
    u8(v & 0xFFu);
    u8((v >> 8) & 0xFFu);
}

void DataWriter::u32(std::uint32_t v)
{
    u16(v & 0xFFFFu);
    u16(v >> 16);
}

void DataWriter::str(const std::string& s)
{
    m_out.insert(m_out.end(), s.begin(), s.end());
    m_out.push_back(0);
}

unsigned DataReader::u8()
{
    if (m_pos >= m_in.size())
    {
        m_ok = false;
        return 0;
    }
    return m_in[m_pos++];
}

int DataReader::s8()
{
    return static_cast<std::int8_t>(u8());
}

unsigned DataReader::u16()
{
    const unsigned lo = u8();
    return lo | u8() << 8;
}

int DataReader::s16()
{
    return static_cast<std::int16_t>(u16());
}

std::uint32_t DataReader::u32()
{
    const std::uint32_t lo = u16();
    return lo | static_cast<std::uint32_t>(u16()) << 16;
}

std::string DataReader::str()
{
    std::string s;
    while (true)
    {
        if (m_pos >= m_in.size())
        {
            m_ok = false;  // no terminator
            return s;
        }
        const char c = static_cast<char>(m_in[m_pos++]);
        if (c == '\0')
        {
            return s;
        }
        s.push_back(c);
    }
}

std::vector<Packet> PacketParser::feed(const std::uint8_t* bytes, std::size_t count)
{
    std::vector<Packet> out;
    m_buffer.insert(m_buffer.end(), bytes, bytes + count);
    std::size_t start = 0;  // the buffer's bytes before this are done with
    while (start < m_buffer.size())
    {
        // a header
        if (m_buffer[start] != kHeader1)
        {
            ++m_stats.garbage;
            ++start;
            continue;
        }
        if (start + 1 >= m_buffer.size())
        {
            break;  // wait for more
        }
        if (m_buffer[start + 1] != kHeader2)
        {
            ++m_stats.garbage;
            ++start;
            continue;
        }
        if (start + 2 >= m_buffer.size())
        {
            break;
        }
        const std::size_t n = m_buffer[start + 2];
        if (n < 3 || n > kMaxCount)
        {
            ++m_stats.bad_length;
            ++start;  // the search resumes right after this header byte
            continue;
        }
        if (start + 3 + n > m_buffer.size())
        {
            break;
        }
        const std::uint8_t* body = m_buffer.data() + start + 3;  // id .. checksum
        const std::uint16_t sum = static_cast<std::uint16_t>(body[n - 2] << 8 | body[n - 1]);
        if (checksum(body, n - 2) != sum)
        {
            ++m_stats.bad_checksum;
            ++start;
            continue;
        }
        out.push_back({body[0], std::vector<std::uint8_t>(body + 1, body + n - 2)});
        ++m_stats.packets;
        start += 3 + n;
    }
    m_buffer.erase(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(start));
    return out;
}

void PacketParser::expire()
{
    if (!m_buffer.empty())
    {
        ++m_stats.truncated;
        m_buffer.clear();
    }
}

}  // namespace marco::pioneer
