// The one way a background job of the GUI (a run's notices, a comparison, a study, a tuning, a
// study's nominal run, and every job added after them) hands its work to the UI thread.
//
// - WorkerMailbox<Progress, Outcome, Notice>: a mutex-guarded box. post*() from any thread (the
//   worker), take() from the reader (the UI thread). Progress: only the newest is kept (a reader
//   that looks ten times a second sees the last figures, not a queue of old ones). Notices: each
//   one, in the order posted (a run's state changes, the answers to its requests). Outcome: the
//   job's last word, once.
// - BackgroundJob<Progress, Outcome>: a job on a std::thread of its own at nice +5 (its function
//   never calls Qt: no emit, no posted event, Qt's queued-event synchronisation being invisible
//   to ThreadSanitizer), its mailbox, and a UI-thread QTimer that reads the mailbox and calls
//   the owner's handlers there: progress at most every progress interval (the first report and
//   the one that comes with the outcome always pass), the outcome once. One job at a time.
//   cancel() never blocks; abandon() and the destructor cancel, join and drop what was not
//   delivered, so no handler runs after them and the job never outlives its owner.
// - lowerWorkerPriority(): the calling thread at nice +5 (Linux), so a job that keeps every core
//   busy still leaves the UI thread one at once. Threads it starts inherit it.
#pragma once

#include <QTimer>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace kjosim::ui {

/// The Progress, Outcome or Notice of a job that has none.
struct Nothing {};

template <class Progress, class Outcome, class Notice = Nothing>
class WorkerMailbox {
 public:
  struct Mail {
    std::optional<Progress> progress;  // the newest since the last take()
    std::vector<Notice> notices;       // every one since the last take(), oldest first
    std::optional<Outcome> outcome;    // once
  };

  /// Empties the box (before a new job starts; no worker may be posting then).
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_.reset();
    notices_.clear();
    outcome_.reset();
  }
  /// Any thread: replaces the progress not yet taken.
  void postProgress(Progress progress) {
    std::lock_guard<std::mutex> lock(mutex_);  // quick: a few numbers into the box
    progress_ = std::move(progress);
  }
  /// Any thread: one more notice, kept until taken.
  void postNotice(Notice notice) {
    std::lock_guard<std::mutex> lock(mutex_);
    notices_.push_back(std::move(notice));
  }
  /// Any thread: the job's last word.
  void postOutcome(Outcome outcome) {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome_ = std::move(outcome);
  }
  /// The reader: what was posted since the last take().
  Mail take() {
    Mail mail;
    std::lock_guard<std::mutex> lock(mutex_);
    mail.progress.swap(progress_);
    mail.notices.swap(notices_);
    mail.outcome.swap(outcome_);
    return mail;
  }

 private:
  std::mutex mutex_;
  std::optional<Progress> progress_;
  std::vector<Notice> notices_;
  std::optional<Outcome> outcome_;
};

/// "Report progress now?" at most once per interval (UI thread; times in ms of one clock).
class ProgressThrottle {
 public:
  explicit ProgressThrottle(std::chrono::milliseconds interval) : interval_ms_(interval.count()) {}
  /// A new job: its first report passes.
  void restart() { last_ms_ = -1; }
  /// True when a report at `now_ms` is due; `final` (the outcome is there) always is.
  bool due(std::int64_t now_ms, bool final) {
    if (!final && last_ms_ >= 0 && now_ms - last_ms_ < interval_ms_) return false;
    last_ms_ = now_ms;
    return true;
  }

 private:
  std::int64_t interval_ms_;
  std::int64_t last_ms_ = -1;
};

/// The calling thread at nice +5 (no-op off Linux).
void lowerWorkerPriority();

/// One background job at a time (see the file comment). Created, used and destroyed on the UI
/// thread, except Context, which belongs to the job's thread.
template <class Progress, class Outcome>
class BackgroundJob {
 public:
  /// How often the UI thread looks into the mailbox while a job runs (adds at most this much
  /// to the delivery of the outcome).
  static constexpr std::chrono::milliseconds kPollInterval{10};
  /// The progress handler at most this often (each call repaints a bar and its words; on a
  /// 2-core machine a repaint every few ms took a tenth of a core from the job itself).
  static constexpr std::chrono::milliseconds kProgressInterval{100};

