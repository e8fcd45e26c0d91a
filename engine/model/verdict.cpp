#include "engine/model/verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kjosim {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// Short form for limits and values: up to 2 decimals, trailing zeros dropped ("6.4", "5").
std::string brief(double v) {
  std::string s = fixed(v, 2);
  while (s.find('.') != std::string::npos && (s.back() == '0' || s.back() == '.')) {
    const bool dot = s.back() == '.';
    s.pop_back();
    if (dot) break;
  }
  return s == "-0" ? "0" : s;
}

std::string deg(double rad) {
  return fixed(std::fabs(rad) * kRadToDeg, 1) + "\xC2\xB0";  // one decimal, "°"
}

std::string times(long long n) {
  return n == 1 ? "once" : std::to_string(n) + " times";
}
}  // namespace

void visitFields(FieldVisitor& v, ClinicalLimits& c) {
  v.number({"startup_s", "s", 0.0, 600.0, false, false,
            "Start-up: the run is judged from this time on (the approach to the reference "
            "is not the exercise)"},
           c.startup_s);
  v.number({"max_error_deg", "deg", 0.0, 120.0, true, false,
            "Verdict: largest allowed |tracking error| after start-up"},
           c.max_error_deg);
  v.number({"max_current_percent", "%", 0.0, 100.0, true, false,
            "Verdict: largest allowed |motor current| after start-up, in % of i_max"},
           c.max_current_percent);
  v.number({"max_current_limit_time_s", "s", 0.0, 86400.0, false, false,
            "Verdict: time allowed at the current limit (+-i_max) after start-up"},
           c.max_current_limit_time_s);
  v.number({"max_chattering_A_per_s", "A/s", 0.0, 1e6, true, false,
            "Verdict: largest allowed chattering (total variation of the current per second) "
            "after start-up"},
           c.max_chattering_A_per_s);
  v.number({"max_stop_contact_s", "s", 0.0, 86400.0, false, false,
            "Verdict: time allowed at a mechanical stop (0 or 120 deg) over the whole run"},
           c.max_stop_contact_s);
  v.number({"caution_margin_percent", "%", 0.0, 1000.0, false, false,
            "Verdict: a value up to this far beyond its limit is 'caution', further is 'not OK'"},
           c.caution_margin_percent);
}

std::string_view verdictToken(VerdictLevel level) {
  return kVerdictTokens[static_cast<std::size_t>(level)];
}
std::string_view verdictWords(VerdictLevel level) {
  return kVerdictWords[static_cast<std::size_t>(level)];
}

std::string formatTime_s(double t_s) {
  return fixed(t_s, std::fabs(t_s) < 10.0 ? 3 : 2) + " s";
}

VerdictJudge::VerdictJudge(const ClinicalLimits& limits, double i_max_A, double step_s,
                           bool startup_is_approach)
    : limits_(limits), i_max_A_(i_max_A), h_(step_s), approach_(startup_is_approach) {}

void VerdictJudge::closeWindow() {
  if (window_ < 0) return;
  const double covered_s = last_t_ - window_start_s_;  // the window's pairs end at last_t_
  // A rate over less than half a second (the run's last, partial second) is too noisy to name.
  if (covered_s < kMinChatteringWindow_s) return;
  const double rate = window_variation_A_ / covered_s;
  if (rate > worst_window_rate_) {
    worst_window_rate_ = rate;
    worst_window_t_ = window_start_s_;
  }
  if (!first_window_above_t_ && rate > limits_.max_chattering_A_per_s)
    first_window_above_t_ = window_start_s_;
  if (!first_burst_t_ &&
      rate > limits_.max_chattering_A_per_s * (1.0 + 0.01 * limits_.caution_margin_percent))
    first_burst_t_ = window_start_s_;
}

