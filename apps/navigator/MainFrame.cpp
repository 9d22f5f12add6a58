// SPDX-License-Identifier: BSD-3-Clause
#include "MainFrame.h"

#include <marco/control/Joystick.h>
#include <marco/render/MapCanvas.h>
#include <marco/render/PlanImage.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/ui/KeysHelp.h>
#include <mrpt/core/bits_math.h>
#include <wx/aboutdlg.h>
#include <wx/artprov.h>
#include <wx/choice.h>
#include <wx/filedlg.h>
#include <wx/menu.h>
#include <wx/msgdlg.h>
#include <wx/notebook.h>
#include <wx/progdlg.h>
#include <wx/sizer.h>
#include <wx/slider.h>
#include <wx/splitter.h>
#include <wx/statusbr.h>
#include <wx/textctrl.h>
#include <wx/tglbtn.h>
#include <wx/toolbar.h>
#include <wx/utils.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "BehavioursDialog.h"
#include "CameraPanel.h"
#include "ControlsPanel.h"
#include "MapPanel.h"
#include "MessagePanel.h"
#include "PlanningDialog.h"
#include "ReplayBar.h"
#include "SettingsDialog.h"
#include "View3DPanel.h"

namespace marco::gui
{
namespace cmd = session::command;

namespace
{
enum Id
{
    ID_LOAD_MAP = wxID_HIGHEST + 1,
    ID_NEW_MAP,
    ID_CLOSE_MAP,
    ID_LOAD_SETTINGS,
    ID_SAVE_SETTINGS,
    ID_RECORD,
    ID_REPLAY,
    ID_SAVE_IMAGE,
    ID_CONNECT_ROBOT,
    ID_CONNECT_PTU,
    ID_CONNECT_BOTH,
    ID_CONNECT_CAMERA,
    ID_BEHAVIOURS,
    ID_STOP,
    ID_PLANNING,
    ID_SETTINGS,
    ID_VIEW_WORLD,
    ID_VIEW_ROBOT,
    ID_ZOOM_IN,
    ID_ZOOM_OUT,
    ID_FIT,
    ID_WINDOW_TOOL,
    ID_VIEW_3D,
    ID_CANCEL,
    ID_KEYS_HELP,
    ID_TOOL_CONNECT,
    ID_POSE_TOOL,
    ID_LOCALIZE_GLOBAL,
    ID_LOCALIZE_STOP,
};

}  // namespace

template <class F>
void MainFrame::guarded(const char* what, F&& f)
{
    try
    {
        f();
    }
    catch (const std::exception& e)
    {
        m_messages->append(std::string(what) + ": " + e.what());
    }
}

MainFrame::MainFrame(StartUp start)
    : wxFrame(nullptr, wxID_ANY, "MARCO Navigator", wxDefaultPosition, wxSize(1280, 960)),
      m_settings(std::move(start.settings)),
      m_probePath(std::move(start.probe)),
      m_timer(this)
{
    SetName("marco_navigator");
    session::SessionParams p;
    p.planner = m_settings.planner;
    p.localization = m_settings.localization;
    m_session = std::make_unique<session::Session>(p);
    m_output = std::make_unique<session::SessionOutput>(*m_session);
    m_control = std::make_unique<control::DirectControl>(*m_output, m_settings.control);
    buildMenus();
    buildToolBar();
    buildZones();
    CreateStatusBar(4);
    Bind(wxEVT_TIMER, &MainFrame::onTimer, this);
    Bind(wxEVT_CHAR_HOOK, &MainFrame::onCharHook, this);
    Bind(wxEVT_CLOSE_WINDOW, &MainFrame::onClose, this);
    if (!start.settings_file.empty())
    {
        m_messages->append("settings " + start.settings_file);
    }
    applySettings(true);
    if (start.connect_robot)
    {
        connectRobot(true);
    }
    if (start.connect_ptu)
    {
        connectHead(true);
    }
    if (start.connect_camera)
    {
        connectCamera(true);
    }
    m_snapshot = m_session->snapshot();
    m_timer.Start(static_cast<int>(1000.0 / m_settings.window.refresh_hz));
}

MainFrame::~MainFrame()
{
    m_timer.Stop();
    m_control.reset();
    m_output.reset();
    m_session.reset();  // (stops the loop, finishes a recording, stops the robot)
}

// ---- building ----
void MainFrame::buildMenus()
{
    auto* file = new wxMenu;
    file->Append(ID_LOAD_MAP, "&Load map...\tCtrl+M",
                 "Open a map (thesis, ARIA, ROS, MRPT, image)");
    file->Append(ID_NEW_MAP, "&New blank map\tCtrl+N", "A map with nothing on it");
    file->Append(ID_CLOSE_MAP, "&Close map\tCtrl+W", "Close the map (the robot disconnected)");
    file->AppendSeparator();
    file->Append(ID_LOAD_SETTINGS, "Load se&ttings...", "Settings from an INI file (a mission)");
    file->Append(ID_SAVE_SETTINGS, "Sa&ve settings...", "The settings into an INI file");
    file->AppendSeparator();
    file->AppendCheckItem(ID_RECORD, "&Record rawlog\tCtrl+R", "Record the robot into a rawlog");
    file->Append(ID_REPLAY, "Re&play rawlog...\tCtrl+O", "Play a rawlog in the view");
    file->Append(ID_SAVE_IMAGE, "&Save image...\tCtrl+S",
                 "The map with the planned and followed paths, PNG or TIFF");
    file->AppendSeparator();
    file->Append(wxID_EXIT, "E&xit\tCtrl+Q");

    auto* connection = new wxMenu;
    connection->AppendCheckItem(ID_CONNECT_ROBOT, "&Robot\tCtrl+1",
                                "Connect or disconnect the robot");
    connection->AppendCheckItem(ID_CONNECT_PTU, "&Pan-tilt\tCtrl+2",
                                "Connect or disconnect the pan-tilt head");
    connection->AppendCheckItem(ID_CONNECT_BOTH, "&Both\tCtrl+3", "The robot and the pan-tilt");
    connection->AppendCheckItem(ID_CONNECT_CAMERA, "&Camera\tCtrl+4", "Start or stop the camera");

    auto* behaviours = new wxMenu;
    behaviours->Append(ID_BEHAVIOURS, "&Behaviours...\tCtrl+B",
                       "Switch and tune the behaviours, load activities");
    behaviours->AppendCheckItem(ID_STOP, "&Stop\tCtrl+Space", "The Stop behaviour");

    auto* planning = new wxMenu;
    planning->Append(ID_PLANNING, "&Path planning...\tCtrl+P", "The planner's settings");
    planning->Append(ID_CANCEL, "&Cancel navigation\tEsc", "Stop planning or following");

    auto* localisation = new wxMenu;
    localisation->AppendCheckItem(ID_POSE_TOOL, "&Set pose here",
                                  "The next left drag on the map gives the robot's pose to the "
                                  "sonar localiser: where you press, heading where you release");
    localisation->Append(ID_LOCALIZE_GLOBAL, "Localise &globally",
                         "The sonar localiser's particles over the whole free space");
    localisation->Append(ID_LOCALIZE_STOP, "S&top localising",
                         "The robot's pose is its odometry again");

    auto* settings = new wxMenu;
    settings->Append(ID_SETTINGS, "&Settings...\tCtrl+E", "Connection and navigator settings");

    auto* view = new wxMenu;
    view->AppendRadioItem(ID_VIEW_WORLD, "&World-centred\tCtrl+Shift+W");
    view->AppendRadioItem(ID_VIEW_ROBOT, "&Robot-centred\tCtrl+Shift+R");
    view->AppendSeparator();
    view->Append(ID_ZOOM_IN, "Zoom &in\tCtrl+=");
    view->Append(ID_ZOOM_OUT, "Zoom &out\tCtrl+-");
    view->Append(ID_FIT, "&Fit\tCtrl+0");
    view->AppendCheckItem(ID_VIEW_3D, "&3D view\tF3",
                          "The 3D view tab (walls, robot, echoes, path, head)");
    view->AppendCheckItem(ID_WINDOW_TOOL, "Resolution &window",
                          "Ctrl + left drag draws the planner's resolution window");

    auto* help = new wxMenu;
    help->Append(ID_KEYS_HELP, "&Keys and mouse\tF1");
    help->Append(wxID_ABOUT, "&About");

    auto* bar = new wxMenuBar;
    bar->Append(file, "&File");
    bar->Append(connection, "&Connection");
    bar->Append(behaviours, "&Behaviours");
    bar->Append(planning, "&Path planning");
    bar->Append(localisation, "&Localisation");
    bar->Append(settings, "&Settings");
    bar->Append(view, "&View");
    bar->Append(help, "&Help");
    SetMenuBar(bar);

    const auto on = [this](int id, auto f)
    {
        Bind(
            wxEVT_MENU, [this, f](wxCommandEvent& e) { guarded("menu", [&] { f(e); }); }, id);
    };
    on(ID_LOAD_MAP, [this](wxCommandEvent&) { loadMap(); });
    on(ID_NEW_MAP, [this](wxCommandEvent&) { post(cmd::NewBlankMap{20.0}); });
    on(ID_CLOSE_MAP, [this](wxCommandEvent&) { post(cmd::CloseMap{}); });
    on(ID_LOAD_SETTINGS, [this](wxCommandEvent&) { loadSettings(); });
    on(ID_SAVE_SETTINGS, [this](wxCommandEvent&) { saveSettings(); });
    on(ID_RECORD, [this](wxCommandEvent&) { toggleRecording(); });
    on(ID_REPLAY, [this](wxCommandEvent&) { replay(); });
    on(ID_SAVE_IMAGE, [this](wxCommandEvent&) { saveImageAsked(); });
    on(wxID_EXIT, [this](wxCommandEvent&) { Close(); });
    on(ID_CONNECT_ROBOT, [this](wxCommandEvent&) { connectRobot(!m_state.robot_connected); });
    on(ID_CONNECT_PTU, [this](wxCommandEvent&) { connectHead(!m_state.head_connected); });
    on(ID_CONNECT_BOTH,
       [this](wxCommandEvent&)
       {
           const bool both = !(m_state.robot_connected && m_state.head_connected);
           connectRobot(both);
           connectHead(both);
       });
    on(ID_CONNECT_CAMERA, [this](wxCommandEvent&) { connectCamera(!m_state.camera_on); });
    on(ID_STOP,
       [this](wxCommandEvent&) {
           post(cmd::SwitchBehaviour{"stop", !m_state.stop_active});
       });
    on(ID_CANCEL,
       [this](wxCommandEvent&)
       {
           post(m_flow.cancel());
           post(cmd::CancelNavigation{});
       });
    on(ID_VIEW_WORLD, [this](wxCommandEvent&) { m_map->setMode(render::ViewMode::WorldCentred); });
    on(ID_VIEW_ROBOT, [this](wxCommandEvent&) { m_map->setMode(render::ViewMode::RobotCentred); });
    on(ID_ZOOM_IN, [this](wxCommandEvent&) { m_map->zoomBy(1.25); });
    on(ID_ZOOM_OUT, [this](wxCommandEvent&) { m_map->zoomBy(0.8); });
    on(ID_FIT, [this](wxCommandEvent&) { m_map->fit(); });
    on(ID_VIEW_3D, [this](wxCommandEvent&)
       { m_notebook->SetSelection(m_notebook->GetSelection() == 1 ? 0 : 1); });
    on(ID_WINDOW_TOOL, [this](wxCommandEvent&) { m_map->setWindowTool(!m_map->windowTool()); });
    on(ID_POSE_TOOL, [this](wxCommandEvent&) { m_map->setPoseTool(!m_map->poseTool()); });
    on(ID_LOCALIZE_GLOBAL, [this](wxCommandEvent&) { post(cmd::Localize{}); });
    on(ID_LOCALIZE_STOP, [this](wxCommandEvent&) { post(cmd::StopLocalizing{}); });
    on(ID_KEYS_HELP, [this](wxCommandEvent&) { showKeysHelp(); });
    on(ID_PLANNING, [this](wxCommandEvent&) { openPlanning(); });
    on(ID_SETTINGS, [this](wxCommandEvent&) { openSettings(); });
    on(ID_BEHAVIOURS, [this](wxCommandEvent&) { openBehaviours(); });
    on(wxID_ABOUT, [this](wxCommandEvent&) { showAbout(); });
}

void MainFrame::buildToolBar()
{
    m_toolbar = CreateToolBar(wxTB_HORIZONTAL | wxTB_TEXT);
    const wxSize icon(24, 24);
    const auto art = [&](const wxArtID& id)
    { return wxArtProvider::GetBitmap(id, wxART_TOOLBAR, icon); };
    m_toolbar->AddTool(ID_LOAD_MAP, "Map", art(wxART_FILE_OPEN), "Load map (Ctrl+M)");
    m_toolbar->AddCheckTool(ID_TOOL_CONNECT, "Connect", art(wxART_GO_FORWARD), wxNullBitmap,
                            "Connect or disconnect the robot (the plug)");
    m_toolbar->AddSeparator();
    m_toolbar->AddTool(ID_ZOOM_IN, "Zoom in", art(wxART_PLUS), "Zoom in (wheel up)");
    m_toolbar->AddTool(ID_ZOOM_OUT, "Zoom out", art(wxART_MINUS), "Zoom out (wheel down)");
    m_toolbar->AddTool(ID_FIT, "Fit", art(wxART_FULL_SCREEN), "The whole map");
    m_toolbar->AddCheckTool(ID_WINDOW_TOOL, "Window", art(wxART_CROSS_MARK), wxNullBitmap,
                            "Resolution window: Ctrl + left drag draws it");
    m_toolbar->AddCheckTool(ID_POSE_TOOL, "Pose", art(wxART_GO_DOWN), wxNullBitmap,
                            "Set pose here: drag on the map from the robot's place towards its "
                            "heading, and the sonar localiser starts there");
    m_toolbar->AddSeparator();
    m_toolbar->AddCheckTool(ID_STOP, "Stop", art(wxART_ERROR), wxNullBitmap,
                            "The Stop behaviour: the robot halts and only turns");
    m_toolbar->AddCheckTool(ID_RECORD, "Record", art(wxART_HARDDISK), wxNullBitmap,
                            "Record a rawlog (Ctrl+R)");
    m_toolbar->AddTool(ID_CANCEL, "Cancel", art(wxART_CLOSE), "Cancel the navigation (Esc)");
    m_toolbar->Realize();
    Bind(
        wxEVT_TOOL,
        [this](wxCommandEvent&)
        { guarded("connect", [&] { connectRobot(!m_state.robot_connected); }); },
        ID_TOOL_CONNECT);
}

void MainFrame::buildZones()
{
    // left: the map (and its 3D tab) over the message box; right: the controls and the images
    auto* left = new wxSplitterWindow(this, wxID_ANY, wxDefaultPosition, wxDefaultSize,
                                      wxSP_LIVE_UPDATE | wxSP_3D);
    // (the replay bar under the map, shown while a rawlog is replayed)
    auto* top = new wxPanel(left);
    m_notebook = new wxNotebook(top, wxID_ANY);
    m_map = new MapPanel(m_notebook,
                         {[this](const mrpt::math::TPoint2D& g) { onGoal(g); },
                          [this](const render::ResolutionWindow& w) { onResolutionWindow(w); },
                          [this](const mrpt::math::TPose2D& p) { onPose(p); }});
    m_view3d = new View3DPanel(m_notebook);
    m_notebook->AddPage(m_map, "Map", true);
    m_notebook->AddPage(m_view3d, "3D");
    m_replay = new ReplayBar(top, [this](const session::Command& c) { post(c); });
    auto* topBox = new wxBoxSizer(wxVERTICAL);
    topBox->Add(m_notebook, 1, wxEXPAND);
    topBox->Add(m_replay, 0, wxEXPAND);
    top->SetSizer(topBox);
    m_messages = new MessagePanel(left);
    left->SplitHorizontally(top, m_messages, -120);
    left->SetSashGravity(1.0);
    left->SetMinimumPaneSize(60);
    auto* side = new wxPanel(this);
    m_controls = new ControlsPanel(side,
                                   [this](const control::DirectControlParams& p)
                                   {
                                       guarded("speeds",
                                               [&]
                                               {
                                                   m_settings.control = p;
                                                   m_control->setParams(p);
                                               });
                                   });
    m_camera = new CameraPanel(side);
    auto* sideBox = new wxBoxSizer(wxVERTICAL);
    sideBox->Add(m_controls, 0, wxEXPAND | wxALL, 2);
    sideBox->Add(m_camera, 1, wxEXPAND | wxALL, 2);
    side->SetSizer(sideBox);
    auto* box = new wxBoxSizer(wxHORIZONTAL);
    box->Add(left, 1, wxEXPAND);
    box->Add(side, 0, wxEXPAND);
    SetSizer(box);
}

// ---- what the user does ----
void MainFrame::post(const session::Command& c)
{
    m_session->post(c);
}

void MainFrame::post(const std::vector<session::Command>& commands)
{
    for (const auto& c : commands)
    {
        m_session->post(c);
    }
}

void MainFrame::onPose(const mrpt::math::TPose2D& pose)
{
    if (!m_state.can_localize)
    {
        m_messages->append(m_state.robot_connected ? "set pose: there is no map to localise on"
                                                   : "set pose: connect the robot first");
        return;
    }
    post(cmd::Localize{pose});
}

void MainFrame::onGoal(const mrpt::math::TPoint2D& goal)
{
    if (!m_state.can_plan)
    {
        m_messages->append(m_state.robot_connected ? "goal: there is no map to plan on"
                                                   : "goal: connect the robot first");
        return;
    }
    char line[96];
    std::snprintf(line, sizeof line, "goal (%.0f, %.0f) mm: planning", goal.x * 1000,
                  goal.y * 1000);
    m_messages->append(line);
    post(m_flow.click(goal));
}

void MainFrame::onResolutionWindow(const render::ResolutionWindow& w)
{
    auto& r = m_settings.planner.roadmap;
    r.window_enabled = true;
    r.window_x = w.centre.x;
    r.window_y = w.centre.y;
    r.window_width = w.width;
    r.window_height = w.height;
    r.window_angle = w.angle;
    post(cmd::SetPlannerParams{m_settings.planner});
    char line[128];
    std::snprintf(line, sizeof line, "resolution window at (%.0f, %.0f) mm, %.0f x %.0f mm",
                  w.centre.x * 1000, w.centre.y * 1000, w.width * 1000, w.height * 1000);
    m_messages->append(line);
}

void MainFrame::onCharHook(wxKeyEvent& e)
{
    const int code = e.GetKeyCode();
    const bool toggle =
        (m_settings.window.toggle_key == "Tab" && code == WXK_TAB) ||
        (m_settings.window.toggle_key == "Space" && code == WXK_SPACE) ||
        (m_settings.window.toggle_key.size() == 1 && !e.HasAnyModifiers() &&
         std::toupper(code) == std::toupper(m_settings.window.toggle_key[0])) ||
        (m_settings.window.toggle_key.size() >= 2 && m_settings.window.toggle_key[0] == 'F' &&
         code == WXK_F1 - 1 + std::atoi(m_settings.window.toggle_key.c_str() + 1));
    if (toggle && !wxDynamicCast(FindFocus(), wxTextCtrl))
    {
        m_control->toggleTarget();
        return;
    }
    const bool arrow = code == WXK_UP || code == WXK_DOWN || code == WXK_LEFT || code == WXK_RIGHT;
    if (arrow && !wxDynamicCast(FindFocus(), wxTextCtrl))
    {
        return;  // the arrows drive (read on the tick), they do not move the focus
    }
    e.Skip();
}

void MainFrame::onClose(wxCloseEvent& e)
{
    if (m_state.recording)
    {
        post(cmd::StopRecording{});  // (the session finishes the file before it stops)
    }
    guarded("settings", [&] { currentSettings().save(ui::rememberedSettingsPath()); });
    m_timer.Stop();
    if (m_progress)
    {
        m_progress->Destroy();
        m_progress = nullptr;
    }
    e.Skip();
}

std::optional<std::string> MainFrame::askForFile(const char* title, const char* folder,
                                                 const char* name, const char* wildcard, long style,
                                                 const std::string& dialog_name)
{
    wxFileDialog d(this, title, folder, name, wildcard, style);
    if (!dialog_name.empty())
    {
        d.SetName(dialog_name);
    }
    m_asking = true;
    const int answer = d.ShowModal();
    m_asking = false;
    return answer == wxID_OK ? std::optional(d.GetPath().utf8_string()) : std::nullopt;
}

void MainFrame::loadMap()
{
    if (!m_state.map_operations)
    {
        m_messages->append("load map: disconnect the robot first");
        return;
    }
    const std::optional<std::string> path =
        askForFile("Load map", "", "",
                   "Maps (*.map;*.gridmap;*.gridmap.gz;*.yaml;*.png;*.pgm)|*.map;*.gridmap;"
                   "*.gridmap.gz;*.yaml;*.png;*.pgm|All files|*",
                   wxFD_OPEN | wxFD_FILE_MUST_EXIST, "load_map_dialog");
    if (path)
    {
        m_settings.map = *path;
        post(cmd::LoadMap{m_settings.map});
    }
}

void MainFrame::connectRobot(bool on)
{
    if (!on)
    {
        m_control->setKeys({});
        post(cmd::Disconnect{});
        return;
    }
    m_robotAddress = m_settings.connection.robot;
    m_messages->append("connecting to " + m_robotAddress);
    post(cmd::Connect{m_robotAddress});
    if (m_settings.window.auto_connect_ptu && !m_settings.connection.ptu.empty())
    {
        connectHead(true);
    }
}

void MainFrame::connectHead(bool on)
{
    if (!on)
    {
        if (m_state.head_connected)
        {
            post(cmd::DisconnectHead{});
        }
        return;
    }
    const std::string address =
        m_settings.connection.ptu.empty() ? std::string("sim") : m_settings.connection.ptu;
    if (address == "sim" && m_settings.connection.robot == "sim" && m_state.robot_connected)
    {
        m_messages->append("pan-tilt: the simulated robot's head is connected with it");
        return;
    }
    m_messages->append("connecting the pan-tilt at " + address);
    post(cmd::ConnectHead{address});
}

void MainFrame::connectCamera(bool on)
{
    if (!on)
    {
        post(cmd::DisconnectCamera{});
        return;
    }
    const std::string source =
        m_settings.connection.camera.empty() ? std::string("sim") : m_settings.connection.camera;
    post(cmd::ConnectCamera{source, m_settings.connection.camera_fps, true});
}

void MainFrame::toggleRecording()
{
    if (m_state.recording)
    {
        post(cmd::StopRecording{});
        return;
    }
    const std::optional<std::string> path =
        askForFile("Record rawlog", "", "marco.rawlog", "Rawlogs (*.rawlog)|*.rawlog",
                   wxFD_SAVE | wxFD_OVERWRITE_PROMPT, "");
    if (path)
    {
        post(cmd::StartRecording{*path});
    }
}

void MainFrame::replay()
{
    const std::optional<std::string> path =
        askForFile("Replay rawlog", "", "", "Rawlogs (*.rawlog)|*.rawlog|All files|*",
                   wxFD_OPEN | wxFD_FILE_MUST_EXIST, "");
    if (!path)
    {
        return;
    }
    if (m_state.robot_connected)
    {
        post(cmd::Disconnect{});
    }
    m_robotAddress = "rawlog:" + *path;
    post(cmd::Connect{m_robotAddress});
}

void MainFrame::saveMapImage(const std::string& path)
{
    const auto& snap = *m_snapshot;
    if (!snap.raster)
    {
        throw std::invalid_argument("there is no map to draw");
    }
    render::MapCanvas canvas =
        snap.world ? render::renderMap(*snap.raster, *snap.world) : render::MapCanvas(*snap.raster);
    if (snap.plan)
    {
        render::drawPlan(canvas, *snap.plan);
    }
    if (snap.trail && !snap.trail->empty())
    {
        render::drawTrajectory(canvas, *snap.trail, robot::pioneer2dx::bodyOutline(), {0, 0, 220},
                               "followed");
    }
    canvas.save(path);
    m_messages->append("image saved: " + path);
}

void MainFrame::saveImageAsked()
{
    const std::optional<std::string> path =
        askForFile("Save the map's image", "", "navigation.png",
                   "PNG (*.png)|*.png|TIFF (*.tif;*.tiff)|*.tif;*.tiff",
                   wxFD_SAVE | wxFD_OVERWRITE_PROMPT, "save_image_dialog");
    if (path)
    {
        saveMapImage(*path);
    }
}

ui::NavigatorSettings MainFrame::currentSettings() const
{
    ui::NavigatorSettings s = m_settings;
    if (m_snapshot && !m_snapshot->behaviours.empty())
    {
        s.behaviours.clear();
        s.behaviour_parameters.clear();
        for (const auto& b : m_snapshot->behaviours)
        {
            if (b.active && b.name != "follow_path")
            {
                s.behaviours.push_back(b.name);
            }
            for (const auto& p : b.parameters)
            {
                s.behaviour_parameters[b.name][p.name] = p.value;
            }
        }
    }
    s.window.view = m_map->mode() == render::ViewMode::RobotCentred ? ui::ViewKind::RobotCentred
                                                                    : ui::ViewKind::WorldCentred;
    return s;
}

void MainFrame::loadSettings()
{
    const std::optional<std::string> path =
        askForFile("Load settings", "", "", "INI files (*.ini)|*.ini|All files|*",
                   wxFD_OPEN | wxFD_FILE_MUST_EXIST, "");
    if (path)
    {
        m_settings = ui::NavigatorSettings::load(*path);
        m_messages->append("settings " + *path);
        applySettings(false);
    }
}

void MainFrame::saveSettings()
{
    const std::optional<std::string> path =
        askForFile("Save settings", "", "navigator.ini", "INI files (*.ini)|*.ini",
                   wxFD_SAVE | wxFD_OVERWRITE_PROMPT, "");
    if (path)
    {
        currentSettings().save(*path);
        m_messages->append("settings saved: " + *path);
    }
}

void MainFrame::applySettings(bool first)
{
    m_settings.validate();
    m_control->setParams(m_settings.control);
    m_controls->setSpeeds(m_settings.control);
    m_map->setSonarCapacity(static_cast<std::size_t>(m_settings.window.sonar_readings));
    const bool robotCentred = m_settings.window.view == ui::ViewKind::RobotCentred;
    m_map->setMode(robotCentred ? render::ViewMode::RobotCentred : render::ViewMode::WorldCentred);
    GetMenuBar()->Check(robotCentred ? ID_VIEW_ROBOT : ID_VIEW_WORLD, true);
    post(cmd::SetPlannerParams{m_settings.planner});
    post(cmd::SetLocalizeParams{m_settings.localization});
    for (const auto& [name, parameters] : m_settings.behaviour_parameters)
    {
        for (const auto& [key, value] : parameters)
        {
            post(cmd::SetBehaviourParameter{name, key, value});
        }
    }
    for (const auto& name : m_settings.behaviours)
    {
        post(cmd::SwitchBehaviour{name, true});
    }
    if (m_settings.window.input == ui::InputDevice::Joystick)
    {
        m_joystick = std::make_unique<control::Joystick>(m_settings.window.joystick);
    }
    else
    {
        m_joystick.reset();
    }
    if (!m_settings.map.empty() && (first || m_state.map_operations))
    {
        post(cmd::LoadMap{m_settings.map});
    }
}

int MainFrame::showDialog(FormDialog& d)
{
    m_asking = true;
    const int answer = d.run();
    m_asking = false;
    return answer;
}

void MainFrame::openPlanning()
{
    PlanningDialog d(this, m_settings.planner);
    if (showDialog(d) == wxID_OK)
    {
        m_settings.planner = d.params();
        post(cmd::SetPlannerParams{m_settings.planner});
    }
}

void MainFrame::openSettings()
{
    SettingsDialog d(this, m_settings);
    if (showDialog(d) != wxID_OK)
    {
        return;
    }
    const ui::NavigatorSettings s = d.settings();
    const bool fpsChanged = s.connection.camera_fps != m_settings.connection.camera_fps;
    m_settings.connection = s.connection;
    m_settings.window = s.window;
    m_settings.control = s.control;
    applySettings(false);
    m_timer.Start(static_cast<int>(1000.0 / m_settings.window.refresh_hz));
    if (fpsChanged && m_state.camera_on)
    {
        connectCamera(true);  // (again, at the new rate)
    }
    m_messages->append("settings applied");
}

void MainFrame::openBehaviours()
{
    BehavioursDialog d(
        this, [this] { return m_session->snapshot(); },
        [this](const session::Command& c) { post(c); });
    if (showDialog(d) == wxID_OK)
    {
        post(d.commands());
    }
}

void MainFrame::showKeysHelp()
{
    wxMessageDialog d(this, wxString::FromUTF8(ui::keysAndMouseText(m_settings.window.toggle_key)),
                      "Keys and mouse", wxOK | wxICON_INFORMATION);
    m_asking = true;
    d.ShowModal();
    m_asking = false;
}

void MainFrame::showAbout()
{
    wxAboutDialogInfo info;
    info.SetName("MARCO Navigator");
    info.SetVersion(MARCO_VERSION);
    info.SetDescription(
        "A navigator for indoor mobile robots on MRPT: maps, path planning, fuzzy behaviours, "
        "activities, the camera head; after a 2001 thesis' navigator for a Pioneer 2-DX.");
    info.SetLicence("BSD-3-Clause");
    m_asking = true;
    wxAboutBox(info, this);
    m_asking = false;
}

// ---- every tick ----
void MainFrame::readInput()
{
    const double now =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_started).count();
    if (m_joystick)
    {
        if (const auto j = m_joystick->read())
        {
            m_control->setJoystick(j->x, j->y);
            m_joystickSaid.clear();
        }
        else if (m_joystick->message() != m_joystickSaid)
        {
            m_joystickSaid = m_joystick->message();
            m_messages->append("joystick: " + m_joystickSaid);
            m_control->setKeys({});
        }
    }
    else
    {
        // the keyboard, read as the thesis read it: the keys' state on each tick, while the
        // window has the focus and no text is being typed
        control::Keys k;
        if (IsActive() && !m_asking && m_state.robot_connected &&
            !wxDynamicCast(FindFocus(), wxTextCtrl))
        {
            k.up = wxGetKeyState(WXK_UP);
            k.down = wxGetKeyState(WXK_DOWN);
            k.left = wxGetKeyState(WXK_LEFT);
            k.right = wxGetKeyState(WXK_RIGHT);
        }
        m_control->setKeys(k);
    }
    m_control->setStopActive(m_state.stop_active);
    m_control->tick(now);
}