  /// What the job's function may use, on the job's thread.
  class Context {
   public:
    /// Cancel was asked (or the owner is going away): end soon with what there is.
    const std::atomic<bool>& cancelFlag() const { return job_.cancel_; }
    bool cancelled() const { return job_.cancel_.load(); }
    /// The owner is going away: nothing will be read; return at once.
    const std::atomic<bool>& abandonFlag() const { return job_.abandon_; }
    bool abandoned() const { return job_.abandon_.load(); }
    /// Replaces the progress not yet delivered.
    void postProgress(Progress progress) { job_.mailbox_.postProgress(std::move(progress)); }

   private:
    friend class BackgroundJob;
    explicit Context(BackgroundJob& job) : job_(job) {}
    BackgroundJob& job_;
  };

  /// The job: runs on its own thread, must not throw and must not call Qt.
  using Work = std::function<Outcome(Context&)>;
  /// The owner's handlers, called on the UI thread from the poll timer. The outcome handler is
  /// called after the job's thread has ended and busy() is false, so it may start the next job.
  struct Handlers {
    std::function<void(const Progress&)> progress;  // may be empty
    std::function<void(Outcome)> outcome;
  };

  explicit BackgroundJob(Handlers handlers,
                         std::chrono::milliseconds progress_interval = kProgressInterval)
      : handlers_(std::move(handlers)), throttle_(progress_interval) {
    poll_.setInterval(kPollInterval);
    QObject::connect(&poll_, &QTimer::timeout, &poll_, [this] { poll(); });
  }
  ~BackgroundJob() { abandon(); }
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  /// Starts `work` on its thread; false (and nothing started) while a job is busy.
  bool start(Work work) {
    if (busy_) return false;
    join();  // the last job's thread has left its last statement (its outcome was taken)
    busy_ = true;
    cancel_ = false;
    abandon_ = false;
    mailbox_.clear();
    progress_.reset();
    throttle_.restart();
    started_ = Clock::now();
    thread_ = std::thread([this, work = std::move(work)] {
      lowerWorkerPriority();  // threads the job starts inherit it
      Context context(*this);
      mailbox_.postOutcome(work(context));
    });
    poll_.start();
    return true;
  }
  /// Asks the job to end soon; returns at once (the outcome follows).
  void cancel() { cancel_ = true; }
  /// Cancels, joins and drops what was not delivered: no handler is called for this job. Waits
  /// as long as the job takes to see its flags.
  void abandon() {
    abandon_ = true;
    cancel_ = true;
    join();
    poll_.stop();
    if (busy_) last_elapsed_s_ = secondsSince(started_);
    mailbox_.clear();
    progress_.reset();
    busy_ = false;
  }
  /// From start() until the outcome handler is called (or abandon()).
  bool busy() const { return busy_; }
  /// Seconds since start() (of the last job once its outcome was delivered).
  double elapsed_s() const { return busy_ ? secondsSince(started_) : last_elapsed_s_; }

 private:
  using Clock = std::chrono::steady_clock;

  static double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }
  void join() {
    if (thread_.joinable()) thread_.join();
  }
  void poll() {
    auto mail = mailbox_.take();
    if (mail.progress) progress_ = std::move(mail.progress);
    const auto now_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - started_).count();
    // A report held back by the throttle is shown at a later poll, so the last figures appear.
    if (progress_ && throttle_.due(now_ms, mail.outcome.has_value())) {
      const Progress shown = std::move(*progress_);
      progress_.reset();
      if (handlers_.progress) handlers_.progress(shown);
    }
    if (!mail.outcome) return;
    join();  // the job has posted its last word: returns at once
    poll_.stop();
    last_elapsed_s_ = secondsSince(started_);
    busy_ = false;
    handlers_.outcome(std::move(*mail.outcome));  // last: it may start the next job
  }

  Handlers handlers_;
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> abandon_{false};
  WorkerMailbox<Progress, Outcome> mailbox_;
  // UI thread only:
  bool busy_ = false;
  std::optional<Progress> progress_;  // taken, not yet shown (held back by the throttle)
  ProgressThrottle throttle_;
  Clock::time_point started_;
  double last_elapsed_s_ = 0.0;
  QTimer poll_;
};

}  // namespace kjosim::ui
