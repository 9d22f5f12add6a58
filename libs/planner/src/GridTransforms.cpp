// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/BigBuffers.h>
#include <marco/planner/CollisionMap.h>
#include <marco/planner/GridTransforms.h>

#include <algorithm>

namespace marco::planner
{
int labelFreeRegions(const std::uint8_t* blocked, int nx, int ny, std::vector<std::int32_t>& label,
                     std::vector<std::vector<std::int32_t>>& cells, const core::Progress& progress)
{
    const std::size_t n =
        static_cast<std::size_t>(std::max(0, nx)) * static_cast<std::size_t>(std::max(0, ny));
    core::resizeBig(label, n, std::int32_t{-1});
    cells.clear();
    // runs of free cells, row by row; a run joins those of the row below it that share a
    // column with it (4-connected), in a union-find whose roots are each region's first run
    struct Run
    {
        std::int32_t begin, end;  // cells [begin, end) of the grid
    };
    std::vector<Run> runs;
    std::vector<std::int32_t> parent;
    const auto find = [&](std::int32_t r)
    {
        while (parent[static_cast<std::size_t>(r)] != r)
        {
            r = parent[static_cast<std::size_t>(r)] =
                parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(r)])];
        }
        return r;
    };
    std::size_t previousFirst = 0;
    for (int j = 0; j < ny; ++j)
    {
        throwIfCancelled(progress, j);
        const std::int32_t base = j * nx;
        const std::uint8_t* b = blocked + base;
        const std::size_t first = runs.size();
        for (int i = 0; i < nx;)
        {
            if (b[i])
            {
                ++i;
                continue;
            }
            const int from = i;
            while (i < nx && !b[i])
            {
                ++i;
            }
            runs.push_back({base + from, base + i});
            parent.push_back(static_cast<std::int32_t>(runs.size() - 1));
        }
        // runs of the row below overlapping each new run (both lists in column order)
        std::size_t a = previousFirst;
        for (std::size_t r = first; r < runs.size(); ++r)
        {
            const std::int32_t lo = runs[r].begin - nx, hi = runs[r].end - nx;
            while (a < first && runs[a].end <= lo)
            {
                ++a;
            }
            for (std::size_t k = a; k < first && runs[k].begin < hi; ++k)
            {
                const std::int32_t x = find(static_cast<std::int32_t>(k)),
                                   y = find(static_cast<std::int32_t>(r));
                if (x != y)
                {
                    parent[static_cast<std::size_t>(std::max(x, y))] = std::min(x, y);
                }
            }
        }
        previousFirst = first;
    }
    // regions numbered by their first run; then the labels and the cells, row by row
    std::vector<std::int32_t> regionOf(runs.size());
    std::vector<std::size_t> sizes;
    for (std::size_t r = 0; r < runs.size(); ++r)
    {
        const std::int32_t root = find(static_cast<std::int32_t>(r));
        if (root == static_cast<std::int32_t>(r))
        {
            regionOf[r] = static_cast<std::int32_t>(sizes.size());
            sizes.push_back(0);
        }
        else
        {
            regionOf[r] = regionOf[static_cast<std::size_t>(root)];
        }
        sizes[static_cast<std::size_t>(regionOf[r])] +=
            static_cast<std::size_t>(runs[r].end - runs[r].begin);
    }
    cells.resize(sizes.size());
    for (std::size_t k = 0; k < sizes.size(); ++k)
    {
        cells[k].reserve(sizes[k]);
    }
    for (std::size_t r = 0; r < runs.size(); ++r)
    {
        std::fill(label.begin() + runs[r].begin, label.begin() + runs[r].end, regionOf[r]);
        std::vector<std::int32_t>& c = cells[static_cast<std::size_t>(regionOf[r])];
        for (std::int32_t k = runs[r].begin; k < runs[r].end; ++k)
        {
            c.push_back(k);
        }
    }
    return static_cast<int>(sizes.size());
}

}  // namespace marco::planner
