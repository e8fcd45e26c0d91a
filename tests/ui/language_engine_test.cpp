// The engine's texts that are kept as strings, in German (docs/gui.md, "Languages"): the tuner's
// message, switching note, constraint names and run summaries (the Tune page's tables and the
// report's tuning section, read back from the report file), the Ts bound's note (the Controller
// tab), the device and study presets' names and descriptions (the Device choice, the Rehearse
// tab), the identification's refusals and left-out names (the identify dialog), and why a rehearsal
// leaves a field out (the Rehearse tab's plan). Each text is found again in the engine's templates
// (phraseFromText) with every word of it in a template, so nothing of it stays English.
#include <QComboBox>
#include <QLabel>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTemporaryDir>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <functional>
#include <string>

#include "engine/identify/identify.h"
#include "engine/io/io.h"
#include "engine/model/protocol.h"
#include "engine/model/trajectory.h"
#include "engine/run/device_presets.h"
#include "engine/run/simulator.h"
#include "engine/study/study_presets.h"
#include "engine/tune/tune.h"
#include "engine/tune/tune_io.h"
#include "report_test_support.h"
#include "ui/identify/identify_results.h"
#include "ui/rehearse/rehearse_fields.h"
#include "ui/report/report_tuning.h"
#include "ui/setup/controller_panel.h"
#include "ui/tune/tune_tables.h"
#include "ui/tune/tune_text.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/phrase_text.h"
#include "ui/widgets/problem_words.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {

/// A small real tuning with every stage (nominal, robust, variations) and a long session, run
/// once: its message, switching note and constraint names are the tuner's own words.
const TuneResult& smallTuning() {
  static const TuneResult r = [] {
    Scenario sc = test::defaultScenario();
    sc.run.duration_s = 4.0;
    TuneOptions o;
    o.box = defaultTuneBox(sc.controller.type);
    o.budget = 4;
    o.long_session_s = 6.0;
    o.variation_members = 2;
    o.jobs = 2;
    return tuneController(sc, o);
  }();
  return r;
}

/// The texts of a tuning that the window and the report show.
std::vector<std::string> tuningTexts(const TuneResult& r) {
  std::vector<std::string> texts = {r.message, r.switching_note, r.before_figures.verdict_summary,
                                    r.after_figures.verdict_summary};
  for (const TuneConstraint& c : r.constraints) texts.push_back(c.name);
  return texts;
}

/// Every word of the phrase is in one of its templates: a text argument is a name (a switching
/// function, a signal), never a sentence no template fits.
bool wholeInTemplates(const Phrase& p) {
  for (const PhraseArg& a : p.args) {
    if (a.kind == PhraseArg::Kind::Text && a.text.find(' ') != std::string::npos) return false;
    if (a.kind == PhraseArg::Kind::Nested && !wholeInTemplates(*a.nested)) return false;
  }
  return true;
}

bool has(const QString& text, const QString& part) {
  return text.contains(part.simplified());
}

}  // namespace

TEST_CASE("the tuner's words are found again in its templates, every word of them", "[language]") {
  const TuneResult& r = smallTuning();
  REQUIRE_FALSE(r.invalid);
  REQUIRE_FALSE(r.switching_note.empty());
  REQUIRE(r.constraints.size() > 5);
  for (const std::string& text : tuningTexts(r)) {
    INFO(text);
    const auto p = phraseFromText(text, allEngineTemplates());
    REQUIRE(p);
    CHECK(p->english() == text);
    CHECK(wholeInTemplates(*p));
  }
  // In English the window shows the engine's words as it wrote them.
  const test::LanguageScope english("en");
  for (const std::string& text : tuningTexts(r)) CHECK(tuneText(text).toStdString() == text);
}

TEST_CASE("in German the Tune page's tables speak German with the decimal comma", "[language]") {
  const TuneResult& r = smallTuning();
  const test::LanguageScope german("de");
  for (const std::string& text : tuningTexts(r)) {
    INFO(text);
    CHECK(tuneText(text).toStdString() != text);
  }
  CHECK(tuneText(r.message).contains(QRegularExpression("\\d,\\d")));
  QTableWidget checks;
  fillConstraintTable(&checks, r);
  REQUIRE(checks.rowCount() == static_cast<int>(r.constraints.size()));
  // "robust: peak current after 0.5 s (worst: mass +20 %)" in German words.
  bool robust_current = false;
  for (int row = 0; row < checks.rowCount(); ++row) {
    const QString name = checks.item(row, 0)->text();
    INFO(name.toStdString());
    CHECK_FALSE(name.contains("worst"));
    CHECK_FALSE(name.contains("after"));
    robust_current =
        robust_current || name.startsWith(QString::fromUtf8("robust: Spitzenstrom nach 0,5 s"));
  }
  CHECK(robust_current);
  Scenario base = test::defaultScenario();
  base.run.duration_s = 4.0;
  QTableWidget figures;
  fillFiguresTable(&figures, base, TuneOptions{}, r);
  const QString summary = figures.item(4, 1)->toolTip();
  INFO(summary.toStdString());
  CHECK_FALSE(summary.isEmpty());
  CHECK(summary.toStdString() != r.before_figures.verdict_summary);
  CHECK_FALSE(summary.contains("limit"));
  // The numbers of the tables: "0,5 s", the value column in the locale's format.
  CHECK(figures.item(2, 0)->text().contains("0,5"));
  CHECK_FALSE(figures.item(0, 2)->text().contains('.'));
}

