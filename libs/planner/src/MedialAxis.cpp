// SPDX-License-Identifier: BSD-3-Clause
#include <marco/planner/MedialAxis.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace marco::planner
{
namespace
{
// The 8 neighbours in Zhang and Suen's order P2..P9: north, north-east, east, ... north-west.
constexpr int kDi[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr int kDj[8] = {1, 1, 0, -1, -1, -1, 0, 1};

/** The axis is thinned on cells of at most spacing / this a side (208 mm at 2.5 m). */
constexpr double kAxisCellsPerSpacing = 12.0;
/** ... and of at most this many map cells a side (seeded maps: coarser cells split the axis
 *  of a region more often than the map's own cells do). */
constexpr int kMaxAxisFactor = 2;

/** A mask with a one-cell empty border, so that every cell of the map has 8 neighbours. */
class PaddedMask
{
public:
    explicit PaddedMask(const map::CellFrame& f)
        : m_nx(f.nx),
          m_stride(f.nx + 2),
          m_cells(static_cast<std::size_t>(f.nx + 2) * static_cast<std::size_t>(f.ny + 2), 0)
    {
        for (int d = 0; d < 8; ++d)
        {
            m_offset[d] = kDi[d] + kDj[d] * m_stride;
        }
    }
    /** Padded index of map cell (i, j), and back to CollisionMap::index. */
    std::int32_t at(int i, int j) const { return (j + 1) * m_stride + i + 1; }
    std::int32_t mapIndex(std::int32_t c) const
    {
        return (c / m_stride - 1) * m_nx + c % m_stride - 1;
    }
    std::int32_t neighbour(std::int32_t c, int d) const { return c + m_offset[d]; }
    std::uint8_t& operator[](std::int32_t c) { return m_cells[static_cast<std::size_t>(c)]; }
    std::uint8_t operator[](std::int32_t c) const { return m_cells[static_cast<std::size_t>(c)]; }
    std::size_t size() const { return m_cells.size(); }
    /** The 8 neighbours of c as bits (bit d for direction d). */
    unsigned neighbourBits(std::int32_t c) const
    {
        unsigned bits = 0;
        for (int d = 0; d < 8; ++d)
        {
            bits |= static_cast<unsigned>(m_cells[static_cast<std::size_t>(c + m_offset[d])] != 0)
                    << d;
        }
        return bits;
    }

private:
    int m_nx, m_stride;
    int m_offset[8]{};
    std::vector<std::uint8_t> m_cells;
};

int degree(unsigned bits)
{
    return __builtin_popcount(bits);
}

/** Runs of neighbours round the cell (0 -> 1 transitions along P2..P9, P2): 1 at the end of a
 *  branch, 2 along one (a staircase's corner cells included), 3 or more at a junction. */
int branches(unsigned bits)
{
    int transitions = 0;
    for (int d = 0; d < 8; ++d)
    {
        transitions += !(bits >> d & 1u) && (bits >> ((d + 1) % 8) & 1u);
    }
    return transitions;
}

/** Zhang and Suen's test for deleting a border cell in sub-iteration `second`. */
bool deletable(unsigned bits, bool second)
{
    const int b = degree(bits);
    if (b < 2 || b > 6)
    {
        return false;
    }
    if (branches(bits) != 1)
    {
        return false;
    }
    const auto p = [&](int n) { return (bits >> (n - 2) & 1u) != 0; };  // P2..P9
    return second ? !(p(2) && p(4) && p(8)) && !(p(2) && p(6) && p(8))
                  : !(p(2) && p(4) && p(6)) && !(p(4) && p(6) && p(8));
}

/** deletable() for every neighbourhood, one table per sub-iteration (bit 0: first). */
struct DeletableTable
{
    std::uint8_t bits[256]{};
    DeletableTable()
    {
        for (unsigned n = 0; n < 256; ++n)
        {
            bits[n] = static_cast<std::uint8_t>(deletable(n, false) | deletable(n, true) << 1);
        }
    }
};

/** The skeleton cells that are nodes (junctions, ends, the start of a loop), with their node
 *  ids: a flag per cell answers the walk's many "is it one?" without a hash lookup. */
class KeyCells
{
public:
    explicit KeyCells(std::size_t cells) : m_isKey(cells, 0) {}
    void add(std::int32_t c, int node)
    {
        m_isKey[static_cast<std::size_t>(c)] = 1;
        m_node.emplace(c, node);
    }
    /** The node of cell c, or -1 when c is not a key cell. */
    int node(std::int32_t c) const
    {
        return m_isKey[static_cast<std::size_t>(c)] ? m_node.at(c) : -1;
    }

private:
    std::vector<std::uint8_t> m_isKey;
    std::unordered_map<std::int32_t, int> m_node;
};

/** The map's cells per side of a cell of f (f a coarse frame over the map's). */
int coarseFactor(const map::CellFrame& fine, const map::CellFrame& f)
{
    return static_cast<int>(std::lround(f.res / fine.res));
}

/** The grid the axis is thinned on: cells of a whole number of the map's cells, at most
 *  spacing / kAxisCellsPerSpacing and the safety radius a side (the map's own cells when they
 *  are coarser). Every obstacle cell is dilated by more than the safety radius, so blocked
 *  strips are at least 2k - 1 map cells thick and a coarse cell never reaches across one. */
map::CellFrame axisFrame(const CollisionMap& map, double spacing, int cell_factor)
{
    const map::CellFrame& fine = map.frame();
    const double side = std::min(spacing / kAxisCellsPerSpacing, map.safetyRadius());
    const int k = cell_factor > 0 ? cell_factor
                                  : std::clamp(static_cast<int>(std::floor(side / fine.res)), 1,
                                               kMaxAxisFactor);
    return map::CellFrame{fine.x0, fine.y0, fine.res * k, fine.nx / k, fine.ny / k};
}

/** The thinned free space, trimmed of spurs under min_branch (m). Progress is reported as the
 *  share of the free cells deleted; cancellation is checked every round. */
PaddedMask skeletonMask(const CollisionMap& map, const map::CellFrame& f, double min_branch,
                        const core::Progress& progress)
{
    static const DeletableTable table;
    PaddedMask img(f);
    std::vector<std::int32_t> candidates;
    const std::vector<std::uint8_t>& blocked = map.blockedMask();
    const int k = coarseFactor(map.frame(), f);
    std::size_t freeCells = 0;
    if (k == 1)
    {
        for (int j = 0; j < f.ny; ++j)
        {
            const std::uint8_t* row = &blocked[map.index(0, j)];
            std::uint8_t* out = &img[img.at(0, j)];
            for (int i = 0; i < f.nx; ++i)
            {
                out[i] = row[i] ? 0 : 1;
                freeCells += row[i] ? 0 : 1;
            }
        }
    }
    else
    {
        // a coarse cell is free when any of its k x k map cells is (a gap one map cell wide
        // stays open); the dilated obstacles are at least 2k - 1 cells thick (axisFrame), so
        // free spaces they part stay parted. Cells at the map's far edges that do not fill a
        // coarse cell are left out.
        std::vector<std::uint8_t> rowFree(static_cast<std::size_t>(f.nx));
        for (int j = 0; j < f.ny; ++j)
        {
            std::fill(rowFree.begin(), rowFree.end(), std::uint8_t{0});
            for (int fj = j * k; fj < (j + 1) * k; ++fj)
            {
                const std::uint8_t* row = &blocked[map.index(0, fj)];
                std::uint8_t* free = rowFree.data();
                if (k == 2)  // (the usual factor, in a loop the compiler vectorises)
                {
                    for (int i = 0; i < f.nx; ++i)
                    {
                        free[i] |= static_cast<std::uint8_t>((row[2 * i] & row[2 * i + 1]) == 0);
                    }
                    continue;
                }
                for (int i = 0; i < f.nx; ++i)
                {
                    std::uint8_t all = 1;
                    for (int fi = i * k; fi < (i + 1) * k; ++fi)
                    {
                        all &= row[fi];
                    }
                    free[i] |= static_cast<std::uint8_t>(all == 0);
                }
            }
            std::uint8_t* out = &img[img.at(0, j)];
            for (int i = 0; i < f.nx; ++i)
            {
                out[i] = rowFree[static_cast<std::size_t>(i)];
                freeCells += out[i];
            }
        }
    }
    for (int j = 0; j < f.ny; ++j)
    {
        for (int i = 0; i < f.nx; ++i)
        {
            const std::int32_t c = img.at(i, j);
            if (img[c] && img.neighbourBits(c) != 0xffu)
            {
                candidates.push_back(c);
            }
        }
    }
    std::size_t deleted = 0;

    // thinning: only cells on the border can go, so only they (and the neighbours of the
    // cells just deleted) are looked at again
    std::vector<std::int32_t> marked, next;
    bool second = false;
    for (int idle = 0; idle < 2; second = !second)
    {
        marked.clear();
        for (const std::int32_t c : candidates)
        {
            if (img[c] && (table.bits[img.neighbourBits(c)] >> (second ? 1 : 0) & 1u))
            {
                marked.push_back(c);
            }
        }
        for (const std::int32_t c : marked)
        {
            img[c] = 0;
        }
        next.clear();
        // a cell queued for the next round carries bit 1 (neighbourBits only asks != 0)
        auto keep = [&](std::int32_t c)
        {
            if (img[c] == 1)
            {
                img[c] = 3;
                next.push_back(c);
            }
        };
        for (const std::int32_t c : candidates)
        {
            // a cell deletable in neither sub-iteration stays so until a neighbour goes (and
            // comes back as that neighbour's neighbour)
            if (img[c] && table.bits[img.neighbourBits(c)] != 0)
            {
                keep(c);
            }
        }
        for (const std::int32_t c : marked)
        {
            for (int d = 0; d < 8; ++d)
            {
                keep(img.neighbour(c, d));
            }
        }
        for (const std::int32_t c : next)
        {
            img[c] = 1;
        }
        candidates.swap(next);
        idle = marked.empty() ? idle + 1 : 0;
        deleted += marked.size();
        if (progress.cancelled())
        {
            throw PreparationCancelled{};
        }
        progress.report("medial axis",
                        freeCells ? 0.9 * static_cast<double>(deleted) / freeCells : 0.0);
    }

    // trim spurs: peel the ends, all at once, one cell per pass
    candidates.clear();
    for (std::int32_t c = 0; c < static_cast<std::int32_t>(img.size()); ++c)
    {
        if (img[c])
        {
            candidates.push_back(c);
        }
    }
    const int passes = static_cast<int>(std::ceil(min_branch / f.res));
    std::vector<std::int32_t> ends;
    for (int pass = 0; pass < passes; ++pass)
    {
        ends.clear();
        for (const std::int32_t c : candidates)
        {
            if (img[c] && branches(img.neighbourBits(c)) == 1)
            {
                ends.push_back(c);
            }
        }
        if (ends.empty())
        {
            break;
        }
        for (const std::int32_t c : ends)
        {
            img[c] = 0;
        }
    }
    return img;
}

}  // namespace

std::vector<std::uint8_t> freeSpaceSkeleton(const CollisionMap& map, double min_branch,
                                            const core::Progress& progress)
{
    const auto& f = map.frame();
    const PaddedMask img = skeletonMask(map, f, min_branch, progress);
    std::vector<std::uint8_t> out(static_cast<std::size_t>(f.nx) * static_cast<std::size_t>(f.ny),
                                  0);
    for (int j = 0; j < f.ny; ++j)
    {
        for (int i = 0; i < f.nx; ++i)
        {
            out[map.index(i, j)] = img[img.at(i, j)];
        }
    }
    return out;
}

MedialAxis findMedialAxis(const CollisionMap& map, double spacing, const core::Progress& progress,
                          int cell_factor)
{
    MedialAxis axis;
    // thinned on coarse cells (the nodes are spacing apart, and the links are checked on the
    // map's own cells all the same)
    const map::CellFrame f = axisFrame(map, spacing, cell_factor);
    const PaddedMask skeleton = skeletonMask(map, f, 0.5 * spacing, progress);
    const int factor = coarseFactor(map.frame(), f);
    // a skeleton cell's point: the centre of its free map cell nearest the cell's centre
    const auto centre = [&](std::int32_t c)
    {
        const std::int32_t k = skeleton.mapIndex(c);
        const int i0 = k % f.nx * factor, j0 = k / f.nx * factor;
        int best = -1, bi = i0, bj = j0;
        for (int j = j0; j < j0 + factor; ++j)
        {
            for (int i = i0; i < i0 + factor; ++i)
            {
                const int di = 2 * (i - i0) + 1 - factor, dj = 2 * (j - j0) + 1 - factor;
                if (!map.blockedCell(i, j) && (best < 0 || di * di + dj * dj < best))
                {
                    best = di * di + dj * dj;
                    bi = i;
                    bj = j;
                }
            }
        }
        return map.cellCentre(bi, bj);
    };

    // nodes, merged when close (a junction spread over a few cells is one node)
    const double merge = std::max(3 * f.res, 0.1 * spacing);
    std::unordered_map<std::int64_t, std::vector<int>> buckets;
    const auto bucket = [&](double v, double v0)
    { return static_cast<std::int64_t>(std::floor((v - v0) / merge)); };
    // (shifted unsigned: a bucket left of the map's origin is negative)
    const auto key = [](std::int64_t bx, std::int64_t by)
    {
        return static_cast<std::int64_t>(static_cast<std::uint64_t>(bx) << 32 ^
                                         (static_cast<std::uint64_t>(by) & 0xffffffffu));
    };
    const auto nodeAt = [&](std::int32_t c)
    {
        const auto p = centre(c);
        const std::int64_t bx = bucket(p.x, f.x0), by = bucket(p.y, f.y0);
        for (std::int64_t dy = -1; dy <= 1; ++dy)
        {
            for (std::int64_t dx = -1; dx <= 1; ++dx)
            {
                const auto it = buckets.find(key(bx + dx, by + dy));
                for (const int n : it == buckets.end() ? std::vector<int>{} : it->second)
                {
                    if ((axis.nodes[static_cast<std::size_t>(n)] - p).norm() < merge)
                    {
                        return n;
                    }
                }
            }
        }
        axis.nodes.push_back(p);
        const int n = static_cast<int>(axis.nodes.size()) - 1;
        buckets[key(bx, by)].push_back(n);
        return n;
    };
    const auto link = [&](int a, int b)
    {
        if (a != b)
        {
            axis.links.emplace_back(std::min(a, b), std::max(a, b));
        }
    };
    const auto node = [&](int n) { return axis.nodes[static_cast<std::size_t>(n)]; };

    // junctions and ends are nodes; the cells between them are walked
    std::vector<std::int32_t> cells;
    for (int j = 0; j < f.ny; ++j)
    {
        for (int i = 0; i < f.nx; ++i)
        {
            if (skeleton[skeleton.at(i, j)])
            {
                cells.push_back(skeleton.at(i, j));
            }
        }
    }
    KeyCells keys(skeleton.size());
    for (const std::int32_t c : cells)
    {
        if (branches(skeleton.neighbourBits(c)) != 2)
        {
            keys.add(c, nodeAt(c));
        }
    }
    std::vector<std::uint8_t> visited(skeleton.size(), 0);
    const auto stepLength = [&](int d) { return (d % 2 ? std::sqrt(2.0) : 1.0) * f.res; };
    const auto walk = [&](int from, std::int32_t origin, int firstDirection)
    {
        std::int32_t previous = origin, cell = skeleton.neighbour(origin, firstDirection),
                     lastCell = origin;
        double arc = stepLength(firstDirection);
        int last = from;
        while (true)
        {
            // a new node where the branch has run `spacing` or bends out of sight of the last
            // node: the link to it is then straight and free
            if (previous != lastCell &&
                (arc >= spacing || !map.segmentFree(node(last), centre(cell))))
            {
                const int n = nodeAt(previous);
                link(last, n);
                last = n;
                lastCell = previous;
                arc = (centre(cell) - centre(previous)).norm();
            }
            if (const int k = keys.node(cell); k >= 0)
            {
                link(last, k);
                return;
            }
            visited[static_cast<std::size_t>(cell)] = 1;
            // on to a junction or end next to this cell (not the node just left), else to the
            // next cell of the branch, straight neighbours first
            int step = -1;
            for (int d = 0; d < 8 && step < 0; ++d)
            {
                const std::int32_t q = skeleton.neighbour(cell, d);
                if (q == previous || !skeleton[q])
                {
                    continue;
                }
                const int k = keys.node(q);
                if (k >= 0 && k != last)
                {
                    step = d;
                }
            }
            for (int pass = 0; pass < 2 && step < 0; ++pass)
            {
                for (int d = pass; d < 8 && step < 0; d += 2)
                {
                    const std::int32_t q = skeleton.neighbour(cell, d);
                    if (q != previous && skeleton[q] && !visited[static_cast<std::size_t>(q)] &&
                        keys.node(q) < 0)
                    {
                        step = d;
                    }
                }
            }
            if (step < 0)
            {
                if (arc >= 0.5 * spacing)  // a dead end the trimming left: keep its tip
                {
                    link(last, nodeAt(cell));
                }
                return;
            }
            arc += stepLength(step);
            previous = cell;
            cell = skeleton.neighbour(cell, step);
        }
    };
    const auto walkFrom = [&](std::int32_t c)
    {
        const int from = keys.node(c);
        for (int d = 0; d < 8; ++d)
        {
            const std::int32_t q = skeleton.neighbour(c, d);
            if (!skeleton[q])
            {
                continue;
            }
            if (const int k = keys.node(q); k >= 0)
            {
                link(from, k);
            }
            else if (!visited[static_cast<std::size_t>(q)])
            {
                walk(from, c, d);
            }
        }
    };
    for (const std::int32_t c : cells)
    {
        if (keys.node(c) >= 0)
        {
            walkFrom(c);
        }
    }
    // what is left are closed loops with no junction (round an island), and the odd corner
    // cell of a staircase the walk stepped past: start a loop where nothing round is visited
    for (const std::int32_t c : cells)
    {
        bool alone = !visited[static_cast<std::size_t>(c)] && keys.node(c) < 0;
        for (int d = 0; d < 8 && alone; ++d)
        {
            alone = !visited[static_cast<std::size_t>(skeleton.neighbour(c, d))];
        }
        if (alone)
        {
            keys.add(c, nodeAt(c));
            walkFrom(c);
        }
    }
    // links are checked here once: merging may have moved an end
    std::sort(axis.links.begin(), axis.links.end());
    axis.links.erase(std::unique(axis.links.begin(), axis.links.end()), axis.links.end());
    axis.links.erase(std::remove_if(axis.links.begin(), axis.links.end(),
                                    [&](const std::pair<int, int>& l)
                                    { return !map.segmentFree(node(l.first), node(l.second)); }),
                     axis.links.end());
    return axis;
}

}  // namespace marco::planner
