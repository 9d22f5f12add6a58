// SPDX-License-Identifier: BSD-3-Clause
// Every grammar rule and every error case of the thesis' world and object files.
#include "TestUtil.h"

#include <marco/core/Units.h>
#include <marco/map/MapLoader.h>

using namespace marco;
using namespace marco::map;
using namespace marco::map::test;

namespace
{
const std::map<std::string, std::string> kObjects = {
    {"room", kSquareRoom}, {"cabinet", kCabinet}, {"chair", kChair}};

World parse(const std::string& text, core::Diagnostics* warnings = nullptr)
{
    core::Diagnostics w;
    World world = parseThesisWorld(text, "w.map", memoryResolver(kObjects), w);
    if (warnings)
    {
        *warnings = w;
    }
    return world;
}

core::Diagnostic worldError(const std::string& text,
                            const std::map<std::string, std::string>& objects = kObjects)
{
    return errorOf(
        [&]
        {
            core::Diagnostics w;
            parseThesisWorld(text, "w.map", memoryResolver(objects), w);
        });
}

core::Diagnostic objectError(const std::string& text)
{
    return errorOf(
        [&]
        {
            core::Diagnostics w;
            parseThesisObject(text, "o.dat", w);
        });
}
}  // namespace

TEST(ThesisWorld, ParsesOutlineObjectsAndStartPose)
{
    const World w = parse("3\nroom\ncabinet 1200 3400 90\nchair -500 250.5 -30\n1000 1000 90\n");
    ASSERT_TRUE(w.outline.has_value());
    EXPECT_EQ(w.outline->code, ObjectCode::Outline);
    EXPECT_EQ(w.outline->reference, "room");
    ASSERT_EQ(w.objects.size(), 2u);
    EXPECT_EQ(w.objects[0].name, "cabinet");
    EXPECT_EQ(w.objects[0].code, ObjectCode::Fixed);
    EXPECT_NEAR(w.objects[0].pose.x, 1.2, 1e-12);
    EXPECT_NEAR(w.objects[0].pose.y, 3.4, 1e-12);
    EXPECT_NEAR(w.objects[0].pose.phi, M_PI / 2, 1e-12);
    EXPECT_EQ(w.objects[1].code, ObjectCode::Movable);
    EXPECT_NEAR(w.objects[1].pose.x, -0.5, 1e-12);
    EXPECT_NEAR(w.objects[1].pose.y, 0.2505, 1e-12);
    EXPECT_NEAR(w.objects[1].pose.phi, DEG2RAD(-30.0), 1e-12);
    ASSERT_TRUE(w.start.has_value());
    EXPECT_NEAR(w.start->x, 1.0, 1e-12);
    EXPECT_NEAR(w.start->phi, M_PI / 2, 1e-12);
    EXPECT_EQ(w.countObjects(ObjectCode::Fixed), 1u);
    EXPECT_EQ(w.countObjects(ObjectCode::Movable), 1u);
}

TEST(ThesisWorld, ObjectPointsAreInTheObjectFrame)
{
    const World w = parse("1\ncabinet 1200 3400 90\n0 0 0\n");
    const Polygon p = w.objects[0].worldPolygon();
    // (800, 0) in the cabinet's frame, rotated 90 degrees, then moved to (1200, 3400)
    EXPECT_NEAR(p[1].x, 1.2, 1e-9);
    EXPECT_NEAR(p[1].y, 4.2, 1e-9);
    EXPECT_NEAR(p[2].x, 1.2 - 0.45, 1e-9);
}

TEST(ThesisWorld, CommentsBlankLinesAndWindowsLineEnds)
{
    const World w = parse(
        "# my office\r\n\r\n2   # two refs\r\nroom\r\n\r\n  cabinet\t100  200 0\r\n"
        "# start\r\n0 0 0\r\n");
    EXPECT_TRUE(w.outline);
    EXPECT_EQ(w.objects.size(), 1u);
}

