// The robust gain tuner (tune.h, docs/tuning.md): tuneController() checks the options,
// runs the search (tuner.h) and puts its outcome in words.
#include "engine/tune/tune.h"

#include <chrono>
#include <sstream>

#include "engine/control/control_law.h"
#include "engine/schema/phrase.h"
#include "engine/tune/tune_words.h"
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
  using namespace tune_words;
  if (r.failures.empty()) return kWidenOrBudget;
  const TuneFailureCount& f = r.failures.front();
  const char* where = f.stage == "nominal"      ? kOnNominal
                      : f.stage == "robust"     ? kOnRobust
                      : f.stage == "variations" ? kOnVariation
                                                : kOverLong;
  // Smoother switching, from what the setup has now: a χ floor first, then a boundary layer.
  const ControllerParams& c = base.controller;
  const ControlLawInfo& law = controlLaw(c.type);
  std::string smooth = kLowerHighBounds;
  if (law.uses("switching")) {
    const bool decaying =
        c.switching == SwitchingFunction::PseudoSign || c.switching == SwitchingFunction::Sign;
    if (decaying && law.uses("chi_min") && c.chi_min == 0.0)
      smooth = kSetChiFloor;
    else if (decaying)
      smooth = kChooseSat;
    else
      smooth = kWidenPhi;
  }
  std::string next;
  if (f.check == "chattering after start-up" || f.check == "long session") {
    next = fillTemplate(kThenTuneAgain, {smooth});
  } else if (f.check == "peak current") {
    next = kSlowerOrLowerBounds;
  } else if (f.check == "max error after start-up") {
    next = kWidenOrSlower;
  } else if (f.check == "aborted runs") {
    next = kLowerOrShorten;
  } else {
    next = kReasonsInChecks;
  }
  const std::string what = f.check == "long session" ? std::string(kLongFailedShort)
                                                     : fillTemplate(kCheckFailed, {f.check, where});
  return fillTemplate(kMostOften,
                      {std::to_string(f.candidates), std::to_string(r.evaluated), what, next});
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
    res.message = fillTemplate(tune_words::kCannotTune, {joinWords(problems, "; ")});
    return res;
  }
  tune_detail::Tuner tuner(base, options, res);
  tuner.run();
  res.failures = tuner.failureCounts();
  res.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  res.target_met = res.passes && res.after_figures.rms_error_deg <= options.target_rms_deg;
  const std::string rms_after = fmt(res.after_figures.rms_error_deg) + " deg";
  const std::string rms_before = fmt(res.before_figures.rms_error_deg) + " deg";
  const std::string candidates = std::to_string(res.candidates);
  const std::string runs = std::to_string(res.runs);
  const std::string target = fmt(options.target_rms_deg) + " deg";
  using namespace tune_words;
  if (res.cancelled) {
    res.message = fillTemplate(res.passes ? kCancelledPassing : kCancelledFailing,
                               {candidates, runs, rms_after});
  } else if (res.target_met) {
    res.message = fillTemplate(kTuned, {rms_before, rms_after, target, candidates, runs});
  } else if (res.passes) {
    res.message = fillTemplate(kTargetNotMet, {rms_after, target, rms_before, candidates, runs});
  } else {
    std::string failed;
    for (const auto& c : res.constraints)
      if (!c.ok) failed += (failed.empty() ? "" : ", ") + c.name;
    res.message = fillTemplate(kNoSet, {candidates, runs, failed.empty() ? kTheLongSession : failed,
                                        rms_after, nextStepWords(base, res)});
  }
  return res;
}

const std::vector<std::string_view>& tuneTemplates() {
  using namespace tune_words;
  static const std::vector<std::string_view> all = {kCannotTune,
                                                    kCancelledPassing,
                                                    kCancelledFailing,
                                                    kTuned,
                                                    kTargetNotMet,
                                                    kNoSet,
                                                    kTheLongSession,
                                                    kWidenOrBudget,
                                                    kMostOften,
                                                    kCheckFailed,
                                                    kLongFailedShort,
                                                    kOnNominal,
                                                    kOnRobust,
                                                    kOnVariation,
                                                    kOverLong,
                                                    kThenTuneAgain,
                                                    kLowerHighBounds,
                                                    kSetChiFloor,
                                                    kChooseSat,
                                                    kWidenPhi,
                                                    kSlowerOrLowerBounds,
                                                    kWidenOrSlower,
                                                    kLowerOrShorten,
                                                    kReasonsInChecks,
                                                    kConstraint,
                                                    kConstraintWorst,
                                                    kNominal,
                                                    kRobust,
                                                    kVariations,
                                                    kLongSession,
                                                    kAbortedRuns,
                                                    kMaxError,
                                                    kPeakCurrent,
                                                    kPeakCurrentAfter,
                                                    kChattering,
                                                    kVerdict,
                                                    kControlPeriod,
                                                    kMassMinus,
                                                    kMassPlus,
                                                    kFrictionMinus,
                                                    kFrictionPlus,
                                                    kMember,
                                                    kNoLongProtocol,
                                                    kNoLongCannotRun,
                                                    kHolds,
                                                    kHoldsWith,
                                                    kOverSessionSet,
                                                    kOverSessionWith,
                                                    kAnAbortedRun,
                                                    kGives,
                                                    kSwitched,
                                                    kFailsNoLayer,
                                                    kFails,
                                                    kWorstBlock};
  return all;
}

}  // namespace kjosim
