// Session files as a user handles them: File > Open session (Ctrl+O and the file dialog), the
// profile drop-down afterwards, recent files, the window title with its modified mark, and the
// question before quitting with unsaved edits or a paused run.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <catch2/catch.hpp>
#include <fstream>

#include "kjosim/io.h"
#include "kjosim/ui/field_form.h"
#include "kjosim/ui/main_window.h"
#include "kjosim/ui/profile_panel.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

namespace {

/// Answers the next file dialog by typing `path` into its file name field and pressing Enter,
/// as a user would. Polls until the dialog is up (it is modal: the test's call blocks).
void answerFileDialog(const QString& path) {
  auto* poll = new QTimer;
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, poll, [poll, path] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (!dialog || !dialog->isVisible()) return;
    poll->stop();
    poll->deleteLater();
    if (auto* name = dialog->findChild<QLineEdit*>("fileNameEdit")) {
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

void writeText(const QString& path, const std::string& text) {
  std::ofstream(path.toStdString()) << text;
}

QString bundledPath(const QString& relative) {
  return QString::fromStdString(profileDirs().bundled) + "/" + relative;
}

}  // namespace

TEST_CASE("Open session (Ctrl+O) shows the session's profile in the drop-down", "[session_files]") {
  QTemporaryDir dir;
  MainWindow window(windowOptions(dir));
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  auto* list = window.profilePanel()->findChild<QComboBox*>();
  REQUIRE(list != nullptr);

  SECTION("a session naming a bundled profile selects that profile") {
    const QString file = dir.path() + "/named.json";
    writeText(file, R"({"kind":"session","version":1,"profile":"spastic-adult",
      "trajectory":")" + bundledPath("trajectories/slow-cpm.json").toStdString() +
                        R"(","controller":{"type":"itsmc"},"run":{"duration_s":4}})");
    answerFileDialog(file);
    QTest::keyClick(&window, Qt::Key_O, Qt::ControlModifier);
    REQUIRE(waitUntil([&] { return window.scenario().run.duration_s == 4.0; }, 5000));
    CHECK(list->currentIndex() >= 0);
    CHECK(list->currentText().startsWith("Spastic"));
    CHECK(list->currentText().contains("bundled"));
    CHECK(window.profilePanel()->currentPath().endsWith("spastic-adult.json"));
    CHECK(window.scenario().controller.type == ControllerType::Itsmc);
  }
  SECTION("a session with its own profile says so, and picking another one replaces it") {
    Problems problems;
    Profile p = *resolveProfile("paediatric", profileDirs(), problems);
    p.name = "Anna, week 3";
    p.patient.body_mass_kg = 31.5;
    Scenario sc = defaultScenario();
    sc.profile = p;
    const QString file = dir.path() + "/inline.json";
    writeText(file, sessionToJson(sc));
    answerFileDialog(file);
    QTest::keyClick(&window, Qt::Key_O, Qt::ControlModifier);
    REQUIRE(waitUntil([&] { return window.scenario().profile.name == "Anna, week 3"; }, 5000));
    CHECK(list->currentText() == "Anna, week 3  (from session)");
    CHECK(window.scenario().profile.patient.body_mass_kg == 31.5);
    // The user picks a bundled profile: the session's entry goes, the bundled one is loaded.
    const int ref = list->findText("Reference adult", Qt::MatchStartsWith);
    REQUIRE(ref >= 0);
    list->setFocus();
    QTest::keyClick(list, Qt::Key_Home);  // first item: the session's own entry stays selected
    CHECK(window.scenario().profile.name == "Anna, week 3");
    list->setCurrentIndex(list->findText("Reference adult", Qt::MatchStartsWith));
    CHECK(window.scenario().profile.name != "Anna, week 3");
    CHECK(list->findText("(from session)", Qt::MatchContains) < 0);
  }
}
