// The rehearsal and tuning sections of the clinic report (issue 15) and its export from the
// window: a study folder as kjosim-cli study writes it read back (and refused when it is not a
// finished study), a tuning report read back (and refused), the PDF's text (pdftotext) holding
// the pass rate, the verdict words, the worst member and every constraint row, the fan charts as
// vectors (their labels are text, no image in the PDF), and File > Export report… driven by its
// shortcut and by the button beside the verdict, with the file name typed into the file dialog.
#include <catch2/catch.hpp>

#include <QAbstractButton>
#include <QCheckBox>
#include <QDate>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <filesystem>
#include <fstream>
#include <memory>

#include "engine/io/io.h"
#include "engine/study/study_io.h"
#include "engine/tune/tune.h"
#include "engine/tune/tune_io.h"
#include "report_test_support.h"
#include "study_results_support.h"
#include "ui/rehearse/rehearse_fields.h"
#include "ui/rehearse/rehearse_panel.h"
#include "ui/report/report.h"
#include "ui/report/report_sections.h"
#include "ui/report/report_study.h"
#include "ui/report/report_tuning.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/controller_panel.h"
#include "ui/tune/tune_panel.h"
#include "ui/tune/tune_tables.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/language.h"
#include "ui/window/export_report.h"
#include "ui/window/main_window.h"
#include "ui/window/view_mode.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::answerFileDialog;
using test::waitUntil;

namespace {

namespace fs = std::filesystem;

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// The files `kjosim-cli study` writes (app/study_command.cpp), made by the same engine writers.
void writeStudyFolder(const fs::path& dir, const Study& st, const StudySamples& samples,
                      const StudyRunResult& r, const std::string& shard = "") {
  fs::create_directories(dir);
  writeText(dir / "study.json", studyToJson(st));
  writeText(dir / "members.csv", membersCsv(st, samples, r.results));
  writeText(dir / "envelope.csv", envelopeCsv(st, r.envelope));
  writeText(dir / "envelope-state.csv", envelopeStateCsv(r.envelope));
  writeText(dir / "summary.json", summaryJson(st, samples, r.results, shard));
}

/// A small real study (mixed OK / caution / not OK, test::smallStudy), run once per test binary.
struct RanStudy {
  Study study;
  StudySamples samples;
  StudyRunResult result;
};
const RanStudy& ranStudy() {
  static const RanStudy r = [] {
    RanStudy out;
    out.study = test::smallStudy(20, 3.0);
    out.samples = sampleStudy(out.study);
    StudyRunOptions o;
    o.jobs = 2;
    out.result = runStudy(out.study, o);
    return out;
  }();
  return r;
}

/// pdftotext of the whole file.
QString pdfText(const QString& pdf) {
  return test::poppler("pdftotext", {pdf, "-"});
}
/// Without any white space: pdftotext puts a space between two runs of text only when their gap
/// looks like one ("5 °" right-aligned may come out as "5°"), so long texts and table rows are
/// compared with the spaces taken out of both.
/// Ligatures (the PDF's "ﬁ") are compared as their letters (compatibility normalisation).
QString squeezed(const QString& text) {
  QString out = text.normalized(QString::NormalizationForm_KC);
  out.remove(QRegularExpression("\\s+"));
  return out;
}
/// The PDF's text holds `needle` (both squeezed).
bool has(const QString& pdf_text, const QString& needle) {
  return squeezed(pdf_text).contains(squeezed(needle));
}

/// Lines of `pdfimages -list` after its two header lines: the raster images in the PDF.
int pdfImageCount(const QString& pdf) {
  QProcess p;
  p.start("pdfimages", {"-list", pdf});
  REQUIRE(p.waitForFinished(30000));
  const QStringList lines =
      QString::fromUtf8(p.readAllStandardOutput()).split('\n', Qt::SkipEmptyParts);
  return static_cast<int>(lines.size()) - 2;
}

ReportInputs inputsFor(const Scenario& sc) {
  return test::inputsFor(sc, "test.json");
}

/// A real tuning of the default scenario with a small budget (no long session), run once.
const TuneResult& ranTuning() {
  static const TuneResult r = [] {
    Scenario sc = test::defaultScenario();
    sc.run.duration_s = 6.0;
    TuneOptions o;
    o.box = defaultTuneBox(sc.controller.type);
    o.budget = 6;
    o.long_session_s = 0.0;
    o.variation_members = 2;
    o.jobs = 2;
    return tuneController(sc, o);
  }();
  return r;
}

/// Answers the next message box: keeps its text in the returned string and clicks its first
/// button with the mouse (the box is modal: the test's key press returns once it is gone).
std::shared_ptr<QString> answerMessageBox() {
  auto text = std::make_shared<QString>();
  auto* poll = new QTimer;
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, poll, [poll, text] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || !box->isVisible()) return;
    poll->stop();
    poll->deleteLater();
    *text = box->text();
    if (QAbstractButton* ok = box->buttons().value(0)) QTest::mouseClick(ok, Qt::LeftButton);
  });
  poll->start();
  return text;
}

