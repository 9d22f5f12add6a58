// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/behaviour/Engine.h>
#include <marco/core/Params.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/sim/Simulator.h>

using namespace marco;
using namespace marco::behaviour;

namespace
{
/** A state whose sonars hear nothing but `echoes` (sonar id, range in m). */
robot::RobotState hearing(std::initializer_list<std::pair<int, double>> echoes)
{
    robot::RobotState s;
    const auto poses = robot::pioneer2dx::sonarPoses();
    for (int id = 0; id < 16; ++id)
    {
        s.sonars.push_back({id, poses[static_cast<std::size_t>(id)], 5.0, false, 0});
    }
    for (const auto& [id, range] : echoes)
    {
        s.sonars[static_cast<std::size_t>(id)].echo = true;
        s.sonars[static_cast<std::size_t>(id)].range = range;
    }
    return s;
}

Engine engineWith(std::initializer_list<const char*> names)
{
    Engine e;
    for (const char* n : names)
    {
        e.add(makeBehaviour(n));
        e.activate(n, 0);
    }
    return e;
}
}  // namespace

TEST(Fuzzy, TrianglesRulesAndCentroids)
{
    const Domain d{-100, 100, 201};
    const FuzzySet t = FuzzySet::triangle(d, 30, 10);
    EXPECT_NEAR(t.centroid(), 30, 1e-9);
    EXPECT_DOUBLE_EQ(t.height(), 1.0);
    FuzzySet f(d);
    EXPECT_TRUE(f.empty());
    f.addRule(0.5, t);
    EXPECT_DOUBLE_EQ(f.height(), 0.5) << "cut at the rule's truth";
    f.addRule(1.0, FuzzySet::triangle(d, -30, 10));
    EXPECT_NEAR(f.centroid(), -30 + 60 * (0.5 * 0.75 * 20) / (0.5 * 0.75 * 20 + 10), 0.5)
        << "pulled to the truer rule";
    EXPECT_DOUBLE_EQ(near(0.1, 0.2, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(near(0.6, 0.2, 1.0), 0.5);
    EXPECT_DOUBLE_EQ(near(2.0, 0.2, 1.0), 0.0);
}

TEST(Engine, ConstantVelocityAloneDrivesStraightAtItsSpeed)
{
    Engine e = engineWith({"constant_velocity"});
    const auto out = e.step(hearing({}), 0);
    ASSERT_TRUE(out.speed_mmps);
    EXPECT_NEAR(*out.speed_mmps, 100, 0.5);
    EXPECT_FALSE(out.turn_dps) << "no opinion on turning";
}

TEST(Engine, StopTakesPrecedenceButLeavesTurning)
{
    Engine e = engineWith({"constant_velocity", "stop", "avoid_collision"});
    const auto out = e.step(hearing({{1, 0.4}}), 0);  // something to the front left
    ASSERT_TRUE(out.speed_mmps);
    EXPECT_NEAR(*out.speed_mmps, 0, 1.0);
    ASSERT_TRUE(out.turn_dps);
    EXPECT_LT(*out.turn_dps, -5) << "avoid-collision still turns it away, to the right";
}

TEST(Engine, AvoidCollisionTurnsAwayAndSlowsBeforeWhatIsAhead)
{
    Engine e = engineWith({"constant_velocity", "avoid_collision"});
    auto out = e.step(hearing({{2, 0.5}}), 0);  // front left
    EXPECT_LT(*out.turn_dps, -5);
    out = e.step(hearing({{5, 0.5}}), 0);  // front right
    EXPECT_GT(*out.turn_dps, 5);
    out = e.step(hearing({{3, 0.3}, {4, 0.3}, {6, 0.6}}), 0);  // ahead, the right less free
    EXPECT_LT(*out.speed_mmps, 50) << "slows";
    EXPECT_GT(*out.turn_dps, 5) << "to the freer side: left";
    out = e.step(hearing({{3, 4.0}}), 0);  // far away: no concern
    EXPECT_NEAR(*out.speed_mmps, 100, 0.5);
    EXPECT_FALSE(out.turn_dps);
}

TEST(Engine, KeepOffSlowsToTheCautionSpeedNearObstacles)
{
    Engine e = engineWith({"constant_velocity", "keep_off"});
    EXPECT_NEAR(*e.step(hearing({}), 0).speed_mmps, 100, 0.5);
    const auto out = e.step(hearing({{3, 0.3}}), 0);  // near, ahead: fully cautious
    EXPECT_NEAR(*out.speed_mmps, 30, 1.0);
    const double partly = *e.step(hearing({{3, 1.3}}), 0).speed_mmps;  // half near
    EXPECT_GT(partly, 30);
    EXPECT_LT(partly, 100);
}

TEST(Engine, ParametersAreCheckedAndChangeOnlyTheirBehaviour)
{
    Engine e = engineWith({"constant_velocity", "keep_off"});
    try
    {
        e.get("avoid_collision");
        FAIL() << "not loaded";
    }
    catch (const std::invalid_argument&)
    {
    }
    try
    {
        e.get("keep_off").set("sensitivity", 5);
        FAIL() << "accepted 5";
    }
    catch (const core::ParamError& err)
    {
        EXPECT_EQ(err.key(), "sensitivity");
        EXPECT_NE(std::string(err.what()).find("outside 0.2 to 2"), std::string::npos)
            << err.what();
    }
    EXPECT_THROW(e.get("keep_off").set("speed", 1), core::ParamError);
    e.get("constant_velocity").set("speed_mmps", 250);
    EXPECT_NEAR(*e.step(hearing({}), 0).speed_mmps, 250, 0.5) << "live";
    EXPECT_DOUBLE_EQ(e.get("keep_off").get("caution_speed_mmps"), 30) << "the other untouched";
    EXPECT_THROW(makeBehaviour("dance"), std::invalid_argument);
}

TEST(Engine, TimeoutsSwitchABehaviourOff)
{
    Engine e;
    e.add(makeBehaviour("constant_velocity"));
    e.add(makeBehaviour("stop"));
    e.get("stop").timeout_ms = 500;
    e.activate("constant_velocity", 0);
    e.activate("stop", 0);
    EXPECT_NEAR(*e.step(hearing({}), 0.4).speed_mmps, 0, 1.0);
    EXPECT_NEAR(*e.step(hearing({}), 0.5).speed_mmps, 100, 0.5) << "stop's 500 ms are over";
    EXPECT_FALSE(e.isActive("stop"));
    e.deactivate("constant_velocity");
    EXPECT_FALSE(e.step(hearing({}), 1).speed_mmps) << "nothing active, no opinion";
}

TEST(Engine, WandersACorridorWithoutTouchingIt)
{
    // constant velocity, keep-off and avoid-collision down a 1.6 m corridor with a pillar
    // jutting out at 6 m: past it in two simulated minutes, without a touch
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 12, 1.6);
    w.objects.push_back(map::rectangleObject("pillar", map::ObjectCode::Fixed, 6.0, 0.0, 0.3, 0.5));
    sim::Simulator sim(w, {}, mrpt::math::TPose2D(1.0, 0.8, 0));
    Engine e = engineWith({"constant_velocity", "keep_off", "avoid_collision"});
    for (int k = 0; k < 1200; ++k)
    {
        const auto s = sim.update(0.1);
        const auto out = e.step(s, s.time);
        sim.setVelocity(out.speed_mmps.value_or(0) / 1000.0);
        sim.setRotationalVelocity(mrpt::DEG2RAD(out.turn_dps.value_or(0)));
    }
    EXPECT_EQ(sim.collisions(), 0u);
    EXPECT_GT(sim.groundTruth().x, 6.6)
        << "past the pillar: at (" << sim.groundTruth().x << ", " << sim.groundTruth().y << ")";
}

namespace
{
/** The engine driving the simulator for `seconds`. */
void drive(sim::Simulator& sim, Engine& e, double seconds)
{
    for (int k = 0; k < static_cast<int>(seconds / 0.1); ++k)
    {
        const auto s = sim.update(0.1);
        const auto out = e.step(s, s.time);
        sim.setVelocity(out.speed_mmps.value_or(0) / 1000.0);
        sim.setRotationalVelocity(mrpt::DEG2RAD(out.turn_dps.value_or(0)));
    }
}

map::World openRoom()
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 8, 6);
    return w;
}
}  // namespace

