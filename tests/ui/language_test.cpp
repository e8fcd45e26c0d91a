// The language (docs/gui.md, "Languages"): the choice between --language, the setting and the
// system locale; numbers typed and shown in the language's format while the session file stays
// "C" (a German user types "1,5" into a gain: 1.5 in the scenario and in the file); every field
// label and help text of the forms has its entry for translation; the run's chart table is built
// in the language installed; every template of the engine's phrases (verdict, suggestions,
// places, aborts) is listed, English reads as the engine wrote it and German has its own words and
// the decimal comma.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QRegularExpression>
#include <QTest>
#include <iostream>
#include <set>
#include <string>

#include "engine/control/control_law.h"
#include "engine/identify/identify.h"
#include "engine/model/profile.h"
#include "engine/model/protocol.h"
#include "engine/model/trajectory.h"
#include "engine/model/verdict.h"
#include "engine/paper/paper.h"
#include "engine/run/device_presets.h"
#include "engine/run/simulator.h"
#include "engine/run/suggestions.h"
#include "engine/study/study_presets.h"

#include "ui/run/chart_table.h"
#include "ui/run/metrics_panel.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/tune/tune_text.h"
#include "ui/widgets/field_texts.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/language.h"
#include "ui/widgets/phrase_text.h"
#include "ui/widgets/table_texts.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

TEST_CASE("--language, then the setting, then the system locale choose the language",
          "[language]") {
  CHECK(chooseLanguage("de", "en") == "de");
  CHECK(chooseLanguage("", "de") == "de");
  CHECK(chooseLanguage("", "") == systemLanguage());
  CHECK(chooseLanguage("", "xx") == systemLanguage());      // a setting no longer there
  CHECK(chooseLanguage("", "pseudo") == systemLanguage());  // development only: --language
  CHECK(chooseLanguage("xx", "de") == "xx");  // refused by installLanguage, named by main()
  CHECK_FALSE(installLanguage("xx"));
  CHECK(languageCodes() == "en, de, pseudo");
  for (const LanguageInfo& l : languages()) {
    INFO(l.code.toStdString());
    CHECK(QFile::exists(":/i18n/kjosim_" + l.code + ".qm"));
  }
}

