// SPDX-License-Identifier: BSD-3-Clause
#include <marco/map/AriaFormat.h>
#include <marco/map/Conversion.h>

#include <vector>

namespace marco::map
{
namespace
{
std::string counted(std::size_t n, const std::string& one, const std::string& many)
{
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

/** "a, b and c". */
std::string joined(const std::vector<std::string>& parts)
{
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i)
    {
        s += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
    }
    return s;
}

std::string goalsText(const World& w)
{
    std::string names;
    for (std::size_t i = 0; i < w.goals.size() && i < 3; ++i)
    {
        names += (i ? ", " : "") + (w.goals[i].name.empty() ? "unnamed" : w.goals[i].name);
    }
    if (w.goals.size() > 3)
    {
        names += ", ...";
    }
    return counted(w.goals.size(), "goal", "goals") + " (" + names + ")";
}

std::string formatPhrase(MapFormat f)
{
    switch (f)
    {
        case MapFormat::Thesis:
            return "the thesis format";
        case MapFormat::Aria:
            return "the ARIA format";
        case MapFormat::MrptGridmap:
            return "an MRPT gridmap";
        case MapFormat::RosYaml:
            return "the ROS map format";
        case MapFormat::Image:
            return "an image";
    }
    return "this format";
}
}  // namespace

std::string conversionLoss(const World& w, MapFormat to)
{
    std::size_t forbiddenLines = 0, forbiddenAreas = 0, oddAreas = 0;
    for (const auto& s : w.segments)
    {
        forbiddenLines += s.forbidden ? 1 : 0;
    }
    for (const auto& o : w.objects)
    {
        forbiddenAreas += o.forbidden ? 1 : 0;
        oddAreas += o.forbidden && !isAriaRectangle(o) ? 1 : 0;
    }
    const std::string lines = counted(forbiddenLines, "forbidden line", "forbidden lines");
    const std::string areas = counted(forbiddenAreas, "forbidden area", "forbidden areas");
    const std::string where = " by " + formatPhrase(to);
    switch (to)
    {
        case MapFormat::Aria:
            if (oddAreas == 0)
            {
                return {};
            }
            return counted(oddAreas, "forbidden area is not a rectangle",
                           "forbidden areas are not "
                           "rectangles") +
                   ": kept as forbidden lines along the edges";
        case MapFormat::Thesis:
        {
            std::vector<std::string> notes;
            if (!w.goals.empty())
            {
                notes.push_back(goalsText(w) + (w.goals.size() == 1 ? " is" : " are") +
                                " not kept" + where);
            }
            if (forbiddenAreas > 0)
            {
                notes.push_back(
                    areas +
                    (forbiddenAreas == 1 ? " becomes a fixed object" : " become fixed objects") +
                    " (002): the thesis format has no forbidden zones");
            }
            std::string s;
            for (const auto& n : notes)
            {
                s += (s.empty() ? "" : "; ") + n;
            }
            return s;
        }
        case MapFormat::MrptGridmap:
        case MapFormat::RosYaml:
        case MapFormat::Image:
        {
            std::vector<std::string> lost;
            if (w.start)
            {
                lost.emplace_back("the start pose");
            }
            if (!w.goals.empty())
            {
                lost.push_back(goalsText(w));
            }
            if (forbiddenLines > 0)
            {
                lost.push_back(lines);
            }
            if (forbiddenAreas > 0)
            {
                lost.push_back(areas);
            }
            if (lost.empty())
            {
                return {};
            }
            const bool one = lost.size() == 1 && (w.start || w.goals.size() == 1 ||
                                                  forbiddenLines + forbiddenAreas == 1);
            std::string s = joined(lost) + (one ? " is" : " are") + " not kept" + where;
            if (forbiddenLines + forbiddenAreas > 0)
            {
                s += "; forbidden zones are drawn as plain obstacles";
            }
            return s;
        }
    }
    return {};
}

}  // namespace marco::map
