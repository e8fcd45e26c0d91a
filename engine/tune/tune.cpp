// The robust gain tuner (engine/tune/tune.h, docs/tuning.md): NLopt's CRS2-LM then BOBYQA over the
// unit cube of the box, each candidate checked in fail-fast stages of runs on worker threads.
#include "engine/tune/tune.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <nlopt.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "engine/control/control_law.h"
#include "engine/io/io_internal.h"
#include "engine/study/study.h"
#include "engine/study/study_presets.h"
#include "engine/tune/tune_judge.h"

namespace kjosim {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kRadToDeg = 57.29577951308232;
constexpr double kAbortCost = 1e4;     // a nominal run that aborted
constexpr double kStagePenalty = 100;  // per stage not passed (cost of a failing candidate)
constexpr double kMaxRmsCost_deg = 90.0;
constexpr double kGlobalShare = 0.6;   // of the budget for the global stage (the rest: local)
constexpr int kSignificantDigits = 4;  // tuned values are rounded to this (readable files)

/// Numeric value of a ControllerParams field by key.
class NumberGetter final : public NumericFieldVisitor {
 public:
  explicit NumberGetter(std::string_view key) : key_(key) {}
  void number(const NumberSpec& spec, double& value) override {
    if (!found && spec.key == key_) {
      found = true;
      value_ = value;
    }
  }
  void optionalNumber(const NumberSpec&, std::optional<double>&) override {}
  void integer(const IntegerSpec&, long long&) override {}
  bool found = false;
  double value() const { return value_; }

 private:
  std::string key_;
  double value_ = 0.0;
};

double controllerValue(const ControllerParams& p, const std::string& key) {
  NumberGetter g(key);
  ControllerParams copy = p;
  visitFields(g, copy);
  return g.value();
}

/// v to kSignificantDigits digits, as the nearest double of that decimal (prints short).
double roundSignificant(double v) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", kSignificantDigits, v);
  return std::strtod(buf, nullptr);
}

double fromUnit(const TuneParameter& p, double u) {
  u = std::clamp(u, 0.0, 1.0);
  const double v = p.log_scale
                       ? std::exp(std::log(p.low) + u * (std::log(p.high) - std::log(p.low)))
                       : p.low + u * (p.high - p.low);
  return std::clamp(roundSignificant(v), p.low, p.high);
}

double toUnit(const TuneParameter& p, double v) {
  v = std::clamp(v, p.low, p.high);
  const double u = p.log_scale
                       ? (std::log(v) - std::log(p.low)) / (std::log(p.high) - std::log(p.low))
                       : (v - p.low) / (p.high - p.low);
  return std::clamp(u, 0.0, 1.0);
}

unsigned resolveJobs(unsigned jobs) {
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  return std::min(jobs, kMaxStudyJobs);
}

bool cancelled(const std::atomic<bool>* cancel) {
  return cancel != nullptr && cancel->load(std::memory_order_relaxed);
}

/// Runs every scenario of a batch, results by index (never by finishing order).
std::vector<TuneRunFigures> runBatch(const std::vector<Scenario>& scenarios,
                                     const TuneOptions& options, unsigned jobs) {
  std::vector<TuneRunFigures> out(scenarios.size());
  const unsigned threads = std::min<unsigned>(jobs, static_cast<unsigned>(scenarios.size()));
  if (threads <= 1) {
    for (std::size_t i = 0; i < scenarios.size(); ++i)
      out[i] = tuneRunFigures(scenarios[i], options, options.cancel);
    return out;
  }
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < scenarios.size(); i = next++)
      out[i] = tuneRunFigures(scenarios[i], options, options.cancel);
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return out;
}

/// How far a ratio value/limit breaks its limit: r - 1 up to 10 times the limit, then growing
/// with log(r) without a cap. Graded all the way, so that among sets which all break a limit by
/// far (a device's encoder makes the chattering hundreds of times its limit) the search still
/// sees which one is nearer: a capped penalty is flat there and the search wanders blind.
double violationOf(double r) {
  if (!std::isfinite(r)) return 10.0;
  if (r <= 1.0) return 0.0;
  if (r <= 11.0) return r - 1.0;
  return 10.0 + std::log(r / 11.0);
}

}  // namespace

