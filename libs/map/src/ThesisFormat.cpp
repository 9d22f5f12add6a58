// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/core/Units.h>
#include <marco/map/Geometry.h>
#include <marco/map/Limits.h>
#include <marco/map/ThesisFormat.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace marco::map
{
using core::InputError;
using core::quoteForMessage;
using core::TextLine;

namespace
{
/** Coordinates beyond 100 km are certainly a typo (and would make an absurd raster). */
constexpr double kMaxCoordinateMm = 1e8;

double parseCoordinate(std::string_view token, const std::string& what, const std::string& path,
                       int line)
{
    const auto v = core::parseDouble(token);
    if (!v)
    {
        throw InputError(path, line, what + " " + quoteForMessage(token) + " is not a number");
    }
    if (std::abs(*v) > kMaxCoordinateMm)
    {
        throw InputError(path, line,
                         what + " " + quoteForMessage(token) +
                             " is out of range (more than 100 km from the origin)");
    }
    return *v;
}

mrpt::math::TPoint2D parsePoint(std::string_view text, const std::string& path, int line)
{
    const std::string hint = "write points as (x,y) in millimetres, one per line";
    if (text.size() < 2 || text.front() != '(' || text.back() != ')')
    {
        throw InputError(path, line, "malformed point " + quoteForMessage(text) + ": " + hint);
    }
    const std::string_view inner = text.substr(1, text.size() - 2);
    const auto comma = inner.find(',');
    if (comma == std::string_view::npos || inner.find(',', comma + 1) != std::string_view::npos)
    {
        throw InputError(path, line, "malformed point " + quoteForMessage(text) + ": " + hint);
    }
    const auto xs = core::trim(inner.substr(0, comma));
    const auto ys = core::trim(inner.substr(comma + 1));
    const double x = parseCoordinate(xs, "point x", path, line);
    const double y = parseCoordinate(ys, "point y", path, line);
    return {mm2m(x), mm2m(y)};
}

std::optional<ObjectCode> codeFromNumber(std::int64_t n)
{
    switch (n)
    {
        case 1:
            return ObjectCode::Outline;
        case 2:
            return ObjectCode::Fixed;
        case 3:
            return ObjectCode::Movable;
        default:
            return std::nullopt;
    }
}

bool allDigits(std::string_view s)
{
    if (s.empty())
    {
        return false;
    }
    for (const char c : s)
    {
        if (c < '0' || c > '9')
        {
            return false;
        }
    }
    return true;
}

/** File-name-safe stem for an object name. */
std::string safeStem(std::string s)
{
    for (char& c : s)
    {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
        if (!ok)
        {
            c = '_';
        }
    }
    while (s.size() > 4 && s.compare(s.size() - 4, 4, ".dat") == 0)
    {
        s.resize(s.size() - 4);
    }
    if (s.empty() || s.front() == '.')
    {
        s = "object" + s;
    }
    return s;
}

/** Why a name written in a world file is not a plain object name (a file name inside the
 *  objects folder), or nullopt when it is one. Only the name itself is quoted. */
std::optional<std::string> objectNameProblem(std::string_view name)
{
    if (name.find('/') != std::string_view::npos || name.find('\\') != std::string_view::npos)
    {
        return "it holds a path separator";
    }
    if (name.front() == '.')
    {
        return "it starts with a dot";
    }
    for (const char c : name)
    {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        {
            return "it holds a control character";
        }
    }
    return std::nullopt;
}

}  // namespace

ObjectResolver objectFolderResolver(const std::string& world_path)
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(world_path).parent_path();
    return [dir](const std::string& name,
                 std::vector<std::string>& looked_for) -> std::optional<ObjectFile>
    {
        if (name.empty() || objectNameProblem(name))
        {
            return std::nullopt;  // never a path outside the objects folders
        }
        for (const char* folder : {"objects", "Objetos", "objetos"})
        {
            const fs::path candidate = dir / folder / (name + ".dat");
            std::error_code ec;
            if (fs::is_regular_file(candidate, ec))
            {
                return ObjectFile{candidate.string(),
                                  core::readFile(candidate.string(), true, kMaxObjectFileBytes)};
            }
            looked_for.push_back(candidate.string());
        }
        return std::nullopt;
    };
}

