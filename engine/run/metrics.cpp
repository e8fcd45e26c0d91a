#include "engine/run/metrics.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/schema/units.h"

namespace kjosim {

MetricsAccumulator::MetricsAccumulator(double step_s, double reach_tolerance, double reach_hold_s)
    : h_(step_s), tol_(reach_tolerance), hold_(reach_hold_s) {}

void MetricsAccumulator::add(double t, double e, double s, double i, bool saturated, bool contact) {
  const double abs_e = std::fabs(e);
  sum_e2_ += e * e;
  max_e_ = std::max(max_e_, abs_e);
  peak_i_ = std::max(peak_i_, std::fabs(i));
  if (n_ > 0) {
    // The previous row's current was held over [t - h, t].
    sum_i2_ += last_i_ * last_i_ * h_;
    variation_ += std::fabs(i - last_i_);
    saturated_steps_ += was_saturated_;
    contact_steps_ += was_contact_;
  }
  saturation_events_ += saturated && !was_saturated_;
  contact_events_ += contact && !was_contact_;
  last_i_ = i;
  was_saturated_ = saturated;
  was_contact_ = contact;

  if (!reached_) {
    if (std::fabs(s) <= tol_) {
      if (!candidate_t_) {
        candidate_t_ = t;
        cand_sum_e2_ = 0.0;
        cand_max_e_ = 0.0;
        cand_n_ = 0;
      }
    } else {
      candidate_t_.reset();
    }
  }
  if (candidate_t_) {
    cand_sum_e2_ += e * e;
    cand_max_e_ = std::max(cand_max_e_, abs_e);
    ++cand_n_;
    // Small slack so that a hold of exactly k steps is not lost to rounding of t.
    if (!reached_ && t - *candidate_t_ >= hold_ - 1e-9 * h_) reached_ = true;
  }
  ++n_;
}

RunMetrics MetricsAccumulator::snapshot(const Eigen::VectorXd& psi,
                                        std::optional<double> ts_bound_s) const {
  RunMetrics m;
  m.steps = n_;
  m.duration_s = n_ > 1 ? static_cast<double>(n_ - 1) * h_ : 0.0;
  m.rms_error_rad = n_ > 0 ? std::sqrt(sum_e2_ / static_cast<double>(n_)) : 0.0;
  m.max_error_rad = max_e_;
  if (reached_) {
    m.reaching_time_s = candidate_t_;
    m.rms_error_after_reach_rad = std::sqrt(cand_sum_e2_ / static_cast<double>(cand_n_));
    m.max_error_after_reach_rad = cand_max_e_;
  }
  m.ts_bound_s = ts_bound_s;
  m.peak_current_A = peak_i_;
  m.current_sq_integral_A2s = sum_i2_;
  m.saturation_time_s = static_cast<double>(saturated_steps_) * h_;
  m.saturation_events = saturation_events_;
  m.stop_contact_time_s = static_cast<double>(contact_steps_) * h_;
  m.stop_contact_events = contact_events_;
  m.chattering_index_A_per_s = m.duration_s > 0.0 ? variation_ / m.duration_s : 0.0;
  m.final_psi = psi;
  return m;
}

namespace {

using OrderedJson = nlohmann::ordered_json;

/// A protocol run's reasons as objects with their place; any other run's as their text alone.
OrderedJson reasonsJson(const Verdict& verdict, bool with_where) {
  OrderedJson reasons = OrderedJson::array();
  for (const auto& r : verdict.reasons) {
    if (!with_where) {
      reasons.push_back(r.text);
      continue;
    }
    OrderedJson o;
    o["level"] = std::string(verdictToken(r.level));
    o["what"] = r.what;
    o["t_s"] = r.t_s;
    o["where"] = r.where;
    o["text"] = r.text;
    reasons.push_back(std::move(o));
  }
  return reasons;
}

/// A block or set of a protocol run: its time span, whether it ran, its verdict and the metrics
/// a therapist compares block by block (errors in degrees).
OrderedJson partJson(const PartMetrics& p) {
  const RunMetrics& m = p.metrics;
  OrderedJson j;
  j["t_begin_s"] = p.t_begin_s;
  j["t_end_s"] = p.t_end_s;
  j["ran"] = p.ran;
  j["verdict"] = std::string(verdictToken(m.verdict.level));
  j["verdict_reasons"] = reasonsJson(m.verdict, true);
  j["rms_error_deg"] = m.rms_error_rad * kDegPerRad;
  j["max_error_deg"] = m.max_error_rad * kDegPerRad;
  j["peak_current_A"] = m.peak_current_A;
  j["saturation_time_s"] = m.saturation_time_s;
  j["stop_contact_time_s"] = m.stop_contact_time_s;
  j["chattering_index_A_per_s"] = m.chattering_index_A_per_s;
  j["steps"] = m.steps;
  return j;
}

}  // namespace

std::string metricsToJson(const RunMetrics& m, double wall_time_s) {
  nlohmann::ordered_json j;
  auto opt = [](const std::optional<double>& v) {
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
  };
  j["rms_error_rad"] = m.rms_error_rad;
  j["max_error_rad"] = m.max_error_rad;
  j["rms_error_after_reach_rad"] = opt(m.rms_error_after_reach_rad);
  j["reaching_time_s"] = opt(m.reaching_time_s);
  j["ts_bound_s"] = opt(m.ts_bound_s);
  j["peak_current_A"] = m.peak_current_A;
  j["current_sq_integral_A2s"] = m.current_sq_integral_A2s;
  j["saturation_time_s"] = m.saturation_time_s;
  j["chattering_index_A_per_s"] = m.chattering_index_A_per_s;
  j["final_psi"] = std::vector<double>(m.final_psi.data(), m.final_psi.data() + m.final_psi.size());
  j["steps"] = m.steps;
  j["wall_time_s"] = wall_time_s;
  // Beyond the contract's keys (appended, so scripts reading the listed keys are unaffected).
  j["max_error_after_reach_rad"] = opt(m.max_error_after_reach_rad);
  j["saturation_events"] = m.saturation_events;
  j["stop_contact_time_s"] = m.stop_contact_time_s;
  j["stop_contact_events"] = m.stop_contact_events;
  j["duration_s"] = m.duration_s;
  j["ts_bound_note"] = m.ts_bound_note;
  j["verdict"] = std::string(verdictToken(m.verdict.level));
  // A protocol run's reasons carry their place (block, set, rep, clock); other runs keep the text.
  j["verdict_reasons"] = reasonsJson(m.verdict, !m.blocks.empty());
  // With start = approach: the verdict judges from the end of the approach (a paper start's
  // output stays as it was: its start-up is the profile's limits.startup_s).
  if (m.verdict.startup_is_approach) {
    j["start"] = "approach";
    j["judged_from_s"] = m.verdict.startup_end_s;
  }
  if (!m.blocks.empty()) {  // a protocol run only: every other output keeps its bytes
    OrderedJson blocks = OrderedJson::array();
    for (const BlockMetrics& b : m.blocks) {
      OrderedJson o;
      o["name"] = b.name;
      const OrderedJson whole = partJson(b.whole);
      for (const auto& [k, v] : whole.items()) o[k] = v;
      OrderedJson sets = OrderedJson::array();
      for (const PartMetrics& s : b.sets) sets.push_back(partJson(s));
      o["sets"] = std::move(sets);
      blocks.push_back(std::move(o));
    }
    j["blocks"] = std::move(blocks);
  }
  return j.dump();
}

}  // namespace kjosim
