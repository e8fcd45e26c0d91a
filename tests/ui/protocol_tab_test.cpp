// The Protocol tab driven through its widgets as a therapist would (ui/protocol/protocol_panel.h):
// a click on Add block adds the Exercise tab's exercise, typing into the Sets, Reps and Rest spin
// boxes edits it, Ctrl+Z and Ctrl+Shift+Z take an edit back and redo it, Start (the tool bar's
// button) runs the whole session, the run strip above the charts shows the place, Skip rest
// (clicked while resting) shortens the session, a refused skip shows its reason, and the
// results table holds the run's blocks.
#include <catch2/catch.hpp>

#include <QAction>
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTest>
#include <QToolBar>
#include <QToolButton>

#include "protocol_support.h"
#include "ui/protocol/protocol_panel.h"
#include "ui/protocol/protocol_results.h"
#include "ui/protocol/protocol_run_strip.h"
#include "ui/protocol/protocol_timeline.h"
#include "ui/run/run_tool_bar.h"
#include "ui/setup/edit_history.h"

using namespace kjosim;
using namespace kjosim::ui;
using kjosim::ui::test::click;
using kjosim::ui::test::ShownWindow;
using kjosim::ui::test::typeInto;
using kjosim::ui::test::waitUntil;

TEST_CASE("a protocol built in the tab, undone, run, a rest skipped", "[protocol_tab]") {
  ShownWindow shown(QSize(1280, 800));
  MainWindow& w = shown.window;
  QString error;
  REQUIRE(w.loadTrajectoryFile(kjosim::ui::test::protocolTestExercisePath(), &error));
  REQUIRE(w.showTab("protocol"));
  ProtocolPanel* panel = w.protocolTab().panel;
  REQUIRE(panel->isVisible());
  CHECK_FALSE(w.scenario().protocol);

  // Add block: the Exercise tab's exercise (the paper sinusoid), and the protocol is on.
  QToolButton* add = panel->addButton();
  click(add, QPoint(8, add->height() / 2));
  REQUIRE(panel->blockList()->count() == 1);
  CHECK(panel->useBox()->isChecked());
  REQUIRE(w.scenario().protocol);
  CHECK(w.scenario().protocol->blocks.at(0).exercise.name == w.scenario().trajectory.name);
  // Save session would keep one exercise and lose the blocks: refused, with the way to keep them.
  const QString session_path = QDir::temp().filePath("kjosim-protocol-tab-session.json");
  QFile::remove(session_path);
  CHECK_FALSE(w.saveSessionFile(session_path, &error));
  CHECK(error.contains("Save protocol as"));
  CHECK_FALSE(QFile::exists(session_path));

  auto* sets = qobject_cast<QSpinBox*>(panel->fieldEditor("sets"));
  auto* reps = qobject_cast<QSpinBox*>(panel->fieldEditor("reps"));
  auto* rest = qobject_cast<QDoubleSpinBox*>(panel->fieldEditor("rest_s"));
  REQUIRE(sets);
  REQUIRE(reps);
  REQUIRE(rest);
  typeInto(sets, "2");
  typeInto(reps, "1");
  typeInto(rest, "600");
  w.editHistory()->flush();
  REQUIRE(w.scenario().protocol);
  const Scenario edited = w.scenario();  // a copy: the block below is a part of it
  const ProtocolBlock& block = edited.protocol->blocks.at(0);
  CHECK(block.sets == 2);
  CHECK(block.reps == 1);
  CHECK(block.rest_s == 600.0);
  CHECK(w.scenarioProblems().isEmpty());
  // The run is fitted to the session: the approach, two sets, the rest and the moves.
  const auto plan = panel->plan();
  REQUIRE(plan);
  CHECK(plan->blocks().at(0).sets.size() == 2);
  CHECK(w.scenario().run.duration_s ==
        Approx(exerciseStart_s(w.scenario().run) + plan->duration_s()));
  CHECK(panel->timeline()->plan() == plan.get());
  CHECK(plan->duration_s() > 600.0);

  // Undo takes back the rest as one step (not keystroke by keystroke), redo puts it back.
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  CHECK(rest->value() == 0.0);
  CHECK(w.scenario().protocol->blocks.at(0).rest_s == 0.0);
  CHECK(sets->value() == 2);
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  CHECK(rest->value() == 600.0);
  REQUIRE(w.scenario().protocol->blocks.at(0).rest_s == 600.0);

  // Start from the tool bar, as fast as the machine goes.
  w.setSpeedFactor(0.0);
  auto* bar = w.findChild<RunToolBar*>();
  REQUIRE(bar);
  QTest::mouseClick(bar->widgetForAction(w.startAction()), Qt::LeftButton);
  ProtocolRunStrip* strip = w.protocolTab().strip;
  REQUIRE(waitUntil([&] { return strip->isVisible(); }, 5000));
  CHECK_FALSE(panel->addButton()->isEnabled());  // locked while it runs

  // The rest comes: Skip rest is enabled there (and only there); clicked, it shortens the plan.
  REQUIRE(waitUntil([&] { return strip->skipRestButton()->isEnabled(); }, 60000));
  CHECK(strip->placeLabel()->text().contains("rest after set 1 of 2"));
  CHECK(strip->placeLabel()->toolTip().contains("Block 1 of 1"));
  const double before_s = w.bridge().protocolPlan()->duration_s();
  QTest::mouseClick(strip->skipRestButton(), Qt::LeftButton);
  REQUIRE(
      waitUntil([&] { return strip->noteLabel()->text().startsWith("Skipped the rest"); }, 5000));
  CHECK(w.bridge().protocolPlan()->duration_s() < before_s - 500.0);
  CHECK(strip->timeline()->plan() == w.bridge().protocolPlan().get());

  // A refused skip (a rest outside a rest, asked of the engine anyway) says why.
  REQUIRE(waitUntil([&] { return !strip->skipRestButton()->isEnabled(); }, 5000));
  if (w.bridge().runActive()) {
    w.bridge().requestProtocolSkip(ProtocolSkip::Rest);
    REQUIRE(waitUntil(
        [&] {
          return strip->noteLabel()->text().startsWith("Not skipped") || !w.bridge().runActive();
        },
        5000));
    if (strip->noteLabel()->text().startsWith("Not skipped"))
      CHECK(strip->noteLabel()->text().contains("rest"));
  }

  // The end: the results per block are the run's.
  REQUIRE(waitUntil([&] { return kjosim::ui::test::runEnded(w); }, 60000));
  w.processFrame();
  waitUntil([] { return false; }, 300);
  const RunMetrics m = w.bridge().metrics();
  REQUIRE(m.blocks.size() == 1);
  ProtocolResults* results = panel->results();
  REQUIRE(results->rowCount() == 1);
  CHECK(results->item(0, ProtocolResults::kSets)->text() == "2 of 2");
  CHECK(results->item(0, ProtocolResults::kPeak)->text() ==
        QString::number(m.blocks[0].whole.metrics.peak_current_A, 'f', 2));
  CHECK(panel->addButton()->isEnabled());

  // A block selected in the table zooms the charts to its window.
  results->selectRow(0);
  CHECK(w.charts()->view() == ChartsPanel::View::Manual);
}

