// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/Units.h>
#include <marco/render/MapCanvas.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace marco::render
{
using map::CellClass;

MapCanvas::MapCanvas(const map::Raster& raster, int width, int height, const Palette& palette)
    : m_palette(palette)
{
    const int nx = static_cast<int>(raster.width()), ny = static_cast<int>(raster.height());
    const double res = raster.resolution();
    cv::Mat cells(ny, nx, CV_8UC3);
    auto colourOf = [&](CellClass c) -> cv::Vec3b
    {
        cv::Scalar s;
        switch (c)
        {
            case CellClass::Free:
                s = palette.free;
                break;
            case CellClass::Movable:
                s = palette.movable;
                break;
            case CellClass::Unknown:
                s = palette.unknown;
                break;
            default:
                s = palette.obstacle;
                break;
        }
        return cv::Vec3b(static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2]));
    };
    for (int cy = 0; cy < ny; ++cy)
    {
        auto* row = cells.ptr<cv::Vec3b>(ny - 1 - cy);  // top row = highest y
        for (int cx = 0; cx < nx; ++cx)
        {
            row[cx] = colourOf(raster.at(cx, cy));
        }
    }

    m_xmin = raster.grid.getXMin();
    m_ymax = raster.grid.getYMin() + ny * res;
    if (width <= 0 || height <= 0)
    {
        m_image = cells;
        m_scale = 1.0 / res;
        return;
    }
    const double k = std::min(static_cast<double>(width) / nx, static_cast<double>(height) / ny);
    const int w = std::max(1, static_cast<int>(std::lround(nx * k)));
    const int h = std::max(1, static_cast<int>(std::lround(ny * k)));
    cv::Mat scaled;
    if (k < 1.0)
    {
        // keep thin walls visible: widen dark features by the shrink factor first
        const int kernel = static_cast<int>(std::ceil(1.0 / k));
        cv::Mat eroded;
        cv::erode(cells, eroded, cv::getStructuringElement(cv::MORPH_RECT, {kernel, kernel}));
        cv::resize(eroded, scaled, {w, h}, 0, 0, cv::INTER_AREA);
    }
    else
    {
        cv::resize(cells, scaled, {w, h}, 0, 0, cv::INTER_NEAREST);
    }
    m_image = cv::Mat(height, width, CV_8UC3, palette.background);
    const int ox = (width - w) / 2, oy = (height - h) / 2;
    scaled.copyTo(m_image(cv::Rect(ox, oy, w, h)));
    m_scale = k / res;
    m_offsetX = ox;
    m_offsetY = oy;
}

cv::Point2d MapCanvas::toPixel(const mrpt::math::TPoint2D& p) const
{
    return {m_offsetX + (p.x - m_xmin) * m_scale, m_offsetY + (m_ymax - p.y) * m_scale};
}

namespace
{
constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
cv::Point fixedPoint(const cv::Point2d& p)
{
    return {static_cast<int>(std::lround(p.x * (1 << kShift))),
            static_cast<int>(std::lround(p.y * (1 << kShift)))};
}
}  // namespace

void MapCanvas::drawPose(const mrpt::math::TPose2D& pose, double radius_m, const cv::Scalar& colour)
{
    const double r = std::max(3.0, radius_m * m_scale);
    const cv::Point2d c = toPixel(pose.translation());
    const cv::Point2d tip = toPixel(pose.composePoint({radius_m * 1.3, 0}));
    const int t = std::max(1, static_cast<int>(r / 8));
    cv::circle(m_image, fixedPoint(c), static_cast<int>(std::lround(r * (1 << kShift))), colour, t,
               cv::LINE_AA, kShift);
    cv::line(m_image, fixedPoint(c), fixedPoint(tip), colour, t, cv::LINE_AA, kShift);
}

void MapCanvas::drawMarker(const mrpt::math::TPoint2D& p, const std::string& label,
                           const cv::Scalar& colour)
{
    const cv::Point c = toPixel(p);
    cv::drawMarker(m_image, c, colour, cv::MARKER_CROSS, 12, 2, cv::LINE_AA);
    if (!label.empty())
    {
        cv::putText(m_image, label, c + cv::Point(8, -6), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1,
                    cv::LINE_AA);
    }
}

void MapCanvas::drawPolyline(const std::vector<mrpt::math::TPoint2D>& points,
                             const cv::Scalar& colour, int thickness, bool closed)
{
    std::vector<cv::Point> px;
    px.reserve(points.size());
    for (const auto& p : points)
    {
        px.push_back(fixedPoint(toPixel(p)));
    }
    if (px.size() >= 2)
    {
        cv::polylines(m_image, px, closed, colour, thickness, cv::LINE_AA, kShift);
    }
}

void MapCanvas::drawDot(const mrpt::math::TPoint2D& p, int radius_px, const cv::Scalar& colour)
{
    cv::circle(m_image, fixedPoint(toPixel(p)), radius_px * (1 << kShift), colour, cv::FILLED,
               cv::LINE_AA, kShift);
}

void MapCanvas::save(const std::string& path) const
{
    bool ok = false;
    try
    {
        ok = cv::imwrite(path, m_image);
    }
    catch (const cv::Exception& e)
    {
        throw std::runtime_error(path + ": cannot write the image: " + e.what());
    }
    if (!ok)
    {
        throw std::runtime_error(path +
                                 ": cannot write the image (use .png, .jpg, .bmp or .tif, and a "
                                 "folder you can write to)");
    }
}

MapCanvas renderMap(const map::Raster& raster, const map::World& world, const RenderParams& params,
                    const Palette& palette)
{
    MapCanvas canvas(raster, params.width, params.height, palette);
    if (params.draw_goals)
    {
        for (const auto& g : world.goals)
        {
            canvas.drawMarker(g.pose.translation(), g.name, palette.goal);
        }
    }
    if (params.draw_start && world.start)
    {
        canvas.drawPose(*world.start, mm2m(params.robot_radius_mm), palette.start);
    }
    return canvas;
}

}  // namespace marco::render
