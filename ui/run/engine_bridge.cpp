#include "ui/run/engine_bridge.h"

#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <limits>
#include <stdexcept>

namespace kjosim::ui {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

EngineBridge::EngineBridge(QObject* parent) : QObject(parent) {
  qRegisterMetaType<kjosim::ui::EngineBridge::State>();
  notice_timer_.setInterval(kNoticeInterval);
  notice_timer_.setTimerType(Qt::PreciseTimer);
  connect(&notice_timer_, &QTimer::timeout, this, &EngineBridge::deliverNotices);
}

EngineBridge::~EngineBridge() {
  stop();
}

bool EngineBridge::runActive() const {
  const State s = state_.load();
  return s == State::Running || s == State::Paused;
}

QString EngineBridge::start(const Scenario& scenario, const QString& recording_path,
                            bool start_paused) {
  stop();  // a previous run: ended already, or ended now
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(scenario);
  } catch (const std::invalid_argument& e) {
    return QString::fromStdString(e.what());
  }
  std::unique_ptr<CsvRecorder> recorder;
  if (!recording_path.isEmpty()) {
    QDir().mkpath(QFileInfo(recording_path).absolutePath());
    recorder = std::make_unique<CsvRecorder>(recording_path.toStdString(), sim->regressorSize());
    if (!recorder->ok()) return QString::fromStdString(recorder->error());
  }
  ring_.clear();
  stop_requested_ = false;
  pause_requested_ = start_paused;
  steps_requested_ = 0;
  params_pending_ = false;
  sim_time_s_ = 0.0;
  steps_done_ = 0;
  emergency_stopped_ = false;
  achieved_speed_ = 0.0;
  falling_behind_ = false;
  ts_bound_s_ = sim->tsBound_s();
  regressor_size_ = sim->regressorSize();
  protocol_start_s_ = exerciseStart_s(scenario.run);
  {
    std::lock_guard<std::mutex> lock(shared_mutex_);
    metrics_ = sim->metrics();
    fault_.reset();
    scenario_ = scenario;
    start_scenario_ = scenario;
    applied_changes_.clear();
    pending_params_.reset();
    pending_changes_.clear();
    pending_skips_.clear();
    plan_ = sim->protocolPlan();
    pending_touch_.clear();
    applied_torque_.clear();
    push_spans_.clear();
    recording_path_ = recording_path;
    recording_file_ = recorder ? QString::fromStdString(recorder->partialPath()) : QString();
    recording_error_.clear();
  }
  sim_ = std::move(sim);
  recorder_ = std::move(recorder);
  state_ = start_paused ? State::Paused : State::Running;
  emit stateChanged(state_.load());  // UI thread: direct, as before start() returns
  notice_timer_.start();             // stops itself once the end of this run has been delivered
  thread_ = std::thread(&EngineBridge::threadMain, this);
  return {};
}

void EngineBridge::wakeThread() {
  { std::lock_guard<std::mutex> lock(wake_mutex_); }  // orders the flag before the wait check
  wake_.notify_all();
}

void EngineBridge::pause() {
  pause_requested_ = true;
  wakeThread();
}

void EngineBridge::resume() {
  pause_requested_ = false;
  wakeThread();
}

void EngineBridge::step(int n) {
  if (n <= 0 || !runActive()) return;
  pause_requested_ = true;
  steps_requested_ += n;
  wakeThread();
}

void EngineBridge::stop() {
  stop_requested_ = true;
  wakeThread();
  joinThread();
}

void EngineBridge::joinThread() {
  if (thread_.joinable()) thread_.join();
}

void EngineBridge::setSpeed(double factor) {
  speed_ = factor > 0.0 ? factor : 0.0;
  wakeThread();
}

void EngineBridge::setStepBudget(std::chrono::microseconds budget) {
  step_budget_us_ = std::max<long long>(0, budget.count());
}

void EngineBridge::requestControllerParams(const ControllerParams& params) {
  if (!runActive()) return;
  {
    std::lock_guard<std::mutex> lock(shared_mutex_);
    pending_params_ = params;
  }
  params_pending_ = true;
  wakeThread();
}

void EngineBridge::requestControllerChanges(const std::vector<ControllerChange>& changes) {
  if (!runActive() || changes.empty()) return;
  {
    std::lock_guard<std::mutex> lock(shared_mutex_);
    pending_changes_.push_back(changes);
  }
  params_pending_ = true;
  wakeThread();
}

void EngineBridge::requestProtocolSkip(ProtocolSkip what) {
  if (!runActive()) return;
  {
    std::lock_guard<std::mutex> lock(shared_mutex_);
    pending_skips_.push_back(what);
  }
  params_pending_ = true;  // the same wake-up and the same slot between two steps as gains
  wakeThread();
}

