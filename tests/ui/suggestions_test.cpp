// "What to do next" in the window, clicked as a user does: the banner's button opens each
// reason's suggestions; Apply is one undoable step named by the suggestion (Ctrl+Z restores the
// setup bit for bit); Try it applies and runs, then shows the verdict before and after; a tuning
// suggestion opens the Tune page; every button has an accessible name and takes the keyboard; in a
// German window the banner's reason and the suggestions read German with the decimal comma, and
// an English window reads the engine's English exactly.
#include <catch2/catch.hpp>

#include <QAction>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include "engine/io/io.h"
#include "engine/run/suggestions.h"
#include "protocol_support.h"
#include "ui/protocol/protocol_panel.h"
#include "ui/protocol/protocol_results.h"
#include "ui/run/suggestion_list.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/edit_history.h"
#include "ui/setup/scenario_model.h"
#include "ui/tune/tune_panel.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::runEnded;
using test::spin;
using test::waitUntil;

namespace {

/// The default 20 s run to its end at full speed: caution, the chattering burst at 19 s.
void runDefault(MainWindow& w) {
  w.setScenario(test::defaultScenario(), "test");
  w.setSpeedFactor(0.0);
  w.startRun();
  REQUIRE(waitUntil([&] { return runEnded(w); }, 60000));
  spin(100);
  REQUIRE(w.bridge().state() == EngineBridge::State::Finished);
}

/// Opens the list with a click on the banner's button.
SuggestionList* openList(VerdictBanner* banner) {
  QToolButton* next = banner->suggestionsButton();
  REQUIRE(next);
  REQUIRE(next->isEnabled());
  QTest::mouseClick(next, Qt::LeftButton);
  QCoreApplication::processEvents();
  REQUIRE(banner->suggestionList());
  REQUIRE(banner->suggestionList()->isVisible());
  return banner->suggestionList();
}

/// The default run in a window of the language `code` (the window built after it is installed).
struct DefaultRunIn {
  explicit DefaultRunIn(const QString& code) : language(code) { runDefault(shown.window); }
  test::LanguageScope language;
  test::ShownWindow shown{QSize(1024, 700)};
};

std::string setupText(const MainWindow& w) {
  return sessionToJson(w.scenarioModel()->edited());
}

}  // namespace

TEST_CASE("Apply a suggestion: one undoable step, Ctrl+Z restores the setup bit for bit",
          "[suggestions_ui]") {
  test::ShownWindow shown({1024, 700});
  MainWindow& w = shown.window;
  VerdictBanner* banner = w.verdictBanner();
  CHECK_FALSE(banner->suggestionsButton()->isEnabled());  // no verdict yet
  runDefault(w);
  REQUIRE(banner->level() == VerdictLevel::Caution);
  const std::string before = setupText(w);

  SuggestionList* list = openList(banner);
  REQUIRE(list->suggestions().size() == 3);
  CHECK(list->suggestions()[0].id == "chi_floor");
  for (QPushButton* b : list->findChildren<QPushButton*>()) {
    INFO(b->objectName().toStdString());
    CHECK_FALSE(b->accessibleName().isEmpty());
    CHECK(b->focusPolicy() & Qt::TabFocus);
  }
  QPushButton* apply = list->button("chi_floor", "apply");
  REQUIRE(apply);
  CHECK(apply->accessibleName() ==
        QString::fromUtf8("Apply: Keep a minimum boundary layer: \u03C7 floor 0.01 rad/s"));
  QTest::mouseClick(apply, Qt::LeftButton);
  QCoreApplication::processEvents();
  CHECK_FALSE(list->isVisible());
  CHECK(w.scenarioModel()->edited().controller.chi_min == 0.01);
  CHECK(w.controllerPanel()->params().chi_min == 0.01);  // the panel shows it
  QAction* undo = w.editHistory()->undoAction();
  CHECK(undo->isEnabled());
  CHECK(undo->text() ==
        QString::fromUtf8("Undo Keep a minimum boundary layer: \u03C7 floor 0.01 rad/s"));

  // The list opened again no longer offers what is set now.
  list = openList(banner);
  CHECK_FALSE(list->button("chi_floor", "apply"));
  CHECK(list->button("smoother_switching", "apply"));
  QTest::keyClick(list->window(), Qt::Key_Escape);
  QCoreApplication::processEvents();

  w.activateWindow();
  undo->trigger();  // Ctrl+Z
  QCoreApplication::processEvents();
  CHECK(setupText(w) == before);
  CHECK(w.scenarioModel()->edited().controller.chi_min == 0.0);
}

