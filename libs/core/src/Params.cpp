// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/Params.h>

#include <fstream>

namespace marco::core
{
int findIniLine(const std::string& ini_path, const std::string& section, const std::string& key)
{
    std::ifstream f(ini_path);
    if (!f)
    {
        return 0;
    }
    std::string raw;
    std::string current;
    int number = 0;
    while (std::getline(f, raw))
    {
        ++number;
        const std::string_view line = trim(raw);
        if (line.empty() || line.front() == '#' || line.front() == ';')
        {
            continue;
        }
        if (line.front() == '[')
        {
            const auto close = line.find(']');
            current = std::string(trim(line.substr(
                1, close == std::string_view::npos ? std::string_view::npos : close - 1)));
            if (key.empty() && current == section)
            {
                return number;
            }
            continue;
        }
        const auto eq = line.find('=');
        if (current == section && eq != std::string_view::npos && trim(line.substr(0, eq)) == key)
        {
            return number;
        }
    }
    return 0;
}

}  // namespace marco::core