std::shared_ptr<const ProtocolPlan> EngineBridge::protocolPlan() const {
  std::lock_guard<std::mutex> lock(shared_mutex_);
  return plan_;
}

void EngineBridge::setDragPointer(std::optional<SagittalPoint> pointer_m) {
  Touch t;
  t.kind = Touch::Kind::Drag;
  t.pointer_m = pointer_m;
  postTouch(t);
}

void EngineBridge::startSpasm(bool flexor) {
  Touch t;
  t.kind = Touch::Kind::Spasm;
  t.flexor = flexor;
  postTouch(t);
}

void EngineBridge::setEffort(Effort effort, double size_Nm) {
  Touch t;
  t.kind = Touch::Kind::Effort;
  t.effort = effort;
  t.size_Nm = size_Nm;
  postTouch(t);
}

void EngineBridge::postTouch(const Touch& touch) {
  if (!runActive()) return;
  {
    std::lock_guard<std::mutex> lock(shared_mutex_);
    // Of drag moves posted between two wake-ups only the newest counts: replace it.
    if (touch.kind == Touch::Kind::Drag && touch.pointer_m && !pending_touch_.empty() &&
        pending_touch_.back().kind == Touch::Kind::Drag && pending_touch_.back().pointer_m) {
      pending_touch_.back() = touch;
    } else {
      pending_touch_.push_back(touch);
    }
  }
  touch_pending_ = true;
  wakeThread();
}

void EngineBridge::applyPendingTouch() {
  if (!touch_pending_.exchange(false)) return;
  std::vector<Touch> touches;
  {
    std::lock_guard<std::mutex> lock(shared_mutex_);
    touches.swap(pending_touch_);
  }
  for (const Touch& t : touches) {
    switch (t.kind) {
      case Touch::Kind::Drag:
        sim_->setDragPointer(t.pointer_m);
        break;
      case Touch::Kind::Spasm:
        sim_->startSpasm(t.flexor);
        break;
      case Touch::Kind::Effort:
        sim_->setEffort(t.effort, t.size_Nm);
        break;
    }
  }
}

std::vector<ExternalTorqueRow> EngineBridge::appliedExternalTorque() const {
  std::lock_guard<std::mutex> lock(shared_mutex_);
  return applied_torque_;
}

std::vector<PushSpan> EngineBridge::pushSpans() const {
  std::lock_guard<std::mutex> lock(shared_mutex_);
  return push_spans_;
}

Scenario EngineBridge::runAsScenario() const {
  std::lock_guard<std::mutex> lock(shared_mutex_);
  Scenario sc = start_scenario_;
  sc.controller_changes = applied_changes_;
  sc.external_torque = applied_torque_;
  return sc;
}

std::vector<ControllerChange> EngineBridge::appliedChanges() const {
  std::lock_guard<std::mutex> lock(shared_mutex_);
  return applied_changes_;
}

RunMetrics EngineBridge::metrics() const {
  std::lock_guard<std::mutex> lock(shared_mutex_);
  return metrics_;
}

std::optional<Fault> EngineBridge::fault() const {
  std::lock_guard<std::mutex> lock(shared_mutex_);
  return fault_;
}

Scenario EngineBridge::scenario() const {
  std::lock_guard<std::mutex> lock(shared_mutex_);
  return scenario_;
}

QString EngineBridge::recordingFile() const {
  std::lock_guard<std::mutex> lock(shared_mutex_);
  return recording_file_;
}

QString EngineBridge::recordingError() const {
  std::lock_guard<std::mutex> lock(shared_mutex_);
  return recording_error_;
}

void EngineBridge::setState(State s) {
  state_ = s;
  notices_.postNotice(Notice{true, s, {}, 0.0});
}

void EngineBridge::deliverNotices() {
  const auto mail = notices_.take();
  bool ended = false;
  for (const Notice& n : mail.notices) {
    if (n.is_state) {
      ended = n.state == State::Finished || n.state == State::Faulted || n.state == State::Stopped;
      emit stateChanged(n.state);
    } else if (n.skip) {
      emit protocolSkipped(QString::fromStdString(n.params_reason), *n.skip, n.at_time_s);
    } else {
      emit controllerParamsApplied(QString::fromStdString(n.params_reason), n.at_time_s);
    }
  }
  // The run's last notice is its end state; a new start() restarts the timer.
  if (ended && !runActive()) notice_timer_.stop();
}

