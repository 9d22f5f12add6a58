// SPDX-License-Identifier: BSD-3-Clause
// The navigator window's settings, in the INI files `marco run` reads: a mission file's
// [mission] map, robot, ptu, camera and behaviours, its [camera] fps and the planner's
// sections, with two sections of the window's own that missions accept and leave alone:
//   [window]          the view, the input device, the key that switches, the sonar readings
//   [direct_control]  the speeds the keys drive at and the control rates (config/control.ini)
// and the sonar localiser's [localization] (config/localize.ini), which missions read too.
// The last settings are remembered between runs in the user's configuration folder.
#pragma once

#include <marco/control/DirectControl.h>
#include <marco/core/Params.h>
#include <marco/localize/LocalizeParams.h>
#include <marco/planner/PlannerParams.h>

#include <map>
#include <string>
#include <vector>

namespace marco::ui
{
enum class ViewKind
{
    WorldCentred,
    RobotCentred
};
enum class InputDevice
{
    Keyboard,
    Joystick
};

/** [window] */
struct WindowSettings
{
    ViewKind view{ViewKind::WorldCentred};
    InputDevice input{InputDevice::Keyboard};
    int joystick{0};                //!< the joystick's number (/dev/input/jsN)
    std::string toggle_key{"Tab"};  //!< switches the keys between robot and pan-tilt
    int sonar_readings{1000};       //!< drawn at most, first in first out (LISTA_MAX)
    double refresh_hz{25};          //!< the window's redraws a second
    bool auto_connect_ptu{false};   //!< connect the pan-tilt with the robot

    template <class Self, class V>
    static void forEachField(Self& s, V& v)
    {
        using core::Range;
        v("view", s.view, "The map view: world_centred or robot_centred");
        v("input", s.input, "What drives: keyboard or joystick");
        v("joystick", s.joystick, "The joystick's number (/dev/input/jsN)", Range{0, 15});
        v("toggle_key", s.toggle_key,
          "The key that switches between driving the robot and the pan-tilt (Tab, Space, F1 "
          "to F12, or a letter)");
        v("sonar_readings", s.sonar_readings, "Sonar readings drawn at most, first in first out",
          Range{10, 100000});
        v("refresh_hz", s.refresh_hz, "Window redraws a second", core::file_unit::hertz,
          Range{5, 60});
        v("auto_connect_ptu", s.auto_connect_ptu,
          "Connect the pan-tilt when connecting the robot (true/false)");
    }
    /** Throws core::ParamError naming the field. */
    void validate() const;
};

/** Tab, Space, F1 to F12 or one letter: the keys the window can take as the toggle. */
bool isToggleKey(const std::string& name);

/** The connection tab's: [mission] robot, ptu, camera and [camera] fps. */
struct ConnectionSettings
{
    std::string robot{"sim"};  //!< a robot address: sim, tcp://HOST:PORT, serial://DEV
    std::string ptu;           //!< a head address; empty: no pan-tilt
    std::string camera;        //!< a camera source; empty: no camera
    double camera_fps{30};     //!< 5 to 60
};

struct NavigatorSettings
{
    std::string map;  //!< [mission] map, opened at start; empty: none
    ConnectionSettings connection;
    WindowSettings window;
    control::DirectControlParams control;
    planner::PlannerParams planner;
    /** [mission] behaviours: on at the start. */
    std::vector<std::string> behaviours;
    /** [behaviour.NAME] parameters (as users set them: mm/s, ...). */
    std::map<std::string, std::map<std::string, double>> behaviour_parameters;
    /** [localization]: the sonar localiser's (enabled: it tracks from each connection; off
     *  by default in the window, whose user starts it with Set pose here). */
    localize::LocalizeParams localization = localize::LocalizeParams::switchedOff();

    /** Reads an INI file: the sections above, the others' keys left alone (a mission's
     *  goals, report, ...). Throws core::InputError naming the file, the line and the key. */
    static NavigatorSettings load(const std::string& path);
    /** Writes them (every field, with its documentation); relative paths are kept. Throws
     *  std::runtime_error naming the file when it cannot be written. */
    void save(const std::string& path) const;
    /** Throws core::ParamError naming the field. */
    void validate() const;
};

/** Where the last settings are kept: $XDG_CONFIG_HOME/marco/navigator.ini, or
 *  ~/.config/marco/navigator.ini. */
std::string rememberedSettingsPath();

}  // namespace marco::ui

MRPT_ENUM_TYPE_BEGIN(marco::ui::ViewKind)
MRPT_FILL_ENUM_CUSTOM_NAME(marco::ui::ViewKind::WorldCentred, "world_centred");
MRPT_FILL_ENUM_CUSTOM_NAME(marco::ui::ViewKind::RobotCentred, "robot_centred");
MRPT_ENUM_TYPE_END()

MRPT_ENUM_TYPE_BEGIN(marco::ui::InputDevice)
MRPT_FILL_ENUM_CUSTOM_NAME(marco::ui::InputDevice::Keyboard, "keyboard");
MRPT_FILL_ENUM_CUSTOM_NAME(marco::ui::InputDevice::Joystick, "joystick");
MRPT_ENUM_TYPE_END()
