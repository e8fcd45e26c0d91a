#include "engine/model/verdict.h"

#include <algorithm>
#include <cmath>

namespace kjosim {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;
constexpr const char* kDeg = "\xC2\xB0";

// The templates of the verdict's texts (Phrase ids): English, %1 ... %n. verdictTemplates()
// lists them all, so the GUI's list for translation can be checked against it.
constexpr const char* kAborted = "Run aborted at %1: %2";
constexpr const char* kExtensionStop = "full-extension stop (0\xC2\xB0)";
constexpr const char* kFlexionStop = "flexion stop (120\xC2\xB0)";
constexpr const char* kStopContact = "Knee against the %1 at %2 (%3, %4 at a stop in all)";
constexpr const char* kStopContactAllowed =
    "Knee against the %1 at %2 (%3, %4 at a stop in all, %5 allowed)";
constexpr const char* kTimes = "%n times";
constexpr const char* kAfterStartup = "after start-up (%1)";
constexpr const char* kAfterApproach = "after the approach (%1)";
constexpr const char* kError =
    "Tracking error above the %1 limit %2, first at %3: up to %4 at %5 (%6 above the limit in "
    "all)";
constexpr const char* kCurrent =
    "Motor current above %1 of its %2 limit (%3) %4, first at %5: up to %6 at %7";
constexpr const char* kCurrentLimit = "Motor current at its %1 limit for %2 %3 (first at %4, %5)";
constexpr const char* kCurrentLimitAllowed =
    "Motor current at its %1 limit for %2 %3 (first at %4, %5; %6 allowed)";
constexpr const char* kChattering =
    "Current chattering %1 %2, above the %3 limit (first above it in the second from %4; worst "
    "%5 in the second from %6)";
constexpr const char* kBurst =
    "Current chattering burst %1: %2 in the second from %3, above the %4 limit (first in the "
    "second from %5; %6)";
constexpr const char* kWholeRunAfterStartup = "%1 over the whole run after start-up";
constexpr const char* kWholeRunAfterApproach = "%1 over the whole run after the approach";
constexpr const char* kSummary =
    "%1: max |error| %2 (limit %3), peak current %4 (limit %5), %6 at the current limit, "
    "chattering %7 (limit %8); %9.";
constexpr const char* kSummaryAfterStartup = "After start-up (from %1)";
constexpr const char* kSummarySoFarStartup = "So far, after start-up (from %1)";
constexpr const char* kSummaryAfterApproach = "After the approach (from %1)";
constexpr const char* kSummarySoFarApproach = "So far, after the approach (from %1)";
constexpr const char* kStopContactTime = "stop contact %1";
constexpr const char* kNoStopContact = "no stop contact";
constexpr const char* kShortRun =
    "The run ended at %1, within the %2 start-up: the tracking was not judged";
constexpr const char* kShortRunApproach =
    "The run ended at %1, within the %2 approach: the tracking was not judged";
constexpr const char* kEndedInStartup = "Ended within the start-up (%1): not judged.";
constexpr const char* kEndedInApproach = "Ended within the approach (%1): not judged.";
constexpr const char* kStartupSoFar = "Start-up (first %1): judged from %2 on.";
constexpr const char* kApproachSoFar = "Approach (first %1): judged from %2 on.";
constexpr const char* kEmergencyStop = "Emergency stop at %1: the motor current was cut to 0 A";
constexpr const char* kEmergencyStopEarly =
    "Emergency stop at %1: the motor current was cut to 0 A before the run's end";

/// Limits and values: up to 2 decimals, trailing zeros dropped ("6.4", "5").
PhraseArg brief(double v, std::string unit) {
  return numberArg(v, NumberStyle::Brief, 2, std::move(unit));
}
PhraseArg fixed(double v, int decimals, std::string unit) {
  return numberArg(v, NumberStyle::Fixed, decimals, std::move(unit));
}
/// A chattering rate: one decimal below 100 A/s, none above.
PhraseArg rate(double a_per_s) {
  return fixed(a_per_s, a_per_s < 100.0 ? 1 : 0, "A/s");
}
PhraseArg deg(double rad) {
  return fixed(std::fabs(rad) * kRadToDeg, 1, kDeg);
}
PhraseArg times(long long n) {
  return countArg(n, kTimes, "once");
}
PhraseArg nested(const char* id, std::vector<PhraseArg> args = {}) {
  return phraseArg(Phrase{id, std::move(args)});
}
}  // namespace

