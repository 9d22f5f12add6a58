// SPDX-License-Identifier: BSD-3-Clause
// marco bench follow: the followers along the planner's office curve at the thesis' speeds.
#include "Cli.h"

#include <marco/core/Paths.h>
#include <marco/core/TextParse.h>
#include <marco/evaluation/Trial.h>
#include <marco/follow/ReactiveFollower.h>
#include <marco/map/MapLoader.h>
#include <marco/map/Rasterizer.h>
#include <marco/planner/Planner.h>
#include <marco/sim/Simulator.h>
#include <tclap/CmdLine.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace marco::cli
{
int benchFollow(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Benchmark: the path followers along the planner's curve across the office, at "
                "100, "
                "200, 300 and 700 mm/s, in the simulator.",
                ' ', MARCO_VERSION);
            TCLAP::ValueArg<std::uint64_t> seedArg("", "seed", "Seed of the simulation (default 1)",
                                                   false, 1, "S", cmd);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            core::Diagnostics warnings;
            const map::World world = map::loadMapOrThrow(
                core::dataPath("maps", "office/office.map", MARCO_MAPS_DIR), {}, warnings);
            const auto grid =
                std::make_shared<mrpt::maps::COccupancyGridMap2D>(map::rasterize(world).grid);
            planner::Planner planner(grid);
            const planner::PlanResult plan =
                planner.plan({1.0, 1.0}, {7.4, 5.4}, planner::PlannerParams{});
            if (!plan.found())
            {
                inv.err << inv.name << ": the office plan failed: " << plan.message << "\n";
                return kFailure;
            }
            const auto& curve = plan.smoothed_path;
            const mrpt::math::TPoint2D d = curve[1] - curve[0];
            auto& o = inv.out;
            o << "marco bench follow: the office, (1000, 1000) to (7400, 5400) mm, a "
              << core::formatNumber(plan.smoothed_length, 2) << " m curve.\n"
              << "dev = the true pose's distance from the curve after the first 0.5 m: it includes "
                 "the simulated\n"
              << "odometry's drift, which no follower sees; tracking = the same on the odometry, "
                 "the follower's own\n"
              << "error (what the thesis measured); braking = dips of the commanded speed more "
                 "than 1 m from the\n"
              << "goal: over 20 % below the highest speed since the last dip, capped by what the "
                 "curve allows there\n"
              << "(sqrt(400 mm/s2 / curvature) in bends, slowing at 300 mm/s2 ahead), each dip "
                 "counted once however\n"
              << "gradual; reactive = MRPT's PTG navigator (CReactiveNavigationSystem) on "
                 "waypoints along the curve,\n"
              << "seeing only the sonars\n\n";
            o << std::left << std::setw(16) << "follower" << std::right << std::setw(7) << "mm/s"
              << std::setw(9) << "arrived" << std::setw(9) << "time s" << std::setw(12)
              << "max dev mm" << std::setw(13) << "mean dev mm" << std::setw(14) << "tracking mm"
              << std::setw(9) << "braking" << std::setw(10) << "contacts"
              << "\n";
            std::vector<std::string> notes;
            for (const char* kind : {"pure_pursuit", "control_points", "reactive"})
            {
                for (const double speed : {0.1, 0.2, 0.3, 0.7})  // m/s
                {
                    sim::SimParams sp;
                    sp.seed = seedArg.getValue();
                    sp.max_velocity = 1.0;
                    sim::Simulator sim(world, sp,
                                       mrpt::math::TPose2D(1.0, 1.0, std::atan2(d.y, d.x)));
                    follow::FollowParams fp;
                    fp.speed = speed;
                    std::unique_ptr<follow::Follower> f;
                    if (std::string(kind) == "pure_pursuit")
                    {
                        f = std::make_unique<follow::PurePursuit>(curve, fp);
                    }
                    else if (std::string(kind) == "control_points")
                    {
                        f = std::make_unique<follow::ControlPointFollower>(plan.control_points, fp);
                    }
                    else
                    {
                        f = std::make_unique<follow::ReactiveFollower>(curve, fp, sim.info());
                    }
                    const evaluation::TrialResult r = evaluation::runTrial(sim, *f, curve);
                    o << std::left << std::setw(16) << kind << std::right << std::setw(7)
                      << core::formatNumber(m2mm(speed), 0) << std::setw(9)
                      << (r.done ? "yes" : "no") << std::setw(9) << core::formatNumber(r.time, 1)
                      << std::setw(12) << core::formatNumber(r.max_deviation * 1000, 0)
                      << std::setw(13) << core::formatNumber(r.mean_deviation * 1000, 0)
                      << std::setw(14) << core::formatNumber(r.max_tracking * 1000, 0)
                      << std::setw(9) << r.braking << std::setw(10) << r.contacts << "\n";
                    if (const follow::Failure failure = f->failure())
                    {
                        notes.push_back(std::string(kind) + " at " +
                                        core::formatNumber(m2mm(speed), 0) +
                                        " mm/s: " + failure.message);
                    }
                }
            }
            for (const auto& note : notes)
            {
                o << "\n" << note;
            }
            o << (notes.empty() ? "" : "\n");
            return kOk;
        });
}

}  // namespace marco::cli