TEST_CASE("in German the report's tuning section, read back from its file, is German",
          "[language]") {
  const TuneResult& r = smallTuning();
  QTemporaryDir tmp;
  const std::string file = (tmp.path() + "/tuned.report.json").toStdString();
  Scenario base = test::defaultScenario();
  base.run.duration_s = 4.0;
  {
    std::ofstream out(file);
    out << tuneReportJson(r, base, "tuned.json");
  }
  const test::LanguageScope german("de");
  Problems problems;
  auto loaded = loadReportTuning(file, problems);
  REQUIRE(loaded);
  Scenario after = base;
  after.controller = r.after;
  ReportInputs in = test::inputsFor(after, "test.json");
  in.extra_sections.push_back(
      tuningReportSection(std::make_shared<const ReportTuning>(std::move(*loaded))));
  const QString pdf = tmp.path() + "/tuning.pdf";
  QString error;
  REQUIRE(writeReport(in, pdf, &error));
  const QString text = test::pdfWords(pdf);
  CHECK(has(text, prettyMessage(tuneText(r.message))));
  CHECK_FALSE(has(text, prettyMessage(QString::fromStdString(r.message))));
  CHECK(has(text, prettyMessage(tuneText(r.switching_note))));
  for (const TuneConstraint& c : r.constraints) {
    INFO(c.name);
    CHECK(has(text, prettyMessage(tuneText(c.name))));
  }
  CHECK_FALSE(text.contains("(worst:"));
  CHECK(has(text, fieldText("Typical uncertainty of a table-based profile")));
}

TEST_CASE("in German the Ts bound's note says why it does not apply in German", "[language]") {
  Scenario pd = test::defaultScenario();
  pd.controller.type = ControllerType::Pd;
  // On the reference from its first point (the paper's sinusoid: 45°, 30·2π·0.16 °/s), within
  // the widest reaching tolerance: the run starts on the surface.
  Scenario on_surface = test::defaultScenario();
  on_surface.run.theta0_deg = 45.0;
  on_surface.run.omega0_deg_s = 30.0 * 2.0 * 3.14159265358979 * 0.16;
  on_surface.run.reach_tolerance = 10.0;
  Scenario fine = test::defaultScenario();
  Scenario invalid = test::defaultScenario();
  invalid.profile.patient.body_mass_kg = 1.0;
  for (const Scenario* sc : {&pd, &on_surface, &fine, &invalid}) {
    const ReachingTimeBound b = reachingTimeBound(*sc);
    INFO(b.note);
    const auto p = phraseFromText(b.note, allEngineTemplates());
    REQUIRE(p);
    // Every word in a template, but the scenario's problem (a field's key and rule) quoted.
    if (sc != &invalid) CHECK(wholeInTemplates(*p));
    const test::LanguageScope german("de");
    CHECK(tuneText(b.note).toStdString() != b.note);
    ControllerPanel panel;
    panel.setTsBound(b);
    const QString shown = panel.tsBoundText();
    INFO(shown.toStdString());
    CHECK_FALSE(shown.contains("Lemma 1 holds"));
    CHECK_FALSE(shown.contains("the run starts"));
    CHECK_FALSE(shown.contains("cannot run"));
    CHECK_FALSE(shown.contains(" at t = "));
  }
}

TEST_CASE("in German the device and study presets are named and described in German",
          "[language]") {
  const test::LanguageScope german("de");
  for (const DevicePreset& p : devicePresets()) {
    INFO(std::string(p.label));
    CHECK(fieldText(p.label).toStdString() != p.label);
    CHECK(fieldText(p.description).toStdString() != p.description);
  }
  for (const StudyPreset& p : studyPresets()) {
    INFO(std::string(p.label));
    CHECK(fieldText(p.label).toStdString() != p.label);
    CHECK(fieldText(p.description).toStdString() != p.description);
  }
  test::ShownWindow shown(QSize(1280, 800));
  auto* device = shown.window.findChild<QComboBox*>("devicePreset");
  REQUIRE(device);
  CHECK(device->findText(fieldText("Typical device")) >= 0);
  CHECK(device->findText("Typical device") < 0);
  CHECK(device->toolTip().contains(fieldText(devicePresets().back().description)));
}

