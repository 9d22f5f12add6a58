// SPDX-License-Identifier: BSD-3-Clause
// The odometry corrected by a run's own echoes: a robot circling in a room with odometry that
// over-measures its turns by 2 % is found to, within a tenth of that, and its calibrated path
// stays near the truth where the odometry's wanders; a heading that jumped once is put right
// piece by piece; a run spread wider than the entropy's dense grid is measured too; the path
// recomputed turns each step by the scale and by its piece's share; no echo, or odometry that is
// not a number, leaves the odometry as it is; bad params are refused.
#include <gtest/gtest.h>
#include <marco/map/World.h>
#include <marco/mapping/OdometryCalibration.h>
#include <marco/mapping/RawlogMapping.h>
#include <marco/sim/Simulator.h>
#include <mrpt/math/wrap2pi.h>

#include <cmath>
#include <limits>

using namespace marco;
using mrpt::math::TPose2D;

namespace
{
/** Two minutes of circling (0.3 m/s, 0.25 rad/s: a 1.2 m circle, about 5 turns) in a 6 x 5 m
 *  room with a pillar, by odometry that measures turns turn_bias too large. */
std::vector<robot::RobotState> circling(double turn_bias, bool sonars = true)
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 6, 5);
    w.objects.push_back(map::rectangleObject("pillar", map::ObjectCode::Fixed, 4.6, 3.6, 0.6, 0.6));
    sim::SimParams p;
    p.odometry_turn_bias = turn_bias;
    p.odometry_heading_noise = 0;
    p.odometry_distance_bias = 0;
    p.odometry_distance_noise = 0;
    p.sonars_enabled = sonars;
    sim::Simulator sim(w, p, TPose2D(3.0, 1.3, 0));
    sim.setVelocity(0.3);
    sim.setRotationalVelocity(0.25);
    std::vector<robot::RobotState> states;
    for (int k = 0; k < 1200; ++k)
    {
        states.push_back(sim.update(0.1));
    }
    return states;
}

double headingError(const TPose2D& a, const TPose2D& b)
{
    return std::abs(mrpt::math::wrapToPi(a.phi - b.phi));
}

std::vector<TPose2D> wheels(const std::vector<robot::RobotState>& states)
{
    std::vector<TPose2D> odometry;
    for (const auto& s : states)
    {
        odometry.push_back(s.wheels());
    }
    return odometry;
}

/** RMS of the heading's error along a path against the states' truth, rad. */
double rmsHeadingError(const std::vector<TPose2D>& path,
                       const std::vector<robot::RobotState>& states)
{
    double sq = 0;
    for (std::size_t k = 0; k < path.size(); ++k)
    {
        sq += std::pow(headingError(path[k], *states[k].ground_truth), 2);
    }
    return std::sqrt(sq / static_cast<double>(path.size()));
}
}  // namespace

TEST(OdometryCalibration, TurnsMeasuredTooLargeAreFoundFromTheEchoes)
{
    const auto states = circling(0.02);
    ASSERT_TRUE(states.back().ground_truth);
    const mapping::OdometryCalibration c = mapping::calibrateOdometry(states);
    EXPECT_GT(c.echoes, 2000u);
    EXPECT_NEAR(c.turn_scale, 1.02, 0.002) << "the simulator's odometry measures turns 2 % large";
    EXPECT_LT(c.entropy, c.entropy_before) << "the echoes lie on fewer cells";

    const auto odometry = wheels(states);
    const auto calibrated = mapping::recalibrated(odometry, c);
    ASSERT_EQ(calibrated.size(), odometry.size());
    const TPose2D& truth = *states.back().ground_truth;
    // (5 turns: the odometry's heading is 36 deg off by the end)
    EXPECT_GT(headingError(odometry.back(), truth), mrpt::DEG2RAD(25.0));
    EXPECT_LT(headingError(calibrated.back(), truth), mrpt::DEG2RAD(7.0));
    EXPECT_LT(std::hypot(calibrated.back().x - truth.x, calibrated.back().y - truth.y),
              std::hypot(odometry.back().x - truth.x, odometry.back().y - truth.y) / 3);
}

TEST(OdometryCalibration, ARunSpreadWiderThanTheDenseGridIsMeasuredAlike)
{
    // the circling twice over, the second time 150 m east: the echoes spread over 3000 cells of
    // 50 mm, wider than the entropy's dense grid, and are counted cell by cell instead
    auto states = circling(0.02);
    const std::size_t once = states.size();
    const double later = states.back().time - states.front().time + 0.1;
    for (std::size_t k = 0; k < once; ++k)
    {
        robot::RobotState s = states[k];
        s.time += later;
        s.odometry.x += 150;
        s.ground_truth->x += 150;
        for (auto& r : s.sonars)
        {
            r.time += later;
        }
        states.push_back(s);
    }
    const mapping::OdometryCalibration c = mapping::calibrateOdometry(states);
    EXPECT_NEAR(c.turn_scale, 1.02, 0.002);
    EXPECT_LT(c.entropy, c.entropy_before);
}