TEST_CASE("blocks are reordered and removed with their buttons, each one undo step",
          "[protocol_tab]") {
  ShownWindow shown(QSize(1024, 700));
  MainWindow& w = shown.window;
  QString error;
  REQUIRE(w.loadTrajectoryFile(kjosim::ui::test::protocolTestExercisePath(), &error));
  REQUIRE(w.showTab("protocol"));
  ProtocolPanel* panel = w.protocolTab().panel;
  QToolButton* add = panel->addButton();
  click(add, QPoint(8, add->height() / 2));
  auto* name = qobject_cast<QLineEdit*>(panel->fieldEditor("name"));
  REQUIRE(name);
  name->setFocus();
  name->selectAll();
  QTest::keyClicks(name, "Warm-up");
  QTest::keyClick(name, Qt::Key_Return);
  QCoreApplication::processEvents();
  click(add, QPoint(8, add->height() / 2));
  REQUIRE(panel->blockList()->count() == 2);
  CHECK(panel->blockList()->currentRow() == 1);
  click(panel->upButton());
  w.editHistory()->flush();
  REQUIRE(w.scenario().protocol);
  CHECK(w.scenario().protocol->blocks.at(1).name == "Warm-up");
  CHECK(w.editHistory()->undoAction()->text().contains("Move block"));
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  CHECK(w.scenario().protocol->blocks.at(0).name == "Warm-up");
  panel->blockList()->setCurrentRow(0);
  click(panel->removeButton());
  w.editHistory()->flush();
  CHECK(w.scenario().protocol->blocks.size() == 1);
  CHECK(w.editHistory()->undoAction()->text().contains("Remove block Warm-up"));
  CHECK(w.scenarioProblems().isEmpty());
  // Off: the exercise runs again (the blocks kept for the next time).
  click(panel->useBox(), QPoint(6, panel->useBox()->height() / 2));
  CHECK_FALSE(w.scenario().protocol);
  CHECK(panel->blockList()->count() == 1);
}