TEST_CASE("Try it: applies, runs, and shows the verdict before and after", "[suggestions_ui]") {
  test::ShownWindow shown({1024, 700});
  MainWindow& w = shown.window;
  VerdictBanner* banner = w.verdictBanner();
  runDefault(w);
  SuggestionList* list = openList(banner);
  QPushButton* tryit = list->button("smoother_switching", "try");
  REQUIRE(tryit);
  // By keyboard: Tab reaches it, Space presses it.
  tryit->setFocus();
  QTest::keyClick(tryit, Qt::Key_Space);
  REQUIRE(waitUntil([&] { return w.runController()->active(); }, 5000));
  REQUIRE(waitUntil([&] { return runEnded(w); }, 60000));
  spin(200);
  CHECK(w.scenarioModel()->edited().controller.switching == SwitchingFunction::Tanh);
  CHECK(banner->level() == VerdictLevel::Ok);
  const QString expected = QString::fromUtf8(
      "Tried \u201CUse a smoother switching function (tanh)\u201D: Caution (1 reason) \u2192 OK "
      "(0 reasons)");
  INFO(banner->comparison().toStdString());
  CHECK(banner->comparison() == expected);
  INFO(banner->headlineText().toStdString());
  CHECK(banner->headlineText().startsWith(QString::fromUtf8("Caution \u2192 OK")));
  // OK now, but the list still opens: it shows both verdicts.
  SuggestionList* after = openList(banner);
  CHECK(after->suggestions().empty());
  CHECK(banner->toolTip().startsWith(expected));
  REQUIRE(banner->suggestionList());
  const QString both = banner->suggestionList()->comparisonShown();
  CHECK(both.contains("Before:"));
  CHECK(both.contains("chattering burst"));
  CHECK(both.contains("After:"));
  // The next plain Start ends the comparison.
  w.startRun();
  REQUIRE(waitUntil([&] { return runEnded(w); }, 60000));
  spin(100);
  CHECK(banner->comparison().isEmpty());
}

TEST_CASE("A tuning suggestion opens the Tune page", "[suggestions_ui]") {
  test::ShownWindow shown({1024, 700});
  MainWindow& w = shown.window;
  runDefault(w);
  SuggestionList* list = openList(w.verdictBanner());
  QPushButton* tune = list->button("tune_gains", "tune");
  REQUIRE(tune);
  CHECK_FALSE(list->button("tune_gains", "apply"));
  const std::string before = setupText(w);
  QTest::mouseClick(tune, Qt::LeftButton);
  QCoreApplication::processEvents();
  CHECK(w.controllerPanel()->isVisible());
  auto* page = w.findChild<TunePanel*>();
  REQUIRE(page);
  CHECK(page->isVisible());
  CHECK(setupText(w) == before);
}

TEST_CASE("The verdict's reason and the suggestions in the window's language", "[suggestions_ui]") {
  // The engine's own words for the default run: caution, the chattering burst at 19 s.
  const RunMetrics m = runToEnd(test::defaultScenario());
  REQUIRE(m.verdict.reasons.size() == 1);
  const VerdictReason& reason = m.verdict.reasons[0];
  REQUIRE(reason.what == "chattering_burst");
  const std::vector<Suggestion> engine = suggestionsFor(reason, test::defaultScenario());
  REQUIRE(engine.size() == 3);
  auto firstWords = [](SuggestionList* list) {
    QWidget* row = list->findChild<QWidget*>("suggestion_chi_floor");
    REQUIRE(row);
    const QList<QLabel*> labels = row->findChildren<QLabel*>();
    REQUIRE(labels.size() >= 2);
    return std::make_pair(labels[0]->text(), labels[1]->text());
  };
  const QRegularExpression decimal_comma("\\d,\\d");

  SECTION("German") {
    DefaultRunIn run("de");
    VerdictBanner* banner = run.shown.window.verdictBanner();
    REQUIRE(banner->level() == VerdictLevel::Caution);
    // The banner's two lines (the time leads, the rest elided at this width) and its tooltip
    // (the whole verdict).
    const QString line = banner->detailText(), tip = banner->toolTip();
    INFO(line.toStdString() + "\n" + tip.toStdString());
    CHECK(line.contains(QString::fromUtf8("19,00 s \u00B7 Rattern")));
    CHECK(tip.startsWith("Bewertung des Laufs: Vorsicht"));
    CHECK(tip.contains("Rattern des Stroms, Ausbruch nach der Anlaufphase (2 s): "));
    CHECK(tip.contains(decimal_comma));
    CHECK_FALSE(tip.contains("chattering"));
    const auto [words, why] = firstWords(openList(banner));
    INFO(words.toStdString() + " / " + why.toStdString());
    CHECK(words ==
          QString::fromUtf8("Eine Mindestgrenzschicht behalten: \u03C7-Untergrenze 0,01 rad/s"));
    CHECK(why.startsWith(QString::fromUtf8("Die Grenzschicht \u03C7(t)")));
    CHECK(banner->toolTip().contains(QString::fromUtf8("Nach der Anlaufphase (ab 2,000 s)")));
  }
  SECTION("English: the engine's text exactly") {
    DefaultRunIn run("en");
    VerdictBanner* banner = run.shown.window.verdictBanner();
    CHECK(banner->toolTip().contains(QString::fromStdString(reason.text)));
    CHECK(banner->toolTip().contains(QString::fromStdString(m.verdict.summary)));
    CHECK(banner->toolTip().startsWith("Run verdict: Caution"));
    const auto [words, why] = firstWords(openList(banner));
    CHECK(words.toStdString() == engine[0].words);
    CHECK(why.toStdString() == engine[0].why);
  }
}

