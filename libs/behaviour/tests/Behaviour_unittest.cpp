// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/behaviour/Engine.h>
#include <marco/core/Params.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/sim/Simulator.h>

using namespace marco;
using namespace marco::behaviour;
using namespace mrpt::literals;  // _deg: degrees (deg/s) to radians (rad/s)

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
    ASSERT_TRUE(out.speed);
    EXPECT_NEAR(*out.speed, 0.100, 0.0005);
    EXPECT_FALSE(out.turn) << "no opinion on turning";
}

TEST(Engine, StopTakesPrecedenceButLeavesTurning)
{
    Engine e = engineWith({"constant_velocity", "stop", "avoid_collision"});
    const auto out = e.step(hearing({{1, 0.4}}), 0);  // something to the front left
    ASSERT_TRUE(out.speed);
    EXPECT_NEAR(*out.speed, 0, 0.001);
    ASSERT_TRUE(out.turn);
    EXPECT_LT(*out.turn, -5.0_deg) << "avoid-collision still turns it away, to the right";
}

TEST(Engine, AvoidCollisionTurnsAwayAndSlowsBeforeWhatIsAhead)
{
    Engine e = engineWith({"constant_velocity", "avoid_collision"});
    auto out = e.step(hearing({{2, 0.5}}), 0);  // front left
    EXPECT_LT(*out.turn, -5.0_deg);
    out = e.step(hearing({{5, 0.5}}), 0);  // front right
    EXPECT_GT(*out.turn, 5.0_deg);
    out = e.step(hearing({{3, 0.3}, {4, 0.3}, {6, 0.6}}), 0);  // ahead, the right less free
    EXPECT_LT(*out.speed, 0.050) << "slows";
    EXPECT_GT(*out.turn, 5.0_deg) << "to the freer side: left";
    out = e.step(hearing({{3, 4.0}}), 0);  // far away: no concern
    EXPECT_NEAR(*out.speed, 0.100, 0.0005);
    EXPECT_FALSE(out.turn);
}

TEST(Engine, KeepOffSlowsToTheCautionSpeedNearObstacles)
{
    Engine e = engineWith({"constant_velocity", "keep_off"});
    EXPECT_NEAR(*e.step(hearing({}), 0).speed, 0.100, 0.0005);
    const auto out = e.step(hearing({{3, 0.3}}), 0);  // near, ahead: fully cautious
    EXPECT_NEAR(*out.speed, 0.030, 0.001);
    const double partly = *e.step(hearing({{3, 1.3}}), 0).speed;  // half near
    EXPECT_GT(partly, 0.030);
    EXPECT_LT(partly, 0.100);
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
    EXPECT_NEAR(*e.step(hearing({}), 0).speed, 0.250, 0.0005) << "live";
    EXPECT_DOUBLE_EQ(e.get("keep_off").get("caution_speed_mmps"), 30) << "the other untouched";
    EXPECT_THROW(makeBehaviour("dance"), std::invalid_argument);
}

TEST(Behaviour, ParametersAreSetInTheirUnitAndHeldInSI)
{
    auto go = makeBehaviour("go_to_pos");
    const auto& p = go->parameters();
    ASSERT_EQ(p[2].name, "speed_mmps");
    EXPECT_DOUBLE_EQ(p[2].si, 0.2) << "the default, 200 mm/s, in m/s";
    go->set("x_mm", 5000);
    EXPECT_DOUBLE_EQ(go->get("x_mm"), 5000) << "read back as set";
    EXPECT_DOUBLE_EQ(p[0].si, 5.0);
    auto turn = makeBehaviour("turn_to");
    turn->set("heading_deg", -120);
    EXPECT_DOUBLE_EQ(turn->parameters()[0].si, -120.0_deg);
    EXPECT_DOUBLE_EQ(turn->parameters()[1].si, 30.0_deg) << "turn_dps' default, 30 deg/s";
    auto keep = makeBehaviour("keep_off");
    keep->set("sensitivity", 0.5);
    EXPECT_DOUBLE_EQ(keep->parameters()[1].si, 0.5) << "no unit: as set";
    EXPECT_THROW(Parameter("length_in", 1, 0, 2, "in"), std::invalid_argument);
    EXPECT_THROW(Parameter("speed_mmps", 2000, 0, 1200, "mm/s"), std::invalid_argument);
}

TEST(Engine, TimeoutsSwitchABehaviourOff)
{
    Engine e;
    e.add(makeBehaviour("constant_velocity"));
    e.add(makeBehaviour("stop"));
    e.get("stop").timeout = 0.5;
    e.activate("constant_velocity", 0);
    e.activate("stop", 0);
    EXPECT_NEAR(*e.step(hearing({}), 0.4).speed, 0, 0.001);
    EXPECT_NEAR(*e.step(hearing({}), 0.5).speed, 0.100, 0.0005) << "stop's 500 ms are over";
    EXPECT_FALSE(e.isActive("stop"));
    e.deactivate("constant_velocity");
    EXPECT_FALSE(e.step(hearing({}), 1).speed) << "nothing active, no opinion";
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
        sim.setVelocity(out.speed.value_or(0));
        sim.setRotationalVelocity(out.turn.value_or(0));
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
        sim.setVelocity(out.speed.value_or(0));
        sim.setRotationalVelocity(out.turn.value_or(0));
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
