// Form rows of one variant (issue 10 item 7): a field belongs to a trajectory type or a human
// torque mode by its spec's `only_for` (schema.h), not by words in its help. Driven as a user
// would: the type / mode is picked in the real drop-down (open it with a click, arrow keys,
// Enter), then which rows the designer shows is read off the widgets.
#include <catch2/catch.hpp>

#include <QAbstractItemView>
#include <QComboBox>
#include <QTest>
#include <cstdlib>

#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/profile_store.h"
#include "ui/setup/trajectory_panel.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::spin;
using test::waitUntil;

namespace {

/// Picks `token` in a form's drop-down as a user does: click to open, arrows, Enter.
void choose(FieldForm* form, const QString& path, const QString& token) {
  auto* combo = qobject_cast<QComboBox*>(form->editor(path));
  REQUIRE(combo);
  const int target = combo->findData(token);
  REQUIRE(target >= 0);
  QTest::mouseClick(combo, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return combo->view()->isVisible(); }, 2000));
  const int steps = target - combo->currentIndex();
  for (int i = 0; i < std::abs(steps); ++i)
    QTest::keyClick(combo->view(), steps > 0 ? Qt::Key_Down : Qt::Key_Up);
  QTest::keyClick(combo->view(), Qt::Key_Return);
  REQUIRE(waitUntil([&] { return combo->currentData().toString() == token; }, 2000));
  spin(20);
}

bool shown(FieldForm* form, const QString& path) {
  QWidget* editor = form->editor(path);
  REQUIRE(editor);
  return editor->isVisible();
}

// A small object of our own whose help texts say nothing about variants, and one whose help
// looks like a variant prefix but whose spec belongs to every variant.
struct Gadget {
  std::string kind = "a";
  double common = 1.0, alpha = 2.0, beta = 3.0, colon = 4.0;
  bool beta_flag = false;
};
void visitFields(FieldVisitor& v, Gadget& g) {
  v.choice({"kind", {"a", "b"}, "Which gadget"}, g.kind);
  v.number({"common", "", 0.0, 10.0, false, false, "Used by both"}, g.common);
  v.number({"alpha", "", 0.0, 10.0, false, false, "Gain of the first kind", "a"}, g.alpha);
  v.number({"beta", "", 0.0, 10.0, false, false, "Gain of the second kind", "b"}, g.beta);
  v.flag({"beta_flag", "Switch of the second kind", "b"}, g.beta_flag);
  v.number({"colon", "", 0.0, 10.0, false, false, "a: reads like a prefix, is only words"},
           g.colon);
}

}  // namespace

TEST_CASE("the exercise designer shows the rows of the type picked in its drop-down",
          "[field_variants]") {
  TrajectoryPanel panel(profileDirs());
  panel.resize(700, 900);
  panel.show();
  REQUIRE(QTest::qWaitForWindowExposed(&panel));
  FieldForm* form = panel.form();
  const QStringList sinusoid = {"offset_deg", "amplitude_deg", "frequency_Hz", "phase_deg"};
  const QStringList ramp = {"start_deg", "target_deg", "ramp_s", "hold_s", "rest_s", "repetitions"};
  auto only = [&](const QStringList& on, const QStringList& off) {
    for (const QString& p : on) {
      INFO(p.toStdString());
      CHECK(shown(form, p));
    }
    for (const QString& p : off) {
      INFO(p.toStdString());
      CHECK_FALSE(shown(form, p));
    }
    CHECK(shown(form, "name"));  // a field of every type stays
    CHECK(shown(form, "type"));
  };
  // The paper's sinusoid by default.
  only(sinusoid, ramp + QStringList{"repeat"});

  choose(form, "type", "ramp_hold");
  only(ramp, sinusoid + QStringList{"repeat"});

  choose(form, "type", "waypoints");
  only({"repeat"}, sinusoid + ramp);

  choose(form, "type", "csv");
  only({}, sinusoid + ramp + QStringList{"repeat"});

  choose(form, "type", "sinusoid");
  only(sinusoid, ramp + QStringList{"repeat"});
}

TEST_CASE("the patient tab shows the human-torque rows of the mode picked", "[field_variants]") {
  ProfilePanel panel(profileDirs());
  panel.resize(700, 1400);
  panel.show();
  REQUIRE(QTest::qWaitForWindowExposed(&panel));
  FieldForm* form = panel.findChild<FieldForm*>();
  REQUIRE(form);
  const QString h = "human_torque.";
  const QStringList constant = {h + "constant_Nm"};
  const QStringList sinusoid = {h + "amplitude_Nm", h + "frequency_Hz", h + "phase_deg"};
  const QStringList spasm = {h + "spasm_onsets_s", h + "spasm_amplitude_Nm", h + "spasm_duration_s",
                             h + "spasm_rate_per_min", h + "seed"};
  const QStringList spasticity = {h + "spastic_gain_Nms_per_rad", h + "spastic_threshold_deg_s"};
  auto only = [&](const QStringList& on, const QStringList& off) {
    for (const QString& p : on) {
      INFO(p.toStdString());
      CHECK(shown(form, p));
    }
    for (const QString& p : off) {
      INFO(p.toStdString());
      CHECK_FALSE(shown(form, p));
    }
    CHECK(shown(form, "patient.body_mass_kg"));  // outside the human-torque section: untouched
  };
  REQUIRE(form->editor(h + "mode")->isVisible());  // its section starts open

  choose(form, h + "mode", "spasm");
  only(spasm, constant + sinusoid + spasticity);
  choose(form, h + "mode", "sinusoid");
  only(sinusoid, constant + spasm + spasticity);
  choose(form, h + "mode", "spasticity");
  only(spasticity, constant + sinusoid + spasm);
  choose(form, h + "mode", "constant");
  only(constant, sinusoid + spasm + spasticity);
  choose(form, h + "mode", "none");
  only({}, constant + sinusoid + spasm + spasticity);
}

TEST_CASE("a row's variant comes from its spec, never from its help text", "[field_variants]") {
  FieldForm form;
  form.build(Gadget{});
  form.resize(500, 400);
  form.show();
  REQUIRE(QTest::qWaitForWindowExposed(&form));
  auto apply = [&] { form.showOnlyMode("", form.text("kind")); };
  QObject::connect(&form, &FieldForm::edited, &form, apply);
  apply();
  CHECK(shown(&form, "alpha"));
  CHECK_FALSE(shown(&form, "beta"));
  CHECK_FALSE(shown(&form, "beta_flag"));
  CHECK(shown(&form, "common"));
  CHECK(shown(&form, "colon"));  // "a: ..." in the help is words for the reader only

  choose(&form, "kind", "b");
  CHECK_FALSE(shown(&form, "alpha"));
  CHECK(shown(&form, "beta"));
  CHECK(shown(&form, "beta_flag"));
  CHECK(shown(&form, "common"));
  CHECK(shown(&form, "colon"));
}
