// The main window: setup tabs (patient, exercise, controller, compare) beside the live charts
// and metrics, run controls in the tool bar. It builds the widgets and wires them: the setup
// panels are views of one ScenarioModel (checked once per edit; Start is disabled with the
// reason while anything is invalid), the run, its recording, the comparisons and the recovery
// of an interrupted session belong to a RunController, whose rows a 25 Hz frame timer drains
// into the charts; SetupFiles opens and saves the session files.
//
// UI thread only. Closing the window stops and joins the engine and comparison threads.
#pragma once

#include <QMainWindow>
#include <QString>
#include <QTimer>

#include "engine/io/io.h"
#include "engine/run/simulator.h"
#include "ui/run/charts_panel.h"
#include "ui/run/compare.h"
#include "ui/run/engine_bridge.h"
#include "ui/run/recovery_bar.h"
#include "ui/run/run_controller.h"
#include "ui/run/run_history.h"
#include "ui/setup/scenario_model.h"
#include "ui/setup/scenario_views.h"
#include "ui/widgets/frame_meter.h"
#include "ui/window/protocol_tab.h"
#include "ui/window/setup_files.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSplitter;
class QTabWidget;

namespace kjosim::ui {

class ControllerPanel;
class EditHistory;
class LegPanel;
class MetricsPanel;
class ProblemBanner;
class ProfilePanel;
class RunToolBar;
class SessionDocument;
class TrajectoryPanel;
class VerdictBanner;
class ViewModeSwitch;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  static constexpr int kFrameInterval_ms = 40;  // 25 Hz redraw

  struct Options {
    ProfileDirs dirs;
    QString recordings_dir;         // full-rate CSV recordings of the runs
    bool remember_settings = true;  // restore and save window state (settingsFilePath())
    bool save_settings = true;      // false: restore but write nothing (a scripted run)
    bool confirm_close = true;      // ask before closing or opening a session over unsaved edits
  };
  explicit MainWindow(const Options& options, QWidget* parent = nullptr);
  ~MainWindow() override;

  // --- scenario ---
  /// The scenario the panels describe now (may be invalid: see scenarioProblems()).
  Scenario scenario() const { return model_->scenario(); }
  /// Everything that keeps Start disabled, one line each ("profile.patient.height_m: ...").
  QStringList scenarioProblems() const { return model_->problems(); }
  ScenarioModel* scenarioModel() const { return model_; }
  void setScenario(const Scenario& scenario, const QString& origin) {
    views_->show(scenario, origin, "Restore the setup");
  }
  bool selectProfile(const QString& name_or_path, QString* error) {
    return files_->selectProfile(name_or_path, error);
  }
  bool loadTrajectoryFile(const QString& path, QString* error) {
    return files_->loadTrajectoryFile(path, error);
  }
  bool loadSessionFile(const QString& path, QString* error) {
    return files_->loadSessionFile(path, error);
  }
  bool saveSessionFile(const QString& path, QString* error) {
    return files_->saveSessionFile(path, error);
  }
  /// The last run as a session: its starting setup plus every change applied during it, so
  /// kjosim-cli run --session reproduces it (File > Save run as session).
  bool saveRunAsSession(const QString& path, QString* error) {
    return run_->saveRunAsSession(path, error);
  }
  /// The setup now is the starting point: nothing to undo, not modified (after the command line).
  void markSetupUnmodified();
  /// Scripted quits (--quit-after) close without asking.
  void setConfirmClose(bool confirm) {
    options_.confirm_close = confirm;
    files_->setConfirm(confirm);
  }
  EditHistory* editHistory() const { return edit_history_; }
  SessionDocument* document() const { return document_; }

  // --- run controls (what the buttons and shortcuts do) ---
  void startRun();
  void togglePause() { run_->togglePause(); }
  void singleStep();
  void emergencyStop();
  void resetRun();
  /// 0 = max. For this run only: the speed the settings keep is the one the user picks.
  void setSpeedFactor(double factor);
  void setContinuous(bool continuous);
  void setDuration_s(double duration_s);
  void requestComparison(ControllerType type, SwitchingFunction switching) {
    run_->requestComparison(type, switching);
  }
  void clearComparisons() { run_->clearComparisons(); }
  bool exportCsv(const QString& path, QString* error) { return files_->exportCsv(path, error); }
  bool exportChartPng(ChartId id, const QString& path);
  bool exportAllChartsPng(const QString& path);
  /// "patient", "exercise", "controller", "leg", "compare", "rehearse" or "protocol". For this
  /// start only: the settings keep the tab shown when the window closes only if it changed since.
  bool showTab(const QString& name);