void VerdictJudge::add(double t, double theta_rad, double e, double i, bool saturated,
                       bool contact) {
  const double abs_e = std::fabs(e), abs_i = std::fabs(i);
  // Whole run: the stops.
  if (contact) {
    contact_time_s_ += h_;
    if (!was_contact_) ++contact_events_;
    if (!first_contact_t_) {
      first_contact_t_ = t;
      first_contact_theta_rad_ = theta_rad;
    }
  }
  was_contact_ = contact;

  // After start-up (a small slack so that startup_s = k h counts row k).
  const bool judged = t >= limits_.startup_s - 1e-9 * h_;
  if (judged) {
    if (judged_n_ == 0) {
      judged_from_t_ = t;
      window_ = 0;
      window_start_s_ = t;
    } else {
      // The pair (previous row, this row) belongs to the window the previous row is in.
      const double d = std::fabs(i - last_i_);
      variation_A_ += d;
      const long long w = static_cast<long long>(std::floor((last_t_ - judged_from_t_) + 1e-9));
      if (w != window_) {
        closeWindow();
        window_ = w;
        window_start_s_ = last_t_;
        window_variation_A_ = 0.0;
      }
      window_variation_A_ += d;
    }
    if (abs_e > max_e_rad_) {
      max_e_rad_ = abs_e;
      max_e_t_ = t;
    }
    if (abs_e * kRadToDeg > limits_.max_error_deg) {
      time_above_e_s_ += h_;
      if (!first_above_e_t_) first_above_e_t_ = t;
    }
    if (abs_i > peak_i_) {
      peak_i_ = abs_i;
      peak_i_t_ = t;
    }
    if (abs_i > 0.01 * limits_.max_current_percent * i_max_A_ && !first_above_i_t_)
      first_above_i_t_ = t;
    if (saturated) {
      limit_time_s_ += h_;
      if (!was_saturated_) ++limit_episodes_;
      if (!first_limit_t_) first_limit_t_ = t;
    }
    ++judged_n_;
  }
  was_saturated_ = judged && saturated;
  last_i_ = i;
  last_t_ = t;
  ++n_;
}

void VerdictJudge::abort(double t_s, std::string what) {
  if (abort_t_) return;  // the first reason a run ended is the one that counts
  abort_t_ = t_s;
  abort_what_ = std::move(what);
}

