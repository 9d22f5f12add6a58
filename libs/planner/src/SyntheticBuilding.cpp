// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/TextParse.h>
#include <marco/planner/SyntheticBuilding.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

namespace marco::planner
{
namespace
{
using mrpt::math::TPoint2D;
using Gap = std::pair<double, double>;  //!< an opening along a wall, m from its start

class Builder
{
public:
    explicit Builder(std::uint64_t seed) : m_rng(seed) {}

    double uniform(double a, double b)
    {
        return std::uniform_real_distribution<double>(a, b)(m_rng);
    }
    double normal(double sigma) { return std::normal_distribution<double>(0.0, sigma)(m_rng); }
    std::mt19937_64& rng() { return m_rng; }

    /** A wall from a to b with openings, as pieces of 0.8 to 2.6 m whose ends are a few
     *  millimetres off the line (lines fitted to scans never quite meet). */
    void wall(const TPoint2D& a, const TPoint2D& b, std::vector<Gap> gaps = {})
    {
        const double length = (b - a).norm();
        const TPoint2D u = (b - a) * (1.0 / length), n(-u.y, u.x);
        std::sort(gaps.begin(), gaps.end());
        double t = 0;
        gaps.emplace_back(length, length);
        for (const auto& [g0, g1] : gaps)
        {
            while (t < g0 - 0.05)
            {
                const double end = std::min(g0, t + uniform(0.8, 2.6));
                const TPoint2D p = a + u * t + n * normal(0.004),
                               q = a + u * end + n * normal(0.004);
                world.segments.push_back({p, q});
                t = end;
            }
            t = std::max(t, g1);
        }
    }
    void box(double x, double y, double w, double h)
    {
        const TPoint2D c[4] = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
        for (int k = 0; k < 4; ++k)
        {
            world.segments.push_back({c[k], c[(k + 1) % 4]});
        }
    }

    map::World world;

private:
    std::mt19937_64 m_rng;
};
}  // namespace

map::World syntheticBuilding(const SyntheticBuildingParams& params)
{
    Builder b(params.seed);
    const double W = params.width, L = params.length;
    const double cx0 = 0.5 * W - 1.1, cx1 = 0.5 * W + 1.1;  // the corridor down the length
    const double yc0 = 0.5 * L - 1.0, yc1 = 0.5 * L + 1.0;  // the cross corridor
    const double door = 1.0;

    // outer walls: an entrance at each end of both corridors
    b.wall({0, 0}, {W, 0}, {{0.5 * W - 0.8, 0.5 * W + 0.8}});
    b.wall({0, L}, {W, L}, {{0.5 * W - 0.8, 0.5 * W + 0.8}});
    b.wall({0, 0}, {0, L}, {{yc0 + 0.2, yc1 - 0.2}});
    b.wall({W, 0}, {W, L}, {{yc0 + 0.2, yc1 - 0.2}});
    // the cross corridor's walls, on both sides of the main one
    for (const double y : {yc0, yc1})
    {
        b.wall({0, y}, {cx0, y});
        b.wall({cx1, y}, {W, y});
    }

    // rooms on both sides of the corridor, in the two halves either side of the cross corridor
    struct Room
    {
        double x0, x1, y0, y1;
    };
    std::vector<Room> rooms;
    for (const auto& [x0, x1, corridorX] : {std::tuple{0.0, cx0, cx0}, std::tuple{cx1, W, cx1}})
    {
        std::vector<Gap> corridorDoors;
        for (const auto& [h0, h1] : {Gap{0.0, yc0}, Gap{yc1, L}})
        {
            double y = h0;
            while (y < h1 - 0.5)
            {
                double next = y + b.uniform(3.5, 6.0);
                if (next > h1 - 3.0)
                {
                    next = h1;
                }
                rooms.push_back({x0, x1, y, next});
                const double d = b.uniform(y + 0.4, next - door - 0.4);
                corridorDoors.emplace_back(d, d + door);
                if (next < h1)
                {
                    // the wall to the next room, with a door to it in one room out of three
                    std::vector<Gap> gaps;
                    if (b.uniform(0, 1) < 0.33)
                    {
                        const double g = b.uniform(0.5, x1 - x0 - door - 0.5);
                        gaps.emplace_back(g, g + door);
                    }
                    b.wall({x0, next}, {x1, next}, gaps);
                }
                y = next;
            }
        }
        corridorDoors.emplace_back(yc0, yc1);  // the junction with the cross corridor
        b.wall({corridorX, 0}, {corridorX, L}, corridorDoors);
    }

    // furniture: desks along the walls, cabinets, and chairs (points only)
    std::vector<std::pair<TPoint2D, double>> chairs;  // centre, radius
    for (const Room& r : rooms)
    {
        const int desks = 1 + static_cast<int>(b.uniform(0, 2.99));
        for (int k = 0; k < desks; ++k)
        {
            const double w = b.uniform(0.8, 1.6), h = b.uniform(0.6, 0.8);
            const double x = b.uniform(r.x0 + 0.6, r.x1 - w - 0.6),
                         y = b.uniform(r.y0 + 0.6, r.y1 - h - 0.6);
            b.box(x, y, w, h);
            chairs.emplace_back(TPoint2D(x + 0.5 * w, y - 0.45), 0.25);
        }
    }

    // laser points along every segment (by length), a tenth of them round the chairs
    auto& segments = b.world.segments;
    std::vector<double> lengths;
    for (const auto& s : segments)
    {
        lengths.push_back((s.b - s.a).norm());
    }
    const int chairPoints = params.points / 10;
    const int wallPoints = params.points - chairPoints;
    const double sigma = params.noise;
    std::vector<TPoint2D>& points = b.world.points;
    points.reserve(static_cast<std::size_t>(params.points));
    std::discrete_distribution<std::size_t> pick(lengths.begin(), lengths.end());
    for (int k = 0; k < wallPoints; ++k)
    {
        const auto& s = segments[pick(b.rng())];
        const double len = (s.b - s.a).norm();
        const TPoint2D u = (s.b - s.a) * (1.0 / len), n(-u.y, u.x);
        points.push_back(s.a + u * b.uniform(0, len) + n * b.normal(sigma));
    }
    for (int k = 0; k < chairPoints && !chairs.empty(); ++k)
    {
        const auto& [c, radius] = chairs[static_cast<std::size_t>(k) % chairs.size()];
        const double a = b.uniform(-M_PI, M_PI);
        points.push_back(c + TPoint2D(std::cos(a), std::sin(a)) * (radius + b.normal(sigma)));
    }
    b.world.format = map::MapFormat::Aria;
    b.world.start = mrpt::math::TPose2D(0.5 * W, 2.0, M_PI / 2);
    return std::move(b.world);
}

}  // namespace marco::planner
