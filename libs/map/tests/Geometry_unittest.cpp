// SPDX-License-Identifier: BSD-3-Clause
#include "TestUtil.h"

#include <marco/map/Geometry.h>

using namespace marco::map;

TEST(Geometry, SignedAreaAndPerimeter)
{
    const Polygon ccw = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
    const Polygon cw(ccw.rbegin(), ccw.rend());
    EXPECT_DOUBLE_EQ(signedArea(ccw), 2.0);
    EXPECT_DOUBLE_EQ(signedArea(cw), -2.0);
    EXPECT_DOUBLE_EQ(perimeter(ccw), 6.0);
}

TEST(Geometry, SelfIntersection)
{
    EXPECT_FALSE(selfIntersects({{0, 0}, {2, 0}, {2, 1}, {0, 1}}));
    EXPECT_TRUE(selfIntersects({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));           // a bow tie
    EXPECT_FALSE(selfIntersects({{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}}));  // concave is fine
}

TEST(Geometry, FreeAreaUnitesOverlappingObjects)
{
    World w;
    MapObject room;
    room.code = ObjectCode::Outline;
    room.shape = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    w.outline = room;
    MapObject a;
    a.shape = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    a.pose = {1, 1, 0};
    MapObject b = a;
    b.pose = {2, 2, 0};  // overlaps a by 1 x 1
    MapObject outside = a;
    outside.pose = {9, 9, 0};  // only a quarter inside the room
    w.objects = {a, b, outside};
    const FreeArea f = exactFreeArea(w, w.bounds());
    EXPECT_TRUE(f.exact);
    EXPECT_TRUE(f.bounded);
    EXPECT_NEAR(f.m2, 100.0 - 7.0 - 1.0, 1e-9);
}

TEST(Geometry, FreeAreaWithoutOutlineIsMeasuredOverTheRegion)
{
    World w;
    MapObject a;
    a.shape = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    w.objects = {a};
    const FreeArea f = exactFreeArea(w, Bounds{-1, -1, 2, 2, true});
    EXPECT_FALSE(f.bounded);
    EXPECT_NEAR(f.m2, 8.0, 1e-9);
}

TEST(Geometry, SelfCrossingPolygonsAreNotExact)
{
    World w;
    MapObject room;
    room.code = ObjectCode::Outline;
    room.shape = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
    w.outline = room;
    EXPECT_FALSE(exactFreeArea(w, w.bounds()).exact);
}
