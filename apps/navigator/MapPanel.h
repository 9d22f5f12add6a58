// SPDX-License-Identifier: BSD-3-Clause
// The navigation map zone: the session's snapshot drawn by the renderer the command line uses
// (render::NavView), composed off-screen and blitted, so it never flickers. The mouse: left
// click sets the goal; Ctrl + left drag draws the resolution window; with the pose tool, a left
// drag gives the robot's pose to the localiser ("set pose here": where the press was, heading
// towards the release; a click keeps the heading); right drag pans; Ctrl +
// right drag rotates (away from the centre turns clockwise); the wheel zooms. Pan and rotate
// are off in the robot-centred view.
#pragma once

#include <marco/pacing/FrameRate.h>
#include <marco/render/NavView.h>
#include <marco/render/SonarHistory.h>
#include <marco/render/ViewTransform.h>
#include <marco/session/Snapshot.h>
#include <wx/bitmap.h>
#include <wx/panel.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace marco::gui
{
class MapPanel : public wxPanel
{
public:
    struct Callbacks
    {
        std::function<void(const mrpt::math::TPoint2D&)> goal;        //!< left click
        std::function<void(const render::ResolutionWindow&)> window;  //!< Ctrl + left drag
        std::function<void(const mrpt::math::TPose2D&)> pose;         //!< the pose tool's drag
    };
    MapPanel(wxWindow* parent, Callbacks callbacks);

    /** What this snapshot shows (the keys' target in the mode box); redraws. */
    void show(const session::Snapshot& snap, const render::ModeBox& keys);
    void setMode(render::ViewMode mode);
    render::ViewMode mode() const { return m_view.mode(); }
    /** Zooms about the centre (factor > 1 zooms in). */
    void zoomBy(double factor);
    /** The whole map (or the robot's surroundings) on the screen. */
    void fit();
    /** Draws (Ctrl + left drag) and shows the resolution window. */
    void setWindowTool(bool on);
    bool windowTool() const { return m_windowTool; }
    /** The next left drag gives the robot's pose (then the tool is off again). */
    void setPoseTool(bool on);
    bool poseTool() const { return m_poseTool; }
    /** The resolution window as the planner has it (none: off). */
    void setResolutionWindow(const std::optional<render::ResolutionWindow>& w);
    void setSonarCapacity(std::size_t n);
    /** The picture shown now, BGR, the panel's size. */
    const cv::Mat& picture() const { return m_renderer.image(); }
    /** The transform the picture was drawn with. */
    const render::ViewTransform& transform() const { return m_drawn; }
    const render::NavView& renderer() const { return m_renderer; }
    /** The times the panel has been painted. */
    std::uint64_t framesPainted() const { return m_paints.frames(); }
    /** Paints per second over the last second. */
    double paintsPerSecond() const;
    /** The sonar echoes drawn (the 3D view shows the same). */
    std::shared_ptr<const render::SonarHistory> sonars() const { return m_sonars; }

private:
    void redraw();
    void onPaint(wxPaintEvent&);
    void onSize(wxSizeEvent&);
    void onMouse(wxMouseEvent&);
    cv::Size screen() const;

    Callbacks m_callbacks;
    render::NavView m_renderer;
    render::MapView m_view;
    render::ViewTransform m_drawn;
    std::shared_ptr<render::SonarHistory> m_sonars;
    render::NavScene m_scene;
    std::shared_ptr<const map::Raster> m_fittedFor;  //!< the map last fitted to the screen
    bool m_windowTool{false};
    bool m_poseTool{false};
    std::optional<render::ResolutionWindow> m_resolutionWindow;
    pacing::FrameRate m_paints;
    wxBitmap m_bitmap;  //!< the picture as painted, kept from paint to paint
    enum class Drag
    {
        None,
        Pan,
        Rotate,
        Window,
        Pose,
        Click
    };
    Drag m_drag{Drag::None};
    wxPoint m_from, m_last;
};

}  // namespace marco::gui