TEST(ThesisWorld, TheSameObjectAnyNumberOfTimes)
{
    const World w =
        parse("4\ncabinet 0 0 0\ncabinet 1000 0 0\ncabinet 2000 0 45\ncabinet 3000 0 0\n0 0 0\n");
    ASSERT_EQ(w.objects.size(), 4u);
    EXPECT_NEAR(w.objects[3].pose.x, 3.0, 1e-12);
}

TEST(ThesisWorld, BlankMapHasNoOutlineAndNoObjects)
{
    const World w = parse("0\n500 -500 180\n");
    EXPECT_FALSE(w.outline);
    EXPECT_TRUE(w.objects.empty());
    EXPECT_FALSE(w.hasGeometry());
    EXPECT_NEAR(w.start->y, -0.5, 1e-12);
}

TEST(ThesisWorld, NoOutlineIsAllowed)
{
    const World w = parse("1\nchair 0 0 0\n0 0 0\n");
    EXPECT_FALSE(w.outline);
    EXPECT_EQ(w.objects.size(), 1u);
}

TEST(ThesisWorld, WrongCountTooFewListed)
{
    const auto d = worldError("3\nroom\ncabinet 0 0 0\n0 0 0\n");
    EXPECT_EQ(d.file, "w.map");
    EXPECT_EQ(d.line, 1);
    EXPECT_TRUE(contains(d.message, "says 3 objects but the file lists 2")) << d.message;
}

TEST(ThesisWorld, WrongCountTooManyListed)
{
    const auto d = worldError("1\nroom\ncabinet 0 0 0\n0 0 0\n");
    EXPECT_EQ(d.line, 1);
    EXPECT_TRUE(contains(d.message, "says 1 objects but the file lists 2 (lines 2 to 3)"))
        << d.message;
}

TEST(ThesisWorld, CountMustBeAWholeNumber)
{
    EXPECT_EQ(worldError("two\nroom\n0 0 0\n").line, 1);
    EXPECT_TRUE(contains(worldError("-1\n0 0 0\n").message, "cannot be negative"));
    EXPECT_TRUE(contains(worldError("2.5\nroom\n0 0 0\n").message, "number of objects"));
}

TEST(ThesisWorld, MissingStartPose)
{
    const auto d = worldError("2\nroom\ncabinet 10 10 0\n");
    EXPECT_EQ(d.line, 3);
    EXPECT_TRUE(contains(d.message, "start pose seems to be missing")) << d.message;
    EXPECT_TRUE(contains(worldError("0\n").message, "start pose"));
}

TEST(ThesisWorld, NonNumericValues)
{
    auto d = worldError("1\ncabinet 12o0 3400 90\n0 0 0\n");
    EXPECT_EQ(d.line, 2);
    EXPECT_EQ(d.message, "x '12o0' is not a number");
    d = worldError("1\ncabinet 1200 3400 ninety\n0 0 0\n");
    EXPECT_EQ(d.message, "heading 'ninety' is not a number");
    d = worldError("1\ncabinet 1 2 3\n0 zero 0\n");
    EXPECT_EQ(d.line, 3);
    EXPECT_EQ(d.message, "start y 'zero' is not a number");
    d = worldError("1\ncabinet 1 2 3\n0 0 1e99\n");
    EXPECT_TRUE(contains(d.message, "out of range")) << d.message;
}

TEST(ThesisWorld, MalformedReference)
{
    const auto d = worldError("1\ncabinet 1200 3400\n0 0 0\n");
    EXPECT_EQ(d.line, 2);
    EXPECT_TRUE(contains(d.message, "write 'name x y heading'")) << d.message;
}

TEST(ThesisWorld, MissingObjectFileSaysWhereItLooked)
{
    const auto d = worldError("1\nsofa 0 0 0\n0 0 0\n");
    EXPECT_EQ(d.line, 2);
    EXPECT_EQ(d.message, "object 'sofa' not found (looked for objects/sofa.dat)");
}

