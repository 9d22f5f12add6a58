// SPDX-License-Identifier: BSD-3-Clause
// The Pioneer 2-DX as the thesis used it: body, wheels, encoders and the published
// sonar ring geometry.
#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <cmath>
#include <vector>

namespace marco::robot::pioneer2dx
{
constexpr int kSonarCount = 16;
constexpr double kWidth = 0.38;       //!< m (44 cm long: from kBodyRear to kBodyFront)
constexpr double kBodyFront = 0.175;  //!< m, ahead of the wheel axle (the body ends there)
constexpr double kBodyRear = -0.265;  //!< m
constexpr double kAxleLength = 0.33;  //!< m between the wheels (approximate)
constexpr double kTopVelocity = 1.6;  //!< m/s
constexpr double kTopRotationalVelocity = 2 * M_PI;  //!< rad/s, what the simulated motors allow
constexpr double kSonarMinRange = 0.1;               //!< m
constexpr double kSonarMaxRange = 5.0;               //!< m
constexpr int kBumperSegments = 5;                   //!< per ring, front and rear

/** Sonar poses on the robot (x forward, y left, m; heading, rad), index = sonar number: the
 *  front ring 0-7 from left to right, the rear ring 8-15 from right to left. */
std::vector<mrpt::math::TPose2D> sonarPoses();

/** Points round the body's outline (the kBodyRear..kBodyFront x kWidth rectangle, robot frame,
 *  m), at most spacing_m apart: each side from its first corner on, counterclockwise from the
 *  front left corner. For measuring the body's clearance (map::DistanceField::bodyClearance).
 *  Throws std::invalid_argument unless spacing_m > 0. */
std::vector<mrpt::math::TPoint2D> bodyOutline(double spacing_m = 0.02);

}  // namespace marco::robot::pioneer2dx