void runToEnd(MainWindow& w) {
  w.setSpeedFactor(0.0);
  w.startRun();
  REQUIRE(waitUntil([&] { return test::runEnded(w); }, 60000));
  w.processFrame();
}

}  // namespace

TEST_CASE("a study folder reads back as the study that ran; other folders are refused",
          "[report_sections]") {
  const RanStudy& r = ranStudy();
  QTemporaryDir tmp;
  const fs::path dir = fs::path(tmp.path().toStdString()) / "study";
  writeStudyFolder(dir, r.study, r.samples, r.result);

  Problems problems;
  const auto loaded = loadReportStudy(dir.string(), problems);
  INFO((problems.empty() ? std::string() : problems.front().str()));
  REQUIRE(loaded);
  CHECK(loaded->study.members == 20);
  CHECK(loaded->result.runs_done == 20);
  for (std::size_t i = 0; i < r.result.results.size(); ++i) {
    CHECK(loaded->result.results[i].level == r.result.results[i].level);
    CHECK(loaded->result.results[i].reasons == r.result.results[i].reasons);
  }
  // The envelope's exact cells: the fan chart draws the same band as the GUI did.
  for (long long b = 0; b < r.study.envelopeBins(); b += 7) {
    CHECK(loaded->result.envelope.at(0, b, 1).quantile(0.95) ==
          r.result.envelope.at(0, b, 1).quantile(0.95));
  }
  CHECK(loaded->words == studyVerdictWords(r.study, r.samples, r.result.results));
  const StudyPassCount c = studyPassCount(*loaded);
  CHECK(c.runs == 20);
  CHECK(c.ok + c.caution + c.not_ok == 20);
  CHECK(c.ok > 0);
  CHECK(c.not_ok > 0);  // smallStudy mixes the three levels

  SECTION("not a folder") {
    problems.clear();
    CHECK_FALSE(loadReportStudy((dir / "nope").string(), problems));
    REQUIRE(problems.size() == 1);
    CHECK_THAT(problems[0].str(), Catch::Contains("is not a folder"));
  }
  SECTION("no summary.json: not a finished study") {
    fs::remove(dir / "summary.json");
    problems.clear();
    CHECK_FALSE(loadReportStudy(dir.string(), problems));
    REQUIRE(problems.size() == 1);
    CHECK_THAT(problems[0].str(), Catch::Contains("summary.json: is missing"));
  }
  SECTION("one shard of a study that was not merged") {
    writeText(dir / "summary.json", summaryJson(r.study, r.samples, r.result.results, "1/2"));
    problems.clear();
    CHECK_FALSE(loadReportStudy(dir.string(), problems));
    REQUIRE(problems.size() == 1);
    CHECK_THAT(problems[0].str(), Catch::Contains("shard 1/2") && Catch::Contains("study-merge"));
  }
  SECTION("runs missing from members.csv") {
    std::vector<MemberResult> some = r.result.results;
    some[3].run = -1;
    writeText(dir / "members.csv", membersCsv(r.study, r.samples, some));
    problems.clear();
    CHECK_FALSE(loadReportStudy(dir.string(), problems));
    REQUIRE(problems.size() == 1);
    CHECK_THAT(problems[0].str(), Catch::Contains("holds 19 of the study's 20 runs"));
  }
  SECTION("a damaged members.csv") {
    writeText(dir / "members.csv", "run,nonsense\n");
    problems.clear();
    CHECK_FALSE(loadReportStudy(dir.string(), problems));
    REQUIRE_FALSE(problems.empty());
    CHECK_THAT(problems[0].str(), Catch::Contains("members.csv"));
  }
}

