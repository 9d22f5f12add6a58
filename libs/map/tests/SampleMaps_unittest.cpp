// SPDX-License-Identifier: BSD-3-Clause
// The bundled sample maps load, hold what their README says, and rasterise.
#include "TestUtil.h"

#include <marco/core/Units.h>
#include <marco/map/Geometry.h>
#include <marco/map/MapLoader.h>
#include <marco/map/Rasterizer.h>

using namespace marco;
using namespace marco::map;

namespace
{
World load(const std::string& rel)
{
    const LoadResult r = loadMap(std::string(MARCO_MAPS_DIR) + "/" + rel);
    if (!r.ok())
    {
        ADD_FAILURE() << r.error->str();
        return {};
    }
    for (const auto& w : r.warnings)
    {
        ADD_FAILURE() << "unexpected warning: " << w.str();
    }
    return *r.world;
}
}  // namespace

TEST(SampleMaps, Office)
{
    const World w = load("office/office.map");
    EXPECT_TRUE(w.outline);
    EXPECT_EQ(w.countObjects(ObjectCode::Fixed), 5u);
    EXPECT_EQ(w.countObjects(ObjectCode::Movable), 4u);
    const auto cabinet = std::find_if(w.objects.begin(), w.objects.end(),
                                      [](const MapObject& o) { return o.name == "cabinet"; });
    ASSERT_NE(cabinet, w.objects.end());
    EXPECT_NEAR(std::abs(signedArea(cabinet->shape)), 0.8 * 0.45, 1e-12)
        << "the 80 x 45 cm cabinet";
    const Raster r = rasterize(w);
    EXPECT_EQ(r.at(r.grid.x2idx(w.start->x), r.grid.y2idx(w.start->y)), CellClass::Free);
}

TEST(SampleMaps, CorridorIsBlockedAheadWithADoorToTheSide)
{
    const World w = load("corridor/corridor.map");
    ASSERT_TRUE(w.outline);
    ASSERT_EQ(w.objects.size(), 1u);
    EXPECT_EQ(w.objects[0].code, ObjectCode::Movable) << "the cardboard wall can be pushed";
    const Raster r = rasterize(w);
    auto cls = [&](double x, double y) { return r.at(r.grid.x2idx(x), r.grid.y2idx(y)); };
    EXPECT_EQ(cls(7.9, 1.0), CellClass::Movable) << "blocked ahead";
    EXPECT_EQ(cls(6.95, 2.075), CellClass::Free) << "the door";
    EXPECT_EQ(cls(6.0, 2.075), CellClass::Outside) << "the wall beside the door";
    EXPECT_EQ(cls(6.45, 4.0), CellClass::Free) << "the room behind the door";
}

TEST(SampleMaps, TableLegsAreTenTimesSmallerThanTheRobot)
{
    const World w = load("table_legs/table_legs.map");
    EXPECT_EQ(w.countObjects(ObjectCode::Fixed), 48u);
    for (const auto& o : w.objects)
    {
        EXPECT_NEAR(std::abs(signedArea(o.shape)), 0.04 * 0.04, 1e-12);
    }
    const Raster r = rasterize(w);
    EXPECT_EQ(r.count(CellClass::Fixed), 48u * 16u) << "each leg is 4 x 4 cells of 10 mm";
}

TEST(SampleMaps, Blank)
{
    const World w = load("blank/blank.map");
    EXPECT_FALSE(w.hasGeometry());
    const Raster r = rasterize(w);
    EXPECT_EQ(r.count(CellClass::Free), r.classes.size());
}

TEST(SampleMaps, AriaLab)
{
    const World w = load("aria/lab.map");
    EXPECT_EQ(w.format, MapFormat::Aria);
    EXPECT_EQ(w.segments.size(), 15u);
    EXPECT_EQ(w.points.size(), 12u);
    EXPECT_EQ(w.goals.size(), 2u);
    ASSERT_TRUE(w.start);
}

TEST(SampleMaps, RosTwoRooms)
{
    const World w = load("ros/two_rooms.yaml");
    ASSERT_TRUE(w.raster);
    EXPECT_NEAR(w.raster->getResolution(), 0.05, 1e-6);
    const Raster r = rasterize(w);
    EXPECT_EQ(r.width(), w.raster->getSizeX());
    EXPECT_EQ(r.at(r.grid.x2idx(1.5), r.grid.y2idx(1.5)), CellClass::Free);
    EXPECT_EQ(r.at(r.grid.x2idx(4.05), r.grid.y2idx(0.5)), CellClass::Obstacle) << "the wall";
    EXPECT_EQ(r.at(r.grid.x2idx(4.05), r.grid.y2idx(1.7)), CellClass::Free) << "the door";
}
