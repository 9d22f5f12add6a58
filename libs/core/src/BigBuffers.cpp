// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/BigBuffers.h>

#include <cstdint>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace marco::core
{
void adviseHugePages(void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1),
                         last = (begin + bytes) & ~(kHuge - 1);
    if (data != nullptr && last > first)
    {
        // (advice: a kernel that cannot follow it says so, and nothing else changes)
        static_cast<void>(madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE));
    }
#else
    static_cast<void>(data);
    static_cast<void>(bytes);
#endif
}

}  // namespace marco::core
