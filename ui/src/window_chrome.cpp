#include "kjosim/ui/window_chrome.h"

#include <QApplication>
#include <QComboBox>
#include <QKeySequence>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QTabWidget>
#include <algorithm>

#include "kjosim/ui/charts_panel.h"
#include "kjosim/ui/run_controls_text.h"

namespace kjosim::ui {

void addViewAndHelpMenus(const WindowParts& p) {
  QMainWindow* w = p.window;
  QMenu* view = w->menuBar()->addMenu("&View");
  ChartsPanel* charts = p.charts;
  view->addAction("Follow live", QKeySequence(Qt::Key_F), w,
                  [charts] { charts->setView(ChartsPanel::View::Follow); });
  view->addAction("Whole run", QKeySequence(Qt::Key_W), w,
                  [charts] { charts->setView(ChartsPanel::View::Whole); });
  view->addSeparator();
  QTabWidget* tabs = p.tabs;
  for (int i = 0; i < tabs->count(); ++i) {
    view->addAction(tabs->tabText(i).trimmed(), QKeySequence(Qt::ALT | (Qt::Key_1 + i)), w,
                    [tabs, i] { tabs->setCurrentIndex(i); });
  }
  QMenu* help = w->menuBar()->addMenu("&Help");
  help->addAction("Keyboard shortcuts", w,
                  [w] { QMessageBox::information(w, "Keyboard shortcuts", shortcutHelpText()); });
  help->addAction("About KJO Sim", w, [w] {
    QMessageBox::about(w, "About KJO Sim",
                       "KJO Sim 0.1 — a simulator of a powered knee-joint orthosis with the "
                       "fast finite-time fractional-order adaptive sliding-mode controller "
                       "(Azizi et al., Mathematics 2023, 11(21), 4511).\n\nFor training and "
                       "research; not a medical device.");
  });
}

void saveWindowSettings(const WindowParts& p) {
  QSettings s;
  s.setValue("window/geometry", p.window->saveGeometry());
  s.setValue("window/state", p.window->saveState());
  s.setValue("window/splitter", p.splitter->saveState());
  s.setValue("window/tab", p.tabs->currentIndex());
  s.setValue("charts/window_s", p.charts->window_s());
  s.setValue("run/speed_index", p.speed->currentIndex());
}

bool restoreWindowSettings(const WindowParts& p) {
  QSettings s;
  bool saved = true;
  if (s.contains("window/geometry")) {
    p.window->restoreGeometry(s.value("window/geometry").toByteArray());
  } else if (QScreen* screen = QApplication::primaryScreen()) {
    p.window->setGeometry(screen->availableGeometry());  // first start (also without a WM)
    saved = false;
  }
  p.window->restoreState(s.value("window/state").toByteArray());
  if (s.contains("window/splitter"))
    p.splitter->restoreState(s.value("window/splitter").toByteArray());
  p.tabs->setCurrentIndex(s.value("window/tab", 0).toInt());
  p.charts->setWindow_s(s.value("charts/window_s", 10.0).toDouble());
  p.speed->setCurrentIndex(
      std::clamp(s.value("run/speed_index", 2).toInt(), 0, p.speed->count() - 1));
  return saved;
}

}  // namespace kjosim::ui