Verdict VerdictJudge::verdict(bool run_ended) const {
  Verdict v;
  v.final = run_ended;
  v.judged_until_s = last_t_;
  v.startup_end_s = limits_.startup_s;
  v.startup_is_approach = approach_;
  const ClinicalLimits& L = limits_;
  const double margin = 1.0 + 0.01 * L.caution_margin_percent;
  auto add = [&](VerdictLevel level, std::string what, double t_s, std::string text) {
    v.reasons.push_back({level, std::move(what), t_s, std::move(text)});
  };
  auto levelFor = [&](double value, double limit) {
    return value <= limit * margin ? VerdictLevel::Caution : VerdictLevel::NotOk;
  };

  if (abort_t_) {
    add(VerdictLevel::NotOk, "abort", *abort_t_,
        "Run aborted at " + formatTime_s(*abort_t_) + ": " + abort_what_);
  }
  if (contact_time_s_ > L.max_stop_contact_s + 1e-12) {
    const bool extension = first_contact_theta_rad_ < 60.0 / kRadToDeg;
    add(VerdictLevel::NotOk, "stop_contact", *first_contact_t_,
        std::string("Knee against the ") +
            (extension ? "full-extension stop (0\xC2\xB0)" : "flexion stop (120\xC2\xB0)") +
            " at " + formatTime_s(*first_contact_t_) + " (" + times(contact_events_) + ", " +
            formatTime_s(contact_time_s_) + " at a stop in all" +
            (L.max_stop_contact_s > 0.0 ? ", " + brief(L.max_stop_contact_s) + " s allowed" : "") +
            ")");
  }
  // The start-up in words: the profile's start-up time, or the device's approach.
  const std::string startup_name = approach_ ? "the approach" : "start-up";
  const std::string startup = "after " + startup_name + " (" + brief(L.startup_s) + " s)";
  if (judged_n_ > 0) {
    const double max_e_deg = max_e_rad_ * kRadToDeg;
    if (first_above_e_t_) {
      add(levelFor(max_e_deg, L.max_error_deg), "error", *first_above_e_t_,
          "Tracking error above the " + brief(L.max_error_deg) + "\xC2\xB0 limit " + startup +
              ", first at " + formatTime_s(*first_above_e_t_) + ": up to " + deg(max_e_rad_) +
              " at " + formatTime_s(max_e_t_) + " (" + formatTime_s(time_above_e_s_) +
              " above the limit in all)");
    }
    const double i_limit_A = 0.01 * L.max_current_percent * i_max_A_;
    if (first_above_i_t_) {
      add(levelFor(peak_i_, i_limit_A), "current", *first_above_i_t_,
          "Motor current above " + brief(L.max_current_percent) + " % of its " + brief(i_max_A_) +
              " A limit (" + brief(i_limit_A) + " A) " + startup + ", first at " +
              formatTime_s(*first_above_i_t_) + ": up to " + fixed(peak_i_, 2) + " A at " +
              formatTime_s(peak_i_t_));
    }
    if (first_limit_t_ && limit_time_s_ > L.max_current_limit_time_s + 1e-12) {
      const VerdictLevel level =
          limit_time_s_ <= L.max_current_limit_time_s + kCurrentLimitCautionBand_s + 1e-12
              ? VerdictLevel::Caution
              : VerdictLevel::NotOk;
      add(level, "current_limit", *first_limit_t_,
          "Motor current at its " + brief(i_max_A_) + " A limit for " +
              formatTime_s(limit_time_s_) + " " + startup + " (first at " +
              formatTime_s(*first_limit_t_) + ", " + times(limit_episodes_) +
              (L.max_current_limit_time_s > 0.0
                   ? "; " + brief(L.max_current_limit_time_s) + " s allowed"
                   : "") +
              ")");
    }
    const double span_s = last_t_ - judged_from_t_;
    const double chattering = span_s > 0.0 ? variation_A_ / span_s : 0.0;
    // The open window counts too: the verdict so far includes the last second.
    VerdictJudge copy = *this;
    copy.closeWindow();
    if (chattering > L.max_chattering_A_per_s) {
      const double first_t = copy.first_window_above_t_.value_or(judged_from_t_);
      add(levelFor(chattering, L.max_chattering_A_per_s), "chattering", first_t,
          "Current chattering " + fixed(chattering, chattering < 100.0 ? 1 : 0) + " A/s " +
              startup + ", above the " + brief(L.max_chattering_A_per_s) +
              " A/s limit (first above it in the second from " + formatTime_s(first_t) +
              "; worst " + fixed(copy.worst_window_rate_, copy.worst_window_rate_ < 100 ? 1 : 0) +
              " A/s in the second from " + formatTime_s(copy.worst_window_t_) + ")");
    } else if (copy.first_burst_t_) {
      // Within the limit on average, but a whole second beyond it by more than the margin (the
      // pseudo-sign turning into the sign as chi(t) decays does this): worth a caution.
      add(VerdictLevel::Caution, "chattering_burst", *copy.first_burst_t_,
          "Current chattering burst " + startup + ": " +
              fixed(copy.worst_window_rate_, copy.worst_window_rate_ < 100 ? 1 : 0) +
              " A/s in the second from " + formatTime_s(copy.worst_window_t_) + ", above the " +
              brief(L.max_chattering_A_per_s) + " A/s limit (first in the second from " +
              formatTime_s(*copy.first_burst_t_) + "; " + fixed(chattering, 1) +
              " A/s over the whole run after " + startup_name + ")");
    }
    v.summary = std::string(run_ended ? "After " : "So far, after ") + startup_name + " (from " +
                formatTime_s(judged_from_t_) + "): max |error| " + deg(max_e_rad_) + " (limit " +
                brief(L.max_error_deg) + "\xC2\xB0), peak current " + fixed(peak_i_, 2) +
                " A (limit " + brief(i_limit_A) + " A), " + formatTime_s(limit_time_s_) +
                " at the current limit, chattering " + fixed(chattering, 1) + " A/s (limit " +
                brief(L.max_chattering_A_per_s) + " A/s); " +
                (contact_events_ > 0 ? "stop contact " + formatTime_s(contact_time_s_)
                                     : std::string("no stop contact")) +
                ".";
  } else if (run_ended && n_ > 0 && !abort_t_) {
    add(VerdictLevel::Caution, "short_run", last_t_,
        "The run ended at " + formatTime_s(last_t_) + ", within the " + brief(L.startup_s) +
            (approach_ ? " s approach" : " s start-up") + ": the tracking was not judged");
    v.summary =
        std::string(approach_ ? "Ended within the approach (" : "Ended within the start-up (") +
        brief(L.startup_s) + " s): not judged.";
  } else {
    v.summary = std::string(approach_ ? "Approach" : "Start-up") + " (first " + brief(L.startup_s) +
                " s): judged from " + brief(L.startup_s) + " s on.";
  }

  std::stable_sort(v.reasons.begin(), v.reasons.end(),
                   [](const VerdictReason& a, const VerdictReason& b) {
                     if (a.level != b.level) return a.level > b.level;
                     return a.t_s < b.t_s;
                   });
  for (const auto& r : v.reasons) v.level = std::max(v.level, r.level);
  return v;
}

Verdict withEmergencyStop(Verdict v, double t_s, bool continuous_run) {
  const VerdictLevel level = continuous_run ? VerdictLevel::Caution : VerdictLevel::NotOk;
  v.reasons.insert(std::find_if(v.reasons.begin(), v.reasons.end(),
                                [&](const VerdictReason& r) {
                                  return r.level < level || (r.level == level && r.t_s > t_s);
                                }),
                   VerdictReason{level, "emergency_stop", t_s,
                                 "Emergency stop at " + formatTime_s(t_s) +
                                     ": the motor current was cut to 0 A" +
                                     (continuous_run ? "" : " before the run's end")});
  v.level = std::max(v.level, level);
  return v;
}

}  // namespace kjosim
