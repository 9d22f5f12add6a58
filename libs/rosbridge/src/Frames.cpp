// SPDX-License-Identifier: BSD-3-Clause
#include <marco/rosbridge/Frames.h>

namespace marco::rosbridge
{
Frames Frames::under(const std::string& ns)
{
    std::string name = ns;
    while (!name.empty() && name.front() == '/')
    {
        name.erase(name.begin());
    }
    while (!name.empty() && name.back() == '/')
    {
        name.pop_back();
    }
    Frames f;
    if (!name.empty())
    {
        f.prefix = name + "/";
        f.odom = f.prefix + "odom";
        f.base = f.prefix + "base_link";
    }
    return f;
}

std::string Frames::sonar(int i) const
{
    return prefix + "sonar_" + std::to_string(i);
}

}  // namespace marco::rosbridge