MapObject parseThesisObject(std::string_view text, const std::string& path,
                            core::Diagnostics& warnings)
{
    const std::vector<TextLine> lines = core::contentLines(text, '#');
    if (lines.empty())
    {
        throw InputError(path, 0,
                         "the file is empty: an object file holds its name, its code (001, 002 or "
                         "003), the number of points and the points");
    }
    MapObject o;
    o.name = std::string(lines[0].text);

    if (lines.size() < 2)
    {
        throw InputError(path, lines[0].number,
                         "the object code (001, 002 or 003) is missing after the name");
    }
    const TextLine& codeLine = lines[1];
    if (!allDigits(codeLine.text))
    {
        throw InputError(path, codeLine.number,
                         "the second line must be the object code (001 room outline, 002 fixed "
                         "object, 003 movable object), found " +
                             quoteForMessage(codeLine.text));
    }
    const auto codeNumber = core::parseInt(codeLine.text);
    const auto code = codeNumber ? codeFromNumber(*codeNumber) : std::nullopt;
    if (!code)
    {
        throw InputError(path, codeLine.number,
                         "unknown object code " + quoteForMessage(codeLine.text) +
                             ": the known codes are 001 (room outline), 002 (fixed object) and "
                             "003 (movable object)");
    }
    o.code = *code;

    if (lines.size() < 3)
    {
        throw InputError(path, codeLine.number, "the number of points is missing after the code");
    }
    const TextLine& countLine = lines[2];
    const auto count = core::parseInt(countLine.text);
    if (!allDigits(countLine.text) || !count)
    {
        throw InputError(path, countLine.number,
                         "the third line must be the number of points, found " +
                             quoteForMessage(countLine.text));
    }
    if (*count < 3)
    {
        throw InputError(path, countLine.number,
                         "an object needs at least 3 points to enclose an area; this one says " +
                             std::to_string(*count));
    }
    if (static_cast<std::uint64_t>(*count) > kMaxPointsPerObject)
    {
        throw InputError(path, countLine.number,
                         "an object may have at most " + std::to_string(kMaxPointsPerObject) +
                             " points; this one says " + std::to_string(*count) +
                             " (simplify its outline)");
    }
    const std::size_t listed = lines.size() - 3;
    if (listed < static_cast<std::uint64_t>(*count))
    {
        const int where = lines.back().number;
        throw InputError(path, where,
                         "the object says it has " + std::to_string(*count) + " points but lists " +
                             std::to_string(listed));
    }
    if (listed > static_cast<std::uint64_t>(*count))
    {
        const TextLine& extra = lines[3 + static_cast<std::size_t>(*count)];
        throw InputError(path, extra.number,
                         "unexpected line " + quoteForMessage(extra.text) + " after the " +
                             std::to_string(*count) +
                             " points the object announces (is the point count on line " +
                             std::to_string(countLine.number) + " right?)");
    }
    o.shape.reserve(static_cast<std::size_t>(*count));
    for (std::size_t i = 3; i < lines.size(); ++i)
    {
        o.shape.push_back(parsePoint(lines[i].text, path, lines[i].number));
    }

    const std::string what = o.code == ObjectCode::Outline ? "the room outline" : "the object";
    if (selfIntersects(o.shape))
    {
        warnings.push_back(core::makeWarning(
            path, countLine.number,
            what + " '" + o.name +
                "' crosses itself: list its points in the order they are joined"));
    }
    else if (std::abs(signedArea(o.shape)) < 1e-12)
    {
        warnings.push_back(
            core::makeWarning(path, countLine.number, what + " '" + o.name + "' encloses no area"));
    }
    return o;
}

