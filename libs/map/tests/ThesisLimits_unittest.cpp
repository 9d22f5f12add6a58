// SPDX-License-Identifier: BSD-3-Clause
// Thesis worlds against hostile input: object names that are paths, counts beyond the caps,
// and a large generated world that must load (and measure) correctly.
#include "TestUtil.h"

#include <marco/core/Units.h>
#include <marco/map/Geometry.h>
#include <marco/map/Limits.h>
#include <marco/map/MapLoader.h>

#include <cmath>
#include <random>
#include <sstream>

using namespace marco;
using namespace marco::map;
using namespace marco::map::test;

namespace
{
const char* kSecret = "TOP SECRET LINE\nsecond secret line\n";

/** A world folder with objects/cabinet.dat, and a secret .dat outside the objects folder. */
struct SecretWorld
{
    TempDir dir{"secret_world"};
    SecretWorld()
    {
        dir.write("world/objects/cabinet.dat", kCabinet);
        dir.write("world/objects/room.dat", kSquareRoom);
        dir.write("x/secret.dat", kSecret);
    }
    LoadResult load(const std::string& reference) const
    {
        dir.write("world/w.map", "2\nroom\n" + reference + " 1000 1000 0\n500 500 0\n");
        return loadMap(dir.file("world/w.map"));
    }
};
}  // namespace

TEST(ThesisObjectNames, APathIsRefusedWithoutReadingIt)
{
    const SecretWorld world;
    const std::string absolute = world.dir.file("x/secret");
    for (const std::string& name :
         {std::string("../../x/secret"), std::string("../x/secret"), absolute,
          std::string("objects/cabinet"), std::string("..\\x\\secret"), std::string(".."),
          std::string(".hidden")})
    {
        const LoadResult r = world.load(name);
        ASSERT_FALSE(r.ok()) << name;
        EXPECT_EQ(r.error->file, world.dir.file("world/w.map")) << name;
        EXPECT_EQ(r.error->line, 3) << name;
        EXPECT_TRUE(contains(r.error->message, "is not a plain name")) << r.error->message;
        EXPECT_FALSE(contains(r.error->str(), "SECRET")) << r.error->str();
        EXPECT_FALSE(contains(r.error->str(), "secret line")) << r.error->str();
    }
    EXPECT_TRUE(world.load("cabinet").ok()) << "a plain name still loads";
}

TEST(ThesisObjectNames, TheFolderResolverNeverLeavesTheObjectsFolder)
{
    const SecretWorld world;
    const ObjectResolver resolver = objectFolderResolver(world.dir.file("world/w.map"));
    std::vector<std::string> lookedFor;
    EXPECT_FALSE(resolver("../../x/secret", lookedFor));
    EXPECT_FALSE(resolver(world.dir.file("x/secret"), lookedFor));
    EXPECT_TRUE(lookedFor.empty());
    EXPECT_TRUE(resolver("cabinet", lookedFor));
}

TEST(ThesisLimits, ObjectsPerWorldAreCappedAtTheCountLine)
{
    const std::string count = std::to_string(kMaxObjectsPerWorld + 2);
    core::Diagnostic d = errorOf(
        [&]
        {
            core::Diagnostics w;
            parseThesisWorld("# big\n" + count + "\nroom\n0 0 0\n", "w.map", memoryResolver({}), w);
        });
    EXPECT_EQ(d.line, 2);
    EXPECT_EQ(d.message,
              "a world may place at most 100000 objects and its outline; this one says " + count);
    // 100,001 objects and no outline: refused at the one too many
    std::string text = std::to_string(kMaxObjectsPerWorld + 1) + "\n";
    for (std::size_t i = 0; i <= kMaxObjectsPerWorld; ++i)
    {
        text += "cabinet 0 0 0\n";
    }
    text += "0 0 0\n";
    d = errorOf(
        [&]
        {
            core::Diagnostics w;
            parseThesisWorld(text, "w.map", memoryResolver({{"cabinet", kCabinet}}), w);
        });
    EXPECT_EQ(d.line, static_cast<int>(kMaxObjectsPerWorld) + 2);
    EXPECT_EQ(d.message, "a world may place at most 100000 objects besides its outline");
}