TEST_CASE("A protocol block's row: what to do next for its reasons, Apply edits that block",
          "[suggestions_ui]") {
  test::ShownWindow shown({1024, 700});
  MainWindow& w = shown.window;
  // Two blocks of the seated extension judged against a strict error limit: both get reasons.
  Scenario sc = test::protocolScenario(2, 1, 2, 0.0);
  sc.profile.clinical.max_error_deg = 0.2;
  const auto protocol = sc.protocol;
  sc.protocol.reset();  // the setup's part; the protocol goes to its tab (as Open protocol does)
  w.setScenario(sc, "test");
  ProtocolPanel* panel = w.protocolTab().panel;
  panel->setProtocol(protocol);
  REQUIRE(w.scenario().protocol);
  w.setSpeedFactor(0.0);
  w.startRun();
  REQUIRE(waitUntil([&] { return runEnded(w); }, 60000));
  spin(100);
  REQUIRE(w.showTab("protocol"));
  panel->lowerTabs()->setCurrentWidget(panel->resultsPage());
  ProtocolResults* results = panel->results();
  REQUIRE(results->blocks().size() == 2);
  REQUIRE_FALSE(results->blocks()[1].whole.metrics.verdict.reasons.empty());
  CHECK_FALSE(panel->blockSuggestions()->isVisible());  // nothing selected yet
  // A click on block 2's row.
  const QRect row = results->visualRect(results->model()->index(1, ProtocolResults::kBlock));
  QTest::mouseClick(results->viewport(), Qt::LeftButton, {}, row.center());
  spin(50);
  SuggestionList* list = panel->blockSuggestions();
  REQUIRE(list->isVisible());
  auto* head = panel->findChild<QLabel*>("blockSuggestionsHead");
  REQUIRE(head);
  CHECK(head->text() == "What to do next for block 2 (Block 2)");
  REQUIRE_FALSE(list->suggestions().empty());
  // The first suggestion that edits the setup: every edit is of block 2 (blocks[1]).
  const Suggestion* edit = nullptr;
  for (const Suggestion& s : list->suggestions()) {
    if (!s.edits.empty()) {
      edit = &s;
      break;
    }
  }
  REQUIRE(edit);
  INFO(edit->id << ": " << edit->edits.front().str());
  for (const ScenarioEdit& e : edit->edits) CHECK(e.path.rfind("protocol.blocks[1].", 0) == 0);
  const double speed_before =
      w.scenarioModel()->edited().protocol->blocks.at(1).speed_first_percent;
  const Scenario expected = [&] {
    Scenario next = w.scenarioModel()->edited();
    REQUIRE(applySuggestion(next, *edit).empty());
    return next;
  }();
  const std::string id = edit->id;  // the list is rebuilt once the edit lands
  QPushButton* apply = list->button(id, "apply");
  REQUIRE(apply);
  QTest::mouseClick(apply, Qt::LeftButton);
  spin(50);
  // The protocol is not part of the session text: its block is compared field by field.
  const auto blocks = [&] { return w.scenarioModel()->edited().protocol->blocks; };
  CHECK(blocks().at(1).speed_first_percent == expected.protocol->blocks.at(1).speed_first_percent);
  CHECK(blocks().at(1).speed_first_percent != speed_before);
  CHECK(blocks().at(0).speed_first_percent == expected.protocol->blocks.at(0).speed_first_percent);
  w.activateWindow();
  w.editHistory()->undoAction()->trigger();  // Ctrl+Z
  spin(50);
  CHECK(blocks().at(1).speed_first_percent == speed_before);
}
