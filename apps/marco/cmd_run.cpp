// SPDX-License-Identifier: BSD-3-Clause
// marco run MISSION.ini: a mission headless (see marco/mission/MissionSpec.h for the file).
// Exit 0 mission done, 4 not done, 2 bad input.
#include "Cli.h"

#include <marco/core/TextParse.h>
#include <marco/mission/Mission.h>
#include <tclap/CmdLine.h>

#include <algorithm>
#include <iostream>

namespace marco::cli
{
int run(const Invocation& inv)
{
    return guarded(inv, [&] {
        TCLAP::CmdLine cmd("Runs a mission: plans each goal in turn and follows it with the mission's behaviours "
                           "(and activity) on the robot, or with no goals runs the behaviours until the time limit. "
                           "Writes the report JSON, the map image with the planned and followed paths (PNG and "
                           "TIFF) and the rawlog the mission names. Exit 0: done; 4: not done; 2: bad input.",
                           ' ', MARCO_VERSION);
        TCLAP::UnlabeledValueArg<std::string> file("MISSION", "The mission file", true, "", "MISSION.ini", cmd);
        TCLAP::ValueArg<std::string> report("", "report", "Write the report here instead", false, "", "F.json", cmd);
        TCLAP::ValueArg<std::string> image("", "image", "Write the image here instead", false, "", "F.png", cmd);
        TCLAP::ValueArg<std::string> rawlogArg("", "rawlog", "Record the rawlog here instead", false, "", "F.rawlog", cmd);
        TCLAP::ValueArg<std::string> follower("", "follower", "Override the follower: " + mission::followerChoices(),
                                              false, "", "NAME", cmd);
        TCLAP::ValueArg<std::uint64_t> seed("", "seed", "Override the mission's seed", false, 1, "N", cmd);
        TCLAP::SwitchArg quiet("q", "quiet", "Only the outcome line", cmd);
        int code = kOk;
        if (!parse(cmd, inv, code))
        {
            return code;
        }
        core::Diagnostics warnings;
        mission::MissionSpec spec = mission::loadMission(file.getValue(), warnings);
        for (const auto& w : warnings)
        {
            inv.err << w.str() << "\n";
        }
        if (report.isSet())
        {
            spec.report = report.getValue();
        }
        if (image.isSet())
        {
            spec.image = image.getValue();
        }
        if (rawlogArg.isSet())
        {
            spec.rawlog = rawlogArg.getValue();
        }
        if (follower.isSet())
        {
            const auto& names = mission::followerNames();
            if (std::find(names.begin(), names.end(), follower.getValue()) == names.end())
            {
                inv.err << inv.name << ": --follower: '" << follower.getValue() << "' is not "
                        << mission::followerChoices() << "\n";
                return kBadInput;
            }
            spec.follower = follower.getValue();
        }
        if (seed.isSet())
        {
            spec.seed = spec.sim.seed = spec.planner.roadmap.seed = seed.getValue();
        }
        const bool verbose = !quiet.getValue();
        const mission::MissionReport r = mission::runMission(spec, [&](const std::string& line) {
            if (verbose)
            {
                inv.out << line << "\n";
            }
        });
        mission::writeOutputs(spec, r);
        if (!verbose)
        {
            inv.out << r.outcome << "\n";
        }
        inv.out << "time " << core::formatNumber(r.time_s, 1) << " s, travelled " << core::formatNumber(r.path_length_mm, 0)
                << " mm, deviation max " << core::formatNumber(r.max_deviation_mm, 0) << " mm mean "
                << core::formatNumber(r.mean_deviation_mm, 0) << " mm, " << r.collisions << " collision(s), clearance min "
                << core::formatNumber(r.min_clearance_mm, 0) << " mm, " << r.braking_events << " braking event(s)\n";
        return r.done ? kOk : kNotDone;
    });
}

}  // namespace marco::cli
