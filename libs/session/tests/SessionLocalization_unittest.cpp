// SPDX-License-Identifier: BSD-3-Clause
// The sonar localiser in the session, as the window drives it: "set pose here" starts it at a
// pose and the navigator then steers by its estimate, which stays near the truth while the
// wheels drift; global localisation shows its particles and is lost until they converge;
// stopping it gives the odometry back; without a robot it is refused; with
// SessionParams::localization enabled it tracks from the moment a robot is connected.
#include "SessionTesting.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace marco;
using namespace marco::session;
using namespace marco::session::testing;
namespace cmd = marco::session::command;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
double distance(const TPose2D& a, const TPose2D& b)
{
    return std::hypot(a.x - b.x, a.y - b.y);
}

SessionParams drifting()
{
    SessionParams p = unpaced();
    p.open.sim.odometry_distance_bias = 0.05;  // (a worn robot: its odometry shows it at once)
    p.open.sim.odometry_turn_bias = 0.03;
    return p;
}
}  // namespace

TEST(SessionLocalization, SetPoseHereStartsItAndTheNavigatorSteersByItsEstimate)
{
    Session s(drifting());
    s.post(cmd::LoadMap{kOffice});
    s.post(cmd::Connect{"sim"});
    auto snap = waitFor(s, [](const auto& x) { return connected(x) && x.robot.ground_truth; });
    ASSERT_TRUE(snap->robot.ground_truth);
    EXPECT_FALSE(snap->localization) << "off until started";

    s.post(cmd::Localize{*snap->robot.ground_truth});  // the user's click, on the truth
    snap = waitFor(s, [](const auto& x) { return x.localization.has_value(); });
    ASSERT_TRUE(snap->localization);
    EXPECT_TRUE(snap->localization->converged) << "tracking from a pose: localised";
    ASSERT_TRUE(snap->localization->particles);
    EXPECT_EQ(snap->localization->particle_count, localize::LocalizeParams{}.particles);
    EXPECT_TRUE(said(*snap, "localising from ("));

    s.post(cmd::NavigateTo{{TPoint2D(7.4, 5.4)}});
    double worstEstimate = 0, worstWheels = 0;
    snap = waitFor(
        s,
        [&](const auto& x)
        {
            if (x.localization && x.robot.ground_truth)
            {
                worstEstimate = std::max(worstEstimate,
                                         distance(x.localization->estimate, *x.robot.ground_truth));
                worstWheels =
                    std::max(worstWheels, distance(x.localization->wheels, *x.robot.ground_truth));
            }
            return x.navigation.state == navigator::NavState::Arrived ||
                   x.navigation.state == navigator::NavState::Failed;
        });
    ASSERT_EQ(snap->navigation.state, navigator::NavState::Arrived)
        << snap->navigation.failure.message;
    ASSERT_TRUE(snap->localization);
    EXPECT_EQ(snap->robot.odometry.x, snap->localization->estimate.x)
        << "the robot's pose is the estimate";
    EXPECT_GT(snap->localization->updates, 30u);
    EXPECT_GT(worstWheels, 0.15) << "the wheels drift";
    EXPECT_LT(worstEstimate, 0.08) << "the estimate does not (wheels " << worstWheels << " m off)";
    EXPECT_LT(distance(*snap->robot.ground_truth, TPose2D(7.4, 5.4, 0)), 0.2) << "it truly arrived";
}

TEST(SessionLocalization, GlobalShowsItsParticlesLostUntilTheyConvergeAndStopGivesTheOdometryBack)
{
    SessionParams p = unpaced();
    p.particles_shown = 500;
    Session s(p);
    s.post(cmd::Localize{});
    auto snap = waitFor(
        s, [](const auto& x) { return said(x, "no robot is connected"); }, 50);
    EXPECT_TRUE(said(*snap, "localise: no robot is connected"));

    // connected without a map: a blank one, with nothing to localise against
    s.post(cmd::Connect{"sim"});
    s.post(cmd::Localize{});
    snap = waitFor(s, [](const auto& x) { return said(x, "no obstacle to localise against"); });
    EXPECT_TRUE(said(*snap, "localise: the map has no obstacle to localise against"));
    EXPECT_FALSE(snap->localization);
    s.post(cmd::Disconnect{});

    s.post(cmd::LoadMap{kOffice});
    s.post(cmd::Connect{"sim"});
    s.post(cmd::Localize{});
    snap = waitFor(s, [](const auto& x) { return x.localization.has_value(); });
    ASSERT_TRUE(snap->localization);
    EXPECT_FALSE(snap->localization->converged) << "spread over the office: lost";
    EXPECT_EQ(snap->localization->particle_count, localize::LocalizeParams{}.global_particles);
    ASSERT_TRUE(snap->localization->particles);
    EXPECT_LE(snap->localization->particles->size(), 500u);
    EXPECT_GT(snap->localization->particles->size(), 400u);
    EXPECT_TRUE(said(*snap, "localising globally"));

    s.post(cmd::StopLocalizing{});
    snap = waitFor(s, [](const auto& x) { return !x.localization.has_value(); });
    EXPECT_FALSE(snap->localization);
    EXPECT_FALSE(snap->robot.wheel_odometry) << "the odometry is the wheels' again";
    EXPECT_TRUE(said(*snap, "localisation stopped"));
}

TEST(SessionLocalization, EnabledInTheParametersItTracksFromTheConnection)
{
    SessionParams p = unpaced();
    p.localization.enabled = true;
    Session s(p);
    s.post(cmd::LoadMap{kOffice});
    s.post(cmd::Connect{"sim"});
    const auto snap = waitFor(s, [](const auto& x) { return connected(x) && x.localization; });
    ASSERT_TRUE(snap->localization);
    EXPECT_TRUE(snap->localization->converged);
    ASSERT_TRUE(snap->robot.ground_truth);
    EXPECT_LT(distance(snap->localization->estimate, *snap->robot.ground_truth), 0.05);
}
