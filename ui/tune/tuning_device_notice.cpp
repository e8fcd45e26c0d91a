#include "ui/tune/tuning_device_notice.h"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>

#include "engine/run/device_presets.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/scenario_model.h"
#include "ui/tune/tune_panel.h"
#include "ui/widgets/labels.h"

namespace kjosim::ui {

QString deviceName(const Scenario& scenario) {
  const DevicePreset* p = matchingDevicePreset(scenario);
  return p ? fieldText(p->label)
           : QCoreApplication::translate("TuningDeviceNotice", "a custom device");
}

bool sameDevice(const Scenario& a, const Scenario& b) {
  for (const DevicePreset& preset : devicePresets()) {
    for (const DeviceSetting& s : preset.settings) {
      if (scenarioFieldText(a, s.path) != scenarioFieldText(b, s.path)) return false;
    }
  }
  return true;
}

TuningDeviceNotice::TuningDeviceNotice(ScenarioModel* model, TunePanel* tune,
                                       ControllerPanel* controller, QTabWidget* tabs,
                                       QWidget* parent)
    : QFrame(parent), model_(model), tune_(tune), controller_(controller), tabs_(tabs) {
  setObjectName("tuningDeviceNotice");
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(10, 4, 6, 4);
  label_ = new QLabel(this);
  label_->setWordWrap(true);
  again_ = new QPushButton(tr("Tune again with this device"), this);
  again_->setObjectName("tuneAgainWithDevice");
  again_->setToolTip(
      tr("Opens the Tune page (Controller tab) and starts a tuning of the setup as it is now, "
         "with this device; Apply puts the new gains in as one undoable edit"));
  layout->addWidget(label_, 1);
  layout->addWidget(again_);
  hide();
  connect(model_, &ScenarioModel::scenarioChanged, this, &TuningDeviceNotice::update);
  connect(tune_, &TunePanel::tuningFinished, this, &TuningDeviceNotice::update);
  connect(tune_->runner(), &TuneRunner::finished, this, &TuningDeviceNotice::update);
  connect(again_, &QPushButton::clicked, this, &TuningDeviceNotice::tuneAgain);
  update();
}

QString TuningDeviceNotice::text() const {
  return isHidden() ? QString() : label_->text();
}

void TuningDeviceNotice::update() {
  const auto shown = tune_->shown();
  const Scenario& now = model_->scenario();
  bool applies = shown && !shown->result.invalid && !sameDevice(shown->base, now);
  if (applies) {
    // Only while the tuned gains are in use: a tuning not applied is the Tune page's (stale).
    Scenario tuned = shown->base;
    tuned.controller = shown->result.after;
    applies = tuned.controller.type == now.controller.type;
    for (const TuneParameter& p : shown->result.box) {
      const std::string path = "controller." + p.key;
      applies = applies && scenarioFieldText(tuned, path) == scenarioFieldText(now, path);
    }
  }
  if (!applies) {
    hide();
    return;
  }
  label_->setText(tr("<b>The tuning no longer applies:</b> these gains were tuned with %1; "
                     "the setup now has %2, which they were not checked with.")
                      .arg(deviceName(shown->base), deviceName(now)));
  again_->setEnabled(!tune_->runner()->busy());
  show();
}

void TuningDeviceNotice::tuneAgain() {
  tabs_->setCurrentWidget(controller_);
  controller_->showTunePage(true);
  if (tune_->startButton()->isEnabled()) tune_->startButton()->click();
  update();
}

}  // namespace kjosim::ui
