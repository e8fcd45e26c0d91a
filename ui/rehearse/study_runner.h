// StudyRunner: runs one study (engine/study/study.h runStudy) in the background for the Rehearse
// tab, on every core, and hands the finished study to the UI thread.
//
// Guarantees:
// - A BackgroundJob (worker_mailbox.h): start() returns at once; the sampling and runStudy run
//   on a thread of their own at nice +5 (runStudy's workers, started from it, inherit that, so
//   the UI thread always gets a core on a small machine) and never call into Qt; progressed()
//   (at most every kProgressInterval) and finished() are emitted on the UI thread.
// - cancel() only sets the atomic runStudy checks every kCancelCheckSteps control steps (< 1 ms):
//   it never blocks; finished() follows within a few milliseconds plus one poll, with
//   result.cancelled set. The destructor cancels and joins (a few milliseconds); no signal
//   follows it.
//
// Methods: UI thread only.
#pragma once

#include <QObject>
#include <chrono>
#include <memory>

#include "engine/study/study.h"
#include "ui/widgets/worker_mailbox.h"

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
  struct Progress {
    long long done = 0, total = 0;  // runs
  };
  using Job = BackgroundJob<Progress, std::shared_ptr<FinishedStudy>>;

 public:
  explicit StudyRunner(QObject* parent = nullptr);
  ~StudyRunner() override;

  /// How often the UI thread looks into the mailbox while a study runs.
  static constexpr std::chrono::milliseconds kPollInterval = Job::kPollInterval;
  /// progressed() at most this often: each one repaints the tab (its bar, its words).
  static constexpr std::chrono::milliseconds kProgressInterval = Job::kProgressInterval;

  /// Runs `study` on `jobs` threads (0: every core). False if one is running.
  bool start(const Study& study, unsigned jobs = 0);
  /// Asks the running study to stop; returns at once (finished() follows).
  void cancel() { job_.cancel(); }
  /// From start() until finished() is emitted.
  bool busy() const { return job_.busy(); }
  /// Runs done and in all, as last shown.
  long long done() const { return shown_.done; }
  long long total() const { return shown_.total; }
  /// Seconds since start() (of the last study once it ended).
  double elapsed_s() const { return job_.elapsed_s(); }
  /// Estimated seconds left from the rate so far; negative while unknown (nothing done yet).
  double remaining_s() const;

 signals:
  /// Runs done of the total (UI thread, at most every kProgressInterval).
  void progressed(long long done, long long total);
  /// The study ended (completed or cancelled); `study->result.cancelled` says which.
  void finished(std::shared_ptr<const kjosim::ui::FinishedStudy> study);

 private:
  Progress shown_;  // UI thread only
  Job job_;
};

}  // namespace kjosim::ui
