// SPDX-License-Identifier: BSD-3-Clause
// Grid-sized buffers (a value per map cell: tens of megabytes on a big map) are written once,
// straight after they are allocated, and the first touch of every 4 KB page is a page fault:
// on a campus map, a fifth of the preparation. Where the kernel offers transparent huge pages
// on request (Linux's default, "madvise"), asking for them before the first touch makes that
// one fault per 2 MB. Only advice: without it, or elsewhere, nothing changes.
#pragma once

#include <cstddef>
#include <vector>

namespace marco::core
{
/** Advises the kernel to back [data, data + bytes) with huge pages (no effect when it
 *  cannot, or off Linux). */
void adviseHugePages(void* data, std::size_t bytes);

/** v resized to n values, each `value`; when that needs new memory, the memory is advised
 *  for huge pages before the values are written. */
template <class T>
void resizeBig(std::vector<T>& v, std::size_t n, const T& value = T{})
{
    if (n > v.capacity())
    {
        std::vector<T> fresh;
        fresh.reserve(n);
        adviseHugePages(fresh.data(), n * sizeof(T));
        fresh.swap(v);  // (the old values go: every one is written below)
    }
    v.assign(n, value);
}

}  // namespace marco::core