TEST_CASE("in German the report names the fields of a recorded exercise's file in German",
          "[language]") {
  Problems problems;
  const auto recorded = loadTrajectory(qEnvironmentVariable("KJOSIM_PROFILES_DIR").toStdString() +
                                           "/trajectories/recorded-swing.json",
                                       problems);
  REQUIRE(recorded);
  REQUIRE(recorded->type == TrajectoryType::Csv);
  Scenario sc = test::defaultScenario();
  sc.trajectory = *recorded;
  sc.run.duration_s = 2.0;
  const test::LanguageScope german("de");
  QTemporaryDir tmp;
  const QString pdf = tmp.path() + "/recorded.pdf";
  QString error;
  REQUIRE(writeReport(test::inputsFor(sc, "recorded.json"), pdf, &error));
  const QString text = test::pdfWords(pdf);
  CHECK(text.contains(QString::fromUtf8("Aufzeichnungsdatei (CSV) recorded-swing.csv")));
  CHECK(text.contains(QString::fromUtf8("Beschreibung")));
  CHECK_FALSE(text.contains("Csv file"));
  // And the motion file's own fields (the Exercise tab shows them with the same labels).
  for (const char* key : {"motion_file", "column", "clip", "samples", "waypoints"}) {
    INFO(key);
    const QString label = fieldLabel(key, "trajectory.");
    QString fallback = QString(key).replace('_', ' ');
    fallback[0] = fallback[0].toUpper();
    CHECK(label != fallback);
  }
}

TEST_CASE("in German a protocol's problems are German, the field's key kept", "[language]") {
  ProtocolSpec none;
  const FieldProblems empty = checkProtocol(none, test::defaultScenario().profile);
  REQUIRE(empty.size() == 1);
  ProtocolSpec many;
  many.blocks.resize(static_cast<std::size_t>(kMaxProtocolBlocks) + 1);
  const FieldProblems too_many = checkProtocol(many, test::defaultScenario().profile);
  REQUIRE(too_many.size() == 1);
  CHECK(too_many.front().rule == "at most " + std::to_string(kMaxProtocolBlocks) + " blocks");
  const test::LanguageScope german("de");
  CHECK(ruleInWords(QString::fromStdString(empty.front().message())) ==
        QString::fromUtf8("ein Protokoll braucht mindestens einen Block (erhalten: 0)"));
  CHECK(ruleInWords(QString::fromStdString(too_many.front().message())) ==
        QString::fromUtf8("höchstens %1 Blöcke (erhalten: %2)")
            .arg(kMaxProtocolBlocks)
            .arg(kMaxProtocolBlocks + 1));
  // A rule no template fits stays as the engine wrote it.
  CHECK(ruleInWords("is not listed anywhere") == "is not listed anywhere");
}

TEST_CASE("in German a tuning that finds no set says why and what next in German", "[language]") {
  // A limit no set can keep: every candidate breaks the error limit on the nominal patient.
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 3.0;
  sc.profile.clinical.max_error_deg = 0.01;
  TuneOptions o;
  o.box = defaultTuneBox(sc.controller.type);
  o.budget = 3;
  o.mass_percent = 0.0;
  o.friction_percent = 0.0;
  o.dt_factor = 1.0;
  o.variations = "none";
  o.long_session_s = 0.0;
  o.jobs = 2;
  const TuneResult r = tuneController(sc, o);
  INFO(r.message);
  REQUIRE_FALSE(r.passes);
  REQUIRE(r.message.find("Most often (") != std::string::npos);
  const auto p = phraseFromText(r.message, allEngineTemplates());
  REQUIRE(p);
  CHECK(wholeInTemplates(*p));
  const test::LanguageScope german("de");
  const QString de = tuneText(r.message);
  INFO(de.toStdString());
  CHECK(de.startsWith(QString::fromUtf8("Kein Satz gefunden")));
  CHECK(de.contains(QString::fromUtf8("Am häufigsten")));
  CHECK_FALSE(de.contains("check"));
}