TEST(ThesisLimits, PointsPerObjectAreCappedAtTheCountLine)
{
    const core::Diagnostic d = errorOf(
        []
        {
            core::Diagnostics w;
            parseThesisObject("blob\n002\n10000000\n(0,0)\n(1,0)\n(1,1)\n", "blob.dat", w);
        });
    EXPECT_EQ(d.line, 3);
    EXPECT_EQ(d.message,
              "an object may have at most 100000 points; this one says 10000000 (simplify its "
              "outline)");
    // at the cap it loads
    std::ostringstream s;
    s << "disc\n002\n" << kMaxPointsPerObject << "\n";
    for (std::size_t i = 0; i < kMaxPointsPerObject; ++i)
    {
        const double t = 2 * M_PI * static_cast<double>(i) / kMaxPointsPerObject;
        s << "(" << 1000 * std::cos(t) << "," << 1000 * std::sin(t) << ")\n";
    }
    core::Diagnostics w;
    EXPECT_EQ(parseThesisObject(s.str(), "disc.dat", w).shape.size(), kMaxPointsPerObject);
}

TEST(ThesisLimits, AnObjectFileTooLargeIsRefusedBeforeReading)
{
    TempDir dir("big_object");
    dir.write("objects/room.dat", kSquareRoom);
    dir.write("objects/blob.dat", "blob\n002\n3\n(0,0)\n(1,0)\n(1,1)\n#" +
                                      std::string(kMaxObjectFileBytes, 'x') + "\n");
    dir.write("w.map", "2\nroom\nblob 0 0 0\n0 0 0\n");
    const LoadResult r = loadMap(dir.file("w.map"));
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(contains(r.error->message, "file is too large")) << r.error->str();
    EXPECT_TRUE(contains(r.error->message, "object used at " + dir.file("w.map") + ":3"))
        << r.error->str();
}

TEST(ThesisLimits, ATwentyThousandObjectWorldLoadsAndMeasuresExactly)
{
    // 20,000 rectangles on a jittered grid in a square room, from 2,000 object files (each
    // used ten times, so the object cache is exercised too), every fifth file movable. Each
    // turns about its corner within a radius of 850 mm, inside its own 2 m cell: they are
    // disjoint, so the exact free area is known.
    constexpr int kCount = 20'000;
    constexpr int kFiles = 2'000;
    constexpr int kPerRow = 142;
    constexpr double kPitchMm = 2000;
    TempDir dir("twenty_thousand");
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double sideMm = (kPerRow + 1) * kPitchMm;
    std::ostringstream room;
    room << "room\n001\n4\n(0,0)\n(" << sideMm << ",0)\n(" << sideMm << "," << sideMm << ")\n(0,"
         << sideMm << ")\n";
    dir.write("objects/room.dat", room.str());
    std::vector<double> wMm(kFiles), hMm(kFiles);
    for (int f = 0; f < kFiles; ++f)
    {
        wMm[f] = std::round(100 + 500 * unit(rng));
        hMm[f] = std::round(100 + 500 * unit(rng));
        std::ostringstream o;
        o << "o" << f << "\n"
          << (f % 5 == 4 ? "003" : "002") << "\n4\n(0,0)\n(" << wMm[f] << ",0)\n(" << wMm[f] << ","
          << hMm[f] << ")\n(0," << hMm[f] << ")\n";
        dir.write("objects/o" + std::to_string(f) + ".dat", o.str());
    }
    std::ostringstream world;
    world << kCount + 1 << "\nroom\n";
    std::vector<double> xMm(kCount), yMm(kCount), hdg(kCount);
    double obstacleAreaM2 = 0;
    for (int k = 0; k < kCount; ++k)
    {
        const int f = k % kFiles;
        xMm[k] = (k % kPerRow + 0.5) * kPitchMm + std::round(100 * unit(rng));
        yMm[k] = (k / kPerRow + 0.5) * kPitchMm + std::round(100 * unit(rng));
        hdg[k] = std::round(360 * unit(rng));
        obstacleAreaM2 += wMm[f] * hMm[f] * 1e-6;
        world << "o" << f << " " << xMm[k] << " " << yMm[k] << " " << hdg[k] << "\n";
    }
    world << "200 200 0\n";
    dir.write("w.map", world.str());

    const LoadResult r = loadMap(dir.file("w.map"));
    ASSERT_TRUE(r.ok()) << r.error->str();
    const World& w = *r.world;
    ASSERT_EQ(w.objects.size(), static_cast<std::size_t>(kCount));
    EXPECT_EQ(w.countObjects(ObjectCode::Movable), static_cast<std::size_t>(kCount / 5));
    for (int k : {0, 1, 4999, 12345, kCount - 1})
    {
        const MapObject& o = w.objects[static_cast<std::size_t>(k)];
        EXPECT_EQ(o.reference, "o" + std::to_string(k % kFiles));
        EXPECT_NEAR(o.pose.x, xMm[k] / 1000, 1e-9);
        EXPECT_NEAR(o.pose.y, yMm[k] / 1000, 1e-9);
        EXPECT_NEAR(o.pose.phi, DEG2RAD(hdg[k]), 1e-9);
        ASSERT_EQ(o.shape.size(), 4u);
        EXPECT_NEAR(o.shape[2].x, wMm[k % kFiles] / 1000, 1e-12);
    }
    const Bounds b = w.bounds();
    EXPECT_NEAR(b.xmax, sideMm / 1000, 1e-9);
    const FreeArea area = exactFreeArea(w, b);
    EXPECT_TRUE(area.exact);
    const double sideM = sideMm / 1000;
    EXPECT_NEAR(area.m2, sideM * sideM - obstacleAreaM2, 1e-6);
}

