// Recordings for the identification tests, made as a clinic would make them: the bundled
// identification session run headless (the typical device: noise, encoder, velocity filter,
// current-loop lag) with its rows written by the project's CSV writer; and the dialog opened
// from the Patient tab's button. Catch2 REQUIREs inside, so call from a test case.
#pragma once

#include <QComboBox>
#include <QCoreApplication>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>

#include "../support/test_paths.h"
#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/simulator.h"
#include "ui/identify/identify_dialog.h"
#include "ui/identify/identify_entry.h"
#include "ui/identify/identify_results.h"
#include "ui/identify/recording_picker.h"
#include "ui/setup/profile_store.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

namespace kjosim::ui::test {

/// The bundled session that runs the identification exercise with the typical device.
inline std::string identificationSessionPath() {
  return (kjosim::test::buildTree().source / "profiles" / "sessions" /
          "identification-typical.json")
      .string();
}

inline Scenario identificationSession() {
  Problems problems;
  const auto sc = loadSession(identificationSessionPath(), profileDirs(), problems);
  INFO((problems.empty() ? std::string() : problems.front().str()));
  REQUIRE(sc);
  return *sc;
}

/// Runs `sc` headless to its end and writes its run CSV (the recorder's header and rows).
inline void writeRunCsv(const Scenario& sc, const std::string& path) {
  Simulation sim(sc);
  std::string out = csvHeader(sim.regressorSize());
  while (sim.advance()) appendCsvRow(out, sim.sample(), sim.regressorSize());
  REQUIRE_FALSE(sim.fault());
  std::ofstream(path, std::ios::binary) << out;
}

/// The recording of the bundled identification session, made once per test binary.
inline const std::string& identificationRecording() {
  static const std::string path = [] {
    const std::string p =
        (std::filesystem::temp_directory_path() /
         ("kjosim-identify-" + std::to_string(QCoreApplication::applicationPid()) + ".csv"))
            .string();
    writeRunCsv(identificationSession(), p);
    return p;
  }();
  return path;
}

/// Clicks the Patient tab's "Identify from a recording…" and returns the dialog it shows.
inline IdentifyDialog* openIdentifyDialog(MainWindow& w) {
  auto* button = w.findChild<QPushButton*>("identifyButton");
  REQUIRE(button);
  REQUIRE(w.showTab("patient"));
  REQUIRE(waitUntil([&] { return button->isVisible(); }, 2000));
  QTest::mouseClick(button, Qt::LeftButton);
  IdentifyDialog* dialog = identifyDialogOf(button);
  REQUIRE(dialog);
  REQUIRE(waitUntil([&] { return dialog->isVisible(); }, 2000));
  return dialog;
}

/// Types `path` into the dialog's file field and presses Enter.
inline void typeRecordingPath(IdentifyDialog* dialog, const QString& path) {
  auto* edit = dialog->findChild<QLineEdit*>("recordingPath");
  REQUIRE(edit);
  edit->setFocus();
  QTest::keyClick(edit, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(edit, path);
  QTest::keyClick(edit, Qt::Key_Return);
  QCoreApplication::processEvents();
}

/// Picks item `index` of a drop-down with the keyboard (Home, then Down until it is current).
inline void chooseInCombo(QComboBox* combo, int index) {
  REQUIRE(index >= 0);
  combo->setFocus();
  QTest::keyClick(combo, Qt::Key_Home);
  for (int k = 0; k < combo->count() && combo->currentIndex() != index; ++k)
    QTest::keyClick(combo, Qt::Key_Down);
  REQUIRE(combo->currentIndex() == index);
}

/// Clicks Fit and waits for the fit's end.
inline void clickFit(IdentifyDialog* dialog) {
  auto* fit = dialog->findChild<QPushButton*>("fitButton");
  REQUIRE(fit);
  REQUIRE(fit->isEnabled());
  bool done = false;
  auto c = QObject::connect(dialog, &IdentifyDialog::fitFinished, [&] { done = true; });
  QTest::mouseClick(fit, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return done; }, 30000));
  QObject::disconnect(c);
}

/// A number as the results table prints it ("−1.23" with the minus sign).
inline double tableNumber(const QString& text) {
  QString t = text;
  t.replace(QString::fromUtf8("\u2212"), "-");
  bool ok = false;
  const double v = t.toDouble(&ok);
  REQUIRE(ok);
  return v;
}

/// The estimate column of the results table, J, B, A, tau_g.
inline std::array<double, 4> shownEstimates(IdentifyDialog* dialog) {
  QTableWidget* table = dialog->results()->table();
  std::array<double, 4> out{};
  for (int r = 0; r < 4; ++r) {
    REQUIRE(table->item(r, 2));
    out[static_cast<std::size_t>(r)] = tableNumber(table->item(r, 2)->text());
  }
  return out;
}

/// The estimates are within issue 26's tolerances of derivePlant's values of `truth`: J and
/// tau_g 3 %, B 15 %, A 20 %.
inline void checkRecovered(const std::array<double, 4>& est, const Profile& truth) {
  const PlantParameters d = derivePlant(truth);
  const double want[4] = {d.inertia_kgm2, d.viscous_Nms_per_rad, d.coulomb_Nm, d.gravity_Nm};
  const double tolerance[4] = {0.03, 0.15, 0.20, 0.03};
  for (int k = 0; k < 4; ++k) {
    INFO("parameter " << k << ": estimate " << est[static_cast<std::size_t>(k)] << ", true "
                      << want[k]);
    CHECK(std::fabs(est[static_cast<std::size_t>(k)] - want[k]) <=
          tolerance[k] * std::fabs(want[k]));
  }
}

}  // namespace kjosim::ui::test
