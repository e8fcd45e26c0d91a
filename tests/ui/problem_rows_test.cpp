// Problems as data in the window: a cross-field (consistency) problem found by the engine is
// shown on the form row its path names, and only there (issue 10 item 2: the form takes the
// problem's path, it no longer splits a "path: rule" string).
#include <catch2/catch.hpp>

#include <QLineEdit>
#include <QTemporaryDir>
#include <QTest>
#include <limits>

#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/widgets/problem_words.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

TEST_CASE("a consistency problem is shown on the row of its field", "[problem_rows]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.showTab("patient");
  test::spin(30);
  FieldForm* form = w.profilePanel()->form();
  const QStringList rows = {"patient.body_mass_kg", "patient.height_m", "patient.shank_mass_kg",
                            "patient.shank_length_m"};
  for (const QString& r : rows) REQUIRE(form->message(r).isEmpty());

  // 20 kg of shank for a 70 kg patient: each field is in its range, the pair is not.
  auto* shank = qobject_cast<QLineEdit*>(form->editor("patient.shank_mass_kg"));
  REQUIRE(shank);
  shank->setFocus();
  shank->selectAll();
  QTest::keyClicks(shank, "20");
  QTest::keyClick(shank, Qt::Key_Return);
  test::spin(30);
  const QString message = form->message("patient.shank_mass_kg");
  INFO(message.toStdString());
  CHECK(message == "must be at most 15 % of the body mass (got 20 kg of 70 kg)");
  for (const QString& r : rows) {
    if (r != "patient.shank_mass_kg") CHECK(form->message(r).isEmpty());
  }
  // The banner keeps the engine's key form for the engineer.
  CHECK(w.problemBannerText().contains("profile.patient.shank_mass_kg"));

  // A heavier patient makes the same shank consistent: the row clears.
  auto* mass = qobject_cast<QLineEdit*>(form->editor("patient.body_mass_kg"));
  REQUIRE(mass);
  mass->setFocus();
  mass->selectAll();
  QTest::keyClicks(mass, "140");
  QTest::keyClick(mass, Qt::Key_Return);
  test::spin(30);
  for (const QString& r : rows) CHECK(form->message(r).isEmpty());
}

TEST_CASE("a field's allowed range is told in words and the locale's digits", "[problem_rows]") {
  const NumberSpec mass{"body_mass_kg", "kg", 10.0, 250.0};
  const NumberSpec fraction{"k2", "", 0.3, 0.8};
  NumberSpec period{"h_s", "s", 0.0, 0.01};
  period.min_open = true;
  NumberSpec gain{"rho", "1/s", 0.0, std::numeric_limits<double>::infinity()};
  gain.min_open = true;
  CHECK(rangeInWords(mass) == "10 to 250 kg");
  CHECK(rangeInWords(period) == "more than 0 and at most 0.01 s");
  CHECK(rangeInWords(gain) == "more than 0 1/s");
  const test::LanguageScope german("de");
  CHECK(rangeInWords(mass) == "10 bis 250 kg");
  CHECK(rangeInWords(fraction) == "0,3 bis 0,8");
  CHECK(rangeInWords(period) == QString::fromUtf8("mehr als 0 und höchstens 0,01 s"));
  // A problem's rule too: the engine's digits in the locale's.
  CHECK(ruleInWords("must be >= 0.3 and <= 0.8 (got 0.25)") ==
        "muss zwischen 0,3 und 0,8 liegen (erhalten: 0,25)");
  // The tooltip of a field in the Patient tab says it so.
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  QWidget* editor = w.profilePanel()->form()->editor("patient.body_mass_kg");
  REQUIRE(editor);
  INFO(editor->toolTip().toStdString());
  CHECK(editor->toolTip().contains("Erlaubt: 10 bis 250 kg"));
}
