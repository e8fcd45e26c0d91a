// The Rehearse tab (issue 11): the exercise as set up in the other tabs, run over a population of
// likely variations of the patient, judged run by run, and the verdict first, in plain words.
//
// - What varies: a preset of engine/study/study_presets.h or "custom" (a tickable row with its
//   ± % for every numeric profile field, from the schema walk; the labels are labels.cpp's). A
//   preset is listed only when it applies to the patient's profile (presetApplies: "identified
//   uncertainty" once the profile carries an identification; a note says so otherwise). What
//   the preset cannot vary for this profile (a derived or zero value, a field of another
//   human-torque mode) is listed with the study reader's reason (prepareStudy()).
// - Run builds the Study from the ScenarioModel's scenario (checked by the study reader) and
//   runs it with a StudyRunner on every core; a progress bar with runs done / total and the time
//   left, and Cancel. The UI thread never waits for the study.
// - The verdict: a chip in the run verdict banner's colours (✔ OK / ⚠ CAUTION / ✖ NOT OK) and
//   the engine's words (studyVerdictWords), the runs and the time it took under it.
// - "Open worst case" puts the worst member's scenario (memberScenario) into the setup tabs like
//   a loaded session (undoable) and shows the Patient tab.
// - An invalid scenario, a continuous run or a main run in progress keep Run disabled, with the
//   reason in words. An edit of the scenario after a study marks its result "stale".
// - Results view: resultsSlot() / setResultsView() take the charts and tables of the results
//   (StudyResultsView), shown under the verdict once a study has finished; studyFinished() hands
//   each finished (not cancelled) study to it.
//
// UI thread only.
#pragma once

#include <QString>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "engine/study/study_presets.h"
#include "ui/rehearse/study_runner.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFrame;
class QLabel;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QSpinBox;
class QTabWidget;
class QVBoxLayout;

namespace kjosim::ui {

class RehearseFieldList;
class RunController;
class ScenarioModel;
class ScenarioViews;

/// The plan line under the choice: what varies for this patient by name, then how many fields of
/// the choice do not apply and why, grouped ("Varied for this patient: 8 fields (body mass,
/// ...). Not varied: 8 of the 16 fields of this choice, as they do not apply to this patient:
/// 4 worked out by the profile from others (shank mass, ...); ...").
QString rehearsalPlanWords(const PreparedStudy& prepared);

class RehearsePanel : public QWidget {
  Q_OBJECT

 public:
  explicit RehearsePanel(ScenarioModel* model, QWidget* parent = nullptr);
  ~RehearsePanel() override;

  /// Where the results view goes (under the verdict); empty until setResultsView().
  QVBoxLayout* resultsSlot() const { return results_slot_; }
  /// Puts `view` into the results slot (the panel takes it); hidden until a study has finished.
  void setResultsView(QWidget* view);
  /// A main run is active: Run and Open worst case wait for it (a study takes every core, and
  /// the setup cannot change during a run).
  void setMainRunActive(bool active);

  /// The study the inputs describe now, applied to the model's scenario.
  PreparedStudy prepared() const;
  /// The study shown (finished, or cancelled), or nullptr.
  std::shared_ptr<const FinishedStudy> shown() const { return shown_; }
  /// The scenario changed since the shown study was started.
  bool stale() const { return stale_; }
  StudyRunner* runner() const { return runner_; }

