// SPDX-License-Identifier: BSD-3-Clause
// Running the project's tools as a user does, for the end-to-end tests: a fresh folder per
// test, the command's exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

struct CliRun
{
    int code{-1};
    std::string out;
    std::string err;
};

inline std::string slurp(const std::filesystem::path& p)
{
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

class CliTest : public ::testing::Test
{
protected:
    std::filesystem::path dir;  //!< empty at the start of each test, removed after it

    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = std::filesystem::path(::testing::TempDir()) /
              (std::string("marco_cli_") + info->test_suite_name() + "_" + info->name());
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }

    std::string tmp(const std::string& name) const { return (dir / name).string(); }

    CliRun marco(const std::string& args) const { return run(MARCO_BIN, args); }
    CliRun marcoSim(const std::string& args) const { return run(MARCO_SIM_BIN, args); }

    /** Runs `binary args` through the shell (args may hold redirections and quotes). */
    CliRun run(const std::string& binary, const std::string& args) const
    {
        const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
        const std::string cmd = binary + " " + args + " >" + out.string() + " 2>" + err.string();
        const int status = std::system(cmd.c_str());
        CliRun r;
        r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
        r.out = slurp(out);
        r.err = slurp(err);
        return r;
    }
};
