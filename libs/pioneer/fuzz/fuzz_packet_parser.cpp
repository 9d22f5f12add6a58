// SPDX-License-Identifier: BSD-3-Clause
// Any bytes from the network: the parser must not crash, and whatever it accepts must decode
// without reading out of bounds and re-encode to the frame it came from.
#include <marco/pioneer/Packet.h>
#include <marco/pioneer/Protocol.h>

#include <cstdlib>

using namespace marco::pioneer;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0)
    {
        return 0;
    }
    // the first byte picks how the stream is cut into reads
    const std::size_t piece = 1 + data[0] % 16;
    PacketParser parser;
    for (std::size_t k = 1; k < size; k += piece)
    {
        for (const Packet& p : parser.feed(data + k, std::min(piece, size - k)))
        {
            (void)argument(p);
            (void)decodeSip(p);
            (void)decodeConfig(p);
            (void)parseSync2Reply(p);
            (void)decodeSimStat(p);
            (void)parseSimSetPose(p);
            const auto frame = encode(p);
            PacketParser again;
            const auto back = again.feed(frame.data(), frame.size());
            if (back.size() != 1 || !(back.front() == p))
            {
                std::abort();
            }
        }
    }
    parser.expire();
    return 0;
}
