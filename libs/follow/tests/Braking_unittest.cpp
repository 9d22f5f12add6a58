// SPDX-License-Identifier: BSD-3-Clause
// What the braking counter counts: dips of the commanded speed that the path's bends and the
// goal do not explain, once per dip, however gradual.
#include <gtest/gtest.h>
#include <marco/follow/Braking.h>

#include <cmath>

using namespace marco;
using mrpt::math::TPoint2D;

namespace
{
/** A straight 10 m along x, then a quarter circle of radius r to the left, then 10 m along y. */
std::vector<TPoint2D> straightBendStraight(double r)
{
    std::vector<TPoint2D> p;
    for (int i = 0; i <= 100; ++i)
    {
        p.emplace_back(0.1 * i, 0.0);
    }
    for (int i = 1; i <= 90; ++i)
    {
        const double a = M_PI / 2 * i / 90.0;
        p.emplace_back(10.0 + r * std::sin(a), r * (1 - std::cos(a)));
    }
    for (int i = 1; i <= 100; ++i)
    {
        p.emplace_back(10.0 + r, r + 0.1 * i);
    }
    return p;
}

/** Feeds speeds(s) along the path every 5 cm of arc length; returns the events counted. */
template <class SpeedAt>
int countAlong(const std::vector<TPoint2D>& path, SpeedAt speedAt)
{
    follow::PathBrakingCounter counter(path);
    double s = 0;
    for (std::size_t i = 1; i < path.size(); ++i)
    {
        const double step = (path[i] - path[i - 1]).norm();
        for (double t = 0; t < step; t += 0.05)
        {
            const TPoint2D where = path[i - 1] + (path[i] - path[i - 1]) * (t / step);
            counter.add(speedAt(s + t), where);
        }
        s += step;
    }
    return counter.count();
}
}  // namespace

TEST(PathSpeedLimit, BendsAndTheGoal)
{
    const auto path = straightBendStraight(1.0);
    const follow::PathSpeedLimit limit(path, 0.4, 0.3);
    const double bendStart = 10.0, bendEnd = 10.0 + M_PI / 2, length = limit.length();
    EXPECT_NEAR(length, 20.0 + M_PI / 2, 1e-3);
    EXPECT_GT(limit.at(3.0), 2.0) << "no limit on a straight far from anything";
    EXPECT_NEAR(limit.at(0.5 * (bendStart + bendEnd)), std::sqrt(0.4 * 1.0), 0.02)
        << "sqrt(a r) in the bend";
    // slowing ahead of the bend at 0.3 m/s2, for its full limit 0.1 m in (half the window)
    EXPECT_NEAR(limit.at(bendStart - 1.1), std::sqrt(0.4 + 2 * 0.3 * 1.2), 0.02);
    EXPECT_NEAR(limit.at(length - 0.5), std::sqrt(2 * 0.3 * 0.5), 1e-6) << "and to rest at the end";
    EXPECT_NEAR(limit.at(length), 0.0, 1e-9);
}

TEST(PathBrakingCounter, CountsEachDipOnceWhetherSuddenOrGradual)
{
    const auto path = straightBendStraight(1.0);
    const follow::PathSpeedLimit limit(path);
    const double cruise = 0.7;
    // as fast as the path allows: no braking, although it slows from 0.7 to 0.63 m/s in the bend
    EXPECT_EQ(countAlong(path,
                         [&](double s) {
                             return std::min({cruise, limit.at(s), 0.1 + s});
                         }),
              0);
    // a gradual slowdown over 2 m (40 cycles of 5 cm) down to half speed, and back: one event
    const auto gradual = [&](double s)
    {
        const double dip = std::clamp(1.0 - std::abs(s - 5.0) / 2.0, 0.0, 1.0);
        return std::min({cruise * (1 - 0.5 * dip), limit.at(s), 0.1 + s});
    };
    EXPECT_EQ(countAlong(path, gradual), 1);
    // a sudden stop for 20 cm on the second straight, and a 10 % wobble (not a dip): one event
    const auto sudden = [&](double s)
    {
        const double v = std::min({cruise, limit.at(s), 0.1 + s});
        if (s > 15.0 && s < 15.2)
        {
            return 0.0;
        }
        return s > 3.0 && s < 4.0 ? 0.9 * v : v;
    };
    EXPECT_EQ(countAlong(path, sudden), 1);
    // slowing at each of five "control points" on the first straight (each to 40 % over 0.5 m,
    // like the thesis' follower): five events
    const auto controlPoints = [&](double s)
    {
        const double toPoint = std::abs(std::fmod(s, 2.0) - 1.0);  // points at 1, 3, 5, 7, 9 m
        const double v = s < 10.0 ? cruise * std::clamp(0.4 + 1.2 * toPoint, 0.4, 1.0) : cruise;
        return std::min({v, limit.at(s), 0.1 + s});
    };
    EXPECT_EQ(countAlong(path, controlPoints), 5);
}

TEST(PathBrakingCounter, SlowingMoreThanTheBendAsksIsBraking)
{
    const auto path = straightBendStraight(0.5);
    const follow::PathSpeedLimit limit(path);
    // within the bend's limit (0.45 m/s, 36 % below the cruise): no braking, where the dip
    // alone (BrakingCounter on the bare speed) would count one
    const auto withinLimit = [&](double s) { return std::min({0.7, limit.at(s), 0.1 + s}); };
    EXPECT_EQ(countAlong(path, withinLimit), 0);
    follow::BrakingCounter bare;
    for (double s = 0; s < limit.length(); s += 0.05)
    {
        bare.add(withinLimit(s), limit.length() - s);
    }
    EXPECT_EQ(bare.count(), 1);
    // through the bend at 60 % of its limit, from a cruise above it
    EXPECT_EQ(countAlong(path,
                         [&](double s)
                         {
                             const double v = std::min({0.7, limit.at(s), 0.1 + s});
                             return s > 10.0 && s < 10.0 + M_PI / 4 ? 0.6 * v : v;
                         }),
              1);
    // the same slowdown within the last metre is arriving, not braking
    const double length = limit.length();
    EXPECT_EQ(countAlong(path,
                         [&](double s)
                         {
                             const double v = std::min({0.7, limit.at(s), 0.1 + s});
                             return s > length - 0.9 ? 0.5 * v : v;
                         }),
              0);
}
