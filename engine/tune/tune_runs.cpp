// The tuner's candidate runs (tune.h, tuner.h): the figures of one run as the tuner
// judges it, the scaled plants of the robust stage, and a batch of runs on the worker pool
// (engine/run/parallel_runs.h).
#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/run/parallel_runs.h"
#include "engine/schema/phrase.h"
#include "engine/study/study.h"
#include "engine/tune/tune_words.h"
#include "engine/tune/tuner.h"

namespace kjosim {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

using tune_detail::cancelled;

}  // namespace

namespace tune_detail {

std::vector<TuneRunFigures> runBatch(const std::vector<Scenario>& scenarios,
                                     const TuneOptions& options) {
  std::vector<TuneRunFigures> out(scenarios.size());
  ParallelRunsOptions pool;
  pool.workers = parallelWorkers(options.jobs, scenarios.size());
  // No cancel here: each run checks options.cancel itself, and a cancelled batch is dropped.
  runParallel(scenarios.size(), pool, [&](std::size_t i, unsigned) {
    out[i] = tuneRunFigures(scenarios[i], options, options.cancel);
    return true;
  });
  return out;
}

}  // namespace tune_detail

Scenario scaledPlantScenario(const Scenario& base, double mass_factor, double friction_factor) {
  Scenario sc = base;
  const PlantParameters plant = derivePlant(base.profile);
  // The moving segment's mass scales its inertia and its gravity torque alike.
  sc.profile.overrides.inertia_kgm2 = plant.inertia_kgm2 * mass_factor;
  sc.profile.overrides.gravity_Nm = plant.gravity_Nm * mass_factor;
  sc.profile.overrides.viscous_Nms_per_rad = plant.viscous_Nms_per_rad * friction_factor;
  sc.profile.overrides.coulomb_Nm = plant.coulomb_Nm * friction_factor;
  return sc;
}

namespace {

/// A protocol run judged by its worst block (docs/tuning.md): the block with the worst verdict,
/// of those the one with the highest RMS error, gives the figures the search and the checks
/// read, so a gain set that is fine on average but fails one exercise is not taken for good.
void judgeWorstBlock(const RunMetrics& m, TuneRunFigures& f) {
  const BlockMetrics* worst = nullptr;
  for (const BlockMetrics& b : m.blocks) {
    if (!b.whole.ran) continue;
    const RunMetrics& bm = b.whole.metrics;
    if (!worst || bm.verdict.level > worst->whole.metrics.verdict.level ||
        (bm.verdict.level == worst->whole.metrics.verdict.level &&
         bm.rms_error_rad > worst->whole.metrics.rms_error_rad))
      worst = &b;
  }
  if (!worst) return;
  const RunMetrics& bm = worst->whole.metrics;
  f.rms_error_deg = bm.rms_error_rad * kRadToDeg;
  f.max_error_deg = bm.max_error_rad * kRadToDeg;
  f.peak_current_A = bm.peak_current_A;
  f.chattering_A_per_s = bm.chattering_index_A_per_s;
  f.verdict = bm.verdict.level;
  f.verdict_summary = fillTemplate(tune_words::kWorstBlock, {worst->name, bm.verdict.summary});
}

}  // namespace

TuneRunFigures tuneRunFigures(const Scenario& scenario, const TuneOptions& options,
                              const std::atomic<bool>* cancel) {
  TuneRunFigures f;
  // The start-up as the verdict takes it: with start = approach it is the approach (docs/model.md
  // §9.2), so the tuner judges the exercise, not the device's approach to it.
  const double startup_s = scenario.run.start == StartMode::Approach
                               ? exerciseStart_s(scenario.run)
                               : scenario.profile.clinical.startup_s;
  const double rms_from_s = options.rms_after_s >= 0.0 ? options.rms_after_s : startup_s;
  std::optional<Simulation> sim;
  try {
    sim.emplace(scenario);
  } catch (const std::exception& e) {
    f.ran = true;
    f.aborted = true;
    f.verdict = VerdictLevel::NotOk;
    f.verdict_summary = e.what();
    return f;
  }
  double sum_e2 = 0.0, variation = 0.0, last_i = 0.0, first_t = -1.0, last_t = 0.0;
  long long n_rms = 0, steps = 0;
  bool have_last = false;
  while (sim->advance()) {
    if (++steps % kCancelCheckSteps == 0 && cancelled(cancel)) return f;
    const Sample& s = sim->sample();
    const double e_deg = std::fabs(s.error_rad) * kRadToDeg;
    if (s.t_s >= rms_from_s) {
      sum_e2 += e_deg * e_deg;
      ++n_rms;
    }
    if (s.t_s >= startup_s) {
      f.max_error_deg = std::max(f.max_error_deg, e_deg);
      if (have_last) variation += std::fabs(s.current_A - last_i);
      if (first_t < 0.0) first_t = s.t_s;
      last_t = s.t_s;
      last_i = s.current_A;
      have_last = true;
    }
    if (s.t_s >= options.current_after_s)
      f.peak_current_A = std::max(f.peak_current_A, std::fabs(s.current_A));
  }
  f.ran = true;
  f.aborted = sim->fault().has_value();
  f.rms_error_deg = n_rms > 0 ? std::sqrt(sum_e2 / static_cast<double>(n_rms)) : 0.0;
  f.chattering_A_per_s = last_t > first_t && first_t >= 0.0 ? variation / (last_t - first_t) : 0.0;
  const RunMetrics m = sim->metrics();
  f.verdict = f.aborted ? VerdictLevel::NotOk : m.verdict.level;
  f.verdict_summary = f.aborted ? sim->fault()->message() : m.verdict.summary;
  if (!f.aborted && !m.blocks.empty()) judgeWorstBlock(m, f);
  return f;
}

}  // namespace kjosim
