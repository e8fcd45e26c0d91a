// The study's runner (study.h): one run as the study does it, the shard's runs on the worker
// pool (engine/run/parallel_runs.h), the metrics row of each and the worst run.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "engine/run/parallel_runs.h"
#include "engine/study/study.h"

namespace kjosim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double opt(const std::optional<double>& v) {
  return v ? *v : kNaN;
}

}  // namespace

MemberResult resultOf(long long run, const RunMetrics& m, const std::optional<Fault>& fault) {
  MemberResult r;
  r.run = run;
  r.metrics = {m.rms_error_rad,
               m.max_error_rad,
               opt(m.rms_error_after_reach_rad),
               opt(m.max_error_after_reach_rad),
               opt(m.reaching_time_s),
               opt(m.ts_bound_s),
               m.peak_current_A,
               m.current_sq_integral_A2s,
               m.saturation_time_s,
               static_cast<double>(m.saturation_events),
               m.stop_contact_time_s,
               static_cast<double>(m.stop_contact_events),
               m.chattering_index_A_per_s,
               static_cast<double>(m.steps),
               m.duration_s,
               fault ? fault->t_s : kNaN};
  r.level = m.verdict.level;
  bool first = true;
  for (const auto& reason : m.verdict.reasons) {
    r.reasons += (r.reasons.empty() ? "" : " | ") + reason.text;
    if (first && reason.level == r.level) {
      r.first_t_s = reason.t_s;
      r.kind = reason.what;
      first = false;
    }
  }
  return r;
}

MemberResult resultOfInvalid(long long run, const std::string& why) {
  MemberResult r;
  r.run = run;
  r.metrics.fill(kNaN);
  r.metrics[kStudyMetricNames.size() - 1] = 0.0;  // aborted at t = 0: it never started
  r.level = VerdictLevel::NotOk;
  r.reasons = "cannot run: " + why;
  r.kind = kCannotRunReason;
  return r;
}

MemberResult runStudyMember(const Study& study, const StudySamples& samples, long long run,
                            StudyEnvelope* envelope, const std::atomic<bool>* cancel) {
  const Scenario sc = memberScenario(study, samples, run);
  std::optional<Simulation> sim;
  try {
    sim.emplace(sc);
  } catch (const std::exception& e) {  // a sampled profile that breaks a cross-field rule
    return resultOfInvalid(run, e.what());
  }
  const long long spb = study.stepsPerBin(), grid = run / study.members;
  std::array<double, kEnvelopeSignals.size()> peak{};
  long long bin = 0, in_bin = 0;
  auto flush = [&] {
    if (envelope && in_bin > 0) {
      for (std::size_t k = 0; k < peak.size(); ++k) envelope->at(grid, bin, k).add(peak[k]);
    }
    in_bin = 0;
  };
  long long n = 0;
  while (sim->advance()) {
    const Sample& s = sim->sample();
    for (std::size_t k = 0; k < peak.size(); ++k) {
      const double v = signalSpec(kEnvelopeSignals[k]).read(s);
      if (in_bin == 0 || std::fabs(v) > std::fabs(peak[k])) peak[k] = v;
    }
    ++n;
    if (++in_bin == spb) {  // a count, not n % spb: no integer division per step
      flush();
      ++bin;
    }
    if (cancel && n % kCancelCheckSteps == 0 && cancel->load(std::memory_order_relaxed)) {
      MemberResult r;  // not a result: the caller drops it
      return r;
    }
  }
  flush();
  return resultOf(run, sim->metrics(), sim->fault());
}

StudyRunResult runStudy(const Study& study, const StudyRunOptions& options) {
  if (options.shard.count < 1 || options.shard.index < 1 ||
      options.shard.index > options.shard.count)
    throw std::invalid_argument("shard must be K/N with 1 <= K <= N");
  if (study.members < 1 || study.runs() > kMaxStudyRuns)
    throw std::invalid_argument("study has too many runs");
  const StudySamples samples = sampleStudy(study);
  std::vector<long long> todo;
  for (long long r = 0; r < study.runs(); ++r) {
    if (options.shard.contains(r)) todo.push_back(r);
  }
  StudyRunResult out;
  out.results.resize(static_cast<std::size_t>(study.runs()));
  const unsigned jobs = parallelWorkers(options.jobs, todo.size());
  const long long grid_points = study.gridPoints(), bins = study.envelopeBins();
  // One envelope per worker, merged at the end (exact: counts in fixed cells, min and max).
  std::vector<StudyEnvelope> local(jobs, StudyEnvelope(grid_points, bins));
  ParallelRunsOptions pool;
  pool.workers = jobs;
  pool.cancel = options.cancel;
  if (options.progress) {
    pool.progress = [&](std::size_t done, std::size_t total) {
      options.progress(static_cast<long long>(done), static_cast<long long>(total));
    };
  }
  const ParallelRunsOutcome ran = runParallel(todo.size(), pool, [&](std::size_t i, unsigned w) {
    const long long run = todo[i];
    // A cancelled run leaves partial bins in local[w]: the study is then not complete and its
    // envelope is not reported.
    MemberResult r = runStudyMember(study, samples, run, &local[w], options.cancel);
    if (!r.ran()) return false;
    out.results[static_cast<std::size_t>(run)] = std::move(r);  // own slot: no data race
    return true;
  });
  out.cancelled = ran.stopped;
  // A cancelled study reports no envelope (and returns at once: no merge of partial bins).
  if (!out.cancelled) {
    out.envelope = std::move(local[0]);
    for (std::size_t w = 1; w < local.size(); ++w) out.envelope.merge(local[w]);
  }
  out.runs_done = static_cast<long long>(ran.done);
  return out;
}

long long worstRun(const std::vector<MemberResult>& results) {
  long long worst = -1;
  auto key = [](const MemberResult& r) {
    auto nanLow = [](double v) { return std::isnan(v) ? -1.0 : v; };
    return std::make_tuple(static_cast<int>(r.level), nanLow(r.metrics[8]), nanLow(r.metrics[0]));
  };
  for (const auto& r : results) {
    if (!r.ran()) continue;
    if (worst < 0 || key(r) > key(results[static_cast<std::size_t>(worst)])) worst = r.run;
  }
  return worst;
}

}  // namespace kjosim
