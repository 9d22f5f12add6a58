// SPDX-License-Identifier: BSD-3-Clause
// marco-ros-bridge's own settings, INI section [ros] (beside the sections `marco run` and the
// window read: [mission] robot, ptu, camera, map and behaviours, [planner], [localization]...).
#pragma once

#include <marco/core/Params.h>
#include <marco/core/Units.h>

namespace marco::rosbridge
{
struct BridgeParams
{
    /** Hz (Default=10 Hz, the robot's cycle) odom, tf, the cloud and the state are published
     *  at this rate, and the session runs at it. */
    double rate_hz{10};
    /** s (Default=0.5 s) the robot is stopped when cmd_vel falls silent this long. */
    double cmd_vel_timeout{0.5};
    /** Hz (Default=1 Hz) battery, bumper and diagnostics (the bumper also at once when it
     *  changes). */
    double status_hz{1};
    /** (Default=true) publish map -> odom (the identity while the robot is not localised), so
     *  that a map-fixed view shows the robot at once. */
    bool publish_map_to_odom{true};

    template <class Self, class V>
    static void forEachField(Self& s, V& v)
    {
        using namespace core::file_unit;
        using core::Range;
        v("rate_hz", s.rate_hz, "odom, tf and the sonar cloud a second, Hz", hertz, Range{1, 50});
        v("cmd_vel_timeout_s", s.cmd_vel_timeout,
          "The robot stops when cmd_vel is silent this long, s", Range::aboveTo(0, 60));
        v("status_hz", s.status_hz,
          "battery, bumper and diagnostics a second (the bumper also when it changes), Hz", hertz,
          Range{0.1, 50});
        v("publish_map_to_odom", s.publish_map_to_odom,
          "Publish map -> odom, the identity while not localised (true/false)");
    }
    /** Throws core::ParamError naming the field. */
    void validate() const { core::checkRanges(*this); }
};

}  // namespace marco::rosbridge