TEST(OdometryCalibration, AHeadingGoneWrongOnceIsTakenOutPieceByPiece)
{
    // right odometry, but 40 s into the run its heading jumps by 4 deg (a wheel slipped): every
    // pose after is turned by that about where it happened
    auto states = circling(0.0);
    const std::size_t kink = 400;
    const TPose2D at = states[kink].odometry;
    const double jump = mrpt::DEG2RAD(4.0);
    for (std::size_t k = kink; k < states.size(); ++k)
    {
        const TPose2D o = states[k].odometry;
        const double c = std::cos(jump), s = std::sin(jump);
        states[k].odometry = {at.x + c * (o.x - at.x) - s * (o.y - at.y),
                              at.y + s * (o.x - at.x) + c * (o.y - at.y), o.phi + jump};
    }
    const auto odometry = wheels(states);
    mapping::CalibrationParams byScale;
    byScale.piece = 0;
    const auto scaleOnly = mapping::calibrateOdometry(states, byScale);
    EXPECT_TRUE(scaleOnly.pieces.empty());
    const auto c = mapping::calibrateOdometry(states);
    EXPECT_GE(c.pieces.size(), 6u) << "36 m in pieces of 5 m";
    EXPECT_LT(c.entropy, scaleOnly.entropy);
    const double before = rmsHeadingError(odometry, states);
    const double after = rmsHeadingError(mapping::recalibrated(odometry, c), states);
    EXPECT_GT(before, mrpt::DEG2RAD(2.5)) << "4 deg over two thirds of the run";
    EXPECT_LT(after, before / 2) << mrpt::RAD2DEG(before) << " deg RMS before; turn scale "
                                 << c.turn_scale;
}

TEST(OdometryCalibration, ARightOdometryIsLeftAsItIs)
{
    const mapping::OdometryCalibration c = mapping::calibrateOdometry(circling(0.0));
    EXPECT_NEAR(c.turn_scale, 1.0, 0.002) << "(by the sonars axis points: 1.0055)";
}

TEST(OdometryCalibration, APiecesCorrectionIsSpreadOverItsStepsByTheirTravel)
{
    // two half-metre steps ahead, then a turn on the spot: a piece over all three turns the
    // heading by 0.2 rad, 0.1 by each step that moves and none by the turn
    const std::vector<TPose2D> odometry{{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {1, 0, 1}};
    mapping::OdometryCalibration c;
    c.pieces.push_back({0, 3, 0.2});
    const auto p = mapping::recalibrated(odometry, c);
    EXPECT_NEAR(p[1].phi, 0.1, 1e-12);
    EXPECT_NEAR(p[2].phi, 0.2, 1e-12);
    EXPECT_NEAR(p[3].phi, 1.2, 1e-12);
    EXPECT_NEAR(p[2].x, 0.5 + 0.5 * std::cos(0.1), 1e-12) << "the second step along 0.1 rad";
}

TEST(OdometryCalibration, TheRecalibratedPathTurnsEachStepByTheScale)
{
    // a quarter turn on the spot measured as 0.55 pi, then a metre ahead along it
    const double measured = 0.55 * M_PI;
    const std::vector<TPose2D> odometry{
        {1, 1, 0}, {1, 1, measured}, {1 + std::cos(measured), 1 + std::sin(measured), measured}};
    mapping::OdometryCalibration c;
    c.turn_scale = 1.1;
    const auto p = mapping::recalibrated(odometry, c);
    ASSERT_EQ(p.size(), 3u);
    EXPECT_NEAR(p[0].x, 1, 1e-12);
    EXPECT_NEAR(p[1].phi, 0.5 * M_PI, 1e-9) << "the turn divided by the scale";
    EXPECT_NEAR(p[2].x, 1.0, 1e-9) << "the metre driven along the turn's true end";
    EXPECT_NEAR(p[2].y, 2.0, 1e-9);
    c.turn_scale = 1;
    EXPECT_NEAR(mapping::recalibrated(odometry, c)[2].x, odometry[2].x, 1e-12)
        << "a scale of 1 is the odometry";
}

TEST(OdometryCalibration, NoEchoOrOdometryNotANumberLeavesItAsItIsAndBadParamsAreRefused)
{
    const mapping::OdometryCalibration c = mapping::calibrateOdometry(circling(0.02, false));
    EXPECT_EQ(c.echoes, 0u);
    EXPECT_EQ(c.turn_scale, 1.0);
    EXPECT_EQ(mapping::calibrateOdometry({}).echoes, 0u);
    // odometry gone bad (not a number): its echoes land nowhere, and nothing is corrected
    auto states = circling(0.02);
    for (auto& s : states)
    {
        s.odometry.x = std::numeric_limits<double>::quiet_NaN();
    }
    const mapping::OdometryCalibration bad = mapping::calibrateOdometry(states);
    EXPECT_GT(bad.echoes, 0u);
    EXPECT_EQ(bad.turn_scale, 1.0);
    EXPECT_EQ(bad.entropy, 0.0);
    mapping::CalibrationParams p;
    p.cell = 0;
    EXPECT_THROW(mapping::calibrateOdometry({}, p), std::invalid_argument);
    p = {};
    p.max_turn_error = 1.5;
    EXPECT_THROW(mapping::calibrateOdometry({}, p), std::invalid_argument);
}
