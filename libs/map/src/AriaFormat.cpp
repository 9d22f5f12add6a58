// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/map/AriaFormat.h>

#include <cmath>
#include <optional>

namespace marco::map
{
using core::InputError;
using core::quoteForMessage;

namespace
{
constexpr double kMaxCoordinateMm = 1e8;

double number(std::string_view token, const char* what, const std::string& path, int line)
{
    const auto v = core::parseDouble(token);
    if (!v)
    {
        throw InputError(path, line,
                         std::string(what) + " " + quoteForMessage(token) + " is not a number");
    }
    if (std::abs(*v) > kMaxCoordinateMm)
    {
        throw InputError(path, line, std::string(what) + " " + quoteForMessage(token) +
                                         " is out of range (more than 100 km from the origin)");
    }
    return *v;
}

mrpt::math::TPoint2D pointMm(double x, double y) { return {mm2m(x), mm2m(y)}; }

enum class Section
{
    Header,
    Lines,
    Data,
    Other
};

bool startsWith(std::string_view s, std::string_view prefix)
{
    return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

/** A section keyword: a line of one word in capitals and digits, such as LINES or DATA. */
bool isSectionKeyword(std::string_view s)
{
    if (s.empty() || s.find(' ') != std::string_view::npos || s.find(':') != std::string_view::npos)
    {
        return false;
    }
    for (const char c : s)
    {
        if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
        {
            return false;
        }
    }
    return true;
}

void parseCairn(std::string_view text, const std::string& path, int line, World& w,
                core::Diagnostics& warnings)
{
    // Cairn: <type> <x> <y> <th_deg> "<description>" <icon> "<name>" [fromX fromY toX toY]
    const auto tokens = core::splitQuoted(text.substr(std::string_view("Cairn:").size()));
    if (!tokens)
    {
        throw InputError(path, line, "a quoted text is not closed (missing \")");
    }
    const auto& t = *tokens;
    if (t.size() < 7)
    {
        throw InputError(path, line,
                         "a Cairn line needs at least: type x y heading \"description\" icon "
                         "\"name\"; found " +
                             std::to_string(t.size()) + " fields");
    }
    const std::string& type = t[0];
    const double x = number(t[1], "x", path, line);
    const double y = number(t[2], "y", path, line);
    const double th = number(t[3], "heading", path, line);
    const std::string& name = t[6];
    const bool hasFromTo = t.size() >= 11;
    double fx = 0, fy = 0, tx = 0, ty = 0;
    if (hasFromTo)
    {
        fx = number(t[7], "from x", path, line);
        fy = number(t[8], "from y", path, line);
        tx = number(t[9], "to x", path, line);
        ty = number(t[10], "to y", path, line);
    }
    const mrpt::math::TPose2D pose(mm2m(x), mm2m(y), DEG2RAD(th));

    if (type == "RobotHome")
    {
        if (w.start)
        {
            warnings.push_back(core::makeWarning(
                path, line, "a second RobotHome: the first one is the start pose"));
        }
        else
        {
            w.start = pose;
        }
    }
    else if (type == "Goal" || type == "GoalWithHeading")
    {
        w.goals.push_back(NamedGoal{name, pose, type == "GoalWithHeading"});
    }
    else if (type == "ForbiddenLine")
    {
        if (!hasFromTo)
        {
            throw InputError(path, line, "a ForbiddenLine needs its end points: fromX fromY toX toY");
        }
        w.segments.push_back(Segment{pointMm(fx, fy), pointMm(tx, ty), true});
    }
    else if (type == "ForbiddenArea")
    {
        if (!hasFromTo)
        {
            throw InputError(path, line, "a ForbiddenArea needs its corners: fromX fromY toX toY");
        }
        // ARIA rotates the from/to rectangle by the heading about the map origin.
        MapObject area;
        area.name = name.empty() ? "ForbiddenArea" : name;
        area.code = ObjectCode::Fixed;
        area.forbidden = true;
        area.pose = mrpt::math::TPose2D(0, 0, DEG2RAD(th));
        area.shape = {pointMm(fx, fy), pointMm(tx, fy), pointMm(tx, ty), pointMm(fx, ty)};
        w.objects.push_back(std::move(area));
    }
    // Other cairns (Dock, Sector, ...) carry nothing the navigator uses.
}

}  // namespace

bool looksLikeAriaMap(std::string_view text)
{
    for (const auto& l : core::contentLines(text.substr(0, 4096), '\0'))
    {
        return startsWith(l.text, "2D-Map");
    }
    return false;
}

World parseAriaMap(std::string_view text, const std::string& path, core::Diagnostics& warnings)
{
    const auto lines = core::contentLines(text, '\0');
    if (lines.empty() || !startsWith(lines[0].text, "2D-Map"))
    {
        throw InputError(path, lines.empty() ? 0 : lines[0].number,
                         "an ARIA map starts with the line '2D-Map'");
    }
    World w;
    w.format = MapFormat::Aria;
    w.source = path;

    Section section = Section::Header;
    std::optional<std::int64_t> numLines, numPoints;
    int numLinesLine = 0, numPointsLine = 0;
    std::size_t linesInSection = 0;  // forbidden lines are segments too, but not counted
    for (std::size_t i = 1; i < lines.size(); ++i)
    {
        const std::string_view s = lines[i].text;
        const int n = lines[i].number;
        if (s == "LINES")
        {
            section = Section::Lines;
            continue;
        }
        if (s == "DATA")
        {
            section = Section::Data;
            continue;
        }
        if (section != Section::Header && isSectionKeyword(s))
        {
            section = Section::Other;  // e.g. a scan section of newer map versions
            continue;
        }
        switch (section)
        {
            case Section::Header:
            {
                if (startsWith(s, "Cairn:"))
                {
                    parseCairn(s, path, n, w, warnings);
                }
                else if (startsWith(s, "NumLines:") || startsWith(s, "NumPoints:"))
                {
                    const bool isLines = startsWith(s, "NumLines:");
                    const auto v = core::parseInt(core::trim(s.substr(s.find(':') + 1)));
                    if (!v || *v < 0)
                    {
                        throw InputError(path, n,
                                         "the count " + quoteForMessage(s) +
                                             " is not a whole number");
                    }
                    (isLines ? numLines : numPoints) = v;
                    (isLines ? numLinesLine : numPointsLine) = n;
                }
                else if (isSectionKeyword(s))
                {
                    section = Section::Other;
                }
                else if (s.find(':') == std::string_view::npos)
                {
                    throw InputError(path, n,
                                     "unexpected line " + quoteForMessage(s) +
                                         " in the header: header lines look like 'Key: value', "
                                         "and LINES or DATA start the sections");
                }
                // Other "Key: value" lines (MinPos, Resolution, MapInfo, ...) are not needed.
                break;
            }
            case Section::Lines:
            {
                const auto t = core::splitWhitespace(s);
                if (t.size() != 4)
                {
                    throw InputError(path, n,
                                     "a line in the LINES section needs 4 numbers (x1 y1 x2 y2), "
                                     "found " +
                                         quoteForMessage(s));
                }
                w.segments.push_back(Segment{
                    pointMm(number(t[0], "x1", path, n), number(t[1], "y1", path, n)),
                    pointMm(number(t[2], "x2", path, n), number(t[3], "y2", path, n))});
                ++linesInSection;
                break;
            }
            case Section::Data:
            {
                const auto t = core::splitWhitespace(s);
                if (t.size() != 2)
                {
                    throw InputError(path, n,
                                     "a point in the DATA section needs 2 numbers (x y), found " +
                                         quoteForMessage(s));
                }
                w.points.push_back(pointMm(number(t[0], "x", path, n), number(t[1], "y", path, n)));
                break;
            }
            case Section::Other:
                break;
        }
    }
    if (numLines && static_cast<std::size_t>(*numLines) != linesInSection)
    {
        warnings.push_back(core::makeWarning(
            path, numLinesLine,
            "NumLines says " + std::to_string(*numLines) + " but the LINES section has " +
                std::to_string(linesInSection)));
    }
    if (numPoints && static_cast<std::size_t>(*numPoints) != w.points.size())
    {
        warnings.push_back(core::makeWarning(
            path, numPointsLine,
            "NumPoints says " + std::to_string(*numPoints) + " but the DATA section has " +
                std::to_string(w.points.size())));
    }
    return w;
}

}  // namespace marco::map
