// StudyRunner: runs one study (engine/study/study.h runStudy) in the background for the Rehearse
// tab, on every core, and hands the finished study to the UI thread.
//
// Guarantees:
// - start() returns at once: the sampling and runStudy happen on a std::thread of their own
//   (runStudy's workers are started from it, at nice +5 like the engine thread, so the UI
//   thread always gets a core on a small machine).
// - The worker threads never call into Qt (no emit, no posted event; see EngineBridge and
//   CompareRunner for why): progress and the outcome go into a mutex-guarded mailbox that a
//   UI-thread QTimer reads every kPollInterval while a study runs; that timer emits progressed()
//   and finished(), so every signal is emitted on the UI thread.
// - cancel() only sets the atomic runStudy checks every kCancelCheckSteps control steps (< 1 ms):
//   it never blocks; finished() follows within a few milliseconds plus one poll, with
//   result.cancelled set. The destructor cancels and joins (a few milliseconds).
//
// Methods: UI thread only.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "engine/study/study.h"

namespace kjosim::ui {

/// A study that ran (to its end, or cancelled): what the verdict, the worst case and the results
/// view are drawn from. Shared read-only between whoever shows it.
struct FinishedStudy {
  Study study;
  StudySamples samples;
  StudyRunResult result;
  double wall_s = 0.0;  // from start() to the end of runStudy
  unsigned jobs = 0;    // worker threads used
};

class StudyRunner : public QObject {
  Q_OBJECT

 public:
  explicit StudyRunner(QObject* parent = nullptr);
  ~StudyRunner() override;

  /// How often the UI thread looks into the mailbox while a study runs.
  static constexpr std::chrono::milliseconds kPollInterval{10};
  /// progressed() at most this often: each one repaints the tab (its bar, its words), and on a
  /// 2-core machine a repaint every few ms took a tenth of a core from the study itself.
  static constexpr std::chrono::milliseconds kProgressInterval{100};

  /// Runs `study` on `jobs` threads (0: every core). False if one is running.
  bool start(const Study& study, unsigned jobs = 0);
  /// Asks the running study to stop; returns at once (finished() follows).
  void cancel();
  /// From start() until finished() is emitted.
  bool busy() const { return busy_; }
  long long done() const { return done_; }
  long long total() const { return total_; }
  /// Seconds since start() (of the last study once it ended).
  double elapsed_s() const;
  /// Estimated seconds left from the rate so far; negative while unknown (nothing done yet).
  double remaining_s() const;

 signals:
  /// Runs done of the total (UI thread, at most once per poll).
  void progressed(long long done, long long total);
  /// The study ended (completed or cancelled); `study->result.cancelled` says which.
  void finished(std::shared_ptr<const kjosim::ui::FinishedStudy> study);

 private:
  void poll();  // UI thread (poll_): progress, then the outcome if there
  void join();

  std::thread thread_;
  std::atomic<bool> cancel_{false};
  std::mutex mutex_;  // guards the mailbox below (worker threads -> UI thread)
  long long mail_done_ = 0, mail_total_ = 0;
  bool mail_progress_ = false;
  std::shared_ptr<FinishedStudy> mail_outcome_;
  // UI thread only:
  bool busy_ = false;
  long long done_ = 0, total_ = 0;
  QElapsedTimer clock_;
  qint64 last_progress_ms_ = -1;  // clock_ time of the last progressed(); -1: none yet
  double last_elapsed_s_ = 0.0;
  QTimer poll_;
};

}  // namespace kjosim::ui
