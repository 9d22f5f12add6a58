// SPDX-License-Identifier: BSD-3-Clause
#include "TestUtil.h"

#include <marco/map/MapLoader.h>

using namespace marco;
using namespace marco::map;
using namespace marco::map::test;

TEST(MapLoader, FormatFromExtensionAndContent)
{
    TempDir dir("detect");
    dir.write("thesis.map", "0\n0 0 0\n");
    dir.write("aria.map", "2D-Map\nLINES\n");
    dir.write("a.gridmap.gz", "x");
    dir.write("a.GRIDMAP", "x");
    dir.write("a.yaml", "x");
    dir.write("a.PNG", "x");
    dir.write("a.txt", "x");
    EXPECT_EQ(detectFormat(dir.file("thesis.map")), MapFormat::Thesis);
    EXPECT_EQ(detectFormat(dir.file("aria.map")), MapFormat::Aria);
    EXPECT_EQ(detectFormat(dir.file("a.gridmap.gz")), MapFormat::MrptGridmap);
    EXPECT_EQ(detectFormat(dir.file("a.GRIDMAP")), MapFormat::MrptGridmap);
    EXPECT_EQ(detectFormat(dir.file("a.yaml")), MapFormat::RosYaml);
    EXPECT_EQ(detectFormat(dir.file("a.PNG")), MapFormat::Image);
    const auto d = errorOf([&] { detectFormat(dir.file("a.txt")); });
    EXPECT_TRUE(contains(d.message, "unknown map format '.txt'")) << d.message;
}

TEST(MapLoader, BadInputIsAValueNeverAHalfLoadedWorld)
{
    TempDir dir("loader_bad");
    dir.write("w.map", "2\nroom\ncabinet 0 0\n0 0 0\n");
    dir.write("objects/room.dat", kSquareRoom);
    dir.write("objects/cabinet.dat", kCabinet);
    const LoadResult r = loadMap(dir.file("w.map"));
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.world.has_value());
    ASSERT_TRUE(r.error.has_value());
    EXPECT_EQ(r.error->str().rfind(dir.file("w.map") + ":3: ", 0), 0u) << r.error->str();
}

TEST(MapLoader, MissingFile)
{
    const LoadResult r = loadMap("/nonexistent/world.map");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->str(), "/nonexistent/world.map: file not found");
}

TEST(MapLoader, WarningsTravelWithTheWorld)
{
    TempDir dir("loader_warn");
    dir.write("w.map", "1\nroom\n0 0 0\n");
    dir.write("objects/room.dat", "room\n001\n4\n(0,0)\n(1000,1000)\n(1000,0)\n(0,1000)\n");
    const LoadResult r = loadMap(dir.file("w.map"));
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.world->source, dir.file("w.map"));
}
