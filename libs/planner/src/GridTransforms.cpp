// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/BigBuffers.h>
#include <marco/planner/CollisionMap.h>
#include <marco/planner/GridTransforms.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace marco::planner
{
namespace
{
/** The lower envelope of the parabolas (x - i)² + g2[i] of sites lo..hi of a row (Meijster
 *  et al., phase 2): writes the square root of the least of them at every x in lo..hi.
 *  `site` and `start` are scratch of a row's length. */
void envelope(const std::int64_t* g2, int lo, int hi, int* site, int* start, float* out)
{
    const auto f = [g2](std::int64_t x, int i) { return (x - i) * (x - i) + g2[i]; };
    int q = 0;
    site[0] = lo;
    start[0] = lo;
    for (int u = lo + 1; u <= hi; ++u)
    {
        while (q >= 0 && f(start[q], site[q]) > f(start[q], u))
        {
            --q;
        }
        if (q < 0)
        {
            q = 0;
            site[0] = u;
            continue;
        }
        // the first x where u's parabola lies below site[q]'s: 1 + floor(separation). The
        // separation is at least start[q] >= 0 (site[q] is no worse there), its numerator a
        // whole number below 2^53 and its fraction at least 1 / (2·row length): truncating
        // the quotient in double floors it exactly.
        const int i = site[q];
        const double num = static_cast<double>(static_cast<std::int64_t>(u) * u -
                                               static_cast<std::int64_t>(i) * i + g2[u] - g2[i]);
        const int w = 1 + static_cast<int>(num / (2.0 * (u - i)));
        if (w <= hi)
        {
            ++q;
            site[q] = u;
            start[q] = w;
        }
    }
    for (int u = hi; u >= lo; --u)
    {
        out[u] = std::sqrt(static_cast<float>(f(u, site[q])));
        if (u == start[q])
        {
            --q;
        }
    }
}

/** A row of distances from its column distances' squares g2: obstacle cells (g2 = 0) are 0,
 *  and each run of free cells takes the envelope of its own sites and the obstacle at either
 *  end (sites beyond an obstacle are never nearer than it to a cell on this side). */
void rowDistances(const std::int64_t* g2, int nx, int* site, int* start, float* out)
{
    for (int i = 0; i < nx;)
    {
        if (g2[i] == 0)
        {
            out[i++] = 0.0f;
            continue;
        }
        const int from = i;
        while (i < nx && g2[i] != 0)
        {
            ++i;
        }
        envelope(g2, std::max(0, from - 1), std::min(i, nx - 1), site, start, out);
    }
}
}  // namespace

void euclideanDistances(const std::uint8_t* obstacle, int nx, int ny, std::vector<float>& out,
                        const core::Progress& progress)
{
    const std::size_t n =
        static_cast<std::size_t>(std::max(0, nx)) * static_cast<std::size_t>(std::max(0, ny));
    core::resizeBig(out, n);
    if (n == 0)
    {
        return;
    }
    // Phase 1, down the columns: g, the distance to the nearest obstacle in the cell's column
    // (`far` when the column has none: more than any distance inside the grid). Kept in the
    // output's own memory, one row at a time, until phase 2 turns each row into distances.
    const std::int32_t far = nx + ny;
    // `row` is the one worked on, `done` the one finished just before it
    std::vector<std::int32_t> row(static_cast<std::size_t>(nx)), done(static_cast<std::size_t>(nx));
    const auto rowAt = [&](int j)
    { return out.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(nx); };
    for (int j = 0; j < ny; ++j)
    {
        throwIfCancelled(progress, j);
        const std::uint8_t* o =
            obstacle + static_cast<std::size_t>(j) * static_cast<std::size_t>(nx);
        for (int i = 0; i < nx; ++i)
        {
            row[i] = o[i] ? 0 : std::min(far, (j == 0 ? far : done[i]) + 1);
        }
        std::memcpy(rowAt(j), row.data(), sizeof(std::int32_t) * static_cast<std::size_t>(nx));
        row.swap(done);
    }
    // back up the columns, finishing each row's g, then phase 2 along it
    std::vector<std::int64_t> g2(static_cast<std::size_t>(nx));
    std::vector<int> site(static_cast<std::size_t>(nx)), start(static_cast<std::size_t>(nx));
    for (int j = ny - 1; j >= 0; --j)
    {
        throwIfCancelled(progress, j);
        std::memcpy(row.data(), rowAt(j), sizeof(std::int32_t) * static_cast<std::size_t>(nx));
        for (int i = 0; i < nx; ++i)
        {
            if (j < ny - 1)
            {
                row[i] = std::min(row[i], done[i] + 1);
            }
            g2[i] = static_cast<std::int64_t>(row[i]) * row[i];
        }
        rowDistances(g2.data(), nx, site.data(), start.data(), rowAt(j));
        row.swap(done);
    }
}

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
