// SPDX-License-Identifier: BSD-3-Clause
#include "TestUtil.h"

#include <marco/core/Units.h>
#include <marco/map/Geometry.h>
#include <marco/map/MapLoader.h>
#include <marco/map/Rasterizer.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/math/TPolygon2D.h>

#include <random>
#include <set>

using namespace marco;
using namespace marco::map;
using namespace marco::map::test;

namespace
{
MapObject box(double x0, double y0, double w, double h, ObjectCode code = ObjectCode::Fixed,
              double phi = 0)
{
    MapObject o;
    o.name = "box";
    o.code = code;
    o.shape = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    o.pose = mrpt::math::TPose2D(x0, y0, phi);
    return o;
}

MapObject outline(const Polygon& p)
{
    MapObject o;
    o.name = "room";
    o.code = ObjectCode::Outline;
    o.shape = p;
    return o;
}

RasterParams at(double mm)
{
    RasterParams p;
    p.resolution = mm2m(mm);
    return p;
}

double totalPerimeter(const World& w)
{
    double p = w.outline ? perimeter(w.outline->shape) : 0;
    for (const auto& o : w.objects)
    {
        p += perimeter(o.shape);
    }
    return p;
}
}  // namespace

TEST(Rasterizer, OutsideTheOutlineAndInsideObjectsIsOccupied)
{
    World w;
    w.outline = outline({{0, 0}, {4, 0}, {4, 3}, {0, 3}});
    w.objects = {box(1.0, 1.0, 0.5, 0.5)};
    const Raster r = rasterize(w, at(100));
    const CellFrame f = r.frame();
    EXPECT_NEAR(f.x0, -0.5, 1e-6) << "500 mm margin";
    auto cellAt = [&](double x, double y) { return r.at(r.grid.x2idx(x), r.grid.y2idx(y)); };
    EXPECT_EQ(cellAt(-0.2, 1.0), CellClass::Outside);
    EXPECT_EQ(cellAt(2.0, 2.0), CellClass::Free);
    EXPECT_EQ(cellAt(1.25, 1.25), CellClass::Fixed);
    EXPECT_LT(r.grid.getPos(1.25, 1.25), 0.01f);
    EXPECT_GT(r.grid.getPos(2.0, 2.0), 0.99f);
    EXPECT_LT(r.grid.getPos(-0.2, 1.0), 0.01f);
    // edges on cell boundaries: exact counts
    EXPECT_EQ(r.count(CellClass::Fixed), 25u);
    EXPECT_EQ(r.count(CellClass::Free), 40u * 30u - 25u);
}

TEST(Rasterizer, NoOutlineMeansAllFree)
{
    World w;
    w.objects = {box(0, 0, 1, 1)};
    const Raster r = rasterize(w, at(50));
    EXPECT_EQ(r.count(CellClass::Outside), 0u);
    EXPECT_EQ(r.count(CellClass::Fixed), 400u);
    EXPECT_EQ(r.count(CellClass::Free), r.classes.size() - 400u);
}

TEST(Rasterizer, BlankMapIsABlankSquareAroundTheStart)
{
    World w;
    w.start = mrpt::math::TPose2D(2.0, -1.0, 0);
    RasterParams p = at(100);
    p.blank_size = 4.0;
    const Raster r = rasterize(w, p);
    EXPECT_EQ(r.width(), 40u);
    EXPECT_EQ(r.height(), 40u);
    EXPECT_NEAR(r.grid.getXMin(), 0.0, 1e-6);
    EXPECT_NEAR(r.grid.getYMin(), -3.0, 1e-6);
    EXPECT_EQ(r.count(CellClass::Free), 1600u);
}

