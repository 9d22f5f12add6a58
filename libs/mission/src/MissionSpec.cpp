// SPDX-License-Identifier: BSD-3-Clause
#include <marco/behaviour/Behaviour.h>
#include <marco/camera/SourceAddress.h>
#include <marco/connect/HeadAddress.h>
#include <marco/core/IniFile.h>
#include <marco/core/Params.h>
#include <marco/core/Paths.h>
#include <marco/core/TextParse.h>
#include <marco/map/GridFiles.h>
#include <marco/map/MapLoader.h>
#include <marco/mission/Mission.h>
#include <marco/mission/MissionSpec.h>
#include <mrpt/core/bits_math.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace marco::mission
{
namespace fs = std::filesystem;

const std::vector<std::string>& followerNames()
{
    static const std::vector<std::string> names{"pure_pursuit", "control_points", "reactive"};
    return names;
}

std::string followerChoices()
{
    const auto& names = followerNames();
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i)
    {
        out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    }
    return out;
}

namespace
{
const std::vector<std::string> kMissionKeys{"map",
                                            "robot",
                                            "ptu",
                                            "camera",
                                            "start",
                                            "goals",
                                            "activity",
                                            "behaviours",
                                            "follower",
                                            "speed_mmps",
                                            "seed",
                                            "report",
                                            "image",
                                            "rawlog",
                                            "built_map",
                                            "time_limit_s",
                                            "cycle_ms",
                                            "activity_instruction_limit",
                                            "activity_memory_mb"};
const std::vector<std::string> kOtherSections{"planner", "robot", "roadmap", "search", "smoothing",
                                              "raster", "follow", "reactive", "navigator", "sim",
                                              "camera", "localization", "mapping",
                                              // the navigator window's own (marco::ui)
                                              "window", "direct_control"};

/** [camera]: the camera's image parameters, and what the mission adds to them. */
struct CameraSection
{
    camera::CameraParams camera;
    std::string head_config;
    bool segmented{false};

    template <class Self, class V>
    static void forEachField(Self& s, V& v)
    {
        camera::CameraParams::forEachField(s.camera, v);
        v("head_config", s.head_config,
          "A head.ini whose [head], [camera] and [sim_camera] are read first");
        v("segmented", s.segmented, "Segment every frame (true or false)");
    }
    void validate() const { camera.validate(); }
};

class Reader
{
public:
    Reader(std::string path, const mrpt::config::CConfigFileBase& cfg)
        : m_path(std::move(path)), m_cfg(cfg)
    {
    }

