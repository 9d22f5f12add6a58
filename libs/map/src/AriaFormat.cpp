// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/map/AriaFormat.h>
#include <marco/map/Limits.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/wrap2pi.h>

#include <cctype>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

namespace marco::map
{
using core::InputError;
using core::quoteForMessage;

namespace
{
constexpr double kMaxCoordinateMm = 1e8;
const std::string kSimBoxObstacle = "Sim.BoxObstacle";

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
        throw InputError(path, line,
                         std::string(what) + " " + quoteForMessage(token) +
                             " is out of range (more than 100 km from the origin)");
    }
    return *v;
}

mrpt::math::TPoint2D pointMm(double x, double y)
{
    return {mm2m(x), mm2m(y)};
}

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

/** The cairn types MobileSim turns into box obstacles: "Sim.BoxObstacle", and any type a
 *  "MapInfo: SectorType Name=<type> ... Sim.Obstacle=yes" line declares (MobileSim's rule);
 *  a declaration saying Sim.Obstacle=no takes Sim.BoxObstacle out. */
std::set<std::string> boxObstacleTypes(std::string_view text)
{
    std::set<std::string> types{kSimBoxObstacle};
    core::forEachContentLine(
        text, '\0',
        [&](const core::TextLine& l)
        {
            if (l.text == "LINES" || l.text == "DATA")
            {
                return false;  // the header is over
            }
            if (!startsWith(l.text, "MapInfo:"))
            {
                return true;
            }
            const auto tokens =
                core::splitQuoted(l.text.substr(std::string_view("MapInfo:").size()));
            if (!tokens || tokens->size() < 2 || (*tokens)[0] != "SectorType" ||
                !startsWith((*tokens)[1], "Name="))
            {
                return true;
            }
            const std::string type = (*tokens)[1].substr(5);
            for (std::size_t k = 2; k < tokens->size(); ++k)
            {
                std::string attribute = (*tokens)[k];
                for (char& c : attribute)
                {
                    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
                }
                if (attribute == "sim.obstacle=yes" || attribute == "sim.obstacle=true")
                {
                    types.insert(type);
                }
                else if (attribute == "sim.obstacle=no" || attribute == "sim.obstacle=false")
                {
                    types.erase(type);
                }
            }
            return true;
        });
    return types;
}

/** A from/to rectangle turned by th about the map origin (ARIA's rule for ForbiddenArea and
 *  MobileSim's for box obstacles): an object at pose (0, 0, th) with the corners as shape. */
MapObject fromToRectangle(std::string name, std::string type, ObjectCode code, double th_deg,
                          double fx, double fy, double tx, double ty)
{
    MapObject o;
    o.name = std::move(name);
    o.reference = std::move(type);
    o.code = code;
    o.pose = mrpt::math::TPose2D(0, 0, DEG2RAD(th_deg));
    o.shape = {pointMm(fx, fy), pointMm(tx, fy), pointMm(tx, ty), pointMm(fx, ty)};
    return o;
}

struct CairnContext
{
    std::set<std::string> box_types;
    std::optional<mrpt::math::TPose2D> dock;  //!< the first Dock, the start when no RobotHome
};

void addObject(World& w, MapObject o, const std::string& path, int line)
{
    if (w.objects.size() >= kMaxObjectsPerWorld)
    {
        throw InputError(path, line,
                         "a map may hold at most " + std::to_string(kMaxObjectsPerWorld) +
                             " forbidden areas and box obstacles");
    }
    w.objects.push_back(std::move(o));
}

