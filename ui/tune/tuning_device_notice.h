// The notice that a tuning no longer applies because the device changed (issue 23 item 13):
// gains tuned with the ideal device can break every limit once the typical device is on (the
// encoder's steps make the current chatter). While the Controller tab has the tuned gains of the
// Tune page's result (every tuned parameter as tuned) and the setup's device (the settings of
// the device presets, engine/run/device_presets.h) is no longer the one the tuning was made with,
// the notice strip says so with "Tune again with this device", which opens the Tune page and
// starts a tuning of the setup as it is now (the box, target and budget as they are there).
//
// UI thread only.
#pragma once

#include <QFrame>
#include <QString>

#include "engine/run/simulator.h"

class QLabel;
class QPushButton;
class QTabWidget;

namespace kjosim::ui {

class ControllerPanel;
class ScenarioModel;
class TunePanel;

/// "Ideal (the paper)", "Typical device" or "a custom device": the preset the Device choice
/// shows for `scenario` (matchingDevicePreset()), in its words.
QString deviceName(const Scenario& scenario);
/// Whether two setups have the same device: every setting a device preset writes is equal.
bool sameDevice(const Scenario& a, const Scenario& b);

class TuningDeviceNotice : public QFrame {
  Q_OBJECT

 public:
  TuningDeviceNotice(ScenarioModel* model, TunePanel* tune, ControllerPanel* controller,
                     QTabWidget* tabs, QWidget* parent = nullptr);
  /// The notice's words while shown, "" while hidden.
  QString text() const;
  QPushButton* tuneAgainButton() const { return again_; }

 private:
  void update();
  void tuneAgain();
  ScenarioModel* model_;
  TunePanel* tune_;
  ControllerPanel* controller_;
  QTabWidget* tabs_;
  QLabel* label_ = nullptr;
  QPushButton* again_ = nullptr;
};

}  // namespace kjosim::ui
