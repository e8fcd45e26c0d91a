// The Patient tab's Device choice (issue 14): "Ideal (the paper)" or "Typical device", the
// presets of engine/run/device_presets.h. Picking one writes each of its settings into the field
// that holds it (the profile's sensing and drive, the controller's χ floor and adaptation while
// saturated, the run's start) as if typed, all in one user action: Edit > Undo takes the whole
// preset back in one step. The choice shows which preset the setup matches, or "Custom device"
// once a field was edited away from both. Locked with the profile while a run is active.
//
// UI thread only.
#pragma once

#include <QWidget>

class QComboBox;
class QLabel;

namespace kjosim {
struct DevicePreset;
}  // namespace kjosim

namespace kjosim::ui {

class ControllerPanel;
class ProfilePanel;
class ScenarioModel;

class DevicePresetBox : public QWidget {
  Q_OBJECT

 public:
  /// Puts itself under the profile list of `profile` (the Patient tab).
  DevicePresetBox(ScenarioModel* model, ProfilePanel* profile, ControllerPanel* controller);
  QComboBox* combo() const { return combo_; }
  /// The token of the preset the setup matches, or "" (custom).
  QString matchedToken() const;

 private:
  void apply(const kjosim::DevicePreset& preset);
  void showMatch();
  ScenarioModel* model_;
  ProfilePanel* profile_;
  ControllerPanel* controller_;
  QComboBox* combo_ = nullptr;
};

}  // namespace kjosim::ui
