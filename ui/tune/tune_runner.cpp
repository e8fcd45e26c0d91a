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

TuneRunner::TuneRunner(QObject* parent)
    : QObject(parent),
      job_({[this](const TuneProgress& p) {
              progress_ = p;
              emit progressed(progress_);
            },
            [this](std::shared_ptr<FinishedTuning> done) { finish(std::move(done)); }}) {}

TuneRunner::~TuneRunner() = default;  // job_ abandons the tuning: cancels and joins

bool TuneRunner::start(const Scenario& base, const TuneOptions& options) {
  if (job_.busy()) return false;
  progress_ = TuneProgress{};
  progress_.budget = options.budget;
  TuneOptions asked = options;
  asked.cancel = nullptr;
  asked.progress = nullptr;
  return job_.start([base, asked](Job::Context& job) {
    const auto t0 = std::chrono::steady_clock::now();
    auto out = std::make_shared<FinishedTuning>();
    out->base = base;
    out->base_json = sessionToJson(base);
    out->options = asked;
    // Cancel ends the search only (the kept set still gets its overlay run); abandon all runs.
    out->before = nominalRun(base, job.abandonFlag());
    TuneOptions run = asked;
    run.cancel = &job.cancelFlag();
    run.progress = [&job](const TuneProgress& p) { job.postProgress(p); };
    out->result = tuneController(base, run);
    if (!out->result.invalid) {
      Scenario tuned = base;
      tuned.controller = out->result.after;
      out->after = nominalRun(tuned, job.abandonFlag());
    }
    out->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  });
}

void TuneRunner::finish(std::shared_ptr<FinishedTuning> done) {
  progress_.candidates = done->result.candidates;
  progress_.runs = done->result.runs;
  emit finished(std::shared_ptr<const FinishedTuning>(std::move(done)));
}

}  // namespace kjosim::ui
