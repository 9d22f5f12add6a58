// SPDX-License-Identifier: BSD-3-Clause
// The odometry corrected by a run's own sonar echoes: the scale of its turns, then its
// heading's drift piece by piece, that make the echoes agree most, i.e. lay them on the fewest
// cells (the least entropy of where they fall). Borenstein and Feng (UMBmark, 1996) showed that a
// wheeled robot's dead reckoning drifts mostly by systematic errors (a wheelbase or a wheel a
// little off), and of those the turn's turns every map built by it; here it is found without a map
// or a reference, over the whole run, where the echoes of a wall seen again agree only when
// the turns between were measured right (self-calibration by the sharpness of what is sensed,
// as Sheehan, Harrison and Newman calibrate a laser, 2010). An echo counts as its arc across
// the cone, not the point on the sonar's axis: the axis points of a wall met obliquely lie off
// it by where they were seen from, and a robot circling by right odometry had its turns found
// 0.55 % too large by them, against less than 0.1 % by the arcs. The distance's scale cannot be
// found so (a map shrunk is sharper). The heading's random drift is then taken out piece by
// piece (a correction spread over each 5 m of travel, searched one piece after the other, in
// passes): a batch estimate of the heading alone, by the same measure. What remains is the
// drift of the position. Written here: MRPT calibrates no odometry, and its grid SLAM
// (CMetricMapBuilderRBPF) needs a range scan per step, which a ring of 16 sonars firing two at
// a time is not.
//
//   const auto c = mapping::calibrateOdometry(states);   // a whole run's robot states
//   const auto poses = mapping::recalibrated(odometry, c);
#pragma once

#include <marco/core/Units.h>
#include <marco/robot/Robot.h>
#include <mrpt/math/TPose2D.h>

#include <cstddef>
#include <vector>

namespace marco::mapping
{
struct CalibrationParams
{
    /** (Default=3 %) the turn's scale is searched within this of 1, each way. */
    double max_turn_error{0.03};
    /** (Default=0.05 %) the finest step of that search. */
    double turn_step{0.0005};
    /** m (Default=50 mm) the cells the echoes' spread is measured on (on the office's
     *  exploration, seeds 1-10, by axis points, the maps so built found 83.2 % of the walls on
     *  50 mm cells, 82.4 % on 100 mm and 79.8 % on 200 mm). */
    double cell{0.05};
    /** rad (Default=25 deg) an echo's arc: the transducer's cone. */
    double arc_width{DEG2RAD(25.0)};
    /** (Default=5) points sampled along the arc. */
    std::size_t arc_points{5};
    /** m (Default=5 m) the heading's drift is corrected piece by piece, each this much of the
     *  odometry's travel; 0: only the turn's scale. On the office's exploration, seeds 21-40,
     *  5 m pieces found 83.1 % of the walls on average with 4.4 % false against 81.9 % and
     *  4.6 % by the scale alone; 3, 4 and 10 m did no better on seeds 1-20. */
    double piece{5.0};
    /** rad (Default=1 deg) a piece's correction is searched within this, each way. */
    double max_piece_turn{DEG2RAD(1.0)};
    /** rad (Default=0.1 deg) the finest step of that search. */
    double piece_step{DEG2RAD(0.1)};
    /** (Default=3) passes over the pieces. */
    int passes{3};
    /** m (Default=3 m) farther echoes are left out. */
    double max_range{3.0};
};

/** A run's odometry calibrated: each step's turn divided by turn_scale, and the heading turned
 *  by its piece's correction, spread over the piece's steps by their travel. */
struct OdometryCalibration
{
    double turn_scale{1};  //!< the odometry's turn over the true one
    struct Piece
    {
        std::size_t first{0}, last{0};  //!< the poses it spans (its steps end at first+1..last)
        double turn{0};                 //!< rad, the heading's correction over it
    };
    std::vector<Piece> pieces;
    double entropy{0};         //!< of the echoes laid by the calibrated odometry, nats
    double entropy_before{0};  //!< of the echoes laid by the odometry as it is, nats
    std::size_t echoes{0};     //!< the echoes laid
};

/** The turn's scale, then the pieces' corrections, that lay the echoes of `states` (a run's,
 *  in order: their wheels' odometry, RobotState::wheel_odometry or else odometry, and their
 *  sonars' echoes within max_range) on the fewest cells; none when there is no echo. Throws
 *  std::invalid_argument for bad params. */
OdometryCalibration calibrateOdometry(const std::vector<robot::RobotState>& states,
                                      const CalibrationParams& params = {});

/** The poses `odometry` (in order) gives corrected by calibration, from the same first pose. */
std::vector<mrpt::math::TPose2D> recalibrated(const std::vector<mrpt::math::TPose2D>& odometry,
                                              const OdometryCalibration& calibration);

}  // namespace marco::mapping