  // --- the widgets (tests, screenshots) ---
  QComboBox* presetChoice() const { return preset_; }
  /// Why a preset is not listed for this profile (the identified one), hidden when all are.
  QLabel* presetNote() const { return preset_note_; }
  QSpinBox* membersBox() const { return members_; }
  QSpinBox* seedBox() const { return seed_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* worstCaseButton() const { return worst_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* progressText() const { return progress_text_; }
  /// Why Run is disabled, or what is not varied (words).
  QLabel* planText() const { return plan_; }
  QLabel* refusalText() const { return refusal_; }
  QLabel* verdictChip() const { return chip_; }
  QLabel* verdictText() const { return verdict_words_; }
  QLabel* verdictContext() const { return verdict_context_; }
  QLabel* staleText() const { return stale_note_; }
  /// The custom row of a profile field ("patient.body_mass_kg"), or nullptr.
  QCheckBox* customCheck(const QString& path) const;
  QDoubleSpinBox* customPercent(const QString& path) const;

 signals:
  /// A study ran to its end (not emitted for a cancelled one): for the results view, e.g.
  /// connect(panel, &RehearsePanel::studyFinished, view, &StudyResultsView::showResults).
  void studyFinished(std::shared_ptr<const kjosim::ui::FinishedStudy> study);
  /// "Open worst case": show this scenario in the setup tabs (origin: where it came from).
  void openScenarioRequested(const kjosim::Scenario& scenario, const QString& origin);
  /// "Replay in the leg view": play this scenario (the worst case) back in the Leg tab.
  void replayScenarioRequested(const kjosim::Scenario& scenario, const QString& label);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void presetChosen();
  void syncPresetList();  // the presets that apply to the profile, the choice kept if it still does
  void scenarioChanged();
  void refreshPlan();  // what varies, what not and why, whether Run may start
  void startStudy();
  void onProgress(long long done, long long total);
  void onFinished(std::shared_ptr<const FinishedStudy> study);
  void showIdleVerdict(const QString& text);
  void showStudyVerdict();
  void updateStale();
  /// The worst member of the study shown, its varied values rounded as the panel prints them;
  /// none while a main run is active or without a (finished) study.
  struct WorstCase {
    Scenario scenario;
    QString origin;  // the words "Open worst case" shows with it
    QString label;   // "Worst case 17 of the rehearsal"
  };
  std::optional<WorstCase> worstCase() const;
  void openWorstCase();
  std::vector<PresetVariation> chosenVariations() const;
  bool chosenSpasmSeeds() const;
  void updateButtons();

  ScenarioModel* model_;
  StudyRunner* runner_ = nullptr;
  std::shared_ptr<const FinishedStudy> shown_;
  std::string studied_json_;  // the session of the shown study's base scenario
  std::string worst_json_;    // the session of the worst case opened from it ("" if none)
  bool stale_ = false;
  bool plan_dirty_ = true;
  bool plan_ok_ = false;
  bool main_run_active_ = false;
  std::string last_preset_;  // the token chosen before the current one

  QComboBox* preset_ = nullptr;
  QLabel* preset_note_ = nullptr;
  QLabel* description_ = nullptr;
  QLabel* plan_ = nullptr;
  RehearseFieldList* fields_ = nullptr;  // the custom list
  QScrollArea* page_scroll_ = nullptr;
  QSpinBox* members_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* progress_text_ = nullptr;
  QLabel* refusal_ = nullptr;
  QFrame* verdict_ = nullptr;
  QLabel* chip_ = nullptr;
  QLabel* verdict_words_ = nullptr;
  QLabel* verdict_context_ = nullptr;
  QPushButton* worst_ = nullptr;
  QPushButton* replay_ = nullptr;
  QLabel* worst_values_ = nullptr;  // the worst member's varied values
  QLabel* stale_note_ = nullptr;
  QWidget* results_host_ = nullptr;
  QVBoxLayout* results_slot_ = nullptr;
};

/// Adds the Rehearse tab at the end of `tabs` (after Compare) and wires it to the window: the
/// model's scenario, the main run's state (RunController::stateChanged), and "Open worst case"
/// into the setup tabs through `views` (like File > Open session, but undoable), then the
/// Patient tab (index 0) is shown.
RehearsePanel* addRehearseTab(QTabWidget* tabs, ScenarioModel* model, ScenarioViews* views,
                              RunController* run);

}  // namespace kjosim::ui
