// The clinic report's identification section (issue 26): a profile that carries an
// identification prints the recording's name, SHA-256 and date, the four estimates with their
// intervals beside the table values, the fit's figures and the fit chart (its labels are text);
// a profile without one has no such section.
#include <catch2/catch.hpp>

#include <QFile>
#include <QTemporaryDir>
#include <cmath>

#include "report_test_support.h"
#include "ui/identify/identify_results.h"
#include "ui/report/report.h"
#include "ui/report/report_identification.h"
#include "ui/widgets/language.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {

/// A record as a fit of a 1 Hz swing would leave it: numbers chosen to be found in the text.
IdentificationRecord sampleRecord() {
  IdentificationRecord r;
  r.recording = "knee-log-0412.csv";
  r.recording_sha256 = "3f2a9b1c00112233445566778899aabbccddeeff00112233445566778899abcd";
  r.date = "2026-12-24";
  r.from_s = 3.0;
  r.to_s = 58.5;
  r.km_Nm_per_A = 8.0;
  r.inertia_kgm2 = {0.3123, 0.3051, 0.3195};
  r.viscous_Nms_per_rad = {0.4812, 0.4411, 0.5213};
  r.coulomb_Nm = {0.2874, 0.2501, 0.3247};
  r.gravity_Nm = {11.87, 11.72, 12.02};
  r.r_squared = 0.9973;
  r.residual_rms_A = 0.0417;
  r.condition_number = 23.61;
  r.filter_cutoff_Hz = 7.5;
  r.samples_used = 41234;
  r.samples_left_out = 14266;
  for (int k = 0; k < 300; ++k) {
    const double t = 3.0 + 0.185 * k;
    const double i = 1.4 * std::sin(2 * 3.14159 * 0.5 * t);
    r.fit_trace.push_back({t, i, i + 0.03 * std::sin(7.0 * t)});
  }
  return r;
}

bool has(const QString& text, const QString& what) {
  return text.contains(what.simplified());
}

}  // namespace

TEST_CASE("a profile identified from a recording has its section in the report",
          "[report_sections]") {
  QTemporaryDir tmp;
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 2.0;
  const IdentificationRecord r = sampleRecord();
  sc.profile.identification = r;
  sc.profile.overrides.inertia_kgm2 = r.inertia_kgm2.value;
  sc.profile.overrides.viscous_Nms_per_rad = r.viscous_Nms_per_rad.value;
  sc.profile.overrides.coulomb_Nm = r.coulomb_Nm.value;
  sc.profile.overrides.gravity_Nm = r.gravity_Nm.value;
  const QString pdf = tmp.path() + "/identified.pdf";
  QString error;
  REQUIRE(writeReport(test::inputsFor(sc, "identified.json"), pdf, &error));
  const QString text = test::pdfWords(pdf);
  CHECK(has(text, identificationSectionTitle()));
  CHECK(has(text, "knee-log-0412.csv"));
  CHECK(has(text, QString::fromStdString(r.recording_sha256)));  // whole, on one line
  CHECK(has(text, "2026-12-24"));
  // The estimates, their intervals and the table values the population tables give.
  Profile table = sc.profile;
  table.overrides = {};
  const PlantParameters t = derivePlant(table);
  CHECK(has(text, "Total inertia about the knee J " + QString::number(t.inertia_kgm2, 'g', 4) +
                      QString::fromUtf8(" 0.3123 0.3051 … 0.3195")));
  CHECK(has(text, QString::fromUtf8("0.4812 0.4411 … 0.5213")));
  CHECK(has(text, QString::fromUtf8("0.2874 0.2501 … 0.3247")));
  CHECK(
      has(text, QString::number(t.gravity_Nm, 'g', 4) + QString::fromUtf8(" 11.87 11.72 … 12.02")));
  CHECK(has(text, QString::fromUtf8("R² of the predicted current 0.9973")));
  CHECK(has(text, "Residual RMS 0.0417 A"));
  CHECK(has(text, "23.61"));
  CHECK(has(text, "Samples used 41234"));
  CHECK(has(text, "Samples left out 14266"));
  CHECK(has(text, "7.5 Hz"));
  // The fit chart, drawn as vectors: its title, legend and axis are text.
  CHECK(has(text, "Current over the fitted window (filtered)"));
  CHECK(has(text, "(vermillion, dashed) over the measured one (black)"));
  CHECK(has(text, "i [A]"));
  CHECK(has(text, QString::fromUtf8("Residual (measured − predicted)")));

  // The same profile without its record: no section.
  sc.profile.identification.reset();
  const QString plain = tmp.path() + "/plain.pdf";
  REQUIRE(writeReport(test::inputsFor(sc, "plain.json"), plain, &error));
  CHECK_FALSE(has(test::pdfWords(plain), identificationSectionTitle()));
}

