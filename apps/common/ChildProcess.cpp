// SPDX-License-Identifier: BSD-3-Clause
#include "ChildProcess.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

extern char** environ;

namespace marco::cli
{
ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& output_file)
{
    if (argv.empty())
    {
        return;
    }
    std::vector<char*> args;
    for (const auto& a : argv)
    {
        args.push_back(const_cast<char*>(a.c_str()));
    }
    args.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
    m_started = posix_spawnp(&m_pid, args[0], &files, nullptr, args.data(), environ) == 0;
    if (!m_started)
    {
        m_pid = -1;
    }
    posix_spawn_file_actions_destroy(&files);
}

ChildProcess::ChildProcess(ChildProcess&& o) noexcept
    : m_pid(std::exchange(o.m_pid, -1)), m_exit(o.m_exit), m_started(o.m_started)
{
}

ChildProcess& ChildProcess::operator=(ChildProcess&& o) noexcept
{
    std::swap(m_pid, o.m_pid);
    std::swap(m_exit, o.m_exit);
    std::swap(m_started, o.m_started);
    return *this;
}

ChildProcess::~ChildProcess()
{
    stop();
}

bool ChildProcess::running()
{
    if (m_pid <= 0)
    {
        return false;
    }
    int status = 0;
    if (::waitpid(m_pid, &status, WNOHANG) != m_pid)
    {
        return true;
    }
    m_pid = -1;
    m_exit = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return false;
}

int ChildProcess::stop(double wait_s)
{
    const int rounds = static_cast<int>(wait_s * 100);
    for (int k = 0; k < rounds && running(); ++k)
    {
        if (k == 0)
        {
            ::kill(m_pid, SIGTERM);
        }
        ::poll(nullptr, 0, 10);
    }
    if (running())
    {
        ::kill(m_pid, SIGKILL);
        int status = 0;
        ::waitpid(m_pid, &status, 0);
        m_pid = -1;
        m_exit = 128 + SIGKILL;
    }
    return m_exit;
}

namespace
{
/** Binds a loopback socket to port (0: any free one); the port bound, or 0. */
unsigned short bindLoopback(unsigned short port)
{
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0)
    {
        return 0;
    }
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    socklen_t n = sizeof a;
    const bool bound = ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0 &&
                       ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0;
    ::close(fd);
    return bound ? ntohs(a.sin_port) : 0;
}
}  // namespace

unsigned short freeLoopbackPort()
{
    return bindLoopback(0);
}

unsigned short freeLoopbackPorts(int n)
{
    for (int attempt = 0; attempt < 50; ++attempt)
    {
        const unsigned short first = bindLoopback(0);
        bool all = first != 0 && first + n <= 65535;
        for (int k = 1; all && k < n; ++k)
        {
            all = bindLoopback(static_cast<unsigned short>(first + k)) != 0;
        }
        if (all)
        {
            return first;
        }
    }
    throw std::runtime_error("no " + std::to_string(n) + " consecutive free ports on 127.0.0.1");
}

std::string siblingTool(const std::string& name, const std::string& build_subdir)
{
    namespace fs = std::filesystem;
    std::error_code e;
    const fs::path self = fs::read_symlink("/proc/self/exe", e);
    if (e)
    {
        return "";
    }
    for (const fs::path& candidate :
         {self.parent_path() / name, self.parent_path().parent_path() / build_subdir / name})
    {
        if (::access(candidate.c_str(), X_OK) == 0)
        {
            return candidate.string();
        }
    }
    return "";
}

}  // namespace marco::cli
