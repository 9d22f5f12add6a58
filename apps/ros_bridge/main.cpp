// SPDX-License-Identifier: BSD-3-Clause
// marco-ros-bridge: one robot (the simulator, marco-sim, MobileSim or a real Pioneer, a
// rawlog) on a ROS 1 graph under a namespace of its own, with its head and camera when given
// (BridgeNode says what is published and subscribed). ROS's own arguments (NAME:=VALUE
// remappings, __master:=...) are taken as roscpp takes them; ROS_MASTER_URI names the master.
#include "BridgeNode.h"
#include "CommandLine.h"

#include <marco/core/IniFile.h>
#include <tclap/CmdLine.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

using namespace marco;

namespace
{
/** The bridge's own parameters given on the ROS parameter server as private ones (~rate_hz,
 *  ~cmd_vel_timeout_s, ...: a launch file's <param>), over the INI's. Throws core::InputError
 *  naming the parameter for a bad value. */
void paramsFromServer(rosbridge::BridgeParams& params)
{
    for (const auto& key : core::paramKeys<rosbridge::BridgeParams>())
    {
        XmlRpc::XmlRpcValue value;
        if (!ros::param::get("~" + key, value))
        {
            continue;
        }
        std::ostringstream text;
        text << std::setprecision(17);
        switch (value.getType())
        {
            case XmlRpc::XmlRpcValue::TypeBoolean:
                text << (static_cast<bool>(value) ? "true" : "false");
                break;
            case XmlRpc::XmlRpcValue::TypeInt:
                text << static_cast<int>(value);
                break;
            case XmlRpc::XmlRpcValue::TypeDouble:
                text << static_cast<double>(value);
                break;
            case XmlRpc::XmlRpcValue::TypeString:
                text << static_cast<std::string>(value);
                break;
            default:
                text << "(not a number, a boolean or a text)";
        }
        const std::string name = ros::this_node::getName() + "/" + key;
        if (const std::string why = core::setParamFromText(params, key, text.str()); !why.empty())
        {
            throw core::InputError("", 0, "ROS parameter " + name + ": " + why);
        }
    }
    params.validate();
}

int bridgeMain(const cli::Invocation& inv, const ros::M_string& remappings)
{
    TCLAP::CmdLine cmd(
        "One robot on a ROS 1 graph: odom, tf, sonar, bumper, battery, map, plan, trail, the "
        "head's joints and the camera's images published with standard messages (REP 103, "
        "REP 105) under the robot's namespace; cmd_vel (stopped when silent), "
        "move_base_simple/goal (planned and followed with the configured behaviours), "
        "initialpose and ptu/cmd taken. The master is ROS_MASTER_URI's. SIGINT or SIGTERM "
        "stops it.",
        ' ', MARCO_VERSION);
    TCLAP::ValueArg<std::string> robotArg(
        "", "robot",
        "The robot: sim, sim:MAP, tcp://HOST:PORT (marco-sim, MobileSim, a Pioneer), "
        "serial://DEV, rawlog:FILE (default: the config's [mission] robot, else sim)",
        false, "", "ADDRESS", cmd);
    TCLAP::ValueArg<std::string> ptuArg("", "ptu",
                                        "A pan-tilt head: sim, tcp://HOST:PORT, "
                                        "serial://DEV",
                                        false, "", "ADDRESS", cmd);
    TCLAP::ValueArg<std::string> cameraArg(
        "", "camera", "A camera: sim, /dev/video0, file:PATH, dir:PATH, http://...", false, "",
        "SOURCE", cmd);
    TCLAP::ValueArg<std::string> mapArg("", "map",
                                        "The map to plan on and publish (any format "
                                        "marco reads)",
                                        false, "", "FILE", cmd);
    TCLAP::ValueArg<std::string> nsArg(
        "", "ns",
        "The robot's namespace: its topics and frames (robot0/odom, ...); default: ROS's "
        "(ROS_NAMESPACE, __ns:=, a launch file's group)",
        false, "", "NAME", cmd);
    TCLAP::ValueArg<std::string> configArg(
        "", "config",
        "INI file: [mission] robot, ptu, camera, map and behaviours, [behaviour.NAME], the "
        "planner's sections, [localization], and the bridge's [ros] (rate_hz, "
        "cmd_vel_timeout_s, status_hz, publish_map_to_odom; also read as the node's private "
        "ROS parameters, ~rate_hz, ..., which win)",
        false, "", "FILE.ini", cmd);
    int code = cli::kOk;
    if (!cli::parse(cmd, inv, code))
    {
        return code;
    }
    rosbridge::BridgeSetup setup;
    if (configArg.isSet())
    {
        setup.settings = ui::NavigatorSettings::load(configArg.getValue());
        const core::IniFile ini(configArg.getValue());
        for (const auto& w : core::loadParams(setup.params, ini.cfg(), "ros", configArg.getValue()))
        {
            inv.err << w.str() << "\n";
        }
    }
    if (robotArg.isSet())
    {
        setup.settings.connection.robot = robotArg.getValue();
    }
    if (ptuArg.isSet())
    {
        setup.settings.connection.ptu = ptuArg.getValue();
    }
    if (cameraArg.isSet())
    {
        setup.settings.connection.camera = cameraArg.getValue();
    }
    if (mapArg.isSet())
    {
        setup.settings.map = mapArg.getValue();
    }
    setup.params.validate();
    // the namespace: --ns, else ROS's own (roslaunch's <group ns>: __ns:= or ROS_NAMESPACE)
    std::string ns = nsArg.getValue();
    if (!nsArg.isSet())
    {
        const char* env = std::getenv("ROS_NAMESPACE");
        ns = remappings.count("__ns") ? remappings.at("__ns") : (env ? env : "");
    }
    setup.ns = rosbridge::Frames::under(ns).prefix;
    if (!setup.ns.empty())
    {
        setup.ns.pop_back();  // ("robot0/" -> "robot0")
    }

    ros::M_string init = remappings;
    if (nsArg.isSet())
    {
        init["__ns"] = "/" + setup.ns;
    }
    ros::init(init, "marco_bridge", ros::init_options::NoSigintHandler);
    const std::atomic<bool>& stop = cli::stopOnSignals();
    // (roscpp waits for the master inside its calls, deaf to signals: waited for here instead)
    for (bool said = false; !stop && !ros::master::check();)
    {
        if (!said)
        {
            inv.err << inv.name << ": waiting for the ROS master at " << ros::master::getURI()
                    << "\n";
            said = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    if (stop)
    {
        return cli::kOk;
    }
    paramsFromServer(setup.params);
    {
        rosbridge::BridgeNode node(std::move(setup));
        while (!stop && ros::ok())
        {
            ros::spinOnce();
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }
    ros::shutdown();
    return cli::kOk;
}
}  // namespace

int main(int argc, char** argv)
{
    // ROS's arguments (NAME:=VALUE) for roscpp, the others for the command line
    ros::M_string remappings;
    std::vector<std::string> args;
    for (int k = 1; k < argc; ++k)
    {
        const std::string a = argv[k];
        const auto at = a.find(":=");
        if (at != std::string::npos && at > 0)
        {
            remappings[a.substr(0, at)] = a.substr(at + 2);
        }
        else
        {
            args.push_back(a);
        }
    }
    const cli::Invocation inv{"marco-ros-bridge", args, std::cout, std::cerr};
    return cli::guarded(inv, [&] { return bridgeMain(inv, remappings); });
}
