// SPDX-License-Identifier: BSD-3-Clause
#include <marco/render/NavView.h>
#include <marco/robot/Pioneer2DX.h>

#include "WarpNearest.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace marco::render
{
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kMinRobotPx = 6;  // a body smaller than this on the screen gets a ring
constexpr int kModeBoxInset = 4;   // px from the top-left corner
constexpr int kModeBoxPad = 5;     // px round the text

cv::Point fixedPoint(const cv::Point2d& p)
{
    return {static_cast<int>(std::lround(p.x * (1 << kShift))),
            static_cast<int>(std::lround(p.y * (1 << kShift)))};
}

cv::Vec3b bgr(const cv::Scalar& s)
{
    return {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
}

/** The smallest 1, 2 or 5 times a power of ten metres at least min_m. */
double roundSpacing(double min_m)
{
    const double decade = std::pow(10.0, std::floor(std::log10(min_m)));
    for (const double k : {1.0, 2.0, 5.0, 10.0})
    {
        if (k * decade >= min_m * (1 - 1e-9))
        {
            return k * decade;
        }
    }
    return 10 * decade;
}

/** level pixel (u, v) → world: the pixel covers 2^level x 2^level cells from the raster's
 *  top-left corner. */
Eigen::Affine2d levelToWorld(const map::Raster& raster, int level)
{
    const double r = raster.resolution() * (1 << level);
    const double xmin = raster.grid.getXMin();
    const double ymax = raster.grid.getYMin() + raster.height() * raster.resolution();
    Eigen::Affine2d a = Eigen::Affine2d::Identity();
    a.linear() << r, 0, 0, -r;
    a.translation() << xmin + r / 2, ymax - r / 2;
    return a;
}

}  // namespace

void NavViewParams::validate() const
{
    const auto require = [](bool ok, const char* what)
    {
        if (!ok)
        {
            throw std::invalid_argument(std::string("navigation view: ") + what);
        }
    };
    require(sonar_px >= 1 && sonar_px <= 64, "sonar_px must be 1 to 64 px");
    require(trail_px >= 1 && trail_px <= 64, "trail_px must be 1 to 64 px");
    require(particle_px >= 1 && particle_px <= 64, "particle_px must be 1 to 64 px");
    require(pose_arrow_length > 0 && std::isfinite(pose_arrow_length),
            "pose_arrow_length must be above 0 m");
    require(grid_spacing_px >= 2 && std::isfinite(grid_spacing_px),
            "grid_spacing_px must be at least 2 px");
    require(goal_px >= 0 && std::isfinite(goal_px), "goal_px must be at least 0 px");
    require(roadmap_node_px >= 0, "roadmap_node_px must be at least 0 px");
    require(path_px >= 1, "path_px must be at least 1 px");
    require(head_length >= 0 && std::isfinite(head_length), "head_length must be at least 0 m");
    require(head_cone >= 0 && head_cone < M_PI, "head_cone must be 0 to under 180 degrees");
    require(mode_font > 0 && std::isfinite(mode_font), "mode_font must be above 0");
}

std::pair<TPoint2D, TPoint2D> rasterBounds(const map::Raster& raster)
{
    const double xmin = raster.grid.getXMin(), ymin = raster.grid.getYMin();
    return {{xmin, ymin},
            {xmin + raster.width() * raster.resolution(),
             ymin + raster.height() * raster.resolution()}};
}

std::string modeBoxText(const ModeBox& box)
{
    std::string text =
        std::string("Keys: ") + (box.target == KeysTarget::Robot ? "robot" : "pan-tilt");
    if (!box.toggle_key.empty())
    {
        text += "  (" + box.toggle_key + ": switch)";
    }
    return text;
}

NavView::NavView(const NavViewParams& params)
    : m_params(params), m_defaultBody(robot::pioneer2dx::bodyOutline(1.0))  // its corners
{
    m_params.validate();
    const auto shades = shadeColours(m_params.palette);
    m_shadeColours.fill(bgr(m_params.palette.obstacle));
    std::copy(shades.begin(), shades.end(), m_shadeColours.begin());
}

const cv::Mat& NavView::draw(const NavScene& scene, const ViewTransform& transform)
{
    const bool layerKept =
        m_layerTransform && *m_layerTransform == transform && m_layerMap == scene.map;
    const bool sameView =
        m_frameTransform && *m_frameTransform == transform && m_frameMap == scene.map;
    if (layerKept)
    {
        m_layer.copyTo(m_frame);
    }
    else if (m_changesInARow >= 2 && !sameView)
    {
        // a view changing frame after frame: composed straight into the frame, not copied
        composeLayer(scene, transform, m_frame);
        m_layerTransform.reset();
        m_layerMap.reset();
    }
    else
    {
        composeLayer(scene, transform, m_layer);
        m_layerTransform = transform;
        m_layerMap = scene.map;
        m_layer.copyTo(m_frame);
    }
    m_changesInARow = layerKept ? 0 : std::min(m_changesInARow + 1, 2);
    m_frameTransform = transform;
    m_frameMap = scene.map;
    const ViewTransform& t = transform;
    if (scene.plan)
    {
        drawPlan(*scene.plan, t);
    }
    if (scene.path)
    {
        drawPath(*scene.path, m_params.plan.smoothed, t);
    }
    if (scene.window)
    {
        drawWindow(*scene.window, t);
    }
    if (scene.trail)
    {
        drawTrail(*scene.trail, t);
    }
    if (scene.sonars)
    {
        drawSonars(*scene.sonars, t);
    }
    if (scene.goal)
    {
        const cv::Point c = fixedPoint(t.toScreen(*scene.goal));
        const int r = static_cast<int>(std::lround(m_params.goal_px * (1 << kShift)));
        cv::circle(m_frame, c, r, m_params.palette.goal, cv::FILLED, cv::LINE_AA, kShift);
        cv::circle(m_frame, c, r, m_params.palette.text, 1, cv::LINE_AA, kShift);
    }
    if (scene.robot)
    {
        drawRobot(scene, t);
    }
    if (scene.particles)  // (over the body: a tracked robot's particles are under it)
    {
        drawSquares(
            *scene.particles, [](const mrpt::math::TPose2D& p) { return p.translation(); },
            m_params.particle_px, m_params.colours.particles, t);
    }
    if (scene.pose_arrow)
    {
        const mrpt::math::TPose2D& p = *scene.pose_arrow;
        const double l = m_params.pose_arrow_length;
        const cv::Point a = fixedPoint(t.toScreen(p.translation()));
        const cv::Point b =
            fixedPoint(t.toScreen({p.x + l * std::cos(p.phi), p.y + l * std::sin(p.phi)}));
        cv::arrowedLine(m_frame, a, b, m_params.colours.pose_arrow, 2, cv::LINE_AA, kShift, 0.25);
        cv::circle(m_frame, a, 4 << kShift, m_params.colours.pose_arrow, cv::FILLED, cv::LINE_AA,
                   kShift);
    }
    m_modeBoxRect = {};
    if (scene.keys)
    {
        drawModeBox(*scene.keys);
    }
    return m_frame;
}

void NavView::buildPyramid(const map::Raster& raster)
{
    m_pyramid.clear();
    m_uniform.clear();
    m_pyramid.push_back(cellShades(raster));
    // each level the minimum of 2 x 2 pixels of the one below: the darkest shade (walls) wins
    const cv::Mat block = cv::getStructuringElement(cv::MORPH_RECT, {2, 2});
    while (m_pyramid.back().cols > 1 || m_pyramid.back().rows > 1)
    {
        const cv::Mat& below = m_pyramid.back();
        cv::Mat eroded;
        cv::erode(below, eroded, block, {0, 0}, 1, cv::BORDER_REPLICATE);
        cv::Mat level((below.rows + 1) / 2, (below.cols + 1) / 2, CV_8UC1);
        for (int v = 0; v < level.rows; ++v)
        {
            const auto* src = eroded.ptr<uchar>(2 * v);
            auto* dst = level.ptr<uchar>(v);
            for (int u = 0; u < level.cols; ++u)
            {
                dst[u] = src[2 * u];
            }
        }
        m_pyramid.push_back(level);
    }
    m_uniform.resize(m_pyramid.size());
}

void NavView::composeLayer(const NavScene& scene, const ViewTransform& t, cv::Mat& layer)
{
    ++m_compositions;
    layer.create(t.screenSize(), CV_8UC3);
    m_warpedPixels = 0;
    if (!scene.map)
    {
        layer.setTo(m_params.palette.background);
        drawGrid(t, layer);
        return;
    }
    const map::Raster& raster = *scene.map;
    if (m_pyramidMap != scene.map)
    {
        buildPyramid(raster);
        m_pyramidMap = scene.map;
    }
    // the coarsest level whose pixels are still no larger than a screen pixel
    int level = 0;
    while (level + 1 < static_cast<int>(m_pyramid.size()) &&
           raster.resolution() * (1 << (level + 1)) * t.scale() <= 1.0)
    {
        ++level;
    }
    const auto k = static_cast<std::size_t>(level);
    const cv::Mat& src = m_pyramid[k];
    if (!m_uniform[k])
    {
        m_uniform[k] = std::make_shared<const detail::UniformIndex>(src);
    }
    const Eigen::Affine2d toScreen = t.worldToScreen() * levelToWorld(raster, level);
    m_warpedPixels = detail::warpNearest(src, *m_uniform[k], layer, toScreen.inverse(),
                                         m_shadeColours, bgr(m_params.palette.background));
}

void NavView::drawGrid(const ViewTransform& t, cv::Mat& layer)
{
    const double spacing = roundSpacing(m_params.grid_spacing_px / t.scale());
    const cv::Size s = t.screenSize();
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const cv::Point2d& corner : {cv::Point2d(0, 0), cv::Point2d(s.width, 0),
                                      cv::Point2d(s.width, s.height), cv::Point2d(0, s.height)})
    {
        const TPoint2D w = t.toWorld(corner);
        x0 = std::min(x0, w.x);
        y0 = std::min(y0, w.y);
        x1 = std::max(x1, w.x);
        y1 = std::max(y1, w.y);
    }
    const auto line = [&](const TPoint2D& a, const TPoint2D& b, bool axis)
    {
        cv::line(layer, fixedPoint(t.toScreen(a)), fixedPoint(t.toScreen(b)),
                 axis ? m_params.colours.grid_axis : m_params.colours.grid, 1, cv::LINE_8, kShift);
    };
    for (double k = std::floor(x0 / spacing); k * spacing <= x1; ++k)
    {
        line({k * spacing, y0}, {k * spacing, y1}, k == 0);
    }
    for (double k = std::floor(y0 / spacing); k * spacing <= y1; ++k)
    {
        line({x0, k * spacing}, {x1, k * spacing}, k == 0);
    }
}