const std::vector<std::string_view>& verdictTemplates() {
  static const std::vector<std::string_view> all = {kAborted,
                                                    kExtensionStop,
                                                    kFlexionStop,
                                                    kStopContact,
                                                    kStopContactAllowed,
                                                    kTimes,
                                                    kAfterStartup,
                                                    kAfterApproach,
                                                    kError,
                                                    kCurrent,
                                                    kCurrentLimit,
                                                    kCurrentLimitAllowed,
                                                    kChattering,
                                                    kBurst,
                                                    kWholeRunAfterStartup,
                                                    kWholeRunAfterApproach,
                                                    kSummary,
                                                    kSummaryAfterStartup,
                                                    kSummarySoFarStartup,
                                                    kSummaryAfterApproach,
                                                    kSummarySoFarApproach,
                                                    kStopContactTime,
                                                    kNoStopContact,
                                                    kShortRun,
                                                    kShortRunApproach,
                                                    kEndedInStartup,
                                                    kEndedInApproach,
                                                    kStartupSoFar,
                                                    kApproachSoFar,
                                                    kEmergencyStop,
                                                    kEmergencyStopEarly,
                                                    kVerdictWords[0],
                                                    kVerdictWords[1],
                                                    kVerdictWords[2]};
  return all;
}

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
  return withUnit(numberDigits(secondsArg(t_s)), "s");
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

