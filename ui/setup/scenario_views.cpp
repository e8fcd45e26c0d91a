#include "ui/setup/scenario_views.h"

#include <QCheckBox>
#include <QDoubleSpinBox>

#include "ui/setup/controller_panel.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/run_reference.h"
#include "ui/setup/scenario_model.h"
#include "ui/setup/trajectory_panel.h"

namespace kjosim::ui {

ScenarioViews::ScenarioViews(ScenarioModel* model, const Panels& panels, QObject* parent)
    : QObject(parent), model_(model), p_(panels) {
  connect(p_.profile, &ProfilePanel::changed, this, &ScenarioViews::pullProfile);
  connect(p_.trajectory, &TrajectoryPanel::changed, this, &ScenarioViews::pullTrajectory);
  // Live gain changes wait for Enter / focus-out / Apply (ControllerPanel); the model follows
  // every keystroke, so Start and the bound always describe what the form shows.
  connect(p_.controller, &ControllerPanel::controllerEdited, this, &ScenarioViews::pullController);
  connect(p_.controller, &ControllerPanel::runSettingsEdited, this, &ScenarioViews::pullController);
  connect(p_.duration, &QDoubleSpinBox::valueChanged, this, &ScenarioViews::pullRunLength);
  connect(p_.continuous, &QCheckBox::toggled, this, [this](bool on) {
    p_.duration->setEnabled(!on);
    pullRunLength();
  });
  connect(model_, &ScenarioModel::problemsChanged, this, &ScenarioViews::showProblems);
  connect(model_, &ScenarioModel::boundChanged, this,
          [this] { p_.controller->setTsBound(model_->bound()); });
}

void ScenarioViews::pullProfile() {
  model_->setProfile(p_.profile->profile(), p_.profile->problems());
}

void ScenarioViews::pullTrajectory() {
  model_->setTrajectory(p_.trajectory->spec(), p_.trajectory->problems());
}

void ScenarioViews::pullController() {
  model_->setController(p_.controller->params(), p_.controller->runSettings(RunSettings{}),
                        p_.controller->problems());
}

void ScenarioViews::pullRunLength() {
  model_->setRunLength(p_.duration->value(), p_.continuous->isChecked());
}

void ScenarioViews::pullAll() {
  ScenarioModel::Batch batch(model_);
  pullRunLength();
  pullProfile();
  pullTrajectory();
  pullController();
}

void ScenarioViews::show(const Scenario& sc, const QString& origin, const QString& step) {
  emit aboutToShow();
  ScenarioModel::Batch batch(model_);  // one check at the end, not one per panel
  p_.profile->setProfile(sc.profile, {}, origin);
  p_.trajectory->setSpec(sc.trajectory);
  p_.controller->setParams(sc.controller);
  p_.controller->setRunSettings(sc.run);
  p_.duration->setValue(sc.run.duration_s);
  p_.continuous->setChecked(sc.run.continuous);
  model_->setSchedule(sc.controller_changes);
  pullAll();
  emit shown(step);
}

void ScenarioViews::showProblems() {
  const Scenario& sc = model_->edited();  // the Exercise tab's run, not a protocol's
  p_.trajectory->setCheckContext(sc.profile.limits, sc.run.duration_s, sc.run.continuous);
  p_.trajectory->setRunStart(approachEnd_s(sc.run), sc.profile.patient.rest_angle_deg);
  const ScenarioModel::InlineProblems& in = model_->inlineProblems();
  p_.profile->setExternalProblems(in.profile);
  p_.controller->setExternalProblems(in.controller, in.run);
  p_.trajectory->setExternalProblems(in.trajectory);
}

}  // namespace kjosim::ui
