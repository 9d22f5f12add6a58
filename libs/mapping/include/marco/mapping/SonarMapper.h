// SPDX-License-Identifier: BSD-3-Clause
// An occupancy grid built from the sonar ring: each echo inserted with MRPT's sonar cone model
// (COccupancyGridMap2D::insertObservation of a CObservationRange: the cone freed up to the
// range, the arc at the range made more occupied) at the pose the robot had when its sonar
// fired, interpolated between the poses given. The grid grows as the robot goes; unknown cells
// stay at 0.5.
//
//   mapping::SonarMapper mapper(params);
//   every cycle:  mapper.addState(robot.state(), pose);    // or, from a recording:
//                 mapper.addReadings(time, readings);      // as they fired, and
//                 mapper.addPose(time, pose);              // in time order
//   at the end:   mapper.flush();   save(mapper.finalMap())
//
// grid() is the map as it grows (what an explorer plans on); finalMap() lays the same echoes
// again once the run is over, each arc marked only where grid() explains it
// (MappingParams::refine_arcs), so it keeps every echo placed (32 bytes each, about 6 MB an
// hour with both rings firing).
#pragma once

#include <marco/mapping/MappingParams.h>
#include <marco/robot/FreshSonars.h>
#include <marco/robot/Robot.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservationRange.h>

#include <deque>
#include <optional>
#include <vector>

namespace marco::mapping
{
class SonarMapper
{
public:
    /** Throws core::ParamError for bad params. */
    explicit SonarMapper(const MappingParams& params = {});

    /** Where the robot was at time t (s, any clock shared with the readings'; in order: an
     *  earlier time than the last is ignored). Readings waiting for it are inserted. */
    void addPose(double t, const mrpt::math::TPose2D& pose);
    /** Sonar readings that fired at time t (RobotState::sonars' entries; those without an
     *  echo are left out). Inserted once a pose at or after t is known. */
    void addReadings(double t, const std::vector<robot::SonarReading>& readings);
    /** The same from a recorded CObservationRange (a rawlog's "SONAR"; a reading at the
     *  observation's maxSensorDistance or beyond heard nothing). */
    void addReadings(double t, const mrpt::obs::CObservationRange& observation);
    /** A robot's state, each cycle: the readings that fired since the last (by their firing
     *  times), then pose (where the robot is at state.time). */
    void addState(const robot::RobotState& state, const mrpt::math::TPose2D& pose);
    /** Inserts the readings still waiting, at the last pose. */
    void flush();

    /** The map as it grows: each echo inserted by MRPT's sonar cone model. */
    const mrpt::maps::COccupancyGridMap2D& grid() const { return m_grid; }
    /** The map to keep once the run is over. With params().refine_arcs, the echoes placed so
     *  far are laid again on a blank grid of grid()'s size: each frees its cone as before, but
     *  marks only the cells of its arc (refined_arc_width across, at its range) that grid()
     *  holds more likely occupied than explaining_occupancy, or its whole cone-wide arc when
     *  none is. Without, grid(). */
    mrpt::maps::COccupancyGridMap2D finalMap() const;
    std::size_t echoesInserted() const { return m_inserted; }
    const MappingParams& params() const { return m_params; }

private:
    struct Pending
    {
        double time{0};
        std::vector<std::pair<mrpt::math::TPose2D, double>> echoes;  //!< sensor on robot, range
    };
    /** An echo as placed: its sonar's pose on the map, and the range its arc was laid at. */
    struct PlacedEcho
    {
        mrpt::math::TPose2D sensor;
        double range{0};
    };
    void insert(const Pending& p, const mrpt::math::TPose2D& robot_pose);
    /** One placed echo laid on `out` (of grid()'s cells), its arc marked where grid()
     *  explains it. */
    void relay(const PlacedEcho& echo, mrpt::maps::COccupancyGridMap2D& out) const;
    /** The grid grown, when needed, to hold everything a sonar at pose can reach. */
    void cover(const mrpt::math::TPose2D& pose);

    MappingParams m_params;
    mrpt::maps::COccupancyGridMap2D m_grid;
    bool m_sized{false};
    std::optional<std::pair<double, mrpt::math::TPose2D>> m_lastPose;
    std::deque<Pending> m_pending;
    robot::FreshSonars m_fresh;
    std::size_t m_inserted{0};
    std::vector<PlacedEcho> m_placed;
};

}  // namespace marco::mapping
