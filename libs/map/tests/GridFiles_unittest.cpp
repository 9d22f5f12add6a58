// SPDX-License-Identifier: BSD-3-Clause
#include "TestUtil.h"

#include <marco/map/GridFiles.h>
#include <marco/map/MapLoader.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

using namespace marco;
using namespace marco::map;
using namespace marco::map::test;

namespace
{
/** A 4 x 3 image: top row black, middle row mid-grey, bottom row white, but pixel (0, 2) of
 *  the bottom row black. */
cv::Mat testImage()
{
    cv::Mat img(3, 4, CV_8UC1, cv::Scalar(255));
    img.row(0).setTo(0);
    img.row(1).setTo(128);
    img.at<std::uint8_t>(2, 0) = 0;
    return img;
}
}  // namespace

TEST(RosYaml, ParsesTheMapServerKeys)
{
    const auto m = parseRosYaml(
        "image: 'maps/lab.pgm'\nresolution: 0.05\norigin: [-10.0, -5.5, 0.0]\nnegate: 1\n"
        "occupied_thresh: 0.7\nfree_thresh: 0.2  # comment\nmode: scale\nunknown_key: 3\n",
        "/data/lab.yaml");
    EXPECT_EQ(m.image, "maps/lab.pgm");
    EXPECT_EQ(m.image_path, "/data/maps/lab.pgm");
    EXPECT_DOUBLE_EQ(m.resolution, 0.05);
    EXPECT_DOUBLE_EQ(m.origin_x, -10.0);
    EXPECT_DOUBLE_EQ(m.origin_y, -5.5);
    EXPECT_TRUE(m.negate);
    EXPECT_DOUBLE_EQ(m.occupied_thresh, 0.7);
    EXPECT_DOUBLE_EQ(m.free_thresh, 0.2);
    EXPECT_EQ(m.mode, RosMapMetadata::Mode::Scale);
}

TEST(RosYaml, ErrorsNameTheLine)
{
    auto d = errorOf(
        [] { parseRosYaml("image: a.pgm\nresolution: fine\norigin: [0,0,0]\n", "m.yaml"); });
    EXPECT_EQ(d.line, 2);
    EXPECT_EQ(d.message, "resolution: 'fine' is not a number");
    d = errorOf([] { parseRosYaml("image: a.pgm\nresolution: 0.1\norigin: [0,0]\n", "m.yaml"); });
    EXPECT_EQ(d.line, 3);
    d = errorOf([] { parseRosYaml("image: a.pgm\n", "m.yaml"); });
    EXPECT_TRUE(contains(d.message, "missing resolution, origin")) << d.message;
    d = errorOf([] { parseRosYaml("image: a.pgm\nresolution: -1\norigin: [0,0,0]\n", "m.yaml"); });
    EXPECT_EQ(d.line, 2);
    d = errorOf([] { parseRosYaml("image a.pgm\n", "m.yaml"); });
    EXPECT_EQ(d.line, 1);
    d = errorOf(
        [] { parseRosYaml("image: a\nresolution: 1\norigin: [0,0,0]\nmode: fancy\n", "m.yaml"); });
    EXPECT_EQ(d.line, 4);
    d = errorOf(
        [] {
            parseRosYaml("image: a\nresolution: 1\norigin: [0,0,0]\nfree_thresh: 0.9\n", "m.yaml");
        });
    EXPECT_TRUE(contains(d.message, "lower than occupied_thresh")) << d.message;
}

TEST(RosMap, LoadsTheImageWithMapServerSemantics)
{
    TempDir dir("ros");
    cv::imwrite(dir.file("m.pgm"), testImage());
    dir.write("m.yaml", "image: m.pgm\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\n");
    core::Diagnostics warnings;
    const GridPtr g = loadRosMap(dir.file("m.yaml"), warnings);
    ASSERT_EQ(g->getSizeX(), 4u);
    ASSERT_EQ(g->getSizeY(), 3u);
    EXPECT_NEAR(g->getXMin(), -1.0, 1e-6);
    EXPECT_NEAR(g->getYMin(), 2.0, 1e-6);
    // image row 0 is the top of the map (cy = 2)
    EXPECT_LT(g->getCell(3, 2), 0.1f) << "black is occupied";
    EXPECT_NEAR(g->getCell(3, 1), 0.5f, 0.01f) << "mid-grey is unknown in trinary mode";
    EXPECT_GT(g->getCell(3, 0), 0.9f) << "white is free";
    EXPECT_LT(g->getCell(0, 0), 0.1f);
    EXPECT_TRUE(warnings.empty());
}

