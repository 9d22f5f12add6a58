// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the map library's tests.
#pragma once

#include <gtest/gtest.h>
#include <marco/core/Diagnostic.h>
#include <marco/core/TextParse.h>
#include <marco/map/ThesisFormat.h>

#include <filesystem>
#include <map>
#include <string>

namespace marco::map::test
{
/** Object files held in memory, keyed by name. */
inline ObjectResolver memoryResolver(const std::map<std::string, std::string>& files)
{
    return [files](const std::string& name,
                   std::vector<std::string>& looked_for) -> std::optional<ObjectFile>
    {
        const auto it = files.find(name);
        if (it == files.end())
        {
            looked_for.push_back("objects/" + name + ".dat");
            return std::nullopt;
        }
        return ObjectFile{"objects/" + name + ".dat", it->second};
    };
}

/** The diagnostic a parse throws; fails the test when it does not throw. */
template <class Fn>
core::Diagnostic errorOf(Fn&& fn)
{
    try
    {
        fn();
    }
    catch (const core::InputError& e)
    {
        return e.diagnostic();
    }
    ADD_FAILURE() << "expected an InputError";
    return {};
}

inline bool contains(const std::string& haystack, const std::string& needle)
{
    return haystack.find(needle) != std::string::npos;
}

/** A fresh folder under the test temp dir, removed at the end of the test. Its name holds the
 *  running test's, so tests that ctest runs side by side never share one. */
class TempDir
{
public:
    explicit TempDir(const std::string& name)
        : m_path(std::filesystem::path(::testing::TempDir()) /
                 ("marco_" + name + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name()))
    {
        std::filesystem::remove_all(m_path);
        std::filesystem::create_directories(m_path);
    }
    ~TempDir() { std::filesystem::remove_all(m_path); }
    std::string file(const std::string& rel) const { return (m_path / rel).string(); }
    void write(const std::string& rel, const std::string& text) const
    {
        std::filesystem::create_directories((m_path / rel).parent_path());
        core::writeFile(file(rel), text);
    }

private:
    std::filesystem::path m_path;
};

inline const char* kSquareRoom = "room\n001\n4\n(0,0)\n(4000,0)\n(4000,3000)\n(0,3000)\n";
inline const char* kCabinet = "cabinet\n002\n4\n(0,0)\n(800,0)\n(800,450)\n(0,450)\n";
inline const char* kChair = "chair\n003\n4\n(-200,-200)\n(200,-200)\n(200,200)\n(-200,200)\n";

}  // namespace marco::map::test