namespace tune_detail {

Limits limitsOf(const Scenario& sc) {
  const ClinicalLimits& c = sc.profile.clinical;
  return {c.max_error_deg, c.max_current_percent / 100.0 * sc.profile.drive.i_max_A,
          c.max_chattering_A_per_s};
}

Judgement judge(const TuneRunFigures& f, const Limits& lim, double margin) {
  Judgement j;
  if (!f.ran || f.aborted) {
    j.violation = 10.0;
    return j;
  }
  const double ratios[] = {f.max_error_deg / lim.max_error_deg,
                           f.peak_current_A / lim.max_current_A,
                           f.chattering_A_per_s / lim.max_chattering_A_per_s};
  bool within = true, headroom = true;
  for (double r : ratios) {
    if (!(r <= 1.0)) within = false;
    if (!(r <= 1.0 - margin)) headroom = false;
    j.violation += violationOf(r);
  }
  if (f.verdict != VerdictLevel::Ok) j.violation += f.verdict == VerdictLevel::NotOk ? 1.0 : 0.5;
  j.pass = within && f.verdict == VerdictLevel::Ok;
  j.with_margin = j.pass && headroom;
  return j;
}

}  // namespace tune_detail

namespace {

using tune_detail::judge;
using tune_detail::Judgement;
using tune_detail::Limits;
using tune_detail::limitsOf;

/// The checks a run breaks, in TuneFailureCount's words; "verdict" only when no limit broke (a
/// broken limit makes the verdict not OK too: the limit is the cause to name).
void addBrokenChecks(const TuneRunFigures& f, const Limits& lim, std::vector<std::string>& out) {
  auto add = [&](const char* check) {
    if (std::find(out.begin(), out.end(), check) == out.end()) out.emplace_back(check);
  };
  if (!f.ran || f.aborted) {
    add("aborted runs");
    return;
  }
  const bool error = !(f.max_error_deg <= lim.max_error_deg);
  const bool current = !(f.peak_current_A <= lim.max_current_A);
  const bool chattering = !(f.chattering_A_per_s <= lim.max_chattering_A_per_s);
  if (error) add("max error after start-up");
  if (current) add("peak current");
  if (chattering) add("chattering after start-up");
  if (!error && !current && !chattering && f.verdict != VerdictLevel::Ok) add("verdict");
}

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

std::string joinWords(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string fmt(double v, int precision = 3) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

std::string switchingName(SwitchingFunction f) {
  return std::string(kSwitchingNames[static_cast<std::size_t>(f)]);
}

// The long check's fallbacks: switching functions whose boundary layer does not decay.
constexpr std::pair<SwitchingFunction, double> kFallbacks[] = {{SwitchingFunction::Sat, 0.05},
                                                               {SwitchingFunction::Sat, 0.2},
                                                               {SwitchingFunction::Tanh, 0.05},
                                                               {SwitchingFunction::Tanh, 0.2}};
constexpr int kMaxSearchFallbackTries = 12;  // during the search (a bound on its cost)
constexpr int kMaxFinalLongCandidates = 5;   // passing sets tried over a long session at the end
constexpr double kLongFailPenalty = 50;      // cost added to a set that fails the long session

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

void Tuner::buildStages() {
  Stage nominal{"nominal", {base_}, {"nominal"}};
  stages_.push_back(nominal);
  Stage robust{"robust", {}, {}};
  if (opt_.dt_factor > 0.0 && opt_.dt_factor != 1.0) {
    Scenario sc = base_;
    sc.run.dt_s *= opt_.dt_factor;
    if (checkScenario(sc).empty()) {
      robust.scenarios.push_back(sc);
      robust.labels.push_back(fmt(opt_.dt_factor) + "x control period");
    }
  }
  const double m = opt_.mass_percent / 100.0, f = opt_.friction_percent / 100.0;
  const std::pair<double, double> corners[] = {{1 - m, 1}, {1 + m, 1}, {1, 1 - f}, {1, 1 + f}};
  const char* names[] = {"mass -", "mass +", "friction -", "friction +"};
  for (std::size_t i = 0; i < 4; ++i) {
    if ((i < 2 && m <= 0.0) || (i >= 2 && f <= 0.0)) continue;
    robust.scenarios.push_back(scaledPlantScenario(base_, corners[i].first, corners[i].second));
    robust.labels.push_back(std::string(names[i]) +
                            fmt(i < 2 ? opt_.mass_percent : opt_.friction_percent) + " %");
  }
  if (!robust.scenarios.empty()) stages_.push_back(robust);
  if (opt_.variations != "none" && opt_.variation_members > 0) {
    const StudyPreset* preset = findStudyPreset(opt_.variations);
    StudyRequest req;
    req.base = base_;
    req.variations = preset->variations;
    req.members = opt_.variation_members + 1;
    req.seed = opt_.seed;
    req.name = "Tuning variations";
    const PreparedStudy prepared = prepareStudy(req);
    for (const auto& v : prepared.used) res_.variation_fields.push_back(v.field);
    if (prepared.study && !prepared.used.empty()) {
      const StudySamples samples = sampleStudy(*prepared.study);
      Stage var{"variations", {}, {}};
      for (long long r = 1; r < prepared.study->members; ++r) {
        var.scenarios.push_back(memberScenario(*prepared.study, samples, r));
        var.labels.push_back("member " + std::to_string(r));
      }
      stages_.push_back(var);
    }
  }
  if (opt_.long_session_s > 0.0) {
    Scenario sc = base_;
    sc.run.duration_s = std::max(sc.run.duration_s, opt_.long_session_s);
    sc.run.continuous = false;
    const FieldProblems problems = checkScenario(sc);
    if (problems.empty()) {
      long_scenario_ = sc;
    } else {
      res_.switching_note = "No long-session check: the exercise cannot run " +
                            fmt(opt_.long_session_s) + " s (" + problems.front().str() + ").";
    }
  }
}

void Tuner::evaluateShort(Evaluation& ev) {
  const int n_stages = static_cast<int>(stages_.size());
  ev.pass = false;
  ev.with_margin = true;
  for (int s = 0; s < n_stages; ++s) {
    const std::vector<TuneRunFigures> figs =
        runStage(stages_[static_cast<std::size_t>(s)], ev.params);
    if (cancelled(opt_.cancel)) {
      ev.failed_stage = s;
      ev.cost = std::numeric_limits<double>::infinity();
      return;
    }
    bool pass = true, margin = true;
    double violation = 0.0;
    for (const auto& f : figs) {
      const Judgement j = judge(f, limits_, opt_.margin);
      if (s == 0) ev.worst_rms_deg = 0.0;
      ev.worst_rms_deg = std::max(ev.worst_rms_deg, f.rms_error_deg);
      pass = pass && j.pass;
      margin = margin && j.with_margin;
      violation += j.violation;
    }
    if (!pass) {
      ev.broken.clear();
      for (const auto& f : figs) addBrokenChecks(f, limits_, ev.broken);
    }
    if (s == 0) {
      ev.nominal = figs.front();
      ev.rms_deg = figs.front().rms_error_deg;
      if (!figs.front().ran || figs.front().aborted || !std::isfinite(ev.rms_deg)) {
        if (ev.broken.empty()) ev.broken = {"aborted runs"};  // a NaN error aborts it too
        ev.failed_stage = 0;
        ev.with_margin = false;
        ev.cost = kAbortCost;
        return;
      }
    }
    const double rms = std::min(ev.rms_deg, kMaxRmsCost_deg);
    if (!pass) {
      ev.failed_stage = s;
      ev.with_margin = false;
      // Graded beyond 50 too (log), for the same reason as violationOf().
      const double graded = violation <= 50.0 ? violation : 50.0 + std::log(violation / 50.0);
      ev.cost = rms + kStagePenalty * (n_stages - s) + graded;
      return;
    }
    ev.with_margin = ev.with_margin && margin;
  }
  ev.failed_stage = -1;
  ev.pass = true;
  ev.cost = ev.rms_deg;
}

void Tuner::checkLong(Evaluation& ev, bool need_target, int* tries_left) {
  if (!longEnabled() || ev.long_state != 0 || !ev.pass) return;
  const std::string saved_stage = stage_name_;
  stage_name_ = "long session";
  report();
  ev.long_figures = runLong(ev.params);
  const std::string len = fmt(long_scenario_->run.duration_s) + " s";
  // A law without a switching function (PD) has nothing to switch.
  const bool switches = controlLaw(ev.params.type).uses("switching");
  const std::string sw =
      switches ? " with the " + switchingName(ev.params.switching) + " switching function" : "";
  if (cancelled(opt_.cancel)) {
    stage_name_ = saved_stage;
    return;
  }
  if (longHolds(ev.long_figures)) {
    ev.long_state = 1;
    ev.switching_note = "The tuned set holds over a " + len + " session" + sw + " (chattering " +
                        fmt(ev.long_figures.chattering_A_per_s) + " A/s); kept.";
    stage_name_ = saved_stage;
    return;
  }
  const TuneRunFigures failed = ev.long_figures;
  const std::string why =
      "Over a " + len + " session " +
      (switches ? "the " + switchingName(ev.params.switching) + " switching function"
                : std::string("the set")) +
      " gives " +
      (failed.aborted ? std::string("an aborted run")
                      : "chattering " + fmt(failed.chattering_A_per_s) + " A/s, peak current " +
                            fmt(failed.peak_current_A) + " A, verdict " +
                            std::string(verdictWords(failed.verdict)));
  // The paper's pseudo-sign tends to sign as chi(t) -> 0: a boundary layer that does not decay
  // may hold where it chatters.
  const bool decaying = switches && (ev.params.switching == SwitchingFunction::PseudoSign ||
                                     ev.params.switching == SwitchingFunction::Sign);
  stage_name_ = "switching";
  for (const auto& [fn, phi] : kFallbacks) {
    if (!decaying || *tries_left <= 0 || cancelled(opt_.cancel)) break;
    --*tries_left;
    Evaluation alt = ev;
    alt.params.switching = fn;
    alt.params.phi = phi;
    alt.long_figures = runLong(alt.params);
    if (!longHolds(alt.long_figures)) continue;
    evaluateShort(alt);
    if (!alt.pass || (need_target && !meetsTarget(alt))) continue;
    alt.long_state = 1;
    alt.switching_note = why + "; switched to " + switchingName(fn) + " with phi = " + fmt(phi) +
                         " rad/s, which holds there (chattering " +
                         fmt(alt.long_figures.chattering_A_per_s) + " A/s) and passes every check.";
    ev = alt;
    stage_name_ = saved_stage;
    return;
  }
  stage_name_ = saved_stage;
  ev.long_figures = failed;
  ev.long_state = -1;
  ev.switching_note = why + (decaying ? "; no sat or tanh boundary layer tried held there" : "") +
                      ": the set fails the long session.";
  ev.cost = ev.rms_deg + kLongFailPenalty;
}

Evaluation Tuner::evaluate(const std::vector<double>& values) {
  Evaluation ev;
  ev.values = values;
  ev.params = paramsOf(values);
  evaluateShort(ev);
  if (meetsTarget(ev) && !cancelled(opt_.cancel)) {
    int tries = kMaxSearchFallbackTries - fallback_tries_;
    const int before = tries;
    checkLong(ev, true, &tries);
    fallback_tries_ += before - tries;
  }
  if (!cancelled(opt_.cancel)) {
    ++res_.evaluated;
    if (!ev.pass && ev.failed_stage >= 0) {
      for (const std::string& check : ev.broken)
        ++failures_[{check, stages_[static_cast<std::size_t>(ev.failed_stage)].name}];
    } else if (ev.long_state == -1) {
      ++failures_[{"long session", "long session"}];
    }
  }
  return ev;
}

double Tuner::objective(const std::vector<double>& u) {
  // NLopt may go on evaluating (CRS2 fills its population) after force_stop: nothing runs then.
  if (stop_target_ || cancelled(opt_.cancel) || res_.candidates >= opt_.budget) {
    if (active_) active_->force_stop();
    return best_ ? best_->cost : kAbortCost;
  }
  std::vector<double> values(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) values[i] = fromUnit(opt_.box[i], u[i]);
  ++res_.candidates;
  auto it = seen_.find(values);
  Evaluation ev = it != seen_.end() ? it->second : evaluate(values);
  if (it == seen_.end() && !cancelled(opt_.cancel)) seen_.emplace(values, ev);
  if (!cancelled(opt_.cancel) && (!best_ || ev.cost < best_->cost)) best_ = ev;
  if (meetsTarget(ev) && ev.accepted(longEnabled())) {
    stop_target_ = true;
    best_ = ev;
    if (active_) active_->force_stop();
  }
  if (res_.candidates >= opt_.budget && active_) active_->force_stop();
  report();
  return std::isfinite(ev.cost) ? ev.cost : kAbortCost;
}

void Tuner::report() {
  if (!opt_.progress) return;
  TuneProgress p;
  p.candidates = res_.candidates;
  p.budget = opt_.budget;
  p.runs = res_.runs;
  p.best_cost = best_ ? best_->cost : 0.0;
  p.best_rms_deg = best_ ? best_->rms_deg : 0.0;
  p.best_passes = best_ && best_->pass;
  p.elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
  p.stage = stage_name_;
  opt_.progress(p);
}

void Tuner::optimise(nlopt::algorithm algorithm, long long evals, std::vector<double>& u) {
  if (evals <= 0 || stop_target_ || cancelled(opt_.cancel)) return;
  nlopt::opt o(algorithm, static_cast<unsigned>(u.size()));
  active_ = &o;
  o.set_lower_bounds(std::vector<double>(u.size(), 0.0));
  o.set_upper_bounds(std::vector<double>(u.size(), 1.0));
  o.set_min_objective(&Tuner::objectiveThunk, this);
  o.set_maxeval(static_cast<int>(std::min<long long>(evals, std::numeric_limits<int>::max())));
  if (algorithm != nlopt::GN_CRS2_LM) {
    o.set_initial_step(0.1);
    o.set_xtol_rel(1e-4);
  }
  double f = 0.0;
  try {
    o.optimize(u, f);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {
  } catch (const std::invalid_argument&) {
  }
  active_ = nullptr;
  // Go on from our best point (NLopt's differs from it at most by the rounding of the values).
  if (best_) {
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = toUnit(opt_.box[i], best_->values[i]);
  }
}

std::vector<TuneConstraint> Tuner::constraintsOf(const std::string& stage,
                                                 const std::vector<std::string>& labels,
                                                 const std::vector<TuneRunFigures>& figs) const {
  // Per stage: the worst run of each limit (the run named in the constraint's name).
  std::vector<TuneConstraint> out;
  if (figs.empty()) return out;
  auto worst = [&](auto get) {
    std::size_t w = 0;
    for (std::size_t i = 1; i < figs.size(); ++i)
      if (get(figs[i]) > get(figs[w])) w = i;
    return w;
  };
  auto add = [&](const std::string& what, double value, double limit, const std::string& unit,
                 std::size_t run) {
    TuneConstraint c;
    c.stage = stage;
    c.name = stage + ": " + what + (figs.size() > 1 ? " (worst: " + labels[run] + ")" : "");
    c.value = value;
    c.limit = limit;
    c.margin = limit != 0.0 ? (limit - value) / limit : (value <= 0.0 ? 0.0 : -value);
    c.ok = value <= limit;
    c.unit = unit;
    out.push_back(c);
  };
  std::size_t aborted = 0, first_aborted = 0;
  for (std::size_t i = 0; i < figs.size(); ++i) {
    if (figs[i].aborted || !figs[i].ran) {
      if (aborted++ == 0) first_aborted = i;
    }
  }
  add("aborted runs", static_cast<double>(aborted), 0.0, "runs", first_aborted);
  std::size_t w = worst([](const TuneRunFigures& f) { return f.max_error_deg; });
  add("max error after start-up", figs[w].max_error_deg, limits_.max_error_deg, "deg", w);
  w = worst([](const TuneRunFigures& f) { return f.peak_current_A; });
  add("peak current after " + fmt(opt_.current_after_s) + " s", figs[w].peak_current_A,
      limits_.max_current_A, "A", w);
  w = worst([](const TuneRunFigures& f) { return f.chattering_A_per_s; });
  add("chattering after start-up", figs[w].chattering_A_per_s, limits_.max_chattering_A_per_s,
      "A/s", w);
  w = worst([](const TuneRunFigures& f) { return static_cast<double>(f.verdict); });
  add("verdict", static_cast<double>(figs[w].verdict), 0.0, "level", w);
  return out;
}

std::vector<TuneConstraint> Tuner::fullCheck(const ControllerParams& p, bool* passes) {
  std::vector<TuneConstraint> all;
  for (const Stage& st : stages_) {
    const auto figs = runStage(st, p);
    auto c = constraintsOf(st.name, st.labels, figs);
    all.insert(all.end(), c.begin(), c.end());
  }
  *passes = std::all_of(all.begin(), all.end(), [](const TuneConstraint& c) { return c.ok; });
  return all;
}

void Tuner::keep(const Evaluation& ev) {
  res_.after = ev.params;
  res_.after_figures = ev.nominal;
  if (!ev.switching_note.empty()) res_.switching_note = ev.switching_note;
}

void Tuner::run() {
  const std::size_t n = opt_.box.size();
  // Before: the session's own gains.
  res_.before_figures = tuneRunFigures(base_, opt_, opt_.cancel);
  res_.before_metrics = runToEnd(base_);
  res_.runs += 2;
  report();
  // Start: the session's values (clamped into the box) with a matched Mbar = J/km of the
  // nominal plant when Mbar is tuned (the model the adaptive law's Lemma 1 holds for).
  std::vector<double> u(n);
  const double matched = derivePlant(base_.profile).normalised_inertia;
  for (std::size_t i = 0; i < n; ++i) {
    const double v =
        opt_.box[i].key == "Mbar" ? matched : controllerValue(base_.controller, opt_.box[i].key);
    u[i] = toUnit(opt_.box[i], v);
  }
  nlopt::srand(opt_.seed);
  const long long global = std::max<long long>(
      1, static_cast<long long>(kGlobalShare * static_cast<double>(opt_.budget)));
  stage_name_ = "global";
  optimise(nlopt::GN_CRS2_LM, std::min(global, opt_.budget), u);
  stage_name_ = "local";
  optimise(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, opt_.budget - res_.candidates, u);
  // A local stage that converged early leaves budget: the global stage again.
  while (!stop_target_ && !cancelled(opt_.cancel) && res_.candidates < opt_.budget) {
    const long long before = res_.candidates;
    stage_name_ = "global";
    optimise(nlopt::GN_CRS2_LM, opt_.budget - res_.candidates, u);
    if (res_.candidates == before) break;
  }
  res_.cancelled = cancelled(opt_.cancel);
  res_.stopped_because = res_.cancelled                   ? "cancelled"
                         : stop_target_                   ? "target"
                         : res_.candidates >= opt_.budget ? "budget"
                                                          : "converged";
  if (!best_) {
    res_.after = res_.before;
    res_.after_figures = res_.before_figures;
    res_.after_metrics = res_.before_metrics;
    return;
  }
  if (res_.cancelled) {
    keep(*best_);
    res_.passes = best_->pass;
    res_.after_metrics = RunMetrics{};  // not run after a cancel (steps = 0)
    return;
  }
  // The kept set: the best one that also holds over a long session (searched among the best
  // passing sets when the search did not stop on an accepted one).
  Evaluation kept = *best_;
  if (longEnabled() && !kept.accepted(true)) {
    std::vector<Evaluation> passing;
    for (const auto& [values, ev] : seen_)
      if (ev.pass && ev.long_state != -1) passing.push_back(ev);
    std::stable_sort(passing.begin(), passing.end(),
                     [](const Evaluation& a, const Evaluation& b) { return a.cost < b.cost; });
    if (passing.size() > static_cast<std::size_t>(kMaxFinalLongCandidates))
      passing.resize(static_cast<std::size_t>(kMaxFinalLongCandidates));
    for (Evaluation& ev : passing) {
      int tries = static_cast<int>(std::size(kFallbacks));
      checkLong(ev, false, &tries);
      if (cancelled(opt_.cancel)) break;
      if (ev.long_state == 1) {
        kept = ev;
        break;
      }
      if (kept.long_state == 0) kept = ev;  // the best passing set, with its long failure
    }
  }
  keep(kept);
  stage_name_ = "checking";
  report();
  bool passes = false;
  res_.constraints = fullCheck(res_.after, &passes);
  if (longEnabled()) {
    const TuneRunFigures lf = kept.long_state != 0 ? kept.long_figures : runLong(res_.after);
    auto c = constraintsOf("long session", {"long session"}, {lf});
    res_.constraints.insert(res_.constraints.end(), c.begin(), c.end());
    passes = passes && longHolds(lf);
  }
  res_.passes = passes;
  res_.cancelled = cancelled(opt_.cancel);
  Scenario sc = base_;
  sc.controller = res_.after;
  res_.after_metrics = runToEnd(sc);
  ++res_.runs;
  stage_name_ = "done";
  report();
}

/// After a search without a passing set: the check that broke most often, where, and the next
/// step that addresses it (docs/tuning.md "When no set is found").
std::string nextStepWords(const Scenario& base, const TuneResult& r) {
  if (r.failures.empty()) return "Widen the box or raise the budget.";
  const TuneFailureCount& f = r.failures.front();
  const std::string where = f.stage == "nominal"  ? "on the nominal patient"
                            : f.stage == "robust" ? "on a robust plant (\xC2\xB1mass or friction, "
                                                    "or a longer control period)"
                            : f.stage == "variations" ? "on a member of the variation set"
                                                      : "over the long session";
  // Smoother switching, from what the setup has now: a χ floor first, then a boundary layer.
  const ControllerParams& c = base.controller;
  const ControlLawInfo& law = controlLaw(c.type);
  std::string smooth = "lower the box's high bounds";
  if (law.uses("switching")) {
    const bool decaying =
        c.switching == SwitchingFunction::PseudoSign || c.switching == SwitchingFunction::Sign;
    if (decaying && law.uses("chi_min") && c.chi_min == 0.0)
      smooth = "set a \xCF\x87 floor (chi_min, e.g. 0.01 rad/s) or the sat switching function";
    else if (decaying)
      smooth = "choose the sat switching function (boundary layer phi 0.05 to 0.2 rad/s)";
    else
      smooth = "widen the boundary layer phi or lower the box's high bounds";
  }
  std::string next;
  if (f.check == "chattering after start-up" || f.check == "long session") {
    next = smooth + ", then tune again";
  } else if (f.check == "peak current") {
    next = "make the exercise slower (more time between its points) or lower the box's high bounds";
  } else if (f.check == "max error after start-up") {
    next = "widen the box (higher high bounds) or make the exercise slower";
  } else if (f.check == "aborted runs") {
    next = "lower the box's high bounds or shorten the control period";
  } else {
    next = "its reasons are in the checks; a slower exercise or a wider box may pass";
  }
  const std::string what = f.check == "long session"
                               ? "a set that passed the short checks failed the long session"
                               : "the " + f.check + " check failed " + where;
  return "Most often (" + std::to_string(f.candidates) + " of " + std::to_string(r.evaluated) +
         " sets tried) " + what + ": " + next + ".";
}

std::string keyList(const std::vector<std::string_view>& keys) {
  std::string s;
  for (auto k : keys) s += (s.empty() ? "" : " ") + std::string(k);
  return s;
}

}  // namespace

// --- public --------------------------------------------------------------------------------

std::vector<TuneParameter> defaultTuneBox(ControllerType type) {
  // The law's gains that carry tuning bounds (FieldTraits::tune, declared with each gain's spec),
  // in their box positions.
  const ControlLawInfo& law = controlLaw(type);
  std::vector<std::pair<int, TuneParameter>> ranked;
  for (const FieldEntry& e : FieldIndex<ControllerParams>::get().entries()) {
    if (!e.traits.tune || std::find(law.gains.begin(), law.gains.end(), e.key) == law.gains.end())
      continue;
    const TuneBounds& b = *e.traits.tune;
    ranked.push_back(
        {b.box_position, {std::string(e.key), b.low, b.high, b.scale == TuneScale::Log}});
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<TuneParameter> box;
  for (auto& r : ranked) box.push_back(std::move(r.second));
  return box;
}

std::vector<std::string> checkTuneOptions(const Scenario& base, const TuneOptions& o) {
  std::vector<std::string> out;
  const ControlLawInfo& law = controlLaw(base.controller.type);
  if (o.box.empty()) out.push_back("nothing to tune: the box of parameters is empty");
  if (o.budget < 1)
    out.push_back("the budget must be at least 1 candidate (got " + std::to_string(o.budget) + ")");
  if (o.budget > 1000000)
    out.push_back("the budget must be at most 1000000 candidates (got " + std::to_string(o.budget) +
                  ")");
  if (!(o.target_rms_deg > 0.0) || !std::isfinite(o.target_rms_deg))
    out.push_back("the target RMS error must be > 0 deg (got " + formatNumber(o.target_rms_deg) +
                  ")");
  if (!(o.margin >= 0.0 && o.margin < 1.0))
    out.push_back("the margin must be >= 0 and < 1 (got " + formatNumber(o.margin) + ")");
  if (o.variations != "none" && o.variations != "custom" && !findStudyPreset(o.variations)) {
    std::string tokens;
    for (const auto& p : studyPresets())
      if (p.token != "custom")
        tokens += std::string(tokens.empty() ? "" : ", ") + std::string(p.token);
    out.push_back("unknown variation set \"" + o.variations + "\" (known: " + tokens + ", none)");
  }
  if (o.variations == "custom")
    out.push_back("the variation set \"custom\" has no fields of its own: name a preset or none");
  if (o.variation_members < 0 || o.variation_members > 100)
    out.push_back("variation members must be 0 to 100 (got " + std::to_string(o.variation_members) +
                  ")");
  if (!(o.mass_percent >= 0 && o.mass_percent < 100) ||
      !(o.friction_percent >= 0 && o.friction_percent < 100))
    out.push_back("the mass and friction percentages must be >= 0 and < 100");
  if (!(o.dt_factor >= 1.0 && o.dt_factor <= 10.0))
    out.push_back("the control-period factor must be >= 1 and <= 10 (got " +
                  formatNumber(o.dt_factor) + ")");
  if (!(o.long_session_s >= 0.0 && o.long_session_s <= 3600.0))
    out.push_back("the long session must be 0 to 3600 s (got " + formatNumber(o.long_session_s) +
                  ")");
  std::vector<std::string> keys_seen;
  for (const TuneParameter& p : o.box) {
    const std::string where = "parameter \"" + p.key + "\": ";
    const ControllerFieldRef ref = findControllerField(p.key);
    if (!ref.found || ref.choice) {
      std::string near;
      std::size_t best = 3;
      for (const std::string& g : controllerGainNames()) {
        const std::size_t d = io_detail::editDistance(g, p.key);
        if (d < best) {
          best = d;
          near = g;
        }
      }
      out.push_back(where + "unknown" + (near.empty() ? "" : " (did you mean \"" + near + "\"?)") +
                    "; the " + std::string(law.label) + " gains are: " + keyList(law.gains));
      continue;
    }
    if (std::find(law.gains.begin(), law.gains.end(), p.key) == law.gains.end()) {
      out.push_back(where + "not a gain of " + std::string(law.label) +
                    " (its gains: " + keyList(law.gains) + ")");
      continue;
    }
    if (std::find(keys_seen.begin(), keys_seen.end(), p.key) != keys_seen.end())
      out.push_back(where + "given twice");
    keys_seen.push_back(p.key);
    if (!std::isfinite(p.low) || !std::isfinite(p.high) || !(p.low < p.high)) {
      out.push_back(where + "the low bound must be below the high bound (got " +
                    formatNumber(p.low) + ":" + formatNumber(p.high) + ")");
      continue;
    }
    if (p.log_scale && !(p.low > 0.0))
      out.push_back(where + "a log-scaled bound must be > 0 (got " + formatNumber(p.low) + ")");
    for (double v : {p.low, p.high}) {
      const std::string rule = checkNumber(ref.spec, v);
      if (!rule.empty()) {
        out.push_back(where + "bound " + formatNumber(v) + " " + rule);
        break;
      }
    }
  }
  if (out.empty()) {
    for (const FieldProblem& p : checkScenario(base)) out.push_back("scenario: " + p.str());
  }
  return out;
}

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
  return f;
}

TuneResult tuneController(const Scenario& base, const TuneOptions& options) {
  TuneResult res;
  const auto start = Clock::now();
  res.before = base.controller;
  res.after = base.controller;
  res.box = options.box;
  res.variations = options.variations;
  res.seed = options.seed;
  res.target_rms_deg = options.target_rms_deg;
  res.budget = options.budget;
  const std::vector<std::string> problems = checkTuneOptions(base, options);
  if (!problems.empty()) {
    res.invalid = true;
    res.stopped_because = "invalid";
    res.message = "Cannot tune: " + joinWords(problems, "; ") + ".";
    return res;
  }
  Tuner tuner(base, options, res);
  tuner.run();
  res.failures = tuner.failureCounts();
  res.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  res.target_met = res.passes && res.after_figures.rms_error_deg <= options.target_rms_deg;
  const std::string rms_after = fmt(res.after_figures.rms_error_deg) + " deg";
  const std::string rms_before = fmt(res.before_figures.rms_error_deg) + " deg";
  const std::string used =
      std::to_string(res.candidates) + " candidates, " + std::to_string(res.runs) + " runs";
  if (res.cancelled) {
    res.message = "Cancelled after " + used + "; the best set so far (RMS error " + rms_after +
                  (res.passes ? ", passing the checks so far" : ", not passing every check") +
                  ") was not checked over a long session.";
  } else if (res.target_met) {
    res.message = "Tuned: RMS error after start-up " + rms_before + " -> " + rms_after +
                  " (target " + fmt(options.target_rms_deg) + " deg), every check passed (" + used +
                  ").";
  } else if (res.passes) {
    res.message = "Target not met: the best set that passes every check reaches " + rms_after +
                  " RMS error after start-up (target " + fmt(options.target_rms_deg) +
                  " deg; before " + rms_before + "; " + used +
                  "). Widen the box, raise the budget or the target.";
  } else {
    std::string failed;
    for (const auto& c : res.constraints)
      if (!c.ok) failed += (failed.empty() ? "" : ", ") + c.name;
    res.message = "No set found that passes every check (" + used +
                  "); the best found fails: " + (failed.empty() ? "the long session" : failed) +
                  "; its RMS error is " + rms_after + ". " + nextStepWords(base, res);
  }
  return res;
}

}  // namespace kjosim