TEST(RosMap, ScaleAndRawModes)
{
    TempDir dir("ros_modes");
    cv::imwrite(dir.file("m.pgm"), testImage());
    dir.write("scale.yaml", "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nmode: scale\n");
    core::Diagnostics warnings;
    const GridPtr s = loadRosMap(dir.file("scale.yaml"), warnings);
    // mid-grey 128: darkness 0.498, between the thresholds: a scaled value, not unknown
    const double expected = 1.0 - (127.0 / 255.0 - 0.196) / (0.65 - 0.196);
    EXPECT_NEAR(s->getCell(3, 1), expected, 0.02);
    EXPECT_LT(s->getCell(3, 2), 0.1f);

    cv::Mat raw(1, 3, CV_8UC1);
    raw.at<std::uint8_t>(0, 0) = 0;    // 0 % occupied
    raw.at<std::uint8_t>(0, 1) = 100;  // 100 %
    raw.at<std::uint8_t>(0, 2) = 200;  // beyond 100: unknown
    cv::imwrite(dir.file("raw.pgm"), raw);
    dir.write("raw.yaml", "image: raw.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nmode: raw\n");
    const GridPtr r = loadRosMap(dir.file("raw.yaml"), warnings);
    EXPECT_GT(r->getCell(0, 0), 0.9f);
    EXPECT_LT(r->getCell(1, 0), 0.1f);
    EXPECT_NEAR(r->getCell(2, 0), 0.5f, 0.01f);
}

TEST(RosMap, NegateAndYawWarning)
{
    TempDir dir("ros_negate");
    cv::imwrite(dir.file("m.png"), testImage());
    dir.write("m.yaml", "image: m.png\nresolution: 0.1\norigin: [0, 0, 0.3]\nnegate: 1\n");
    core::Diagnostics warnings;
    const GridPtr g = loadRosMap(dir.file("m.yaml"), warnings);
    EXPECT_GT(g->getCell(3, 2), 0.9f) << "negated: black is free";
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_TRUE(contains(warnings[0].message, "yaw"));
}

TEST(RosMap, MissingImageNamesIt)
{
    TempDir dir("ros_missing");
    dir.write("m.yaml", "image: nothere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
    const LoadResult r = loadMap(dir.file("m.yaml"));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->file, dir.file("nothere.pgm"));
}

TEST(RosMap, SaveThenLoadGivesTheSameCells)
{
    TempDir dir("ros_roundtrip");
    mrpt::maps::COccupancyGridMap2D g(-1.0f, 1.0f, -0.5f, 0.5f, 0.1f);
    g.fill(1.0f);
    g.setCell(3, 4, 0.0f);
    g.setCell(7, 2, 0.5f);
    saveRosMap(g, dir.file("out.yaml"));
    core::Diagnostics warnings;
    const GridPtr back = loadRosMap(dir.file("out.yaml"), warnings);
    ASSERT_EQ(back->getSizeX(), g.getSizeX());
    ASSERT_EQ(back->getSizeY(), g.getSizeY());
    EXPECT_NEAR(back->getXMin(), g.getXMin(), 1e-6);
    for (unsigned y = 0; y < g.getSizeY(); ++y)
    {
        for (unsigned x = 0; x < g.getSizeX(); ++x)
        {
            EXPECT_NEAR(back->getCell(x, y), g.getCell(x, y), 0.01f) << x << "," << y;
        }
    }
}

TEST(Gridmap, SaveThenLoadGivesTheSameCells)
{
    TempDir dir("gridmap");
    mrpt::maps::COccupancyGridMap2D g(-2.0f, 3.0f, -1.0f, 1.0f, 0.05f);
    g.fill(0.8f);
    g.setCell(10, 10, 0.1f);
    for (const char* name : {"a.gridmap", "a.gridmap.gz"})
    {
        saveGridmap(g, dir.file(name));
        const GridPtr back = loadGridmap(dir.file(name));
        ASSERT_EQ(back->getSizeX(), g.getSizeX());
        EXPECT_EQ(back->getRawMap(), g.getRawMap()) << name;
    }
}

