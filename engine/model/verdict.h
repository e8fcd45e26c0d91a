// A verdict for every run: the run judged against the patient's clinical limits (OK / caution /
// not OK), with each reason in plain words and the time it happened.
//
// What is judged (limits in the profile's `limits`, ClinicalLimits below):
//  - after start-up (t >= startup_s): max |error|, peak |current| as a share of i_max, time at
//    the current limit, chattering (total variation of the applied current per second);
//  - over the whole run: contact with a mechanical stop, an aborted run.
// Start-up is excluded because every run that starts away from the reference (e(0) = 45 deg in
// the paper's scenario) has a large error and a saturated current for its first moments; that is
// the approach, not the exercise.
//
// Levels: a value up to caution_margin_percent beyond its limit is "caution", further beyond is
// "not OK"; time at the current limit is "caution" up to kCurrentLimitCautionBand_s beyond the
// allowed time, "not OK" past that; stop contact beyond the allowed time and an abort are always
// "not OK". Chattering within its limit on average but beyond limit x (1 + margin) over a whole
// second after start-up is "caution" (a burst). A run that ends inside start-up is "caution"
// (nothing could be judged).
//
// VerdictJudge is fed one control step at a time (online, O(1) memory and work per step), so the
// same code gives the live verdict of a running session, the final verdict of a run and the
// verdicts of batch studies. One thread owns a judge; a Verdict is plain data.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/schema/phrase.h"
#include "engine/schema/schema.h"

namespace kjosim {

/// Clinical limits a run is judged against (profile `limits`, editable per patient).
struct ClinicalLimits {
  double startup_s = 2.0;                 // judged from this time on (the approach is excluded)
  double max_error_deg = 5.0;             // max |theta_d - theta| after start-up
  double max_current_percent = 80.0;      // peak |i| after start-up, % of the drive's i_max
  double max_current_limit_time_s = 0.0;  // time at +-i_max allowed after start-up
  double max_chattering_A_per_s = 5.0;    // total variation of i per second after start-up
  double max_stop_contact_s = 0.0;        // time at a mechanical stop allowed (whole run)
  double caution_margin_percent = 50.0;   // up to this far beyond a limit: caution, not "not OK"
};

/// The ClinicalLimits fields, to be visited inside the profile's "limits" object.
void visitFields(FieldVisitor& v, ClinicalLimits& limits);

/// Time at the current limit beyond the allowed time that is still only "caution", s.
inline constexpr double kCurrentLimitCautionBand_s = 0.1;
/// Chattering is also located per whole second after start-up; a second counts when at least
/// this much of it was run (the last, partial second of a run may be shorter).
inline constexpr double kMinChatteringWindow_s = 0.5;

enum class VerdictLevel { Ok, Caution, NotOk };
/// File tokens (CLI metrics JSON `verdict`), index = level.
inline constexpr std::array<std::string_view, 3> kVerdictTokens = {"ok", "caution", "not_ok"};
/// Words for people, index = level.
inline constexpr std::array<std::string_view, 3> kVerdictWords = {"OK", "Caution", "Not OK"};

struct VerdictReason {
  VerdictLevel level = VerdictLevel::Caution;
  std::string what;        // stable id: "error", "current", "current_limit", "chattering", ...
  double t_s = 0.0;        // when it (first) happened
  std::string text;        // plain words with the time, e.g. "Motor current at its 8 A limit ..."
  std::string where = {};  // a protocol run: the place (describePlace), "block 2 (...), set 3, ..."
  Phrase phrase = {};      // `text` with its values apart (text == phrase.english())
  Phrase where_phrase = {};  // `where` so (where == where_phrase.english())
};

struct Verdict {
  VerdictLevel level = VerdictLevel::Ok;
  std::vector<VerdictReason> reasons;  // "not OK" first, then "caution"; by time within each
  std::string summary;                 // one plain-words line, also when OK
  Phrase summary_phrase;               // `summary` with its values apart (its english())
  bool final = false;                  // false: the verdict so far of a run still going
  double judged_until_s = 0.0;         // time of the last step seen
  double startup_end_s = 0.0;          // judged from this time on (the start-up excluded)
  bool startup_is_approach = false;    // the start-up is the device's approach (start = approach)
};

std::string_view verdictToken(VerdictLevel level);
std::string_view verdictWords(VerdictLevel level);

class VerdictJudge {
 public:
  /// i_max_A: the drive's current limit; step_s: the control period h (time per row).
  /// startup_is_approach: limits.startup_s is the device's approach (start = approach), and the
  /// reasons say "after the approach" instead of "after start-up".
  VerdictJudge(const ClinicalLimits& limits, double i_max_A, double step_s,
               bool startup_is_approach = false);

  /// One control step at t_s (rows in time order, one per control period), as in the CSV row:
  /// error and angle in rad, applied current in A, saturated = the command was clipped.
  void add(double t_s, double theta_rad, double error_rad, double current_A, bool saturated,
           bool stop_contact);
  /// The run was aborted at t_s (divergence, emergency stop); `what` says why in plain words.
  void abort(double t_s, Phrase what);

  /// The verdict of the steps seen so far. run_ended: the run is over (a run that ended inside
  /// start-up is then "caution"; while running the verdict is marked as not final).
  Verdict verdict(bool run_ended) const;

  const ClinicalLimits& limits() const { return limits_; }

 private:
  ClinicalLimits limits_;
  double i_max_A_, h_;
  bool approach_;
  long long n_ = 0;
  double last_t_ = 0.0;
  // After start-up.
  long long judged_n_ = 0;
  double max_e_rad_ = 0.0, max_e_t_ = 0.0, time_above_e_s_ = 0.0;
  std::optional<double> first_above_e_t_;
  double peak_i_ = 0.0, peak_i_t_ = 0.0;
  std::optional<double> first_above_i_t_;
  double limit_time_s_ = 0.0;
  long long limit_episodes_ = 0;
  std::optional<double> first_limit_t_;
  bool was_saturated_ = false;
  double variation_A_ = 0.0, last_i_ = 0.0, judged_from_t_ = 0.0;
  // Chattering per whole-second window [k, k + 1) s after start-up: worst and first above limit.
  long long window_ = -1;
  double window_variation_A_ = 0.0, window_start_s_ = 0.0;
  double worst_window_rate_ = 0.0, worst_window_t_ = 0.0;
  std::optional<double> first_window_above_t_, first_burst_t_;
  // Whole run.
  double contact_time_s_ = 0.0;
  long long contact_events_ = 0;
  std::optional<double> first_contact_t_;
  double first_contact_theta_rad_ = 0.0;
  bool was_contact_ = false;
  std::optional<double> abort_t_;
  Phrase abort_what_;

  void closeWindow();
};

/// The verdict of a finished run with an emergency stop at t_s added (the GUI's STOP): "not OK"
/// for a fixed-length run that did not reach its end; "caution" for a continuous session, which
/// has no other way to end but whose current was still cut to 0 A at once.
Verdict withEmergencyStop(Verdict verdict, double t_s, bool continuous_run);

/// Plain-words seconds for reasons: "2.410 s" (3 decimals below 10 s, else 2).
std::string formatTime_s(double t_s);

/// Every template (Phrase id) the verdict's reasons and summary are made of, and the levels'
/// words (kVerdictWords), once each: what the GUI translates.
const std::vector<std::string_view>& verdictTemplates();

}  // namespace kjosim
