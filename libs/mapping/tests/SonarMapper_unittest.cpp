// SPDX-License-Identifier: BSD-3-Clause
// The sonar map: echoes placed where the robot was when they fired, a wall seen from a drive
// along it marked where it is with free floor before it, the truth scored against itself as
// perfect, bad parameters refused by name, and the map kept at the end marking each arc where
// the growing map explains it (or whole, where nothing does).
#include <gtest/gtest.h>
#include <marco/map/World.h>
#include <marco/mapping/MapScore.h>
#include <marco/mapping/RawlogMapping.h>
#include <marco/mapping/SonarMapper.h>
#include <marco/sim/Simulator.h>

using namespace marco;
using mrpt::math::TPose2D;

namespace
{
robot::SonarReading ahead(double range, double t)
{
    robot::SonarReading r;
    r.id = 3;
    r.sensor_pose = {0, 0, 0};
    r.range = range;
    r.echo = true;
    r.time = t;
    return r;
}

bool occupied(const mrpt::maps::COccupancyGridMap2D& g, double x, double y)
{
    return g.getPos(static_cast<float>(x), static_cast<float>(y)) < 0.35f;
}
}  // namespace

TEST(SonarMapper, AnEchoIsPlacedWhereTheRobotWasWhenItsSonarFired)
{
    mapping::SonarMapper mapper;
    mapper.addPose(0.0, TPose2D(0, 0, 0));
    for (int k = 0; k < 5; ++k)
    {
        mapper.addReadings(0.5, std::vector{ahead(1.0, 0.5)});  // fired halfway: at x = 1 m
    }
    EXPECT_EQ(mapper.echoesInserted(), 0u) << "it waits for a pose after it";
    mapper.addPose(1.0, TPose2D(2, 0, 0));
    EXPECT_EQ(mapper.echoesInserted(), 5u);
    const auto& g = mapper.grid();
    // (MRPT marks the cell the range falls in: here the one ending echo_offset beyond it)
    const double beyond = mapper.params().echo_offset;
    EXPECT_TRUE(occupied(g, 1.98 + beyond, 0.0))
        << g.getPos(static_cast<float>(1.98 + beyond), 0.0f) << ": 1 m ahead of x = 1 m";
    EXPECT_FALSE(occupied(g, 1.0, 0.0));
    EXPECT_FALSE(occupied(g, 3.0, 0.0));
    EXPECT_GT(g.getPos(1.5f, 0.0f), 0.65f) << "the cone before the echo is free";
}

TEST(SonarMapper, EchoesFiredTogetherAreEachLaidAlongTheirOwnSonar)
{
    // the two rings fire together: the front sonar looks ahead, the rear one behind (MRPT
    // 2.5.8 inserts all of a CObservationRange's measurements from its first sensor's pose)
    mapping::SonarMapper mapper;
    mapper.addPose(0.0, TPose2D(0, 0, 0));
    robot::SonarReading front = ahead(1.0, 0.5), rear = ahead(2.0, 0.5);
    rear.id = 11;
    rear.sensor_pose = {-0.2, 0, M_PI};
    for (int k = 0; k < 5; ++k)
    {
        mapper.addReadings(0.5, std::vector{front, rear});
    }
    mapper.addPose(1.0, TPose2D(0, 0, 0));
    ASSERT_EQ(mapper.echoesInserted(), 10u);
    const auto& g = mapper.grid();
    const double beyond = mapper.params().echo_offset;
    EXPECT_TRUE(occupied(g, 0.98 + beyond, 0.0)) << "the front echo, 1 m ahead";
    EXPECT_TRUE(occupied(g, -2.18 - beyond, 0.0)) << "the rear echo, 2 m behind its sonar";
    EXPECT_NEAR(g.getPos(1.5f, 0.0f), 0.5f, 0.01f) << "unseen: nothing of the rear echo ahead";
    EXPECT_GT(g.getPos(-1.0f, 0.0f), 0.65f) << "the rear cone is free";
}

