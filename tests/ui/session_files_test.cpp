// Session files as a user handles them: File > Open session (Ctrl+O and the file dialog), the
// profile drop-down afterwards, recent files, the window title with its modified mark, the
// question before quitting or opening another session with unsaved edits or a paused run, what
// the status bar says a session does not restore, and the settings file (what is kept, where).
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <catch2/catch.hpp>
#include <fstream>
#include <memory>

#include "engine/io/io.h"
#include "ui/run/run_tool_bar.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/window/main_window.h"
#include "ui/window/session_document.h"
#include "ui/window/window_chrome.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

namespace {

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

namespace {

/// Answers the next message box by clicking the button whose text starts with `text`, and
/// records the box's text.
void answerMessageBox(const QString& text, QString* seen) {
  auto* poll = new QTimer;
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, poll, [poll, text, seen] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || !box->isVisible()) return;
    poll->stop();
    poll->deleteLater();
    if (seen) *seen = box->text();
    for (QAbstractButton* b : box->buttons()) {
      if (b->text().remove('&').startsWith(text)) {
        QTest::mouseClick(b, Qt::LeftButton);
        return;
      }
    }
    FAIL("no button " << text.toStdString());
  });
  poll->start();
}

void typeInto(QLineEdit* e, const QString& text) {
  QTest::mouseClick(e, Qt::LeftButton);
  QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(e, text);
  QTest::keyClick(e, Qt::Key_Tab);
  QCoreApplication::processEvents();
}

MainWindow::Options asking(const QTemporaryDir& dir) {
  MainWindow::Options o = windowOptions(dir);
  o.confirm_close = true;
  return o;
}

}  // namespace

TEST_CASE("the title names the session file and marks unsaved edits", "[session_files]") {
  QTemporaryDir dir;
  MainWindow window(windowOptions(dir));
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  CHECK(window.windowTitle() == QString::fromUtf8("Untitled session[*] — KJO Sim"));
  CHECK_FALSE(window.isWindowModified());
  const QString file = dir.path() + "/week3.json";
  answerFileDialog(file);
  QTest::keyClick(&window, Qt::Key_S, Qt::ControlModifier);  // Save session…
  REQUIRE(waitUntil([&] { return QFile::exists(file); }, 5000));
  CHECK(window.windowTitle() == QString::fromUtf8("week3.json[*] — KJO Sim"));
  CHECK(window.windowFilePath() == QFileInfo(file).absoluteFilePath());
  CHECK_FALSE(window.isWindowModified());
  auto* mass =
      qobject_cast<QLineEdit*>(window.profilePanel()->form()->editor("patient.body_mass_kg"));
  REQUIRE(mass != nullptr);
  typeInto(mass, "66");
  CHECK(window.isWindowModified());  // shown as "week3.json* — KJO Sim"
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
  QTest::keyClick(&window, Qt::Key_S, Qt::ControlModifier);  // the session's own file: no dialog
  REQUIRE(waitUntil([&] { return !window.isWindowModified(); }, 5000));
  Problems problems;
  CHECK(loadSession(file.toStdString(), profileDirs(), problems)->profile.patient.body_mass_kg ==
        66.0);
}

TEST_CASE("recent files: sessions, profiles and exercises in File > Open recent",
          "[session_files]") {
  QTemporaryDir dir;
  MainWindow window(windowOptions(dir));
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  const QString a = dir.path() + "/a.json", b = dir.path() + "/b.json";
  QString error;
  REQUIRE(window.saveSessionFile(a, &error));
  REQUIRE(window.saveSessionFile(b, &error));
  REQUIRE(window.loadTrajectoryFile(bundledPath("trajectories/slow-cpm.json"), &error));
  REQUIRE(window.selectProfile("paediatric", &error));
  const auto* doc = window.document();
  CHECK(doc->recent(SessionDocument::Kind::Session) ==
        QStringList{QFileInfo(b).absoluteFilePath(), QFileInfo(a).absoluteFilePath()});
  CHECK(doc->recent(SessionDocument::Kind::Exercise).value(0).endsWith("slow-cpm.json"));
  CHECK(doc->recent(SessionDocument::Kind::Profile).value(0).endsWith("paediatric.json"));

  // The user opens File > Open recent and picks a.json: the session is loaded.
  QMenu* recent = doc->recentMenu();
  QMenu* file_menu = nullptr;
  for (QAction* act : window.menuBar()->actions()) {
    if (act->text().remove('&') == "File") file_menu = act->menu();
  }
  REQUIRE(file_menu != nullptr);
  REQUIRE(file_menu->actions().contains(recent->menuAction()));
  emit recent->aboutToShow();  // as when it opens: rebuilt, vanished files dropped
  QAction* pick = nullptr;
  for (QAction* act : recent->actions()) {
    if (act->data().toString() == QFileInfo(a).absoluteFilePath()) pick = act;
  }
  REQUIRE(pick != nullptr);
  CHECK(pick->text().contains("a.json"));
  QFile::remove(b);
  pick->trigger();
  CHECK(window.windowTitle().startsWith("a.json"));
  emit recent->aboutToShow();
  CHECK(doc->recent(SessionDocument::Kind::Session) ==
        QStringList{QFileInfo(a).absoluteFilePath()});  // b.json is gone: dropped
}