void parseCairn(std::string_view text, const std::string& path, int line, World& w,
                CairnContext& context, core::Diagnostics& warnings)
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
            throw InputError(path, line,
                             "a ForbiddenLine needs its end points: fromX fromY toX toY");
        }
        w.segments.push_back(Segment{pointMm(fx, fy), pointMm(tx, ty), true});
    }
    else if (type == "ForbiddenArea")
    {
        if (!hasFromTo)
        {
            throw InputError(path, line, "a ForbiddenArea needs its corners: fromX fromY toX toY");
        }
        MapObject area = fromToRectangle(name.empty() ? type : name, type, ObjectCode::Fixed, th,
                                         fx, fy, tx, ty);
        area.forbidden = true;
        addObject(w, std::move(area), path, line);
    }
    else if (type == "Dock")
    {
        if (!context.dock)
        {
            context.dock = pose;
        }
    }
    else if (context.box_types.count(type))
    {
        if (!hasFromTo)
        {
            warnings.push_back(
                core::makeWarning(path, line,
                                  "a " + type +
                                      " without its corners (fromX fromY toX toY) is skipped, as "
                                      "MobileSim does"));
            return;
        }
        // A box MobileSim simulates (the user may drag it about): a movable object.
        addObject(w,
                  fromToRectangle(name.empty() ? "box" : name, type, ObjectCode::Movable, th, fx,
                                  fy, tx, ty),
                  path, line);
    }
    // Other cairns (Sector, PathPoint, ...) carry nothing the navigator uses.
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
    // (line by line, never a list of them: a map may have millions)
    bool first = true;
    core::forEachContentLine(text, '\0',
                             [&](const core::TextLine& l)
                             {
                                 if (!startsWith(l.text, "2D-Map"))
                                 {
                                     throw InputError(path, l.number,
                                                      "an ARIA map starts with the line '2D-Map'");
                                 }
                                 first = false;
                                 return false;
                             });
    if (first)
    {
        throw InputError(path, 0, "an ARIA map starts with the line '2D-Map'");
    }
    World w;
    w.format = MapFormat::Aria;
    w.source = path;

    CairnContext context;
    context.box_types = boxObstacleTypes(text);
    Section section = Section::Header;
    std::optional<std::int64_t> numLines, numPoints;
    int numLinesLine = 0, numPointsLine = 0;
    std::size_t linesInSection = 0;  // forbidden lines are segments too, but not counted
    bool header = true;              // the '2D-Map' line
    core::forEachContentLine(
        text, '\0',
        [&](const core::TextLine& line)
        {
            if (std::exchange(header, false))
            {
                return true;
            }
            const std::string_view s = line.text;
            const int n = line.number;
            if (s == "LINES")
            {
                section = Section::Lines;
                return true;
            }
            if (s == "DATA")
            {
                section = Section::Data;
                return true;
            }
            if (section != Section::Header && isSectionKeyword(s))
            {
                section = Section::Other;  // e.g. a scan section of newer map versions
                return true;
            }
            switch (section)
            {
                case Section::Header:
                {
                    if (startsWith(s, "Cairn:"))
                    {
                        parseCairn(s, path, n, w, context, warnings);
                    }
                    else if (startsWith(s, "NumLines:") || startsWith(s, "NumPoints:"))
                    {
                        const bool isLines = startsWith(s, "NumLines:");
                        const auto v = core::parseInt(core::trim(s.substr(s.find(':') + 1)));
                        if (!v || *v < 0)
                        {
                            throw InputError(
                                path, n,
                                "the count " + quoteForMessage(s) + " is not a whole number");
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
                        throw InputError(
                            path, n,
                            "a line in the LINES section needs 4 numbers (x1 y1 x2 y2), "
                            "found " +
                                quoteForMessage(s));
                    }
                    if (w.segments.size() >= kMaxMapSegments)
                    {
                        throw InputError(
                            path, n,
                            "a map may hold at most " + std::to_string(kMaxMapSegments) + " lines");
                    }
                    w.segments.push_back(
                        Segment{pointMm(number(t[0], "x1", path, n), number(t[1], "y1", path, n)),
                                pointMm(number(t[2], "x2", path, n), number(t[3], "y2", path, n))});
                    ++linesInSection;
                    break;
                }
                case Section::Data:
                {
                    const auto t = core::splitWhitespace(s);
                    if (t.size() != 2)
                    {
                        throw InputError(
                            path, n,
                            "a point in the DATA section needs 2 numbers (x y), found " +
                                quoteForMessage(s));
                    }
                    if (w.points.size() >= kMaxMapPoints)
                    {
                        throw InputError(
                            path, n,
                            "a map may hold at most " + std::to_string(kMaxMapPoints) + " points");
                    }
                    w.points.push_back(
                        pointMm(number(t[0], "x", path, n), number(t[1], "y", path, n)));
                    break;
                }
                case Section::Other:
                    break;
            }
            return true;
        });
    if (!w.start && context.dock)
    {
        w.start = context.dock;  // MobileSim starts the robot at the dock when there is no home
    }
    if (numLines && static_cast<std::size_t>(*numLines) != linesInSection)
    {
        warnings.push_back(core::makeWarning(path, numLinesLine,
                                             "NumLines says " + std::to_string(*numLines) +
                                                 " but the LINES section has " +
                                                 std::to_string(linesInSection)));
    }
    if (numPoints && static_cast<std::size_t>(*numPoints) != w.points.size())
    {
        warnings.push_back(core::makeWarning(path, numPointsLine,
                                             "NumPoints says " + std::to_string(*numPoints) +
                                                 " but the DATA section has " +
                                                 std::to_string(w.points.size())));
    }
    return w;
}

}  // namespace marco::map

