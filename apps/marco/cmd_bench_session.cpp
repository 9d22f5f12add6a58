// SPDX-License-Identifier: BSD-3-Clause
// marco bench session: the session's control loop in real time, on the simulator with the
// default behaviours and a path being followed: the period it keeps (jitter) at 10 and 50 Hz,
// the work of a cycle, and what a snapshot costs to read and to copy.
#include "Cli.h"

#include <marco/core/Paths.h>
#include <marco/core/TextParse.h>
#include <marco/session/Session.h>
#include <tclap/CmdLine.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <thread>

namespace marco::cli
{
namespace
{
std::string ms(double s)
{
    return core::formatNumber(s * 1000, 3);
}
std::string us(double s)
{
    return core::formatNumber(s * 1e6, 2);
}
}  // namespace

int benchSession(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Benchmark: the session's control loop in real time on the simulator, with "
                "keep_off and avoid_collision on and a path across the office being followed: "
                "the period kept and the work done per cycle at 10 and 50 Hz, and the cost of a "
                "snapshot.",
                ' ', MARCO_VERSION);
            TCLAP::ValueArg<double> secondsArg(
                "", "seconds", "Wall-clock seconds per rate (default 10)", false, 10, "S", cmd);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            const double seconds = secondsArg.getValue();
            if (!(seconds > 0 && seconds <= 3600))
            {
                inv.err << inv.name << ": --seconds: above 0 to 3600\n";
                return kBadInput;
            }
            const std::string office = core::dataPath("maps", "office/office.map", MARCO_MAPS_DIR);
            auto& o = inv.out;
            o << "marco bench session: the office, sim, keep_off + avoid_collision, following "
                 "(1000, 1000) to (7400, 5400) mm; "
              << core::formatNumber(seconds, 0) << " s of wall clock per rate.\n"
              << "period and work in ms (min / median / max); work: wall clock from the cycle's "
                 "start to its end; cpu: the loop thread's CPU time in it (work less waits for a "
                 "core or a lock); overruns: cycles that ended after the next was due.\n\n"
              << std::left << std::setw(6) << "Hz" << std::right << std::setw(8) << "cycles"
              << std::setw(28) << "period" << std::setw(26) << "work" << std::setw(26) << "cpu"
              << std::setw(10) << "overruns"
              << "\n";
            std::shared_ptr<const session::Snapshot> last;
            for (const double hz : {10.0, 50.0})
            {
                session::SessionParams p;
                p.rate_hz = hz;
                p.keep_timings = static_cast<std::size_t>(seconds * hz * 1.2) + 16;
                session::Session s(p);
                s.post(session::command::LoadMap{office});
                s.post(session::command::Connect{"sim"});
                s.post(session::command::SwitchBehaviour{"keep_off", true});
                s.post(session::command::SwitchBehaviour{"avoid_collision", true});
                s.post(session::command::NavigateTo{{mrpt::math::TPoint2D(7.4, 5.4)}});
                std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
                s.stop();
                last = s.snapshot();
                const pacing::RunStats t = s.timing();
                const auto spread = [](const pacing::Spread& x)
                { return ms(x.min) + " / " + ms(x.median) + " / " + ms(x.max); };
                o << std::left << std::setw(6) << core::formatNumber(hz, 0) << std::right
                  << std::setw(8) << t.cycles << std::setw(28) << spread(t.period) << std::setw(26)
                  << spread(t.work) << std::setw(26) << spread(t.work_cpu) << std::setw(10)
                  << t.overruns << "\n";
                auto cycles = s.cycleTimings();
                std::sort(cycles.begin(), cycles.end(),
                          [](const pacing::CycleTiming& a, const pacing::CycleTiming& b)
                          { return a.work > b.work; });
                o << "      slowest cycles:";
                for (std::size_t k = 0; k < std::min<std::size_t>(5, cycles.size()); ++k)
                {
                    o << " #" << cycles[k].index << " " << ms(cycles[k].work) << " ms (cpu "
                      << ms(cycles[k].work_cpu) << ")";
                }
                o << "\n      navigation: " << navigator::navStateName(last->navigation.state)
                  << ", robot at " << core::formatNumber(last->robot.odometry.x * 1000, 0) << ", "
                  << core::formatNumber(last->robot.odometry.y * 1000, 0) << " mm\n";
            }
            // the snapshot: what a reader pays to get one, and to copy it whole
            constexpr int kCopies = 20000;
            const auto t0 = std::chrono::steady_clock::now();
            std::size_t sink = 0;
            for (int k = 0; k < kCopies; ++k)
            {
                // NOLINTNEXTLINE(performance-unnecessary-copy-initialization): the copy is measured
                const session::Snapshot copy = *last;
                sink += copy.behaviours.size() + copy.robot.sonars.size();
            }
            const double copy =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                kCopies;
            o << "\nsnapshot copy: " << us(copy) << " us (" << last->robot.sonars.size()
              << " sonars, " << last->behaviours.size() << " behaviours, "
              << (last->trail ? last->trail->size() : 0) << " trail poses shared; checksum " << sink
              << ")\n";
            return kOk;
        });
}

}  // namespace marco::cli