TEST_CASE("the rehearsal section prints the pass rate, the verdict words and the worst member",
          "[report_sections]") {
  const RanStudy& r = ranStudy();
  QTemporaryDir tmp;
  const fs::path dir = fs::path(tmp.path().toStdString()) / "study";
  writeStudyFolder(dir, r.study, r.samples, r.result);
  Problems problems;
  auto loaded = loadReportStudy(dir.string(), problems);
  REQUIRE(loaded);
  const auto study = std::make_shared<const ReportStudy>(std::move(*loaded));
  ReportInputs in = inputsFor(study->study.base);
  in.extra_sections.push_back(studyReportSection(study));
  const QString pdf = tmp.path() + "/study.pdf";
  QString error;
  REQUIRE(writeReport(in, pdf, &error));
  const QString text = pdfText(pdf);

  const StudyPassCount c = studyPassCount(*study);
  CHECK(has(text, "Rehearsal over likely variations of the patient"));
  CHECK(has(text, "Pass rate " + passRateText(c)));
  CHECK(has(text, (QString::fromStdString(study->words))));
  // The worst member and why: its number and each reason, as members.csv has them.
  const long long w = worstRun(study->result.results);
  REQUIRE(w >= 0);
  const MemberResult& worst = study->result.results[static_cast<std::size_t>(w)];
  CHECK(has(text, QString("member %1 (run %1)").arg(w)));
  for (const QString& reason : QString::fromStdString(worst.reasons).split(" | ")) {
    INFO(reason.toStdString());
    CHECK(has(text, reason));
  }
  CHECK(has(text, (memberValuesText(study->study, study->samples, w))));
  // The fan charts are drawn, as vectors: their titles, axis units and legends are text.
  CHECK(has(text, QString::fromUtf8("Tracking error e = θd − θ")));
  CHECK(has(text, QString::fromUtf8("5–95 % of runs")));
  CHECK(has(text, QString::fromUtf8("nominal run (member 0)")));
  CHECK(has(text, "i [A]"));
  CHECK(pdfImageCount(pdf) == 0);
  // The percentile table, as the Rehearse tab prints it.
  CHECK(has(text, "Metrics over the runs"));
  CHECK(has(text, "RMS error"));
}

TEST_CASE(
    "a tuning report reads back; its section lists every constraint with value, limit "
    "and margin",
    "[report_sections]") {
  const TuneResult& tuned = ranTuning();
  REQUIRE_FALSE(tuned.invalid);
  REQUIRE_FALSE(tuned.constraints.empty());
  QTemporaryDir tmp;
  const std::string file = (tmp.path() + "/tuned.report.json").toStdString();
  Scenario base = test::defaultScenario();
  base.run.duration_s = 6.0;
  writeText(file, tuneReportJson(tuned, base, "tuned.json"));

  Problems problems;
  auto loaded = loadReportTuning(file, problems);
  INFO((problems.empty() ? std::string() : problems.front().str()));
  REQUIRE(loaded);
  REQUIRE(loaded->report.result.constraints.size() == tuned.constraints.size());
  const auto tuning = std::make_shared<const ReportTuning>(std::move(*loaded));
  Scenario after = base;
  after.controller = tuned.after;
  ReportInputs in = inputsFor(after);
  in.extra_sections.push_back(tuningReportSection(tuning));
  const QString pdf = tmp.path() + "/tuning.pdf";
  QString error;
  REQUIRE(writeReport(in, pdf, &error));
  const QString text = pdfText(pdf);
  CHECK(has(text, "Tuning of the controller: before and after"));
  CHECK(has(text, prettyMessage(QString::fromStdString(tuned.message))));  // ° and →
  CHECK(has(text, "Gains before and after"));
  for (const TuneConstraint& c : tuned.constraints) {
    INFO(c.name);
    CHECK(has(text, (QString::fromStdString(c.name))));
    // The row: value, limit, margin side by side (pdftotext reads a table row left to right).
    QString row = constraintValueText(c.value, c.unit) + " " + constraintValueText(c.limit, c.unit);
    if (c.limit != 0.0) row += " " + marginText(c.margin);
    CHECK(has(text, row));
  }
  CHECK(has(text, QString("%1 simulation runs for %2 candidate gain sets")
                      .arg(tuned.runs)
                      .arg(tuned.candidates)));

  SECTION("refused: not a file, not a tuning report") {
    problems.clear();
    CHECK_FALSE(loadReportTuning(file + ".missing", problems));
    REQUIRE(problems.size() == 1);
    CHECK_THAT(problems[0].str(), Catch::Contains("is not a file"));
    const std::string other = (tmp.path() + "/session.json").toStdString();
    writeText(other, sessionToJson(base));
    problems.clear();
    CHECK_FALSE(loadReportTuning(other, problems));
    CHECK_FALSE(problems.empty());
  }
}

