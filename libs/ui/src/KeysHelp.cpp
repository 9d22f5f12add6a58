// SPDX-License-Identifier: BSD-3-Clause
#include <marco/ui/KeysHelp.h>

#include <algorithm>

namespace marco::ui
{
std::vector<std::pair<std::string, std::string>> keysAndMouse(const std::string& toggle_key)
{
    return {
        {"Up", "drive forward (pan-tilt: tilt down), while held"},
        {"Down", "drive back (pan-tilt: tilt up), while held"},
        {"Left", "turn anticlockwise (pan-tilt: pan left), while held"},
        {"Right", "turn clockwise (pan-tilt: pan right), while held"},
        {toggle_key, "switch the keys between the robot and the pan-tilt"},
        {"Left click", "set the goal: plan a path there"},
        {"Ctrl + left drag", "draw the planner's resolution window (Window tool on)"},
        {"Left drag (Pose tool)",
         "set pose here: the localiser starts where pressed, heading where released"},
        {"Right drag", "pan the map (world-centred view)"},
        {"Ctrl + right drag",
         "rotate the map: away from the centre clockwise, towards it "
         "anticlockwise (world-centred view)"},
        {"Mouse wheel", "zoom in and out about the pointer"},
        {"Ctrl+M / Ctrl+N / Ctrl+W", "load a map / new blank map / close the map"},
        {"Ctrl+1 / Ctrl+2 / Ctrl+3 / Ctrl+4", "connect the robot / pan-tilt / both / camera"},
        {"Ctrl+B / Ctrl+P / Ctrl+E", "behaviours / path planning / settings"},
        {"Ctrl+R / Ctrl+O / Ctrl+S", "record a rawlog / replay one / save the map's image"},
        {"Ctrl+= / Ctrl+- / Ctrl+0", "zoom in / zoom out / fit the map"},
        {"F3", "the 3D view and back"},
        {"Esc", "cancel the navigation"},
        {"F1", "this table"},
        {"Ctrl+Q", "quit"},
    };
}

std::string keysAndMouseText(const std::string& toggle_key)
{
    const auto rows = keysAndMouse(toggle_key);
    std::size_t width = 0;
    for (const auto& [k, _] : rows)
    {
        width = std::max(width, k.size());
    }
    std::string out;
    for (const auto& [k, what] : rows)
    {
        out += k + std::string(width + 3 - k.size(), ' ') + what + "\n";
    }
    return out;
}

std::string keysAndMouseMarkdown(const std::string& toggle_key)
{
    std::string out = "| key or mouse | what it does |\n|---|---|\n";
    for (const auto& [k, what] : keysAndMouse(toggle_key))
    {
        out += "| " + k + " | " + what + " |\n";
    }
    return out;
}

}  // namespace marco::ui
