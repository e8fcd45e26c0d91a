// The main window's parts that hold no state of their own: the View and Help menus, and the
// window state kept between sessions in QSettings (geometry, dock state, splitter, tab, chart
// window, speed).
//
// UI thread only.
#pragma once

class QComboBox;
class QMainWindow;
class QSplitter;
class QTabWidget;

namespace kjosim::ui {

class ChartsPanel;

/// The widgets whose state is saved.
struct WindowParts {
  QMainWindow* window = nullptr;
  QSplitter* splitter = nullptr;
  QTabWidget* tabs = nullptr;
  ChartsPanel* charts = nullptr;
  QComboBox* speed = nullptr;
};

/// View (Follow live F, Whole run W, Alt+1..4 for the tabs) and Help (shortcuts, about).
void addViewAndHelpMenus(const WindowParts& parts);
void saveWindowSettings(const WindowParts& parts);
/// Restores what saveWindowSettings() kept; false when nothing was saved (first start: the
/// window then covers the screen's available area).
bool restoreWindowSettings(const WindowParts& parts);

}  // namespace kjosim::ui
