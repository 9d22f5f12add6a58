// SPDX-License-Identifier: BSD-3-Clause
// Fuzz input: the bytes of an image file, whose size is read from its header.
#include <marco/map/ImageProbe.h>

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)marco::map::probeImageSizeOfBytes(
        std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
