// The engine thread and its bridge to the UI (STYLE "Engine thread <-> UI").
//
// An EngineBridge owns one std::thread per run. That thread alone owns the Simulation and the
// full-rate CsvRecorder; it paces itself to wall-clock x speed (at most kStepBudget of stepping
// per wake-up, resync after a stall), never steps while paused and stops on a fault.
//
//  - Engine -> UI: every row goes into samples() (SPSC ring, no lock); metrics, simulated time
//    and the state are published under a short lock / in atomics. The engine thread never calls
//    into Qt: state changes and gain results are notices in the GUI's one WorkerMailbox
//    (worker_mailbox.h), which a UI-thread timer empties every kNoticeInterval while a run's
//    thread exists, emitting stateChanged() and controllerParamsApplied() there, in order.
//    (Qt's own queued signals synchronise through futexes ThreadSanitizer cannot see, so every
//    cross-thread emit was a reported race.) The thread runs at nice +5 (lowerWorkerPriority).
//  - UI -> engine: pause/resume/step/stop/speed, gain changes and a protocol's skips are posted
//    (atomics and pending slots) and applied between two control steps; the engine never waits
//    on the UI. A skip's answer (and the plan after it) comes back as a notice.
//  - Emergency stop: stop() of an active run ends it at once through Simulation::emergencyStop():
//    one last row at the next control instant with the drive disabled (0 A, emergency_stop = 1)
//    goes to the ring, the recording and the metrics: every consumer sees the current cut to zero.
//  - Real time: while paced (finite speed) the thread measures the simulated seconds it achieves
//    per wall second over windows of kSpeedWindow and says when it falls behind.
//  - Recording: flushed to the OS at least every kFlushInterval while running and on pause, so a
//    crash of the application loses less than a second of rows.
//
// All public methods are for the UI thread (the thread that owns this QObject), except the
// const getters marked "any thread". Destruction stops and joins the thread.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/io/recorder.h"
#include "engine/model/external_torque.h"
#include "engine/model/leg_geometry.h"
#include "engine/run/simulator.h"
#include "ui/run/change_marks.h"
#include "ui/run/sample_ring.h"
#include "ui/widgets/worker_mailbox.h"

namespace kjosim::ui {

class EngineBridge : public QObject {
  Q_OBJECT

 public:
  enum class State { Idle, Running, Paused, Finished, Faulted, Stopped };
  Q_ENUM(State)

  /// Wall time of stepping per wake-up before the thread yields (bounds Pause latency too).
  static constexpr std::chrono::microseconds kStepBudget{4000};
  /// Pacing: a run that trails wall-clock x speed by more than this resyncs instead of racing.
  static constexpr double kMaxLag_s = 0.25;
  /// Ring slots kept free while stepping, so the emergency-stop row always fits.
  static constexpr std::size_t kReservedSlots = 1;
  /// The recording is flushed at least this often while running (a crash loses less than 1 s).
  static constexpr std::chrono::milliseconds kFlushInterval{500};
  /// Window over which the achieved speed is measured.
  static constexpr std::chrono::milliseconds kSpeedWindow{500};
  /// Falling behind: achieved < kBehindRatio x speed; caught up again at >= kCaughtUpRatio x.
  static constexpr double kBehindRatio = 0.9;
  static constexpr double kCaughtUpRatio = 0.97;
  /// How often the UI thread collects the engine's notices (adds at most this to Pause latency).
  static constexpr std::chrono::milliseconds kNoticeInterval{5};

  explicit EngineBridge(QObject* parent = nullptr);
  ~EngineBridge() override;  // requests stop, wakes and joins the thread