TEST_CASE("with --language de the report is German: headings, tables, its numbers with a comma",
          "[report_sections]") {
  const RanStudy& r = ranStudy();
  QTemporaryDir tmp;
  const fs::path dir = fs::path(tmp.path().toStdString()) / "study";
  writeStudyFolder(dir, r.study, r.samples, r.result);
  const std::string tune_file = (tmp.path() + "/tuned.report.json").toStdString();
  Scenario base = test::defaultScenario();
  base.run.duration_s = 6.0;
  writeText(tune_file, tuneReportJson(ranTuning(), base, "tuned.json"));
  bool written = false;
  const QString pdf = tmp.path() + "/de.pdf";
  QString error;
  {
    const test::LanguageScope german("de");  // English again at the scope's end, also on failure
    Problems problems;
    auto study = loadReportStudy(dir.string(), problems);
    auto tuning = loadReportTuning(tune_file, problems);
    REQUIRE(study);
    REQUIRE(tuning);
    ReportInputs in = inputsFor(base);
    in.extra_sections.push_back(
        studyReportSection(std::make_shared<const ReportStudy>(std::move(*study))));
    in.extra_sections.push_back(
        tuningReportSection(std::make_shared<const ReportTuning>(std::move(*tuning))));
    written = writeReport(in, pdf, &error);
  }
  REQUIRE(written);
  if (const QByteArray keep = qgetenv("KJOSIM_KEEP_REPORT_DE"); !keep.isEmpty())
    QFile::copy(pdf, QString::fromLocal8Bit(keep));  // to look at its pages
  const QString text = pdfText(pdf);
  for (const char* heading :
       {"KJO Sim — Bericht über einen simulierten Lauf", "Bewertung", "Patient und Orthese",
        "Abgeleitete Strecke", "Übung", "Regler", "Diagramme über den ganzen Lauf",
        "Stellungen in den entscheidenden Momenten", "Kennzahlen", "Was sie misst",
        "Probelauf über wahrscheinliche Varianten des Patienten", "Schlechteste Variante und warum",
        "Fächerdiagramme", "Abstimmung des Reglers: vorher und nachher",
        "Verstärkungen vorher und nachher", "Anhang: die Sitzungsdatei", "Seite 1 von"}) {
    INFO(heading);
    CHECK(has(text, QString::fromUtf8(heading)));
  }
  CHECK(has(text, "Simulierte Zeit 6,000 s"));  // the metrics table, in the German format
  CHECK_FALSE(has(text, "Patient and orthosis"));
  CHECK_FALSE(has(text, "Gains before and after"));
}

TEST_CASE("File > Export report… (Ctrl+Shift+E) writes the run's report to the typed name",
          "[report_sections]") {
  test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.setDuration_s(3.0);
  runToEnd(w);
  const QString pdf = s.dir.path() + "/typed.pdf";
  QString offered;
  answerFileDialog(pdf, &offered);
  QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);
  REQUIRE(waitUntil([&] { return QFileInfo::exists(pdf); }, 30000));
  CHECK(offered == QString::fromStdString(w.scenario().profile.patient.id) + "-" +
                       QDate::currentDate().toString("yyyy-MM-dd") + ".pdf");
  const QString text = pdfText(pdf);
  CHECK(has(text, QString::fromStdString(w.scenario().profile.patient.id)));
  CHECK(has(text, w.verdictBanner()->chipText().section(' ', 1)));
  CHECK_FALSE(has(text, "Rehearsal over likely variations"));  // none was run
}

