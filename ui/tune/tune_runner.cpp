#include "ui/tune/tune_runner.h"

#include <stdexcept>

#include "engine/io/io.h"

namespace kjosim::ui {

namespace {

/// The nominal run of `scenario` as the charts draw it; null when it cannot run or was stopped.
std::shared_ptr<const RunHistory> nominalRun(const Scenario& scenario,
                                             const std::atomic<bool>& quit) {
  try {
    Simulation sim(scenario);
    auto history = std::make_shared<RunHistory>();
    while (!quit && sim.advance()) history->append(sim.sample());
    if (quit) return nullptr;
    return history;
  } catch (const std::invalid_argument&) {
    return nullptr;  // the tuner says why in its message (it checks the same scenario)
  }
}

}  // namespace

TuneRunner::TuneRunner(QObject* parent) : QObject(parent) {
  poll_.setInterval(kPollInterval);
  connect(&poll_, &QTimer::timeout, this, &TuneRunner::poll);
}

TuneRunner::~TuneRunner() {
  quit_ = true;
  cancel_ = true;
  join();
}

void TuneRunner::join() {
  if (thread_.joinable()) thread_.join();
}

bool TuneRunner::start(const Scenario& base, const TuneOptions& options) {
  if (busy_) return false;
  join();  // the last tuning's thread has left its last statement (its outcome was taken)
  busy_ = true;
  cancel_ = false;
  quit_ = false;
  progress_ = TuneProgress{};
  progress_.budget = options.budget;
  progress_pending_ = false;
  mailbox_.clear();
  throttle_.restart();
  clock_.start();
  TuneOptions asked = options;
  asked.cancel = nullptr;
  asked.progress = nullptr;
  thread_ = std::thread([this, base, asked] {
    lowerWorkerPriority();  // the tuner's batch workers, started from here, inherit it
    const auto t0 = std::chrono::steady_clock::now();
    auto out = std::make_shared<FinishedTuning>();
    out->base = base;
    out->base_json = sessionToJson(base);
    out->options = asked;
    out->before = nominalRun(base, quit_);
    TuneOptions run = asked;
    run.cancel = &cancel_;
    run.progress = [this](const TuneProgress& p) { mailbox_.postProgress(p); };
    out->result = tuneController(base, run);
    if (!out->result.invalid) {
      Scenario tuned = base;
      tuned.controller = out->result.after;
      out->after = nominalRun(tuned, quit_);
    }
    out->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    mailbox_.postOutcome(std::move(out));
  });
  poll_.start();
  return true;
}

void TuneRunner::cancel() {
  cancel_ = true;
}

double TuneRunner::elapsed_s() const {
  return busy_ ? static_cast<double>(clock_.nsecsElapsed()) * 1e-9 : last_elapsed_s_;
}

void TuneRunner::poll() {
  auto mail = mailbox_.take();
  if (mail.progress) {
    progress_ = *mail.progress;
    progress_pending_ = true;
  }
  // A report held back by the throttle is shown at a later poll, so the last figures appear.
  if (progress_pending_ && throttle_.due(clock_.elapsed(), mail.outcome.has_value())) {
    progress_pending_ = false;
    emit progressed(progress_);
  }
  if (!mail.outcome) return;
  join();  // the worker has left its last statement: returns at once
  poll_.stop();
  last_elapsed_s_ = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
  std::shared_ptr<FinishedTuning> done = std::move(*mail.outcome);
  progress_.candidates = done->result.candidates;
  progress_.runs = done->result.runs;
  busy_ = false;
  emit finished(std::shared_ptr<const FinishedTuning>(std::move(done)));
}

}  // namespace kjosim::ui
