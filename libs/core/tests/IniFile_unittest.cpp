// SPDX-License-Identifier: BSD-3-Clause
// The rules for the project's own INI files: unknown keys and duplicates are errors naming the
// line, unknown sections warnings unless they misspell a known one.
#include <gtest/gtest.h>
#include <marco/core/IniFile.h>

#include <filesystem>
#include <fstream>
#include <functional>

namespace
{
using namespace marco::core;

std::string writeIni(const std::string& name, const std::string& text)
{
    const auto path = (std::filesystem::path(::testing::TempDir()) / name).string();
    std::ofstream(path) << text;
    return path;
}

Diagnostic errorOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const InputError& e)
    {
        return e.diagnostic();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}
}  // namespace

TEST(EditDistance, CountsSingleCharacterEdits)
{
    EXPECT_EQ(editDistance("", ""), 0u);
    EXPECT_EQ(editDistance("goal", "goals"), 1u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("resolutoin_mm", "resolution_mm"), 2u);
    EXPECT_EQ(editDistance("abc", ""), 3u);
}

TEST(NearestName, TyposAndPrefixesButNotStrangers)
{
    const std::vector<std::string> keys{"goals", "map", "seed", "speed_mmps", "time_limit_s"};
    EXPECT_EQ(nearestName("goal", keys), "goals");
    EXPECT_EQ(nearestName("mpa", keys), "map");
    EXPECT_EQ(nearestName("speed", keys), "speed_mmps")
        << "the unit left out, though seed is 1 edit away";
    EXPECT_EQ(nearestName("sed", keys), "seed");
    EXPECT_EQ(nearestName("time_limit", keys), "time_limit_s");
    EXPECT_EQ(nearestName("colour", keys), "");
    EXPECT_EQ(unknownKeyMessage("m", "colour", {"a", "b", "c"}),
              "[m] unknown key 'colour'; the keys are a, b and c");
}

TEST(IniFile, DuplicateKeysNameBothLines)
{
    const auto path = writeIni("marco_dup.ini",
                               "[a]\nx = 1\n[b]\nx = 2 ; same key, other section\n"
                               "# x = 3 is a comment\n[a]\n  x=4\n");
    const Diagnostic d = errorOf([&] { IniFile f(path); });
    EXPECT_EQ(d.file, path);
    EXPECT_EQ(d.line, 7);
    EXPECT_EQ(d.message, "[a] duplicate key 'x' (also on line 2): give it once");
    const auto fine = writeIni("marco_nodup.ini", "[a]\nx = 1\ny = 2\n[b]\nx = 2\n");
    const IniFile f(fine);
    EXPECT_EQ(f.cfg().read_int("b", "x", 0), 2);
}

TEST(IniFile, CommentsAtTheEndOfLinesAreStripped)
{
    const IniFile f(writeIni("marco_comments.ini", "[a]\nx = 5 ; five\ny = a#b\n"));
    EXPECT_EQ(f.cfg().read_int("a", "x", 0), 5);
    EXPECT_EQ(f.cfg().read_string("a", "y", ""), "a#b") << "a # inside a value is kept";
}

TEST(IniFile, UnknownSectionsWarnAndNearMissesAreErrors)
{
    const auto path = writeIni("marco_sections.ini",
                               "[raster]\nmargin_mm = 1\n[other_tool]\nk = 1\n[rastr]\nx = 1\n");
    const IniFile f(path);
    const Diagnostic d = errorOf([&] { (void)f.checkSections({"raster", "image_import"}); });
    EXPECT_EQ(d.line, 5);
    EXPECT_EQ(d.message, "unknown section [rastr]; did you mean [raster]?");

    const IniFile g(
        writeIni("marco_sections2.ini", "[raster]\nmargin_mm = 1\n[other_tool]\nk = 1\n"));
    const Diagnostics w = g.checkSections({"raster", "image_import"});
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].severity, Diagnostic::Severity::Warning);
    EXPECT_EQ(w[0].line, 3);
    EXPECT_EQ(w[0].message, "unknown section [other_tool] is ignored");
    EXPECT_EQ(misspelledSection("sim", {"robot", "search", "smoothing"}), "")
        << "3 letters: 1 edit at most";
    EXPECT_EQ(misspelledSection("smothing", {"robot", "search", "smoothing"}), "smoothing");
}

TEST(IniFile, KeysOutsideAnySectionAreErrors)
{
    const auto path = writeIni("marco_nosection.ini", "goals = 1 2\n[mission]\nmap = x\n");
    const IniFile f(path);
    const Diagnostic d = errorOf([&] { (void)f.checkSections({"mission"}); });
    EXPECT_EQ(d.line, 1);
    EXPECT_EQ(d.message, "'goals' is outside any section: put it under its [section]");
}

TEST(RequireKnownKeys, NamesTheLineAndTheNearestKey)
{
    const auto path = writeIni("marco_keys.ini", "[mission]\nmap = x\ngoal = 1 2\n");
    const IniFile f(path);
    const Diagnostic d = errorOf(
        [&] {
            requireKnownKeys(f.cfg(), "mission", {"map", "goals"}, path);
        });
    EXPECT_EQ(d.str(), path + ":3: [mission] unknown key 'goal'; did you mean 'goals'?");
}
