// SPDX-License-Identifier: BSD-3-Clause
// Progress and cancellation for long work (map preparation, replay, missions), injected as
// functions the way OMPL takes a termination condition: the work calls report() now and then
// and stops, returning a "cancelled" result, when cancelled() says so. A terminal bar, the
// window's progress dialog and tests are all just different functions.
#pragma once

#include <functional>
#include <string_view>
#include <utility>

namespace marco::core
{
struct Progress
{
    /** Called with the stage ("dilating", "medial axis", ...) and the fraction of the whole
     *  work done, 0 to 1. May be empty. Called from the working thread. */
    std::function<void(std::string_view stage, double fraction)> on_report;
    /** Asked between steps; true stops the work. May be empty (never cancelled). Work that
     *  runs on several threads asks it from each of them, maybe at once. */
    std::function<bool()> should_cancel;

    void report(std::string_view stage, double fraction) const
    {
        if (on_report)
        {
            on_report(stage, fraction);
        }
    }
    bool cancelled() const { return should_cancel && should_cancel(); }

    /** A sink that maps this one's [0, 1] onto [from, to] of the parent's (a stage of a
     *  longer job); cancellation is the parent's. */
    Progress part(double from, double to) const
    {
        Progress p;
        if (on_report)
        {
            p.on_report = [parent = on_report, from, to](std::string_view stage, double f)
            { parent(stage, from + (to - from) * f); };
        }
        p.should_cancel = should_cancel;
        return p;
    }
};

}  // namespace marco::core