TEST_CASE("closing with unsaved edits or a paused run asks: Save / Discard / Cancel",
          "[session_files]") {
  QTemporaryDir dir;
  auto window = std::make_unique<MainWindow>(asking(dir));
  window->show();
  REQUIRE(QTest::qWaitForWindowExposed(window.get()));
  SECTION("nothing to ask: closes at once") {
    CHECK(window->close());
  }
  SECTION("unsaved edits: Cancel keeps the window, Save writes the session and closes") {
    const QString file = dir.path() + "/kept.json";
    QString error;
    REQUIRE(window->saveSessionFile(file, &error));
    auto* mass =
        qobject_cast<QLineEdit*>(window->profilePanel()->form()->editor("patient.body_mass_kg"));
    typeInto(mass, "64");
    QString asked;
    answerMessageBox("Cancel", &asked);
    CHECK_FALSE(window->close());
    CHECK(asked.contains("kept.json has unsaved changes"));
    CHECK(window->isVisible());
    answerMessageBox("Save", nullptr);
    CHECK(window->close());
    Problems problems;
    const auto saved = loadSession(file.toStdString(), profileDirs(), problems);
    REQUIRE(saved);
    CHECK(saved->profile.patient.body_mass_kg == 64.0);
  }
  SECTION("unsaved edits: Quit without saving closes and leaves the file alone") {
    auto* mass =
        qobject_cast<QLineEdit*>(window->profilePanel()->form()->editor("patient.body_mass_kg"));
    typeInto(mass, "64");
    answerMessageBox("Quit without saving", nullptr);
    CHECK(window->close());
  }
  SECTION("a paused run asks too, with its time") {
    window->setContinuous(true);
    window->markSetupUnmodified();
    window->startAction()->trigger();
    REQUIRE(waitUntil([&] { return window->bridge().simTime_s() > 0.2; }, 5000));
    window->pauseAction()->trigger();
    REQUIRE(
        waitUntil([&] { return window->bridge().state() == EngineBridge::State::Paused; }, 2000));
    QString asked;
    answerMessageBox("Cancel", &asked);
    CHECK_FALSE(window->close());
    CHECK(asked.contains("A run is paused at t = "));
    CHECK(window->bridge().state() == EngineBridge::State::Paused);
    answerMessageBox("End the run and quit", nullptr);
    CHECK(window->close());
    CHECK(window->bridge().state() == EngineBridge::State::Stopped);
  }
}

