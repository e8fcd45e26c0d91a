#include "ui/run/run_controller.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QLocale>
#include <algorithm>

#include "engine/io/io.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/profile_store.h"

namespace kjosim::ui {

RunController::RunController(const QString& recordings_dir, QObject* parent)
    : QObject(parent), recordings_dir_(recordings_dir) {
  // Both buffers at their full size up front (about 20 MB): growing them during a fast run
  // costs page faults of tens of milliseconds in the UI thread.
  history_.reserve(RunHistory::kDefaultRecentRows);
  drained_.reserve(bridge_.samples().capacity());
  connect(&bridge_, &EngineBridge::stateChanged, this, &RunController::onBridgeState);
  connect(&compare_runner_, &CompareRunner::finished, this, &RunController::onComparisonDone);
  connect(&bridge_, &EngineBridge::controllerParamsApplied, this,
          [this](const QString& reason, double t_s) {
            if (reason.isEmpty()) {
              emit liveChangeNote(
                  tr("Applied to the running session at t = %L1 s.").arg(t_s, 0, 'f', 3), false);
            } else {
              emit liveChangeNote(
                  tr("Not applied to the running session: %1. It will be used at the next Start.")
                      .arg(reason),
                  true);
            }
          });
  interrupted_ = findInterruptedRecordings(recordings_dir_);
}

RunController::~RunController() {
  bridge_.stop();
  removeRecording();
}

QString RunController::runNotice() const {
  QStringList parts;
  for (const QString& p : {stop_notice_, lag_notice_}) {
    if (!p.isEmpty()) parts << p;
  }
  return parts.join("\n");
}

void RunController::setNotices(const QString& stop, const QString& lag) {
  if (stop == stop_notice_ && lag == lag_notice_) return;
  stop_notice_ = stop;
  lag_notice_ = lag;
  emit runNoticeChanged(runNotice());
}

// --- the run ----------------------------------------------------------------------------------
QString RunController::newRecordingPath() const {
  QDir().mkpath(recordings_dir_);
  return recordings_dir_ + "/run-" + QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss-zzz") +
         ".csv";
}

void RunController::removeRecording() {
  if (recording_.isEmpty()) return;
  for (const QString& f : {recording_, recording_ + ".partial", recording_ + ".aborted",
                           recordingSessionPath(recording_)})
    QFile::remove(f);
  recording_lock_.reset();  // unlocks and removes the lock file
  recording_.clear();
}

QString RunController::start(const Scenario& scenario, double speed, bool paused) {
  Scenario sc = scenario;
  fitRunToProtocol(sc);  // a protocol runs its whole plan (nothing without one)
  bridge_.stop();        // joins a previous, finished run
  removeRecording();
  history_.clear();
  drained_.clear();
  clearComparisons();
  recording_ = newRecordingPath();
  // Marks the recording as owned by a live process, so another instance's startup does not
  // offer it for recovery. Best effort: without the lock the run still records.
  recording_lock_ = std::make_unique<QLockFile>(recordingLockPath(recording_));
  recording_lock_->setStaleLockTime(0);  // stale only when its process is gone
  if (!recording_lock_->tryLock(0)) recording_lock_.reset();
  setNotices({}, {});
  bridge_.setSpeed(speed);
  // The setup beside the recording: a crash leaves both, and the recovery names and restores it.
  writeFileMakingDirs(recordingSessionPath(recording_),
                      QByteArray::fromStdString(sessionToJson(sc)), nullptr);
  const QString err = bridge_.start(sc, recording_, paused);
  if (!err.isEmpty()) {
    recording_lock_.reset();
    recording_.clear();
    return err;
  }
  has_run_ = true;
  run_settings_ = sc.run;
  main_label_ = controllerLabel(sc.controller);
  return {};
}

void RunController::togglePause() {
  switch (bridge_.state()) {
    case State::Running:
      bridge_.pause();
      break;
    case State::Paused:
      bridge_.resume();
      break;
    default:
      break;
  }
}

void RunController::step() {
  bridge_.step(1);
}

bool RunController::emergencyStop() {
  if (!bridge_.runActive()) return false;
  bridge_.stop();  // joined: the last row (current 0 A at the stop time) is in the ring
  setNotices(tr("Emergency stop at t = %L1 s: motor current set to 0 A")
                 .arg(bridge_.simTime_s(), 0, 'f', 3),
             {});
  onBridgeState();  // the window draws the last rows, the drop to 0 A included
  return true;
}

void RunController::reset() {
  bridge_.stop();
  removeRecording();
  history_.clear();
  drained_.clear();
  clearComparisons();
  bridge_.samples().clear();
  has_run_ = false;
  shown_state_ = State::Idle;
  setNotices({}, {});
}

void RunController::onBridgeState() {
  // The bridge's state now, not the one queued with the signal: a stop handled directly makes
  // older queued notifications no-ops.
  const State state = bridge_.state();
  if (state == shown_state_) return;
  shown_state_ = state;
  emit stateChanged(state);
}

bool RunController::drain() {
  drained_.clear();
  bridge_.samples().popInto(drained_);
  for (const Sample& s : drained_) history_.append(s);
  if (!drained_.empty()) emit rowsDrained(drained_);
  // Falling behind wall-clock x speed: said while it lasts, with the speed achieved.
  QString lag;
  if (bridge_.state() == State::Running && bridge_.fallingBehind()) {
    const double wanted = bridge_.speed();
    const QString achieved = QLocale().toString(bridge_.achievedSpeed(), 'f', wanted < 1.0 ? 2 : 1);
    lag = tr("The simulation is running slower than %1× (%2×)")
              .arg(QLocale().toString(wanted), achieved);
    if (wanted == 1.0)
      lag = tr("The simulation is running slower than real time (%1×)").arg(achieved);
  }
  setNotices(stop_notice_, lag);
  return !drained_.empty();
}

// --- comparisons --------------------------------------------------------------------------------
bool RunController::requestComparison(ControllerType type, SwitchingFunction switching) {
  if (!has_run_ || compare_runner_.busy()) return false;
  Scenario sc = bridge_.scenario();  // what ran, with the gains in force
  sc.controller.type = type;
  sc.controller.switching = switching;
  if (sc.run.continuous || bridge_.state() == State::Stopped || bridge_.state() == State::Faulted) {
    sc.run.duration_s = std::max(history_.endTime_s(), 1.0);  // as far as the main run got
  }
  sc.run.continuous = false;
  const bool started = compare_runner_.run(sc, controllerLabel(sc.controller));
  emit comparingChanged();
  return started;
}

void RunController::onComparisonDone() {
  auto result = compare_runner_.take();
  emit comparingChanged();
  if (!result) return;
  if (!result->error.isEmpty()) {
    emit comparisonFailed(result->error);
    return;
  }
  if (comparisons_.size() >= kMaxComparisons) comparisons_.removeFirst();
  comparisons_.append({result->history, result->label, result->metrics});
  emit comparisonsChanged();
  emit comparisonFinished(
      result->label, result->fault ? QString::fromStdString(result->fault->message()) : QString());
}

void RunController::addComparison(const Comparison& comparison) {
  for (int i = 0; i < comparisons_.size(); ++i) {
    if (comparisons_[i].label == comparison.label) {
      comparisons_.removeAt(i);
      break;
    }
  }
  if (comparisons_.size() >= kMaxComparisons) comparisons_.removeFirst();
  comparisons_.append(comparison);
  emit comparisonsChanged();
  emit comparisonFinished(comparison.label, {});
}

void RunController::clearComparisons() {
  comparisons_.clear();
  emit comparisonsChanged();
}

QList<QPair<QString, RunMetrics>> RunController::compareColumns() const {
  QList<QPair<QString, RunMetrics>> columns;
  if (has_run_) columns.append({main_label_ + " (main)", judgedMetrics(bridge_)});
  for (const Comparison& c : comparisons_) columns.append({c.label, c.metrics});
  return columns;
}

// --- files --------------------------------------------------------------------------------------
bool RunController::exportCsv(const QString& path, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!has_run_) return fail(tr("There is no run to export yet."));
  if (bridge_.state() == State::Running) return fail(tr("Pause or stop the run first."));
  const QString source = bridge_.recordingFile();
  if (source.isEmpty())
    return fail(tr("The recording is not available: %1").arg(bridge_.recordingError()));
  QFile in(source);
  if (!in.open(QIODevice::ReadOnly)) return fail(source + ": " + in.errorString());
  // The project's writer rules (engine/io/io.h): a temporary file renamed over a regular file only,
  // a device written in place, a link refused; an uncommitted writer leaves nothing.
  FileWriter out(path.toStdString());
  while (out.ok() && !in.atEnd()) {
    const QByteArray block = in.read(1 << 20);
    if (block.isEmpty() && in.error() != QFile::NoError)
      return fail(source + ": " + in.errorString());
    out.write(block.constData(), static_cast<std::size_t>(block.size()));
  }
  if (!out.commit()) return fail(QString::fromStdString(out.error()));
  return true;
}