TEST_CASE("in German a gain typed as 1,5 is 1.5, shown as 1,5 and saved as 1.5", "[language]") {
  const LanguageScope german("de");
  CHECK(QLocale().decimalPoint() == ",");
  ShownWindow shown(QSize(1280, 800));
  MainWindow& w = shown.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.activateWindow();
  w.showTab("controller");
  auto* rho = qobject_cast<QLineEdit*>(w.controllerPanel()->controllerForm()->editor("rho"));
  REQUIRE(rho);
  REQUIRE(w.scenario().controller.rho != 1.5);
  rho->setFocus(Qt::MouseFocusReason);
  QTest::keyClick(rho, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(rho, "1,5");
  QTest::keyClick(rho, Qt::Key_Return);
  QCoreApplication::processEvents();
  CHECK(w.scenario().controller.rho == 1.5);

  const QString file = shown.dir.path() + "/german.json";
  QString error;
  REQUIRE(w.saveSessionFile(file, &error));
  QFile f(file);
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QByteArray bytes = f.readAll();
  const QJsonObject controller = QJsonDocument::fromJson(bytes).object()["controller"].toObject();
  CHECK(controller["rho"].toDouble() == 1.5);
  CHECK(bytes.contains("\"rho\": 1.5"));

  // Read back, the form writes the number in German again.
  ShownWindow again(QSize(1280, 800));
  REQUIRE(again.window.loadSessionFile(file, &error));
  auto* shown_rho =
      qobject_cast<QLineEdit*>(again.window.controllerPanel()->controllerForm()->editor("rho"));
  REQUIRE(shown_rho);
  CHECK(shown_rho->text() == "1,5");
}

TEST_CASE("a class's texts are found by its name with or without the namespace", "[language]") {
  // lupdate files tr() of kjosim::ui::X under "X"; Qt asks for "kjosim::ui::X".
  const LanguageScope german("de");
  CHECK(QCoreApplication::translate("kjosim::ui::ReportPainter", "page %1 of %2") ==
        "Seite %1 von %2");
  CHECK(QCoreApplication::translate("kjosim::ui::WindowChrome", "&View") == "&Ansicht");
}

TEST_CASE("the chart table and the run's words follow the language installed", "[language]") {
  // defaultCharts() keeps one table per language: a table built in English first (by a test, or
  // a static before main() installed the translator) must not give the German window its words.
  {
    const LanguageScope english("en");
    CHECK(defaultCharts().front().lines.front().name == QString::fromUtf8("stops 0°, 120°"));
  }
  const LanguageScope german("de");
  CHECK(defaultCharts().front().lines.front().name == QString::fromUtf8("Anschläge 0°, 120°"));
  const QList<MetricRow> rows = metricRows(RunMetrics{});
  REQUIRE_FALSE(rows.isEmpty());
  CHECK(rows.front().help.startsWith("Quadratisches Mittel"));
  CHECK(rows.front().plain == QString::fromUtf8("Typischer Nachführfehler"));
}

TEST_CASE("plurals follow the count in English and in German", "[language]") {
  const char* text = "%n candidate(s) · %1 runs · %2";
  {
    const LanguageScope english("en");  // the source's own plural forms (i18n/kjosim_en.ts)
    CHECK(QCoreApplication::translate("TunePanel", text, nullptr, 1) ==
          "1 candidate · %1 runs · %2");
    CHECK(QCoreApplication::translate("TunePanel", text, nullptr, 3) ==
          "3 candidates · %1 runs · %2");
  }
  const LanguageScope german("de");
  CHECK(QCoreApplication::translate("TunePanel", text, nullptr, 1) == "1 Kandidat · %1 Läufe · %2");
  CHECK(QCoreApplication::translate("TunePanel", text, nullptr, 3) ==
        "3 Kandidaten · %1 Läufe · %2");
}

namespace {

/// Every help text of a visitFields walk (fields and sections).
class HelpTexts final : public FieldVisitor {
 public:
  std::set<std::string> texts;
  void number(const NumberSpec& s, double&) override { add(s.help); }
  void optionalNumber(const NumberSpec& s, std::optional<double>&) override { add(s.help); }
  void integer(const IntegerSpec& s, long long&) override { add(s.help); }
  void flag(const FlagSpec& s, bool&) override { add(s.help); }
  void text(const TextSpec& s, std::string&) override { add(s.help); }
  void choice(const ChoiceSpec& s, std::string&) override { add(s.help); }
  void table(const TableSpec& s, std::vector<std::vector<double>>&) override { add(s.help); }
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view, std::string_view help) override {
    add(help);
    return true;
  }
  void endObject() override {}
  void add(std::string_view text) {
    if (!text.empty()) texts.emplace(text);
  }
};

/// The text as a C++ string literal (what field_texts.cpp lists).
std::string literal(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

TEST_CASE("every help text and law label the forms show is listed for translation", "[language]") {
  HelpTexts walk;
  Profile profile;
  TrajectorySpec trajectory;
  ControllerParams controller;
  RunSettings run;
  visitFields(walk, profile);
  visitFields(walk, trajectory);
  visitFields(walk, controller);
  visitFields(walk, run);
  ProtocolBlock block;  // the Protocol tab's block fields
  visitFields(walk, block);
  for (const ControlLawInfo& law : controlLaws()) {
    walk.add(law.choice_label);
    walk.add(law.label);  // in the run's label ("PD + gravity comp.") and the report
    walk.add(law.description);
    for (const auto& [field, label] : law.field_labels) walk.add(label);
  }
  std::set<std::string> listed;
  for (const char* t : fieldTextsForTranslation()) listed.emplace(t);
  std::string missing;
  for (const std::string& t : walk.texts) {
    if (!listed.count(t))
      missing += "      QT_TRANSLATE_NOOP(\"kjosim::field\", " + literal(t) + "),\n";
  }
  // On stderr whole (Catch would wrap the lines), ready to paste into the list.
  if (!missing.empty()) std::cerr << "add to ui/widgets/field_texts.cpp:\n" << missing;
  CHECK(missing.empty());
  // And the list is what the forms show in German: a text with its translation.
  const LanguageScope german("de");
  CHECK(fieldText("Body mass") != "Body mass");
}

TEST_CASE("every device and study preset's name and description is listed for translation",
          "[language]") {
  std::set<std::string> shown;
  for (const DevicePreset& p : devicePresets()) {
    shown.emplace(p.label);
    shown.emplace(p.description);
  }
  for (const StudyPreset& p : studyPresets()) {
    shown.emplace(p.label);
    shown.emplace(p.description);
  }
  std::set<std::string> listed;
  for (const char* t : tableTextsForTranslation()) listed.emplace(t);
  std::string missing;
  for (const std::string& t : shown) {
    if (!listed.count(t))
      missing += "      QT_TRANSLATE_NOOP(\"kjosim::field\", " + literal(t) + "),\n";
  }
  if (!missing.empty()) std::cerr << "add to ui/widgets/table_texts.cpp:\n" << missing;
  CHECK(missing.empty());
  for (const std::string& t : listed) {
    INFO(t);
    CHECK(shown.count(t) == 1);  // a stale entry keeps a stale German
  }
}

namespace {

/// A judged run with every kind of piece: the default scenario's verdict (its chattering burst),
/// an emergency stop, and a run against the flexion stop twice (a count) with the current at its
/// limit (its episodes).
std::vector<Phrase> judgedPhrases() {
  std::vector<Phrase> out;
  const Scenario sc = test::defaultScenario();
  const RunMetrics m = runToEnd(sc);
  const Verdict v = withEmergencyStop(m.verdict, 19.5, false);
  out.push_back(v.summary_phrase);
  for (const VerdictReason& r : v.reasons) {
    out.push_back(r.phrase);
    for (const Suggestion& s : suggestionsFor(r, sc)) {
      out.push_back(s.words_phrase);
      out.push_back(s.why_phrase);
    }
  }
  VerdictJudge judge(ClinicalLimits{}, 8.0, 1e-3);
  for (int n = 0; n < 5000; ++n) {
    const double t_s = n * 1e-3;
    const bool at_stop = (n > 2500 && n < 2600) || (n > 3000 && n < 3050);
    judge.add(t_s, 2.1, 0.001, 8.0, n > 2400, at_stop);
  }
  for (const VerdictReason& r : judge.verdict(true).reasons) out.push_back(r.phrase);
  return out;
}

}  // namespace

TEST_CASE("every template of the engine's phrases is listed for translation", "[language]") {
  std::set<std::string> listed;
  for (const char* t : phraseTemplatesForTranslation()) listed.emplace(t);
  std::string missing;
  // Every engine list (the verdict's, the suggestions', the places', the aborts', the Ts bound's,
  // the tuner's): ui::allEngineTemplates(); the Compare tab's claim checks and the
  // identification's.
  std::set<std::string> made;
  for (std::string_view t : allEngineTemplates()) made.emplace(t);
  for (std::string_view t : paper::claimTemplates()) made.emplace(t);
  for (std::string_view t : identifyTemplates()) made.emplace(t);
  for (std::string_view t : studyTemplates()) made.emplace(t);
  for (const std::string& t : made) {
    if (!listed.count(t))
      missing += "      QT_TRANSLATE_NOOP(\"kjosim::verdict\", " + literal(t) + "),\n";
  }
  if (!missing.empty()) std::cerr << "add to ui/widgets/phrase_texts.cpp:\n" << missing;
  CHECK(missing.empty());
  // And nothing listed that the engine no longer makes (a stale entry keeps a stale German).
  for (const std::string& t : listed) {
    INFO(t);
    CHECK(made.count(t) == 1);
  }
  // The phrases of judged runs use listed templates only (a template written at its use but
  // left out of the engine's list would pass the check above).
  for (const Phrase& p : judgedPhrases()) {
    forEachTemplate(p, [&](const std::string& id) {
      INFO(id);
      CHECK(listed.count(id) == 1);
    });
  }
}

TEST_CASE("an engine phrase reads as the engine wrote it in English and in German's own words",
          "[language]") {
  const std::vector<Phrase> phrases = judgedPhrases();
  REQUIRE(phrases.size() > 8);
  {
    const LanguageScope english("en");
    for (const Phrase& p : phrases) {
      INFO(p.english());
      CHECK(localText(p, "unused").toStdString() == p.english());
    }
  }
  const LanguageScope german("de");
  const QRegularExpression decimal_comma("\\d,\\d");
  int with_comma = 0;
  for (const Phrase& p : phrases) {
    const QString de = localText(p, "unused");
    INFO(p.english() + "\n" + de.toStdString());
    CHECK(de.toStdString() != p.english());
    CHECK_FALSE(de.contains(QRegularExpression("\\d\\.\\d")));  // no English decimal point
    with_comma += de.contains(decimal_comma);
  }
  CHECK(with_comma > 4);
  CHECK(localArg(secondsArg(2.41)) == QString::fromUtf8("2,410 s"));
  CHECK(localArg(countArg(1, "%n times", "once")) == "einmal");
  CHECK(localArg(countArg(3, "%n times", "once")) == "3-mal");
  // An empty phrase (a reason read back from a file) shows the English it came with.
  CHECK(localText(Phrase{}, "as written") == "as written");
}
