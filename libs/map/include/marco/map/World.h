// SPDX-License-Identifier: BSD-3-Clause
// The in-memory model every map format loads into. SI units: metres and radians.
#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrpt::maps
{
class COccupancyGridMap2D;
}

namespace marco::map
{
/** The thesis' three-digit object codes [4.2.2.2]. */
enum class ObjectCode : int
{
    Outline = 1,  //!< 001: the room outline; outside it is an obstacle
    Fixed = 2,    //!< 002: an object that is always in the same place (cabinet, table)
    Movable = 3   //!< 003: an object that may move (person, dog, a new chair)
};

/** "001", "002", "003". */
std::string codeText(ObjectCode code);
/** "room outline", "fixed object", "movable object". */
std::string codeDescription(ObjectCode code);

/** A closed polygon: the last point joins the first; either winding. */
using Polygon = std::vector<mrpt::math::TPoint2D>;

/** One placed object: a shape in its own frame and the pose of that frame in the world. */
struct MapObject
{
    std::string name;                    //!< as in the object file (cosmetic)
    std::string reference;               //!< how the world file named it (the file stem)
    ObjectCode code{ObjectCode::Fixed};  //!< 001, 002 or 003
    mrpt::math::TPose2D pose{0, 0, 0};   //!< object frame in the world; identity for outlines
    Polygon shape;                       //!< in the object frame (an outline's is absolute)
    bool forbidden{false};  //!< an ARIA ForbiddenArea: a no-go zone (an obstacle), not furniture

    /** The shape in world coordinates: pose ⊕ each point. */
    Polygon worldPolygon() const;
};

/** A w x h rectangle (m) with its corner at (x, y), turned by phi about that corner: an object
 *  for worlds built in code. An outline (code 001) is absolute and not turned. */
MapObject rectangleObject(std::string name, ObjectCode code, double x, double y, double w, double h,
                          double phi = 0);

/** An obstacle with no area: a wall line of an ARIA map, a forbidden line. */
struct Segment
{
    mrpt::math::TPoint2D a;
    mrpt::math::TPoint2D b;
    bool forbidden{false};  //!< an ARIA ForbiddenLine: a no-go line (an obstacle), not a wall
};

/** A named place to go (ARIA "Goal"/"GoalWithHeading" cairns). */
struct NamedGoal
{
    std::string name;
    mrpt::math::TPose2D pose{0, 0, 0};
    bool has_heading{false};
};

/** Axis-aligned bounds; empty until a point is added. */
struct Bounds
{
    double xmin{0}, ymin{0}, xmax{0}, ymax{0};
    bool valid{false};

    void extend(const mrpt::math::TPoint2D& p);
    void merge(const Bounds& b);
    double width() const { return valid ? xmax - xmin : 0.0; }
    double height() const { return valid ? ymax - ymin : 0.0; }
};

enum class MapFormat
{
    Thesis,       //!< the thesis' world .map + objects/*.dat
    Aria,         //!< MobileSim/ARIA "2D-Map" .map
    MrptGridmap,  //!< MRPT .gridmap / .gridmap.gz (serialized COccupancyGridMap2D)
    RosYaml,      //!< ROS map_server YAML + image
    Image         //!< a plain image with a given resolution
};

/** A sentence for people, such as "MRPT gridmap". */
std::string formatName(MapFormat f);
/** A stable key for JSON and scripts: thesis, aria, gridmap, ros, image. */
std::string formatKey(MapFormat f);

/** A world as loaded from any supported file. Vector content (outline, objects, segments,
 *  points) and, for grid formats, a raster layer. The rasteriser draws the raster first, then
 *  the vectors. */
struct World
{
    MapFormat format{MapFormat::Thesis};
    std::string source;                        //!< file it came from (empty for maps built in code)
    std::optional<MapObject> outline;          //!< code 001; none means everything is free
    std::vector<MapObject> objects;            //!< codes 002 and 003, in file order
    std::vector<Segment> segments;             //!< zero-area obstacles
    std::vector<mrpt::math::TPoint2D> points;  //!< point obstacles (ARIA DATA)
    std::optional<mrpt::math::TPose2D> start;  //!< robot start pose
    std::vector<NamedGoal> goals;
    std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> raster;  //!< grid formats only

    std::size_t countObjects(ObjectCode code) const;
    /** Bounds of everything in the world: outline, objects, segments, points, start, goals,
     *  raster (unless include_raster is false). Invalid for a map with nothing in it. */
    Bounds bounds(bool include_raster = true) const;
    /** True when the world has a raster layer or any obstacle geometry. */
    bool hasGeometry() const;
};

/** The map's goal called `name` (the exact name, case-sensitive), or nullopt: the one place a
 *  goal is looked up by name (the command line's --goal, a mission's goals). */
std::optional<NamedGoal> findGoal(const World& w, std::string_view name);

/** Why `name` is not a goal of w, for messages: "the map has no goal 'Lab bnch'; its goals
 *  are 'Lab bench', 'Door'" (or "...; it has no named goals"). */
std::string unknownGoalMessage(const World& w, std::string_view name);

}  // namespace marco::map
