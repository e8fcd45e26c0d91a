// The hand-over of a background job of the GUI (a rehearsal's study, a gain tuning) to the UI
// thread, in one place: the worker puts its newest progress and, once, its outcome into a
// mutex-guarded mailbox; a UI-thread QTimer takes them out and emits from there, so the worker
// never calls into Qt (no emit, no posted event: Qt's queued-event synchronisation is invisible
// to ThreadSanitizer, the reason EngineBridge and CompareRunner use a mailbox too).
//
// - WorkerMailbox<Progress, Outcome>: post*() from any thread (the worker), take() from the
//   reader (the UI thread). Only the newest progress is kept: a reader that looks ten times a
//   second sees the last figures, not a queue of old ones.
// - ProgressThrottle: "at most every interval" for the reader's progress signal (each one
//   repaints a bar and its words; on a 2-core machine a repaint every few ms took a tenth of a
//   core from the job itself). The first report and the one that comes with the outcome always
//   pass.
// - lowerWorkerPriority(): the calling thread at nice +5 (Linux), like the engine thread, so a
//   job that keeps every core busy still leaves the UI thread one at once. Threads it starts
//   inherit it.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <utility>

namespace kjosim::ui {

template <class Progress, class Outcome>
class WorkerMailbox {
 public:
  struct Mail {
    std::optional<Progress> progress;  // the newest since the last take()
    std::optional<Outcome> outcome;    // once
  };

  /// Empties the box (before a new job starts; no worker may be posting then).
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_.reset();
    outcome_.reset();
  }
  /// Any thread: replaces the progress not yet taken.
  void postProgress(Progress progress) {
    std::lock_guard<std::mutex> lock(mutex_);  // quick: a few numbers into the box
    progress_ = std::move(progress);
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
    mail.outcome.swap(outcome_);
    return mail;
  }

 private:
  std::mutex mutex_;
  std::optional<Progress> progress_;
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

}  // namespace kjosim::ui
