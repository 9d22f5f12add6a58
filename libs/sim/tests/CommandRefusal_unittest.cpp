// SPDX-License-Identifier: BSD-3-Clause
// The simulator's command boundary (Robot.h's rule): an argument that is not finite, or a pose
// beyond robot::kMaxCoordinate, is refused with a CommandRefused event and the previous command
// stands; finite values however large are clamped. Nothing puts NaN into the pose.
#include <gtest/gtest.h>
#include <marco/sim/Simulator.h>
#include <mrpt/math/wrap2pi.h>

#include <cmath>
#include <limits>
#include <random>

using namespace marco;
using marco::sim::Simulator;
using mrpt::math::TPose2D;

namespace
{
map::World room()
{
    map::World world;
    world.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 10, 10);
    return world;
}

bool finite(const TPose2D& p)
{
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.phi);
}

std::vector<std::string> refusals(Simulator& sim)
{
    std::vector<std::string> out;
    for (const auto& e : sim.takeEvents())
    {
        if (e.kind == robot::RobotEventKind::CommandRefused)
        {
            out.push_back(e.message);
        }
    }
    return out;
}

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST(CommandRefusal, EveryCommandRefusesWhatIsNotANumber)
{
    Simulator sim(room(), {}, TPose2D(5, 5, 0));
    sim.setVelocity(0.2);
    sim.update(1.0);
    sim.setVelocity(kNan);
    sim.move(kInf);
    sim.setRotationalVelocity(-kInf);
    sim.setHeading(kInf);
    sim.setDeltaHeading(kNan);
    sim.setWheelVelocities(0.1, kNan);
    sim.setLimits({kNan, 1, 1, 1, 1, 1});
    sim.resetOdometry(TPose2D(kNan, 0, 0));
    sim.resetOdometry(TPose2D(0, 2e6, 0));  // 2000 km
    EXPECT_FALSE(sim.placeAt(TPose2D(0, 0, kNan)));
    sim.setGroundTruth(TPose2D(kInf, 0, 0));
    const auto refused = refusals(sim);
    ASSERT_EQ(refused.size(), 11u);
    EXPECT_EQ(refused[0], "setVelocity(nan): not a finite number");
    EXPECT_EQ(refused[5], "setWheelVelocities(0.1, nan): not a finite number");
    EXPECT_NE(refused[8].find("beyond 1000 km"), std::string::npos) << refused[8];
    for (int k = 0; k < 20; ++k)
    {
        const auto s = sim.update(0.1);
        ASSERT_TRUE(finite(s.odometry));
        ASSERT_TRUE(finite(*s.ground_truth));
    }
    EXPECT_NEAR(sim.state().velocity, 0.2, 1e-6) << "the previous command stands";
    EXPECT_NEAR(sim.info().limits.max_velocity, 0.75, 1e-9) << "the limits too";
    EXPECT_EQ(sim.collisions(), 0u) << "no phantom collision";
}

TEST(CommandRefusal, PlaceAtPutsTheBodyWhereItFitsAndLeavesTheOdometry)
{
    Simulator sim(room(), {}, TPose2D(5, 5, 0));
    const TPose2D odometry = sim.state().odometry;
    EXPECT_TRUE(sim.placeAt(TPose2D(2, 7, 4 * M_PI + 0.5)));
    EXPECT_NEAR(sim.groundTruth().x, 2, 1e-12);
    EXPECT_NEAR(sim.groundTruth().phi, 0.5, 1e-9) << "wrapped";
    EXPECT_EQ(sim.state().odometry, odometry);
    EXPECT_FALSE(sim.placeAt(TPose2D(0.1, 5, 0))) << "through the wall";
    EXPECT_FALSE(sim.placeAt(TPose2D(50, 5, 0))) << "off the map";
    EXPECT_NEAR(sim.groundTruth().x, 2, 1e-12);
    EXPECT_TRUE(refusals(sim).empty()) << "a place it does not fit is not a bad number";
}

// Seeded random commands with every kind of value, bad or absurd: the poses stay finite and
// within the room, whatever comes.
TEST(CommandRefusal, RandomCommandsNeverPutNanIntoThePose)
{
    std::mt19937_64 rng(20261215);
    const double values[] = {kNan, kInf, -kInf, 1e300, -1e300, 1e9,
                             -1e9, 0.0,  0.3,   -0.3,  2.0,    1e-300};
    const auto pick = [&]
    {
        return rng() % 3 == 0 ? std::normal_distribution<double>(0, 1)(rng)
                              : values[rng() % std::size(values)];
    };
    Simulator sim(room(), {}, TPose2D(5, 5, 0));
    for (int k = 0; k < 3000; ++k)
    {
        switch (rng() % 9)
        {
            case 0:
                sim.setVelocity(pick());
                break;
            case 1:
                sim.move(pick());
                break;
            case 2:
                sim.setRotationalVelocity(pick());
                break;
            case 3:
                sim.setHeading(pick());
                break;
            case 4:
                sim.setDeltaHeading(pick());
                break;
            case 5:
                sim.setWheelVelocities(pick(), pick());
                break;
            case 6:
                sim.setLimits({pick(), pick(), pick(), pick(), pick(), pick()});
                break;
            case 7:
                sim.resetOdometry(TPose2D(pick(), pick(), pick()));
                break;
            default:
                sim.placeAt(TPose2D(pick(), pick(), pick()));
                break;
        }
        const auto s = sim.update(0.05);
        ASSERT_TRUE(finite(s.odometry)) << "command " << k;
        ASSERT_TRUE(finite(*s.ground_truth)) << "command " << k;
        ASSERT_FALSE(sim.bodyCollides(*s.ground_truth)) << "command " << k;
        const auto l = sim.info().limits;
        ASSERT_TRUE(std::isfinite(l.max_velocity) && std::isfinite(l.acceleration));
    }
}
