// SPDX-License-Identifier: BSD-3-Clause
#include <marco/ui/WindowState.h>

#include <algorithm>

namespace marco::ui
{
namespace
{
std::string fileName(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}
}  // namespace

WindowState windowState(const session::Snapshot& snap)
{
    WindowState w;
    w.robot_connected = !snap.robot_name.empty();
    w.robot_link_up =
        w.robot_connected && snap.robot.connection == robot::ConnectionState::Connected;
    w.head_connected = snap.head.has_value();
    w.camera_on = snap.camera.has_value();
    w.map_loaded = snap.raster != nullptr;
    w.map_operations = !w.robot_connected;
    w.can_close_map = w.map_operations && w.map_loaded;
    w.replaying = snap.replay.has_value();
    w.can_plan = w.robot_connected && w.map_loaded && !w.replaying;
    w.can_drive = w.robot_link_up && !w.replaying;
    w.can_record = w.robot_connected;
    w.recording = !snap.recording.empty();
    const navigator::NavState s = snap.navigation.state;
    w.navigating = snap.planning || s == navigator::NavState::Planning ||
                   s == navigator::NavState::Following || s == navigator::NavState::Suspended;
    w.stop_active =
        std::any_of(snap.behaviours.begin(), snap.behaviours.end(),
                    [](const session::BehaviourView& b) { return b.name == "stop" && b.active; });
    w.status_robot =
        !w.robot_connected
            ? "no robot"
            : snap.robot_name + " (" + robot::connectionStateName(snap.robot.connection) + ")";
    w.status_map = w.map_loaded ? "map: " + fileName(snap.map) : "no map";
    w.can_localize = w.robot_connected && w.map_loaded;
    w.localizing = snap.localization.has_value();
    w.status_localization = !snap.localization             ? ""
                            : snap.localization->converged ? "localised"
                                                           : "lost";
    w.status_navigation = snap.planning ? "planning" : navigator::navStateName(s);
    w.title = "MARCO Navigator";
    if (w.map_loaded)
    {
        w.title += " - " + fileName(snap.map);
    }
    return w;
}

std::vector<std::string> MessageFeed::take(const session::Snapshot& snap)
{
    std::vector<std::string> out;
    if (!snap.messages || snap.messages_total <= m_seen)
    {
        m_seen = std::max(m_seen, snap.messages_total);
        return out;
    }
    const std::uint64_t fresh = snap.messages_total - m_seen;
    const auto& lines = *snap.messages;
    const std::uint64_t kept = std::min<std::uint64_t>(fresh, lines.size());
    if (fresh > kept)
    {
        out.push_back("... " + std::to_string(fresh - kept) + " more");
    }
    out.insert(out.end(), lines.end() - static_cast<long>(kept), lines.end());
    m_seen = snap.messages_total;
    return out;
}

}  // namespace marco::ui
