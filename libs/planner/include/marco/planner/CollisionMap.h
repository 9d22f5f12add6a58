// SPDX-License-Identifier: BSD-3-Clause
// The robot's safety disc against an occupancy grid [6.2.1].
//
// Definitions (cell units; cell (i, j) centred at x0 + (i + ½)·res, y0 + (j + ½)·res):
// - An obstacle cell is one whose free probability is not above `free_above` (occupied and
//   unknown cells alike), and everything beyond the grid.
// - The disc radius is the safety radius plus one cell diagonal, R = r + √2·res: an obstacle
//   anywhere in a cell, the robot anywhere in a cell, and the disc still clears it.
// - The cells of a segment are its exact closed traversal (map::forEachSegmentCell, closed).
// - Reference (the thesis' morphological check): draw the swept area — a disc of R around
//   the centre of every cell of the segment — in a buffer at the map's scale, and reject the
//   link if any obstacle cell lies inside.
// - Fast check: obstacles dilated once by R (map::DistanceField, beyond the grid free), then only
//   the segment's cells are looked up, first on 8 x 8 cell blocks known to be entirely clear;
//   and none at all when the whole segment lies in the clear disc round its start's cell.
// Both compare the same integer squared distances, so they give the same answer; a seeded
// property test proves it.
#pragma once

#include <marco/core/Progress.h>
#include <marco/map/CellRaster.h>
#include <marco/map/DistanceField.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace marco::planner
{
/** Thrown by the preparation steps (CollisionMap, findPassages, findMedialAxis) when their
 *  core::Progress says cancel; the Planner returns PlanStatus::Cancelled for it. */
struct PreparationCancelled
{
};

/** For loops over a grid's rows: asks progress at row 0 and every `every` rows after, and
 *  throws PreparationCancelled when it says cancel. */
inline void throwIfCancelled(const core::Progress& progress, int row, int every = 256)
{
    if (row % every == 0 && progress.cancelled())
    {
        throw PreparationCancelled{};
    }
}

/** What planners need from a map: point and segment validity for the robot's disc. */
class ValidityChecker
{
public:
    virtual ~ValidityChecker() = default;
    virtual bool pointFree(const mrpt::math::TPoint2D& p) const = 0;
    virtual bool segmentFree(const mrpt::math::TPoint2D& a,
                             const mrpt::math::TPoint2D& b) const = 0;
};

class CollisionMap final : public ValidityChecker
{
public:
    /** Prepares grid for a disc of safety_radius_m (m): dilation, clear blocks, and the
     *  connected regions of free space. Reports progress ("dilating", "regions"); throws
     *  PreparationCancelled when progress says cancel. */
    CollisionMap(const mrpt::maps::COccupancyGridMap2D& grid, double safety_radius_m,
                 float free_above = 0.75f, const core::Progress& progress = {});
    /** The same map for another disc, sharing base's obstacles and distances (cheap): point
     *  and segment checks only (no regions: region() is -1, regionCount() 0). */
    CollisionMap(const CollisionMap& base, double safety_radius_m);

    double safetyRadius() const { return m_safetyRadius; }
    /** Safety radius plus one cell diagonal, m. */
    double discRadius() const { return m_discRadius; }
    const map::CellFrame& frame() const { return m_frame; }

    bool pointFree(const mrpt::math::TPoint2D& p) const override;
    bool segmentFree(const mrpt::math::TPoint2D& a, const mrpt::math::TPoint2D& b) const override;
    /** The thesis' swept-area check: slow, the reference the fast one is proven against. */
    bool segmentFreeReference(const mrpt::math::TPoint2D& a, const mrpt::math::TPoint2D& b) const;

    /** Region (4-connected free cells) of a point, or -1 when the disc does not fit there.
     *  Two points in different regions can never be joined by free segments. */
    int region(const mrpt::math::TPoint2D& p) const;
    int regionCount() const { return static_cast<int>(m_regionCells.size()); }
    /** Free cells of a region, as cell indices (j·nx + i). */
    const std::vector<std::int32_t>& regionCells(int region) const;

    bool insideGrid(const mrpt::math::TPoint2D& p) const;
    bool obstacleCell(int i, int j) const { return m_field->obstacle(i, j); }
    bool blockedCell(int i, int j) const { return m_blocked[index(i, j)] != 0; }
    /** Distance from the cell's centre to the nearest obstacle cell's centre, in cells. */
    float obstacleDistance(int i, int j) const { return m_field->cells(i, j); }
    /** The obstacle cells and their distances, shared by every map made from this one. */
    const std::shared_ptr<const map::DistanceField>& distanceField() const { return m_field; }
    const std::vector<std::uint8_t>& blockedMask() const { return m_blocked; }

    /** Segment checks done so far (fast ones). Every check of the map is safe from several
     *  threads at once; the count is exact while one thread checks at a time (it is a
     *  statistic, kept without a lock on the hot path). */
    std::uint64_t segmentChecks() const { return m_checks.load(std::memory_order_relaxed); }

    mrpt::math::TPoint2D cellCentre(int i, int j) const
    {
        return {m_frame.x0 + (i + 0.5) * m_frame.res, m_frame.y0 + (j + 0.5) * m_frame.res};
    }
    std::size_t index(int i, int j) const
    {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(m_frame.nx) +
               static_cast<std::size_t>(i);
    }

    static constexpr int kBlock = 8;  //!< side of the clear-block summary, cells

private:
    /** Blocked cells and clear blocks for a disc of safety_radius_m, from the distances. */
    void threshold(double safety_radius_m, const core::Progress& progress);

    map::CellFrame m_frame;
    map::CellFrame m_blockFrame;
    double m_safetyRadius{0};
    double m_discRadius{0};
    std::int64_t m_discCells2{0};  //!< floor((R / res)²): the disc in squared cells
    double m_discRootCells{0};     //!< √m_discCells2: a cell nearer an obstacle is blocked
    std::shared_ptr<const map::DistanceField> m_field;
    std::vector<std::uint8_t> m_blocked;
    std::vector<std::uint8_t> m_blockClear;
    std::vector<std::int32_t> m_region;
    std::vector<std::vector<std::int32_t>> m_regionCells;
    mutable std::atomic<std::uint64_t> m_checks{0};
};

}  // namespace marco::planner