// ---- writing ----------------------------------------------------------------------------

namespace marco::map
{
namespace
{
/** ARIA writes positions as whole millimetres ("%.0f") and headings with six decimals. */
std::string mmText(double metres)
{
    return core::formatNumber(std::round(m2mm(metres)), 0);
}

std::string degText(double radians)
{
    return core::formatNumber(RAD2DEG(mrpt::math::wrapToPi(radians)), 6);
}

/** An axis-aligned rectangle in the object's own frame: corners `from` and `to` such that the
 *  shape is from, (to.x, from.y), to, (from.x, to.y) (the reader's order), or the same
 *  rectangle listed the other way round. */
std::optional<std::pair<mrpt::math::TPoint2D, mrpt::math::TPoint2D>> rectangleCorners(
    const Polygon& p)
{
    if (p.size() != 4)
    {
        return std::nullopt;
    }
    auto same = [](double a, double b) { return std::abs(a - b) < 1e-9; };
    if (same(p[0].y, p[1].y) && same(p[1].x, p[2].x) && same(p[2].y, p[3].y) &&
        same(p[3].x, p[0].x))
    {
        return std::pair{p[0], p[2]};
    }
    if (same(p[0].x, p[1].x) && same(p[1].y, p[2].y) && same(p[2].x, p[3].x) &&
        same(p[3].y, p[0].y))
    {
        return std::pair{p[0], p[2]};
    }
    return std::nullopt;
}

/** The from/to corners and heading with which ARIA (rotating from/to by the heading about the
 *  map origin) draws the rectangle object o, or nullopt when o is not a rectangle. */
struct FromTo
{
    mrpt::math::TPoint2D from, to;
    double phi{0};
};
std::optional<FromTo> fromToOf(const MapObject& o)
{
    const auto corners = rectangleCorners(o.shape);
    if (!corners)
    {
        return std::nullopt;
    }
    // world = R(phi)·p + t = R(phi)·(p + R(-phi)·t): shift the corners by R(-phi)·t
    const mrpt::math::TPoint2D shift =
        mrpt::math::TPose2D(0, 0, o.pose.phi).inverseComposePoint(o.pose.translation());
    return FromTo{corners->first + shift, corners->second + shift, o.pose.phi};
}

std::string quoted(const std::string& s)
{
    std::string out = "\"";
    for (const char c : s)
    {
        out += c == '"' ? '\'' : c;  // ARIA strings cannot hold a double quote
    }
    return out + "\"";
}

std::string cairn(const std::string& type, const mrpt::math::TPose2D& pose, const std::string& name,
                  const std::optional<FromTo>& fromTo = std::nullopt)
{
    std::string line = "Cairn: " + type + " " + mmText(pose.x) + " " + mmText(pose.y) + " " +
                       degText(pose.phi) + " \"\" ICON " + quoted(name);
    if (fromTo)
    {
        line += " " + mmText(fromTo->from.x) + " " + mmText(fromTo->from.y) + " " +
                mmText(fromTo->to.x) + " " + mmText(fromTo->to.y);
    }
    return line;
}

struct IntPoint
{
    long long x, y;
};
IntPoint intMm(const mrpt::math::TPoint2D& p)
{
    return {static_cast<long long>(std::llround(m2mm(p.x))),
            static_cast<long long>(std::llround(m2mm(p.y)))};
}

class MinMax
{
public:
    void add(const IntPoint& p)
    {
        if (!m_any)
        {
            m_min = m_max = p;
            m_any = true;
            return;
        }
        m_min = {std::min(m_min.x, p.x), std::min(m_min.y, p.y)};
        m_max = {std::max(m_max.x, p.x), std::max(m_max.y, p.y)};
    }
    bool any() const { return m_any; }
    std::string minText() const { return std::to_string(m_min.x) + " " + std::to_string(m_min.y); }
    std::string maxText() const { return std::to_string(m_max.x) + " " + std::to_string(m_max.y); }

private:
    bool m_any{false};
    IntPoint m_min{0, 0}, m_max{0, 0};
};
}  // namespace

std::string ariaMapText(const World& w, const AriaWriteParams& params)
{
    std::vector<std::pair<IntPoint, IntPoint>> lines;
    std::vector<IntPoint> points;
    std::vector<std::string> cairns;
    bool boxes = false;

    auto edges = [&](const Polygon& poly, bool forbidden, const std::string& name)
    {
        for (std::size_t i = 0; i < poly.size(); ++i)
        {
            const auto& a = poly[i];
            const auto& b = poly[(i + 1) % poly.size()];
            if (forbidden)
            {
                cairns.push_back(cairn("ForbiddenLine", {0, 0, 0}, name, FromTo{a, b, 0}));
            }
            else
            {
                lines.emplace_back(intMm(a), intMm(b));
            }
        }
    };
    if (w.outline)
    {
        edges(w.outline->worldPolygon(), false, "");
    }
    for (const auto& o : w.objects)
    {
        const auto fromTo = fromToOf(o);
        if (o.forbidden && fromTo)
        {
            cairns.push_back(cairn("ForbiddenArea", {0, 0, fromTo->phi}, o.name, fromTo));
        }
        else if (o.code == ObjectCode::Movable && fromTo)
        {
            cairns.push_back(cairn(kSimBoxObstacle, {0, 0, fromTo->phi}, o.name, fromTo));
            boxes = true;
        }
        else
        {
            edges(o.worldPolygon(), o.forbidden, o.name);
        }
    }
    for (const auto& sg : w.segments)
    {
        if (sg.forbidden)
        {
            cairns.push_back(cairn("ForbiddenLine", {0, 0, 0}, "", FromTo{sg.a, sg.b, 0}));
        }
        else
        {
            lines.emplace_back(intMm(sg.a), intMm(sg.b));
        }
    }
    for (const auto& p : w.points)
    {
        points.push_back(intMm(p));
    }
    double resolutionMm = 100;  // ARIA's usual value for a map of lines
    if (w.raster)
    {
        // One point per occupied cell, at its centre: the grid's own resolution.
        const auto& g = *w.raster;
        resolutionMm = std::max(1.0, std::round(m2mm(g.getResolution())));
        for (unsigned cy = 0; cy < g.getSizeY(); ++cy)
        {
            for (unsigned cx = 0; cx < g.getSizeX(); ++cx)
            {
                if (g.getCell(static_cast<int>(cx), static_cast<int>(cy)) < params.occupied_below)
                {
                    points.push_back(intMm({g.idx2x(cx), g.idx2y(cy)}));
                }
            }
        }
    }
    if (w.start)
    {
        cairns.insert(cairns.begin(), cairn("RobotHome", *w.start, "Home"));
    }
    for (const auto& g : w.goals)
    {
        cairns.push_back(cairn(g.has_heading ? "GoalWithHeading" : "Goal", g.pose, g.name));
    }

    MinMax pointBounds, lineBounds;
    for (const auto& p : points)
    {
        pointBounds.add(p);
    }
    for (const auto& [a, b] : lines)
    {
        lineBounds.add(a);
        lineBounds.add(b);
    }
    std::ostringstream s;
    s << "2D-Map\n";
    if (pointBounds.any())
    {
        s << "MinPos: " << pointBounds.minText() << "\nMaxPos: " << pointBounds.maxText() << "\n";
    }
    s << "NumPoints: " << points.size() << "\nPointsAreSorted: false\n"
      << "Resolution: " << core::formatNumber(resolutionMm, 0) << "\n";
    if (lineBounds.any())
    {
        s << "LineMinPos: " << lineBounds.minText() << "\nLineMaxPos: " << lineBounds.maxText()
          << "\n";
    }
    s << "NumLines: " << lines.size() << "\nLinesAreSorted: false\n";
    if (boxes)
    {
        // MobileSim makes a box of every cairn of a SectorType with Sim.Obstacle=yes; it reads
        // that attribute only when it comes last.
        s << "MapInfo: SectorType \"Name=" << kSimBoxObstacle
          << "\" \"Label=BoxObstacle\" \"Desc=Box obstacle for the simulator\" \"Shape=Plain\" "
             "\"Sim.Obstacle=yes\"\n";
    }
    for (const auto& c : cairns)
    {
        s << c << "\n";
    }
    s << "LINES\n";
    for (const auto& [a, b] : lines)
    {
        s << a.x << " " << a.y << " " << b.x << " " << b.y << "\n";
    }
    s << "DATA\n";
    for (const auto& p : points)
    {
        s << p.x << " " << p.y << "\n";
    }
    return s.str();
}

void writeAriaMap(const World& w, const std::string& path, const AriaWriteParams& params)
{
    core::writeFile(path, ariaMapText(w, params));
}

bool isAriaRectangle(const MapObject& o)
{
    return fromToOf(o).has_value();
}

}  // namespace marco::map