    [[noreturn]] void fail(const std::string& section, const std::string& key,
                           const std::string& message) const
    {
        throw core::InputError(m_path, core::findIniLine(m_path, section, key),
                               "[" + section + "] " + key + ": " + message);
    }
    std::string text(const std::string& section, const std::string& key) const
    {
        return std::string(core::trim(m_cfg.read_string(section, key, "")));
    }
    bool has(const std::string& section, const std::string& key) const
    {
        return m_cfg.keyExists(section, key);
    }
    double number(const std::string& section, const std::string& key, double fallback, double lo,
                  double hi) const
    {
        if (!has(section, key))
        {
            return fallback;
        }
        const auto v = core::parseDouble(text(section, key));
        if (!v)
        {
            fail(section, key, core::quoteForMessage(text(section, key)) + " is not a number");
        }
        if (!(*v >= lo && *v <= hi))
        {
            fail(section, key,
                 core::formatNumber(*v) + " is outside " + core::formatNumber(lo) + " to " +
                     core::formatNumber(hi));
        }
        return *v;
    }
    /** Numbers separated by blanks (or commas). */
    std::vector<double> numbers(const std::string& section, const std::string& key,
                                const std::string& part) const
    {
        std::string t(part);
        std::replace(t.begin(), t.end(), ',', ' ');
        std::vector<double> out;
        for (const auto token : core::splitWhitespace(t))
        {
            const auto v = core::parseDouble(token);
            if (!v)
            {
                fail(section, key, core::quoteForMessage(token) + " is not a number");
            }
            out.push_back(*v);
        }
        return out;
    }
    /** An input file: next to the mission file first, then the working directory. */
    std::string input(const std::string& section, const std::string& key,
                      const std::string& value) const
    {
        const fs::path p(value);
        const fs::path beside = fs::path(m_path).parent_path() / p;
        std::string found = p.is_absolute()      ? (fs::exists(p) ? value : std::string{})
                            : fs::exists(beside) ? beside.lexically_normal().string()
                            : fs::exists(p)      ? value
                                                 : std::string{};
        if (found.empty())
        {
            fail(section, key,
                 "'" + value + "' does not exist" +
                     (p.is_absolute()
                          ? ""
                          : " (looked next to the mission file and in the working directory)"));
        }
        if (fs::is_directory(found))
        {
            fail(section, key, "'" + value + "' is a folder: give a file");
        }
        return found;
    }
    template <class P>
    void params(P& p, const std::string& section, core::Diagnostics& warnings) const
    {
        const auto w = core::loadParams(p, m_cfg, section, m_path);
        warnings.insert(warnings.end(), w.begin(), w.end());
    }
    const mrpt::config::CConfigFileBase& cfg() const { return m_cfg; }
    const std::string& path() const { return m_path; }

private:
    std::string m_path;
    const mrpt::config::CConfigFileBase& m_cfg;
};

void loadBehaviourSection(const Reader& in, const std::string& section, MissionSpec& m)
{
    const std::string name = section.substr(std::string("behaviour.").size());
    std::unique_ptr<behaviour::Behaviour> b;
    if (name != "follow_path")
    {
        try
        {
            b = behaviour::makeBehaviour(name);
        }
        catch (const std::invalid_argument& e)
        {
            throw core::InputError(in.path(), core::findIniLine(in.path(), section, ""),
                                   "[" + section + "] " + e.what());
        }
    }
    BehaviourSetting s;
    std::vector<std::string> keys;
    in.cfg().getAllKeys(section, keys);
    for (const auto& key : keys)
    {
        if (key == "priority")
        {
            s.priority = static_cast<int>(in.number(section, key, 0, 0, 9));
            if (*s.priority != in.number(section, key, 0, 0, 9))
            {
                in.fail(section, key, "a whole number, 0 (highest) to 9");
            }
        }
        else if (key == "timeout_ms" && !b)
        {
            in.fail(section, key, "follow_path runs until its path ends: it takes no timeout");
        }
        else if (key == "timeout_ms")
        {
            s.timeout = core::file_unit::ms.toSI(in.number(section, key, 0, 0, 1e9));
        }
        else
        {
            // the key is checked before its value: "sensitivty = high" is a misspelt key
            std::vector<std::string> known{"priority"};
            if (b)
            {
                known.push_back("timeout_ms");
                for (const auto& p : b->parameters())
                {
                    known.push_back(p.name);
                }
            }
            else
            {
                known.push_back("speed_mmps");
            }
            if (std::find(known.begin(), known.end(), key) == known.end())
            {
                throw core::InputError(in.path(), core::findIniLine(in.path(), section, key),
                                       core::unknownKeyMessage(section, key, known));
            }
            const double v = in.number(section, key, 0, -1e12, 1e12);
            try
            {
                if (b)
                {
                    b->set(key, v);  // the behaviour's own range check, naming the range
                }
                else if (key != "speed_mmps" || v < 1 || v > 1200)
                {
                    throw core::ParamError(
                        key, key == "speed_mmps"
                                 ? core::formatNumber(v) + " is outside 1 to 1200 mm/s"
                                 : "follow_path has no such parameter (it has speed_mmps)");
                }
            }
            catch (const core::ParamError& e)
            {
                in.fail(section, key, e.message());
            }
            s.parameters.emplace_back(key, v);
        }
    }
    m.behaviour_settings[name] = s;
}
/** Goals are separated by '|' (and by ';' where it does not start a comment). */
constexpr const char* kGoalSeparators = "|;";

/** Goals are two numbers (x y or x, y). */
bool looksLikeGoal(std::string_view part)
{
    std::string blanks(core::trim(part));
    std::replace(blanks.begin(), blanks.end(), ',', ' ');
    const auto tokens = core::splitWhitespace(blanks);
    return tokens.size() == 2 && core::parseDouble(tokens[0]) && core::parseDouble(tokens[1]);
}

/** The end-of-line comment of [section] goals in the file, when it reads as more goals
 *  ("4000 2000 ; 6000 5000": the INI rules make " ; 6000 5000" a comment), else empty. */
std::string goalsInComment(const std::string& path, const std::string& section)
{
    const int line = core::findIniLine(path, section, "goals");
    if (line <= 0)
    {
        return {};
    }
    std::string raw;
    core::forEachContentLine(core::readFile(path), '\0',
                             [&](const core::TextLine& l)
                             {
                                 if (l.number == line)
                                 {
                                     raw = std::string(l.text);
                                 }
                                 return l.number < line;
                             });
    // where stripIniLineComments cuts: a ';' or '#' after a blank
    std::size_t cut = std::string::npos;
    for (std::size_t i = 1; i < raw.size() && cut == std::string::npos; ++i)
    {
        if ((raw[i] == ';' || raw[i] == '#') && (raw[i - 1] == ' ' || raw[i - 1] == '\t'))
        {
            cut = i;
        }
    }
    if (cut == std::string::npos || raw[cut] != ';')
    {
        return {};
    }
    const std::string comment(core::trim(std::string_view(raw).substr(cut)));
    std::string_view rest = std::string_view(comment).substr(1);
    // its first part (up to the next separator) reads as a goal
    const std::size_t end = std::min(rest.find_first_of(kGoalSeparators), rest.size());
    return looksLikeGoal(rest.substr(0, end)) ? comment : std::string{};
}

/** ptu =, camera = and [camera]. */
void loadHead(const Reader& in, MissionSpec& m, core::Diagnostics& warnings)
{
    const std::string S = "mission";
    if (in.has(S, "ptu") && !in.text(S, "ptu").empty())
    {
        m.ptu = in.text(S, "ptu");
        try
        {
            (void)connect::parseHeadAddress(m.ptu);
        }
        catch (const std::invalid_argument& e)
        {
            in.fail(S, "ptu", e.what());
        }
    }
    if (in.has(S, "camera") && !in.text(S, "camera").empty())
    {
        m.camera = in.text(S, "camera");
        // the file or folder inside an address is an input too
        for (const std::string prefix : {"file:", "dir:"})
        {
            const fs::path rest = m.camera.substr(std::min(m.camera.size(), prefix.size()));
            const fs::path beside = fs::path(in.path()).parent_path() / rest;
            if (m.camera.rfind(prefix, 0) == 0 && !rest.empty() && rest.is_relative() &&
                fs::exists(beside))
            {
                m.camera = prefix + beside.lexically_normal().string();
            }
        }
        try
        {
            (void)camera::parseSourceAddress(m.camera);
        }
        catch (const core::InputError& e)
        {
            const core::Diagnostic& d = e.diagnostic();
            in.fail(S, "camera", (d.file.empty() ? "" : "'" + d.file + "' ") + d.message);
        }
    }
    if (in.has("camera", "head_config") && !in.text("camera", "head_config").empty())
    {
        m.head_config = in.input("camera", "head_config", in.text("camera", "head_config"));
        m.head = camera::loadHeadConfig(m.head_config, &warnings, m.head);
    }
    CameraSection section;
    section.camera = m.head.camera;
    in.params(section, "camera", warnings);
    m.head.camera = section.camera;
    m.segmented = section.segmented;
}
}  // namespace

