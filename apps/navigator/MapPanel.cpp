// SPDX-License-Identifier: BSD-3-Clause
#include "MapPanel.h"

#include <wx/dcbuffer.h>

#include <cmath>

#include "WxImage.h"

namespace marco::gui
{
namespace
{
constexpr int kClickSlack = 4;  //!< px a click may move and still be a click
}  // namespace

MapPanel::MapPanel(wxWindow* parent, Callbacks callbacks)
    : wxPanel(parent, wxID_ANY, wxDefaultPosition, wxSize(800, 600), wxWANTS_CHARS),
      m_callbacks(std::move(callbacks)),
      m_view(cv::Size(800, 600)),
      m_sonars(std::make_shared<render::SonarHistory>())
{
    SetBackgroundStyle(wxBG_STYLE_PAINT);  // everything is drawn off-screen: no erasing
    SetName("map");
    Bind(wxEVT_PAINT, &MapPanel::onPaint, this);
    Bind(wxEVT_SIZE, &MapPanel::onSize, this);
    for (const auto type : {wxEVT_LEFT_DOWN, wxEVT_LEFT_UP, wxEVT_RIGHT_DOWN, wxEVT_RIGHT_UP,
                            wxEVT_MOTION, wxEVT_MOUSEWHEEL})
    {
        Bind(type, &MapPanel::onMouse, this);
    }
    m_scene.sonars = m_sonars;
}

cv::Size MapPanel::screen() const
{
    const wxSize s = GetClientSize();
    return {std::max(s.x, 1), std::max(s.y, 1)};
}

void MapPanel::show(const session::Snapshot& snap, const render::ModeBox& keys)
{
    if (snap.raster != m_fittedFor)
    {
        m_fittedFor = snap.raster;
        m_sonars->clear();
        fit();
    }
    m_scene.map = snap.raster;
    const bool robot = !snap.robot_name.empty();
    if (robot)
    {
        m_sonars->add(snap.robot.sonars, snap.robot.odometry);
        m_scene.robot = snap.robot.odometry;
    }
    else
    {
        m_scene.robot.reset();
    }
    m_scene.trail = robot ? snap.trail : nullptr;
    m_scene.plan = snap.plan;
    m_scene.path = snap.path;
    m_scene.goal = snap.plan ? std::optional(snap.plan->goal) : std::nullopt;
    m_scene.head_pan = snap.head ? std::optional(snap.head->state.pan.position) : std::nullopt;
    m_scene.keys = keys;
    m_scene.particles = snap.localization ? snap.localization->particles : nullptr;
    if (m_drag != Drag::Window)
    {
        m_scene.window = m_resolutionWindow;
    }
    redraw();
}

void MapPanel::redraw()
{
    m_view.setScreenSize(screen());
    m_drawn = m_view.transform(m_scene.robot);
    m_renderer.draw(m_scene, m_drawn);
    Refresh(false);
}

void MapPanel::setMode(render::ViewMode mode)
{
    m_view.setMode(mode);
    redraw();
}

void MapPanel::zoomBy(double factor)
{
    const cv::Size s = screen();
    m_view.zoom(cv::Point2d(s.width / 2.0, s.height / 2.0), factor);
    redraw();
}

void MapPanel::fit()
{
    m_view.setScreenSize(screen());
    if (m_scene.map || m_fittedFor)
    {
        const auto [lo, hi] = render::rasterBounds(*(m_fittedFor ? m_fittedFor : m_scene.map));
        m_view.fit(lo, hi);  // (as marco map render --view fits it)
    }
    else
    {
        const mrpt::math::TPose2D at = m_scene.robot.value_or(mrpt::math::TPose2D{});
        m_view.fit({at.x - 5, at.y - 5}, {at.x + 5, at.y + 5});
    }
    redraw();
}

void MapPanel::setWindowTool(bool on)
{
    m_windowTool = on;
    if (!on && m_drag == Drag::Window)
    {
        m_drag = Drag::None;
    }
    redraw();
}

void MapPanel::setPoseTool(bool on)
{
    m_poseTool = on;
    if (!on && m_drag == Drag::Pose)
    {
        m_drag = Drag::None;
        m_scene.pose_arrow.reset();
    }
    redraw();
}

void MapPanel::setResolutionWindow(const std::optional<render::ResolutionWindow>& w)
{
    m_resolutionWindow = w;
    m_scene.window = w;
    redraw();
}

void MapPanel::setSonarCapacity(std::size_t n)
{
    m_sonars->setCapacity(n);
}

double MapPanel::paintsPerSecond() const
{
    return m_paints.perSecond(pacing::FrameRate::Clock::now());
}

void MapPanel::onPaint(wxPaintEvent&)
{
    m_paints.frame(pacing::FrameRate::Clock::now());
    wxAutoBufferedPaintDC dc(this);
    const cv::Mat& picture = m_renderer.image();
    if (picture.empty())
    {
        dc.Clear();
        return;
    }
    copyToWxBitmap(picture, m_bitmap);
    dc.DrawBitmap(m_bitmap, 0, 0);
}

void MapPanel::onSize(wxSizeEvent& e)
{
    redraw();
    e.Skip();
}

void MapPanel::onMouse(wxMouseEvent& e)
{
    const wxPoint at = e.GetPosition();
    const cv::Point2d here(at.x, at.y);
    if (e.GetEventType() == wxEVT_MOUSEWHEEL)
    {
        const double factor = e.GetWheelRotation() > 0 ? 1.25 : 0.8;
        m_view.zoom(here, factor);
        redraw();
        return;
    }
    if (e.LeftDown() || e.RightDown())
    {
        SetFocus();
        m_from = m_last = at;
        if (e.LeftDown())
        {
            m_drag = m_poseTool                        ? Drag::Pose
                     : e.ControlDown() && m_windowTool ? Drag::Window
                                                       : Drag::Click;
            if (m_drag == Drag::Pose)
            {
                const mrpt::math::TPoint2D p = m_drawn.toWorld(here);
                m_scene.pose_arrow =
                    mrpt::math::TPose2D(p.x, p.y, m_scene.robot ? m_scene.robot->phi : 0.0);
                redraw();
            }
        }
        else
        {
            m_drag = e.ControlDown() ? Drag::Rotate : Drag::Pan;
        }
        if (!HasCapture())
        {
            CaptureMouse();
        }
        return;
    }
    if (e.Dragging() && m_drag != Drag::None)
    {
        const cv::Point2d last(m_last.x, m_last.y);
        switch (m_drag)
        {
            case Drag::Pan:
                m_view.pan(here - last);
                break;
            case Drag::Rotate:
                m_view.rotateByDrag(last, here);
                break;
            case Drag::Window:
            {
                const render::ViewTransform& t = m_drawn;
                const cv::Point2d a(m_from.x, m_from.y);
                render::ResolutionWindow w;
                w.centre = t.toWorld((a + here) / 2.0);
                w.width = std::max(std::abs(here.x - a.x), 1.0) / t.scale();
                w.height = std::max(std::abs(here.y - a.y), 1.0) / t.scale();
                w.angle = -t.rotation();  // a rectangle upright on the screen
                m_scene.window = w;
                break;
            }
            case Drag::Pose:
            {
                const mrpt::math::TPoint2D a = m_drawn.toWorld(cv::Point2d(m_from.x, m_from.y));
                const mrpt::math::TPoint2D b = m_drawn.toWorld(here);
                m_scene.pose_arrow =
                    mrpt::math::TPose2D(a.x, a.y, std::atan2(b.y - a.y, b.x - a.x));
                break;
            }
            case Drag::Click:
            case Drag::None:
                break;
        }
        m_last = at;
        redraw();
        return;
    }
    if (e.LeftUp() || e.RightUp())
    {
        if (HasCapture())
        {
            ReleaseMouse();
        }
        const Drag was = std::exchange(m_drag, Drag::None);
        const bool still =
            std::abs(at.x - m_from.x) <= kClickSlack && std::abs(at.y - m_from.y) <= kClickSlack;
        if (was == Drag::Click && still && m_callbacks.goal)
        {
            m_callbacks.goal(m_drawn.toWorld(here));
        }
        else if (was == Drag::Pose && m_scene.pose_arrow)
        {
            const mrpt::math::TPose2D pose = *m_scene.pose_arrow;
            m_scene.pose_arrow.reset();
            m_poseTool = false;  // (one pose a time, as the tool is meant)
            if (m_callbacks.pose)
            {
                m_callbacks.pose(pose);
            }
        }
        else if (was == Drag::Window && m_scene.window && !still && m_callbacks.window)
        {
            m_resolutionWindow = m_scene.window;
            m_callbacks.window(*m_scene.window);
        }
        m_scene.window = m_resolutionWindow;
        redraw();
    }
}

}  // namespace marco::gui