TEST(Rasterizer, RotatedCabinetOccupiesTheRightCells)
{
    // The thesis' 80 x 45 cm cabinet at (1200, 3400) turned 90 degrees covers
    // x 750..1200, y 3400..4200: 45 x 80 cells of 10 mm, exactly.
    World w;
    w.objects = {box(0, 0, 0.8, 0.45)};
    w.objects[0].pose = mrpt::math::TPose2D(1.2, 3.4, M_PI / 2);
    const Raster r = rasterize(w, at(10));
    EXPECT_EQ(r.count(CellClass::Fixed), 45u * 80u);
    EXPECT_EQ(r.at(r.grid.x2idx(0.755), r.grid.y2idx(3.405)), CellClass::Fixed);
    EXPECT_EQ(r.at(r.grid.x2idx(1.195), r.grid.y2idx(4.195)), CellClass::Fixed);
    EXPECT_EQ(r.at(r.grid.x2idx(0.745), r.grid.y2idx(3.8)), CellClass::Free);
    EXPECT_EQ(r.at(r.grid.x2idx(1.205), r.grid.y2idx(3.8)), CellClass::Free);
    EXPECT_EQ(r.at(r.grid.x2idx(1.0), r.grid.y2idx(4.205)), CellClass::Free);

    // At 30 degrees: every cell whose centre is inside is occupied, and every occupied cell
    // touches the cabinet (its centre is within half a cell diagonal of it).
    w.objects[0].pose.phi = DEG2RAD(30.0);
    const Raster q = rasterize(w, at(10));
    const Polygon poly = w.objects[0].worldPolygon();
    const mrpt::math::TPolygon2D tp(poly);
    const CellFrame f = q.frame();
    std::size_t inside = 0;
    for (int j = 0; j < f.ny; ++j)
    {
        for (int i = 0; i < f.nx; ++i)
        {
            const mrpt::math::TPoint2D c(f.x0 + (i + 0.5) * f.res, f.y0 + (j + 0.5) * f.res);
            const bool in = tp.contains(c);
            inside += in;
            if (in)
            {
                ASSERT_EQ(q.at(i, j), CellClass::Fixed) << i << "," << j;
            }
            if (q.at(i, j) == CellClass::Fixed && !in)
            {
                ASSERT_LE(tp.distance(c), 0.5 * std::sqrt(2.0) * f.res + 1e-9) << i << "," << j;
            }
        }
    }
    EXPECT_NEAR(static_cast<double>(inside) * 1e-4, 0.8 * 0.45,
                0.8 * 2 * 0.0125 + 2 * 0.45 * 0.0125);
}

TEST(Rasterizer, NegativeCoordinates)
{
    World w;
    w.outline = outline({{-3, -2}, {-1, -2}, {-1, -0.5}, {-3, -0.5}});
    w.objects = {box(-2.5, -1.5, 0.3, 0.2)};
    const Raster r = rasterize(w, at(10));
    EXPECT_NEAR(r.grid.getXMin(), -3.5, 1e-5);
    EXPECT_NEAR(r.grid.getYMax(), 0.0, 1e-5);
    EXPECT_EQ(r.count(CellClass::Fixed), 30u * 20u);
    EXPECT_EQ(r.count(CellClass::Free), 200u * 150u - 600u);
    EXPECT_EQ(r.at(r.grid.x2idx(-2.4), r.grid.y2idx(-1.4)), CellClass::Fixed);
}

