// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/core/Params.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <filesystem>
#include <fstream>

namespace demo
{
enum class Method
{
    PointByPoint,
    PreGeneration
};
}
MRPT_ENUM_TYPE_BEGIN(demo::Method)
MRPT_FILL_ENUM_CUSTOM_NAME(demo::Method::PointByPoint, "point_by_point");
MRPT_FILL_ENUM_CUSTOM_NAME(demo::Method::PreGeneration, "pre_generation");
MRPT_ENUM_TYPE_END()

namespace
{
using namespace marco::core;

/** Every supported field type once. */
struct DemoParams
{
    double distance_mm{1000.0};
    float gain{4.0f};
    int nodes{50};
    unsigned neighbours{6};
    std::uint64_t seed{42};
    bool grid{false};
    std::string label{"office"};
    demo::Method method{demo::Method::PointByPoint};

    template <class Self, class V>
    static void forEachField(Self& s, V& v)
    {
        v("distance_mm", s.distance_mm, "Max connection distance, mm");
        v("gain", s.gain, "Turn gain");
        v("nodes", s.nodes, "Number of nodes");
        v("neighbours", s.neighbours, "K neighbours");
        v("seed", s.seed, "Random seed");
        v("grid", s.grid, "Add a regular grid");
        v("label", s.label, "A name");
        v("method", s.method, "Connection method");
    }
    void validate() const
    {
        requireParam(nodes >= 2, "nodes", "must be at least 2 (the start and the goal)");
    }
    bool operator==(const DemoParams& o) const
    {
        return distance_mm == o.distance_mm && gain == o.gain && nodes == o.nodes &&
               neighbours == o.neighbours && seed == o.seed && grid == o.grid && label == o.label &&
               method == o.method;
    }
};

DemoParams changed()
{
    DemoParams p;
    p.distance_mm = 2000.5;
    p.gain = 7.25f;
    p.nodes = 200;
    p.neighbours = 9;
    p.seed = 123456789012345ull;
    p.grid = true;
    p.label = "lab";
    p.method = demo::Method::PreGeneration;
    return p;
}
}  // namespace

TEST(Params, IniTextRoundTripsEveryFieldType)
{
    const DemoParams original = changed();
    const std::string ini = paramsToIni(original, "roadmap");
    EXPECT_NE(ini.find("# Max connection distance, mm\ndistance_mm = 2000.5\n"), std::string::npos);
    EXPECT_NE(ini.find("method = pre_generation"), std::string::npos);

    DemoParams loaded;
    const mrpt::config::CConfigFileMemory cfg(ini);
    const auto warnings = loadParams(loaded, cfg, "roadmap");
    EXPECT_TRUE(warnings.empty());
    EXPECT_TRUE(loaded == original);
}

TEST(Params, SaveThroughMrptConfigRoundTrips)
{
    const DemoParams original = changed();
    mrpt::config::CConfigFileMemory cfg;
    saveParams(original, cfg, "roadmap");
    DemoParams loaded;
    loadParams(loaded, cfg, "roadmap");
    EXPECT_TRUE(loaded == original);
    EXPECT_EQ(paramKeys<DemoParams>().size(), 8u);
}

TEST(Params, AbsentKeysKeepTheirValue)
{
    DemoParams p = changed();
    const mrpt::config::CConfigFileMemory cfg("[roadmap]\nnodes = 70\n");
    loadParams(p, cfg, "roadmap");
    EXPECT_EQ(p.nodes, 70);
    EXPECT_EQ(p.label, "lab");
}

TEST(Params, BadValuesNameSectionKeyFileAndLine)
{
    const auto path = (std::filesystem::path(::testing::TempDir()) / "marco_params.ini").string();
    {
        std::ofstream f(path);
        f << "# demo\n[other]\nnodes = 1\n\n[roadmap]\ngain = 3\nnodes = many\n";
    }
    mrpt::config::CConfigFileMemory cfg(
        std::string("[other]\nnodes = 1\n[roadmap]\ngain = 3\nnodes = many\n"));
    DemoParams p;
    try
    {
        loadParams(p, cfg, "roadmap", path);
        FAIL() << "no error";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.diagnostic().file, path);
        EXPECT_EQ(e.diagnostic().line, 7);
        EXPECT_EQ(e.diagnostic().message, "[roadmap] nodes: 'many' is not a whole number");
    }
    EXPECT_EQ(p.nodes, 50) << "a failed load leaves the struct as it was";
    EXPECT_EQ(p.gain, 4.0f);
    std::filesystem::remove(path);
}

TEST(Params, EveryTypeRejectsGarbage)
{
    for (const char* line : {"distance_mm = 1km", "gain = fast", "nodes = 3.5", "neighbours = -1",
                             "seed = x", "grid = maybe", "method = astar"})
    {
        DemoParams p;
        const mrpt::config::CConfigFileMemory cfg(std::string("[s]\n") + line + "\n");
        EXPECT_THROW(loadParams(p, cfg, "s"), InputError) << line;
    }
    DemoParams p;
    const mrpt::config::CConfigFileMemory cfg("[s]\nmethod = astar\n");
    try
    {
        loadParams(p, cfg, "s");
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("point_by_point"), std::string::npos)
            << "lists the allowed values: " << e.what();
    }
}