void EngineBridge::publish() {
  RunMetrics m = sim_->metrics();
  std::lock_guard<std::mutex> lock(shared_mutex_);
  metrics_ = std::move(m);
  fault_ = sim_->fault();
  if (applied_changes_.size() != sim_->appliedChanges().size()) {
    applied_changes_ = sim_->appliedChanges();
    scenario_.controller = sim_->scenario().controller;
    scenario_.profile.drive.i_max_A = sim_->scenario().profile.drive.i_max_A;
  }
  // Only the rows new since the last publish (a drag adds one per control period).
  const std::vector<ExternalTorqueRow>& torque = sim_->appliedExternalTorque();
  const std::size_t known = applied_torque_.size();
  applied_torque_.insert(applied_torque_.end(), torque.begin() + static_cast<std::ptrdiff_t>(known),
                         torque.end());
  extendPushSpans(push_spans_, applied_torque_, known);
}

void EngineBridge::applyPendingParams() {
  if (!params_pending_.exchange(false)) return;
  std::optional<ControllerParams> params;
  std::vector<std::vector<ControllerChange>> changes;
  std::vector<ProtocolSkip> skips;
  {
    std::lock_guard<std::mutex> lock(shared_mutex_);
    params.swap(pending_params_);
    changes.swap(pending_changes_);
    skips.swap(pending_skips_);
  }
  for (const ProtocolSkip what : skips) {
    const std::string reason = sim_->skipProtocol(what);
    {
      std::lock_guard<std::mutex> lock(shared_mutex_);
      plan_ = sim_->protocolPlan();  // immutable: the UI thread may keep it
    }
    notices_.postNotice(Notice{false, State::Idle, reason, sim_->time_s(), what});
  }
  std::vector<std::string> reasons;
  if (params) reasons.push_back(sim_->applyControllerParams(*params));
  for (const auto& c : changes) reasons.push_back(sim_->applyControllerChanges(c));
  {
    std::lock_guard<std::mutex> lock(shared_mutex_);
    scenario_.controller = sim_->scenario().controller;
    scenario_.profile.drive.i_max_A = sim_->scenario().profile.drive.i_max_A;
    applied_changes_ = sim_->appliedChanges();
  }
  for (const std::string& reason : reasons)
    notices_.postNotice(Notice{false, State::Idle, reason, sim_->time_s()});
}

void EngineBridge::pushStopRow() {
  // No row when nothing was ever commanded (the current is 0 A already).
  if (!sim_->emergencyStop()) return;
  const Sample& row = sim_->sample();  // at the next control instant, drive disabled
  ring_.push(row);                     // a slot is always free (kReservedSlots)
  if (recorder_) recorder_->write(row);
  sim_time_s_.store(row.t_s, std::memory_order_relaxed);
  steps_done_.store(sim_->stepsDone(), std::memory_order_relaxed);
}

void EngineBridge::endRun(State final_state) {
  falling_behind_ = false;
  achieved_speed_ = 0.0;
  if (final_state == State::Stopped) {
    pushStopRow();
    emergency_stopped_ = true;
  }
  QString file, error;
  if (recorder_) {
    if (final_state == State::Faulted) {
      file = QString::fromStdString(recorder_->keepAs(".aborted"));
    } else if (recorder_->commit()) {
      std::lock_guard<std::mutex> lock(shared_mutex_);
      file = recording_path_;
    }
    if (!recorder_->error().empty()) error = QString::fromStdString(recorder_->error());
    recorder_.reset();
  }
  publish();
  {
    std::lock_guard<std::mutex> lock(shared_mutex_);
    recording_file_ = file;
    recording_error_ = error;
  }
  setState(final_state);
}

bool EngineBridge::stepOnce() {
  if (!sim_->advance()) {
    endRun(sim_->fault() ? State::Faulted : State::Finished);
    return false;
  }
  const Sample& row = sim_->sample();
  ring_.push(row);  // the caller checked freeSpace()
  if (recorder_) recorder_->write(row);
  sim_time_s_.store(row.t_s, std::memory_order_relaxed);
  steps_done_.store(sim_->stepsDone(), std::memory_order_relaxed);
  if (sim_->fault() || sim_->finished()) {
    endRun(sim_->fault() ? State::Faulted : State::Finished);
    return false;
  }
  return true;
}