TEST_CASE("the button beside the verdict exports the rehearsal too; a stale one is left out",
          "[report_sections]") {
  test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.setDuration_s(2.0);
  runToEnd(w);
  // A small rehearsal through the Rehearse tab: the tab clicked, the members typed, Run clicked.
  auto* tabs = w.findChild<QTabWidget*>("setupTabs");
  REQUIRE(tabs);
  QTabBar* bar = tabs->tabBar();
  int rehearse_tab = 0;
  while (rehearse_tab < bar->count() && bar->tabText(rehearse_tab) != "Rehearse") ++rehearse_tab;
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(rehearse_tab).center());
  auto* panel = w.findChild<RehearsePanel*>();
  REQUIRE(panel);
  REQUIRE(waitUntil([&] { return panel->isVisible(); }, 2000));
  panel->membersBox()->setFocus();
  QTest::keyClick(panel->membersBox(), Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(panel->membersBox(), "12");
  QTest::keyClick(panel->membersBox(), Qt::Key_Tab);
  REQUIRE(panel->membersBox()->value() == 12);
  INFO(panel->planText()->text().toStdString());
  REQUIRE(waitUntil([&] { return panel->runButton()->isEnabled(); }, 5000));
  QTest::mouseClick(panel->runButton(), Qt::LeftButton);
  REQUIRE(waitUntil([&] { return panel->shown() && !panel->runner()->busy(); }, 60000));
  REQUIRE_FALSE(panel->stale());

  QToolButton* button = w.verdictBanner()->reportButton();
  REQUIRE(button);
  REQUIRE(button->isVisible());
  const QString pdf = s.dir.path() + "/rehearsal.pdf";
  answerFileDialog(pdf, nullptr);
  QTest::mouseClick(button, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return QFileInfo::exists(pdf); }, 30000));
  const QString text = pdfText(pdf);
  ReportStudy shown = reportStudyOf(*panel->shown());
  CHECK(has(text, "Rehearsal over likely variations of the patient"));
  CHECK(has(text, "Pass rate " + passRateText(studyPassCount(shown))));
  CHECK(has(text, (panel->verdictText()->text())));

  // An edit of the setup makes the rehearsal stale: the next report leaves it out.
  w.setDuration_s(2.5);
  REQUIRE(waitUntil([&] { return panel->stale(); }, 2000));
  const QString pdf2 = s.dir.path() + "/edited.pdf";
  answerFileDialog(pdf2, nullptr);
  QTest::mouseClick(button, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return QFileInfo::exists(pdf2); }, 30000));
  CHECK_FALSE(has(pdfText(pdf2), "Rehearsal over likely variations"));
}

TEST_CASE("Export report… refuses a run that is still going, and says why a write failed",
          "[report_sections]") {
  test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.setDuration_s(60.0);
  w.setSpeedFactor(1.0);
  w.startRun();
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Running; }, 5000));
  const auto refused = answerMessageBox();
  QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);
  REQUIRE(waitUntil([&] { return !refused->isEmpty(); }, 20000));
  CHECK_THAT(refused->toStdString(), Catch::Contains("still going or paused"));
  // The message box took the focus: the window is active again before the next key press.
  w.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(&w, Qt::Key_Escape);  // the emergency stop ends the run
  REQUIRE(waitUntil([&] { return test::runEnded(w); }, 5000));

  // The disk fills up while the report is written: a message box says so, no file is left.
  setReportWriteHookForTests([](long long* fail_after_bytes) {
    *fail_after_bytes = 100;
    return false;
  });
  const QString pdf = s.dir.path() + "/full.pdf";
  answerFileDialog(pdf, nullptr);
  const auto failed = answerMessageBox();
  QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);
  REQUIRE(waitUntil([&] { return !failed->isEmpty(); }, 30000));
  setReportWriteHookForTests({});
  CHECK_THAT(failed->toStdString(), Catch::Contains("The report was not written"));
  CHECK_FALSE(QFileInfo::exists(pdf));
  CHECK(QDir(s.dir.path()).entryList({"*.pdf*"}, QDir::Files).isEmpty());
}