TEST(Rasterizer, MovableObjectsStayDistinguishable)
{
    World w;
    w.outline = outline({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
    w.objects = {box(0.5, 0.5, 0.4, 0.4, ObjectCode::Movable), box(0.7, 0.7, 0.4, 0.4)};
    const Raster obstacles = rasterize(w, at(10));
    EXPECT_EQ(obstacles.count(CellClass::Fixed), 1600u) << "fixed wins where they overlap";
    EXPECT_EQ(obstacles.count(CellClass::Movable), 1600u - 400u);
    EXPECT_LT(obstacles.grid.getPos(0.55, 0.55), 0.01f);

    RasterParams p = at(10);
    p.movable_as_obstacles = false;
    const Raster passable = rasterize(w, p);
    EXPECT_EQ(passable.count(CellClass::Movable), 1200u);
    EXPECT_GT(passable.grid.getPos(0.55, 0.55), 0.99f) << "movable cells free when configured";
    EXPECT_LT(passable.grid.getPos(0.8, 0.8), 0.01f);
}

TEST(Rasterizer, MovableObjectOutsideTheRoomStaysOutside)
{
    World w;
    w.outline = outline({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    w.objects = {box(0.8, 0.4, 0.4, 0.2, ObjectCode::Movable)};
    RasterParams p = at(10);
    p.movable_as_obstacles = false;
    const Raster r = rasterize(w, p);
    EXPECT_EQ(r.at(r.grid.x2idx(1.1), r.grid.y2idx(0.5)), CellClass::Outside);
    EXPECT_LT(r.grid.getPos(1.1, 0.5), 0.01f);
}

TEST(Rasterizer, ThinObjectsAndLinesNeverVanish)
{
    World w;
    w.objects = {box(0.0, 0.0, 0.004, 1.0)};  // a 4 mm wide board
    w.segments = {{{0.5, 0.0}, {0.5, 1.0}}};  // a wall line exactly on a cell edge
    w.points = {{0.8, 0.8}};
    const Raster r = rasterize(w, at(10));
    EXPECT_EQ(r.count(CellClass::Fixed), 100u);
    EXPECT_GE(r.count(CellClass::Obstacle), 101u);
    EXPECT_EQ(r.at(r.grid.x2idx(0.505), r.grid.y2idx(0.5)), CellClass::Obstacle);
    EXPECT_EQ(r.at(r.grid.x2idx(0.805), r.grid.y2idx(0.805)), CellClass::Obstacle);
}

TEST(Rasterizer, FreeAreaMatchesExactGeometryOfTheOffice)
{
    const LoadResult l = loadMap(MARCO_MAPS_DIR "/office/office.map");
    ASSERT_TRUE(l.ok()) << l.error->str();
    const World& w = *l.world;
    const FreeArea exact = exactFreeArea(w, w.bounds());
    ASSERT_TRUE(exact.exact);
    // 43.5 m2 of L-shaped room minus cabinet 0.36, desks 2.56, bin 0.09, chairs 0.6075, the
    // octagonal table 0.708 and the hexagonal person 0.16275 (their vertices as in the files)
    EXPECT_NEAR(exact.m2, 39.01175, 1e-9);
    for (const double mm : {10.0, 25.0, 50.0})
    {
        const Raster r = rasterize(w, at(mm));
        const double tol = 1.5 * totalPerimeter(w) * mm2m(mm);
        EXPECT_NEAR(r.freeArea(), exact.m2, tol) << mm << " mm";
    }
}

TEST(Rasterizer, FreeAreaMatchesExactGeometryOnRandomWorlds)
{
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 60; ++trial)
    {
        World w;
        w.outline =
            outline({{-1.3, -0.7}, {3.1, -0.7}, {3.1, 2.9}, {1.0, 2.9}, {1.0, 1.9}, {-1.3, 1.9}});
        const int n = 1 + static_cast<int>(u(rng) * 12);
        for (int k = 0; k < n; ++k)
        {
            MapObject o =
                box(0, 0, 0.05 + 0.5 * u(rng), 0.05 + 0.5 * u(rng),
                    u(rng) < 0.3 ? ObjectCode::Movable : ObjectCode::Fixed, 2 * M_PI * u(rng));
            o.pose.x = -1.0 + 3.8 * u(rng);
            o.pose.y = -0.5 + 2.2 * u(rng);
            w.objects.push_back(o);
        }
        const FreeArea exact = exactFreeArea(w, w.bounds());
        ASSERT_TRUE(exact.exact);
        const double mm = 10.0 + 20.0 * u(rng);
        const Raster r = rasterize(w, at(mm));
        EXPECT_NEAR(r.freeArea(), exact.m2, 1.5 * totalPerimeter(w) * mm2m(mm))
            << "trial " << trial;
    }
}

TEST(Rasterizer, GridLayerIsClassifiedAndKeptAtItsResolution)
{
    auto g = std::make_shared<mrpt::maps::COccupancyGridMap2D>(-1.0f, 1.0f, 0.0f, 1.0f, 0.05f);
    g->fill(1.0f);
    g->setCell(3, 3, 0.0f);
    g->setCell(5, 5, 0.5f);
    World w;
    w.raster = g;
    const Raster r = rasterize(w);
    EXPECT_EQ(r.width(), g->getSizeX());
    EXPECT_EQ(r.height(), g->getSizeY());
    EXPECT_EQ(r.at(3, 3), CellClass::Obstacle);
    EXPECT_EQ(r.at(5, 5), CellClass::Unknown);
    EXPECT_EQ(r.count(CellClass::Free), r.classes.size() - 2);

    RasterParams fine = at(25);
    fine.native_resolution = false;
    const Raster f = rasterize(w, fine);
    EXPECT_EQ(f.width(), 2 * g->getSizeX());
    EXPECT_EQ(f.count(CellClass::Obstacle), 4u) << "one 50 mm cell is four 25 mm cells";
}

// rasterFrame is what budgets are checked on before anything is allocated: it has the cells
// rasterize() then makes, for vector maps (auto resolution too), grids and blank maps.
TEST(Rasterizer, TheFramePlannedHasTheCellsMade)
{
    std::vector<std::pair<World, RasterParams>> cases;
    for (const char* m :
         {"office/office.map", "corridor/corridor.map", "aria/lab.map", "ros/two_rooms.yaml"})
    {
        core::Diagnostics warnings;
        const World w = loadMapOrThrow(std::string(MARCO_MAPS_DIR) + "/" + m, {}, warnings);
        cases.emplace_back(w, RasterParams{});
        RasterParams coarse = at(37);
        coarse.native_resolution = false;
        cases.emplace_back(w, coarse);
        RasterParams automatic = at(2);
        automatic.native_resolution = false;
        automatic.auto_resolution_cells = 100000;  // forces a coarser multiple
        cases.emplace_back(w, automatic);
    }
    World blank;
    blank.start = mrpt::math::TPose2D(-3.3, 7.1, 0);
    cases.emplace_back(blank, RasterParams{});
    for (const auto& [w, p] : cases)
    {
        const CellFrame planned = rasterFrame(w, p);
        const CellFrame made = rasterize(w, p).frame();
        EXPECT_EQ(planned.nx, made.nx) << w.source;
        EXPECT_EQ(planned.ny, made.ny) << w.source;
        EXPECT_NEAR(planned.res, made.res, 1e-9) << w.source;
        // (MRPT snaps the grid's bounds to whole cells from 0: the origin may move, not by a cell)
        EXPECT_LT(std::abs(planned.x0 - made.x0), made.res) << w.source;
        EXPECT_LT(std::abs(planned.y0 - made.y0), made.res) << w.source;
    }
}

TEST(Rasterizer, RefusesAbsurdGrids)
{
    World w;
    w.source = "huge.map";
    w.outline = outline({{0, 0}, {50000, 0}, {50000, 50000}, {0, 50000}});
    const auto d = errorOf([&] { rasterize(w, at(10)); });
    EXPECT_EQ(d.file, "huge.map");
    EXPECT_TRUE(contains(d.message, "coarser resolution")) << d.message;
    EXPECT_EQ(errorOf([&] { rasterFrame(w, at(10)); }).message, d.message)
        << "before any cell is made";
}

TEST(RasterParams, IniRoundTripAndValidation)
{
    RasterParams p;
    p.resolution = 0.025;
    p.native_resolution = false;
    p.margin = 0.0;
    p.blank_size = 20.0;
    p.movable_as_obstacles = false;
    p.raster_occupied_below = 0.2;
    p.raster_free_above = 0.8;
    p.max_cells = 1000;
    RasterParams q;
    core::loadParams(q, mrpt::config::CConfigFileMemory(core::paramsToIni(p, "raster")), "raster");
    EXPECT_EQ(q.resolution, p.resolution);
    EXPECT_EQ(q.native_resolution, p.native_resolution);
    EXPECT_EQ(q.margin, p.margin);
    EXPECT_EQ(q.blank_size, p.blank_size);
    EXPECT_EQ(q.movable_as_obstacles, p.movable_as_obstacles);
    EXPECT_EQ(q.raster_occupied_below, p.raster_occupied_below);
    EXPECT_EQ(q.raster_free_above, p.raster_free_above);
    EXPECT_EQ(q.max_cells, p.max_cells);
    for (const char* bad : {"resolution_mm = 0", "resolution_mm = -5", "margin_mm = -1",
                            "raster_free_above = 0.1", "raster_occupied_below = 2"})
    {
        RasterParams r;
        EXPECT_THROW(
            core::loadParams(r, mrpt::config::CConfigFileMemory(std::string("[raster]\n") + bad),
                             "raster"),
            core::InputError)
            << bad;
    }
}

// ---- exact cell enumeration ----

TEST(CellRaster, RectangleOnGridLinesCoversExactlyItsCells)
{
    const CellFrame f{0.0, 0.0, 0.1, 20, 20};
    std::set<std::pair<int, int>> cells;
    forEachPolygonCell({{0.3, 0.2}, {0.8, 0.2}, {0.8, 0.5}, {0.3, 0.5}}, f,
                       [&](int i, int j) {
                           cells.insert({i, j});
                       });
    EXPECT_EQ(cells.size(), 15u);
    EXPECT_TRUE(cells.count({3, 2}));
    EXPECT_TRUE(cells.count({7, 4}));
    EXPECT_FALSE(cells.count({8, 4}));
}

TEST(CellRaster, SegmentTraversalIsExact)
{
    // Every reported cell really meets the segment, and every cell the segment crosses is
    // reported: checked against dense sampling over random segments.
    const CellFrame f{-1.0, -1.0, 0.07, 40, 40};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.2, 1.9);
    for (int trial = 0; trial < 2000; ++trial)
    {
        const mrpt::math::TPoint2D a(u(rng), u(rng)), b(u(rng), u(rng));
        std::set<std::pair<int, int>> reported;
        forEachSegmentCell(a, b, f, true, [&](int i, int j) { reported.insert({i, j}); });
        std::set<std::pair<int, int>> sampled;
        const int steps = 4000;
        for (int s = 0; s <= steps; ++s)
        {
            const double t = static_cast<double>(s) / steps;
            const double x = f.u(a.x + t * (b.x - a.x)), y = f.v(a.y + t * (b.y - a.y));
            const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
            if (i >= 0 && j >= 0 && i < f.nx && j < f.ny)
            {
                sampled.insert({i, j});
            }
        }
        for (const auto& c : sampled)
        {
            ASSERT_TRUE(reported.count(c))
                << "trial " << trial << " missed " << c.first << "," << c.second;
        }
        for (const auto& [i, j] : reported)
        {
            // the closed segment meets the closed cell: clip it (Liang-Barsky)
            double t0 = 0, t1 = 1;
            const double du = f.u(b.x) - f.u(a.x), dv = f.v(b.y) - f.v(a.y);
            const double p[4] = {-du, du, -dv, dv};
            // the cell grown by the snap tolerance the traversal applies
            const double g = kCellSnap;
            const double q[4] = {f.u(a.x) - i + g, i + 1 + g - f.u(a.x), f.v(a.y) - j + g,
                                 j + 1 + g - f.v(a.y)};
            bool meets = true;
            for (int k = 0; k < 4 && meets; ++k)
            {
                if (std::abs(p[k]) < 1e-15)
                {
                    meets = q[k] >= -1e-9;
                }
                else
                {
                    const double r = q[k] / p[k];
                    if (p[k] < 0)
                    {
                        t0 = std::max(t0, r);
                    }
                    else
                    {
                        t1 = std::min(t1, r);
                    }
                }
            }
            ASSERT_TRUE(meets && t0 <= t1 + 1e-9) << "trial " << trial << " cell " << i << "," << j;
        }
    }
}
