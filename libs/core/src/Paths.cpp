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

}  // namespace marco::core
