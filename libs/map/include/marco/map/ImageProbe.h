// SPDX-License-Identifier: BSD-3-Clause
// An image's size read from its header bytes, so that a huge image is refused before it is
// decoded. Formats: PNG (IHDR), PNM (P1-P6), BMP (BITMAPCOREHEADER and later), JPEG (the SOFn
// segment), TIFF (tags 256 and 257 of the first IFD, either byte order). Facts from the
// formats' specifications (PNG 1.2, JFIF/ITU T.81, TIFF 6.0, Microsoft's BMP headers).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace marco::map
{
struct ImageSize
{
    std::uint64_t width{0};
    std::uint64_t height{0};
    std::string format;  //!< "PNG", "PNM", "BMP", "JPEG" or "TIFF"
};

/** The size an image file's header declares; nullopt when the file is none of the formats
 *  above or its header is damaged. Reads only the header (a TIFF's IFD may be anywhere). */
std::optional<ImageSize> probeImageSize(const std::string& path);

/** The same on the bytes of a whole file (for tests and fuzzing). */
std::optional<ImageSize> probeImageSizeOfBytes(std::string_view bytes);

}  // namespace marco::map
