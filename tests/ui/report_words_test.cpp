// The clinic report says what its charts show and what the verdict used (issue 23 item 7), read
// back with pdftotext as a reader would: the approach shaded on every chart and on the exercise
// preview, which is drawn on the run's time axis; each comparison named with the line it is
// drawn in (a tuned set is solid, so "dashed" may not be said of every comparison); a failed
// tuning's best set is never called tuned; one judged-from time; ° and → as everywhere else; no
// page left nearly empty.
#include <QLineSeries>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/io/io.h"
#include "engine/model/trajectory.h"
#include "report_test_support.h"
#include "ui/report/report.h"
#include "ui/report/report_sections.h"
#include "ui/report/report_tuning.h"
#include "ui/run/chart_table.h"
#include "ui/setup/run_reference.h"
#include "ui/setup/trajectory_preview.h"
#include "ui/tune/tune_panel.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using kjosim::ui::test::defaultScenario;
using kjosim::ui::test::inputsFor;
using kjosim::ui::test::pdfWords;
using kjosim::ui::test::poppler;

namespace {

/// The PDF's text between two headings (the first `from` on, up to the next `to`).
QString between(const QString& words, const QString& from, const QString& to) {
  const int a = words.indexOf(from);
  REQUIRE(a >= 0);
  const int b = words.indexOf(to, a + from.size());
  REQUIRE(b > a);
  return words.mid(a, b - a);
}

/// How far down each page its content reaches, as a share of the page's content height (top
/// margin to the footer band), from the word boxes of `pdftotext -bbox`.
std::vector<double> pageFill(const QString& pdf) {
  const QString html = poppler("pdftotext", {"-bbox", pdf, "-"});
  const double footer_top_mm =
      ReportPainter::kPageHeight_mm - ReportPainter::kMarginBottom_mm;  // the footer below it
  std::vector<double> fill;
  double page_h = 0, lowest = 0;
  const QRegularExpression page_re("<page width=\"([\\d.]+)\" height=\"([\\d.]+)\">");
  const QRegularExpression word_re(
      "<word xMin=\"[\\d.]+\" yMin=\"[\\d.]+\" xMax=\"[\\d.]+\" "
      "yMax=\"([\\d.]+)\">");
  for (const QString& line : html.split('\n')) {
    if (const auto m = page_re.match(line); m.hasMatch()) {
      if (page_h > 0) fill.push_back(lowest);
      page_h = m.captured(2).toDouble();
      lowest = 0;
    } else if (const auto w = word_re.match(line); w.hasMatch() && page_h > 0) {
      const double y_mm = w.captured(1).toDouble() / page_h * ReportPainter::kPageHeight_mm;
      if (y_mm < footer_top_mm) lowest = std::max(lowest, y_mm);
    }
  }
  if (page_h > 0) fill.push_back(lowest);
  for (double& y : fill) {
    y = (y - ReportPainter::kMarginTop_mm) / (footer_top_mm - ReportPainter::kMarginTop_mm);
  }
  return fill;
}

ReportInputs approachInputs() {
  Scenario sc = defaultScenario();
  sc.run.start = StartMode::Approach;
  sc.run.approach_s = 3.0;
  sc.profile.clinical.startup_s = 2.0;  // the profile's start-up: not what is judged
  return inputsFor(sc, "approach.json");
}

/// A tuning that found no set passing every check, as the tuner reports it (ASCII words).
std::shared_ptr<ReportTuning> failedTuning(const Scenario& base) {
  auto t = std::make_shared<ReportTuning>();
  t->source = "the tuning applied in this session";
  TuneResult& r = t->report.result;
  r.before = r.after = base.controller;
  r.after.rho *= 2.0;
  r.box.push_back({"rho", r.before.rho / 4.0, r.before.rho * 4.0, true});
  r.passes = false;
  r.message =
      "No set found that passes every check (20 candidates, 154 runs); the best found fails: "
      "robust: peak current after 0.5 s. Widen the box or raise the budget; RMS error 2.38 deg "
      "-> 0.145 deg.";
  r.switching_note = "Over a 300 s session the error stays under 1.5 deg.";
  for (int i = 0; i < 24; ++i) {
    r.constraints.push_back(
        {"robust: check " + std::to_string(i), "robust", 1.0, 2.0, 0.5, i != 3, "A"});
  }
  r.stopped_because = "budget";
  t->report.controller = "ffoasmc";
  return t;
}

}  // namespace

TEST_CASE("the report shades the approach on its charts and preview and judges from one time",
          "[report]") {
  QTemporaryDir dir;
  const QString pdf = dir.path() + "/approach.pdf";
  QString error;
  REQUIRE(writeReport(approachInputs(), pdf, &error));
  const QString words = pdfWords(pdf);
  // Every chart has the band's word ("approach" at its top left), as in the window.
  const QString charts = between(words, "Charts over the whole run", "Metrics");
  const int bands = static_cast<int>(charts.count(QRegularExpression("\\bapproach\\b")));
  INFO(charts.toStdString());
  CHECK(bands >= static_cast<int>(defaultCharts().size()));
  // The preview is on the run's time axis, the approach shaded and in its legend.
  const QString exercise = between(words, "Exercise", "Controller");
  CHECK(exercise.contains("on the run's time axis"));
  CHECK(exercise.contains(
      QString::fromUtf8("Preview of θd over the run (start-up approach shaded)")));
  // One judged-from time: the verdict's (the end of the approach), also in the limits table.
  CHECK(words.contains("Judged from (end of the approach) 3.000 s"));
  CHECK(words.contains("Start-up (not judged) 3 s (the approach; 2 s with a paper start)"));
  CHECK_FALSE(words.contains("Start-up (not judged) 2 s"));
}

