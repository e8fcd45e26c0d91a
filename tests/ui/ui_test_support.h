// Helpers shared by the GUI tests: event-loop waits with a deadline, the default scenario,
// window options that keep every file in a temporary folder, a shown window set up that way, and
// an identified profile chosen in it.
#pragma once

#include <catch2/catch.hpp>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSize>
#include <QTemporaryDir>
#include <QThread>
#include <functional>
#include <stdexcept>

#include "../support/identified_profile.h"
#include "engine/io/io.h"
#include "engine/run/simulator.h"
#include "ui/setup/profile_store.h"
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
  QTemporaryDir dir;
  MainWindow window;
};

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

}  // namespace kjosim::ui::test
