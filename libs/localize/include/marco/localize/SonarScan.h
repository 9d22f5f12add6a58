// SPDX-License-Identifier: BSD-3-Clause
// A ring of sonar echoes as one sparse 2D range scan, the observation the grid's likelihood
// field can weigh. The transducers fire one at a time, each at its own pose on the robot and
// at its own moment: each echo is put where it was, through the odometry between its firing
// and now, and the scan is taken from the robot's centre at its latest odometry pose, with a
// ray for each echo's direction and every other ray invalid.
//
//   SonarScanBuilder ring(720, 5.0);
//   ring.add(robot.state());                   // every cycle
//   if (ring.size() >= 8) {
//       const auto scan = ring.take();           // echoes since the last take, then cleared
//   }
#pragma once

#include <marco/robot/Robot.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <array>
#include <cstddef>
#include <deque>
#include <utility>
#include <vector>

namespace marco::localize
{
/** One echo: the transducer's pose when it fired and the range it read. */
struct Echo
{
    mrpt::math::TPose2D sensor;  //!< in the frame asked for (odometry, or the robot's now)
    double range{0};             //!< m along the sensor's axis
    int sonar{0};                //!< the transducer's id
};

class SonarScanBuilder
{
public:
    /** rays: the scan's rays round the robot (at least 16); max_range (m): echoes farther, and
     *  readings with no echo, are left out. Throws std::invalid_argument for bad values. */
    SonarScanBuilder(std::size_t rays, double max_range);

    /** A state of the robot: its odometry pose at state.time is remembered (the last second's
     *  poses are kept), and its readings that fired since the last add() are kept as echo
     *  points in the odometry frame, the newest of each sonar only (at most a ring's worth:
     *  an update's time stays bounded). */
    void add(const robot::RobotState& state);
    /** Echo points kept since the last take(). */
    std::size_t size() const { return m_echoes.size(); }
    /** The odometry pose of the latest state added. */
    const mrpt::math::TPose2D& pose() const { return m_pose; }

    /** The echoes kept, as a scan from the robot's centre at pose(): a ray for each echo's
     *  direction (the nearer echo when two fall on one ray), the rest invalid. The kept echoes
     *  are cleared. */
    mrpt::obs::CObservation2DRangeScan take();
    /** The echoes kept, in the robot's frame at pose() (for tests and drawing). */
    std::vector<mrpt::math::TPoint2D> echoesInRobotFrame() const;
    /** The echoes kept, their sensors' poses in the robot's frame at pose(). */
    std::vector<Echo> echoes() const;
    /** Forgets the echoes kept. */
    void clear() { m_echoes.clear(); }

private:
    /** The odometry pose at time t, from the poses kept (the nearest two, interpolated). */
    mrpt::math::TPose2D poseAt(double t) const;

    std::size_t m_rays;
    double m_maxRange;
    std::deque<std::pair<double, mrpt::math::TPose2D>> m_history;  //!< (time, odometry pose)
    mrpt::math::TPose2D m_pose;
    std::vector<double> m_lastFired;  //!< by sonar id: when its kept reading fired
    std::vector<Echo> m_echoes;       //!< in the odometry frame
};

/** A sparse scan (a few valid rays among many, as SonarScanBuilder::take() makes) as MRPT's
 *  likelihood field can weigh it. The field turns a scan into points with a minimum distance
 *  between consecutive ones (half a map cell), and MRPT then drops every valid ray that
 *  follows an invalid one, the first valid ray excepted: of a ring's echoes one would be
 *  left. So each echo but the first gets a lead: the invalid ray before it made valid, at the
 *  same range; the lead is the ray dropped, and the echo's own ray is kept. */
mrpt::obs::CObservation2DRangeScan scanForLikelihoodField(
    const mrpt::obs::CObservation2DRangeScan& sparse);

}  // namespace marco::localize