namespace {

/// A recording of `seconds` at 1 kHz whose angle follows `theta_deg(t)`; the current a little
/// noise around 0.9 A (a fit of it is refused before the current matters).
Recording recordingOf(double seconds, const std::function<double(double)>& theta_deg) {
  Recording rec;
  for (int k = 0; 1e-3 * k <= seconds; ++k) {
    const double t = 1e-3 * k;
    rec.t_s.push_back(t);
    rec.theta_rad.push_back(theta_deg(t) / 57.29577951308232);
    rec.current_A.push_back(0.9 + 1e-3 * (k % 7));
  }
  return rec;
}

}  // namespace

TEST_CASE("in German an identification's refusal says what the recording lacks in German",
          "[language]") {
  const IdentifyOptions o = identifyOptionsFor(test::defaultScenario().profile);
  // Too slow, one way: too few samples are left; a gap in the time: not sampled uniformly; a
  // quick swing in flexion only: the four parameters cannot be separated.
  Recording gap = recordingOf(5.0, [](double t) { return 40.0 + 20.0 * std::sin(t); });
  for (std::size_t k = 2000; k < gap.t_s.size(); ++k) gap.t_s[k] += 0.5;
  const std::vector<std::pair<Recording, const char*>> cases = {
      {recordingOf(20.0, [](double t) { return 30.0 + 0.5 * t; }), "nur "},
      {gap, "die Aufzeichnung ist nicht gleichmäßig abgetastet"},
      {recordingOf(8.0, [](double t) { return 20.0 + 10.0 * t + 5.0 / 6.0 * std::sin(6.0 * t); }),
       "die Aufzeichnung kann die vier Parameter nicht trennen"},
  };
  for (const auto& [rec, german_start] : cases) {
    const IdentifyOutcome out = identifyPlant(rec, o);
    REQUIRE_FALSE(out.fit);
    INFO(out.refusal);
    const auto p = phraseFromText(out.refusal, identifyTemplates());
    REQUIRE(p);
    CHECK(p->english() == out.refusal);
    CHECK(wholeInTemplates(*p));
    {
      const test::LanguageScope english("en");
      CHECK(identifyText(out.refusal).toStdString() == out.refusal);
    }
    const test::LanguageScope german("de");
    const QString de = identifyText(out.refusal);
    INFO(de.toStdString());
    CHECK(de.startsWith(QString::fromUtf8(german_start)));
    for (const char* english : {"record", "samples", "the ", "left out", "too slow"})
      CHECK_FALSE(de.contains(english));
  }
}

TEST_CASE("in German a fit's figures name the samples left out in German", "[language]") {
  PlantFit fit;
  fit.samples_total = 20001;
  fit.samples_used = 15000;
  fit.left_out[static_cast<std::size_t>(LeftOut::Startup)] = 1000;
  fit.left_out[static_cast<std::size_t>(LeftOut::Slow)] = 4001;
  const test::LanguageScope german("de");
  const QString figures = fitFiguresText(fit);
  INFO(figures.toStdString());
  CHECK(figures.contains(QString::fromUtf8("1000 Anlaufphase")));
  CHECK(figures.contains(QString::fromUtf8("4001 zu langsam (Haftreibung)")));
  CHECK_FALSE(figures.contains("start-up"));
}

TEST_CASE("in German a rehearsal says why it leaves a field out in German", "[language]") {
  // The table-based preset on the default profile: the fields the profile derives are left out;
  // the day-to-day preset's spasm seeds on a profile without spasms are refused.
  StudyRequest request;
  request.base = test::defaultScenario();
  request.variations = findStudyPreset("table-uncertainty")->variations;
  request.spasm_seeds = true;
  const PreparedStudy s = prepareStudy(request);
  REQUIRE_FALSE(s.skipped.empty());
  REQUIRE_FALSE(s.spasm_seeds_skipped.empty());
  std::vector<std::pair<std::string, std::string>> reasons;  // why, field
  for (const SkippedVariation& k : s.skipped) reasons.emplace_back(k.why, k.variation.field);
  reasons.emplace_back(s.spasm_seeds_skipped, "");
  for (const auto& [why, field] : reasons) {
    INFO(why);
    const auto p = phraseFromText(why, studyTemplates());
    REQUIRE(p);
    CHECK(p->english() == why);
    {
      const test::LanguageScope english("en");
      const QString en = skipReasonWords(why, field);
      CHECK((field.empty() || !en.contains(QString::fromStdString(field))));  // "it"
    }
    const test::LanguageScope german("de");
    const QString de = skipReasonWords(why, field);
    INFO(de.toStdString());
    for (const char* english : {"the base profile", "give a range", "needs the", "acts only"})
      CHECK_FALSE(de.contains(english));
    if (!field.empty()) CHECK_FALSE(de.contains(QString::fromStdString(field)));
  }
}
