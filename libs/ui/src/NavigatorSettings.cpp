// SPDX-License-Identifier: BSD-3-Clause
#include <marco/behaviour/Behaviour.h>
#include <marco/camera/CameraParams.h>
#include <marco/core/IniFile.h>
#include <marco/core/TextParse.h>
#include <marco/ui/NavigatorSettings.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace marco::ui
{
namespace
{
const char* const kMission = "mission";
const char* const kWindow = "window";
const char* const kControl = "direct_control";

/** [mission] key as text, or fallback. */
std::string text(const mrpt::config::CConfigFileBase& cfg, const char* key,
                 const std::string& fallback)
{
    return std::string(core::trim(cfg.read_string(kMission, key, fallback)));
}
}  // namespace

void WindowSettings::validate() const
{
    core::checkRanges(*this);
    core::requireParam(isToggleKey(toggle_key), "toggle_key",
                       "'" + toggle_key + "' is not Tab, Space, F1 to F12 or a letter");
}

bool isToggleKey(const std::string& name)
{
    if (name == "Tab" || name == "Space")
    {
        return true;
    }
    if (name.size() == 1)
    {
        return std::isalpha(static_cast<unsigned char>(name[0])) != 0;
    }
    if (name.size() >= 2 && name.size() <= 3 && name[0] == 'F')
    {
        const auto n = core::parseInt(std::string_view(name).substr(1));
        return n && *n >= 1 && *n <= 12;
    }
    return false;
}

void NavigatorSettings::validate() const
{
    window.validate();
    control.validate();
    planner.validate();
    localization.validate();
    camera::validateFps(connection.camera_fps);
}

NavigatorSettings NavigatorSettings::load(const std::string& path)
{
    const core::IniFile ini(path);
    const auto& cfg = ini.cfg();
    NavigatorSettings s;
    const auto fail = [&](const char* section, const char* key, const std::string& why)
    {
        throw core::InputError(path, core::findIniLine(path, section, key),
                               std::string("[") + section + "] " + key + ": " + why);
    };
    s.map = text(cfg, "map", "");
    if (!s.map.empty() && std::filesystem::path(s.map).is_relative())
    {
        // relative to the file, as missions read it
        s.map = (std::filesystem::path(path).parent_path() / s.map).lexically_normal().string();
    }
    s.connection.robot = text(cfg, "robot", s.connection.robot);
    s.connection.ptu = text(cfg, "ptu", "");
    s.connection.camera = text(cfg, "camera", "");
    const std::string fps = std::string(core::trim(cfg.read_string("camera", "fps", "")));
    if (!fps.empty())
    {
        const auto v = core::parseDouble(fps);
        if (!v || *v < 5 || *v > 60)
        {
            fail("camera", "fps", core::quoteForMessage(fps) + " is not 5 to 60 frames a second");
        }
        s.connection.camera_fps = *v;
    }
    std::string list = text(cfg, "behaviours", "");
    std::replace(list.begin(), list.end(), ',', ' ');
    for (const auto token : core::splitWhitespace(list))
    {
        const std::string name(token);
        try
        {
            (void)behaviour::makeBehaviour(name);
        }
        catch (const std::invalid_argument& e)
        {
            fail(kMission, "behaviours", e.what());
        }
        s.behaviours.push_back(name);
    }
    for (const auto& section : ini.sections())
    {
        if (section.rfind("behaviour.", 0) != 0)
        {
            continue;
        }
        const std::string name = section.substr(std::string("behaviour.").size());
        std::unique_ptr<behaviour::Behaviour> b;
        try
        {
            b = behaviour::makeBehaviour(name);
        }
        catch (const std::invalid_argument&)
        {
            continue;  // (follow_path's and the like: a mission's, not the window's)
        }
        std::vector<std::string> keys;
        cfg.getAllKeys(section, keys);
        for (const auto& key : keys)
        {
            if (key == "priority" || key == "timeout_ms")
            {
                continue;
            }
            const std::string value(core::trim(cfg.read_string(section, key, "")));
            const auto v = core::parseDouble(value);
            try
            {
                if (!v)
                {
                    throw std::invalid_argument(core::quoteForMessage(value) + " is not a number");
                }
                b->set(key, *v);  // (throws naming the range)
            }
            catch (const std::invalid_argument& e)
            {
                throw core::InputError(path, core::findIniLine(path, section, key),
                                       "[" + section + "] " + e.what());
            }
            s.behaviour_parameters[name][key] = *v;
        }
    }
    core::loadParams(s.window, cfg, kWindow, path);
    core::loadParams(s.control, cfg, kControl, path);
    core::loadParams(s.localization, cfg, "localization", path);
    s.planner.load(cfg, path);
    return s;
}

void NavigatorSettings::save(const std::string& path) const
{
    std::ostringstream out;
    out << "# MARCO Navigator's settings: a mission file `marco run` reads (add goals to run "
           "it).\n\n"
        << "[mission]\n"
        << "map = " << map << "\n"
        << "robot = " << connection.robot << "\n"
        << "ptu = " << connection.ptu << "\n"
        << "camera = " << connection.camera << "\n"
        << "behaviours = ";
    for (std::size_t i = 0; i < behaviours.size(); ++i)
    {
        out << (i ? ", " : "") << behaviours[i];
    }
    out << "\n\n[camera]\n# Frames a second, 5 to 60\nfps = "
        << core::formatNumber(connection.camera_fps) << "\n\n";
    for (const auto& [name, parameters] : behaviour_parameters)
    {
        out << "[behaviour." << name << "]\n";
        for (const auto& [key, value] : parameters)
        {
            out << key << " = " << core::formatNumber(value, 9) << "\n";
        }
        out << "\n";
    }
    out << core::paramsToIni(window, kWindow) << "\n"
        << core::paramsToIni(control, kControl) << "\n"
        << core::paramsToIni(localization, "localization") << "\n"
        << planner.toIni();
    try
    {
        const auto parent = std::filesystem::path(path).parent_path();
        if (!parent.empty())
        {
            std::filesystem::create_directories(parent);
        }
        core::writeFile(path, out.str());
    }
    catch (const std::exception& e)
    {
        throw std::runtime_error("'" + path + "': cannot write the settings: " + e.what());
    }
}

std::string rememberedSettingsPath()
{
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    std::filesystem::path base;
    if (xdg && *xdg)
    {
        base = xdg;
    }
    else
    {
        const char* home = std::getenv("HOME");
        base = std::filesystem::path(home && *home ? home : ".") / ".config";
    }
    return (base / "marco" / "navigator.ini").string();
}

}  // namespace marco::ui
