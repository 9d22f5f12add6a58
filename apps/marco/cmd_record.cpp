// SPDX-License-Identifier: BSD-3-Clause
// marco record --robot ADDR --out F.rawlog --duration S: every stream of a robot into an MRPT
// rawlog. A simulated robot runs as fast as it can (simulated seconds); a real one in real time.
#include "Cli.h"

#include <marco/connect/RobotAddress.h>
#include <marco/core/IniFile.h>
#include <marco/core/Params.h>
#include <marco/core/Paths.h>
#include <marco/core/TextParse.h>
#include <marco/rawlog/Rawlog.h>
#include <tclap/CmdLine.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace marco::cli
{
int record(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Records a robot's odometry, sonars, bumpers, battery (and a simulator's ground "
                "truth) "
                "as an MRPT rawlog.",
                ' ', MARCO_VERSION);
            TCLAP::ValueArg<std::string> robotArg(
                "", "robot",
                "sim, sim:MAP, tcp://HOST:PORT, serial:///dev/ttyS0?baud=9600 or "
                "rawlog:FILE",
                true, "", "ADDR", cmd);
            TCLAP::ValueArg<std::string> outArg("", "out", "Rawlog to write", true, "", "F.rawlog",
                                                cmd);
            TCLAP::ValueArg<double> durationArg("", "duration", "Seconds of robot time to record",
                                                true, 0, "S", cmd);
            TCLAP::ValueArg<std::string> mapArg(
                "", "map", "The map a bare 'sim' simulates (default: the office)", false,
                core::dataPath("maps", "office/office.map", MARCO_MAPS_DIR), "FILE", cmd);
            TCLAP::ValueArg<double> velocityArg(
                "", "velocity", "Drive at this speed while recording, mm/s (default 0)", false, 0,
                "MMPS", cmd);
            TCLAP::ValueArg<double> turnArg("", "turn",
                                            "Turn at this rate while recording, deg/s (default 0)",
                                            false, 0, "DPS", cmd);
            TCLAP::ValueArg<std::string> configArg(
                "", "config",
                "INI with a [sim] section for simulated robots (default: config/sim.ini's values)",
                false, "", "FILE.ini", cmd);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            if (!(durationArg.getValue() > 0))
            {
                inv.err << inv.name << ": --duration must be positive\n";
                return kBadInput;
            }
            connect::RobotAddress address;
            try
            {
                address = connect::parseRobotAddress(robotArg.getValue());
            }
            catch (const std::invalid_argument& e)
            {
                inv.err << inv.name << ": " << e.what() << "\n";
                return kBadInput;
            }
            connect::OpenOptions options;
            options.map = mapArg.getValue();
            options.replay_speed = 1.0;  // a replay is stepped like a simulation (no waiting)
            if (configArg.isSet())
            {
                const core::IniFile ini(configArg.getValue());
                for (const auto& w : ini.checkSections({"sim"}))
                {
                    inv.err << w.str() << "\n";
                }
                for (const auto& w : core::loadParams(options.sim, ini.cfg(), "sim", ini.path()))
                {
                    inv.err << w.str() << "\n";
                }
            }
            core::Diagnostics warnings;
            auto robot = connect::openRobot(address, options, &warnings).robot;
            for (const auto& w : warnings)
            {
                inv.err << w.str() << "\n";
            }
            rawlog::RecorderParams recording;
            recording.sonar_max_range = robot->info().sonar_max_range;
            recording.sonar_cone = robot->info().sonar_cone;
            rawlog::Recorder recorder(outArg.getValue(), recording);

            using Clock = std::chrono::steady_clock;
            // simulations and replays run on their own clock, as fast as they are stepped
            const bool simulated = address.kind == connect::RobotAddress::Kind::Sim ||
                                   address.kind == connect::RobotAddress::Kind::Rawlog;
            const auto started = Clock::now();
            const double connectDeadline = 10.0;  // s of wall clock to connect to a real robot
            bool driving = false;
            robot::RobotState s = robot->state();
            double recordedFrom = -1;
            while (true)
            {
                s = robot->update(simulated ? 0.1 : 0.05);
                if (s.connection != robot::ConnectionState::Connected)
                {
                    const double waited =
                        std::chrono::duration<double>(Clock::now() - started).count();
                    if (recordedFrom < 0 && waited > connectDeadline)
                    {
                        inv.err << inv.name << ": could not connect to " << address.text << " in "
                                << core::formatNumber(connectDeadline, 0) << " s\n";
                        return kFailure;
                    }
                    if (recordedFrom >= 0 && waited > durationArg.getValue() + connectDeadline)
                    {
                        break;  // lost and not back in time
                    }
                    continue;
                }
                if (recordedFrom < 0)
                {
                    recordedFrom = s.time;
                }
                if (!driving && (velocityArg.getValue() != 0 || turnArg.getValue() != 0))
                {
                    robot->setVelocity(velocityArg.getValue() / 1000.0);
                    robot->setRotationalVelocity(turnArg.getValue() * M_PI / 180.0);
                    driving = true;
                }
                recorder.record(s);
                for (const auto& e : robot->takeEvents())
                {
                    inv.err << "  t = " << core::formatNumber(e.time, 2)
                            << " s: " << robot::eventKindName(e.kind) << ": " << e.message << "\n";
                }
                if (s.time - recordedFrom >= durationArg.getValue() - 1e-9 || s.ended)
                {
                    break;
                }
            }
            if (driving)
            {
                robot->stop();
                robot->update(0.05);
            }
            inv.out << "recorded " << recorder.records() << " records, "
                    << core::formatNumber(s.time - recordedFrom, 2) << " s of " << address.text
                    << ", into " << outArg.getValue() << "\n";
            return kOk;
        });
}

}  // namespace marco::cli
