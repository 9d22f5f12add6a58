// SPDX-License-Identifier: BSD-3-Clause
// The navigator's main window: menus, toolbar, the map (with its 3D tab), the controls, the
// camera images, the message box and the status bar, over a session. It reads the session's
// snapshots and posts commands; what to ask and what applies comes from marco::ui.
#pragma once

#include <marco/control/DirectControl.h>
#include <marco/control/JoystickReader.h>
#include <marco/render/NavView.h>
#include <marco/session/Session.h>
#include <marco/session/SessionOutput.h>
#include <marco/ui/GoalFlow.h>
#include <marco/ui/NavigatorSettings.h>
#include <marco/ui/WindowState.h>
#include <wx/frame.h>
#include <wx/timer.h>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

class wxNotebook;
class wxProgressDialog;
class wxToolBar;

namespace marco::gui
{
class CameraPanel;
class FormDialog;
class ControlsPanel;
class MapPanel;
class MessagePanel;
class ReplayBar;
class View3DPanel;

/** What the window is started with (the command line). */
struct StartUp
{
    ui::NavigatorSettings settings;
    std::string settings_file;  //!< loaded from ("" : the remembered ones or the defaults)
    bool connect_robot{false};  //!< --robot given: connect at start
    bool connect_ptu{false};
    bool connect_camera{false};
    std::string probe;  //!< --probe FILE: what the window shows, as JSON, for tests
};

class MainFrame : public wxFrame
{
public:
    explicit MainFrame(StartUp start);
    ~MainFrame() override;

private:
    // ---- building ----
    void buildMenus();
    void buildToolBar();
    void buildZones();
    // ---- every tick ----
    void onTimer(wxTimerEvent&);
    void readInput();
    void showState(const session::Snapshot& snap, const ui::WindowState& w);
    void ask(const session::Snapshot& snap, const ui::WindowState& w);
    /** Asks the question (a modal dialog) once this tick is over. */
    void askLater(std::function<void()> question);
    void writeProbe(const session::Snapshot& snap);
    // ---- what the user does ----
    void post(const session::Command& c);
    void post(const std::vector<session::Command>& commands);
    void onGoal(const mrpt::math::TPoint2D& goal);
    /** "Set pose here": the sonar localiser started at pose. */
    void onPose(const mrpt::math::TPose2D& pose);
    void onResolutionWindow(const render::ResolutionWindow& w);
    void onCharHook(wxKeyEvent& e);
    void onClose(wxCloseEvent& e);
    /** A file chooser (the ticks go on under it); the path chosen, or none. */
    std::optional<std::string> askForFile(const char* title, const char* folder, const char* name,
                                          const char* wildcard, long style,
                                          const std::string& dialog_name = "");
    void loadMap();
    void connectRobot(bool on);
    void connectHead(bool on);
    void connectCamera(bool on);
    void toggleRecording();
    void replay();
    void saveMapImage(const std::string& path);
    void saveImageAsked();
    void loadSettings();
    void saveSettings();
    void applySettings(bool first);
    void showKeysHelp();
    void openPlanning();
    void openSettings();
    void openBehaviours();
    /** Shows d modally (the probe reports it while it is open); its answer. */
    int showDialog(FormDialog& d);
    void showAbout();
    /** The settings as the session has them now (behaviours from the latest snapshot). */
    ui::NavigatorSettings currentSettings() const;
    /** Runs f, turning an exception into a line in the message box. */
    template <class F>
    void guarded(const char* what, F&& f);

    ui::NavigatorSettings m_settings;
    std::string m_probePath;
    std::unique_ptr<session::Session> m_session;
    std::unique_ptr<session::SessionOutput> m_output;
    std::unique_ptr<control::DirectControl> m_control;
    std::unique_ptr<control::JoystickReader> m_joystick;
    ui::GoalFlow m_flow;
    ui::MessageFeed m_feed;
    ui::WindowState m_state;
    std::shared_ptr<const session::Snapshot> m_snapshot;
    bool m_asking{false};  //!< a question's dialog is open (ticks go on under it)
    bool m_linkWasUp{false};
    std::string m_robotAddress;  //!< what was connected to, for reconnecting
    std::string m_joystickSaid;
    wxProgressDialog* m_progress{nullptr};
    std::chrono::steady_clock::time_point m_started{std::chrono::steady_clock::now()};
    std::chrono::steady_clock::time_point m_lastProbe{};
    std::uint64_t m_probes{0};
    wxTimer m_timer;
    wxNotebook* m_notebook{};
    MapPanel* m_map{};
    View3DPanel* m_view3d{};
    ControlsPanel* m_controls{};
    CameraPanel* m_camera{};
    MessagePanel* m_messages{};
    ReplayBar* m_replay{};
    wxToolBar* m_toolbar{};
};

}  // namespace marco::gui
