// Helpers shared by the GUI tests: event-loop waits with a deadline, the default scenario,
// window options that keep every file in a temporary folder, a shown window set up that way, and
// an identified profile chosen in it, a file dialog answered as a user types into it, and the
// keyboard's moves: Tab until a control has the focus, a dialog of the window shown.
#pragma once

#include <catch2/catch.hpp>

#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QLineEdit>
#include <QSize>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QWidget>
#include <functional>
#include <stdexcept>

#include "../support/identified_profile.h"
#include "engine/io/io.h"
#include "engine/run/simulator.h"
#include "ui/setup/profile_store.h"
#include "ui/widgets/language.h"
#include "ui/window/main_window.h"

namespace kjosim::ui::test {

/// Runs the event loop until pred() holds or timeout_ms passes; returns pred().
inline bool waitUntil(const std::function<bool()>& pred, int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  while (!pred()) {
    if (clock.elapsed() > timeout_ms) return pred();
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    QThread::msleep(1);
  }
  return true;
}

/// Runs the event loop for ms milliseconds.
inline void spin(int ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < ms) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    QThread::msleep(1);
  }
}

/// reference-adult + the paper sinusoid + FFOASMC defaults (docs/model.md §5).
/// Installs the language `code` for the scope, then the one the tests run in again. Widgets take
/// their words when they are built: build them inside the scope.
struct LanguageScope {
  explicit LanguageScope(const QString& code) : before(installedLanguage()) {
    REQUIRE(installLanguage(code));
  }
  ~LanguageScope() { installLanguage(before); }
  LanguageScope(const LanguageScope&) = delete;
  LanguageScope& operator=(const LanguageScope&) = delete;
  QString before;
};

inline Scenario defaultScenario() {
  Scenario sc;
  Problems problems;
  const auto p = resolveProfile("reference-adult", profileDirs(), problems);
  if (!p) throw std::runtime_error("reference-adult profile not found");
  sc.profile = *p;
  return sc;
}

inline MainWindow::Options windowOptions(const QTemporaryDir& dir) {
  MainWindow::Options o;
  o.dirs = profileDirs();
  o.dirs.user = (dir.path() + "/profiles").toStdString();
  o.recordings_dir = dir.path() + "/recordings";
  o.remember_settings = false;
  o.confirm_close = false;  // no modal question when a test closes a window it edited
  return o;
}

/// The run of `w` ended (finished, stopped or aborted).
inline bool runEnded(MainWindow& w) {
  const auto s = w.bridge().state();
  return s == EngineBridge::State::Finished || s == EngineBridge::State::Stopped ||
         s == EngineBridge::State::Faulted;
}

/// A main window with its files in a temporary folder, resized to `size` (if given) and shown:
/// the set-up of the window tests. `dir` outlives `window` (declared first).
struct ShownWindow {
  explicit ShownWindow(QSize size = {}) : window(windowOptions(dir)) {
    if (size.isValid()) window.resize(size);
    window.show();
  }
  /// The window once exposed, made the active window (where key presses go).
  MainWindow& active() {
    REQUIRE(QTest::qWaitForWindowExposed(&window));
    window.activateWindow();
    QApplication::setActiveWindow(&window);
    return window;
  }
  QTemporaryDir dir;
  MainWindow window;
};

/// The window's setup tabs (Patient, Exercise, …).
inline QTabWidget* setupTabs(MainWindow& w) {
  auto* tabs = w.findChild<QTabWidget*>("setupTabs");
  REQUIRE(tabs);
  return tabs;
}

/// Chooses in `w`'s Patient tab the reference adult as `kjosim-cli identify` leaves it (its
/// overrides and identification record, tests/support/identified_profile.h), saved in `dir`.
inline void selectIdentifiedAdult(MainWindow& w, const QTemporaryDir& dir) {
  Profile p = test_profiles::withIdentification(defaultScenario().profile);
  p.name = "Identified adult";
  const QString file = dir.path() + "/identified-adult.json";
  std::string error;
  REQUIRE(writeFileAtomically(file.toStdString(), profileToJson(p), &error));
  QString why;
  REQUIRE(w.selectProfile(file, &why));
}

/// Answers the next modal dialog: a QFileDialog by typing `path` into its file name field and
/// pressing Enter; reports the default name it offered in *offered.
inline void answerFileDialog(const QString& path, QString* offered = nullptr) {
  auto* poll = new QTimer;
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, poll, [poll, path, offered] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (!dialog || !dialog->isVisible()) return;
    poll->stop();
    poll->deleteLater();
    auto* name = dialog->findChild<QLineEdit*>("fileNameEdit");
    if (offered && name) *offered = name->text();
    if (name) {
      name->setFocus();
      name->selectAll();
      QTest::keyClicks(name, path);
      QTest::keyClick(name, Qt::Key_Return);
    }
    if (dialog->isVisible()) {  // the completer may have taken the Return key
      dialog->selectFile(path);
      QMetaObject::invokeMethod(dialog, "accept");
    }
  });
  poll->start();
}

/// Presses Tab from the focus until `is` holds for the focused widget (or the box whose line edit
/// has the focus); null if that never happens within 400 presses.
inline QWidget* tabUntil(const std::function<bool(QWidget*)>& is) {
  for (int i = 0; i < 400; ++i) {
    QWidget* focus = QApplication::focusWidget();
    if (!focus) return nullptr;
    if (is(focus)) return focus;
    if (focus->parentWidget() && is(focus->parentWidget())) return focus->parentWidget();
    QTest::keyClick(focus, Qt::Key_Tab);
  }
  return nullptr;
}

inline bool named(const QWidget* w, const char* object_name) {
  return w->objectName() == QLatin1String(object_name);
}

/// Tab until the widget `target` (or its box) has the focus; null if it never does.
inline QWidget* tabTo(const QWidget* target) {
  return tabUntil([target](QWidget* f) { return f == target; });
}

/// The window's dialog of type D once it is shown (null after timeout_ms).
template <class D>
D* shownDialog(QWidget& window, int timeout_ms = 2000) {
  D* dialog = nullptr;
  waitUntil(
      [&] {
        dialog = window.findChild<D*>();
        return dialog && dialog->isVisible();
      },
      timeout_ms);
  return dialog && dialog->isVisible() ? dialog : nullptr;
}

}  // namespace kjosim::ui::test
