// The main window: setup tabs (patient, exercise, controller, compare) beside the live charts
// and metrics, run controls in the tool bar. It wires one Scenario from the panels, validates it
// on every edit (Start is disabled with the reason while anything is invalid), runs it on the
// EngineBridge's thread and drains the sample ring on a 30 Hz frame timer into a bounded
// RunHistory for the charts, while the full-rate rows go to a CSV recording on disk.
//
// UI thread only. Closing the window stops and joins the engine and comparison threads.
#pragma once

#include <QElapsedTimer>
#include <QList>
#include <QMainWindow>
#include <QString>
#include <QTimer>
#include <array>
#include <memory>
#include <vector>

#include "kjosim/io.h"
#include "kjosim/simulator.h"
#include "kjosim/ui/charts_panel.h"
#include "kjosim/ui/compare.h"
#include "kjosim/ui/engine_bridge.h"
#include "kjosim/ui/recording_recovery.h"
#include "kjosim/ui/run_history.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLockFile;
class QPushButton;
class QSplitter;
class QTabWidget;
class QToolButton;

namespace kjosim::ui {

class ControllerPanel;
class EditHistory;
class MetricsPanel;
class ProblemBanner;
class VerdictBanner;
class SessionDocument;
class ProfilePanel;
class TrajectoryPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  static constexpr int kFrameInterval_ms = 40;  // 25 Hz redraw

  struct Options {
    ProfileDirs dirs;
    QString recordings_dir;         // full-rate CSV recordings of the runs
    bool remember_settings = true;  // restore and save window state with QSettings
    bool confirm_close = true;      // ask before closing with unsaved edits or a paused run
  };
  explicit MainWindow(const Options& options, QWidget* parent = nullptr);
  ~MainWindow() override;

  // --- scenario ---
  /// The scenario the panels describe now (may be invalid: see scenarioProblems()).
  Scenario scenario() const;
  /// Everything that keeps Start disabled, one line each ("profile.patient.height_m: ...").
  QStringList scenarioProblems() const { return problems_; }
  void setScenario(const Scenario& scenario, const QString& origin);
  bool selectProfile(const QString& name_or_path, QString* error);
  bool loadTrajectoryFile(const QString& path, QString* error);
  bool loadSessionFile(const QString& path, QString* error);
  bool saveSessionFile(const QString& path, QString* error);
  /// The last run as a session: its starting setup plus every change applied during it, so
  /// kjosim-cli run --session reproduces it (File > Save run as session).
  bool saveRunAsSession(const QString& path, QString* error);
  /// The setup now is the starting point: nothing to undo, not modified (after the command line).
  void markSetupUnmodified();
  /// Scripted quits (--quit-after) close without asking.
  void setConfirmClose(bool confirm) { options_.confirm_close = confirm; }
  EditHistory* editHistory() const { return edit_history_; }
  SessionDocument* document() const { return document_; }

  // --- run controls (what the buttons and shortcuts do) ---
  void startRun();
  void togglePause();
  void singleStep();
  void emergencyStop();
  void resetRun();
  /// 0 = max.
  void setSpeedFactor(double factor);
  void setContinuous(bool continuous);
  void setDuration_s(double duration_s);
  void requestComparison(ControllerType type, SwitchingFunction switching);
  void clearComparisons();
  bool exportCsv(const QString& path, QString* error);
  bool exportChartPng(ChartId id, const QString& path);
  bool exportAllChartsPng(const QString& path);
  /// "patient", "exercise", "controller" or "compare".
  bool showTab(const QString& name);