template <class Points, class Get>
void NavView::drawSquares(const Points& points, Get get, int px, const cv::Scalar& colour,
                          const ViewTransform& t)
{
    const Eigen::Matrix2d a = t.worldToScreen().linear();
    const Eigen::Vector2d b = t.worldToScreen().translation();
    const double half = (px - 1) / 2.0;
    const int w = m_frame.cols, h = m_frame.rows;
    const cv::Vec3b c = bgr(colour);
    for (const auto& p : points)
    {
        const TPoint2D q = get(p);
        const double sx = a(0, 0) * q.x + a(0, 1) * q.y + b.x();
        const double sy = a(1, 0) * q.x + a(1, 1) * q.y + b.y();
        if (!(sx > -px && sx < w + px && sy > -px && sy < h + px))
        {
            continue;  // off the screen (or not a number)
        }
        const int left = static_cast<int>(std::lround(sx - half));
        const int top = static_cast<int>(std::lround(sy - half));
        const int u0 = std::max(0, left), u1 = std::min(w, left + px);
        const int v0 = std::max(0, top), v1 = std::min(h, top + px);
        for (int v = v0; v < v1; ++v)
        {
            auto* row = m_frame.ptr<cv::Vec3b>(v);
            for (int u = u0; u < u1; ++u)
            {
                row[u] = c;
            }
        }
    }
}

