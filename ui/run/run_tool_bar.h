// The run tool bar: Start, Pause/Resume, Step, the STOP button, Reset; the speed, the length of a
// fixed run (or Continuous), the simulated time and the state chip. It shows what it is told
// (showState, showTime, updateActions) and holds the run controls' values; the window connects
// the actions. Its widths never shift when Pause becomes Resume (fixRunToolBarWidths) and a
// narrow window gets icon-only buttons, then an overflow (ToolBarFitter).
//
// UI thread only.
#pragma once

#include <QString>
#include <QToolBar>

#include "engine/run/simulator.h"
#include "ui/run/engine_bridge.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace kjosim::ui {

class RunToolBar : public QToolBar {
  Q_OBJECT

 public:
  explicit RunToolBar(QWidget* parent = nullptr);

  /// "Ready", "Running", "Paused", "Finished", "Aborted", "Stopped".
  static QString stateText(EngineBridge::State state);

  QAction* startAction() const { return start_; }
  QAction* pauseAction() const { return pause_; }
  QAction* stepAction() const { return step_; }
  QAction* stopAction() const { return stop_; }
  QAction* resetAction() const { return reset_; }
  QComboBox* speedBox() const { return speed_; }
  QDoubleSpinBox* durationBox() const { return duration_; }
  QCheckBox* continuousBox() const { return continuous_; }
  /// Simulated seconds per wall-clock second of the speed chosen; 0 = max.
  double speedFactor() const;

  /// The state chip ("Running 1×" while running).
  void showState(EngineBridge::State state);
  /// "t = 3.210 / 20.0 s" (or "t = 3.210 s" for a continuous run); "t = 0.000 s" without a run.
  void showTime(double t_s, const RunSettings& run);
  void clearTime();
  /// Enables the run actions and controls for `state`: Start needs a valid scenario (else its
  /// tooltip says `why_not`), Reset a run.
  void updateActions(EngineBridge::State state, bool valid, const QString& why_not, bool has_run);

 signals:
  void speedChanged(double factor);

 private:
  QAction* start_ = nullptr;
  QAction* pause_ = nullptr;
  QAction* step_ = nullptr;
  QAction* stop_ = nullptr;
  QAction* reset_ = nullptr;
  QComboBox* speed_ = nullptr;
  QDoubleSpinBox* duration_ = nullptr;
  QCheckBox* continuous_ = nullptr;
  QLabel* time_label_ = nullptr;
  QLabel* state_label_ = nullptr;
};

}  // namespace kjosim::ui
