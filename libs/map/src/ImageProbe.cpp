// SPDX-License-Identifier: BSD-3-Clause
#include <marco/map/ImageProbe.h>

#include <fstream>
#include <functional>

namespace marco::map
{
namespace
{
/** Bytes at an offset; fewer (or none) past the end. */
using ReadAt = std::function<std::string(std::uint64_t offset, std::size_t n)>;

std::uint32_t be16(const std::string& b, std::size_t i)
{
    return (static_cast<std::uint32_t>(static_cast<unsigned char>(b[i])) << 8) |
           static_cast<unsigned char>(b[i + 1]);
}

std::uint32_t be32(const std::string& b, std::size_t i)
{
    return (be16(b, i) << 16) | be16(b, i + 2);
}

std::uint32_t le16(const std::string& b, std::size_t i)
{
    return (static_cast<std::uint32_t>(static_cast<unsigned char>(b[i + 1])) << 8) |
           static_cast<unsigned char>(b[i]);
}

std::uint32_t le32(const std::string& b, std::size_t i)
{
    return (le16(b, i + 2) << 16) | le16(b, i);
}

std::optional<ImageSize> sized(std::uint64_t w, std::uint64_t h, const char* format)
{
    if (w == 0 || h == 0)
    {
        return std::nullopt;
    }
    return ImageSize{w, h, format};
}

std::optional<ImageSize> png(const ReadAt& read)
{
    // 8-byte signature, then the IHDR chunk: length (4), "IHDR", width (4), height (4), big-endian
    const std::string b = read(0, 24);
    if (b.size() < 24 || b.compare(12, 4, "IHDR") != 0)
    {
        return std::nullopt;
    }
    return sized(be32(b, 16), be32(b, 20), "PNG");
}

std::optional<ImageSize> pnm(const ReadAt& read)
{
    // "P1".."P6", then width and height in decimal, separated by blanks and '#' comments
    const std::string b = read(0, 4096);
    std::size_t i = 2;
    std::uint64_t values[2] = {0, 0};
    for (std::uint64_t& v : values)
    {
        while (i < b.size())
        {
            const char c = b[i];
            if (c == '#')
            {
                while (i < b.size() && b[i] != '\n' && b[i] != '\r')
                {
                    ++i;
                }
            }
            else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f')
            {
                ++i;
            }
            else
            {
                break;
            }
        }
        std::size_t digits = 0;
        while (i < b.size() && b[i] >= '0' && b[i] <= '9')
        {
            if (++digits > 12)
            {
                return std::nullopt;
            }
            v = v * 10 + static_cast<std::uint64_t>(b[i] - '0');
            ++i;
        }
        if (digits == 0)
        {
            return std::nullopt;
        }
    }
    return sized(values[0], values[1], "PNM");
}

std::optional<ImageSize> bmp(const ReadAt& read)
{
    // 14-byte file header; the DIB header's size at 14 tells the layout: 12 bytes (OS/2 core
    // header, 16-bit width and height at 18 and 20), else 32-bit width at 18 and height at 22
    // (negative for top-down rows), little-endian
    const std::string b = read(0, 26);
    if (b.size() < 22)
    {
        return std::nullopt;
    }
    const std::uint32_t dib = le32(b, 14);
    if (dib == 12)
    {
        return sized(le16(b, 18), le16(b, 20), "BMP");
    }
    if (dib < 40 || b.size() < 26)
    {
        return std::nullopt;
    }
    const auto w = static_cast<std::int32_t>(le32(b, 18));
    const auto h = static_cast<std::int32_t>(le32(b, 22));
    if (w <= 0 || h == 0 || h == INT32_MIN)
    {
        return std::nullopt;
    }
    return sized(static_cast<std::uint64_t>(w), static_cast<std::uint64_t>(h < 0 ? -h : h), "BMP");
}

std::optional<ImageSize> jpeg(const ReadAt& read)
{
    // Segments after SOI (FF D8): FF, marker, 2-byte big-endian length (itself included). The
    // frame header SOFn (C0-CF but C4 DHT, C8 JPG, CC DAC) holds precision (1), height (2),
    // width (2). Fill bytes FF may precede a marker; RSTn, TEM and SOI carry no length.
    std::uint64_t pos = 2;
    for (int segments = 0; segments < 10000; ++segments)
    {
        const std::string m = read(pos, 2);
        if (m.size() < 2 || static_cast<unsigned char>(m[0]) != 0xFF)
        {
            return std::nullopt;
        }
        const auto marker = static_cast<unsigned char>(m[1]);
        if (marker == 0xFF)
        {
            ++pos;  // a fill byte
            continue;
        }
        if (marker == 0x01 || marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7))
        {
            pos += 2;
            continue;
        }
        if (marker == 0xD9 || marker == 0xDA)
        {
            return std::nullopt;  // end of image or start of scan before any frame header
        }
        const std::string h = read(pos + 2, 7);
        if (h.size() < 2)
        {
            return std::nullopt;
        }
        const std::uint32_t length = be16(h, 0);
        if (length < 2)
        {
            return std::nullopt;
        }
        const bool frame =
            marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (frame)
        {
            if (h.size() < 7 || length < 7)
            {
                return std::nullopt;
            }
            return sized(be16(h, 5), be16(h, 3), "JPEG");
        }
        pos += 2 + length;
    }
    return std::nullopt;
}

std::optional<ImageSize> tiff(const ReadAt& read, bool little)
{
    // 8-byte header: byte order, 42, offset of the first IFD. An IFD: entry count (2), then
    // 12-byte entries: tag (2), type (2), count (4), value or offset (4). ImageWidth = 256,
    // ImageLength = 257, of type SHORT (3) or LONG (4).
    auto u16 = [little](const std::string& b, std::size_t i)
    { return little ? le16(b, i) : be16(b, i); };
    auto u32 = [little](const std::string& b, std::size_t i)
    { return little ? le32(b, i) : be32(b, i); };
    const std::string head = read(0, 8);
    if (head.size() < 8 || u16(head, 2) != 42)
    {
        return std::nullopt;
    }
    const std::uint64_t ifd = u32(head, 4);
    const std::string countBytes = read(ifd, 2);
    if (countBytes.size() < 2)
    {
        return std::nullopt;
    }
    const std::uint32_t count = u16(countBytes, 0);
    const std::string entries = read(ifd + 2, static_cast<std::size_t>(count) * 12);
    if (entries.size() < static_cast<std::size_t>(count) * 12)
    {
        return std::nullopt;
    }
    std::uint64_t width = 0, height = 0;
    for (std::uint32_t e = 0; e < count; ++e)
    {
        const std::size_t at = static_cast<std::size_t>(e) * 12;
        const std::uint32_t tag = u16(entries, at);
        const std::uint32_t type = u16(entries, at + 2);
        if ((tag != 256 && tag != 257) || (type != 3 && type != 4))
        {
            continue;
        }
        const std::uint64_t value = type == 3 ? u16(entries, at + 8) : u32(entries, at + 8);
        (tag == 256 ? width : height) = value;
    }
    return sized(width, height, "TIFF");
}

std::optional<ImageSize> probe(const ReadAt& read)
{
    const std::string magic = read(0, 8);
    if (magic.size() >= 8 && magic == std::string("\x89PNG\r\n\x1a\n", 8))
    {
        return png(read);
    }
    if (magic.size() >= 3 && magic[0] == 'P' && magic[1] >= '1' && magic[1] <= '6')
    {
        return pnm(read);
    }
    if (magic.size() >= 2 && magic.compare(0, 2, "BM") == 0)
    {
        return bmp(read);
    }
    if (magic.size() >= 3 && magic.compare(0, 3, "\xFF\xD8\xFF") == 0)
    {
        return jpeg(read);
    }
    if (magic.size() >= 4 && (magic.compare(0, 4, std::string("II*\0", 4)) == 0 ||
                              magic.compare(0, 4, std::string("MM\0*", 4)) == 0))
    {
        return tiff(read, magic[0] == 'I');
    }
    return std::nullopt;
}
}  // namespace

std::optional<ImageSize> probeImageSize(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    if (!f)
    {
        return std::nullopt;
    }
    return probe(
        [&f](std::uint64_t offset, std::size_t n)
        {
            std::string out(n, '\0');
            f.clear();
            f.seekg(static_cast<std::streamoff>(offset));
            if (!f)
            {
                return std::string();
            }
            f.read(out.data(), static_cast<std::streamsize>(n));
            out.resize(static_cast<std::size_t>(f.gcount()));
            return out;
        });
}

std::optional<ImageSize> probeImageSizeOfBytes(std::string_view bytes)
{
    return probe(
        [bytes](std::uint64_t offset, std::size_t n)
        {
            if (offset >= bytes.size())
            {
                return std::string();
            }
            return std::string(bytes.substr(static_cast<std::size_t>(offset), n));
        });
}

}  // namespace marco::map
