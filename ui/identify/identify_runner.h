// One identification fit (engine/identify/identify.h) as a background job: the recording and
// the options go in by value, the engine's IdentifyOutcome comes back once. The fit has no
// progress of its own to report; the dialog shows a busy bar and Cancel while it runs past
// kQuietFor (a short fit shows no bar at all).
//
// UI thread only (the job never calls Qt: BackgroundJob, ui/widgets/worker_mailbox.h).
#pragma once

#include <QObject>
#include <chrono>
#include <memory>

#include "engine/identify/identify.h"
#include "ui/widgets/worker_mailbox.h"

namespace kjosim::ui {

class IdentifyRunner : public QObject {
  Q_OBJECT
  using Job = BackgroundJob<Nothing, IdentifyOutcome>;

 public:
  /// A fit shorter than this shows no progress and no Cancel (issue 26: "if it takes > 0.3 s").
  static constexpr std::chrono::milliseconds kQuietFor{300};

  explicit IdentifyRunner(QObject* parent = nullptr);
  ~IdentifyRunner() override;  // cancels and joins a running fit; no signal after it

  /// Fits `recording` in the background. False (nothing started) while a fit runs.
  bool start(std::shared_ptr<const Recording> recording, const IdentifyOptions& options);
  /// Asks the fit to stop; finished() follows with the refusal "cancelled".
  void cancel() { job_.cancel(); }
  bool busy() const { return job_.busy(); }
  /// Seconds since start() (of the last fit once it finished).
  double elapsed_s() const { return job_.elapsed_s(); }

  /// Tests: each fit waits until the flag is cleared (or the fit is cancelled) before it
  /// starts, so a test can press Cancel on a fit that is surely still running.
  void holdForTests(std::shared_ptr<std::atomic<bool>> hold) { hold_ = std::move(hold); }

 signals:
  /// On the UI thread, once per start(): the engine's outcome (a fit or a refusal).
  void finished(const kjosim::IdentifyOutcome& outcome);

 private:
  std::shared_ptr<std::atomic<bool>> hold_;
  Job job_;
};

}  // namespace kjosim::ui