MissionSpec loadMission(const std::string& path, core::Diagnostics& warnings)
{
    const core::IniFile ini(path);  // duplicate keys refused
    const mrpt::config::CConfigFileBase& cfg = ini.cfg();
    const Reader in(path, cfg);
    MissionSpec m;
    m.source = path;
    const std::string S = "mission";
    const std::vector<std::string> sections = ini.sections();
    if (std::find(sections.begin(), sections.end(), S) == sections.end())
    {
        throw core::InputError(path, 0, "no [mission] section");
    }
    {
        // unknown sections warn, near misses ([mision], [behavior.stop]) are errors
        std::vector<std::string> known = kOtherSections;
        known.push_back(S);
        for (const auto& section : sections)
        {
            if (const auto dot = section.find('.'); dot != std::string::npos)
            {
                known.push_back("behaviour" + section.substr(dot));
            }
        }
        const auto w = ini.checkSections(known);
        warnings.insert(warnings.end(), w.begin(), w.end());
    }
    core::requireKnownKeys(cfg, S, kMissionKeys, path);

    if (!in.has(S, "map") || in.text(S, "map").empty())
    {
        throw core::InputError(path, 0, "[mission] map: missing (the map file to use)");
    }
    m.map = in.input(S, "map", in.text(S, "map"));

    if (in.has(S, "robot") && !in.text(S, "robot").empty())
    {
        m.robot = in.text(S, "robot");
        // the files inside an address are inputs too
        if (m.robot.rfind("sim:", 0) == 0 && m.robot.size() > 4)
        {
            m.robot = "sim:" + in.input(S, "robot", m.robot.substr(4));
        }
        else if (m.robot.rfind("rawlog:", 0) == 0 && m.robot.size() > 7)
        {
            m.robot = "rawlog:" + in.input(S, "robot", m.robot.substr(7));
        }
    }
    loadHead(in, m, warnings);
    if (in.has(S, "start") && !in.text(S, "start").empty())
    {
        const auto v = in.numbers(S, "start", in.text(S, "start"));
        if (v.size() != 3)
        {
            in.fail(S, "start",
                    "give x mm, y mm and heading deg (3 numbers), not " + std::to_string(v.size()));
        }
        m.start = mrpt::math::TPose2D(v[0] / 1000.0, v[1] / 1000.0, mrpt::DEG2RAD(v[2]));
    }
    if (in.has(S, "goals"))
    {
        const std::string all = in.text(S, "goals");
        if (const std::string lost = goalsInComment(path, S); !lost.empty())
        {
            std::string more(core::trim(std::string_view(lost).substr(1)));
            std::replace(more.begin(), more.end(), ';', '|');
            warnings.push_back(core::makeWarning(path, core::findIniLine(path, S, "goals"),
                                                 "[mission] goals: '" + lost +
                                                     "' follows a blank, so it is a comment and "
                                                     "its goals are ignored; separate goals "
                                                     "with '|' (goals = " +
                                                     std::string(core::trim(all)) + " | " + more +
                                                     ")"));
        }
        std::vector<std::pair<std::size_t, std::string>> named;  // goal index, a map goal's name
        std::size_t from = 0;
        while (from <= all.size())
        {
            const std::size_t to = std::min(all.find_first_of(kGoalSeparators, from), all.size());
            const std::string part(core::trim(std::string_view(all).substr(from, to - from)));
            from = to + 1;
            if (part.empty())
            {
                continue;
            }
            std::string blanks(part);
            std::replace(blanks.begin(), blanks.end(), ',', ' ');
            const auto tokens = core::splitWhitespace(blanks);
            if (std::any_of(tokens.begin(), tokens.end(),
                            [](auto t) { return !core::parseDouble(t); }))
            {
                named.emplace_back(m.goals.size(), part);  // not numbers: a goal of the map
                m.goals.emplace_back();
                continue;
            }
            const auto v = in.numbers(S, "goals", part);
            if (v.size() != 2)
            {
                in.fail(
                    S, "goals",
                    "each goal is x mm and y mm, goals separated by '|' ('" + part + "' is not)");
            }
            m.goals.emplace_back(v[0] / 1000.0, v[1] / 1000.0);
        }
        if (!named.empty())
        {
            core::Diagnostics mapWarnings;  // the run reports them when it loads the map
            map::World world;
            try
            {
                world = map::loadMapOrThrow(m.map, {}, mapWarnings);
            }
            catch (const core::InputError& e)
            {
                in.fail(
                    S, "goals",
                    "the goals' names cannot be looked up in the map: " + std::string(e.what()));
            }
            for (const auto& [index, name] : named)
            {
                const auto goal = map::findGoal(world, name);
                if (!goal)
                {
                    in.fail(S, "goals", map::unknownGoalMessage(world, name));
                }
                m.goals[index] = goal->pose.translation();
            }
        }
    }
    if (in.has(S, "activity") && !in.text(S, "activity").empty())
    {
        m.activity = in.input(S, "activity", in.text(S, "activity"));
    }
    auto& limits = m.activity_params;
    using activity::ActivityParams;
    const double instructions =
        in.number(S, "activity_instruction_limit", limits.instruction_limit,
                  ActivityParams::kMinInstructions, ActivityParams::kMaxInstructions);
    if (instructions != std::floor(instructions))
    {
        in.fail(S, "activity_instruction_limit", "a whole number");
    }
    limits.instruction_limit = static_cast<int>(instructions);
    limits.memory_limit_mb = in.number(S, "activity_memory_mb", limits.memory_limit_mb,
                                       ActivityParams::kMinMemoryMb, ActivityParams::kMaxMemoryMb);
    if (in.has(S, "behaviours"))
    {
        std::string t = in.text(S, "behaviours");
        std::replace(t.begin(), t.end(), ',', ' ');
        for (const auto token : core::splitWhitespace(t))
        {
            const std::string name(token);
            try
            {
                (void)behaviour::makeBehaviour(name);
            }
            catch (const std::invalid_argument& e)
            {
                in.fail(S, "behaviours", e.what());
            }
            if (std::find(m.behaviours.begin(), m.behaviours.end(), name) == m.behaviours.end())
            {
                m.behaviours.push_back(name);
            }
        }
    }
    if (in.has(S, "follower"))
    {
        m.follower = in.text(S, "follower");
        const auto& names = followerNames();
        if (std::find(names.begin(), names.end(), m.follower) == names.end())
        {
            in.fail(S, "follower", "'" + m.follower + "' is not " + followerChoices());
        }
    }
    m.time_limit_s = in.number(S, "time_limit_s", m.time_limit_s, 0.1, 86400);
    m.cycle_ms = in.number(S, "cycle_ms", m.cycle_ms, 10, 1000);
    const double seed = in.number(S, "seed", static_cast<double>(m.seed), 0, 1e15);
    if (seed != std::floor(seed))
    {
        in.fail(S, "seed", "a whole number");
    }
    m.seed = static_cast<std::uint64_t>(seed);
    m.report = in.text(S, "report");
    m.image = in.text(S, "image");
    m.rawlog = in.text(S, "rawlog");
    m.built_map = in.text(S, "built_map");

    // the other sections, with their own field lists and checks
    in.params(m.planner.planner, "planner", warnings);
    in.params(m.planner.robot, "robot", warnings);
    in.params(m.planner.roadmap, "roadmap", warnings);
    in.params(m.planner.search, "search", warnings);
    in.params(m.planner.smoothing, "smoothing", warnings);
    in.params(m.raster, "raster", warnings);
    in.params(m.follow, "follow", warnings);
    in.params(m.reactive, "reactive", warnings);
    in.params(m.navigator, "navigator", warnings);
    in.params(m.sim, "sim", warnings);
    in.params(m.localization, "localization", warnings);
    in.params(m.mapping, "mapping", warnings);
    if (m.mapping.enabled && m.mapping.poses == mapping::PoseSource::Localized &&
        !m.localization.enabled)
    {
        throw core::InputError(path, core::findIniLine(path, "mapping", "poses"),
                               "[mapping] poses: localized needs [localization] enabled = true");
    }
    if (m.mapping.enabled && m.built_map.empty())
    {
        if (m.report.empty())
        {
            throw core::InputError(path, core::findIniLine(path, "mapping", "enabled"),
                                   "[mapping] enabled: give [mission] built_map (or a report, "
                                   "to write the built map beside it)");
        }
        m.built_map = builtMapBeside(m.report);
    }
    m.speed_mmps =
        in.number(S, "speed_mmps", m2mm(m.follow.speed), 1, 1200);  // follow_path's range
    m.follow.speed = mm2m(m.speed_mmps);
    if (!in.has("sim", "seed"))
    {
        m.sim.seed = m.seed;
    }
    if (!in.has("roadmap", "seed"))
    {
        m.planner.roadmap.seed = m.seed;
    }
    for (const auto& section : sections)
    {
        if (section.rfind("behaviour.", 0) == 0)
        {
            loadBehaviourSection(in, section, m);
        }
    }
    return m;
}