void VerdictJudge::abort(double t_s, Phrase what) {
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
  auto add = [&](VerdictLevel level, std::string what, double t_s, Phrase text) {
    std::string english = text.english();
    v.reasons.push_back({level, std::move(what), t_s, std::move(english), {}, std::move(text)});
  };
  auto levelFor = [&](double value, double limit) {
    return value <= limit * margin ? VerdictLevel::Caution : VerdictLevel::NotOk;
  };
  auto summary = [&](Phrase p) {
    v.summary = p.english();
    v.summary_phrase = std::move(p);
  };

  if (abort_t_) {
    add(VerdictLevel::NotOk, "abort", *abort_t_,
        {kAborted, {secondsArg(*abort_t_), phraseArg(abort_what_)}});
  }
  if (contact_time_s_ > L.max_stop_contact_s + 1e-12) {
    const bool extension = first_contact_theta_rad_ < 60.0 / kRadToDeg;
    Phrase p{kStopContact,
             {nested(extension ? kExtensionStop : kFlexionStop), secondsArg(*first_contact_t_),
              times(contact_events_), secondsArg(contact_time_s_)}};
    if (L.max_stop_contact_s > 0.0) {
      p.id = kStopContactAllowed;
      p.args.push_back(brief(L.max_stop_contact_s, "s"));
    }
    add(VerdictLevel::NotOk, "stop_contact", *first_contact_t_, std::move(p));
  }
  // The start-up in words: the profile's start-up time, or the device's approach.
  const PhraseArg startup =
      nested(approach_ ? kAfterApproach : kAfterStartup, {brief(L.startup_s, "s")});
  if (judged_n_ > 0) {
    const double max_e_deg = max_e_rad_ * kRadToDeg;
    if (first_above_e_t_) {
      add(levelFor(max_e_deg, L.max_error_deg), "error", *first_above_e_t_,
          {kError,
           {brief(L.max_error_deg, kDeg), startup, secondsArg(*first_above_e_t_), deg(max_e_rad_),
            secondsArg(max_e_t_), secondsArg(time_above_e_s_)}});
    }
    const double i_limit_A = 0.01 * L.max_current_percent * i_max_A_;
    if (first_above_i_t_) {
      add(levelFor(peak_i_, i_limit_A), "current", *first_above_i_t_,
          {kCurrent,
           {brief(L.max_current_percent, "%"), brief(i_max_A_, "A"), brief(i_limit_A, "A"), startup,
            secondsArg(*first_above_i_t_), fixed(peak_i_, 2, "A"), secondsArg(peak_i_t_)}});
    }
    if (first_limit_t_ && limit_time_s_ > L.max_current_limit_time_s + 1e-12) {
      const VerdictLevel level =
          limit_time_s_ <= L.max_current_limit_time_s + kCurrentLimitCautionBand_s + 1e-12
              ? VerdictLevel::Caution
              : VerdictLevel::NotOk;
      Phrase p{kCurrentLimit,
               {brief(i_max_A_, "A"), secondsArg(limit_time_s_), startup,
                secondsArg(*first_limit_t_), times(limit_episodes_)}};
      if (L.max_current_limit_time_s > 0.0) {
        p.id = kCurrentLimitAllowed;
        p.args.push_back(brief(L.max_current_limit_time_s, "s"));
      }
      add(level, "current_limit", *first_limit_t_, std::move(p));
    }
    const double span_s = last_t_ - judged_from_t_;
    const double chattering = span_s > 0.0 ? variation_A_ / span_s : 0.0;
    // The open window counts too: the verdict so far includes the last second.
    VerdictJudge copy = *this;
    copy.closeWindow();
    if (chattering > L.max_chattering_A_per_s) {
      const double first_t = copy.first_window_above_t_.value_or(judged_from_t_);
      add(levelFor(chattering, L.max_chattering_A_per_s), "chattering", first_t,
          {kChattering,
           {rate(chattering), startup, brief(L.max_chattering_A_per_s, "A/s"), secondsArg(first_t),
            rate(copy.worst_window_rate_), secondsArg(copy.worst_window_t_)}});
    } else if (copy.first_burst_t_) {
      // Within the limit on average, but a whole second beyond it by more than the margin (the
      // pseudo-sign turning into the sign as chi(t) decays does this): worth a caution.
      add(VerdictLevel::Caution, "chattering_burst", *copy.first_burst_t_,
          {kBurst,
           {startup, rate(copy.worst_window_rate_), secondsArg(copy.worst_window_t_),
            brief(L.max_chattering_A_per_s, "A/s"), secondsArg(*copy.first_burst_t_),
            nested(approach_ ? kWholeRunAfterApproach : kWholeRunAfterStartup,
                   {fixed(chattering, 1, "A/s")})}});
    }
    const char* from = approach_ ? (run_ended ? kSummaryAfterApproach : kSummarySoFarApproach)
                                 : (run_ended ? kSummaryAfterStartup : kSummarySoFarStartup);
    summary(
        {kSummary,
         {nested(from, {secondsArg(judged_from_t_)}), deg(max_e_rad_), brief(L.max_error_deg, kDeg),
          fixed(peak_i_, 2, "A"), brief(i_limit_A, "A"), secondsArg(limit_time_s_),
          fixed(chattering, 1, "A/s"), brief(L.max_chattering_A_per_s, "A/s"),
          contact_events_ > 0 ? nested(kStopContactTime, {secondsArg(contact_time_s_)})
                              : nested(kNoStopContact)}});
  } else if (run_ended && n_ > 0 && !abort_t_) {
    add(VerdictLevel::Caution, "short_run", last_t_,
        {approach_ ? kShortRunApproach : kShortRun,
         {secondsArg(last_t_), brief(L.startup_s, "s")}});
    summary({approach_ ? kEndedInApproach : kEndedInStartup, {brief(L.startup_s, "s")}});
  } else {
    summary({approach_ ? kApproachSoFar : kStartupSoFar,
             {brief(L.startup_s, "s"), brief(L.startup_s, "s")}});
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
  Phrase text{continuous_run ? kEmergencyStop : kEmergencyStopEarly, {secondsArg(t_s)}};
  std::string english = text.english();
  v.reasons.insert(
      std::find_if(v.reasons.begin(), v.reasons.end(),
                   [&](const VerdictReason& r) {
                     return r.level < level || (r.level == level && r.t_s > t_s);
                   }),
      VerdictReason{level, "emergency_stop", t_s, std::move(english), {}, std::move(text)});
  v.level = std::max(v.level, level);
  return v;
}

}  // namespace kjosim
