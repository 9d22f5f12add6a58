// SPDX-License-Identifier: BSD-3-Clause
// The runner in fake time: the clock is a number the steps and the sleeper move on.
#include <marco/core/Params.h>
#include <marco/pacing/RealTimeRunner.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <future>
#include <limits>
#include <string>
#include <thread>
#include <vector>

using namespace marco;
using pacing::CycleTiming;
using pacing::Overrun;
using pacing::RealTimeRunner;
using pacing::RunnerParams;
using pacing::RunStats;
using pacing::StopSignal;

namespace
{
constexpr double kOrigin = 1000.0;  // s, an arbitrary epoch of the fake clock
constexpr double kTol = 1e-9;       // s, rounding of the fake clock's sums

/** A fake clock and its sleeper: sleeping jumps to the deadline at once. */
struct FakeTime
{
    double now{kOrigin};
    int sleeps{0};

    RealTimeRunner runner(const RunnerParams& p)
    {
        return RealTimeRunner(
            p, [this] { return now; },
            [this](double deadline, StopSignal&)
            {
                ++sleeps;
                now = std::max(now, deadline);
            });
    }
};

RunnerParams params(double period_s, Overrun overrun = Overrun::CatchUp, double max_lag_s = 0)
{
    RunnerParams p;
    p.period_s = period_s;
    p.overrun = overrun;
    p.max_lag_s = max_lag_s;
    return p;
}

/** Runs one cycle per entry of work (s each step takes) and returns the cycles' timings. */
std::vector<CycleTiming> runWork(FakeTime& time, RealTimeRunner& runner,
                                 const std::vector<double>& work)
{
    runner.keepTimings(true, work.size());
    std::size_t done = 0;
    runner.run([&](const CycleTiming&) { time.now += work[done++]; },
               [&] { return done == work.size(); });
    return runner.timings();
}

std::vector<double> starts(const std::vector<CycleTiming>& cycles)
{
    std::vector<double> out;
    for (const auto& c : cycles)
    {
        out.push_back(c.start - kOrigin);
    }
    return out;
}

void expectNear(const std::vector<double>& actual, const std::vector<double>& expected)
{
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < actual.size(); ++i)
    {
        EXPECT_NEAR(actual[i], expected[i], kTol) << "at " << i;
    }
}
}  // namespace

TEST(RealTimeRunner, CyclesStartOnePeriodApartWhateverTheirWork)
{
    FakeTime time;
    auto runner = time.runner(params(0.1));
    const auto cycles = runWork(time, runner, {0.02, 0.07, 0.0, 0.099, 0.05});
    expectNear(starts(cycles), {0, 0.1, 0.2, 0.3, 0.4});
    for (std::size_t k = 0; k < cycles.size(); ++k)
    {
        EXPECT_EQ(cycles[k].index, k);
        EXPECT_NEAR(cycles[k].scheduled, cycles[k].start, kTol);
    }
    EXPECT_NEAR(cycles[1].work, 0.07, kTol);
    const RunStats s = runner.stats();
    EXPECT_EQ(s.cycles, 5u);
    EXPECT_EQ(s.overruns, 0u);
    EXPECT_EQ(s.skipped, 0u);
    EXPECT_NEAR(s.period.min, 0.1, kTol);
    EXPECT_NEAR(s.period.max, 0.1, kTol);
    // the work is {0, 0.02, 0.05, 0.07, 0.099} sorted
    EXPECT_NEAR(s.work.min, 0.0, kTol);
    EXPECT_NEAR(s.work.median, 0.05, kTol);
    EXPECT_NEAR(s.work.max, 0.099, kTol);
    EXPECT_EQ(time.sleeps, 4);  // between cycles; none after the last
}

TEST(RealTimeRunner, ThePeriodDoesNotDriftOverALongRun)
{
    FakeTime time;
    auto runner = time.runner(params(0.01));
    const auto cycles = runWork(time, runner, std::vector<double>(100000, 0.003));
    EXPECT_NEAR(cycles.back().start - kOrigin, 999.99, 1e-6);
}

TEST(RealTimeRunner, CatchUpRunsTheDueCyclesBackToBack)
{
    FakeTime time;
    auto runner = time.runner(params(0.1));
    // the second cycle takes 0.35 s: the ones due at 0.2, 0.3 and 0.4 s run at its end
    const auto cycles = runWork(time, runner, {0, 0.35, 0, 0, 0, 0});
    expectNear(starts(cycles), {0, 0.1, 0.45, 0.45, 0.45, 0.5});
    for (std::size_t k = 0; k < cycles.size(); ++k)
    {
        EXPECT_EQ(cycles[k].index, k);
    }
    const RunStats s = runner.stats();
    EXPECT_EQ(s.overruns, 3u);  // the long cycle, then the two that ended after 0.3 and 0.4 s
    EXPECT_EQ(s.skipped, 0u);
    EXPECT_NEAR(s.worst_lag, 0.25, kTol);
    EXPECT_NEAR(s.lag.max, 0.25, kTol);
    EXPECT_NEAR(s.lag.min, 0.0, kTol);
    EXPECT_NEAR(s.period.min, 0.0, kTol);
    EXPECT_NEAR(s.period.max, 0.35, kTol);
    EXPECT_EQ(time.sleeps, 5);  // also where the next cycle was already due
}