void MainFrame::onTimer(wxTimerEvent&)
{
    guarded("window",
            [&]
            {
                m_snapshot = m_session->snapshot();
                const auto& snap = *m_snapshot;
                m_state = ui::windowState(snap);
                readInput();
                showState(snap, m_state);
                writeProbe(snap);
                if (!m_asking)
                {
                    ask(snap, m_state);
                }
            });
}

void MainFrame::showState(const session::Snapshot& snap, const ui::WindowState& w)
{
    m_messages->append(m_feed.take(snap));
    if (GetTitle().utf8_string() != w.title)
    {
        SetTitle(wxString::FromUTF8(w.title));
    }
    auto* bar = GetMenuBar();
    bar->Check(ID_CONNECT_ROBOT, w.robot_connected);
    bar->Check(ID_CONNECT_PTU, w.head_connected);
    bar->Check(ID_CONNECT_BOTH, w.robot_connected && w.head_connected);
    bar->Check(ID_CONNECT_CAMERA, w.camera_on);
    bar->Check(ID_RECORD, w.recording);
    bar->Check(ID_STOP, w.stop_active);
    bar->Check(ID_VIEW_3D, m_notebook->GetSelection() == 1);
    bar->Enable(ID_LOAD_MAP, w.map_operations);
    bar->Enable(ID_NEW_MAP, w.map_operations);
    bar->Enable(ID_CLOSE_MAP, w.can_close_map);
    bar->Enable(ID_RECORD, w.can_record || w.recording);
    bar->Enable(ID_SAVE_IMAGE, w.map_loaded);
    m_toolbar->EnableTool(ID_LOAD_MAP, w.map_operations);
    m_toolbar->ToggleTool(ID_TOOL_CONNECT, w.robot_connected);
    m_toolbar->ToggleTool(ID_STOP, w.stop_active);
    m_toolbar->ToggleTool(ID_RECORD, w.recording);
    m_toolbar->ToggleTool(ID_WINDOW_TOOL, m_map->windowTool());
    m_toolbar->EnableTool(ID_RECORD, w.can_record || w.recording);
    m_toolbar->EnableTool(ID_CANCEL, w.navigating);
    SetStatusText(wxString::FromUTF8(w.status_robot), 0);
    SetStatusText(wxString::FromUTF8(w.status_map), 1);
    SetStatusText(wxString::FromUTF8(w.status_navigation + (w.recording ? ", recording" : "")), 2);
    SetStatusText(wxString::FromUTF8(w.status_localization), 3);
    bar->Check(ID_POSE_TOOL, m_map->poseTool());
    bar->Enable(ID_POSE_TOOL, w.can_localize);
    bar->Enable(ID_LOCALIZE_GLOBAL, w.can_localize);
    bar->Enable(ID_LOCALIZE_STOP, w.localizing);
    m_toolbar->ToggleTool(ID_POSE_TOOL, m_map->poseTool());
    m_toolbar->EnableTool(ID_POSE_TOOL, w.can_localize);
    const bool head = m_control->target() == control::Target::PanTilt;
    m_map->show(snap, {head ? render::KeysTarget::PanTilt : render::KeysTarget::Robot,
                       m_settings.window.toggle_key});
    m_controls->show(snap, m_control->active(), m_control->target(), m_settings.window.toggle_key);
    m_camera->show(snap);
    m_replay->show(snap);
    if (m_notebook->GetSelection() == 1)
    {
        m_view3d->show(snap, *m_map->sonars());
    }
}