bool RunController::saveRunAsSession(const QString& path, QString* error) {
  if (!has_run_ && error) *error = tr("There is no run to save yet.");
  const Scenario sc = bridge_.runAsScenario();  // its start + every change applied in it
  return has_run_ && writeFileMakingDirs(path, QByteArray::fromStdString(sessionToJson(sc)), error);
}

// --- recordings of an interrupted session -------------------------------------------------------
void RunController::dropFirstInterrupted() {
  interrupted_.removeFirst();
  emit interruptedChanged();
}

bool RunController::keepInterrupted(QString* kept_path, QString* error) {
  if (interrupted_.isEmpty()) {
    if (error) *error = tr("No interrupted recording is pending.");
    return false;
  }
  const QString kept = keepInterruptedRecording(interrupted_.front(), error);
  if (kept.isEmpty()) return false;
  if (kept_path) *kept_path = kept;
  dropFirstInterrupted();
  return true;
}

bool RunController::saveInterruptedAs(const QString& path, QString* error) {
  if (interrupted_.isEmpty()) {
    if (error) *error = tr("No interrupted recording is pending.");
    return false;
  }
  if (!saveInterruptedRecordingAs(interrupted_.front(), path, error)) return false;
  dropFirstInterrupted();
  return true;
}

bool RunController::discardInterrupted(QString* error) {
  if (interrupted_.isEmpty()) {
    if (error) *error = tr("No interrupted recording is pending.");
    return false;
  }
  if (!discardInterruptedRecording(interrupted_.front(), error)) return false;
  dropFirstInterrupted();
  return true;
}

std::optional<Scenario> RunController::interruptedScenario(const ProfileDirs& dirs,
                                                           QString* error) const {
  if (interrupted_.isEmpty()) {
    if (error) *error = tr("No interrupted recording is pending.");
    return std::nullopt;
  }
  Problems problems;
  auto sc = loadSession(interrupted_.front().session_path.toStdString(), dirs, problems);
  if (!sc && error)
    *error =
        problems.empty() ? QString("unreadable") : QString::fromStdString(problems.front().str());
  return sc;
}

}  // namespace kjosim::ui
