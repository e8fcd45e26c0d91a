// "Tune for this patient" (issue 13): the page the Controller tab's button opens in place of
// the gains, so the charts beside it stay in view. It searches the controller's gains for the
// setup of the other tabs with the engine's tuner (engine/tune/tune.h) and never changes a gain by
// itself: the tuned set goes into the Controller tab only on Apply, as one undoable edit.
//
// - What is tuned: the box (TuneBoxEditor: one row per parameter, tick, now, low, high, log or
//   linear), the target RMS error after start-up (default 0.25°), the budget (candidates), the
//   variation set each candidate must also pass (the presets of engine/study/study_presets.h, or
//   none), the seed, and whether the kept set is checked over a 300 s session.
// - Start checks everything first (a bound that is not a number, low not below high, the
//   engine's checkTuneOptions) and refuses with the reasons in words; nothing starts then.
//   While a main run is active Start waits for it (a tuning takes every core).
// - While it searches: a progress bar (candidates of the budget), the runs, the stage and the
//   best RMS error so far and whether that set passes every check, at most ten times a second
//   (TuneRunner, tune_runner.h: its own thread, a mailbox, a UI-thread timer). Cancel stops the
//   search within a fraction of a second and shows the best set found so far.
// - The result: the tuner's words, the gains before and after, the nominal figures before and
//   after (RMS and max error after start-up, peak current, chattering, verdict), the table of
//   every constraint (name, value, limit, margin, ok, with units) and the long-session note.
//   tuningFinished() hands it on for the before/after overlay of the charts.
// - Apply (applyRequested) is offered only for a set that passes every constraint (also after
//   Cancel: the best set so far, when it passes), that differs from the gains now, for the setup
//   as it was when the tuning started, and while no run is active. A result whose setup has
//   changed since is marked stale and Apply is disabled; once applied it says so (Edit > Undo
//   returns to the gains before, and the result is then offered again).
//
// UI thread only.
#pragma once

#include <QString>
#include <QWidget>
#include <memory>
#include <string>
#include <vector>

#include "engine/tune/tune.h"
#include "ui/tune/tune_runner.h"
#include "ui/widgets/tuning_overlay_labels.h"

class QCheckBox;
class QComboBox;
class QFrame;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QSpinBox;
class QTableWidget;

namespace kjosim::ui {

class ControllerPanel;
class RunController;
class ScenarioModel;
class TuneBoxEditor;

/// The overlay label of the tuning's kept set (tuning_overlay_labels.h): kTunedLabel only when
/// it passes every check; a failed or cancelled tuning's best set is not called tuned.
QString tunedRunLabel(const TuneResult& result);

class TunePanel : public QWidget {
  Q_OBJECT

 public:
  explicit TunePanel(ScenarioModel* model, QWidget* parent = nullptr);
  ~TunePanel() override;

  /// A main run is active: Start waits, and Apply too (the setup is locked during a run).
  void setMainRunActive(bool active);
  /// The options the inputs describe now; `problems` (words) is empty when they may start.
  TuneOptions options(QStringList* problems) const;
  /// The result shown (finished or cancelled), or nullptr.
  std::shared_ptr<const FinishedTuning> shown() const { return shown_; }
  /// The setup changed since the shown tuning started (and is not its tuned set applied).
  bool stale() const { return stale_; }
  /// The shown tuned set is what the Controller tab has now.
  bool applied() const { return applied_; }
  TuneRunner* runner() const { return runner_; }

  // --- the widgets (tests, screenshots) ---
  TuneBoxEditor* boxEditor() const { return box_; }
  QLineEdit* targetEdit() const { return target_; }
  QSpinBox* budgetBox() const { return budget_; }
  QComboBox* variationChoice() const { return variations_; }
  QSpinBox* seedBox() const { return seed_; }
  QCheckBox* longSessionCheck() const { return long_session_; }
  QPushButton* startButton() const { return start_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* applyButton() const { return apply_; }
  QPushButton* backButton() const { return back_; }
  QPushButton* resetBoxButton() const { return reset_box_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* progressText() const { return progress_text_; }
  QLabel* refusalText() const { return refusal_; }
  QLabel* resultChip() const { return chip_; }
  QLabel* messageText() const { return message_; }
  QLabel* staleText() const { return stale_note_; }
  QLabel* applyNote() const { return apply_note_; }
  QTableWidget* gainsTable() const { return gains_; }
  QTableWidget* figuresTable() const { return figures_; }
  QTableWidget* constraintTable() const { return constraints_; }

 signals:
  /// Apply: put these gains into the Controller tab (one undoable edit).
  void applyRequested(const kjosim::ControllerParams& params);
  /// A tuning ended with a result to draw (before/after nominal runs).
  void tuningFinished(std::shared_ptr<const kjosim::ui::FinishedTuning> tuning);
  /// "‹ Gains": back to the Controller tab's gains.
  void backRequested();

 private:
  void scenarioChanged();
  void startTuning();
  void onProgress(const TuneProgress& p);
  void syncVariationList();  // the presets that apply to the profile, and none
  void onFinished(std::shared_ptr<const FinishedTuning> tuning);
  void showResult();
  void updateState();  // stale / applied marks, Apply and Start enabled, refusal words
  void apply();

  ScenarioModel* model_;
  TuneRunner* runner_ = nullptr;
  std::shared_ptr<const FinishedTuning> shown_;
  std::string applied_json_;  // the session of the shown base with the tuned gains
  bool stale_ = false;
  bool applied_ = false;
  bool main_run_active_ = false;
  QString start_refusal_;  // why the last Start click did not start ("" when it did)

  QScrollArea* page_scroll_ = nullptr;
  QPushButton* back_ = nullptr;
  QLabel* intro_ = nullptr;
  TuneBoxEditor* box_ = nullptr;
  QPushButton* reset_box_ = nullptr;
  QLineEdit* target_ = nullptr;
  QSpinBox* budget_ = nullptr;
  QComboBox* variations_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QCheckBox* long_session_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QLabel* refusal_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* progress_text_ = nullptr;
  QFrame* result_ = nullptr;
  QLabel* chip_ = nullptr;
  QLabel* headline_ = nullptr;
  QLabel* message_ = nullptr;
  QLabel* stale_note_ = nullptr;
  QTableWidget* gains_ = nullptr;
  QTableWidget* figures_ = nullptr;
  QTableWidget* constraints_ = nullptr;
  std::vector<QLabel*> headings_;  // of the three tables: shown with a result
  QLabel* switching_note_ = nullptr;
  QPushButton* apply_ = nullptr;
  QLabel* apply_note_ = nullptr;
};

/// Adds the tuning page to the Controller tab and wires it to the window: the model's setup,
/// the main run's state, Apply into the Controller tab (ControllerPanel::replaceParams, one
/// step of the edit history), and each finished tuning's nominal runs drawn on the charts as
/// the comparisons "before tuning" and "tuned" (RunController::addComparison).
TunePanel* addTunePage(ControllerPanel* controller, ScenarioModel* model, RunController* run);

}  // namespace kjosim::ui
