#include "ui/setup/device_preset_box.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "engine/run/device_presets.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/scenario_model.h"
#include "ui/widgets/labels.h"

namespace kjosim::ui {

namespace {
/// The entry for a device setup that no preset matches (made when asked: after the language).
QString customText() {
  return QCoreApplication::translate("DevicePresetBox", "Custom device (edited)");
}
}  // namespace

DevicePresetBox::DevicePresetBox(ScenarioModel* model, ProfilePanel* profile,
                                 ControllerPanel* controller)
    : QWidget(profile), model_(model), profile_(profile), controller_(controller) {
  setObjectName("devicePresetBox");
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  auto* label = new QLabel(tr("Device"), this);
  combo_ = new QComboBox(this);
  combo_->setObjectName("devicePreset");
  QString tip =
      tr("What the orthosis's own sensors, drive and start-up add to the paper's ideal loop "
         "(docs/device.md):");
  for (const DevicePreset& p : devicePresets()) {
    combo_->addItem(fieldText(p.label),
                    QString::fromUtf8(p.token.data(), static_cast<int>(p.token.size())));
    tip += "\n• " + fieldText(p.label) + ": " + fieldText(p.description);
  }
  combo_->setToolTip(tip);
  label->setBuddy(combo_);
  row->addWidget(label);
  row->addWidget(combo_, 1);
  if (auto* layout = qobject_cast<QVBoxLayout*>(profile->layout())) layout->insertWidget(1, this);

  connect(combo_, &QComboBox::activated, this, [this](int index) {
    const QString token = combo_->itemData(index).toString();
    if (const DevicePreset* p = findDevicePreset(token.toStdString())) apply(*p);
    showMatch();
  });
  connect(model_, &ScenarioModel::scenarioChanged, this, &DevicePresetBox::showMatch);
  connect(profile_, &ProfilePanel::editableChanged, combo_, &QComboBox::setEnabled);
  showMatch();
}

QString DevicePresetBox::matchedToken() const {
  const DevicePreset* p = matchingDevicePreset(model_->scenario());
  return p ? QString::fromUtf8(p->token.data(), static_cast<int>(p->token.size())) : QString();
}

void DevicePresetBox::apply(const DevicePreset& preset) {
  // Each value typed into its field, in this one event: the edit history records one step.
  for (const DeviceSetting& s : preset.settings) {
    const QString path = QString::fromStdString(s.path);
    const QString value = QString::fromStdString(s.value);
    if (path.startsWith("profile.")) {
      profile_->form()->setText(path.mid(8), value);
    } else if (path.startsWith("controller.")) {
      controller_->controllerForm()->setText(path.mid(11), value);
    } else if (path.startsWith("run.")) {
      controller_->runForm()->setText(path.mid(4), value);
    }
  }
}

void DevicePresetBox::showMatch() {
  const QString token = matchedToken();
  const QSignalBlocker block(combo_);
  const int custom = combo_->findText(customText());
  if (token.isEmpty()) {
    if (custom < 0) combo_->addItem(customText(), QString());
    combo_->setCurrentIndex(combo_->findText(customText()));
  } else {
    if (custom >= 0) combo_->removeItem(custom);
    combo_->setCurrentIndex(combo_->findData(token));
  }
  combo_->setEnabled(profile_->isEditable());
}

}  // namespace kjosim::ui
