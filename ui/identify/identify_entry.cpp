#include "ui/identify/identify_entry.h"

#include <QAction>
#include <QCoreApplication>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/identify/identify_dialog.h"
#include "ui/setup/profile_panel.h"

namespace kjosim::ui {

namespace {
const char* kDialogProperty = "kjosimIdentifyDialog";
}

QPushButton* addIdentifyButton(ProfilePanel* profile, ScenarioModel* model, ScenarioViews* views,
                               const ProfileDirs& dirs, QAction* undo) {
  auto* button = new QPushButton(
      QCoreApplication::translate("IdentifyEntry", "&Identify from a recording…"), profile);
  button->setObjectName("identifyButton");
  button->setToolTip(QCoreApplication::translate(
      "IdentifyEntry",
      "Measure this patient's J, B, A and τg from a device recording of the knee angle and the "
      "motor current (docs/identification.md)"));
  // Under the profile list and the device choice (device_preset_box.h puts itself at 1).
  if (auto* layout = qobject_cast<QVBoxLayout*>(profile->layout())) layout->insertWidget(2, button);
  QObject::connect(profile, &ProfilePanel::editableChanged, button, &QPushButton::setEnabled);
  QObject::connect(button, &QPushButton::clicked, button, [=] {
    auto* dialog = identifyDialogOf(button);
    if (!dialog) {
      dialog = new IdentifyDialog(model, views, profile, dirs, profile->window());
      if (undo) dialog->addAction(undo);
      button->setProperty(kDialogProperty, QVariant::fromValue<QObject*>(dialog));
    }
    dialog->show();
    dialog->raise();
    dialog->activateWindow();
  });
  return button;
}

IdentifyDialog* identifyDialogOf(QPushButton* button) {
  return qobject_cast<IdentifyDialog*>(button->property(kDialogProperty).value<QObject*>());
}

}  // namespace kjosim::ui