TEST(SonarMapper, AWallDrivenAlongIsMarkedWhereItIsWithFreeFloorBeforeIt)
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 8, 6);
    sim::Simulator sim(w, {}, TPose2D(1.5, 1.0, 0));  // 1 m from the wall at y = 0
    mapping::SonarMapper mapper;
    sim.setVelocity(0.3);
    for (int k = 0; k < 160; ++k)  // 16 s: to x = 6.3 m
    {
        const robot::RobotState s = sim.update(0.1);
        mapper.addState(s, sim.groundTruth());
    }
    mapper.flush();
    ASSERT_GT(mapper.echoesInserted(), 100u);
    const auto& g = mapper.grid();
    int wall = 0, floor = 0;
    for (double x = 2.5; x <= 5.5; x += 0.1)
    {
        // the wall's cells, within a cell behind its face, and the floor half way to it
        wall += occupied(g, x, -0.02) || occupied(g, x, -0.07) ? 1 : 0;
        floor += g.getPos(static_cast<float>(x), 0.5f) > 0.65f ? 1 : 0;
    }
    EXPECT_GE(wall, 28) << "of 31 points along the wall";
    EXPECT_GE(floor, 28) << "of 31 points on the floor before it";
}

TEST(RawlogMapping, ABuildGivesThePathOfThePosesThatPlacedTheEchoes)
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 8, 6);
    sim::Simulator sim(w, {}, TPose2D(1.5, 1.0, 0));
    sim.setVelocity(0.3);
    mapping::MappingParams params;
    params.poses = mapping::PoseSource::GroundTruth;
    mapping::SonarMapper mapper(params);
    const mapping::BuildResult r = mapping::buildFromRecording(sim, 5.0, mapper);
    ASSERT_GT(r.states, 40u);
    ASSERT_EQ(r.path.size(), r.states) << "a pose for each state fed";
    EXPECT_NEAR(r.path.front().x, 1.5, 0.05);
    EXPECT_NEAR(r.path.back().x, 1.5 + 0.3 * r.duration, 0.2) << "where the robot drove to";
    for (std::size_t k = 1; k < r.path.size(); ++k)
    {
        EXPECT_GE(r.path[k].x, r.path[k - 1].x - 1e-9) << "in order";
    }
}

TEST(SonarMapper, TheTrueMapScoresPerfectAndAnEmptyOneNothing)
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 4, 3);
    map::RasterParams rp;
    rp.resolution = 0.05;
    const map::Raster truth = map::rasterize(w, rp);
    const auto perfect = mapping::scoreMap(truth.grid, truth, {1, 1});
    EXPECT_GT(perfect.wall_cells, 100u);
    EXPECT_EQ(perfect.walls_found, perfect.wall_cells);
    EXPECT_EQ(perfect.free_marked_occupied, 0u);
    EXPECT_EQ(perfect.explored_cells, perfect.reachable_cells);
    const mapping::SonarMapper nothing;
    const auto empty = mapping::scoreMap(nothing.grid(), truth, {1, 1});
    EXPECT_EQ(empty.walls_found, 0u);
    EXPECT_EQ(empty.exploredShare(), 0.0);
    EXPECT_EQ(empty.reachable_cells, perfect.reachable_cells);
    EXPECT_THROW(mapping::scoreMap(truth.grid, truth, {-5, 1}), std::invalid_argument)
        << "scored from off the floor";
}

TEST(SonarMapper, BadParametersAreRefusedByName)
{
    mapping::MappingParams p;
    p.resolution = 0;
    try
    {
        mapping::SonarMapper m(p);
        FAIL() << "a cell of 0 mm was accepted";
    }
    catch (const core::ParamError& e)
    {
        EXPECT_EQ(e.key(), "resolution_mm");
    }
    p = {};
    p.occupied_certainty = 0.4;
    EXPECT_THROW(mapping::SonarMapper{p}, core::ParamError);
}

namespace
{
/** A drive round a 6 m x 4 m room with a box in it, along its walls and across, mapped by the
 *  true poses: the walls are met head on and obliquely. */
mapping::SonarMapper roomDriven(const mapping::MappingParams& params, map::Raster* truth)
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 6, 4);
    w.objects.push_back(map::rectangleObject("box", map::ObjectCode::Fixed, 3.5, 1.5, 4, 2.5));
    sim::Simulator sim(w, {}, TPose2D(1.0, 1.0, 0));
    mapping::SonarMapper mapper(params);
    const auto drive = [&](double speed, double turn, double seconds)
    {
        sim.setVelocity(speed);
        sim.setRotationalVelocity(turn);
        for (double t = 0; t < seconds; t += 0.1)
        {
            const robot::RobotState s = sim.update(0.1);
            mapper.addState(s, sim.groundTruth());
        }
    };
    drive(0.3, 0.0, 6.0);    // along the south wall, towards the box
    drive(0.0, 0.5, M_PI);   // half a turn on the spot
    drive(0.3, 0.1, 8.0);    // back, curving north
    drive(0.0, -0.5, M_PI);  // and round again
    drive(0.3, -0.05, 8.0);
    mapper.flush();
    if (truth != nullptr)
    {
        map::RasterParams rp;
        rp.resolution = 0.05;
        *truth = map::rasterize(w, rp);
    }
    return mapper;
}
}  // namespace