TEST(RealTimeRunner, SkipDropsTheCyclesAlreadyDue)
{
    FakeTime time;
    auto runner = time.runner(params(0.1, Overrun::Skip));
    const auto cycles = runWork(time, runner, {0, 0.35, 0, 0});
    expectNear(starts(cycles), {0, 0.1, 0.5, 0.6});
    EXPECT_EQ(cycles[2].index, 5u);
    EXPECT_EQ(cycles[3].index, 6u);
    const RunStats s = runner.stats();
    EXPECT_EQ(s.cycles, 4u);
    EXPECT_EQ(s.overruns, 1u);
    EXPECT_EQ(s.skipped, 3u);
    EXPECT_NEAR(s.worst_lag, 0.0, kTol);
}

TEST(RealTimeRunner, SkipCatchesUpALagUpToMaxLag)
{
    const std::vector<double> work = {0, 0.35, 0, 0, 0, 0};
    {
        // 0.25 s late, 0.3 s tolerated: as CatchUp
        FakeTime time;
        auto runner = time.runner(params(0.1, Overrun::Skip, 0.3));
        expectNear(starts(runWork(time, runner, work)), {0, 0.1, 0.45, 0.45, 0.45, 0.5});
        EXPECT_EQ(runner.stats().skipped, 0u);
    }
    {
        FakeTime time;
        auto runner = time.runner(params(0.1, Overrun::Skip, 0.2));
        expectNear(starts(runWork(time, runner, work)), {0, 0.1, 0.5, 0.6, 0.7, 0.8});
        EXPECT_EQ(runner.stats().skipped, 3u);
    }
}

TEST(RealTimeRunner, SpeedScalesTheWallPeriod)
{
    for (const auto& [speed, wall] :
         std::vector<std::pair<double, double>>{{2.0, 0.025}, {0.5, 0.1}})
    {
        FakeTime time;
        RunnerParams p = params(0.05);
        p.speed = speed;
        EXPECT_NEAR(p.wallPeriod(), wall, kTol);
        auto runner = time.runner(p);
        expectNear(starts(runWork(time, runner, {0.01, 0.01, 0.01})), {0, wall, 2 * wall});
    }
}

TEST(RealTimeRunner, SpeedZeroRunsUnpaced)
{
    FakeTime time;
    RunnerParams p = params(0.05);
    p.speed = 0;
    auto runner = time.runner(p);
    const auto cycles = runWork(time, runner, {0.2, 0.01, 0.3});
    expectNear(starts(cycles), {0, 0.2, 0.21});
    EXPECT_NEAR(cycles[2].scheduled, cycles[2].start, kTol);
    EXPECT_EQ(time.sleeps, 0);
    EXPECT_EQ(runner.stats().overruns, 0u);
}

TEST(RealTimeRunner, AskedToStopWhileWaitingItStopsAtOnce)
{
    // the clock never moves: only the stop request ends the wait
    std::promise<void> stepped;
    RealTimeRunner runner(
        params(1.0), [] { return kOrigin; }, [](double, StopSignal& stop) { stop.wait(); });
    int steps = 0;
    std::thread loop(
        [&]
        {
            runner.run(
                [&](const CycleTiming&)
                {
                    if (++steps == 1)
                    {
                        stepped.set_value();
                    }
                });
        });
    stepped.get_future().wait();
    runner.requestStop();
    loop.join();
    EXPECT_EQ(steps, 1);
    EXPECT_EQ(runner.stats().cycles, 1u);
    EXPECT_TRUE(runner.stopRequested());
}

TEST(RealTimeRunner, AStopRequestWakesTheSteadyClockSleeper)
{
    // an hour's period: the run ends only because the request wakes the wait
    std::promise<void> stepped;
    RealTimeRunner runner(params(3600.0));
    std::thread loop([&] { runner.run([&](const CycleTiming&) { stepped.set_value(); }); });
    stepped.get_future().wait();
    runner.requestStop();
    loop.join();
    EXPECT_EQ(runner.stats().cycles, 1u);
}

TEST(RealTimeRunner, AStopBeforeTheRunRunsNoCycle)
{
    FakeTime time;
    auto runner = time.runner(params(0.1));
    runner.requestStop();
    int steps = 0;
    EXPECT_EQ(runner.run([&](const CycleTiming&) { ++steps; }).cycles, 0u);
    EXPECT_EQ(steps, 0);
}

