// SPDX-License-Identifier: BSD-3-Clause
// `marco` on maps as a hostile or new user meets them: object names that are paths, named
// goals, conversion to MobileSim and what a conversion cannot keep, values out of range.
#include "CliTest.h"

using namespace marco::clitest;

namespace
{
class MapsCli : public CliTest
{
};

const std::string kLab = kMaps + "/aria/lab.map";
}  // namespace

TEST_F(MapsCli, AnObjectNameThatIsAPathIsRefusedAndNothingOfTheFileIsShown)
{
    fs::create_directories(dir / "world" / "objects");
    std::ofstream(dir / "secret.dat") << "TOP SECRET\n002\nnot a count\n";
    for (const std::string& name : {std::string("../../secret"), tmp("secret")})
    {
        std::ofstream(dir / "world" / "w.map") << "1\n" << name << " 0 0 0\n0 0 0\n";
        const CliRun r = marco("map check " + tmp("world/w.map"));
        EXPECT_EQ(r.code, 2) << name;
        EXPECT_EQ(r.err.rfind(tmp("world/w.map") + ":2: object name", 0), 0u) << r.err;
        EXPECT_EQ(r.err.find("SECRET"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("not a count"), std::string::npos) << r.err;
    }
}

TEST_F(MapsCli, PlanToANamedGoal)
{
    CliRun r = marco("plan " + kLab + " --goal 'Lab bench' --json -");
    ASSERT_TRUE(r.code == 0 || r.code == 3) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["goal"], nlohmann::json({9000.0, 7000.0}));

    r = marco("plan " + kLab + " --goal Door --json -");
    ASSERT_TRUE(r.code == 0 || r.code == 3) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["goal"], nlohmann::json({2500.0, 6500.0}));

    r = marco("plan " + kLab + " --goal 9000,7000 --json -");
    ASSERT_TRUE(r.code == 0 || r.code == 3) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["goal"], nlohmann::json({9000.0, 7000.0}));

    r = marco("plan " + kLab + " --goal 'lab bench'");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--goal 'lab bench' is neither X,Y in millimetres nor a goal of the map: "
                         "the map has no goal 'lab bench'; its goals are 'Lab bench', 'Door'"),
              std::string::npos)
        << r.err;
    r = marco("plan " + kOffice + " --goal Kitchen");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("it has no named goals"), std::string::npos) << r.err;
}

TEST_F(MapsCli, ConvertToMobileSimAndBack)
{
    CliRun r = marco("map convert " + kLab + " --to " + tmp("lab.map"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("ARIA map for MobileSim"), std::string::npos) << r.out;
    EXPECT_TRUE(r.err.empty()) << "ARIA keeps everything: " << r.err;
    nlohmann::json original = info(kLab), back = info(tmp("lab.map"));
    for (const char* key :
         {"format", "segments", "points", "start", "goals", "objects", "bounds_mm"})
    {
        EXPECT_EQ(back[key], original[key]) << key;
    }

    // a thesis world becomes an ARIA map on request: the start is kept, chairs become boxes
    r = marco("map convert " + kOffice + " --to " + tmp("office_sim.map") + " --format aria");
    ASSERT_EQ(r.code, 0) << r.err;
    back = info(tmp("office_sim.map"));
    original = info(kOffice);
    EXPECT_EQ(back["format"], "aria");
    EXPECT_EQ(back["start"], original["start"]);
    EXPECT_GT(back["segments"].get<int>(), 4);
    // the default for a thesis world stays the thesis format
    r = marco("map convert " + kOffice + " --to " + tmp("thesis/office.map"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(info(tmp("thesis/office.map"))["format"], "thesis");

    EXPECT_EQ(marco("map convert " + kLab + " --to " + tmp("x.map") + " --format mobilesim").code,
              2);
    EXPECT_EQ(marco("map convert " + kLab + " --to " + tmp("x.yaml") + " --format aria").code, 2);
}

TEST_F(MapsCli, ConvertWarnsOfWhatTheFormatCannotKeep)
{
    CliRun r = marco("map convert " + kLab + " --to " + tmp("lab.yaml"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err,
              tmp("lab.yaml") +
                  ": warning: the start pose, 2 goals (Lab bench, Door), 1 forbidden line and "
                  "1 forbidden area are not kept by the ROS map format; forbidden zones "
                  "are drawn as plain obstacles\n");
    r = marco("map convert " + kOffice + " --to " + tmp("office.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, tmp("office.png") + ": warning: the start pose is not kept by an image\n");
    r = marco("map convert " + kLab + " --to " + tmp("lab.gridmap.gz"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("not kept by an MRPT gridmap"), std::string::npos) << r.err;
}

TEST_F(MapsCli, RosYamlOutOfRangeIsBadInputWithItsLine)
{
    std::ofstream(dir / "m.pgm", std::ios::binary) << "P5\n4 4\n255\n" << std::string(16, '\xff');
    for (const std::string& yaml :
         {std::string("image: m.pgm\nresolution: 1e-12\norigin: [0, 0, 0]\n"),
          std::string("image: m.pgm\nresolution: 1e30\norigin: [0, 0, 0]\n")})
    {
        std::ofstream(dir / "m.yaml") << yaml;
        const CliRun r = marco("map info " + tmp("m.yaml"));
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_EQ(r.err.rfind(tmp("m.yaml") + ":2: resolution", 0), 0u) << r.err;
    }
    std::ofstream(dir / "m.yaml") << "image: m.pgm\nresolution: 0.05\norigin: [1e30, 0, 0]\n";
    const CliRun r = marco("map info " + tmp("m.yaml"));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err.rfind(tmp("m.yaml") + ":3: origin", 0), 0u) << r.err;
}

// Converting a map onto itself (or a ROS map's image onto its own input) destroyed the input.
TEST_F(MapsCli, ConvertingOntoTheInputIsRefusedAndTheInputSurvives)
{
    const std::string lab = tmp("lab.map");
    std::filesystem::copy_file(kLab, lab);
    const std::string before = slurp(lab);
    CliRun r = marco("map convert " + lab + " --to " + tmp("./lab.map") + " --format aria");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("is the map being converted"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(lab), before);

    const std::string pgm = tmp("room.pgm");
    std::filesystem::copy_file(kMaps + "/ros/two_rooms.pgm", pgm);
    const std::string image = slurp(pgm);
    r = marco("map convert " + pgm + " --image-resolution 50 --to " + tmp("room.yaml"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.err.find("room.pgm' is the map being converted"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(pgm), image);
}