TEST(ThesisWorld, DatExtensionInTheWorldFileIsExplained)
{
    const auto d = worldError("1\ncabinet.dat 0 0 0\n0 0 0\n");
    EXPECT_TRUE(contains(d.message, "cabinet.dat.dat")) << d.message;
    EXPECT_TRUE(contains(d.message, "write 'cabinet'")) << d.message;
}

TEST(ThesisWorld, OutlineWithAPose)
{
    const auto d = worldError("1\nroom 0 0 0\n0 0 0\n");
    EXPECT_EQ(d.line, 2);
    EXPECT_TRUE(contains(d.message, "room outline (code 001): it takes no pose")) << d.message;
}

TEST(ThesisWorld, ObjectWithoutAPose)
{
    const auto d = worldError("1\ncabinet\n0 0 0\n");
    EXPECT_EQ(d.line, 2);
    EXPECT_TRUE(contains(d.message, "needs a pose")) << d.message;
    EXPECT_TRUE(contains(d.message, "002")) << d.message;
}

TEST(ThesisWorld, DuplicateOutlines)
{
    auto objects = kObjects;
    objects["room2"] = kSquareRoom;
    const auto d = worldError("2\nroom\nroom2\n0 0 0\n", objects);
    EXPECT_EQ(d.line, 3);
    EXPECT_TRUE(contains(d.message, "a second room outline 'room2'")) << d.message;
    EXPECT_TRUE(contains(d.message, "line 2")) << d.message;
}

TEST(ThesisWorld, ErrorsInsideAnObjectNameTheObjectFileAndTheReference)
{
    auto objects = kObjects;
    objects["broken"] = "broken\n002\n3\n(0,0)\n(1,0\n(0,1)\n";
    const auto d = worldError("1\nbroken 0 0 0\n0 0 0\n", objects);
    EXPECT_EQ(d.file, "objects/broken.dat");
    EXPECT_EQ(d.line, 5);
    EXPECT_TRUE(contains(d.message, "(object used at w.map:2)")) << d.message;
}

TEST(ThesisWorld, SelfIntersectingOutlineIsAWarning)
{
    auto objects = kObjects;
    objects["bowtie"] = "bowtie\n001\n4\n(0,0)\n(1000,1000)\n(1000,0)\n(0,1000)\n";
    core::Diagnostics warnings;
    const World w =
        parseThesisWorld("1\nbowtie\n0 0 0\n", "w.map", memoryResolver(objects), warnings);
    EXPECT_TRUE(w.outline);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].severity, core::Diagnostic::Severity::Warning);
    EXPECT_EQ(warnings[0].file, "objects/bowtie.dat");
    EXPECT_TRUE(contains(warnings[0].message, "crosses itself")) << warnings[0].message;
}

TEST(ThesisWorld, EmptyFile)
{
    EXPECT_TRUE(contains(worldError("").message, "empty"));
    EXPECT_TRUE(contains(worldError("# only a comment\n\n").message, "empty"));
}

TEST(ThesisObject, ParsesNameCodeAndPointsEitherWinding)
{
    core::Diagnostics w;
    const MapObject cw =
        parseThesisObject("box\n2\n4\n(0,0)\n(0,10)\n(10,10)\n(10,0)\n", "o.dat", w);
    EXPECT_EQ(cw.code, ObjectCode::Fixed) << "'2' is read as code 002";
    const MapObject ccw =
        parseThesisObject("box\n002\n4\n( 0 , 0 )\n(10,0)\n(10,10)\n(0,10)\n", "o.dat", w);
    EXPECT_EQ(cw.shape.size(), 4u);
    EXPECT_NEAR(ccw.shape[1].x, 0.01, 1e-12);
    EXPECT_TRUE(w.empty());
}

