// SPDX-License-Identifier: BSD-3-Clause
// MRPT's reactive navigator drives the simulator through follow::NavInterface, seeing only the
// sonars: the Robot interface is shaped for it. Simulated time throughout.
#include <gtest/gtest.h>
#include <marco/follow/NavInterface.h>
#include <marco/sim/Simulator.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/nav/reactive/CReactiveNavigationSystem.h>

#include <filesystem>

using namespace marco;

namespace
{
struct Outcome
{
    bool reached{false};
    std::uint64_t collisions{0};
    mrpt::math::TPose2D end;
};

/** MRPT's navigator, with its stock INI, from (1, 2) to (6.5, 2) round a crate, by sonar. */
Outcome navigate(const std::string& ini, std::uint64_t seed)
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 8, 4);
    w.objects.push_back(map::rectangleObject("crate", map::ObjectCode::Fixed, 3.5, 1.5, 0.4, 1.0));
    sim::SimParams p;
    p.resolution = 0.02;
    p.seed = seed;
    sim::Simulator sim(w, p, mrpt::math::TPose2D(1.0, 2.0, 0));
    follow::NavInterface robot(sim);
    robot.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    mrpt::nav::CReactiveNavigationSystem nav(robot, /*enableConsoleOutput=*/false,
                                             /*enableLogFile=*/false);
    nav.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    mrpt::config::CConfigFile cfg(ini);
    nav.loadConfigFile(cfg);
    const auto cache = std::filesystem::path(::testing::TempDir()) / "marco_ptg_cache";
    std::filesystem::create_directories(cache);
    nav.params_abstract_ptg_navigator.ptg_cache_files_directory = cache.string();
    nav.changeRobotCircularShapeRadius(0.3);
    nav.initialize();
    mrpt::nav::CAbstractNavigator::TNavigationParams target;
    target.target.target_coords = mrpt::math::TPose2D(6.5, 2.0, 0);
    target.target.targetAllowedDistance = 0.4;
    nav.navigate(&target);
    bool started = false;
    for (int k = 0; k < 1200; ++k)  // at most 60 s
    {
        sim.update(0.05);
        nav.navigationStep();
        started = started || nav.getCurrentState() == mrpt::nav::CAbstractNavigator::NAVIGATING;
        if (started && nav.getCurrentState() != mrpt::nav::CAbstractNavigator::NAVIGATING)
        {
            break;
        }
    }
    const auto gt = sim.groundTruth();
    return {nav.getCurrentState() == mrpt::nav::CAbstractNavigator::IDLE &&
                std::hypot(gt.x - 6.5, gt.y - 2.0) < 0.6,
            sim.collisions(), gt};
}
}  // namespace

TEST(ReactiveNav, MrptsNavigatorReachesATargetRoundAnObstacle)
{
    const std::string ini = "/usr/share/mrpt/config_files/navigation-ptgs/reactive2d_config.ini";
    // mrpt-common is one of the dependencies `make` installs: without it the setup is broken
    ASSERT_TRUE(std::filesystem::exists(ini))
        << ini << " is missing: run scripts/install-deps.sh (mrpt-common)";
    // sonar-only reactive navigation is not perfect: over six seeded runs (measured: five
    // reach it), it must never touch the crate and must nearly always get there
    int reached = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed)
    {
        const Outcome o = navigate(ini, seed);
        EXPECT_EQ(o.collisions, 0u)
            << "seed " << seed << ", at (" << o.end.x << ", " << o.end.y << ")";
        reached += o.reached;
    }
    EXPECT_GE(reached, 5);
}
