// The search of tuneController() (tune.h, docs/tuning.md), internal to kjosim_engine:
// class Tuner runs NLopt over the unit cube of the box (tune_search.cpp) and checks each
// candidate in fail-fast stages and over the long session (tune_candidates.cpp); the runs of a
// stage go to runBatch() (tune_runs.cpp). A Tuner belongs to the thread that calls
// tuneController(): only runBatch() starts threads, and it joins them before it returns.
#pragma once

#include <atomic>
#include <chrono>
#include <limits>
#include <map>
#include <nlopt.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/tune/tune.h"
#include "engine/tune/tune_judge.h"

namespace kjosim::tune_detail {

using Clock = std::chrono::steady_clock;
constexpr double kAbortCost = 1e4;  // a nominal run that aborted

// The long check's fallbacks: switching functions whose boundary layer does not decay.
constexpr std::pair<SwitchingFunction, double> kFallbacks[] = {{SwitchingFunction::Sat, 0.05},
                                                               {SwitchingFunction::Sat, 0.2},
                                                               {SwitchingFunction::Tanh, 0.05},
                                                               {SwitchingFunction::Tanh, 0.2}};

inline bool cancelled(const std::atomic<bool>* cancel) {
  return cancel != nullptr && cancel->load(std::memory_order_relaxed);
}

/// `jobs` as asked (0: the hardware's threads), at most kMaxStudyJobs.
unsigned resolveJobs(unsigned jobs);

/// Runs every scenario of a batch, results by index (never by finishing order).
std::vector<TuneRunFigures> runBatch(const std::vector<Scenario>& scenarios,
                                     const TuneOptions& options, unsigned jobs);

/// v printed with `precision` significant digits (the tuner's words).
std::string fmt(double v, int precision = 3);
std::string joinWords(const std::vector<std::string>& v, const char* sep);

struct Stage {
  std::string name;
  std::vector<Scenario> scenarios;  // controller replaced per candidate
  std::vector<std::string> labels;  // per scenario, for constraint names
};

struct Evaluation {
  std::vector<double> values;  // the parameter values, in box order
  ControllerParams params;     // as evaluated (the long check may change the switching function)
  double cost = std::numeric_limits<double>::infinity();
  double rms_deg = 0.0;             // nominal: the cost of a passing set
  double worst_rms_deg = 0.0;       // over every run of the short stages: what the target holds for
  bool pass = false;                // every short stage (nominal, robust, variations) passed
  bool with_margin = false;         // and with the margin on every limit
  int failed_stage = -1;            // -1: none
  std::vector<std::string> broken;  // the checks that broke in the failed stage
  TuneRunFigures nominal;
  int long_state = 0;  // 0 not checked, 1 holds, -1 fails
  TuneRunFigures long_figures;
  std::string switching_note;
  bool accepted(bool long_enabled) const { return pass && (!long_enabled || long_state == 1); }
};

class Tuner {
 public:
  Tuner(const Scenario& base, const TuneOptions& options, TuneResult& result)
      : base_(base),
        opt_(options),
        res_(result),
        jobs_(resolveJobs(options.jobs)),
        start_(Clock::now()) {
    limits_ = limitsOf(base);
    buildStages();
  }

  void run();

 private:
  const Scenario& base_;
  const TuneOptions& opt_;
  TuneResult& res_;
  unsigned jobs_;
  Clock::time_point start_;
  Limits limits_{};
  std::vector<Stage> stages_;
  std::optional<Scenario> long_scenario_;  // set when the long check applies
  std::map<std::vector<double>, Evaluation> seen_;
  std::optional<Evaluation> best_;
  std::string stage_name_ = "before";
  bool stop_target_ = false;
  int fallback_tries_ = 0;
  nlopt::opt* active_ = nullptr;
  std::map<std::pair<std::string, std::string>, long long> failures_;  // {check, stage}: count

  ControllerParams paramsOf(const std::vector<double>& values) const {
    ControllerParams p = base_.controller;
    for (std::size_t i = 0; i < opt_.box.size(); ++i) setNumberField(p, opt_.box[i].key, values[i]);
    return p;
  }
  bool longEnabled() const { return long_scenario_.has_value(); }

  void buildStages();
  std::vector<TuneRunFigures> runStage(const Stage& st, const ControllerParams& p) {
    std::vector<Scenario> scs = st.scenarios;
    for (auto& sc : scs) sc.controller = p;
    res_.runs += static_cast<long long>(scs.size());
    return runBatch(scs, opt_, jobs_);
  }
  /// The short stages, fail fast: fills pass, with_margin, failed_stage, nominal, rms, cost.
  void evaluateShort(Evaluation& ev);
  Evaluation evaluate(const std::vector<double>& values);
  TuneRunFigures runLong(const ControllerParams& p) {
    Scenario s = *long_scenario_;
    s.controller = p;
    ++res_.runs;
    return tuneRunFigures(s, opt_, opt_.cancel);
  }
  bool longHolds(const TuneRunFigures& f) const { return judge(f, limits_, 0.0).pass; }
  /// The long check of a set that passes the short stages: holds as it is, or with a fallback
  /// switching function (which must pass the short stages again, and the target when
  /// `need_target`). Updates ev (params, figures, note, long_state, cost).
  void checkLong(Evaluation& ev, bool need_target, int* tries_left);
  bool meetsTarget(const Evaluation& ev) const {
    return ev.pass && ev.with_margin && ev.worst_rms_deg <= opt_.target_rms_deg;
  }
  double objective(const std::vector<double>& u);
  void report();
  void optimise(nlopt::algorithm algorithm, long long evals, std::vector<double>& u);
  std::vector<TuneConstraint> constraintsOf(const std::string& stage,
                                            const std::vector<std::string>& labels,
                                            const std::vector<TuneRunFigures>& figures) const;
  std::vector<TuneConstraint> fullCheck(const ControllerParams& p, bool* passes);
  void keep(const Evaluation& ev);

 public:
  /// The failure counts, most candidates first (then by check and stage: a stable order).
  std::vector<TuneFailureCount> failureCounts() const {
    std::vector<TuneFailureCount> out;
    for (const auto& [key, n] : failures_) out.push_back({key.first, key.second, n});
    std::stable_sort(out.begin(), out.end(),
                     [](const auto& a, const auto& b) { return a.candidates > b.candidates; });
    return out;
  }

 private:
  static double objectiveThunk(const std::vector<double>& u, std::vector<double>&, void* data) {
    return static_cast<Tuner*>(data)->objective(u);
  }
};

}  // namespace kjosim::tune_detail