TEST_CASE("the identification section in German", "[report_sections]") {
  QTemporaryDir tmp;
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 2.0;
  sc.profile.identification = sampleRecord();
  const QString pdf = tmp.path() + "/identified-de.pdf";
  QString error;
  bool written = false;
  QString title;
  {
    const test::LanguageScope german("de");  // English again at the scope's end, also on failure
    written = writeReport(test::inputsFor(sc, "identified.json"), pdf, &error);
    title = identificationSectionTitle();
  }
  REQUIRE(written);
  if (const QByteArray keep = qgetenv("KJOSIM_KEEP_REPORT_DE"); !keep.isEmpty())
    QFile::copy(pdf, QString::fromLocal8Bit(keep));
  const QString text = test::pdfWords(pdf);
  CHECK(title == QString::fromUtf8("Identifikation der Strecke aus einer Aufzeichnung"));
  CHECK(has(text, title));
  CHECK(has(text, QString::fromUtf8("Die Schätzwerte neben den Tabellenwerten")));
  CHECK(has(text, QString::fromUtf8("Strom über das angepasste Fenster (gefiltert)")));
  // Its numbers in German format, as the identify dialog shows them: the decimal comma.
  CHECK(has(text, QString::fromUtf8("R² des vorhergesagten Stroms 0,9973")));
  CHECK(has(text, QString::fromUtf8("0,3123 0,3051 … 0,3195")));
  CHECK(has(text, QString::fromUtf8("11,87 11,72 … 12,02")));
  CHECK(has(text, QString::fromUtf8("RMS des Residuums 0,0417 A")));
  CHECK(has(text, QString::fromUtf8("Konditionszahl (skalierte Spalten) 23,61")));
  CHECK(has(text, QString::fromUtf8("Grenzfrequenz (phasenfreier Tiefpass) 7,5 Hz")));
  CHECK(has(text, QString::fromUtf8("3 – 58,5 s")));
}

TEST_CASE("the identify dialog's figures in German", "[report_sections]") {
  PlantFit fit;
  fit.r_squared = 0.9973;
  fit.residual_rms_A = 0.0417;
  fit.condition_number = 23.61;
  fit.cutoff_Hz = 7.5;
  fit.motion_bandwidth_Hz = 1.25;
  fit.from_s = 3.0;
  fit.to_s = 58.5;
  fit.samples_used = 41234;
  fit.samples_total = 55500;
  QString figures, number, interval;
  {
    const test::LanguageScope german("de");
    figures = fitFiguresText(fit);
    number = fitNumber(-0.3123);
    interval = intervalText(0.4411, 0.5213);
  }
  INFO(figures.toStdString());
  CHECK(
      figures.startsWith(QString::fromUtf8("R² 0,9973 · Residuum (RMS) 0,0417 A · "
                                           "Konditionszahl 23,61 · Grenzfrequenz 7,5 Hz "
                                           "(Bewegungsbandbreite 1,25 Hz) · Fenster 3–58,5 s")));
  CHECK(number == QString::fromUtf8("\u22120,3123"));
  CHECK(interval == QString::fromUtf8("0,4411 … 0,5213"));
  // English as before.
  CHECK(fitNumber(-0.3123) == QString::fromUtf8("\u22120.3123"));
  CHECK(fitFiguresText(fit).startsWith(QString::fromUtf8("R² 0.9973 · residual RMS 0.0417 A")));
}
