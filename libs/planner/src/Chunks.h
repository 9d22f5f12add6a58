// SPDX-License-Identifier: BSD-3-Clause
// Splitting a grid pass over the machine's cores (private to the planner).
#pragma once

#include <algorithm>
#include <exception>
#include <future>
#include <thread>
#include <vector>

namespace marco::planner
{
/** Worth splitting a pass over threads from this many cells on (below it, starting the
 *  threads costs about what they save). */
constexpr double kCellsForThreads = 1 << 20;

/** Threads a pass over `cells` cells is split into: the cores, up to 4, for a big grid. */
inline int chunksFor(double cells)
{
    const unsigned cores = std::thread::hardware_concurrency();
    return cells < kCellsForThreads ? 1 : std::clamp(static_cast<int>(cores), 1, 4);
}

/** Runs work(begin, end) over [0, n) cut into `chunks` contiguous ranges, the first on the
 *  calling thread and the others on threads of their own (or here too, when no thread can
 *  be had); waits for all of them, then rethrows the first exception any one threw. */
template <class Work>
void forChunks(int n, int chunks, const Work& work)
{
    chunks = std::clamp(chunks, 1, std::max(1, n));
    const auto begin = [&](int c) { return static_cast<int>(static_cast<long long>(n) * c / chunks); };
    std::vector<std::future<void>> others;
    for (int c = 1; c < chunks; ++c)
    {
        others.push_back(std::async([&work, from = begin(c), to = begin(c + 1)] { work(from, to); }));
    }
    std::exception_ptr first;
    try
    {
        work(0, begin(1));
    }
    catch (...)
    {
        first = std::current_exception();
    }
    for (auto& f : others)
    {
        try
        {
            f.get();
        }
        catch (...)
        {
            if (!first)
            {
                first = std::current_exception();
            }
        }
    }
    if (first)
    {
        std::rethrow_exception(first);
    }
}

}  // namespace marco::planner
