// TuneRunner: runs one gain tuning (engine/tune/tune.h tuneController) in the background for the
// "Tune for this patient" panel and hands the result to the UI thread, with the nominal runs of
// the gains before and after as chart histories (the before/after overlay).
//
// Guarantees:
// - A BackgroundJob (worker_mailbox.h): start() returns at once; the tuning runs on a thread of
//   its own at nice +5 (the tuner's batch workers, started from it, inherit that) and never
//   calls into Qt; progressed() (at most every kProgressInterval) and finished() are emitted on
//   the UI thread.
// - cancel() only sets the flag the tuner checks every 2048 control steps per worker: it never
//   blocks; finished() follows with result.cancelled set and the best set found so far, after
//   one nominal run of that set for the overlay (~0.1 s for a 20 s exercise). The destructor
//   stops that run too and joins (a few milliseconds); no signal follows it.
// - The "before" history is the nominal run of the gains as they were, made before the search
//   starts; the "after" one the nominal run of the kept set. Both are the engine's Simulation of
//   the scenario tuned (the same bits as a Start of it would give).
//
// Methods: UI thread only.
#pragma once

#include <QObject>
#include <chrono>
#include <memory>
#include <string>

#include "engine/run/simulator.h"
#include "engine/tune/tune.h"
#include "ui/run/run_history.h"
#include "ui/widgets/worker_mailbox.h"

namespace kjosim::ui {

/// A tuning that ended (to its stop rule, or cancelled): what the panel shows and Apply uses.
struct FinishedTuning {
  Scenario base;          // the setup as it was when Start was clicked
  std::string base_json;  // sessionToJson(base): the panel compares it to mark a stale result
  TuneOptions options;    // as asked (without the cancel flag and progress callback)
  TuneResult result;
  std::shared_ptr<const RunHistory> before, after;  // nominal runs; null if not run
  double wall_s = 0.0;                              // start() to the end of the last run
};

class TuneRunner : public QObject {
  Q_OBJECT
  using Job = BackgroundJob<TuneProgress, std::shared_ptr<FinishedTuning>>;

 public:
  explicit TuneRunner(QObject* parent = nullptr);
  ~TuneRunner() override;

  /// How often the UI thread looks into the mailbox while a tuning runs.
  static constexpr std::chrono::milliseconds kPollInterval = Job::kPollInterval;
  /// progressed() at most this often (ten times a second).
  static constexpr std::chrono::milliseconds kProgressInterval = Job::kProgressInterval;

  /// Tunes `base` with `options` (their cancel and progress are the runner's). False if one is
  /// running. The options are not checked here: tuneController() refuses bad ones (invalid).
  bool start(const Scenario& base, const TuneOptions& options);
  /// Asks the search to stop; returns at once (finished() follows).
  void cancel() { job_.cancel(); }
  /// From start() until finished() is emitted.
  bool busy() const { return job_.busy(); }
  /// The last progress shown (UI thread).
  const TuneProgress& progress() const { return progress_; }
  /// Seconds since start() (of the last tuning once it ended).
  double elapsed_s() const { return job_.elapsed_s(); }

 signals:
  /// The newest progress (UI thread, at most every kProgressInterval).
  void progressed(const kjosim::TuneProgress& progress);
  /// The tuning ended; `tuning->result.cancelled` says whether it was cancelled.
  void finished(std::shared_ptr<const kjosim::ui::FinishedTuning> tuning);

 private:
  void finish(std::shared_ptr<FinishedTuning> done);  // UI thread (the job's outcome)

  TuneProgress progress_;  // UI thread only
  Job job_;
};

}  // namespace kjosim::ui
