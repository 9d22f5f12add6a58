// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/Paths.h>

namespace marco::core
{
namespace fs = std::filesystem;

fs::path canonicalPath(const std::string& path)
{
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec);
    if (ec)
    {
        return fs::path(path).lexically_normal();
    }
    const fs::path c = fs::weakly_canonical(absolute, ec);
    return ec ? absolute.lexically_normal() : c;
}

bool samePath(const std::string& a, const std::string& b)
{
    return !a.empty() && !b.empty() && canonicalPath(a) == canonicalPath(b);
}

std::string dataPath(const std::string& folder, const std::string& relative,
                     const std::string& built_folder)
{
    std::error_code ec;
    const fs::path program = fs::read_symlink("/proc/self/exe", ec);  // (Linux: the running binary)
    if (!ec)
    {
        const fs::path installed =
            program.parent_path().parent_path() / "share" / "marco" / folder / relative;
        if (fs::exists(installed, ec))
        {
            return installed.lexically_normal().string();
        }
    }
    return (fs::path(built_folder) / relative).lexically_normal().string();
}

}  // namespace marco::core
