// The Compare tab's two claim buttons, clicked as a user clicks them: each adds its comparison
// run, and the panel states the verdict on the paper's claim under the table in the words of
// docs/paper-claims.md (kjosim::paper), judged on the metrics of the two runs shown.
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <catch2/catch.hpp>

#include "engine/paper/paper.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::runEnded;
using test::waitUntil;

namespace {

RunMetrics headless(const Scenario& sc) {
  Simulation sim(sc);
  while (sim.advance()) {
  }
  return sim.metrics();
}

/// Clicks `button` on the Compare tab and waits for its comparison run.
QString clickAndWait(MainWindow& w, QPushButton* button) {
  QString label;
  auto c = QObject::connect(&w, &MainWindow::comparisonFinished, &w,
                            [&](const QString& l) { label = l; });
  REQUIRE(waitUntil([&] { return button->isEnabled(); }, 10000));
  QTest::mouseClick(button, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return !label.isEmpty(); }, 30000));
  QObject::disconnect(c);
  return label;
}

}  // namespace

TEST_CASE("the claim buttons state the paper-claims table's verdicts on the runs shown",
          "[compare_claims]") {
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  REQUIRE(w.showTab("compare"));
  w.setSpeedFactor(0.0);  // max speed: the paper's 20 s scenario in well under a second
  w.startAction()->trigger();
  REQUIRE(waitUntil([&] { return runEnded(w); }, 60000));
  ComparePanel* panel = w.comparePanel();
  QLabel* verdicts = panel->claimVerdicts();
  CHECK(verdicts->isHidden());  // nothing to judge with the main run alone

  // The buttons say what they check, in the table's words, and never "reproduce".
  for (QPushButton* b : {panel->fractionalVsIntegerButton(), panel->chatteringButton()}) {
    CHECK_FALSE(b->toolTip().contains("reproduce", Qt::CaseInsensitive));
  }
  CHECK(panel->fractionalVsIntegerButton()->toolTip().contains(
      QString::fromUtf8(paper::kFractionalChatteringClaim)));
  CHECK(panel->chatteringButton()->toolTip().contains(QString::fromUtf8(paper::kPseudoSignClaim)));

  const Scenario main = w.bridge().scenario();
  Scenario itsmc = main, sign = main;
  itsmc.controller.type = ControllerType::Itsmc;
  sign.controller.switching = SwitchingFunction::Sign;
  const RunMetrics m_main = headless(main), m_itsmc = headless(itsmc), m_sign = headless(sign);

  REQUIRE(clickAndWait(w, panel->fractionalVsIntegerButton()) == "ITSMC, pseudo-sign");
  const QString fractional =
      QString::fromStdString(paper::judgeFractionalVsInteger(m_main, m_itsmc));
  CHECK(verdicts->isVisibleTo(panel));
  CHECK(verdicts->text() == fractional);
  // On the paper's scenario: chatters less holds, tracks better does not (table rows 6, 10).
  CHECK(fractional.contains(QString::fromUtf8(paper::kFractionalChatteringClaim) + ": holds"));
  CHECK(
      fractional.contains(QString::fromUtf8(paper::kFractionalTrackingClaim) + ": does not hold"));

  REQUIRE(clickAndWait(w, panel->chatteringButton()) == "FFOASMC, sign");
  const QString pseudo = QString::fromStdString(paper::judgePseudoSignVsSign(m_main, m_sign));
  CHECK(verdicts->text() == fractional + "\n" + pseudo);
  CHECK(pseudo.contains(QString::fromUtf8(paper::kPseudoSignClaim) + ": holds on these runs"));

  // Clearing the comparisons clears the verdicts with them.
  QPushButton* clear = nullptr;
  for (QPushButton* b : panel->findChildren<QPushButton*>())
    if (b->text() == "Clear comparisons") clear = b;
  REQUIRE(clear != nullptr);
  REQUIRE(clear->isEnabled());
  QTest::mouseClick(clear, Qt::LeftButton);
  CHECK(verdicts->isHidden());
}

TEST_CASE("in German the claim checks find their runs and state the verdicts in German",
          "[compare_claims]") {
  const test::LanguageScope german("de");
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  REQUIRE(w.showTab("compare"));
  w.setSpeedFactor(0.0);
  w.startAction()->trigger();
  REQUIRE(waitUntil([&] { return runEnded(w); }, 60000));
  ComparePanel* panel = w.comparePanel();
  // The runs are named in German ("ITSMC, Pseudo-Signum"); the checks still find them.
  REQUIRE(clickAndWait(w, panel->fractionalVsIntegerButton()) ==
          QString::fromUtf8("ITSMC, Pseudo-Signum"));
  REQUIRE(clickAndWait(w, panel->chatteringButton()) == QString::fromUtf8("FFOASMC, sign"));
  QLabel* verdicts = panel->claimVerdicts();
  REQUIRE(verdicts->isVisibleTo(panel));
  const QString text = verdicts->text();
  INFO(text.toStdString());
  const QStringList lines = text.split('\n');
  REQUIRE(lines.size() == 2);
  // The same verdicts as in English (on the paper's scenario), in German words and numbers.
  CHECK(lines[0].contains(QString::fromUtf8("trifft zu")));
  CHECK(lines[0].contains(QString::fromUtf8("trifft nicht zu")));
  CHECK(lines[1].contains(QString::fromUtf8("trifft zu")));
  for (const char* english : {"holds", "these runs", "chattering index", "RMS error"})
    CHECK_FALSE(text.contains(english));
  CHECK(text.contains(QRegularExpression("\\d,\\d")));  // the decimal comma
  // The buttons' tooltips quote the claims in German.
  CHECK_FALSE(
      panel->chatteringButton()->toolTip().contains(QString::fromUtf8(paper::kPseudoSignClaim)));
}