World parseThesisWorld(std::string_view text, const std::string& path,
                       const ObjectResolver& resolver, core::Diagnostics& warnings)
{
    const std::vector<TextLine> lines = core::contentLines(text, '#');
    if (lines.empty())
    {
        throw InputError(path, 0,
                         "the file is empty: a world file starts with the number of objects and "
                         "ends with the robot start pose");
    }
    const TextLine& countLine = lines[0];
    const auto count = core::parseInt(countLine.text);
    if (!count)
    {
        throw InputError(path, countLine.number,
                         "the first line must be the number of objects, found " +
                             quoteForMessage(countLine.text));
    }
    if (*count < 0)
    {
        throw InputError(path, countLine.number, "the number of objects cannot be negative");
    }
    if (static_cast<std::uint64_t>(*count) > kMaxObjectsPerWorld + 1)
    {
        throw InputError(path, countLine.number,
                         "a world may place at most " + std::to_string(kMaxObjectsPerWorld) +
                             " objects and its outline; this one says " + std::to_string(*count));
    }
    if (lines.size() < 2)
    {
        throw InputError(path, countLine.number,
                         "the robot start pose 'x y heading' (mm, mm, degrees) is missing at the "
                         "end of the file");
    }

    // The last line is the start pose; everything between are object references.
    const TextLine& poseLine = lines.back();
    const auto poseTokens = core::splitWhitespace(poseLine.text);
    const bool looksLikeReference = poseTokens.size() == 4 && !core::parseDouble(poseTokens[0]);
    if (poseTokens.size() != 3)
    {
        std::string message =
            "the last line must be the robot start pose 'x y heading' (mm, mm, degrees), found " +
            quoteForMessage(poseLine.text);
        if (looksLikeReference || poseTokens.size() == 1)
        {
            message += ": the start pose seems to be missing";
        }
        throw InputError(path, poseLine.number, message);
    }
    const double sx = parseCoordinate(poseTokens[0], "start x", path, poseLine.number);
    const double sy = parseCoordinate(poseTokens[1], "start y", path, poseLine.number);
    const double sh = parseCoordinate(poseTokens[2], "start heading", path, poseLine.number);

    const std::size_t listed = lines.size() - 2;
    if (listed != static_cast<std::uint64_t>(*count))
    {
        std::string message = "the first line says " + std::to_string(*count) +
                              " objects but the file lists " + std::to_string(listed);
        if (listed > 0)
        {
            message += " (lines " + std::to_string(lines[1].number) + " to " +
                       std::to_string(lines[lines.size() - 2].number) + ")";
        }
        message += " before the start pose";
        throw InputError(path, countLine.number, message);
    }

    World w;
    w.format = MapFormat::Thesis;
    w.source = path;
    w.start = mrpt::math::TPose2D(mm2m(sx), mm2m(sy), DEG2RAD(sh));

    std::map<std::string, MapObject> cache;  // by object file path
    int outlineLine = 0;
    for (std::size_t i = 1; i + 1 < lines.size(); ++i)
    {
        const TextLine& ref = lines[i];
        const auto tokens = core::splitWhitespace(ref.text);
        if (tokens.size() != 1 && tokens.size() != 4)
        {
            throw InputError(path, ref.number,
                             "malformed object reference " + quoteForMessage(ref.text) +
                                 ": write 'name x y heading' (mm, mm, degrees), or just 'name' "
                                 "for the room outline");
        }
        const std::string name(tokens[0]);
        if (const auto problem = objectNameProblem(name))
        {
            throw InputError(path, ref.number,
                             "object name " + quoteForMessage(name) + " is not a plain name (" +
                                 *problem +
                                 "): objects are files in the objects folder next to the world "
                                 "file, named without folder or extension");
        }
        std::optional<mrpt::math::TPose2D> pose;
        if (tokens.size() == 4)
        {
            const double x = parseCoordinate(tokens[1], "x", path, ref.number);
            const double y = parseCoordinate(tokens[2], "y", path, ref.number);
            const double h = parseCoordinate(tokens[3], "heading", path, ref.number);
            pose = mrpt::math::TPose2D(mm2m(x), mm2m(y), DEG2RAD(h));
        }

        // Problems inside an object file name that file and line, and where it was used.
        auto noteReference = [&](const InputError& e)
        {
            core::Diagnostic d = e.diagnostic();
            d.message += " (object used at " + path + ":" + std::to_string(ref.number) + ")";
            return InputError(d);
        };
        std::vector<std::string> lookedFor;
        std::optional<ObjectFile> file;
        try
        {
            file = resolver(name, lookedFor);
        }
        catch (const InputError& e)
        {
            throw noteReference(e);
        }
        if (!file)
        {
            std::string message = "object '" + name + "' not found";
            if (!lookedFor.empty())
            {
                message += " (looked for ";
                for (std::size_t k = 0; k < lookedFor.size(); ++k)
                {
                    message += (k ? ", " : "") + lookedFor[k];
                }
                message += ")";
            }
            if (name.size() > 4 && name.compare(name.size() - 4, 4, ".dat") == 0)
            {
                message += "; names are written without the extension: '" + name +
                           "' makes the navigator look for '" + name + ".dat'; write '" +
                           name.substr(0, name.size() - 4) + "'";
            }
            throw InputError(path, ref.number, message);
        }
        auto cached = cache.find(file->path);
        if (cached == cache.end())
        {
            try
            {
                cached =
                    cache.emplace(file->path, parseThesisObject(file->text, file->path, warnings))
                        .first;
            }
            catch (const InputError& e)
            {
                throw noteReference(e);
            }
        }
        MapObject o = cached->second;
        o.reference = name;
        if (o.code == ObjectCode::Outline)
        {
            if (pose)
            {
                throw InputError(path, ref.number,
                                 "'" + name +
                                     "' is a room outline (code 001): it takes no pose, "
                                     "its points are absolute; write just '" +
                                     name + "'");
            }
            if (w.outline)
            {
                throw InputError(path, ref.number,
                                 "a second room outline '" + name +
                                     "': a world has only one (the first is on line " +
                                     std::to_string(outlineLine) + ")");
            }
            outlineLine = ref.number;
            w.outline = std::move(o);
            continue;
        }
        if (!pose)
        {
            throw InputError(path, ref.number,
                             "object '" + name + "' (" + codeText(o.code) + ", " +
                                 codeDescription(o.code) + ") needs a pose: write '" + name +
                                 " x y heading'; only the room outline (001) goes without one");
        }
        o.pose = *pose;
        if (w.objects.size() == kMaxObjectsPerWorld)
        {
            throw InputError(path, ref.number,
                             "a world may place at most " + std::to_string(kMaxObjectsPerWorld) +
                                 " objects besides its outline");
        }
        w.objects.push_back(std::move(o));
    }
    return w;
}

