// "Identify from a recording…" (the Patient tab, issue 26): open a recording, see the knee angle
// and the current over time, pick the time window (the spin boxes, or a drag across either chart;
// a double-click takes the whole recording), press Fit. The fit runs in the background
// (IdentifyRunner); past 0.3 s a busy bar and Cancel show. Its result (IdentifyResults) offers
// "Save as profile…" (the session's profile with the estimates as its overrides and the
// identification record, written with the profile writer) and "Use for this patient" (the same
// profile put into the Patient tab as one edit: Edit > Undo takes it back). The base profile is
// the session's at the time of the fit.
//
// UI thread only.
#pragma once

#include <QDialog>
#include <QTimer>
#include <memory>
#include <optional>

#include "engine/identify/identify.h"
#include "engine/io/io.h"

class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace kjosim::ui {

class IdentifyResults;
class IdentifyRunner;
class LiveChart;
class ProfilePanel;
class RecordingPicker;
class ScenarioModel;
class ScenarioViews;

class IdentifyDialog : public QDialog {
  Q_OBJECT

 public:
  IdentifyDialog(ScenarioModel* model, ScenarioViews* views, ProfilePanel* profile,
                 const ProfileDirs& dirs, QWidget* parent = nullptr);
  ~IdentifyDialog() override;

  RecordingPicker* picker() const { return picker_; }
  IdentifyResults* results() const { return results_; }
  IdentifyRunner* runner() const { return runner_; }
  /// The profile the last fit made (the base with the estimates), if it succeeded.
  const std::optional<Profile>& identified() const { return identified_; }
  /// Saves identified() to `path` (what Save as profile… does after its file dialog).
  QString saveIdentified(const QString& path);

 signals:
  /// A fit ended (shown already): tests wait for it.
  void fitFinished();

 private:
  void showRecording(std::shared_ptr<const Recording> recording);
  void showWindow();
  void setWindow(double t0_s, double t1_s);
  void startFit();
  void onFinished(const IdentifyOutcome& outcome);
  void useForPatient();
  void saveAs();
  void updateButtons();

  ScenarioModel* model_;
  ScenarioViews* views_;
  ProfilePanel* profile_;
  ProfileDirs dirs_;
  RecordingPicker* picker_ = nullptr;
  LiveChart* angle_chart_ = nullptr;
  LiveChart* current_chart_ = nullptr;
  int angle_trace_ = -1, current_trace_ = -1;
  QDoubleSpinBox* from_ = nullptr;
  QDoubleSpinBox* to_ = nullptr;
  QPushButton* fit_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* busy_bar_ = nullptr;
  QLabel* busy_text_ = nullptr;
  IdentifyResults* results_ = nullptr;
  QPushButton* save_ = nullptr;
  QPushButton* use_ = nullptr;
  QLabel* action_note_ = nullptr;
  IdentifyRunner* runner_ = nullptr;
  QTimer quiet_;  // shows the busy bar once a fit has run kQuietFor
  std::shared_ptr<const Recording> recording_;
  Profile base_;                       // the session's profile when Fit was pressed
  std::optional<Profile> identified_;  // of the last successful fit
};

}  // namespace kjosim::ui
