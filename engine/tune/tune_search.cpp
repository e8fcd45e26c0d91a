// The tuner's search (tuner.h): NLopt's CRS2-LM then BOBYQA over the unit cube of the
// (log-)scaled box, the progress it posts, and the kept set's full check at the end.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>

#include "engine/control/control_law.h"
#include "engine/tune/tuner.h"

namespace kjosim::tune_detail {

namespace {

constexpr double kGlobalShare = 0.6;        // of the budget for the global stage (the rest: local)
constexpr int kSignificantDigits = 4;       // tuned values are rounded to this (readable files)
constexpr int kMaxFinalLongCandidates = 5;  // passing sets tried over a long session at the end

/// The value of the number field `key` of a ControllerParams (0 if it has none: the options'
/// check refuses such a box).
double controllerValue(const ControllerParams& p, const std::string& key) {
  const FieldIndex<ControllerParams>& index = FieldIndex<ControllerParams>::get();
  const FieldEntry* e =
      index.match(key, [](const FieldEntry& f) { return f.kind == FieldKind::Number; }).entry;
  return e ? index.number(p, *e).value_or(0.0) : 0.0;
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

}  // namespace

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
  postProgress();
  return std::isfinite(ev.cost) ? ev.cost : kAbortCost;
}

void Tuner::postProgress() {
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
  postProgress();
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
      if (ev.pass && ev.long_check != LongCheck::Fails) passing.push_back(ev);
    std::stable_sort(passing.begin(), passing.end(),
                     [](const Evaluation& a, const Evaluation& b) { return a.cost < b.cost; });
    if (passing.size() > static_cast<std::size_t>(kMaxFinalLongCandidates))
      passing.resize(static_cast<std::size_t>(kMaxFinalLongCandidates));
    for (Evaluation& ev : passing) {
      int tries = static_cast<int>(std::size(kFallbacks));
      checkLong(ev, false, &tries);
      if (cancelled(opt_.cancel)) break;
      if (ev.long_check == LongCheck::Holds) {
        kept = ev;
        break;
      }
      if (kept.long_check == LongCheck::NotRun)
        kept = ev;  // the best passing set, with its long failure
    }
  }
  keep(kept);
  stage_name_ = "checking";
  postProgress();
  bool passes = false;
  res_.constraints = fullCheck(res_.after, &passes);
  if (longEnabled()) {
    const TuneRunFigures lf =
        kept.long_check != LongCheck::NotRun ? kept.long_figures : runLong(res_.after);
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
  postProgress();
}

}  // namespace kjosim::tune_detail
