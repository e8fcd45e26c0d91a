#include "ui/window/window_chrome.h"

#include <QActionGroup>
#include <QApplication>
#include <QComboBox>
#include <QCoreApplication>
#include <QFile>
#include <QFont>
#include <QGuiApplication>
#include <QKeySequence>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QTabWidget>
#include <algorithm>

#include "ui/run/charts_panel.h"
#include "ui/run/run_controls_text.h"
#include "ui/widgets/keyboard_rules.h"
#include "ui/widgets/language.h"
#include "ui/window/guide_dialog.h"
#include "ui/window/view_mode.h"

static void initKjosimResources() {
  Q_INIT_RESOURCE(kjosim);  // outside any namespace, as Qt's macro requires
}

namespace kjosim::ui {

void installStyle() {
  initKjosimResources();
  // Qt 6.4's shaping puts a combining mark the font has no anchor for (the hat of ψ̂, the bar
  // of M̄) a line or more above its letter: over the chart title above the estimates' legend,
  // or clipped away. Unshaped, the font's own mark offsets put it on its letter.
  QFont font = QApplication::font();
  font.setStyleStrategy(QFont::PreferNoShaping);
  QApplication::setFont(font);
  QFile qss(":/kjosim/style.qss");
  if (qss.open(QIODevice::ReadOnly)) qApp->setStyleSheet(QString::fromUtf8(qss.readAll()));
  qApp->setWindowIcon(QIcon(":/kjosim/icons/kjosim.png"));
  installKeyboardRules();
}

namespace {

struct Chrome {
  Q_DECLARE_TR_FUNCTIONS(kjosim::ui::WindowChrome)
};

/// View > Language: the system's language or one chosen, kept in the settings; it applies at
/// the next start (the widgets take their words when they are made).
void addLanguageMenu(QMenu* view, QMainWindow* w) {
  QMenu* menu = view->addMenu(Chrome::tr("&Language"));
  auto* group = new QActionGroup(menu);
  const QString current = openSettings()->value(kLanguageSettingKey).toString();
  auto add = [&](const QString& text, const QString& code) {
    QAction* a = menu->addAction(text);
    a->setCheckable(true);
    a->setChecked(code == current || (code.isEmpty() && !findLanguage(current)));
    group->addAction(a);
    QObject::connect(a, &QAction::triggered, w, [w, code] {
      openSettings()->setValue(kLanguageSettingKey, code);
      QMessageBox::information(w, Chrome::tr("Language"),
                               Chrome::tr("The language changes when KJO Sim starts next."));
    });
  };
  add(Chrome::tr("System default"), QString());
  for (const LanguageInfo& l : languages()) {
    if (!l.development_only) add(l.native_name, l.code);
  }
}

}  // namespace

void addViewAndHelpMenus(const WindowParts& p) {
  QMainWindow* w = p.window;
  QMenu* view = w->menuBar()->addMenu(Chrome::tr("&View"));
  ViewModeSwitch* views = p.views;
  if (views) {
    views->addActions(view);
    view->addSeparator();
  }
  ChartsPanel* charts = p.charts;
  view->addAction(Chrome::tr("Follow live"), QKeySequence(Qt::Key_F), w,
                  [charts] { charts->setView(ChartsPanel::View::Follow); });
  view->addAction(Chrome::tr("Whole run"), QKeySequence(Qt::Key_W), w,
                  [charts] { charts->setView(ChartsPanel::View::Whole); });
  view->addSeparator();
  QTabWidget* tabs = p.tabs;
  for (int i = 0; i < tabs->count(); ++i) {
    view->addAction(tabs->tabText(i).trimmed(), QKeySequence(Qt::ALT | (Qt::Key_1 + i)), w,
                    [tabs, views, i] {
                      if (views) views->revealTab(i);
                      tabs->setCurrentIndex(i);
                    });
  }
  view->addSeparator();
  addLanguageMenu(view, w);
  QMenu* help = w->menuBar()->addMenu(Chrome::tr("&Help"));
  addGuideActions(help, w);
  help->addSeparator();
  help->addAction(Chrome::tr("Keyboard &shortcuts"), w, [w] {
    QMessageBox::information(w, Chrome::tr("Keyboard shortcuts"), shortcutHelpText());
  });
  help->addAction(Chrome::tr("&About KJO Sim"), w, [w] {
    QMessageBox::about(w, Chrome::tr("About KJO Sim"),
                       Chrome::tr("KJO Sim 0.1 — a simulator of a powered knee-joint orthosis "
                                  "with the fast finite-time fractional-order adaptive "
                                  "sliding-mode controller (Azizi et al., Mathematics 2023, "
                                  "11(21), 4511).\n\nFor training and research; not a medical "
                                  "device."));
  });
}

namespace {
/// The folder of the profiles' variable (the engine's defaultProfileDirs() reads it too), or "".
QString userDirSetting() {
  return qEnvironmentVariable("KJOSIM_USER_DIR");
}
}  // namespace

QString settingsFilePath() {
  const QString user_dir = userDirSetting();
  return user_dir.isEmpty() ? QSettings().fileName() : user_dir + "/kjosim.conf";
}

std::unique_ptr<QSettings> openSettings() {
  if (userDirSetting().isEmpty()) return std::make_unique<QSettings>();
  return std::make_unique<QSettings>(settingsFilePath(), QSettings::IniFormat);
}

void saveWindowPlace(QSettings& s, const QWidget* window) {
  // normalGeometry() is the client rectangle the window returns to from maximised; it is empty
  // for a window never shown (then its geometry is the one to keep).
  const QRect normal = window->normalGeometry();
  s.setValue("window/rect", normal.isValid() ? normal : window->geometry());
  s.setValue("window/maximized", window->isMaximized());
  s.remove("window/geometry");  // the frame-based bytes of before (they carried the drift)
}

bool restoreWindowPlace(QSettings& s, QWidget* window) {
  QRect rect = s.value("window/rect").toRect();
  if (!rect.isValid()) return false;
  // On a screen that is still there as it is; else moved (and shrunk) onto the primary one.
  const QList<QScreen*> screens = QGuiApplication::screens();
  const bool on_a_screen = std::any_of(screens.begin(), screens.end(), [&](const QScreen* screen) {
    return screen->availableGeometry().intersects(rect);
  });
  if (!on_a_screen) {
    if (const QScreen* primary = QGuiApplication::primaryScreen()) {
      const QRect area = primary->availableGeometry();
      rect.setSize(rect.size().boundedTo(area.size()));
      rect.moveTopLeft(area.topLeft());
    }
  }
  window->setGeometry(rect);  // the client rectangle: no frame added or guessed
  if (s.value("window/maximized", false).toBool())
    window->setWindowState(window->windowState() | Qt::WindowMaximized);
  return true;
}

void saveWindowSettings(const WindowParts& p, int speed_index, int tab_index) {
  const auto settings = openSettings();
  QSettings& s = *settings;
  saveWindowPlace(s, p.window);
  s.setValue("window/state", p.window->saveState());
  s.setValue("window/splitter", p.splitter->saveState());
  s.setValue("window/tab", tab_index);
  s.setValue("charts/window_s", p.charts->window_s());
  s.setValue("run/speed_index", speed_index);
}

bool restoreWindowSettings(const WindowParts& p) {
  const auto settings = openSettings();
  QSettings& s = *settings;
  bool saved = restoreWindowPlace(s, p.window);
  if (!saved && s.contains("window/geometry")) {
    p.window->restoreGeometry(s.value("window/geometry").toByteArray());  // saved before
    saved = true;
  }
  if (!saved) {
    if (QScreen* screen = QApplication::primaryScreen())
      p.window->setGeometry(screen->availableGeometry());  // first start (also without a WM)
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

void closeOwnedWindows(QWidget* owner) {
  for (QWidget* w : QApplication::topLevelWidgets()) {
    if (w == owner || !w->isVisible()) continue;
    for (QObject* o = w->parent(); o; o = o->parent()) {
      if (o == owner) {
        w->close();
        break;
      }
    }
  }
}

}  // namespace kjosim::ui
