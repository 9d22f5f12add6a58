// SPDX-License-Identifier: BSD-3-Clause
// What every subcommand of `marco` shares: exit codes, argument parsing, error reporting.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace TCLAP
{
class CmdLine;
}

namespace marco::cli
{
// The tool's exit codes, the same for every subcommand.
constexpr int kOk = 0;
constexpr int kFailure = 1;   //!< anything that is not the input's fault (I/O, memory, a bug)
constexpr int kBadInput = 2;  //!< bad file, bad INI value, bad arguments
constexpr int kNoPath = 3;    //!< planning found no path
constexpr int kNotDone = 4;   //!< a mission ran but did not get done (goal not reached, a collision)

struct Invocation
{
    std::string name;               //!< "marco map info"
    std::vector<std::string> args;  //!< arguments after the subcommand name
    std::ostream& out;
    std::ostream& err;
};

/** Parses inv.args into cmd (TCLAP, exceptions on). Returns false when parsing already
 *  decided the exit code (--help, --version, a usage error), which is then in exit_code.
 *  --help is the project's own (one layout for every subcommand): the usage line, the
 *  description, the required arguments, then the options in the order they were declared;
 *  TCLAP's --ignore_rest is not shown. */
bool parse(TCLAP::CmdLine& cmd, const Invocation& inv, int& exit_code);

/** Runs a subcommand body, turning exceptions into messages and exit codes:
 *  core::InputError → 2, anything else → 1. */
template <class Fn>
int guarded(const Invocation& inv, Fn&& body);

int reportException(const Invocation& inv);

/** Refuses, before any work, an image output the tool cannot write: an extension other than
 *  .png, .jpg, .jpeg, .bmp, .tif or .tiff, a folder, or one of the inputs (compared as files).
 *  Throws core::InputError naming the flag. */
void checkImageOutput(const std::string& path, const std::string& flag, const std::vector<std::string>& inputs);

template <class Fn>
int guarded(const Invocation& inv, Fn&& body)
{
    try
    {
        return body();
    }
    catch (...)
    {
        return reportException(inv);
    }
}

// ---- subcommands (one file each) ----
int mapInfo(const Invocation& inv);
int mapCheck(const Invocation& inv);
int mapRender(const Invocation& inv);
int mapConvert(const Invocation& inv);
int configWrite(const Invocation& inv);
int benchMap(const Invocation& inv);
int plan(const Invocation& inv);
int benchPlan(const Invocation& inv);
int benchSim(const Invocation& inv);
int benchFollow(const Invocation& inv);
int record(const Invocation& inv);
int replay(const Invocation& inv);
int run(const Invocation& inv);

}  // namespace marco::cli