TEST(SonarMapper, TheMapKeptMarksEachArcOnlyWhereTheGrowingMapExplainsIt)
{
    map::Raster truth;
    const mapping::SonarMapper mapper = roomDriven({}, &truth);
    ASSERT_GT(mapper.echoesInserted(), 500u);
    mapping::MappingParams whole;  // nothing explains an echo: every arc marked across its cone
    whole.explaining_occupancy = 1.0;
    const mapping::SonarMapper unrefined = roomDriven(whole, nullptr);
    ASSERT_EQ(unrefined.echoesInserted(), mapper.echoesInserted());
    const auto kept = mapping::scoreMap(mapper.finalMap(), truth, {1, 1});
    const auto plain = mapping::scoreMap(unrefined.finalMap(), truth, {1, 1});
    // (on this drive: 73 % of the walls and 3.1 % of the floor marked by whole arcs; 79 % and
    // 2.2 % by the arcs explained)
    EXPECT_LT(kept.falseShare(), 0.8 * plain.falseShare())
        << "arcs laid on floor the growing map holds free: " << kept.falseShare() << " against "
        << plain.falseShare();
    EXPECT_GE(kept.wallShare(), plain.wallShare())
        << "the walls are where the arcs are explained: " << kept.wallShare() << " against "
        << plain.wallShare();
    EXPECT_GT(kept.wallShare(), 0.7);
}

TEST(SonarMapper, AnEchoNothingExplainsIsMarkedWholeAndUnrefinedTheMapKeptIsTheGrowingOne)
{
    // echoes 2 m away, fanned out across 40 deg, free the floor 1 m ahead (two or three
    // cones over each cell); one echo at 1 m is
    // then explained by no cell of its arc, and is marked across its cone as it was at first
    const auto build = [](const mapping::MappingParams& params, bool shortEcho)
    {
        mapping::SonarMapper mapper(params);
        mapper.addPose(0.0, TPose2D(0, 0, 0));
        for (double deg = -20; deg <= 20; deg += 5)
        {
            robot::SonarReading far = ahead(2.0, 0.1);
            far.sensor_pose.phi = DEG2RAD(deg);
            mapper.addReadings(0.1, std::vector{far});
        }
        if (shortEcho)
        {
            mapper.addReadings(0.2, std::vector{ahead(1.0, 0.2)});
        }
        mapper.addPose(1.0, TPose2D(0, 0, 0));
        return mapper;
    };
    const auto leastFree = [](const mrpt::maps::COccupancyGridMap2D& g)
    {
        float least = 1;  // along the axis, about where the echo at 1 m lays its arc
        for (double x = 0.9; x <= 1.2; x += 0.01)
        {
            least = std::min(least, g.getPos(static_cast<float>(x), 0.0f));
        }
        return least;
    };
    const mapping::MappingParams defaults;
    const auto with = build(defaults, true).finalMap(), without = build(defaults, false).finalMap();
    EXPECT_GT(leastFree(with), 0.5f) << "still free, by the others";
    EXPECT_LT(leastFree(with), leastFree(without) - 0.02f) << "but marked by the echo at 1 m";

    mapping::MappingParams unrefined;
    unrefined.refine_arcs = false;
    const auto mapper = build(unrefined, true);
    const auto kept = mapper.finalMap();
    ASSERT_EQ(kept.getSizeX(), mapper.grid().getSizeX());
    ASSERT_EQ(kept.getSizeY(), mapper.grid().getSizeY());
    EXPECT_EQ(kept.getRawMap(), mapper.grid().getRawMap());
    mapping::MappingParams bad;
    bad.explaining_occupancy = 1.5;
    EXPECT_THROW(mapping::SonarMapper{bad}, core::ParamError);
    bad = {};
    bad.refined_arc_width = 0;
    EXPECT_THROW(mapping::SonarMapper{bad}, core::ParamError);
}
