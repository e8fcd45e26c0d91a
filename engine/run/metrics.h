// Run metrics of docs/model.md §5, accumulated step by step in O(1) memory.
//
// The measured reaching time is the first t with |s| <= tolerance that stays so for hold_s;
// errors "after reach" are accumulated from that candidate time on and kept once confirmed.
// One thread owns an accumulator.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/verdict.h"

namespace kjosim {

struct BlockMetrics;

struct RunMetrics {
  double rms_error_rad = 0.0;
  double max_error_rad = 0.0;
  std::optional<double> rms_error_after_reach_rad;
  std::optional<double> max_error_after_reach_rad;
  std::optional<double> reaching_time_s;
  // Lemma 1 bound on the reaching time, evaluated from the surface the controller drives
  // (reachingTimeBound(const Scenario&)); absent when it does not apply, with the reason in
  // ts_bound_note (which otherwise says what it was evaluated from).
  std::optional<double> ts_bound_s;
  std::string ts_bound_note;
  double peak_current_A = 0.0;
  double current_sq_integral_A2s = 0.0;
  double saturation_time_s = 0.0;
  long long saturation_events = 0;  // entries into saturation
  double stop_contact_time_s = 0.0;
  long long stop_contact_events = 0;  // entries into a mechanical stop
  double chattering_index_A_per_s = 0.0;
  Eigen::VectorXd final_psi;
  long long steps = 0;
  double duration_s = 0.0;
  Verdict verdict;  // the run judged against the profile's clinical limits (verdict.h)
  /// A protocol run: one entry per block of the plan, in order (empty otherwise).
  std::vector<BlockMetrics> blocks;
};

/// A part of a protocol run (a block or one of its sets) judged on its own: the rows with t in
/// [t_begin_s, t_end_s) of run time, by a fresh MetricsAccumulator and VerdictJudge whose
/// start-up ends at max(the run's start-up end, t_begin_s). `ran`: the run reached the part
/// (metrics and verdict then cover the rows it ran, final when the part or the run ended).
struct PartMetrics {
  double t_begin_s = 0.0, t_end_s = 0.0;  // run time
  bool ran = false;
  RunMetrics metrics;  // its own `blocks` empty
};

struct BlockMetrics {
  std::string name;
  PartMetrics whole;
  std::vector<PartMetrics> sets;
};

class MetricsAccumulator {
 public:
  MetricsAccumulator(double step_s, double reach_tolerance, double reach_hold_s);
  /// One control step at t_s; error, s and currents as in the CSV row.
  void add(double t_s, double error_rad, double s, double current_A, bool saturated,
           bool stop_contact);
  /// The metrics so far (cheap; call at any time).
  RunMetrics snapshot(const Eigen::VectorXd& psi, std::optional<double> ts_bound_s) const;

 private:
  double h_, tol_, hold_;
  long long n_ = 0;
  double sum_e2_ = 0.0, max_e_ = 0.0;
  double peak_i_ = 0.0, sum_i2_ = 0.0, variation_ = 0.0, last_i_ = 0.0;
  long long saturated_steps_ = 0, saturation_events_ = 0;
  long long contact_steps_ = 0, contact_events_ = 0;
  bool was_saturated_ = false, was_contact_ = false;
  // Reaching-time candidate: start time and the error sums since then.
  std::optional<double> candidate_t_;
  double cand_sum_e2_ = 0.0, cand_max_e_ = 0.0;
  long long cand_n_ = 0;
  bool reached_ = false;
};

/// Metrics as the JSON object of the CLI contract (one line). After the contract's keys:
/// ..., duration_s, ts_bound_note, verdict ("ok" | "caution" | "not_ok"), verdict_reasons; with
/// start = approach also start ("approach") and judged_from_s (the end of the approach). A
/// protocol run (blocks not empty): verdict_reasons are objects {level, what, t_s, where, text},
/// and `blocks` is last, one object per block {name, t_begin_s, t_end_s, ran, verdict,
/// verdict_reasons, rms_error_deg, max_error_deg, peak_current_A, saturation_time_s,
/// stop_contact_time_s, chattering_index_A_per_s, steps, sets: [the same without name]}.
std::string metricsToJson(const RunMetrics& m, double wall_time_s);

}  // namespace kjosim
