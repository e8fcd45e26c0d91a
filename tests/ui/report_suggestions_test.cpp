// The clinic report prints each verdict reason's suggestions under the verdict, read back with
// pdftotext as a reader would; an OK run has none.
#include <QTemporaryDir>
#include <catch2/catch.hpp>

#include "report_test_support.h"
#include "ui/report/report.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using kjosim::ui::test::inputsFor;
using kjosim::ui::test::pdfWords;

TEST_CASE("the report says what to do next under the verdict", "[report]") {
  QTemporaryDir dir;
  const QString pdf = dir.path() + "/burst.pdf";
  QString error;
  // The default 20 s run: caution, the chattering burst at 19 s.
  REQUIRE(writeReport(inputsFor(test::defaultScenario(), "default.json"), pdf, &error));
  const QString words = pdfWords(pdf);
  const int verdict = words.indexOf("Verdict");
  const int next = words.indexOf("What to do next");
  const int patient = words.indexOf("Patient and orthosis");
  REQUIRE(verdict >= 0);
  REQUIRE(next > verdict);
  REQUIRE(patient > next);
  const QString section = words.mid(next, patient - next);
  INFO(section.toStdString());
  CHECK(section.contains("Caution: Current chattering burst after start-up"));
  CHECK(section.contains(
      QString::fromUtf8("Keep a minimum boundary layer: χ floor 0.01 rad/s — The pseudo-sign")));
  CHECK(section.contains("(controller.chi_min = 0.01)"));
  CHECK(section.contains("Use a smoother switching function (tanh)"));
  CHECK(section.contains("(controller.switching = tanh)"));
  CHECK(section.contains("Tune the gains for this patient"));
  CHECK(section.contains("(Controller tab > Tune for this patient)"));

  Scenario ok = test::defaultScenario();
  ok.run.duration_s = 4.0;  // within every limit
  const QString ok_pdf = dir.path() + "/ok.pdf";
  REQUIRE(writeReport(inputsFor(ok, "ok.json"), ok_pdf, &error));
  CHECK_FALSE(pdfWords(ok_pdf).contains("What to do next"));
}