TEST(RealTimeRunner, ShouldStopIsAskedWhileTheSleeperReturnsEarly)
{
    // a sleeper that waits in 10 ms slices, as a server polling its sockets
    double now = kOrigin;
    int slices = 0;
    RealTimeRunner runner(
        params(0.1), [&] { return now; },
        [&](double deadline, StopSignal&)
        {
            ++slices;
            now = std::min(deadline, now + 0.01);
        });
    int steps = 0;
    runner.run([&](const CycleTiming&) { ++steps; }, [&] { return slices == 3; });
    EXPECT_EQ(steps, 1);
    EXPECT_NEAR(now - kOrigin, 0.03, kTol);
}

TEST(RealTimeRunner, TimingsAreKeptOnlyOnRequest)
{
    FakeTime time;
    auto runner = time.runner(params(0.1));
    int steps = 0;
    const RunStats s = runner.run(
        [&](const CycleTiming&)
        {
            ++steps;
            time.now += 0.2;
        },
        [&] { return steps == 3; });
    EXPECT_EQ(s.cycles, 3u);
    EXPECT_EQ(s.overruns, 3u);
    EXPECT_NEAR(s.worst_lag, 0.2, kTol);  // the third cycle: due at 0.2 s, started at 0.4 s
    EXPECT_TRUE(runner.timings().empty());
    EXPECT_EQ(s.period.max, 0.0);  // spreads need the timings
}

TEST(RealTimeRunner, CpuWorkCountsTheThreadsComputingNotItsWaiting)
{
    FakeTime time;
    auto runner = time.runner(params(1.0));
    runner.keepTimings(true, 2);
    int done = 0;
    runner.run(
        [&](const CycleTiming&)
        {
            if (done++ == 0)
            {
                time.now += 0.5;  // a step that waits half a second on the clock, computing nothing
                return;
            }
            const double from = RealTimeRunner::threadCpuNow();
            while (RealTimeRunner::threadCpuNow() - from < 0.002)
            {
                // computing: 2 ms of this thread's CPU time
            }
        },
        [&] { return done == 2; });
    const auto& cycles = runner.timings();
    ASSERT_EQ(cycles.size(), 2u);
    EXPECT_NEAR(cycles[0].work, 0.5, kTol);
    EXPECT_LT(cycles[0].work_cpu, 0.25);  // the wait is not CPU time
    EXPECT_GE(cycles[1].work_cpu, 0.002);
    EXPECT_EQ(runner.stats().work_cpu.max, std::max(cycles[0].work_cpu, cycles[1].work_cpu));
}

TEST(RealTimeRunner, TheMedianOfAnEvenCountIsTheMeanOfTheMiddleTwo)
{
    FakeTime time;
    auto runner = time.runner(params(1.0));
    runWork(time, runner, {0.4, 0.1, 0.3, 0.2});
    EXPECT_NEAR(runner.stats().work.median, 0.25, kTol);
}

TEST(RealTimeRunner, BadParamsAndMissingFunctionsAreRefused)
{
    const auto refuses = [](const RunnerParams& p, const std::string& key)
    {
        try
        {
            RealTimeRunner r(p);
            ADD_FAILURE() << "accepted a bad " << key;
        }
        catch (const core::ParamError& e)
        {
            EXPECT_EQ(e.key(), key);
        }
    };
    refuses(params(0), "period_s");
    refuses(params(std::numeric_limits<double>::infinity()), "period_s");
    refuses(params(0.1, Overrun::Skip, -1), "max_lag_s");
    RunnerParams p;
    p.speed = -1;
    refuses(p, "speed");
    EXPECT_THROW(RealTimeRunner(RunnerParams{}, {}, &RealTimeRunner::sleepOnSteadyClock),
                 std::invalid_argument);
}

TEST(RealTimeRunner, ParamsRoundTripThroughIni)
{
    RunnerParams p = params(0.02, Overrun::Skip, 0.1);
    p.speed = 3;
    const std::string ini = core::paramsToIni(p, "pacing");
    EXPECT_NE(ini.find("overrun = skip"), std::string::npos);
    const mrpt::config::CConfigFileMemory cfg(ini);
    RunnerParams loaded;
    core::loadParams(loaded, cfg, "pacing");
    EXPECT_EQ(loaded.period_s, 0.02);
    EXPECT_EQ(loaded.speed, 3.0);
    EXPECT_EQ(loaded.overrun, Overrun::Skip);
    EXPECT_EQ(loaded.max_lag_s, 0.1);
    EXPECT_EQ(core::paramKeys<RunnerParams>().size(), 4u);
}