TEST(Gridmap, GarbageIsRefused)
{
    TempDir dir("gridmap_bad");
    dir.write("bad.gridmap.gz", "this is not a gridmap at all");
    const LoadResult r = loadMap(dir.file("bad.gridmap.gz"));
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(contains(r.error->message, "not a readable MRPT gridmap")) << r.error->message;
}

TEST(Gridmap, MalagaCampusFromMrptDatasets)
{
    const GridPtr g = loadGridmap(MARCO_MRPT_DATASETS_DIR "/2006-MalagaCampus.gridmap.gz");
    EXPECT_EQ(g->getSizeX(), 1888u);
    EXPECT_EQ(g->getSizeY(), 2738u);
    EXPECT_NEAR(g->getResolution(), 0.08, 1e-6);
    EXPECT_NEAR(g->getXMin(), -10.0, 1e-4);
}

TEST(ImageMap, ResolutionAndOriginPlaceThePixels)
{
    TempDir dir("image");
    cv::imwrite(dir.file("m.png"), testImage());
    ImageImportParams p;
    p.resolution = 0.02;
    p.origin_x = -0.1;
    p.origin_y = 0.5;
    const GridPtr g = loadImageMap(dir.file("m.png"), p);
    EXPECT_NEAR(g->getResolution(), 0.02, 1e-7);
    EXPECT_NEAR(g->getXMin(), -0.1, 1e-6);
    EXPECT_NEAR(g->getYMax(), 0.56, 1e-6);
    EXPECT_LT(g->getPos(-0.09f, 0.51f), 0.1f) << "the black bottom-left pixel";
    EXPECT_GT(g->getPos(-0.03f, 0.51f), 0.9f);
}

TEST(ImageMap, SaveThenLoadRoundTrips)
{
    TempDir dir("image_roundtrip");
    mrpt::maps::COccupancyGridMap2D g(0.0f, 1.0f, 0.0f, 0.6f, 0.1f);
    g.fill(1.0f);
    g.setCell(2, 5, 0.0f);
    saveImageMap(g, dir.file("g.png"));
    ImageImportParams p;
    p.resolution = 0.1;
    const GridPtr back = loadImageMap(dir.file("g.png"), p);
    ASSERT_EQ(back->getSizeX(), g.getSizeX());
    ASSERT_EQ(back->getSizeY(), g.getSizeY());
    EXPECT_LT(back->getCell(2, 5), 0.1f);
    EXPECT_GT(back->getCell(3, 5), 0.9f);
}

TEST(ImageMap, NotAnImage)
{
    TempDir dir("image_bad");
    dir.write("fake.png", "PNG? no.");
    const LoadResult r = loadMap(dir.file("fake.png"));
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(contains(r.error->message, "not an image")) << r.error->message;
}

TEST(ImageImportParams, IniRoundTrip)
{
    ImageImportParams p;
    p.resolution = 0.025;
    p.origin_x = -1.2505;
    p.origin_y = 0.003;
    p.occupied_thresh = 0.7;
    p.free_thresh = 0.1;
    p.negate = true;
    ImageImportParams q;
    core::loadParams(q, mrpt::config::CConfigFileMemory(core::paramsToIni(p, "image_import")),
                     "image_import");
    EXPECT_EQ(q.resolution, p.resolution);
    EXPECT_EQ(q.origin_x, p.origin_x);
    EXPECT_EQ(q.origin_y, p.origin_y);
    EXPECT_EQ(q.occupied_thresh, p.occupied_thresh);
    EXPECT_EQ(q.free_thresh, p.free_thresh);
    EXPECT_EQ(q.negate, p.negate);
    const mrpt::config::CConfigFileMemory bad("[image_import]\nfree_thresh = 0.9\n");
    EXPECT_THROW(core::loadParams(q, bad, "image_import"), core::InputError);
}