void NavView::drawSonars(const SonarHistory& sonars, const ViewTransform& t)
{
    drawSquares(
        sonars.points(), [](const TPoint2D& p) { return p; }, m_params.sonar_px,
        m_params.colours.sonar, t);
}

void NavView::drawTrail(const std::vector<TPose2D>& trail, const ViewTransform& t)
{
    drawSquares(
        trail, [](const TPose2D& p) { return p.translation(); }, m_params.trail_px,
        m_params.colours.trail, t);
}

void NavView::drawPath(const std::vector<TPoint2D>& path, const cv::Scalar& colour,
                       const ViewTransform& t)
{
    if (path.size() < 2)
    {
        return;
    }
    std::vector<cv::Point> px;
    px.reserve(path.size());
    for (const auto& p : path)
    {
        px.push_back(fixedPoint(t.toScreen(p)));
    }
    cv::polylines(m_frame, px, false, colour, m_params.path_px, cv::LINE_AA, kShift);
}

void NavView::drawPlan(const planner::PlanResult& plan, const ViewTransform& t)
{
    const auto& rm = plan.roadmap;
    for (const auto& [i, j] : rm.edges)
    {
        cv::line(m_frame, fixedPoint(t.toScreen(rm.nodes[static_cast<std::size_t>(i)])),
                 fixedPoint(t.toScreen(rm.nodes[static_cast<std::size_t>(j)])),
                 m_params.plan.roadmap_edge, 1, cv::LINE_8, kShift);
    }
    if (m_params.roadmap_node_px > 0)
    {
        drawSquares(
            rm.nodes, [](const TPoint2D& p) { return p; }, 2 * m_params.roadmap_node_px + 1,
            m_params.plan.roadmap_node, t);
    }
    drawPath(plan.search_path, m_params.plan.search, t);
    drawPath(plan.pruned_path, m_params.plan.pruned, t);
    drawPath(plan.smoothed_path, m_params.plan.smoothed, t);
}

