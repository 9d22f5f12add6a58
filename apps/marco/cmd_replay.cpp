// SPDX-License-Identifier: BSD-3-Clause
// marco replay F.rawlog [--speed X]: plays a rawlog as a robot and says what it held.
#include "Cli.h"

#include <marco/core/TextParse.h>
#include <marco/rawlog/ReplayRobot.h>
#include <tclap/CmdLine.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <thread>

namespace marco::cli
{
int replay(const Invocation& inv)
{
    return guarded(inv, [&] {
        TCLAP::CmdLine cmd("Plays a rawlog (ours or MRPT's, either format) as a robot, and prints a summary.", ' ',
                           MARCO_VERSION);
        TCLAP::UnlabeledValueArg<std::string> file("RAWLOG", "The rawlog", true, "", "F.rawlog", cmd);
        TCLAP::ValueArg<double> speedArg("", "speed", "Recorded seconds per second (default 1; 0: at once)", false,
                                         1.0, "X", cmd);
        int code = kOk;
        if (!parse(cmd, inv, code))
        {
            return code;
        }
        if (!(speedArg.getValue() >= 0))
        {
            inv.err << inv.name << ": --speed cannot be negative\n";
            return kBadInput;
        }
        rawlog::ReadResult log = rawlog::readRawlog(file.getValue());
        if (log.error)
        {
            inv.err << "warning: " << *log.error << "\n";
        }
        const auto counts = log.counts;
        const std::size_t records = log.records;
        rawlog::ReplayRobot robot(std::move(log), speedArg.getValue());
        // played in real time (scaled): the robot's clock advances with the wall clock
        using Clock = std::chrono::steady_clock;
        const double tick = 0.05;
        auto next = Clock::now();
        while (!robot.finished())
        {
            robot.update(tick);
            if (speedArg.getValue() > 0)
            {
                next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(tick));
                std::this_thread::sleep_until(next);
            }
        }
        const robot::RobotState s = robot.state();
        auto& o = inv.out;
        o << file.getValue() << ": " << records << " records, " << core::formatNumber(robot.duration(), 2) << " s\n";
        for (const auto& [name, n] : counts)
        {
            o << "  " << std::left << std::setw(44) << name << std::right << std::setw(8) << n << "\n";
        }
        o << "odometry: " << core::formatNumber(robot.pathLength(), 3) << " m travelled, ending at ("
          << core::formatNumber(s.odometry.x * 1000, 0) << ", " << core::formatNumber(s.odometry.y * 1000, 0)
          << ") mm, " << core::formatNumber(s.odometry.phi * 180 / M_PI, 1) << " deg\n";
        o << "laser scans played: " << robot.scansPlayed() << "\n";
        return kOk;
    });
}

}  // namespace marco::cli
