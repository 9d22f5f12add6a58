// SPDX-License-Identifier: BSD-3-Clause
// marco run MISSION.ini: a mission headless (see marco/mission/MissionSpec.h for the file).
// Exit 0 mission done, 4 not done, 2 bad input.
#include "Cli.h"
#include "TerminalProgress.h"

#include <marco/core/TextParse.h>
#include <marco/mission/Mission.h>
#include <mrpt/core/bits_math.h>
#include <tclap/CmdLine.h>

#include <algorithm>
#include <iostream>

namespace marco::cli
{
int run(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Runs a mission: plans each goal in turn and follows it with the mission's "
                "behaviours "
                "(and activity) on the robot, or with no goals runs the behaviours until the time "
                "limit. "
                "Writes the report JSON, the map image with the planned and followed paths (PNG "
                "and "
                "TIFF) and the rawlog the mission names. Exit 0: done; 4: not done; 2: bad input.",
                ' ', MARCO_VERSION);
            TCLAP::UnlabeledValueArg<std::string> file("MISSION", "The mission file", true, "",
                                                       "MISSION.ini", cmd);
            TCLAP::ValueArg<std::string> report(
                "", "report",
                "Write the report here instead (default: the mission's report =, or none); a "
                "map built by [mapping] with no built_map = goes beside it",
                false, "", "F.json", cmd);
            TCLAP::ValueArg<std::string> image(
                "", "image",
                "Write the image here instead (default: the mission's image =, or none)", false, "",
                "F.png", cmd);
            TCLAP::ValueArg<std::string> rawlogArg(
                "", "rawlog",
                "Record the rawlog here instead (default: the mission's rawlog =, or none)", false,
                "", "F.rawlog", cmd);
            TCLAP::ValueArg<std::string> follower(
                "", "follower",
                "Override the follower: " + mission::followerChoices() +
                    " (default: the mission's, else pure_pursuit)",
                false, "", "NAME", cmd);
            TCLAP::ValueArg<std::uint64_t> seed(
                "", "seed", "Override the mission's seed (default: the mission's seed =, else 1)",
                false, 1, "N", cmd);
            TCLAP::SwitchArg quiet("q", "quiet",
                                   "Only the outcome line: no progress, no event lines", cmd);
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
                if (!spec.built_map.empty() &&
                    spec.built_map == mission::builtMapBeside(spec.report))
                {
                    spec.built_map = mission::builtMapBeside(report.getValue());  // (beside it)
                }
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
            auto progress = TerminalProgress::forStderr(quiet.getValue());
            // each line flushed as it happens: a pipe or a file follows the mission live
            const mission::MissionReport r = mission::runMission(
                spec,
                [&](const std::string& line)
                {
                    if (verbose)
                    {
                        progress.line(inv.out, line);
                    }
                },
                progress.sink());
            progress.finish();
            mission::writeOutputs(spec, r);
            if (!verbose)
            {
                inv.out << r.outcome << "\n";
            }
            inv.out << "time " << core::formatNumber(r.time_s, 1) << " s, travelled "
                    << core::formatNumber(r.path_length_mm, 0) << " mm, ";
            if (!spec.goals.empty())  // deviation is from the planned curves: none without goals
            {
                inv.out << "deviation max " << core::formatNumber(r.max_deviation_mm, 0)
                        << " mm mean " << core::formatNumber(r.mean_deviation_mm, 0) << " mm, ";
            }
            inv.out << r.collisions << " collision(s), clearance min "
                    << core::formatNumber(r.min_clearance_mm, 0) << " mm, " << r.braking_events
                    << " braking event(s)" << std::endl;
            if (r.head)
            {
                inv.out << "head: "
                        << (r.head->connection ==
                                    robot::connectionStateName(robot::ConnectionState::Connected)
                                ? "pan " + core::formatNumber(mrpt::RAD2DEG(r.head->pan), 1) +
                                      " deg, tilt " +
                                      core::formatNumber(mrpt::RAD2DEG(r.head->tilt), 1) +
                                      " deg at the end"
                                : r.head->connection + " at the end")
                        << ", " << r.head->errors << " error(s)"
                        << (r.head->last_error.empty() ? "" : " (last: " + r.head->last_error + ")")
                        << std::endl;
            }
            if (r.camera)
            {
                inv.out << "camera: " << r.camera->grabbed << " frame(s) grabbed, "
                        << r.camera->recorded << " recorded, " << r.camera->errors << " error(s)"
                        << (r.camera->last_error.empty() ? ""
                                                         : " (last: " + r.camera->last_error + ")")
                        << std::endl;
            }
            return r.done ? kOk : kNotDone;
        });
}

}  // namespace marco::cli