void NavView::drawWindow(const ResolutionWindow& w, const ViewTransform& t)
{
    const TPose2D frame(w.centre.x, w.centre.y, w.angle);
    std::vector<cv::Point> px;
    for (const auto& [sx, sy] :
         {std::pair(1, 1), std::pair(-1, 1), std::pair(-1, -1), std::pair(1, -1)})
    {
        px.push_back(
            fixedPoint(t.toScreen(frame.composePoint({sx * w.width / 2, sy * w.height / 2}))));
    }
    cv::polylines(m_frame, px, true, m_params.colours.window, 2, cv::LINE_AA, kShift);
}

void NavView::drawRobot(const NavScene& scene, const ViewTransform& t)
{
    const TPose2D& pose = *scene.robot;
    const cv::Point2d c = t.toScreen(pose.translation());
    if (scene.head_pan && m_params.head_length > 0)
    {
        const double len = m_params.head_length * t.scale();
        const double pan = pose.phi + *scene.head_pan;
        const cv::Point2d tip = c + len * t.screenDirection(pan);
        if (m_params.head_cone > 0)
        {
            for (const double side : {-0.5, 0.5})
            {
                cv::line(m_frame, fixedPoint(c),
                         fixedPoint(c + len * t.screenDirection(pan + side * m_params.head_cone)),
                         m_params.colours.head, 1, cv::LINE_AA, kShift);
            }
        }
        cv::line(m_frame, fixedPoint(c), fixedPoint(tip), m_params.colours.head, 2, cv::LINE_AA,
                 kShift);
    }
    const std::vector<TPoint2D>& body = scene.body ? *scene.body : m_defaultBody;
    std::vector<cv::Point> px;
    px.reserve(body.size());
    double front = 0, reach = 0;
    for (const auto& b : body)
    {
        px.push_back(fixedPoint(t.toScreen(pose.composePoint(b))));
        front = std::max(front, b.x);
        reach = std::max(reach, b.norm());
    }
    if (px.size() >= 3)
    {
        const std::vector<std::vector<cv::Point>> polys{px};
        cv::fillPoly(m_frame, polys, m_params.palette.robot, cv::LINE_AA, kShift);
        cv::polylines(m_frame, px, true, m_params.colours.robot_edge, 1, cv::LINE_AA, kShift);
    }
    const double frontPx = std::max(front * t.scale(), kMinRobotPx);
    cv::line(m_frame, fixedPoint(c), fixedPoint(c + frontPx * t.screenDirection(pose.phi)),
             m_params.colours.heading, 2, cv::LINE_AA, kShift);
    if (reach * t.scale() < kMinRobotPx)
    {
        cv::circle(m_frame, fixedPoint(c), static_cast<int>(kMinRobotPx * (1 << kShift)),
                   m_params.palette.robot, 2, cv::LINE_AA, kShift);
    }
}

void NavView::drawModeBox(const ModeBox& box)
{
    if (!m_modeBoxFor || m_modeBoxFor->target != box.target ||
        m_modeBoxFor->toggle_key != box.toggle_key)
    {
        const std::string text = modeBoxText(box);
        int baseline = 0;
        const cv::Size size = cv::getTextSize(text, kFont, m_params.mode_font, 1, &baseline);
        m_modeBox.create(size.height + baseline + 2 * kModeBoxPad, size.width + 2 * kModeBoxPad,
                         CV_8UC3);
        m_modeBox.setTo(m_params.colours.mode_box);
        cv::rectangle(m_modeBox, cv::Rect(0, 0, m_modeBox.cols, m_modeBox.rows),
                      m_params.colours.mode_box_edge, 1);
        cv::putText(m_modeBox, text, {kModeBoxPad, kModeBoxPad + size.height}, kFont,
                    m_params.mode_font, m_params.palette.text, 1, cv::LINE_AA);
        m_modeBoxFor = box;
    }
    m_modeBoxRect = cv::Rect(kModeBoxInset, kModeBoxInset, m_modeBox.cols, m_modeBox.rows) &
                    cv::Rect(0, 0, m_frame.cols, m_frame.rows);
    if (!m_modeBoxRect.empty())
    {
        m_modeBox(cv::Rect(0, 0, m_modeBoxRect.width, m_modeBoxRect.height))
            .copyTo(m_frame(m_modeBoxRect));
    }
}

}  // namespace marco::render
