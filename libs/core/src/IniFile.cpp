// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/IniFile.h>
#include <marco/core/Params.h>
#include <marco/core/TextParse.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace marco::core
{
std::size_t editDistance(std::string_view a, std::string_view b)
{
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            row[j] =
                std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string nearestName(std::string_view word, const std::vector<std::string>& known)
{
    if (word.empty())
    {
        return {};
    }
    for (const auto& k : known)  // the unit left out: speed for speed_mmps
    {
        if (k.size() > word.size() + 1 && std::string_view(k).substr(0, word.size()) == word &&
            k[word.size()] == '_')
        {
            return k;
        }
    }
    std::string best;
    std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const auto& k : known)
    {
        const std::size_t d = editDistance(word, k);
        if (d < bestDistance)
        {
            best = k;
            bestDistance = d;
        }
    }
    if (!best.empty())
    {
        return best;
    }
    for (const auto& k : known)
    {
        const std::size_t shorter = std::min(word.size(), k.size());
        if (shorter >= 3 &&
            (std::string_view(k).substr(0, word.size()) == word || word.substr(0, k.size()) == k))
        {
            return k;
        }
    }
    return {};
}

std::string unknownKeyMessage(const std::string& section, const std::string& key,
                              const std::vector<std::string>& known)
{
    std::string m = "[" + section + "] unknown key " + quoteForMessage(key);
    const std::string near = nearestName(key, known);
    if (!near.empty())
    {
        return m + "; did you mean '" + near + "'?";
    }
    if (known.empty())
    {
        return m + "; the section has no keys";
    }
    m += "; the keys are ";
    for (std::size_t i = 0; i < known.size(); ++i)
    {
        m += (i == 0 ? "" : i + 1 == known.size() ? " and " : ", ") + known[i];
    }
    return m;
}

void requireKnownKeys(const mrpt::config::CConfigFileBase& cfg, const std::string& section,
                      const std::vector<std::string>& known, const std::string& source)
{
    if (!cfg.sectionExists(section))
    {
        return;
    }
    std::vector<std::string> keys;
    cfg.getAllKeys(section, keys);
    for (const auto& k : keys)
    {
        if (std::find(known.begin(), known.end(), k) == known.end())
        {
            const int line = source.empty() ? 0 : findIniLine(source, section, k);
            throw InputError(source, line, unknownKeyMessage(section, k, known));
        }
    }
}

void requireUniqueKeys(std::string_view text, const std::string& source)
{
    std::map<std::pair<std::string, std::string>, int> seen;  // (section, key) → first line
    std::string section;
    const std::string stripped = stripIniLineComments(text);  // the lines point into it
    for (const TextLine& l : contentLines(stripped, '\0'))
    {
        const std::string_view line = l.text;
        if (line.front() == '#' || line.front() == ';' || line.substr(0, 2) == "//")
        {
            continue;
        }
        if (line.front() == '[')
        {
            const auto close = line.find(']');
            section = std::string(
                trim(line.substr(1, close == std::string_view::npos ? close : close - 1)));
            continue;
        }
        const auto eq = line.find('=');
        if (eq == std::string_view::npos)
        {
            continue;
        }
        const std::string key(trim(line.substr(0, eq)));
        const auto [it, added] = seen.emplace(std::pair{section, key}, l.number);
        if (!added)
        {
            throw InputError(source, l.number,
                             "[" + section + "] duplicate key " + quoteForMessage(key) +
                                 " (also on line " + std::to_string(it->second) +
                                 "): give it once");
        }
    }
}

IniFile::IniFile(const std::string& path) : m_path(path)
{
    const std::string text = stripIniLineComments(readFile(path));
    requireUniqueKeys(text, path);
    m_cfg.setContent(text);
}

std::vector<std::string> IniFile::sections() const
{
    std::vector<std::string> s;
    m_cfg.getAllSections(s);
    return s;
}

std::string misspelledSection(const std::string& section, const std::vector<std::string>& known)
{
    std::string best;
    std::size_t bestDistance = (section.size() <= 4 ? 1 : 2) + 1;
    for (const auto& k : known)
    {
        const std::size_t d = editDistance(section, k);
        if (d > 0 && d < bestDistance)
        {
            best = k;
            bestDistance = d;
        }
    }
    return best;
}

Diagnostics IniFile::checkSections(const std::vector<std::string>& known) const
{
    Diagnostics warnings;
    for (const auto& s : sections())
    {
        if (s.empty())  // keys before the first [section]
        {
            std::vector<std::string> keys;
            m_cfg.getAllKeys(s, keys);
            if (!keys.empty())
            {
                throw InputError(m_path, findIniLine(m_path, s, keys.front()),
                                 quoteForMessage(keys.front()) +
                                     " is outside any section: put it under its [section]");
            }
            continue;
        }
        if (std::find(known.begin(), known.end(), s) != known.end())
        {
            continue;
        }
        const int line = findIniLine(m_path, s, "");
        const std::string near = misspelledSection(s, known);
        if (!near.empty())
        {
            throw InputError(m_path, line,
                             "unknown section [" + s + "]; did you mean [" + near + "]?");
        }
        warnings.push_back(makeWarning(m_path, line, "unknown section [" + s + "] is ignored"));
    }
    return warnings;
}

}  // namespace marco::core