TEST(ThesisObject, NamesMayHaveSpaces)
{
    core::Diagnostics w;
    EXPECT_EQ(parseThesisObject("round table\n002\n3\n(0,0)\n(1,0)\n(0,1)\n", "o.dat", w).name,
              "round table");
}

TEST(ThesisObject, FewerThanThreePoints)
{
    const auto d = objectError("stick\n002\n2\n(0,0)\n(1,0)\n");
    EXPECT_EQ(d.line, 3);
    EXPECT_TRUE(contains(d.message, "at least 3 points")) << d.message;
}

TEST(ThesisObject, MalformedPoints)
{
    for (const char* bad : {"0,0", "(0;0)", "(0,0", "(0,0,0)", "(a,0)", "(0,)", "()"})
    {
        const auto d = objectError(std::string("o\n002\n3\n(1,1)\n") + bad + "\n(2,2)\n");
        EXPECT_EQ(d.file, "o.dat");
        EXPECT_EQ(d.line, 5) << bad;
        EXPECT_TRUE(contains(d.message, "point")) << d.message;
    }
}

TEST(ThesisObject, UnknownCode)
{
    const auto d = objectError("o\n004\n3\n(0,0)\n(1,0)\n(0,1)\n");
    EXPECT_EQ(d.line, 2);
    EXPECT_TRUE(contains(d.message, "unknown object code '004'")) << d.message;
    EXPECT_EQ(objectError("o\nfixed\n3\n(0,0)\n(1,0)\n(0,1)\n").line, 2);
}

TEST(ThesisObject, PointCountMismatch)
{
    auto d = objectError("o\n002\n4\n(0,0)\n(1,0)\n(0,1)\n");
    EXPECT_TRUE(contains(d.message, "says it has 4 points but lists 3")) << d.message;
    d = objectError("o\n002\n3\n(0,0)\n(1,0)\n(0,1)\n(1,1)\n");
    EXPECT_EQ(d.line, 7);
    EXPECT_TRUE(contains(d.message, "after the 3 points")) << d.message;
    EXPECT_EQ(objectError("o\n002\nfour\n(0,0)\n(1,0)\n(0,1)\n").line, 3);
    EXPECT_TRUE(contains(objectError("o\n").message, "code"));
    EXPECT_TRUE(contains(objectError("o\n002\n").message, "number of points"));
}

TEST(ThesisObject, ZeroAreaIsAWarning)
{
    core::Diagnostics w;
    parseThesisObject("line\n002\n3\n(0,0)\n(1,0)\n(2,0)\n", "o.dat", w);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(contains(w[0].message, "encloses no area"));
}

TEST(ThesisFiles, RoundTripKeepsTheModel)
{
    const World a = parse(
        "4\nroom\ncabinet 1200.25 3400 90\nchair -500 250 -30\ncabinet 10 20 33.3\n1000 -1000 "
        "45.5\n");
    const ThesisFiles files = thesisFiles(a);
    ASSERT_EQ(files.objects.size(), 3u) << "one file per distinct object";
    std::map<std::string, std::string> written(files.objects.begin(), files.objects.end());
    core::Diagnostics w;
    const World b = parseThesisWorld(files.world_text, "b.map", memoryResolver(written), w);
    ASSERT_TRUE(b.outline);
    ASSERT_EQ(b.objects.size(), a.objects.size());
    for (std::size_t i = 0; i < a.objects.size(); ++i)
    {
        EXPECT_EQ(b.objects[i].name, a.objects[i].name);
        EXPECT_EQ(b.objects[i].code, a.objects[i].code);
        EXPECT_NEAR(b.objects[i].pose.x, a.objects[i].pose.x, 1e-9);
        EXPECT_NEAR(b.objects[i].pose.y, a.objects[i].pose.y, 1e-9);
        EXPECT_NEAR(b.objects[i].pose.phi, a.objects[i].pose.phi, 1e-9);
        ASSERT_EQ(b.objects[i].shape.size(), a.objects[i].shape.size());
        for (std::size_t k = 0; k < a.objects[i].shape.size(); ++k)
        {
            EXPECT_NEAR(b.objects[i].shape[k].x, a.objects[i].shape[k].x, 1e-9);
            EXPECT_NEAR(b.objects[i].shape[k].y, a.objects[i].shape[k].y, 1e-9);
        }
    }
    EXPECT_NEAR(b.start->x, 1.0, 1e-12);
    EXPECT_NEAR(b.start->phi, DEG2RAD(45.5), 1e-9);
    EXPECT_EQ(thesisFiles(b).world_text, files.world_text) << "a second round is identical";
}