TEST_CASE("a tuning applied in the Controller tab is in the window's report", "[report_sections]") {
  test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.setDuration_s(4.0);
  // The engineering view shows the Controller tab (the clinical one reaches tuning through a
  // verdict's suggestion).
  w.viewMode()->setView(ChartView::Engineering);
  // Controller tab, "Tune for this patient…", a budget of 10 typed, the long session unticked.
  auto* tabs = w.findChild<QTabWidget*>("setupTabs");
  REQUIRE(tabs);
  QTabBar* bar = tabs->tabBar();
  int index = -1;
  for (int i = 0; i < bar->count(); ++i) {
    if (bar->tabText(i).contains("Controller")) index = i;
  }
  REQUIRE(index >= 0);
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(index).center());
  ControllerPanel* controller = w.controllerPanel();
  REQUIRE(waitUntil([&] { return controller->isVisible(); }, 2000));
  QTest::mouseClick(controller->tuneButton(), Qt::LeftButton);
  auto* panel = controller->findChild<TunePanel*>();
  REQUIRE(panel);
  REQUIRE(waitUntil([&] { return panel->isVisible(); }, 2000));
  panel->budgetBox()->setFocus();
  QTest::keyClick(panel->budgetBox(), Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(panel->budgetBox(), "10");
  QTest::keyClick(panel->budgetBox(), Qt::Key_Tab);
  REQUIRE(panel->budgetBox()->value() == 10);
  QTest::mouseClick(panel->longSessionCheck(), Qt::LeftButton);
  REQUIRE_FALSE(panel->longSessionCheck()->isChecked());
  QTest::mouseClick(panel->startButton(), Qt::LeftButton);
  REQUIRE(waitUntil([&] { return panel->shown() && !panel->runner()->busy(); }, 60000));
  const TuneResult r = panel->shown()->result;
  INFO(r.message);
  REQUIRE(r.passes);  // a 4 s paper sinusoid reaches the target in a few candidates
  REQUIRE(panel->applyButton()->isEnabled());
  QTest::mouseClick(panel->applyButton(), Qt::LeftButton);
  REQUIRE(waitUntil([&] { return panel->applied(); }, 2000));

  const QString pdf = s.dir.path() + "/tuned.pdf";
  answerFileDialog(pdf, nullptr);
  w.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);
  REQUIRE(waitUntil([&] { return QFileInfo::exists(pdf); }, 30000));
  const QString text = pdfText(pdf);
  CHECK(has(text, "Tuning of the controller: before and after"));
  CHECK(has(text, "the tuning applied in this session"));
  CHECK(has(text, prettyMessage(QString::fromStdString(r.message))));  // ° and →
  REQUIRE_FALSE(r.constraints.empty());
  for (const TuneConstraint& c : r.constraints) {
    INFO(c.name);
    CHECK(has(text, QString::fromStdString(c.name)));  // a long name wraps in its cell
    QString row = constraintValueText(c.value, c.unit) + " " + constraintValueText(c.limit, c.unit);
    if (c.limit != 0.0) row += " " + marginText(c.margin);
    CHECK(has(text, row));
  }
}

TEST_CASE("a recorded exercise's samples take a few lines of the report, not pages",
          "[report_sections]") {
  Problems problems;
  const std::string file = qEnvironmentVariable("KJOSIM_PROFILES_DIR").toStdString() +
                           "/trajectories/recorded-swing.json";
  const auto recorded = loadTrajectory(file, problems);
  REQUIRE(recorded);
  REQUIRE(recorded->samples.size() > 1000);
  Scenario sc = test::defaultScenario();
  sc.trajectory = *recorded;
  sc.run.duration_s = 2.0;

  // The appendix's self-contained session: the same JSON, its samples packed side by side.
  const QString whole = QString::fromStdString(sessionToJson(sc));
  const QString packed = packedNumberArrays(whole);
  CHECK(QJsonDocument::fromJson(packed.toUtf8()) == QJsonDocument::fromJson(whole.toUtf8()));
  const auto lines = [](const QString& t) { return t.count('\n') + 1; };
  INFO(lines(whole) << " lines packed into " << lines(packed));
  CHECK(lines(packed) * 8 < lines(whole));
  for (const QString& line : packed.split('\n')) {
    if (line.trimmed().startsWith('[')) CHECK(line.size() <= 110);  // a line of packed samples
  }
  // A string that looks like numbers stays as written.
  const QString text = "{\n  \"name\": \"[1,2]\",\n  \"x\": [\n    1,\n    2\n  ]\n}";
  CHECK(packedNumberArrays(text) == "{\n  \"name\": \"[1,2]\",\n  \"x\": [1, 2]\n}");

  // The report of a session that names the exercise's file: the samples table summarised, the
  // appendix packed; a dozen pages, not sixty.
  QTemporaryDir tmp;
  ReportInputs in = test::inputsFor(sc, "recorded.json");
  in.session_json = QByteArray(R"({"kind": "session", "version": 1, "trajectory": ")") +
                    QByteArray::fromStdString(file) + R"("})";
  const QString pdf = tmp.path() + "/recorded.pdf";
  QString error;
  REQUIRE(writeReport(in, pdf, &error));
  const QString info = test::poppler("pdfinfo", {pdf});
  const QRegularExpressionMatch pages = QRegularExpression("Pages:\\s+(\\d+)").match(info);
  REQUIRE(pages.hasMatch());
  INFO(pages.captured(0).toStdString());
  CHECK(pages.captured(1).toInt() <= 16);
  CHECK(test::pdfWords(pdf).contains("(1201 rows)"));
}