std::string thesisObjectText(const MapObject& o)
{
    std::ostringstream s;
    s << (o.name.empty() ? "object" : o.name) << "\n"
      << codeText(o.code) << "\n"
      << o.shape.size() << "\n";
    for (const auto& p : o.shape)
    {
        s << "(" << core::formatNumber(m2mm(p.x), 4) << "," << core::formatNumber(m2mm(p.y), 4)
          << ")\n";
    }
    return s.str();
}

ThesisFiles thesisFiles(const World& world)
{
    if (world.raster || !world.segments.empty() || !world.points.empty())
    {
        std::string what;
        if (world.raster)
        {
            what = "an occupancy grid";
        }
        else
        {
            what = std::to_string(world.segments.size()) + " lines and " +
                   std::to_string(world.points.size()) + " points";
        }
        throw std::invalid_argument(
            "the thesis format holds only polygon objects, and this map has " + what +
            ": convert it to .gridmap.gz, .yaml or .png instead");
    }

    ThesisFiles files;
    // One file per distinct object text; a name used by different shapes gets _2, _3, ...
    // Hashed, so that a world of many objects is written in linear time.
    std::unordered_map<std::string, std::string> stemOfText;  // base + '\n' + text -> stem
    std::unordered_set<std::string> taken;
    std::unordered_map<std::string, int> nextSuffix;  // per base
    auto stemFor = [&](const MapObject& o) -> std::string
    {
        const std::string base = safeStem(o.reference.empty() ? o.name : o.reference);
        std::string text = thesisObjectText(o);
        const auto known = stemOfText.find(base + '\n' + text);
        if (known != stemOfText.end())
        {
            return known->second;
        }
        std::string stem = base;
        for (int& k = nextSuffix.try_emplace(base, 2).first->second; taken.count(stem); ++k)
        {
            stem = base + "_" + std::to_string(k);
        }
        taken.insert(stem);
        stemOfText.emplace(base + '\n' + text, stem);
        files.objects.emplace_back(stem, std::move(text));
        return stem;
    };

    std::ostringstream s;
    s << "# World file (thesis format): millimetres and degrees.\n"
      << "# Objects are in objects/<name>.dat next to this file.\n";
    s << (world.objects.size() + (world.outline ? 1 : 0)) << "\n";
    MapObject outline;  // written with its points absolute
    if (world.outline)
    {
        outline = *world.outline;
        outline.shape = outline.worldPolygon();  // outline points are absolute
        outline.pose = {0, 0, 0};
        s << stemFor(outline) << "\n";
    }
    for (const auto& o : world.objects)
    {
        s << stemFor(o) << " " << core::formatNumber(m2mm(o.pose.x), 4) << " "
          << core::formatNumber(m2mm(o.pose.y), 4) << " "
          << core::formatNumber(RAD2DEG(o.pose.phi), 6) << "\n";
    }
    const mrpt::math::TPose2D start = world.start.value_or(mrpt::math::TPose2D(0, 0, 0));
    s << "# robot start pose: x y heading\n"
      << core::formatNumber(m2mm(start.x), 4) << " " << core::formatNumber(m2mm(start.y), 4) << " "
      << core::formatNumber(RAD2DEG(start.phi), 6) << "\n";
    files.world_text = s.str();
    return files;
}

void writeThesisWorld(const World& world, const std::string& world_path)
{
    namespace fs = std::filesystem;
    const ThesisFiles files = thesisFiles(world);
    const fs::path dir = fs::path(world_path).parent_path() / "objects";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
    {
        throw std::runtime_error(dir.string() +
                                 ": cannot create the objects folder: " + ec.message());
    }
    for (const auto& [stem, text] : files.objects)
    {
        core::writeFile((dir / (stem + ".dat")).string(), text);
    }
    core::writeFile(world_path, files.world_text);
}

}  // namespace marco::map
