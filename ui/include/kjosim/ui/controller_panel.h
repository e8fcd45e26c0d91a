// Controller panel: FFOASMC / ITSMC / ISMC with every SPEC parameter (default, unit, tooltip and
// reset from ControllerParams{}), the switching function, regressor and ψ̂(0); the digital
// implementation (control period, RK4 substeps, initial state, fractional method); and the Ts
// bound for the current settings. During a run, gain edits are sent to the engine and the
// panel shows whether they were applied or why not.
//
// UI thread only.
#pragma once

#include <QStringList>
#include <QWidget>
#include <optional>

#include "kjosim/controller.h"
#include "kjosim/simulator.h"

class QLabel;

namespace kjosim::ui {

class FieldForm;

class ControllerPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ControllerPanel(QWidget* parent = nullptr);

  ControllerParams params() const;
  /// The run settings of the form written over `base` (duration and continuous come from the
  /// run controls, not from this panel).
  RunSettings runSettings(RunSettings base) const;
  QStringList problems() const;  // "controller.rho: ...", "run.dt_s: ..."
  void setParams(const ControllerParams& params);
  void setRunSettings(const RunSettings& run);
  /// Scenario problems for "controller." / "run." fields, shown inline (prefix removed).
  void setExternalProblems(const QStringList& controller, const QStringList& run);
  /// The Lemma 1 bound of these settings (reachingTimeBound): its value, or "n/a" with the
  /// reason; the full reasoning on hover.
  void setTsBound(const ReachingTimeBound& bound);
  QString tsBoundText() const;
  /// A note about live changes ("Applied at t = 3.2 s", or the refusal).
  void setLiveNote(const QString& text, bool refused);
  /// While a run is active only the gains may change; the run settings are locked.
  void setRunActive(bool active);

  FieldForm* controllerForm() const { return controller_form_; }
  FieldForm* runForm() const { return run_form_; }

 signals:
  void controllerEdited();
  void runSettingsEdited();

 private:
  void updateVisibility();
  FieldForm* controller_form_ = nullptr;
  FieldForm* run_form_ = nullptr;
  QLabel* ts_bound_ = nullptr;
  QLabel* live_note_ = nullptr;
};

}  // namespace kjosim::ui