namespace {

/// File > Open recent's entry for `path` (the menu rebuilt as when it opens).
QAction* recentEntry(MainWindow& window, const QString& path) {
  QMenu* recent = window.document()->recentMenu();
  emit recent->aboutToShow();
  for (QAction* act : recent->actions()) {
    if (act->data().toString() == QFileInfo(path).absoluteFilePath()) return act;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("opening a session over unsaved edits asks as Quit does: Save / Discard / Cancel",
          "[session_files]") {
  QTemporaryDir dir;
  auto window = std::make_unique<MainWindow>(asking(dir));
  window->show();
  REQUIRE(QTest::qWaitForWindowExposed(window.get()));
  const QString a = dir.path() + "/a.json", b = dir.path() + "/b.json";
  QString error;
  REQUIRE(window->saveSessionFile(b, &error));  // body mass as the profile has it
  REQUIRE(window->saveSessionFile(a, &error));
  const double mass_b = window->scenario().profile.patient.body_mass_kg;
  auto* mass =
      qobject_cast<QLineEdit*>(window->profilePanel()->form()->editor("patient.body_mass_kg"));
  typeInto(mass, "85");
  REQUIRE(window->isWindowModified());  // "a.json* — KJO Sim"

  SECTION("Open recent, Cancel: nothing opens, the edit stays") {
    QAction* pick = recentEntry(*window, b);
    REQUIRE(pick != nullptr);
    QString asked;
    answerMessageBox("Cancel", &asked);
    pick->trigger();
    CHECK(asked.contains("a.json has unsaved changes"));
    CHECK(window->windowTitle().startsWith("a.json"));
    CHECK(window->isWindowModified());
    CHECK(window->scenario().profile.patient.body_mass_kg == 85.0);
  }
  SECTION("Open recent, Open without saving: the other session, a.json left as it was") {
    answerMessageBox("Open without saving", nullptr);
    recentEntry(*window, b)->trigger();
    CHECK(window->windowTitle().startsWith("b.json"));
    CHECK(window->scenario().profile.patient.body_mass_kg == mass_b);
    Problems problems;
    CHECK(loadSession(a.toStdString(), profileDirs(), problems)->profile.patient.body_mass_kg ==
          mass_b);
    // Item 14: the status bar says what a session does not bring back.
    const QString status = window->statusBar()->currentMessage();
    CHECK(status.startsWith("Setup restored from b.json."));
    CHECK(status.contains("Verdict, rehearsal and tuning are not stored in a session"));
  }
  SECTION("Ctrl+O, Save: the edit is saved into a.json, then the dialog opens b.json") {
    answerMessageBox("Save", nullptr);
    answerFileDialog(b);
    window->activateWindow();
    REQUIRE(QTest::qWaitForWindowActive(window.get()));
    QTest::keyClick(window.get(), Qt::Key_O, Qt::ControlModifier);
    REQUIRE(waitUntil([&] { return window->windowTitle().startsWith("b.json"); }, 5000));
    Problems problems;
    CHECK(loadSession(a.toStdString(), profileDirs(), problems)->profile.patient.body_mass_kg ==
          85.0);
    CHECK(window->scenario().profile.patient.body_mass_kg == mass_b);
  }
  SECTION("nothing unsaved: opens at once, no question") {
    QString error2;
    REQUIRE(window->saveSessionFile(a, &error2));
    REQUIRE_FALSE(window->isWindowModified());
    recentEntry(*window, b)->trigger();  // a question here would block: the test would hang
    CHECK(window->windowTitle().startsWith("b.json"));
  }
}

TEST_CASE("the settings keep what the user chose, not an option of one run, in KJOSIM_USER_DIR",
          "[session_files][settings]") {
  QTemporaryDir dir, user;
  const QByteArray saved_user_dir = qgetenv("KJOSIM_USER_DIR");
  qputenv("KJOSIM_USER_DIR", user.path().toLocal8Bit());
  struct Restore {
    QByteArray value;
    ~Restore() { qputenv("KJOSIM_USER_DIR", value); }
  } restore{saved_user_dir};
  MainWindow::Options o = windowOptions(dir);
  o.remember_settings = true;
  const QString file = user.path() + "/kjosim.conf";
  int picked = -1;
  {
    MainWindow w(o);
    w.show();
    REQUIRE(QTest::qWaitForWindowExposed(&w));
    // The user picks the next speed with the keyboard in the tool bar's drop-down.
    QComboBox* speed = w.findChild<RunToolBar*>()->speedBox();
    speed->setFocus();
    const int before = speed->currentIndex();
    QTest::keyClick(speed, before + 1 < speed->count() ? Qt::Key_Down : Qt::Key_Up);
    picked = speed->currentIndex();
    REQUIRE(picked != before);
    REQUIRE(w.close());
  }
  REQUIRE(QFile::exists(file));
  CHECK(QSettings(file, QSettings::IniFormat).value("run/speed_index").toInt() == picked);
  {
    // The next start restores it; --speed max and --tab (setSpeedFactor, showTab) are for that
    // run only.
    MainWindow w(o);
    w.show();
    REQUIRE(QTest::qWaitForWindowExposed(&w));
    QComboBox* speed = w.findChild<RunToolBar*>()->speedBox();
    CHECK(speed->currentIndex() == picked);
    const int tab = QSettings(file, QSettings::IniFormat).value("window/tab").toInt();
    w.setSpeedFactor(0.0);
    REQUIRE(w.showTab("rehearse"));
    REQUIRE(w.close());
    QSettings s(file, QSettings::IniFormat);
    CHECK(s.value("run/speed_index").toInt() == picked);
    CHECK(s.value("window/tab").toInt() == tab);
  }
}

TEST_CASE("the window reopens where it was: save, restore, save again gives the same place",
          "[session_files]") {
  // It came back 20 px lower on every start (issue 23 item 11): the frame's position was saved
  // and restored as if the frame's size were known, which it is not before the window is shown.
  QTemporaryDir dir;
  QSettings s(dir.filePath("kjosim.conf"), QSettings::IniFormat);
  QWidget first;
  first.setGeometry(140, 90, 900, 620);
  first.show();
  REQUIRE(QTest::qWaitForWindowExposed(&first));
  const QRect place = first.geometry();
  saveWindowPlace(s, &first);
  const QVariant saved = s.value("window/rect");
  CHECK(saved.toRect() == place);
  for (int start = 1; start <= 3; ++start) {
    INFO("start " << start << " saved " << saved.toRect().x() << "," << saved.toRect().y());
    QWidget next;
    REQUIRE(restoreWindowPlace(s, &next));
    next.show();
    REQUIRE(QTest::qWaitForWindowExposed(&next));
    INFO("restored " << next.geometry().x() << "," << next.geometry().y() << " "
                     << next.geometry().width() << "x" << next.geometry().height());
    CHECK(next.geometry() == place);
    CHECK(next.frameGeometry().topLeft() == first.frameGeometry().topLeft());
    saveWindowPlace(s, &next);
    CHECK(s.value("window/rect") == saved);
    CHECK_FALSE(s.value("window/maximized").toBool());
  }
  // A place on a screen no longer there comes back on the primary screen, not off it.
  s.setValue("window/rect", QRect(-30000, -30000, 800, 600));
  QWidget lost;
  REQUIRE(restoreWindowPlace(s, &lost));
  CHECK(QGuiApplication::primaryScreen()->availableGeometry().intersects(lost.geometry()));
}