void MainFrame::askLater(std::function<void()> question)
{
    // shown once this tick is over: a modal dialog inside the timer's handler would hold the
    // timer (no redraws, no probe) until it closed
    m_asking = true;
    CallAfter(
        [this, question = std::move(question)]
        {
            guarded("window", question);
            m_asking = false;
        });
}

void MainFrame::ask(const session::Snapshot& snap, const ui::WindowState& w)
{
    // a lost link: the robot is stopped, and a reconnection offered
    if (m_linkWasUp && w.robot_connected && !w.robot_link_up)
    {
        m_linkWasUp = false;
        m_control->setKeys({});
        post(m_flow.cancel());
        post(cmd::CancelNavigation{});
        const std::string name = snap.robot_name;
        m_messages->append("the connection to " + name + " is lost: the robot is stopped");
        askLater(
            [this, name]
            {
                wxMessageDialog d(this, "The connection to " + name + " is lost. Reconnect?",
                                  "Connection lost", wxYES_NO | wxICON_WARNING);
                if (d.ShowModal() == wxID_YES)
                {
                    post(cmd::Disconnect{});
                    post(cmd::Connect{m_robotAddress.empty() ? name : m_robotAddress});
                }
            });
        return;
    }
    m_linkWasUp = w.robot_link_up;

    // planning: a progress indicator with Cancel
    if (m_flow.stage() == ui::GoalStage::Planning)
    {
        if (!m_progress)
        {
            m_progress = new wxProgressDialog("Planning", "Planning the path...", 100, this,
                                              wxPD_CAN_ABORT | wxPD_ELAPSED_TIME);
            m_progress->SetName("planning_progress");
        }
        if (!m_progress->Pulse())
        {
            post(m_flow.cancel());
            m_messages->append("planning cancelled");
        }
    }
    if (m_progress && m_flow.stage() != ui::GoalStage::Planning)
    {
        m_progress->Destroy();
        m_progress = nullptr;
    }

    const ui::Question q = m_flow.update(snap);
    if (q == ui::Question::Follow)
    {
        if (m_progress)
        {
            m_progress->Destroy();
            m_progress = nullptr;
        }
        char line[96];
        std::snprintf(line, sizeof line, "A path of %.2f m is planned. Follow it?",
                      snap.plan ? snap.plan->smoothed_length : 0.0);
        askLater(
            [this, text = std::string(line)]
            {
                wxMessageDialog d(this, text, "Follow the path",
                                  wxYES_NO | wxCANCEL | wxICON_QUESTION);
                d.SetYesNoCancelLabels("&Follow", "&Plan again", "&Cancel");
                const int answer = d.ShowModal();
                post(m_flow.answer(answer == wxID_YES  ? ui::Answer::Yes
                                   : answer == wxID_NO ? ui::Answer::No
                                                       : ui::Answer::Cancel));
            });
    }
    else if (q == ui::Question::SaveImage)
    {
        askLater(
            [this]
            {
                wxMessageDialog d(this, "Arrived. Save the image of the map with the paths?",
                                  "Arrived", wxYES_NO | wxICON_QUESTION);
                if (d.ShowModal() == wxID_YES)
                {
                    saveImageAsked();
                }
            });
    }
    else if (q == ui::Question::Failed)
    {
        m_messages->append("the goal failed: " + m_flow.failure());
    }
}

