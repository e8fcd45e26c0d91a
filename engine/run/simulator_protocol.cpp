// Simulation's protocol runs (protocol.h, docs/protocols.md): the expanded reference, the
// metrics and verdict of each block and set, and the therapist's skips.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/run/simulator.h"
#include "engine/run/simulator_internal.h"

namespace kjosim {

namespace {
/// A Trajectory that shares another (a protocol's plan, or the exercise checkScenario built
/// once): the run's trajectory owns its exercise.
class SharedReference final : public Trajectory {
 public:
  explicit SharedReference(std::shared_ptr<const Trajectory> t) : t_(std::move(t)) {}
  Reference sample(double t_s) const override { return t_->sample(t_s); }
  double span_s() const override { return t_->span_s(); }
  bool periodic() const override { return t_->periodic(); }
  void criticalTimes(double window_s, std::vector<double>& out) const override {
    t_->criticalTimes(window_s, out);
  }

 private:
  std::shared_ptr<const Trajectory> t_;
};
}  // namespace

std::unique_ptr<Trajectory> runTrajectoryOver(const RunSettings& run,
                                              std::shared_ptr<const Trajectory> reference,
                                              double from_rad) {
  auto exercise = std::make_unique<SharedReference>(std::move(reference));
  if (run.start == StartMode::Paper) return exercise;
  return std::make_unique<ApproachTrajectory>(std::move(exercise), from_rad, run.approach_s);
}

std::shared_ptr<const ProtocolPlan> protocolPlanOf(const Scenario& sc) {
  if (!sc.protocol) return nullptr;
  try {
    return std::make_shared<const ProtocolPlan>(expandProtocol(*sc.protocol, sc.profile));
  } catch (const std::invalid_argument&) {
    return nullptr;
  }
}

void fitRunToProtocol(Scenario& sc) {
  const auto plan = protocolPlanOf(sc);
  if (!plan) return;
  sc.run.continuous = false;
  sc.run.duration_s = exerciseStart_s(sc.run) + plan->duration_s();
  sc.trajectory = sc.protocol->blocks.front().exercise;
}

FieldProblems checkProtocolScenario(const Scenario& sc, std::shared_ptr<const ProtocolPlan>* plan) {
  using namespace protocol_words;
  FieldProblems out;
  ProtocolPlan expanded;
  for (auto p : checkProtocol(*sc.protocol, sc.profile, &expanded)) {
    p.path = "protocol." + p.path;
    out.push_back(std::move(p));
  }
  if (!out.empty()) return out;
  *plan = std::make_shared<const ProtocolPlan>(std::move(expanded));
  if (sc.run.continuous) {
    out.push_back({"run.continuous", kProtocolLength, "true"});
  }
  const double wanted_s = exerciseStart_s(sc.run) + (*plan)->duration_s();
  if (std::fabs(sc.run.duration_s - wanted_s) > 1e-6 * std::max(1.0, wanted_s)) {
    out.push_back({"run.duration_s",
                   fillTemplate(kApproachPlusProtocol, {formatNumber(wanted_s) + " s"}),
                   formatNumber(sc.run.duration_s)});
  }
  return out;
}

void Simulation::startProtocol() {
  protocol_start_s_ = exerciseStart_s(scenario_.run);
  parts_.assign(plan_->blocks().size(), BlockMetrics{});
  for (std::size_t b = 0; b < parts_.size(); ++b) {
    parts_[b].name = plan_->blocks()[b].name;
    parts_[b].sets.assign(plan_->blocks()[b].sets.size(), PartMetrics{});
  }
  copyPartWindows();
}

void Simulation::copyPartWindows() {
  // Run time; the first block and its first set begin with the run (the approach included).
  auto run_t = [&](double t_protocol) { return protocol_start_s_ + t_protocol; };
  for (std::size_t b = 0; b < parts_.size(); ++b) {
    const ProtocolBlockPlan& bp = plan_->blocks()[b];
    parts_[b].whole.t_begin_s = b == 0 ? 0.0 : run_t(bp.t_begin_s);
    parts_[b].whole.t_end_s = run_t(bp.t_end_s);
    for (std::size_t k = 0; k < bp.sets.size(); ++k) {
      PartMetrics& sp = parts_[b].sets[k];
      sp.t_begin_s = b == 0 && k == 0 ? 0.0 : run_t(bp.sets[k].t_begin_s);
      sp.t_end_s = run_t(bp.sets[k].t_end_s);
    }
  }
  // The last block that runs (a Stop session leaves the later ones with empty windows at the
  // end, never opened): it and its last set hold every row to the end of the run.
  last_block_ = static_cast<int>(parts_.size()) - 1;
  while (last_block_ > 0 && !(parts_[static_cast<std::size_t>(last_block_)].whole.t_end_s >
                              parts_[static_cast<std::size_t>(last_block_)].whole.t_begin_s))
    --last_block_;
  if (block_run_) block_run_->t_end_s = parts_[static_cast<std::size_t>(block_)].whole.t_end_s;
  if (set_run_) {
    set_run_->t_end_s =
        parts_[static_cast<std::size_t>(block_)].sets[static_cast<std::size_t>(set_)].t_end_s;
  }
}

Simulation::PartRun Simulation::newPart(const PartMetrics& window) const {
  ClinicalLimits limits = startupLimits(scenario_);  // the run's start-up, or the part's start
  limits.startup_s = std::max(limits.startup_s, window.t_begin_s);
  return PartRun{
      MetricsAccumulator(h_, scenario_.run.reach_tolerance, scenario_.run.reach_hold_s),
      VerdictJudge(limits, scenario_.profile.drive.i_max_A, h_,
                   scenario_.run.start == StartMode::Approach && window.t_begin_s == 0.0),
      window.t_begin_s, window.t_end_s};
}

RunMetrics Simulation::partMetrics(const PartRun& part, const Eigen::VectorXd& psi,
                                   bool ended) const {
  RunMetrics m = part.metrics.snapshot(psi, std::nullopt);
  m.ts_bound_note = kBoundOfPart;
  m.verdict = part.judge.verdict(ended);
  return m;
}

void Simulation::feedParts(const Sample& row) {
  const double t = row.t_s;
  const bool last_set_of_run = [&] {
    return block_ == last_block_ &&
           set_ + 1 == static_cast<int>(parts_[static_cast<std::size_t>(block_)].sets.size());
  }();
  // A part that ends here is judged with the estimate this row uses: the one the part left.
  if (block_ < last_block_ && t >= parts_[static_cast<std::size_t>(block_ + 1)].whole.t_begin_s) {
    closeParts(rowPsi(row));
    while (block_ < last_block_ &&
           t >= parts_[static_cast<std::size_t>(block_ + 1)].whole.t_begin_s)
      ++block_;  // past blocks a skip emptied
    set_ = -1;
    block_run_.emplace(newPart(parts_[static_cast<std::size_t>(block_)].whole));
  } else if (set_run_ && t >= set_run_->t_end_s && !last_set_of_run) {
    closeSet(rowPsi(row));
  }
  if (!block_run_) return;
  auto& sets = parts_[static_cast<std::size_t>(block_)].sets;
  const int n_sets = static_cast<int>(sets.size());
  while (!set_run_ && set_ + 1 < n_sets &&
         t >= sets[static_cast<std::size_t>(set_ + 1)].t_begin_s) {
    ++set_;
    const PartMetrics& w = sets[static_cast<std::size_t>(set_)];
    if (t < w.t_end_s || (block_ == last_block_ && set_ == n_sets - 1))
      set_run_.emplace(newPart(w));
  }
  for (PartRun* part : {&*block_run_, set_run_ ? &*set_run_ : nullptr}) {
    if (!part) continue;
    part->metrics.add(t, row.error_rad, row.surface_rad_s, row.current_A, row.saturated,
                      row.stop_contact);
    part->judge.add(t, row.theta_rad, row.error_rad, row.current_A, row.saturated,
                    row.stop_contact);
  }
}

Eigen::VectorXd Simulation::rowPsi(const Sample& row) const {
  const auto n = static_cast<Eigen::Index>(regressorSize());
  return Eigen::Map<const Eigen::VectorXd>(row.psi.data(), n);
}

void Simulation::abortJudges(double t_s, const Phrase& what) {
  judge_.abort(t_s, what);
  if (block_run_) block_run_->judge.abort(t_s, what);
  if (set_run_) set_run_->judge.abort(t_s, what);
}

void Simulation::closeSet(const Eigen::VectorXd& psi) {
  PartMetrics& s = parts_[static_cast<std::size_t>(block_)].sets[static_cast<std::size_t>(set_)];
  s.metrics = partMetrics(*set_run_, psi, true);
  s.ran = true;
  set_run_.reset();
}

void Simulation::closeParts(const Eigen::VectorXd& psi) {
  if (block_ < 0) return;
  if (set_run_) closeSet(psi);
  PartMetrics& whole = parts_[static_cast<std::size_t>(block_)].whole;
  whole.metrics = partMetrics(*block_run_, psi, true);
  whole.ran = true;
  block_run_.reset();
}

void Simulation::fillProtocolMetrics(RunMetrics& m) const {
  const bool ended = fault_.has_value() || stopped_ || finished();
  m.blocks = parts_;
  if (block_run_) {  // the parts in progress, so far
    BlockMetrics& bm = m.blocks[static_cast<std::size_t>(block_)];
    bm.whole.metrics = partMetrics(*block_run_, psiInForce(), ended);
    bm.whole.ran = true;
    if (set_run_) {
      bm.sets[static_cast<std::size_t>(set_)].metrics = partMetrics(*set_run_, psiInForce(), ended);
      bm.sets[static_cast<std::size_t>(set_)].ran = true;
    }
  }
  auto place = [&](Verdict& v) {
    for (VerdictReason& r : v.reasons) {
      r.where_phrase = placePhrase(*plan_, r.t_s, protocol_start_s_);
      r.where = r.where_phrase.english();
    }
  };
  place(m.verdict);
  for (BlockMetrics& b : m.blocks) {
    place(b.whole.metrics.verdict);
    for (PartMetrics& s : b.sets) place(s.metrics.verdict);
  }
}

std::string Simulation::skipProtocol(ProtocolSkip what) {
  if (!plan_) return "not a protocol run";
  if (fault_ || stopped_ || finished()) return "the session has ended";
  const double t = time_s();  // the next row's time: the new plan starts there
  const double t_protocol = t - protocol_start_s_;
  if (t_protocol < 0.0) {
    return "during the approach (the session starts at t = " + clockText(protocol_start_s_) + ")";
  }
  if (auto why = skipRefusal(*plan_, t_protocol, what); !why.empty()) return why;
  plan_ = std::make_shared<const ProtocolPlan>(
      skipAhead(*plan_, t_protocol, what, scenario_.profile.limits));
  trajectory_ = runTrajectoryOver(scenario_.run, plan_->sharedReference(), start_angle_rad_);
  scenario_.run.duration_s = protocol_start_s_ + plan_->duration_s();
  planned_steps_ = static_cast<long long>(std::llround(scenario_.run.duration_s / h_)) + 1;
  copyPartWindows();
  applied_skips_.push_back({t, what});
  return "";
}

}  // namespace kjosim