TEST_CASE("the report's preview draws the θd the run follows, on the run's clock", "[report]") {
  // Issue 23 item 6: a waypoint at 2.46 s of the exercise is reached at about 5.5 s of the run;
  // the preview drew the exercise from t = 0 under the shaded approach.
  ReportInputs in = approachInputs();
  in.run = rerunForReport(in.scenario);
  const ReportContent content(in);
  const QLineSeries* theta = nullptr;
  for (QAbstractSeries* s : content.preview().chart()->series()) {
    if (s->name() == QString::fromUtf8("θd")) theta = qobject_cast<const QLineSeries*>(s);
  }
  REQUIRE(theta);
  REQUIRE(theta->count() > 100);
  CHECK(content.preview().exerciseStart_s() == 3.0);
  constexpr double kDegPerRad = 57.29577951308232;
  const std::unique_ptr<Trajectory> run = runReference(in.scenario);
  const std::unique_ptr<Trajectory> exercise = makeTrajectory(in.scenario.trajectory);
  double worst_deg = 0.0, exercise_apart_deg = 0.0;
  for (const QPointF& p : theta->points()) {
    worst_deg = std::max(worst_deg, std::fabs(p.y() - run->sample(p.x()).angle_rad * kDegPerRad));
    exercise_apart_deg = std::max(
        exercise_apart_deg, std::fabs(p.y() - exercise->sample(p.x()).angle_rad * kDegPerRad));
  }
  CHECK(worst_deg < 1e-3);           // the run's reference, point for point (float rounding)
  CHECK(exercise_apart_deg > 10.0);  // which is not the exercise on its own clock
}

TEST_CASE("comparisons are named with the line they are drawn in; a failed tuning is not tuned",
          "[report]") {
  CHECK(tunedRunLabel(TuneResult{}) ==
        "best set found (tuning failed: no set passes every check)");  // passes = false
  TuneResult passed;
  passed.passes = true;
  CHECK(tunedRunLabel(passed) == kTunedLabel);
  passed.cancelled = true;
  CHECK(tunedRunLabel(passed) == "best set so far (tuning cancelled)");

  ReportInputs in = approachInputs();
  ComparisonInput tuned, failed, itsmc;
  tuned.label = kTunedLabel;
  tuned.scenario = in.scenario;
  failed.label = tunedRunLabel(TuneResult{});
  failed.scenario = in.scenario;
  failed.scenario.controller.rho *= 3.0;
  itsmc.scenario = in.scenario;
  itsmc.scenario.controller.type = ControllerType::Itsmc;
  in.comparisons = {tuned, failed, itsmc};
  in.extra_sections.push_back(tuningReportSection(failedTuning(in.scenario), in.scenario));
  QTemporaryDir dir;
  const QString pdf = dir.path() + "/compare.pdf";
  QString error;
  REQUIRE(writeReport(in, pdf, &error));
  const QString words = pdfWords(pdf);
  // Each line in the words of its look on the charts: the tuned set is solid, not dashed.
  CHECK(words.contains(QString::fromUtf8("Comparison 1 tuned — bluish green, solid line")));
  CHECK(words.contains(QString::fromUtf8(
      "Comparison 2 best set found (tuning failed: no set passes every check) — bluish green, "
      "dashed line")));
  CHECK(words.contains(QString::fromUtf8("ITSMC, pseudo-sign — reddish purple, dashed line")));
  CHECK_FALSE(words.contains("comparison runs dashed"));
  CHECK_FALSE(words.contains("drawn dashed"));
  // The failed tuning says so, and its best set is not called the tuned set.
  const QString tuning = between(words, "Tuning of the controller", "Appendix: the session file");
  CHECK(tuning.contains("The tuning failed: no set passes every check."));
  CHECK(tuning.contains("Best set found"));
  CHECK(tuning.contains("Constraints of the best set found (the tuning failed)"));
  CHECK_FALSE(tuning.contains("tuned set"));
  // Degrees and arrows as everywhere else in the report.
  CHECK(tuning.contains(QString::fromUtf8("2.38° → 0.145°")));
  CHECK(tuning.contains(QString::fromUtf8("under 1.5°")));
  const QString body = words.left(words.indexOf("Appendix: the session file"));
  CHECK_FALSE(body.contains(QRegularExpression("\\d deg\\b")));
  CHECK_FALSE(body.contains(" -> "));
}

TEST_CASE("no page of the report is left nearly empty", "[report]") {
  // Sections of several lengths (a tuning with 0 to 40 constraints) end anywhere on a page;
  // the next section may not start on a fresh page and leave the rest of this one blank.
  for (int constraints : {-1, 0, 10, 20, 30, 40}) {
    ReportInputs in = approachInputs();
    if (constraints >= 0) {
      auto tuning = failedTuning(in.scenario);
      tuning->report.result.constraints.resize(static_cast<std::size_t>(constraints));
      in.extra_sections.push_back(tuningReportSection(tuning, in.scenario));
    }
    QTemporaryDir dir;
    const QString pdf = dir.path() + "/pages.pdf";
    QString error;
    REQUIRE(writeReport(in, pdf, &error));
    const std::vector<double> fill = pageFill(pdf);
    REQUIRE(fill.size() >= 6);
    for (std::size_t p = 0; p + 1 < fill.size(); ++p) {
      INFO("constraints " << constraints << ": page " << p + 1 << " of " << fill.size()
                          << " filled to " << fill[p]);
      CHECK(fill[p] >= 0.5);
    }
  }
}
