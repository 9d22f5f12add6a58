// SPDX-License-Identifier: BSD-3-Clause
// marco bench mapping: the shipped exploration (share/missions/office_explore.ini: a blank map,
// the office simulated, explore.lua with keep_off and avoid_collision, five minutes) for each
// seed, recorded (its explorer driving to the frontier of the map it builds live), and mapped
// from its rawlog with the echoes placed by the odometry, the odometry calibrated on the run's
// own echoes, the ground truth and the sonar localiser on the office; each map scored against
// the office; the time of a frontier search.
// Also run by `marco bench localize` (the targets are there).
#include "Cli.h"

#include <marco/core/Paths.h>
#include <marco/core/Statistics.h>
#include <marco/core/TextParse.h>
#include <marco/map/MapLoader.h>
#include <marco/mapping/Frontier.h>
#include <marco/mapping/MapScore.h>
#include <marco/mapping/RawlogMapping.h>
#include <marco/mission/Mission.h>
#include <marco/rawlog/ReplayRobot.h>
#include <tclap/CmdLine.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

namespace marco::cli
{
namespace
{
std::string pct(double share, int width = 9)
{
    std::ostringstream o;
    o << std::setw(width) << core::formatNumber(share * 100, 1) + " %";
    return o.str();
}
}  // namespace

void benchMappingTable(std::ostream& o, int seeds)
{
    const std::string missionPath =
        core::dataPath("missions", "office_explore.ini", MARCO_MISSIONS_DIR);
    core::Diagnostics warnings;
    mission::MissionSpec base = mission::loadMission(missionPath, warnings);
    const std::string officePath = core::dataPath("maps", "office/office.map", MARCO_MAPS_DIR);
    const map::Raster office = map::rasterize(map::loadMapOrThrow(officePath, {}, warnings));
    const auto scratch = std::filesystem::temp_directory_path() /
                         ("marco_bench_mapping_" + std::to_string(::getpid()));
    std::filesystem::create_directories(scratch);

    o << "sonar mapping: " << missionPath << " (" << core::formatNumber(base.time_limit_s, 0)
      << " s of exploration), the map built offline from its rawlog, scored against the office "
         "on 50 mm cells\n"
      << "targets: walls found within 150 mm >= 85 %, free floor marked occupied <= 5 %\n"
      << std::left << std::setw(6) << "seed" << std::setw(14) << "poses" << std::right
      << std::setw(11) << "travelled" << std::setw(9) << "echoes" << std::setw(9) << "walls"
      << std::setw(9) << "false" << std::setw(10) << "explored"
      << "   targets\n";
    constexpr mapping::PoseSource kSources[] = {
        mapping::PoseSource::Odometry, mapping::PoseSource::Calibrated,
        mapping::PoseSource::GroundTruth, mapping::PoseSource::Localized};
    struct Summary
    {
        int met{0};
        double walls{0}, falses{0};
    };
    Summary summary[std::size(kSources)];
    std::vector<double> frontierMs;  // the explorer's frontier search on each live map at the end
    int runsTouching = 0;            // runs in which the robot bumped into something
    std::uint64_t contacts = 0;
    for (int seed = 1; seed <= seeds; ++seed)
    {
        mission::MissionSpec spec = base;
        spec.seed = static_cast<std::uint64_t>(seed);
        spec.sim.seed = spec.seed;
        spec.report.clear();
        spec.image.clear();
        // (the mission's live map, by odometry, is the one its explorer plans its trips on; it
        // is not written: the maps scored are built offline below, once per pose source)
        spec.rawlog = (scratch / ("explore_" + std::to_string(seed) + ".rawlog")).string();
        spec.mapping.poses = mapping::PoseSource::Odometry;  // (the same live map, no rebuild)
        const mission::MissionReport report = mission::runMission(spec);
        runsTouching += report.collisions > 0 ? 1 : 0;
        contacts += report.collisions;
        if (report.built_map && report.built_map->grid && spec.start)
        {
            for (int call = 0; call < 5; ++call)
            {
                const auto t = std::chrono::steady_clock::now();
                (void)mapping::wayToFrontier(*report.built_map->grid, spec.start->translation());
                frontierMs.push_back(
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t)
                        .count());
            }
        }
        for (std::size_t k = 0; k < std::size(kSources); ++k)
        {
            const mapping::PoseSource source = kSources[k];
            rawlog::ReplayRobot replay(rawlog::readRawlog(spec.rawlog));
            const mrpt::math::TPose2D start = replay.state().odometry;
            mapping::MappingParams mp = spec.mapping;
            mp.poses = source;
            mapping::SonarMapper mapper(mp);
            std::optional<localize::Localizer> localizer;
            if (source == mapping::PoseSource::Localized)
            {
                localizer.emplace(office, spec.localization);
                localizer->track(start);
            }
            const auto built = mapping::buildFromRecording(replay, replay.duration(), mapper,
                                                           localizer ? &*localizer : nullptr);
            const mapping::MapScore s =
                mapping::scoreMap(mapper.finalMap(), office, start.translation());
            const bool met = s.wallShare() >= 0.85 && s.falseShare() <= 0.05;
            summary[k].met += met ? 1 : 0;
            summary[k].walls += s.wallShare() / seeds;
            summary[k].falses += s.falseShare() / seeds;
            o << std::left << std::setw(6) << seed << std::setw(14)
              << mapping::poseSourceName(source) << std::right << std::setw(9)
              << core::formatNumber(report.path_length_mm / 1000, 1) << " m" << std::setw(9)
              << built.echoes << pct(s.wallShare()) << pct(s.falseShare())
              << pct(s.exploredShare(), 10) << "   " << (met ? "met" : "NOT met");
            if (built.calibration)
            {
                o << " (the odometry's turns found "
                  << core::formatNumber((built.calibration->turn_scale - 1) * 100, 2)
                  << " % too large)";
            }
            o << "\n";
        }
    }
    for (std::size_t k = 0; k < std::size(kSources); ++k)
    {
        o << (k == 0 ? "summary: " : "         ") << std::left << std::setw(13)
          << mapping::poseSourceName(kSources[k]) << std::right << "met on " << summary[k].met
          << " of " << seeds << " seeds; on average walls " << pct(summary[k].walls, 0)
          << ", false " << pct(summary[k].falses, 0) << "\n";
    }
    o << "contacts: the robot bumped into something on " << runsTouching << " of " << seeds
      << " runs (" << contacts << " contacts in all)\n";
    if (!frontierMs.empty())
    {
        o << "frontier search (mapping.frontier(), asked every 2 s on the loop's thread) on each "
             "live map at the end, from the start: median "
          << core::formatNumber(core::nearestRank(frontierMs, 0.5), 1) << " ms, at most "
          << core::formatNumber(core::nearestRank(frontierMs, 1.0), 1) << " ms ("
          << frontierMs.size() << " searches)\n";
    }
    std::filesystem::remove_all(scratch);
}

int benchMapping(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Sonar mapping: the shipped exploration of the office on a blank map, for each "
                "seed, mapped from its rawlog with the odometry, the odometry calibrated on the "
                "run's "
                "echoes, the ground truth and the sonar localiser's poses, each map scored "
                "against the office.",
                ' ', MARCO_VERSION);
            TCLAP::ValueArg<int> seeds("", "seeds", "Seeds 1 to N (default 20)", false, 20, "N",
                                       cmd);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            if (seeds.getValue() < 1 || seeds.getValue() > 100)
            {
                inv.err << inv.name << ": --seeds must be 1 to 100\n";
                return kBadInput;
            }
            benchMappingTable(inv.out, seeds.getValue());
            return kOk;
        });
}

}  // namespace marco::cli
