// The run, without widgets: starts, pauses, steps, stops and resets the EngineBridge's run of a
// Scenario; owns the full-rate CSV recording of the run (its file, its lock that tells other
// instances it is live, the setup written beside it), the bounded RunHistory the charts read,
// the notices about the run (emergency stop, falling behind real time), the comparison runs
// (CompareRunner) and their metrics, the export of the recording, and the recordings an
// interrupted session left behind (offered one at a time for keeping, saving or discarding).
//
// UI thread only: a QObject living there. The engine and comparison threads never call it; their
// results arrive through EngineBridge's and CompareRunner's queued notices. The window (or a
// test, headless) drives it and listens to its signals; drain() is what a frame timer calls.
#pragma once

#include <QList>
#include <QLockFile>
#include <QObject>
#include <QPair>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "engine/io/io.h"
#include "engine/run/simulator.h"
#include "ui/run/compare.h"
#include "ui/run/engine_bridge.h"
#include "ui/run/recording_recovery.h"
#include "ui/run/run_history.h"

namespace kjosim::ui {

class RunController : public QObject {
  Q_OBJECT

 public:
  using State = EngineBridge::State;
  static constexpr int kMaxComparisons = 3;  // the charts' overlays

  /// A finished comparison run, drawn over the main run.
  struct Comparison {
    std::shared_ptr<const RunHistory> history;
    QString label;  // "ITSMC, sign"
    RunMetrics metrics;
  };

  /// `recordings_dir`: where the full-rate recordings go (created on the first run); the
  /// recordings of an interrupted session found there are offered (interrupted()).
  explicit RunController(const QString& recordings_dir, QObject* parent = nullptr);
  ~RunController() override;  // stops and joins the run, removes its recording

  EngineBridge& bridge() { return bridge_; }
  const EngineBridge& bridge() const { return bridge_; }
  State state() const { return bridge_.state(); }
  bool active() const { return bridge_.runActive(); }
  /// A run was started since the last reset (its rows, recording and metrics are there).
  bool hasRun() const { return has_run_; }
  const RunHistory& history() const { return history_; }
  /// The controller of the main run, "FFOASMC, sign" (for legends and the compare table).
  QString mainLabel() const { return main_label_; }
  /// The run settings of the current / last run.
  const RunSettings& runSettings() const { return run_settings_; }
  /// Emergency stop and lag notices, one per line; "" when none.
  QString runNotice() const;
  QString stopNotice() const { return stop_notice_; }
  /// The full-rate recording of the current / last run ("" when none).
  QString recordingPath() const { return recording_; }

  // --- the run ---
  /// Starts `scenario` (already checked; with a protocol, fitRunToProtocol-ed) at `speed` (0 =
  /// max), paused at t = 0 if asked: the previous run, its recording and the comparisons are
  /// dropped. "" or why it did not start.
  QString start(const Scenario& scenario, double speed, bool paused);
  void togglePause();
  /// One control step (the run must be paused).
  void step();
  /// Ends the active run now (current 0 A); false when no run was active.
  bool emergencyStop();
  /// Back to no run: stops it, deletes its recording, clears the rows and comparisons.
  void reset();
  void setSpeed(double factor) { bridge_.setSpeed(factor); }
  /// Moves the rows the engine produced since the last call into history(); true if any. Also
  /// updates the lag notice. Call it at the frame rate.
  bool drain();

  // --- comparisons ---
  /// Runs what the main run ran (with the gains in force) with another controller, as far as
  /// the main run got. False (nothing started) without a main run or while one is computing.
  bool requestComparison(ControllerType type, SwitchingFunction switching);
  bool comparing() const { return compare_runner_.busy(); }
  /// A run made elsewhere (the tuning's before and after, tune_panel.h) drawn and tabled as a
  /// comparison: it replaces a comparison of the same label, else the oldest goes beyond
  /// kMaxComparisons. Emits comparisonsChanged() and comparisonFinished() like a comparison run.
  void addComparison(const Comparison& comparison);
  void clearComparisons();
  const QList<Comparison>& comparisons() const { return comparisons_; }
  /// The compare table: the main run (judged with its emergency stop), then the comparisons.
  QList<QPair<QString, RunMetrics>> compareColumns() const;

  // --- files ---
  /// Copies the full-rate recording (SI units) to `path` atomically; the run must not be running.
  bool exportCsv(const QString& path, QString* error);
  /// The last run as a session: its starting setup plus every change applied during it.
  bool saveRunAsSession(const QString& path, QString* error);

  // --- recordings of an interrupted session ---
  const QList<PartialRecording>& interrupted() const { return interrupted_; }
  /// Keeps the first pending one as CSV next to it / saves it as `path` / deletes it; then the
  /// next one is pending.
  bool keepInterrupted(QString* kept_path, QString* error);
  bool saveInterruptedAs(const QString& path, QString* error);
  bool discardInterrupted(QString* error);
  /// The setup of the first pending one (loaded with `dirs`), or why not.
  std::optional<Scenario> interruptedScenario(const ProfileDirs& dirs, QString* error) const;

 signals:
  /// The bridge's state now (each change once; queued notices older than a direct stop are
  /// dropped).
  void stateChanged(kjosim::ui::EngineBridge::State state);
  void runNoticeChanged(const QString& text);
  /// The rows drain() just moved into history(), in time order (emitted only when there are any).
  void rowsDrained(const std::vector<kjosim::Sample>& rows);
  /// The comparisons were added to or cleared.
  void comparisonsChanged();
  /// comparing() changed.
  void comparingChanged();
  /// A comparison was added (`fault`: how it ended early, or "").
  void comparisonFinished(const QString& label, const QString& fault);
  /// A comparison could not run.
  void comparisonFailed(const QString& error);
  void interruptedChanged();
  /// What became of the gains committed during the run: applied at t, or refused and why.
  void liveChangeNote(const QString& text, bool refused);

 private:
  void onBridgeState();
  void onComparisonDone();
  QString newRecordingPath() const;
  void removeRecording();
  void setNotices(const QString& stop, const QString& lag);
  void dropFirstInterrupted();

  QString recordings_dir_;
  EngineBridge bridge_;
  CompareRunner compare_runner_;
  RunHistory history_;
  std::vector<Sample> drained_;
  QList<Comparison> comparisons_;
  QString main_label_;
  RunSettings run_settings_;
  QString recording_;
  std::unique_ptr<QLockFile> recording_lock_;  // held while recording_ is ours
  QList<PartialRecording> interrupted_;        // found at construction, offered one at a time
  QString stop_notice_;                        // until the next start or reset
  QString lag_notice_;                         // while the engine falls behind
  bool has_run_ = false;
  State shown_state_ = State::Idle;
};

}  // namespace kjosim::ui