TEST(Engine, GoToAndAttendAtAPosition)
{
    for (const char* name : {"go_to_pos", "attend_at_pos"})
    {
        sim::Simulator sim(openRoom(), {}, mrpt::math::TPose2D(1.0, 1.0, M_PI));  // facing away
        Engine e;
        e.add(makeBehaviour(name));
        e.get(name).set("x_mm", 5000);
        e.get(name).set("y_mm", 4000);
        e.activate(name, 0);
        drive(sim, e, 40);
        const auto p = sim.state().odometry;
        EXPECT_LT(std::hypot(p.x - 5.0, p.y - 4.0), 0.2)
            << name << " at (" << p.x << ", " << p.y << ")";
        EXPECT_LT(std::abs(sim.state().velocity), 0.05) << name << " comes to rest";
    }
}

TEST(Engine, TurnToAndStopCollision)
{
    sim::Simulator sim(openRoom(), {}, mrpt::math::TPose2D(2.0, 3.0, 0));
    Engine e;
    e.add(makeBehaviour("turn_to"));
    e.get("turn_to").set("heading_deg", -120);
    e.activate("turn_to", 0);
    drive(sim, e, 15);
    EXPECT_NEAR(mrpt::RAD2DEG(sim.state().odometry.phi), -120, 2.0);

    sim::Simulator sim2(openRoom(), {}, mrpt::math::TPose2D(2.0, 3.0, 0));
    Engine f = engineWith({"constant_velocity", "stop_collision"});
    f.get("constant_velocity").set("speed_mmps", 300);
    drive(sim2, f, 40);
    EXPECT_EQ(sim2.collisions(), 0u) << "stopped before the wall";
    EXPECT_GT(sim2.groundTruth().x, 6.5) << "but close to it";
    EXPECT_NEAR(sim2.groundTruth().y, 3.0, 0.05) << "without turning";
}