TEST(ThesisFiles, SameNameDifferentShapeGetsItsOwnFile)
{
    World w;
    MapObject a;
    a.name = a.reference = "box";
    a.shape = {{0, 0}, {1, 0}, {0, 1}};
    MapObject b = a;
    b.shape = {{0, 0}, {2, 0}, {0, 2}};
    w.objects = {a, b, a};
    const ThesisFiles f = thesisFiles(w);
    ASSERT_EQ(f.objects.size(), 2u);
    EXPECT_EQ(f.objects[1].first, "box_2");
}

TEST(ThesisFiles, RefusesWhatTheFormatCannotHold)
{
    World w;
    w.segments.push_back({{0, 0}, {1, 1}});
    EXPECT_THROW(thesisFiles(w), std::invalid_argument);
}

TEST(ThesisFiles, WritesWorldAndObjectsFolderThatLoadBack)
{
    TempDir dir("thesis_write");
    const World a = parse("3\nroom\ncabinet 1200 3400 90\nchair 2000 1000 0\n1000 1000 90\n");
    writeThesisWorld(a, dir.file("out/world.map"));
    const LoadResult r = loadMap(dir.file("out/world.map"));
    ASSERT_TRUE(r.ok()) << r.error->str();
    EXPECT_EQ(r.world->objects.size(), 2u);
    EXPECT_TRUE(r.world->outline);
}

TEST(ThesisFiles, ObjetosFolderIsAcceptedToo)
{
    TempDir dir("objetos");
    dir.write("w.map", "2\nroom\ncabinet 100 100 0\n500 500 0\n");
    dir.write("Objetos/room.dat", kSquareRoom);
    dir.write("Objetos/cabinet.dat", kCabinet);
    const LoadResult r = loadMap(dir.file("w.map"));
    ASSERT_TRUE(r.ok()) << r.error->str();
    EXPECT_EQ(r.world->objects.size(), 1u);
}

TEST(ThesisFiles, MissingObjectFileListsTheFoldersTried)
{
    TempDir dir("missing_object");
    dir.write("w.map", "1\nsofa 0 0 0\n0 0 0\n");
    const LoadResult r = loadMap(dir.file("w.map"));
    ASSERT_FALSE(r.ok());
    EXPECT_FALSE(r.world.has_value()) << "nothing half-loaded";
    EXPECT_EQ(r.error->line, 2);
    EXPECT_TRUE(contains(r.error->message, dir.file("objects/sofa.dat"))) << r.error->message;
    EXPECT_TRUE(contains(r.error->message, dir.file("Objetos/sofa.dat"))) << r.error->message;
}

TEST(ThesisFiles, UnreadableObjectFileNamesItAndItsReference)
{
    TempDir dir("binary_object");
    dir.write("w.map", "1\nbox 0 0 0\n0 0 0\n");
    dir.write("objects/box.dat", std::string("box\n002\0\0\x01", 10));
    const LoadResult r = loadMap(dir.file("w.map"));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->file, dir.file("objects/box.dat"));
    EXPECT_TRUE(contains(r.error->message, "not a text file")) << r.error->message;
    EXPECT_TRUE(contains(r.error->message, "(object used at " + dir.file("w.map") + ":2)"))
        << r.error->message;
}