  /// Starts a new run of `scenario` (joins a previous, ended run first). Rows are also written at
  /// full rate to recording_path (empty: no recording). Returns "" or why it cannot start
  /// (invalid scenario, recorder error). With start_paused the thread waits for resume()/step().
  QString start(const Scenario& scenario, const QString& recording_path, bool start_paused = false);
  void pause();
  void resume();
  /// While paused (or started paused): computes n more control steps.
  void step(int n = 1);
  /// Ends the run now (emergency stop): returns after the thread has been joined. An active run
  /// ends with a zero-current row at the stop time (see emergencyStopped()).
  void stop();
  /// factor: simulated seconds per wall second; 0 = as fast as possible ("max").
  void setSpeed(double factor);
  double speed() const { return speed_.load(); }
  /// Applies gains between two steps; the result arrives as controllerParamsApplied().
  void requestControllerParams(const ControllerParams& params);
  /// Applies these changes (all or none) between two steps, recorded at the time of the next
  /// row; the result arrives as controllerParamsApplied(). Queued requests apply in order.
  void requestControllerChanges(const std::vector<ControllerChange>& changes);
  /// Touch (the leg view): the hand's and the patient's pushes on the knee, applied between two
  /// steps (the next wake-up) in the order posted; the simulation computes every row's τext from
  /// them and records it (appliedExternalTorque(), runAsScenario()'s external_torque). Ignored
  /// when no run is active. The pointer is in the leg's sagittal frame (leg_geometry.h); nullopt
  /// releases the drag.
  void setDragPointer(std::optional<SagittalPoint> pointer_m);
  /// A protocol run: skips the rest, the set or the rest of the session between two steps
  /// (Simulation::skipProtocol); the answer arrives as protocolSkipped(). Ignored when no run
  /// is active.
  void requestProtocolSkip(ProtocolSkip what);
  void startSpasm(bool flexor);
  void setEffort(Effort effort, double size_Nm);
  /// Wall time of stepping per wake-up (default kStepBudget). A budget of 0 leaves 16 steps per
  /// wake-up: tests use it to make the engine fall behind real time on any machine.
  void setStepBudget(std::chrono::microseconds budget);

  SampleRing& samples() { return ring_; }

  // --- any thread ---
  State state() const { return state_.load(); }
  bool runActive() const;  // Running or Paused
  bool threadJoinable() const { return thread_.joinable(); }
  /// Time of the last row produced, s.
  double simTime_s() const { return sim_time_s_.load(std::memory_order_relaxed); }
  long long stepsDone() const { return steps_done_.load(std::memory_order_relaxed); }
  /// The latest metrics snapshot (refreshed about every 50 ms, on pause and at the end).
  RunMetrics metrics() const;
  std::optional<Fault> fault() const;
  /// The last run was ended by stop() while active; its last row (emergency_stop, current_A = 0)
  /// is at simTime_s(). Reset by start().
  bool emergencyStopped() const { return emergency_stopped_.load(); }
  /// Simulated seconds per wall second over the last kSpeedWindow while running (0 before the
  /// first window, while paused and after the run ended).
  double achievedSpeed() const { return achieved_speed_.load(std::memory_order_relaxed); }
  /// Running at a finite speed and achieving less than kBehindRatio of it (with hysteresis,
  /// cleared at kCaughtUpRatio). Always false while paused, at max speed or after the run.
  bool fallingBehind() const { return falling_behind_.load(std::memory_order_relaxed); }
  /// The scenario of the current/last run, with the gains in force.
  Scenario scenario() const;
  /// The scenario the current/last run started with, its controller_changes replaced by every
  /// change applied so far (scheduled and live): as a session it reproduces the run.
  Scenario runAsScenario() const;
  /// Every change applied in the current/last run so far (refreshed with the metrics, and at
  /// once when a live change is applied).
  std::vector<ControllerChange> appliedChanges() const;
  /// The τext rows of the current/last run so far (refreshed with the metrics): a session with
  /// them as external_torque reproduces the pushes.
  std::vector<ExternalTorqueRow> appliedExternalTorque() const;
  /// The pushes in those rows (what the charts mark), kept up to date with them.
  std::vector<PushSpan> pushSpans() const;
  /// The run's Lemma 1 bound (absent when not applicable; metrics().ts_bound_note says why).
  std::optional<double> tsBound_s() const { return ts_bound_s_; }
  /// The plan of the current/last protocol run in force (a skip replaces it), or null.
  std::shared_ptr<const ProtocolPlan> protocolPlan() const;
  /// Run time of the plan's t = 0 (the approach's length, or 0).
  double protocolStart_s() const { return protocol_start_s_; }
  std::size_t regressorSize() const { return regressor_size_; }
  /// The recording of the current/last run: "<path>.partial" while it runs (flushed on pause),
  /// the committed path after a finish or stop, "<path>.aborted" after a fault.
  QString recordingFile() const;
  /// Why the recording could not be kept (disk full, ...), or "".
  QString recordingError() const;

