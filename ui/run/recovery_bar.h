// The offer for the recordings an interrupted session left (RunController::interrupted()), one at
// a time: what was found (when, how many rows, patient and exercise), and buttons to save it as,
// keep it as CSV, show its folder, restore its setup, or discard it.
//
// UI thread only.
#pragma once

#include <QFrame>
#include <QString>

#include "engine/io/io.h"
#include "engine/run/simulator.h"

class QLabel;
class QPushButton;

namespace kjosim::ui {

class RunController;

class RecoveryBar : public QFrame {
  Q_OBJECT

 public:
  RecoveryBar(RunController* run, const ProfileDirs& dirs, QWidget* parent = nullptr);
  /// The offer shown, or "" when none is pending.
  QString text() const;
  /// Shows the first pending recording (hidden when none): call once the bar is laid out.
  void refresh();

 signals:
  /// "Restore setup": the setup of the crashed run, for the panels.
  void restoreRequested(const kjosim::Scenario& scenario);
  void message(const QString& text, int timeout_ms);

 private:
  RunController* run_;
  ProfileDirs dirs_;
  QLabel* label_ = nullptr;
  QPushButton* keep_ = nullptr;
  QPushButton* restore_ = nullptr;
};

}  // namespace kjosim::ui
