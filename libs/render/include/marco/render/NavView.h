// SPDX-License-Identifier: BSD-3-Clause
// The navigation map as the navigator window shows it, drawn without a GUI into a BGR image
// that the window blits and `marco` writes, so both show the same picture: the map (or a
// metric grid), sonar echoes, the trail, the roadmap and paths, the goal, the resolution
// window, the robot and its head, and the box saying what the keys drive.
#pragma once

#include <marco/map/Rasterizer.h>
#include <marco/planner/Planner.h>
#include <marco/render/MapCanvas.h>
#include <marco/render/PlanImage.h>
#include <marco/render/SonarHistory.h>
#include <marco/render/ViewTransform.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace marco::render
{
namespace detail
{
class UniformIndex;  // (src/WarpNearest.h)
}

/** The planner's resolution window: a rectangle in the world, turned about its centre. */
struct ResolutionWindow
{
    mrpt::math::TPoint2D centre;
    double width{1};   //!< m
    double height{1};  //!< m
    double angle{0};   //!< rad, anticlockwise
};

/** What the keyboard drives. */
enum class KeysTarget
{
    Robot,
    PanTilt
};

struct ModeBox
{
    KeysTarget target{KeysTarget::Robot};
    std::string toggle_key;  //!< the key that switches, as text ("Tab"); empty: not written
};

/** What one frame shows; everything is optional. Shared pointers let a frame hold what the
 *  session already shares (map, trail, plan) without copying. */
struct NavScene
{
    std::shared_ptr<const map::Raster> map;  //!< none: the background with a metric grid
    std::shared_ptr<const SonarHistory> sonars;
    std::shared_ptr<const std::vector<mrpt::math::TPose2D>> trail;  //!< oldest first
    /** The roadmap, search, pruned and smoothed paths. */
    std::shared_ptr<const planner::PlanResult> plan;
    /** A path being followed (drawn as the smoothed path is), with or without a plan. */
    std::shared_ptr<const std::vector<mrpt::math::TPoint2D>> path;
    std::optional<mrpt::math::TPoint2D> goal;
    std::optional<ResolutionWindow> window;
    std::optional<mrpt::math::TPose2D> robot;  //!< world frame: m, m, rad
    /** The body's outline in the robot frame (m); none: the Pioneer 2-DX's. */
    std::shared_ptr<const std::vector<mrpt::math::TPoint2D>> body;
    std::optional<double> head_pan;  //!< rad, anticlockwise from the robot's heading
    std::optional<ModeBox> keys;
    /** The sonar localiser's particles (world frame), dots over the robot. */
    std::shared_ptr<const std::vector<mrpt::math::TPose2D>> particles;
    /** A pose being given with the mouse ("set pose here"), an arrow. */
    std::optional<mrpt::math::TPose2D> pose_arrow;
};

struct NavViewColours
{
    cv::Scalar sonar{200, 90, 0};          //!< echoes: blue
    cv::Scalar trail{0, 0, 230};           //!< the trail's dots: red
    cv::Scalar grid{215, 215, 215};        //!< metric grid lines (no map)
    cv::Scalar grid_axis{170, 170, 170};   //!< the world's axes on the grid
    cv::Scalar window{0, 170, 230};        //!< the resolution window: amber
    cv::Scalar head{0, 120, 0};            //!< the head's pan direction: dark green
    cv::Scalar robot_edge{70, 0, 60};      //!< the body's outline
    cv::Scalar heading{255, 255, 255};     //!< the heading line on the body
    cv::Scalar mode_box{255, 255, 255};    //!< the mode box's fill
    cv::Scalar mode_box_edge{90, 90, 90};  //!< and its border
    cv::Scalar particles{220, 200, 0};     //!< the localiser's particles: cyan
    cv::Scalar pose_arrow{0, 140, 255};    //!< a pose being given: orange
};

struct NavViewParams
{
    /** Free space, obstacles, movable and unknown cells, background, goal, robot, text. */
    Palette palette;
    PlanPalette plan;
    NavViewColours colours;
    /** px (Default=3) side of the square drawn for a sonar echo. */
    int sonar_px{3};
    /** px (Default=3) side of a trail dot. */
    int trail_px{3};
    /** px (Default=2) side of a particle's dot. */
    int particle_px{2};
    /** m (Default=600 mm) length of the pose arrow. */
    double pose_arrow_length{0.6};
    /** px (Default=50) the grid's lines are 1, 2 or 5 times a power of ten metres apart, at
     *  least this far apart on the screen. */
    double grid_spacing_px{50};
    /** px (Default=8) radius of the goal's disc. */
    double goal_px{8};
    /** px (Default=3) radius of a roadmap node. */
    int roadmap_node_px{2};
    /** px (Default=2) width of the paths' lines. */
    int path_px{2};
    /** m (Default=1500 mm) length of the head's direction cone. */
    double head_length{1.5};
    /** rad (Default=48 deg) full width of the head's cone (the camera's field of view);
     *  0: a line. */
    double head_cone{0.838};
    /** (Default=0.5) font scale of the mode box's text (OpenCV Hershey simplex). */
    double mode_font{0.5};
    /** Throws std::invalid_argument naming the field for a bad value. */
    void validate() const;
};

/** Draws NavScene frames. The map layer (the raster, or the grid) is composed only when the
 *  view transform or the map changes, from a pyramid of the raster's cell shades halved with
 *  a minimum filter (so thin walls stay drawn when the map is shrunk), warped with nearest
 *  neighbours and coloured in one pass, in tiles: a tile that falls on one shade is filled with
 *  its colour, only the others are looked up pixel by pixel. A layer is kept
 *  and the overlays are drawn on a copy of it each frame; but once the view has changed in two
 *  frames in a row (robot-centred, the robot moving) the layer is composed straight into the
 *  frame, and the first frame whose view is the last one's composes one to keep. */
class NavView
{
public:
    explicit NavView(const NavViewParams& params = {});

    /** The frame: transform.screenSize(), BGR, valid until the next draw(). */
    const cv::Mat& draw(const NavScene& scene, const ViewTransform& transform);
    const cv::Mat& image() const { return m_frame; }
    const NavViewParams& params() const { return m_params; }

    /** How many times the map layer has been composed. */
    std::uint64_t layerCompositions() const { return m_compositions; }
    /** The screen pixels the map layer's last composition warped (0 for the grid). */
    std::uint64_t lastWarpedPixels() const { return m_warpedPixels; }
    /** The mode box's rectangle in the last frame (empty without one). */
    cv::Rect modeBoxRect() const { return m_modeBoxRect; }

private:
    /** The map layer at t into layer (resized to the screen). */
    void composeLayer(const NavScene& scene, const ViewTransform& t, cv::Mat& layer);
    void buildPyramid(const map::Raster& raster);
    void drawGrid(const ViewTransform& t, cv::Mat& layer);
    void drawSonars(const SonarHistory& sonars, const ViewTransform& t);
    void drawTrail(const std::vector<mrpt::math::TPose2D>& trail, const ViewTransform& t);
    void drawPlan(const planner::PlanResult& plan, const ViewTransform& t);
    void drawPath(const std::vector<mrpt::math::TPoint2D>& path, const cv::Scalar& colour,
                  const ViewTransform& t);
    void drawWindow(const ResolutionWindow& w, const ViewTransform& t);
    void drawRobot(const NavScene& scene, const ViewTransform& t);
    void drawModeBox(const ModeBox& box);
    /** Squares of side px centred on the points, written straight into m_frame. */
    template <class Points, class Get>
    void drawSquares(const Points& points, Get get, int px, const cv::Scalar& colour,
                     const ViewTransform& t);

    NavViewParams m_params;
    std::vector<mrpt::math::TPoint2D> m_defaultBody;
    cv::Mat m_layer, m_frame;
    /** The map m_layer shows (kept alive); none while the layer is composed into the frame. */
    std::shared_ptr<const map::Raster> m_layerMap;
    std::optional<ViewTransform> m_layerTransform;  //!< and the transform it was composed at
    std::shared_ptr<const map::Raster> m_frameMap;  //!< what the last frame showed
    std::optional<ViewTransform> m_frameTransform;  //!< and at which transform
    int m_changesInARow{0};  //!< frames up to the last that each composed the layer (at most 2)
    std::shared_ptr<const map::Raster> m_pyramidMap;
    std::vector<cv::Mat> m_pyramid;  //!< CellShade images, level k: a pixel per 2^k x 2^k cells
    /** Each level's index of where it is one shade, made when the level is first shown. */
    std::vector<std::shared_ptr<const detail::UniformIndex>> m_uniform;
    std::array<cv::Vec3b, 256> m_shadeColours{};  //!< by CellShade value
    std::uint64_t m_compositions{0};
    std::uint64_t m_warpedPixels{0};
    std::optional<ModeBox> m_modeBoxFor;  //!< what m_modeBox shows
    cv::Mat m_modeBox;
    cv::Rect m_modeBoxRect;
};

/** The world box a raster covers (m): its lowest and highest corners. */
std::pair<mrpt::math::TPoint2D, mrpt::math::TPoint2D> rasterBounds(const map::Raster& raster);

/** "Keys: robot" or "Keys: pan-tilt", then "  (Tab: switch)" when the toggle key is given. */
std::string modeBoxText(const ModeBox& box);

}  // namespace marco::render