  // --- for tests and scripted checks ---
  EngineBridge& bridge() { return bridge_; }
  ChartsPanel* charts() const { return charts_; }
  MetricsPanel* metricsPanel() const { return metrics_panel_; }
  VerdictBanner* verdictBanner() const { return verdict_banner_; }
  ProfilePanel* profilePanel() const { return profile_panel_; }
  TrajectoryPanel* trajectoryPanel() const { return trajectory_panel_; }
  ControllerPanel* controllerPanel() const { return controller_panel_; }
  ComparePanel* comparePanel() const { return compare_panel_; }
  QAction* startAction() const { return start_; }
  QAction* pauseAction() const { return pause_; }
  QAction* stepAction() const { return step_; }
  QAction* stopAction() const { return stop_; }
  QAction* resetAction() const { return reset_; }
  const RunHistory& history() const { return history_; }
  int overlayCount() const { return overlays_.size(); }
  QString problemBannerText() const;
  /// The run notice under the problem banner (emergency stop, falling behind real time), or "".
  QString runNoticeText() const;
  /// The offer for a recording left by an interrupted session, or "" when none is pending.
  QString recoveryBannerText() const;
  /// What the banner's buttons do: keep the pending recording as CSV / delete it; then the next.
  bool keepInterruptedRecording(QString* kept_path, QString* error);
  bool discardInterruptedRecording(QString* error);
  /// Frames actually redrawn since the window was created, and over which wall time.
  long long framesDrawn() const { return frames_drawn_; }
  /// Frames per second over the last ~5 s of drawing (0 when fewer than two frames).
  double recentRedrawRate_Hz() const;
  double framesElapsed_s() const { return frame_clock_.elapsed() / 1000.0; }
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
  void buildToolBar();
  void buildMenus();
  void validate();
  void onStateChanged(EngineBridge::State state);
  void onComparisonFinished();
  void onControllerEdited();
  void updateActions();
  void updateMetrics();
  void updateCompareTable();
  void saveSettings();
  void restoreSettings();
  QString newRecordingPath();
  void removeRecording();
  void updateRunNotice();
  void showNextRecovery();
  bool confirmClose();
  void openRecent(int kind, const QString& path);

  Options options_;
  EngineBridge bridge_;
  CompareRunner compare_runner_;
  RunHistory history_;
  std::vector<Sample> drained_;
  QList<Overlay> overlays_;
  QList<RunMetrics> overlay_metrics_;
  QString main_label_;
  RunSettings run_settings_;  // of the current/last run
  QString recording_;
  std::unique_ptr<QLockFile> recording_lock_;  // held while recording_ is ours
  QList<PartialRecording> interrupted_;        // found at startup, offered one at a time
  QString stop_notice_;                        // until the next start or reset
  QString lag_notice_;                         // while the engine falls behind
  QStringList problems_;
  bool has_run_ = false;
  bool first_start_ = false;
  EngineBridge::State shown_state_ = EngineBridge::State::Idle;
  bool validating_ = false;

  QTimer frame_timer_;
  QElapsedTimer frame_clock_;
  QElapsedTimer metrics_clock_;
  long long frames_drawn_ = 0;
  std::array<qint64, 256> frame_times_ms_{};  // ring of the last frames' times

  QTabWidget* tabs_ = nullptr;
  QSplitter* splitter_ = nullptr;
  ProfilePanel* profile_panel_ = nullptr;
  TrajectoryPanel* trajectory_panel_ = nullptr;
  ControllerPanel* controller_panel_ = nullptr;
  ComparePanel* compare_panel_ = nullptr;
  ChartsPanel* charts_ = nullptr;
  MetricsPanel* metrics_panel_ = nullptr;
  ProblemBanner* banner_ = nullptr;
  VerdictBanner* verdict_banner_ = nullptr;
  QLabel* run_notice_ = nullptr;
  QWidget* recovery_bar_ = nullptr;
  QLabel* recovery_label_ = nullptr;
  QPushButton* recovery_keep_ = nullptr;
  QPushButton* recovery_restore_ = nullptr;
  QLabel* time_label_ = nullptr;
  QLabel* state_label_ = nullptr;
  QComboBox* speed_ = nullptr;
  QDoubleSpinBox* duration_ = nullptr;
  QCheckBox* continuous_ = nullptr;
  QToolButton* stop_button_ = nullptr;
  QAction* start_ = nullptr;
  QAction* pause_ = nullptr;
  QAction* step_ = nullptr;
  QAction* stop_ = nullptr;
  QAction* reset_ = nullptr;
  QAction* open_session_ = nullptr;
  QAction* save_session_ = nullptr;
  QAction* save_session_as_ = nullptr;
  QAction* export_csv_ = nullptr;
  QAction* export_png_ = nullptr;
  QAction* save_run_session_ = nullptr;
  std::vector<ControllerChange> schedule_;  // controller_changes of a loaded session
  EditHistory* edit_history_ = nullptr;
  SessionDocument* document_ = nullptr;
};

/// Loads the bundled style sheet and resources; call once after the QApplication exists.
void installStyle();

}  // namespace kjosim::ui
