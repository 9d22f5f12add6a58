// SPDX-License-Identifier: BSD-3-Clause
// marco: the headless MARCO Navigator tool. Exit codes: 0 success, 2 bad input, 1 anything else
// (3: no path, for planning).
#include "Cli.h"

#include <cstring>
#include <iostream>

namespace
{
struct Command
{
    const char* group;
    const char* name;
    int (*run)(const marco::cli::Invocation&);
    const char* summary;
};

constexpr Command kCommands[] = {
    {"map", "info", marco::cli::mapInfo,
     "what a map holds (objects, bounds, free area, start, goals)"},
    {"map", "check", marco::cli::mapCheck,
     "exit 0 if a map is valid, 2 with file:line: message if not"},
    {"map", "render", marco::cli::mapRender, "draw a map to an image"},
    {"map", "convert", marco::cli::mapConvert, "convert between map formats"},
    {"map", "build", marco::cli::mapBuild,
     "build an occupancy grid from a recording's sonars (marco map build F.rawlog --out M)"},
    {"plan", "", marco::cli::plan,
     "plan a collision-free smooth path (marco plan WORLD --goal X,Y)"},
    {"run", "", marco::cli::run,
     "run an INI mission headless: plan, follow, behaviours; report, image, rawlog"},
    {"record", "", marco::cli::record,
     "record a robot as an MRPT rawlog (marco record --robot ADDR --out F)"},
    {"localize", "", marco::cli::localizeRawlog,
     "localise a recorded run on a map with the sonars (marco localize F.rawlog --map MAP)"},
    {"replay", "", marco::cli::replay, "play a rawlog as a robot and summarise it"},
    {"camera", "", marco::cli::camera,
     "grab frames from a camera source into PNG files (marco camera SOURCE --frames N --out D)"},
    {"ptu", "", marco::cli::ptu,
     "a pan-tilt head: status, pan DEG, tilt DEG, halt, sweep (marco ptu ADDRESS status)"},
    {"config", "write", marco::cli::configWrite, "write the default INI files"},
    {"bench", "map", marco::cli::benchMap, "time parsing and rasterising a generated world"},
    {"bench", "plan", marco::cli::benchPlan,
     "our planner against OMPL's PRM and MRPT's PlannerSimple2D"},
    {"bench", "sim", marco::cli::benchSim,
     "simulator speed and the Pioneer protocol's loopback round trip"},
    {"bench", "follow", marco::cli::benchFollow,
     "the path followers at 100 to 700 mm/s in the simulator"},
    {"bench", "session", marco::cli::benchSession,
     "the session's control loop: period and work at 10 and 50 Hz, snapshot cost"},
    {"bench", "camera", marco::cli::benchCamera,
     "the simulated camera's frames per second, with and without segmentation"},
    {"bench", "head", marco::cli::benchHead,
     "the pan-tilt protocol's loopback round trip and the camera against 60 FPS"},
    {"bench", "render", marco::cli::benchRender,
     "the navigation map's redraws per second against the sonar readings drawn"},
    {"bench", "mapping", marco::cli::benchMapping,
     "sonar maps of the office from the shipped exploration, scored against the truth"},
    {"bench", "localize", marco::cli::benchLocalize,
     "sonar localisation on the office against the simulator's ground truth"},
    {"bench", "ros", marco::cli::benchRos,
     "a fleet on ROS 1: odom and sonar messages a second and their latency, 1 to 16 robots"},
};

void usage(std::ostream& o, const char* group = nullptr)
{
    o << "usage: marco <command> <subcommand> [options]   (marco <command> <subcommand> "
         "--help)\n\n";
    for (const auto& c : kCommands)
    {
        if (group == nullptr || std::strcmp(group, c.group) == 0)
        {
            const std::string name =
                std::string(c.group) + (c.name[0] ? std::string(" ") + c.name : "");
            o << "  marco " << name << std::string(name.size() < 17 ? 17 - name.size() : 1, ' ')
              << c.summary << "\n";
        }
    }
    o << "\nExit codes: 0 success, 2 bad input, 3 no path found, 1 anything else.\n";
}
}  // namespace

int main(int argc, char** argv)
{
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)
    {
        usage(argc < 2 ? std::cerr : std::cout);
        return argc < 2 ? marco::cli::kBadInput : marco::cli::kOk;
    }
    if (std::strcmp(argv[1], "--version") == 0)
    {
        std::cout << "marco " << MARCO_VERSION << "\n";
        return marco::cli::kOk;
    }
    bool groupKnown = false;
    for (const auto& c : kCommands)
    {
        if (std::strcmp(argv[1], c.group) != 0)
        {
            continue;
        }
        groupKnown = true;
        const bool single = c.name[0] == '\0';  // a command without subcommands
        if (single || (argc >= 3 && std::strcmp(argv[2], c.name) == 0))
        {
            const int first = single ? 2 : 3;
            const marco::cli::Invocation inv{
                std::string("marco ") + c.group + (single ? "" : std::string(" ") + c.name),
                std::vector<std::string>(argv + first, argv + argc), std::cout, std::cerr};
            return c.run(inv);
        }
    }
    if (groupKnown)
    {
        const bool help =
            argc >= 3 && (std::strcmp(argv[2], "--help") == 0 || std::strcmp(argv[2], "-h") == 0);
        if (!help)
        {
            std::cerr << "marco " << argv[1] << ": unknown subcommand"
                      << (argc >= 3 ? std::string(" '") + argv[2] + "'" : std::string()) << "\n\n";
        }
        usage(help ? std::cout : std::cerr, argv[1]);
        return help ? marco::cli::kOk : marco::cli::kBadInput;
    }
    std::cerr << "marco: unknown command '" << argv[1] << "'\n\n";
    usage(std::cerr);
    return marco::cli::kBadInput;
}
