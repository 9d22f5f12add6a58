// SPDX-License-Identifier: BSD-3-Clause
// A child process the tools and their tests start and stop: argv[0] looked up on PATH, the
// environment inherited, its output (both streams) to a file; stopped with SIGTERM, then
// SIGKILL when it does not go (marco bench ros's master, marco-sim and bridges).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace marco::cli
{
class ChildProcess
{
public:
    ChildProcess() = default;
    /** Starts argv; started() says whether it could be. */
    ChildProcess(const std::vector<std::string>& argv, const std::string& output_file);
    ChildProcess(ChildProcess&& o) noexcept;
    ChildProcess& operator=(ChildProcess&& o) noexcept;
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    ~ChildProcess();

    bool started() const { return m_started; }
    /** It has not ended (once ended, its exit code is kept for stop()). */
    bool running();
    /** SIGTERM unless it ended, then waits up to wait_s (SIGKILL after): its exit code, or 128 +
     *  the signal that ended it; -1 when it was never started. */
    int stop(double wait_s = 15);

private:
    pid_t m_pid{-1};
    int m_exit{-1};
    bool m_started{false};
};

/** A TCP port on 127.0.0.1 nobody listens on now (0 when none could be had). */
unsigned short freeLoopbackPort();
/** The first of n consecutive TCP ports on 127.0.0.1 nobody listens on now (marco-sim's robots
 *  take one each from the first); throws std::runtime_error when none are found. */
unsigned short freeLoopbackPorts(int n);

/** Another of the project's tools, beside the running one: in the same folder (installed), or
 *  in the build tree's apps/BUILD_SUBDIR; "" when neither holds it. */
std::string siblingTool(const std::string& name, const std::string& build_subdir);

}  // namespace marco::cli