  // --- for tests and scripted checks ---
  RunController* runController() const { return run_; }
  EngineBridge& bridge() { return run_->bridge(); }
  ChartsPanel* charts() const { return charts_; }
  MetricsPanel* metricsPanel() const { return metrics_panel_; }
  VerdictBanner* verdictBanner() const { return verdict_banner_; }
  ProfilePanel* profilePanel() const { return profile_panel_; }
  TrajectoryPanel* trajectoryPanel() const { return trajectory_panel_; }
  ControllerPanel* controllerPanel() const { return controller_panel_; }
  ComparePanel* comparePanel() const { return compare_panel_; }
  const ProtocolTab& protocolTab() const { return protocol_; }
  /// The Clinical / Engineering view switch (view_mode.h).
  ViewModeSwitch* viewMode() const { return view_mode_; }
  QAction* startAction() const { return start_; }
  QAction* pauseAction() const { return pause_; }
  QAction* stepAction() const { return step_; }
  QAction* stopAction() const { return stop_; }
  QAction* resetAction() const { return reset_; }
  const RunHistory& history() const { return run_->history(); }
  int overlayCount() const { return static_cast<int>(run_->comparisons().size()); }
  QString problemBannerText() const;
  /// The run notice under the problem banner (emergency stop, falling behind real time), or "".
  QString runNoticeText() const;
  /// The offer for a recording left by an interrupted session, or "" when none is pending.
  QString recoveryBannerText() const { return recovery_bar_->text(); }
  /// What the banner's buttons do: keep the pending recording as CSV / delete it; then the next.
  bool keepInterruptedRecording(QString* kept_path, QString* error) {
    return run_->keepInterrupted(kept_path, error);
  }
  bool discardInterruptedRecording(QString* error) { return run_->discardInterrupted(error); }
  /// Frames actually redrawn since the window was created, and over which wall time.
  long long framesDrawn() const { return frames_.count(); }
  /// Frames per second over the last ~5 s of drawing (0 when fewer than two frames).
  double recentRedrawRate_Hz() const { return frames_.recentRate_Hz(); }
  double framesElapsed_s() const { return frames_.elapsed_s(); }
  /// No saved window state was found (show it maximized).
  bool firstStart() const { return first_start_; }
  /// Forces one frame now (drain + redraw), as the timer would.
  void processFrame();

 signals:
  void runEnded(kjosim::ui::EngineBridge::State state);
  void comparisonFinished(const QString& label);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void beginRun(bool paused);
  void buildActions();
  void buildMenus();
  void connectRun();
  void onProblemsChanged();
  void onStateChanged(EngineBridge::State state);
  void updateActions();
  void updateMetrics();
  void refreshOverlays();  // the comparisons and the Leg tab's replay over the charts
  void updateCompareTable() { compare_panel_->setColumns(run_->compareColumns()); }
  void showStatus(const QString& text, int timeout_ms);

  Options options_;
  RunController* run_ = nullptr;    // the run, its recording, comparisons, recovery
  ScenarioModel* model_ = nullptr;  // the scenario and its problems; the panels are its views
  ScenarioViews* views_ = nullptr;  // panels <-> model
  SetupFiles* files_ = nullptr;     // session files, recent files, export
  bool first_start_ = false;
  // The speed and tab the settings had, while an option of this run (setSpeedFactor, showTab)
  // shows another and the user has not chosen since; -1: save what is shown.
  int kept_speed_index_ = -1;
  int kept_tab_ = -1;

  QTimer frame_timer_;
  FrameMeter frames_;
  QElapsedTimer metrics_clock_;

  QTabWidget* tabs_ = nullptr;
  QSplitter* splitter_ = nullptr;
  ProfilePanel* profile_panel_ = nullptr;
  TrajectoryPanel* trajectory_panel_ = nullptr;
  ControllerPanel* controller_panel_ = nullptr;
  ComparePanel* compare_panel_ = nullptr;
  LegPanel* leg_panel_ = nullptr;
  ChartsPanel* charts_ = nullptr;
  MetricsPanel* metrics_panel_ = nullptr;
  ProblemBanner* banner_ = nullptr;
  VerdictBanner* verdict_banner_ = nullptr;
  QLabel* run_notice_ = nullptr;
  RecoveryBar* recovery_bar_ = nullptr;
  RunToolBar* tool_bar_ = nullptr;
  QComboBox* speed_ = nullptr;
  QDoubleSpinBox* duration_ = nullptr;
  QCheckBox* continuous_ = nullptr;
  QAction* start_ = nullptr;
  QAction* pause_ = nullptr;
  QAction* step_ = nullptr;
  QAction* stop_ = nullptr;
  QAction* reset_ = nullptr;
  QAction* export_png_ = nullptr;
  EditHistory* edit_history_ = nullptr;
  SessionDocument* document_ = nullptr;
  ProtocolTab protocol_;
  ViewModeSwitch* view_mode_ = nullptr;
};

/// Loads the bundled style sheet and resources and installs the keyboard rules
/// (ui/widgets/keyboard_rules.h); call once after the QApplication exists (window_chrome.cpp).
void installStyle();

}  // namespace kjosim::ui
