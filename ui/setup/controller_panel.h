// Controller panel: the control laws of the table (engine/control/control_law.h) with every
// parameter (default, unit, tooltip and reset from ControllerParams{}); only the rows the chosen
// law reads are shown (its row of the table), e.g. the switching function, regressor and ψ̂(0); the
// digital implementation (control period, RK4 substeps, initial state, fractional method); and the
// Ts bound for the current settings. During a run a gain edit is a deliberate act: it is sent to
// the engine only on Enter, on leaving the field, on picking a choice or with the Apply button,
// never keystroke by keystroke; the panel says what is pending, applied, or refused and why.
// "Tune for this patient…" opens the tuning page (setTunePage, tune_panel.h) in the tab in
// place of the gains; replaceParams() is how a tuned set comes in: one edit of the setup.
//
// UI thread only.
#pragma once

#include <QStringList>
#include <QWidget>
#include <optional>

#include <vector>

#include "engine/control/controller.h"
#include "engine/control/controller_changes.h"
#include "engine/run/simulator.h"

class QLabel;
class QPushButton;
class QStackedWidget;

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
  /// The gains replaced as one edit of the setup (a tuned set applied): the form shows
  /// `params`, then paramsReplaced() (the edit history records one step) and controllerEdited().
  void replaceParams(const ControllerParams& params);
  /// The page "Tune for this patient…" shows in the tab (the panel takes it; once).
  void setTunePage(QWidget* page);
  /// The tuning page instead of the gains (false: back to the gains).
  void showTunePage(bool shown);
  bool tunePageShown() const;
  QPushButton* tuneButton() const { return tune_; }
  void setRunSettings(const RunSettings& run);
  /// Scenario problems for "controller." / "run." fields, shown inline (prefix removed).
  void setExternalProblems(const FieldProblems& controller, const FieldProblems& run);
  /// The Lemma 1 bound of these settings (reachingTimeBound): its value, or "n/a" with the
  /// reason; the full reasoning on hover.
  void setTsBound(const ReachingTimeBound& bound);
  QString tsBoundText() const;
  /// A note about live changes ("Applied at t = 3.2 s", or the refusal).
  void setLiveNote(const QString& text, bool refused);
  /// While a run is active only the gains may change; the run settings are locked. Starting a
  /// run takes the form's gains as the ones in force.
  void setRunActive(bool active);
  /// Edited gains not yet sent to the running session (empty when none or no run).
  std::vector<ControllerChange> pendingChanges() const;
  /// Sends the pending edits (what Enter, focus-out and Apply do while a run is active).
  void applyPending();
  QPushButton* applyButton() const { return apply_; }

  FieldForm* controllerForm() const { return controller_form_; }
  FieldForm* runForm() const { return run_form_; }

 signals:
  void controllerEdited();
  /// replaceParams(): the gains were replaced from outside the form, as one edit.
  void paramsReplaced();
  void runSettingsEdited();
  /// While a run is active: the user confirmed these changes (t_s unset: the engine stamps it).
  void changesCommitted(const std::vector<kjosim::ControllerChange>& changes);

 private:
  void updateVisibility();
  FieldForm* controller_form_ = nullptr;
  FieldForm* run_form_ = nullptr;
  QLabel* ts_bound_ = nullptr;
  QWidget* live_box_ = nullptr;  // live_note_ and apply_, shown while a run is active
  QLabel* live_note_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* tune_ = nullptr;
  QStackedWidget* pages_ = nullptr;
  QWidget* tune_page_ = nullptr;
  bool run_active_ = false;
  ControllerParams in_force_;  // the gains last sent to the running session
};

}  // namespace kjosim::ui