void MainFrame::writeProbe(const session::Snapshot& snap)
{
    if (m_probePath.empty())
    {
        return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - m_lastProbe < std::chrono::milliseconds(150))
    {
        return;
    }
    m_lastProbe = now;
    nlohmann::json j;
    j["probe"] = ++m_probes;  // (a test waits for a later one: the window has painted since)
    j["title"] = GetTitle().utf8_string();
    const auto rect = [](wxWindow* w)
    {
        const wxRect r = w->GetScreenRect();
        const wxPoint c = w->ClientToScreen(wxPoint(0, 0));
        const wxSize s = w->GetClientSize();
        (void)r;
        return nlohmann::json{
            {"x", c.x}, {"y", c.y}, {"w", s.x}, {"h", s.y}, {"shown", w->IsShownOnScreen()}};
    };
    j["zones"] = {{"map", rect(m_map)},
                  {"controls", rect(m_controls)},
                  {"camera", rect(m_camera)},
                  {"messages", rect(m_messages)},
                  {"replay", rect(m_replay)}};
    if (snap.replay)  // the replay bar's widgets, read back
    {
        auto* play = wxDynamicCast(FindWindowByName("replay_play", m_replay), wxToggleButton);
        auto* speed = wxDynamicCast(FindWindowByName("replay_speed", m_replay), wxChoice);
        auto* seek = wxDynamicCast(FindWindowByName("replay_seek", m_replay), wxSlider);
        j["replay"] = {
            {"cycle", snap.cycle},
            {"play_rect", rect(play)},
            {"playing", play->GetValue()},
            {"play_label", play->GetLabel().utf8_string()},
            {"speed", speed->GetStringSelection().utf8_string()},
            {"seek", seek->GetValue()},
            {"seek_max", seek->GetMax()},
            {"seek_rect", rect(seek)},
            {"time", FindWindowByName("replay_time", m_replay)->GetLabel().utf8_string()}};
    }
    // what the widgets show, read back from them
    nlohmann::json texts;
    for (const char* name : {"keys_target", "pose", "velocity", "pan", "tilt", "battery",
                             "camera_label", "segmented_label"})
    {
        if (auto* w = wxWindow::FindWindowByName(name, this))
        {
            texts[name] = w->GetLabel().utf8_string();
        }
    }
    j["texts"] = texts;
    nlohmann::json arrows;
    for (const char* name : {"arrow_up", "arrow_down", "arrow_left", "arrow_right"})
    {
        if (auto* w = wxWindow::FindWindowByName(name, this))
        {
            arrows[name] = w->GetForegroundColour() == wxColour(0, 170, 0);
        }
    }
    j["arrows"] = arrows;
    const auto* bar = GetMenuBar();
    j["menu"] = {{"robot", bar->IsChecked(ID_CONNECT_ROBOT)},
                 {"ptu", bar->IsChecked(ID_CONNECT_PTU)},
                 {"camera", bar->IsChecked(ID_CONNECT_CAMERA)},
                 {"record", bar->IsChecked(ID_RECORD)},
                 {"load_map_enabled", bar->IsEnabled(ID_LOAD_MAP)}};
    j["status"] = {GetStatusBar()->GetStatusText(0).utf8_string(),
                   GetStatusBar()->GetStatusText(1).utf8_string(),
                   GetStatusBar()->GetStatusText(2).utf8_string(),
                   GetStatusBar()->GetStatusText(3).utf8_string()};
    j["pose_tool"] = m_map->poseTool();
    if (snap.localization)
    {
        const auto& l = *snap.localization;
        j["localization"] = {{"converged", l.converged},
                             {"estimate", {l.estimate.x, l.estimate.y, l.estimate.phi}},
                             {"particles", l.particle_count},
                             {"particles_shown", l.particles ? l.particles->size() : 0}};
    }
    j["messages"] = m_messages->lines();
    j["asking"] = m_asking;
    j["tab"] = m_notebook->GetSelection() == 1 ? "3d" : "map";
    if (const FormDialog* d = FormDialog::top())
    {
        j["dialog"] = d->probe();
    }
    j["settings"] = {{"safety_radius_mm", m_settings.planner.robot.safety_radius * 1000},
                     {"nodes", m_settings.planner.roadmap.nodes},
                     {"robot_rate_hz", m_settings.control.robot_rate_hz},
                     {"sonar_readings", m_settings.window.sonar_readings},
                     {"robot", m_settings.connection.robot}};
    nlohmann::json behaviours = nlohmann::json::object();
    for (const auto& b : snap.behaviours)
    {
        nlohmann::json params = nlohmann::json::object();
        for (const auto& p : b.parameters)
        {
            params[p.name] = p.value;
        }
        behaviours[b.name] = {{"active", b.active}, {"parameters", params}};
    }
    j["behaviours"] = behaviours;
    j["stage"] = static_cast<int>(m_flow.stage());
    const auto& t = m_map->transform();
    j["view"] = {{"scale", t.scale()},
                 {"centre", {t.centre().x, t.centre().y}},
                 {"rotation", t.rotation()},
                 {"mode", m_map->mode() == render::ViewMode::RobotCentred ? "robot" : "world"},
                 {"compositions", m_map->renderer().layerCompositions()}};
    const cv::Rect box = m_map->renderer().modeBoxRect();
    j["view"]["mode_box"] = {box.x, box.y, box.width, box.height};
    j["frames_painted"] = m_map->framesPainted();
    j["paint_fps"] = m_map->paintsPerSecond();
    j["refresh_hz"] = m_settings.window.refresh_hz;
    if (!snap.robot_name.empty())
    {
        j["robot"] = {snap.robot.odometry.x, snap.robot.odometry.y, snap.robot.odometry.phi};
    }
    const std::string temporary = m_probePath + ".part";
    {
        std::ofstream out(temporary);
        out << j.dump(1);
    }
    std::filesystem::rename(temporary, m_probePath);
}

}  // namespace marco::gui
