// SPDX-License-Identifier: BSD-3-Clause
// Which of the window's menus and buttons apply, and what the status bar and the connection
// menu's check marks say, from a session's snapshot; and the messages the message box has not
// shown yet. The rules of the thesis' window: map operations need the robot disconnected;
// connecting without a map opens a blank one; robot, pan-tilt and camera connect separately.
#pragma once

#include <marco/session/Snapshot.h>

#include <cstdint>
#include <string>
#include <vector>

namespace marco::ui
{
struct WindowState
{
    bool robot_connected{false};  //!< a robot is attached (whatever its link's state)
    bool robot_link_up{false};    //!< and its link is up
    bool head_connected{false};
    bool camera_on{false};
    bool map_loaded{false};
    bool map_operations{true};  //!< load, new blank, close map: only without a robot
    bool can_close_map{false};
    bool can_plan{false};    //!< a click on the map plans: a robot and a map
    bool can_drive{false};   //!< keys drive the robot
    bool can_record{false};  //!< a robot to record
    bool recording{false};
    bool navigating{false};    //!< planning or following: Cancel and Pause apply
    bool stop_active{false};   //!< the Stop behaviour is on
    bool replaying{false};     //!< the robot is a recording played back
    bool can_localize{false};  //!< a robot on a map: the localiser can be started
    bool localizing{false};    //!< and it runs
    /** The status bar's fields: the robot and its link, the map, the navigation, and the
     *  localiser ("localised", "lost", or "" when off). */
    std::string status_robot, status_map, status_navigation, status_localization;
    std::string title;  //!< "MARCO Navigator — office.map"
};

WindowState windowState(const session::Snapshot& snap);

/** The messages a box has not shown yet, oldest first, from the snapshots it is given. */
class MessageFeed
{
public:
    /** The snapshot's messages after the last one taken (when more came than the snapshot
     *  keeps, the ones lost in between are said as "... N more"). */
    std::vector<std::string> take(const session::Snapshot& snap);

private:
    std::uint64_t m_seen{0};
};

}  // namespace marco::ui