namespace
{
std::string lowerExtension(const fs::path& p)
{
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

/** The files a mission reads, with what they are for messages. */
std::vector<std::pair<fs::path, std::string>> missionInputs(const MissionSpec& spec)
{
    std::vector<std::pair<fs::path, std::string>> in;
    const auto add = [&](const std::string& path, const std::string& what)
    {
        if (!path.empty())
        {
            in.emplace_back(core::canonicalPath(path), what);
        }
    };
    add(spec.source, "the mission file");
    for (const std::string& map :
         {spec.map, spec.robot.rfind("sim:", 0) == 0 ? spec.robot.substr(4) : std::string()})
    {
        add(map, "the map");
        const std::string ext = lowerExtension(map);
        if (ext == ".yaml" || ext == ".yml")  // a ROS map: its image
        {
            try
            {
                add(map::parseRosYaml(core::readFile(map), map).image_path, "the map's image");
            }
            catch (const std::exception&)  // the loader will say what is wrong with it
            {
            }
        }
    }
    if (spec.robot.rfind("rawlog:", 0) == 0)
    {
        add(spec.robot.substr(7), "the robot's rawlog");
    }
    add(spec.activity, "the activity");
    add(spec.head_config, "the head's configuration");
    for (const std::string prefix : {"file:", "dir:"})
    {
        if (spec.camera.rfind(prefix, 0) == 0)
        {
            add(spec.camera.substr(prefix.size()), "the camera's source");
        }
    }
    return in;
}
}  // namespace

void checkOutputs(const MissionSpec& spec)
{
    const auto fail = [&](const std::string& key, const std::string& message)
    {
        throw core::InputError(spec.source, core::findIniLine(spec.source, "mission", key),
                               "[mission] " + key + ": " + message);
    };
    if (!spec.image.empty())
    {
        const std::string ext = lowerExtension(spec.image);
        if (ext != ".png" && ext != ".tif" && ext != ".tiff")
        {
            fail("image", "'" + spec.image + "': give a .png or a .tiff name (both are written)");
        }
    }
    std::vector<std::pair<std::string, std::string>> outputs;  // key, path
    for (const auto& [key, path] : {std::pair{"report", spec.report},
                                    {"image", spec.image},
                                    {"rawlog", spec.rawlog},
                                    {"built_map", spec.built_map}})
    {
        if (!path.empty())
        {
            outputs.emplace_back(key, path);
        }
        if (key == std::string("built_map") && !path.empty())  // and its picture
        {
            outputs.emplace_back(key, builtMapPicture(path));
        }
        if (key == std::string("image") && !path.empty())  // written in both formats
        {
            fs::path other(path);
            other.replace_extension(lowerExtension(path) == ".png" ? ".tiff" : ".png");
            outputs.emplace_back(key, other.string());
        }
    }
    const auto inputs = missionInputs(spec);
    std::vector<fs::path> objectFolders;  // a thesis map's objects, in any of the folders it reads
    for (const char* folder : {"objects", "Objetos", "objetos"})
    {
        objectFolders.push_back(
            core::canonicalPath((fs::path(spec.map).parent_path() / folder).string()));
    }
    std::vector<std::pair<fs::path, std::string>> written;
    for (const auto& [key, path] : outputs)
    {
        const fs::path p(path);
        std::error_code ec;
        if (fs::is_directory(p, ec) || p.filename().empty() || p.filename() == "." ||
            p.filename() == "..")
        {
            fail(key, "'" + path + "' is a folder: give a file name");
        }
        const fs::path c = core::canonicalPath(path);
        for (const auto& [input, what] : inputs)
        {
            if (c == input)
            {
                fail(key, "'" + path + "' is " + what + ": writing it would destroy it");
            }
        }
        if (std::find(objectFolders.begin(), objectFolders.end(), c.parent_path()) !=
            objectFolders.end())
        {
            fail(key, "'" + path + "' is in the map's objects folder: write it elsewhere");
        }
        for (const auto& [other, otherKey] : written)
        {
            if (c == other)
            {
                fail(key,
                     "'" + path + "' is also the " + otherKey + ": give each output its own file");
            }
        }
        written.emplace_back(c, key);
    }
    for (const auto& [key, path] : outputs)
    {
        const fs::path p(path);
        std::error_code ec;
        if (p.has_parent_path() && !fs::is_directory(p.parent_path(), ec) &&
            !fs::create_directories(p.parent_path(), ec))
        {
            fail(key, "cannot make the folder '" + p.parent_path().string() + "'" +
                          (ec ? ": " + ec.message() : ""));
        }
    }
}

std::string offTheMap(const map::Raster& raster, const mrpt::math::TPoint2D& p)
{
    const auto& g = raster.grid;
    if (p.x >= g.getXMin() && p.x <= g.getXMax() && p.y >= g.getYMin() && p.y <= g.getYMax())
    {
        return {};
    }
    const auto mm = [](double m) { return core::formatNumber(m * 1000, 0); };
    return "(" + mm(p.x) + ", " + mm(p.y) + ") mm is off the map (x " + mm(g.getXMin()) + " to " +
           mm(g.getXMax()) + " mm, y " + mm(g.getYMin()) + " to " + mm(g.getYMax()) + " mm)";
}

}  // namespace marco::mission
