// The main window's parts that hold no state of their own: the View and Help menus, the
// window state kept between sessions in the settings file (geometry, dock state, splitter, tab,
// chart window, speed), the one place that file is named, and the closing of the windows the
// main window owns.
//
// UI thread only.
#pragma once

#include <QString>
#include <memory>

class QComboBox;
class QMainWindow;
class QSettings;
class QSplitter;
class QTabWidget;
class QWidget;

namespace kjosim::ui {

class ChartsPanel;
class ViewModeSwitch;

/// The widgets whose state is saved.
struct WindowParts {
  QMainWindow* window = nullptr;
  QSplitter* splitter = nullptr;
  QTabWidget* tabs = nullptr;
  ChartsPanel* charts = nullptr;
  QComboBox* speed = nullptr;
  ViewModeSwitch* views = nullptr;  // the View menu's Clinical / Engineering (menus only)
};

/// The settings file: $KJOSIM_USER_DIR/kjosim.conf when that variable is set (the folder a
/// test, a script or a second user chose: nothing of theirs lands in the user's config folder),
/// else QSettings' own place for the application's names (~/.config/KJOSim/kjosim.conf).
QString settingsFilePath();
/// The settings of settingsFilePath(), for the window state and the recent files.
std::unique_ptr<QSettings> openSettings();

/// View (Clinical Ctrl+1 / Engineering Ctrl+2, Follow live F, Whole run W, Alt+1..7 for the
/// tabs: a tab the clinical view hides switches to Engineering) and Help (shortcuts, about).
void addViewAndHelpMenus(const WindowParts& parts);
/// Saves the window state; the speed and the tab saved are the given indexes (what the user
/// chose, which may differ from what an option of this run shows).
void saveWindowSettings(const WindowParts& parts, int speed_index, int tab_index);
/// Restores what saveWindowSettings() kept; false when nothing was saved (first start: the
/// window then covers the screen's available area).
bool restoreWindowSettings(const WindowParts& parts);

/// The window's place as saved: its normal (not maximised) geometry without the frame
/// ("window/rect") and whether it is maximised ("window/maximized"). Not saveGeometry(): that
/// keeps the frame's position and restoreGeometry() moves the frame there, so where the frame
/// size is not known yet (X11 before the window manager decorates it, or without one) the
/// window came back a title bar lower on every start (issue 23 item 11). Saving then restoring
/// then saving again writes the same values.
void saveWindowPlace(QSettings& settings, const QWidget* window);
/// Puts the window where saveWindowPlace() found it (inside a screen's available area: a rect
/// saved on a screen no longer there is moved onto the primary one). False when nothing is saved.
bool restoreWindowPlace(QSettings& settings, QWidget* window);
/// Closes every visible top-level window whose parent chain leads to `owner` (Quit closes the
/// study results window with the main window).
void closeOwnedWindows(QWidget* owner);

}  // namespace kjosim::ui
