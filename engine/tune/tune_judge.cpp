// The tuner's judgement of one run (tune_judge.h).
#include "engine/tune/tune_judge.h"

#include <algorithm>
#include <cmath>

namespace kjosim::tune_detail {

namespace {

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

}  // namespace kjosim::tune_detail
