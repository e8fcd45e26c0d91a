// The robust gain tuner (tune.h, docs/tuning.md): tuneController() checks the options,
// runs the search (tuner.h) and puts its outcome in words.
#include "engine/tune/tune.h"

#include <chrono>
#include <sstream>

#include "engine/control/control_law.h"
#include "engine/tune/tuner.h"

namespace kjosim {

namespace tune_detail {

std::string joinWords(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string fmt(double v, int precision) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

}  // namespace tune_detail

namespace {

using tune_detail::Clock;
using tune_detail::fmt;
using tune_detail::joinWords;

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

}  // namespace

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
  tune_detail::Tuner tuner(base, options, res);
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