TEST(ThesisLimits, OverlappingObjectsAreMergedOnceInTheFreeArea)
{
    // Chains of overlapping squares (each group merged by itself), and squares apart.
    World w;
    w.outline = rectangleObject("room", ObjectCode::Outline, 0, 0, 100, 100);
    double expected = 100.0 * 100.0;
    for (int chain = 0; chain < 30; ++chain)
    {
        // 1 x 1 squares every 0.5 m along x: a 1 m-high strip of length 0.5·n + 0.5
        const int n = 1 + chain % 7;
        for (int i = 0; i < n; ++i)
        {
            w.objects.push_back(
                rectangleObject("s", ObjectCode::Fixed, 2 + 0.5 * i, 2 + 3 * chain, 1, 1));
        }
        expected -= 0.5 * n + 0.5;
    }
    // a square sticking out of the room counts only inside it
    w.objects.push_back(rectangleObject("out", ObjectCode::Fixed, 99, 50, 2, 2));
    expected -= 2.0;
    const FreeArea area = exactFreeArea(w, w.bounds());
    EXPECT_TRUE(area.exact);
    EXPECT_NEAR(area.m2, expected, 1e-9);
}

TEST(ThesisLimits, ManyObjectsOfOneNameGetOneFilePerShape)
{
    // 3,000 objects all named "box": every third shares a shape, the rest differ
    World w;
    for (int k = 0; k < 3000; ++k)
    {
        const double side = k % 3 == 0 ? 0.5 : 0.5 + 0.001 * k;
        MapObject o = rectangleObject("box", ObjectCode::Fixed, k, 0, side, side);
        o.reference = "box";
        w.objects.push_back(o);
    }
    const ThesisFiles files = thesisFiles(w);
    ASSERT_EQ(files.objects.size(), 2001u) << "one file for the shared shape, 2,000 for the others";
    EXPECT_EQ(files.objects[0].first, "box");
    EXPECT_EQ(files.objects[1].first, "box_2");
    EXPECT_EQ(files.objects.back().first, "box_2001");
    std::map<std::string, std::string> byName;
    for (const auto& [stem, text] : files.objects)
    {
        EXPECT_TRUE(byName.emplace(stem, text).second) << "stems are unique: " << stem;
    }
    core::Diagnostics warnings;
    const World back =
        parseThesisWorld(files.world_text, "w.map", memoryResolver(byName), warnings);
    ASSERT_EQ(back.objects.size(), w.objects.size());
    for (std::size_t k = 0; k < w.objects.size(); k += 499)
    {
        EXPECT_NEAR(back.objects[k].shape[2].x, w.objects[k].shape[2].x, 1e-7) << k;
        EXPECT_NEAR(back.objects[k].pose.x, w.objects[k].pose.x, 1e-7) << k;
    }
}