 signals:
  void stateChanged(kjosim::ui::EngineBridge::State state);
  /// reason is "" when the new gains are in force.
  void controllerParamsApplied(const QString& reason, double at_time_s);
  /// reason is "" when the skip was applied from at_time_s on (protocolPlan() is the new plan).
  void protocolSkipped(const QString& reason, kjosim::ProtocolSkip what, double at_time_s);

 private:
  void threadMain();
  bool stepOnce();  // engine thread; false when the run ended (state already set)
  void endRun(State final_state);
  void pushStopRow();  // engine thread, in endRun(Stopped)
  void publish();
  void setState(State s);  // engine thread: the atomic now, the signal via the mailbox
  void deliverNotices();   // UI thread (notice_timer_)
  void applyPendingParams();
  struct Touch;
  void postTouch(const Touch& touch);
  void applyPendingTouch();  // engine thread
  void joinThread();
  void wakeThread();

  SampleRing ring_;
  std::thread thread_;
  std::unique_ptr<Simulation> sim_;        // owned by the engine thread during a run
  std::unique_ptr<CsvRecorder> recorder_;  // idem
  std::atomic<State> state_{State::Idle};
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> pause_requested_{false};
  std::atomic<int> steps_requested_{0};
  std::atomic<bool> params_pending_{false};
  std::atomic<bool> touch_pending_{false};
  std::atomic<double> speed_{1.0};
  std::atomic<double> sim_time_s_{0.0};
  std::atomic<long long> steps_done_{0};
  std::atomic<long long> step_budget_us_{kStepBudget.count()};
  std::atomic<bool> emergency_stopped_{false};
  std::atomic<double> achieved_speed_{0.0};
  std::atomic<bool> falling_behind_{false};
  std::mutex wake_mutex_;
  std::condition_variable wake_;

  // Engine -> UI notices, emitted as signals by deliverNotices() on the UI thread.
  struct Notice {
    bool is_state = true;
    State state = State::Idle;
    std::string params_reason;  // !is_state: "" when the gains (or the skip) are in force
    double at_time_s = 0.0;
    std::optional<ProtocolSkip> skip = {};  // the answer to a skip, not to gains
  };
  WorkerMailbox<Nothing, Nothing, Notice> notices_;
  QTimer notice_timer_;

  mutable std::mutex shared_mutex_;  // guards the members below
  RunMetrics metrics_;
  std::optional<Fault> fault_;
  Scenario scenario_;
  std::optional<ControllerParams> pending_params_;
  std::vector<std::vector<ControllerChange>> pending_changes_;
  std::vector<ProtocolSkip> pending_skips_;
  std::shared_ptr<const ProtocolPlan> plan_;  // the run's plan in force
  Scenario start_scenario_;
  std::vector<ControllerChange> applied_changes_;
  /// One touch input as posted (kind tells which members count).
  struct Touch {
    enum class Kind { Drag, Spasm, Effort } kind = Kind::Drag;
    std::optional<SagittalPoint> pointer_m;
    bool flexor = true;
    Effort effort = Effort::None;
    double size_Nm = 0.0;
  };
  std::vector<Touch> pending_touch_;
  std::vector<ExternalTorqueRow> applied_torque_;  // the simulation's record, copied by publish()
  std::vector<PushSpan> push_spans_;               // of applied_torque_
  QString recording_path_;                         // the committed name
  QString recording_file_;
  QString recording_error_;
  std::optional<double> ts_bound_s_;  // set before the thread starts, then read-only
  std::size_t regressor_size_ = 4;    // idem
  double protocol_start_s_ = 0.0;     // idem
};

}  // namespace kjosim::ui