// Non-finite numbers are refused at the INI boundary, by name, and a double too large for a
// float field is out of range (the conversion alone is undefined behaviour).
TEST(Params, NonFiniteAndOutOfRangeNumbersAreRefusedByName)
{
    for (const char* line : {"distance_mm = nan", "distance_mm = inf", "distance_mm = -inf",
                             "distance_mm = 1e999", "gain = NaN", "gain = 1e39", "gain = -1e300"})
    {
        DemoParams p;
        const mrpt::config::CConfigFileMemory cfg(std::string("[s]\n") + line + "\n");
        try
        {
            loadParams(p, cfg, "s");
            ADD_FAILURE() << line << " was accepted";
        }
        catch (const InputError& e)
        {
            const std::string key = std::string(line).substr(0, std::string(line).find(' '));
            EXPECT_NE(e.diagnostic().message.find("[s] " + key + ":"), std::string::npos)
                << e.what();
        }
        EXPECT_EQ(p.distance_mm, 1000.0);
        EXPECT_EQ(p.gain, 4.0f);
    }
    DemoParams p;
    loadParams(p, mrpt::config::CConfigFileMemory("[s]\ngain = 3e38\ndistance_mm = 1e300\n"), "s");
    EXPECT_EQ(p.gain, 3e38f);
    EXPECT_EQ(p.distance_mm, 1e300);
}

TEST(Params, ValidateFailuresNameTheField)
{
    DemoParams p;
    const mrpt::config::CConfigFileMemory cfg("[s]\nnodes = 1\n");
    try
    {
        loadParams(p, cfg, "s");
        FAIL() << "no error";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.diagnostic().message, "[s] nodes: must be at least 2 (the start and the goal)");
    }
}

TEST(Params, UnknownKeysAreErrorsSuggestingTheField)
{
    DemoParams p;
    const mrpt::config::CConfigFileMemory cfg("[s]\nnodse = 70\nnodes = 80\n");
    try
    {
        loadParams(p, cfg, "s");
        FAIL() << "a misspelt key was accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.diagnostic().message, "[s] unknown key 'nodse'; did you mean 'nodes'?");
    }
    EXPECT_EQ(p.nodes, 50) << "nothing of a refused section is taken";
}

TEST(FindIniLine, KeysInTheirSectionAndTheSectionLineItself)
{
    const std::string path = ::testing::TempDir() + "/marco_find_ini_line.ini";
    std::ofstream(path) << "; comment\n[a]\nx = 1\n\n[b]\nx = 2\n";
    EXPECT_EQ(marco::core::findIniLine(path, "a", "x"), 3);
    EXPECT_EQ(marco::core::findIniLine(path, "b", "x"), 6);
    EXPECT_EQ(marco::core::findIniLine(path, "b", ""), 5);
    EXPECT_EQ(marco::core::findIniLine(path, "c", ""), 0);
    EXPECT_EQ(marco::core::findIniLine(path, "a", "y"), 0);
}

namespace
{
/** SI inside, the thesis' units in the file. */
struct MotionParams
{
    double speed{0.3};    //!< m/s; file: mm/s
    double heading{0.0};  //!< rad; file: deg
    double period{0.1};   //!< s; file: ms
    double noise{0.02};   //!< fraction; file: percent
    int cycles{5};        //!< no unit

    template <class Self, class V>
    static void forEachField(Self& s, V& v)
    {
        using namespace file_unit;
        v("speed_mmps", s.speed, "Speed, mm/s", mm);
        v("heading_deg", s.heading, "Heading, deg", deg);
        v("period_ms", s.period, "Period, ms", ms);
        v("noise_percent", s.noise, "Noise, %", percent);
        v("cycles", s.cycles, "Cycles");
    }
    void validate() const { requireParam(speed <= 1.2, "speed_mmps", "must be at most 1200 mm/s"); }
};
}  // namespace

TEST(Params, FieldsWithAFileUnitAreConvertedOnceAtLoadAndBackAtSave)
{
    MotionParams p;
    const mrpt::config::CConfigFileMemory cfg(
        "[motion]\nspeed_mmps = 450\nheading_deg = 90\nperiod_ms = 50\nnoise_percent = 5\n"
        "cycles = 7\n");
    loadParams(p, cfg, "motion");
    EXPECT_EQ(p.speed, 0.45);                   // divided, so round file values stay round
    EXPECT_EQ(p.heading, mrpt::DEG2RAD(90.0));  // as MRPT converts, to the last bit
    EXPECT_EQ(p.period, 0.05);
    EXPECT_EQ(p.noise, 0.05);
    EXPECT_EQ(p.cycles, 7);

    const std::string ini = paramsToIni(p, "motion");
    EXPECT_NE(ini.find("speed_mmps = 450\n"), std::string::npos) << ini;
    EXPECT_NE(ini.find("heading_deg = 90\n"), std::string::npos) << ini;
    EXPECT_NE(ini.find("period_ms = 50\n"), std::string::npos) << ini;
    EXPECT_NE(ini.find("noise_percent = 5\n"), std::string::npos) << ini;

    mrpt::config::CConfigFileMemory saved;
    saveParams(p, saved, "motion");
    EXPECT_EQ(saved.read_string("motion", "speed_mmps", ""), "450");
    MotionParams again;
    loadParams(again, saved, "motion");
    EXPECT_EQ(again.speed, p.speed);
    EXPECT_EQ(again.heading, p.heading);

    // validate() sees SI and its message speaks the file's unit
    MotionParams q;
    const mrpt::config::CConfigFileMemory fast("[motion]\nspeed_mmps = 1500\n");
    try
    {
        loadParams(q, fast, "motion");
        FAIL() << "1500 mm/s was accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("speed_mmps: must be at most 1200 mm/s"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(q.speed, 0.3);  // a refused load changes nothing
}
