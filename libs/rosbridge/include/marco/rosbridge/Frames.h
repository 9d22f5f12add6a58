// SPDX-License-Identifier: BSD-3-Clause
// The tf frames of one robot on a ROS graph (REP 105): map (shared by every robot), and the
// robot's own odom, base_link and one frame per sonar, prefixed by its namespace so that
// several robots share one tf tree ("robot0/odom", "robot0/base_link", "robot0/sonar_3").
#pragma once

#include <string>

namespace marco::rosbridge
{
struct Frames
{
    std::string map{"map"};
    std::string odom{"odom"};
    std::string base{"base_link"};
    std::string prefix;  //!< "" or "NS/"

    /** The frames under namespace ns ("" or "/": none; a leading or trailing '/' is dropped). */
    static Frames under(const std::string& ns);
    /** Sonar i's frame ("NS/sonar_I"). */
    std::string sonar(int i) const;
    /** The head's frames ("NS/ptu_pan", "NS/ptu_tilt"). */
    std::string pan() const { return prefix + "ptu_pan"; }
    std::string tilt() const { return prefix + "ptu_tilt"; }
};

}  // namespace marco::rosbridge
