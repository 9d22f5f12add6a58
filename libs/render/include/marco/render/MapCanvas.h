// SPDX-License-Identifier: BSD-3-Clause
// A picture of a rasterised map, as the thesis drew it [4.2.3]: obstacles black, free space
// white, movable objects in a shade of their own; with a world → pixel transform to draw on.
#pragma once

#include <marco/map/Rasterizer.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace marco::render
{
/** Colours (BGR) of the cell classes and the markers. */
struct Palette
{
    cv::Scalar free{255, 255, 255};
    cv::Scalar obstacle{0, 0, 0};       //!< outside the outline, fixed objects, lines, points
    cv::Scalar movable{190, 140, 90};   //!< movable objects (003): steel blue
    cv::Scalar unknown{205, 205, 205};  //!< unknown cells of imported grids
    cv::Scalar background{235, 235, 235};  //!< letterbox around a map that does not fill the image
    cv::Scalar start{0, 0, 220};        //!< start pose: red
    cv::Scalar goal{0, 160, 0};         //!< named goals: green
};

class MapCanvas
{
public:
    /** Draws the raster. width/height 0 = one pixel per cell; otherwise the image is exactly
     *  width x height with the map scaled to fit, centred. */
    explicit MapCanvas(const map::Raster& raster, int width = 0, int height = 0,
                       const Palette& palette = {});

    const cv::Mat& image() const { return m_image; }
    const Palette& palette() const { return m_palette; }
    double pixelsPerMetre() const { return m_scale; }

    /** World point (m) → pixel (sub-pixel, x right, y down). */
    cv::Point2d toPixel(const mrpt::math::TPoint2D& p) const;

    /** A robot-sized circle with a line along the heading. */
    void drawPose(const mrpt::math::TPose2D& pose, double radius_m, const cv::Scalar& colour);
    /** A cross with a label. */
    void drawMarker(const mrpt::math::TPoint2D& p, const std::string& label, const cv::Scalar& colour);
    void drawPolyline(const std::vector<mrpt::math::TPoint2D>& points, const cv::Scalar& colour,
                      int thickness = 1, bool closed = false);
    void drawDot(const mrpt::math::TPoint2D& p, int radius_px, const cv::Scalar& colour);

    /** Writes the image; the extension picks the format. Throws std::runtime_error. */
    void save(const std::string& path) const;

private:
    cv::Mat m_image;
    Palette m_palette;
    double m_scale{1};      //!< pixels per metre
    double m_offsetX{0};    //!< pixel x of world x = xmin
    double m_offsetY{0};    //!< pixel y of world y = ymax
    double m_xmin{0};
    double m_ymax{0};
};

struct RenderParams
{
    int width{0};   //!< 0: one pixel per cell
    int height{0};
    bool draw_start{true};
    bool draw_goals{true};
    /** (Default=250 mm) radius of the start pose marker: about the Pioneer 2-DX's half length. */
    double robot_radius_mm{250.0};
};

/** The thesis' map picture with the start pose and goals marked. */
MapCanvas renderMap(const map::Raster& raster, const map::World& world,
                    const RenderParams& params = {}, const Palette& palette = {});

}  // namespace marco::render