void EngineBridge::threadMain() {
  // Below the UI thread: at max speed the engine keeps a core busy, and the UI thread and Qt's
  // painting helpers must still get one at once.
  lowerWorkerPriority();
  bool paused = state_.load() == State::Paused;
  double speed = speed_.load();
  Clock::time_point anchor_wall = Clock::now();
  double anchor_sim_s = sim_->time_s();
  Clock::time_point last_publish = anchor_wall, last_flush = anchor_wall;
  auto reanchor = [&](Clock::time_point now) {
    anchor_wall = now;
    anchor_sim_s = sim_->time_s();
  };
  // Achieved speed: simulated time over wall time since window_wall (not the pacing anchor,
  // which a resync moves).
  Clock::time_point window_wall = anchor_wall;
  double window_sim_s = anchor_sim_s;
  auto restartWindow = [&](Clock::time_point now) {
    window_wall = now;
    window_sim_s = sim_->time_s();
  };

  while (true) {
    if (stop_requested_) {
      endRun(State::Stopped);
      return;
    }
    applyPendingParams();
    applyPendingTouch();

    if (pause_requested_) {
      if (!paused) {
        paused = true;
        falling_behind_ = false;
        achieved_speed_ = 0.0;
        if (recorder_) recorder_->flush();  // an export while paused sees every row so far
        publish();
        setState(State::Paused);
      }
      const int n = steps_requested_.exchange(0);
      for (int i = 0; i < n; ++i) {
        if (stop_requested_) break;
        if (ring_.freeSpace() <= kReservedSlots) {  // let the UI drain; keep the rest
          steps_requested_ += n - i;
          break;
        }
        if (!stepOnce()) return;
      }
      if (n > 0) {
        if (recorder_) recorder_->flush();
        publish();
      }
      std::unique_lock<std::mutex> lock(wake_mutex_);
      wake_.wait_for(lock, 50ms, [&] {
        return stop_requested_ || !pause_requested_ || steps_requested_ > 0 || params_pending_;
      });
      continue;
    }

    const Clock::time_point wake_time = Clock::now();
    if (paused) {
      paused = false;
      reanchor(wake_time);
      restartWindow(wake_time);
      setState(State::Running);
    }
    if (const double wanted = speed_.load(); wanted != speed) {
      speed = wanted;
      reanchor(wake_time);
      restartWindow(wake_time);
      falling_behind_ = false;
    }
    double target_s = std::numeric_limits<double>::infinity();
    if (speed > 0.0) {
      target_s =
          anchor_sim_s + std::chrono::duration<double>(wake_time - anchor_wall).count() * speed;
      if (target_s - sim_->time_s() > kMaxLag_s * speed) {  // stalled: resync, do not race
        reanchor(wake_time);
        target_s = anchor_sim_s;
      }
    }
    const Clock::time_point budget_end =
        wake_time + std::chrono::microseconds(step_budget_us_.load(std::memory_order_relaxed));
    bool ring_full = false;
    for (long long k = 1; sim_->time_s() <= target_s; ++k) {
      if (ring_.freeSpace() <= kReservedSlots) {
        ring_full = true;
        break;
      }
      if (!stepOnce()) return;
      if ((k & 15) == 0 &&
          (stop_requested_ || pause_requested_ || params_pending_ || Clock::now() >= budget_end)) {
        break;
      }
    }

    const Clock::time_point now = Clock::now();
    if (now - last_publish >= 50ms) {
      publish();
      last_publish = now;
    }
    if (recorder_ && now - last_flush >= kFlushInterval) {
      recorder_->flush();
      last_flush = now;
    }
    if (const double wall_s = std::chrono::duration<double>(now - window_wall).count();
        now - window_wall >= kSpeedWindow) {
      const double achieved = (sim_->time_s() - window_sim_s) / wall_s;
      achieved_speed_.store(achieved, std::memory_order_relaxed);
      if (speed > 0.0) {
        const bool behind = falling_behind_.load(std::memory_order_relaxed);
        if (!behind && achieved < kBehindRatio * speed) falling_behind_ = true;
        if (behind && achieved >= kCaughtUpRatio * speed) falling_behind_ = false;
      } else {
        falling_behind_ = false;
      }
      restartWindow(now);
    }

    // Sleep until the next row is due (paced), briefly when the UI must drain the ring, and at
    // max speed 1 ms per 4 ms budget: the UI thread then always finds a core free on a small
    // machine. A pause or stop wakes the thread at once.
    Clock::duration sleep = 1ms;
    if (ring_full) {
      sleep = 2ms;
    } else if (speed > 0.0) {
      const double due_s = (sim_->time_s() - anchor_sim_s) / speed;
      const Clock::time_point due = anchor_wall + std::chrono::duration_cast<Clock::duration>(
                                                      std::chrono::duration<double>(due_s));
      // Batches of at least 5 ms: invisible at a 25 Hz redraw, and far fewer wake-ups.
      sleep = std::clamp<Clock::duration>(due - now, 5ms, 20ms);
    }
    std::unique_lock<std::mutex> lock(wake_mutex_);
    wake_.wait_for(lock, sleep,
                   [&] { return stop_requested_ || pause_requested_ || params_pending_; });
  }
}

}  // namespace kjosim::ui
