#include "engine/run/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/control/control_law.h"
#include "engine/run/signals.h"
#include "engine/run/simulator_internal.h"
#include "engine/schema/units.h"

namespace kjosim {

namespace {
constexpr double kContinuousHorizon_s = 86400.0;
// Divergence limits: far outside anything the stops allow, so only a broken run reaches them.
constexpr double kMaxAbsTheta_rad = 10.0;
constexpr double kMaxAbsOmega_rad_s = 1000.0;
constexpr double kMaxAbsPsi = 1e6;

/// cos(theta_m) from cos, sin of the true angle theta (docs/model.md §9): the measured angle is
/// within counts and noise of it, so the series in d = theta_m - theta to d^4 suffices (error <
/// d^5/120 < 1e-17 for |d| <= 1e-3); std::cos beyond.
double cosNear(double theta_m, double theta, double cos_theta, double sin_theta) {
  const double d = theta_m - theta;
  if (std::fabs(d) > 1e-3) return std::cos(theta_m);
  constexpr double k6 = 1.0 / 6, k24 = 1.0 / 24;
  const double d2 = d * d;
  return cos_theta * (1.0 - d2 * (0.5 - d2 * k24)) - sin_theta * (d * (1.0 - d2 * k6));
}

/// A fault in the verdict's words (the time is said by the verdict).
constexpr const char* kDiverged = "the simulation diverged (%1 = %2, beyond +-%3)";
constexpr const char* kDivergedNotFinite = "the simulation diverged (%1 = %2, not a finite number)";
/// Fault::message(): what the tuner's figures and the CLI say of an aborted run.
constexpr const char* kAbortedBeyond =
    "run aborted at t = %1 s: %2 = %3 is beyond the divergence limit of +-%4";
constexpr const char* kAbortedNotFinite = "run aborted at t = %1 s: %2 = %3 is not a finite number";

Phrase divergenceWords(const Fault& f) {
  const PhraseArg value = numberArg(f.value, NumberStyle::Shortest, 0);
  if (!std::isfinite(f.value)) return {kDivergedNotFinite, {textArg(f.signal), value}};
  return {kDiverged, {textArg(f.signal), value, numberArg(f.limit, NumberStyle::Shortest, 0)}};
}
}  // namespace

// The Ts bound's note (ReachingTimeBound::note): "n/a: %1" with its reason, or what it is
// evaluated from.
constexpr const char* kNotApplicable = "n/a: %1";
constexpr const char* kFirstStepFails = "the first control step already fails";
constexpr const char* kFirstStepFailsWith = "the first control step already fails (%1)";
constexpr const char* kStartsOnSurface =
    "the run starts on the sliding surface (|s| = %1 rad/s at t = %2 s, within the reaching "
    "tolerance of %3 rad/s); Lemma 1 then promises only \"reached at once\", not that the surface "
    "is held: see the measured reaching time";
constexpr const char* kCannotRun = "the scenario cannot run (%1)";
constexpr const char* kBoundFrom = "paper Lemma 1 (Eq. 37) from s = %1 rad/s at t = %2 s";
constexpr const char* kBoundFromNote = "paper Lemma 1 (Eq. 37) from s = %1 rad/s at t = %2 s%3";
constexpr const char* kMatchedModel =
    "%1; it holds for a matched model (Mbar = M); here Mbar = %2 and M = %3, so the measured "
    "reaching time may exceed it";

const std::vector<std::string_view>& boundTemplates() {
  static const std::vector<std::string_view> all = [] {
    std::vector<std::string_view> t = {kNotApplicable,   kFirstStepFails, kFirstStepFailsWith,
                                       kStartsOnSurface, kCannotRun,      kBoundFrom,
                                       kBoundFromNote,   kMatchedModel,   kBoundOfPart};
    for (const ControlLawInfo& law : controlLaws())
      if (!law.reaching_bound.note.empty()) t.push_back(law.reaching_bound.note);
    return t;
  }();
  return all;
}

const std::vector<std::string_view>& abortTemplates() {
  static const std::vector<std::string_view> all = {kDiverged, kDivergedNotFinite, kAbortedBeyond,
                                                    kAbortedNotFinite};
  return all;
}

void visitFields(FieldVisitor& v, RunSettings& r) {
  v.number({"duration_s", "s", 0.0, 86400.0, true, false, "Simulated time of a fixed run"},
           r.duration_s);
  v.flag({"continuous", "Run until stopped (GUI); the duration is then ignored"}, r.continuous);
  v.number({"dt_s", "s", 5e-5, 1e-2, false, false, "Control period h (zero-order hold)"}, r.dt_s);
  v.integer({"substeps", 1, 1000, "RK4 substeps of the plant per control period"}, r.substeps);
  v.number({"theta0_deg", "deg", 0.0, 120.0, false, false, "Initial knee angle"}, r.theta0_deg);
  v.number({"omega0_deg_s", "deg/s", -500.0, 500.0, false, false, "Initial knee velocity"},
           r.omega0_deg_s);
  visitChoice(v, "start", kStartModeNames, r.start,
              "paper (theta0_deg, the exercise from t = 0) | approach (from the profile's rest "
              "angle, a minimum-jerk approach of approach_s to the exercise's first point)");
  v.number({"approach_s", "s", 0.0, 600.0, true, false,
            "start = approach: duration of the approach (part of duration_s; the exercise "
            "starts after it)"},
           r.approach_s);
  visitChoice(v, "fractional", kFractionalMethodNames, r.fractional,
              "fast (sum of exponentials, O(1) per step) | reference (full memory, O(n))");
  v.number({"soe_tolerance", "", 1e-14, 1e-2, false, false,
            "Relative error of the sum-of-exponentials kernel on [h, horizon]"},
           r.soe_tolerance);
  v.number({"reach_tolerance", "rad/s", 0.0, 10.0, true, false,
            "|s| below which the surface counts as reached"},
           r.reach_tolerance);
  v.number(
      {"reach_hold_s", "s", 0.0, 100.0, false, false, "How long |s| must stay below the tolerance"},
      r.reach_hold_s);
}

double exerciseStart_s(const RunSettings& run) {
  return run.start == StartMode::Approach ? run.approach_s : 0.0;
}

ClinicalLimits startupLimits(const Scenario& sc) {
  ClinicalLimits limits = sc.profile.clinical;
  if (sc.run.start == StartMode::Approach) limits.startup_s = sc.run.approach_s;
  return limits;
}

namespace {

/// The scenario as the simulation runs it: with start = approach the knee starts seated at rest
/// at the profile's rest angle (theta0_deg and omega0_deg_s then say so).
Scenario withStartUp(const Scenario& sc) {
  Scenario out = sc;
  if (sc.run.start == StartMode::Approach) {
    out.run.theta0_deg = sc.profile.patient.rest_angle_deg;
    out.run.omega0_deg_s = 0.0;
  }
  return out;
}

}  // namespace

std::unique_ptr<Trajectory> makeRunTrajectory(const Scenario& sc, double from_rad) {
  if (sc.protocol) {
    const ProtocolPlan plan = expandProtocol(*sc.protocol, sc.profile);
    return runTrajectoryOver(sc.run, plan.sharedReference(), from_rad);
  }
  auto exercise = makeTrajectory(sc.trajectory);
  if (sc.run.start == StartMode::Paper) return exercise;
  return std::make_unique<ApproachTrajectory>(std::move(exercise), from_rad, sc.run.approach_s);
}

FieldProblems checkScenario(const Scenario& sc) {
  // Field ranges first (a scenario built in code or in the GUI never went through a file).
  FieldProblems out;
  appendUnder(out, checkFields(sc.profile), "profile");
  appendUnder(out, checkFields(sc.controller), "controller");
  appendUnder(out, checkFields(sc.run), "run");
  if (!out.empty()) return out;
  appendUnder(out, checkConsistency(sc.profile), "profile");
  const RunSettings& r = sc.run;
  const double steps = r.duration_s / r.dt_s;
  if (!r.continuous && steps > 1e9) {
    out.push_back({"run.duration_s", "more than 1e9 control steps", formatNumber(steps),
                   "duration / dt_s ="});
  }
  // The law with a fractional memory is the one that reads beta (its row of the table of laws).
  if (controlLaw(sc.controller.type).uses("beta") &&
      sc.run.fractional == FractionalMethod::Reference && (r.continuous || steps > 2e5)) {
    out.push_back({"run.fractional",
                   "the full-memory reference path is O(n) per step; use it for runs of at most "
                   "2e5 steps",
                   formatNumber(steps)});
  }
  appendUnder(out,
              checkControllerChanges(sc.controller_changes, sc.controller, sc.profile, r.duration_s,
                                     r.continuous),
              "");
  appendUnder(out, checkExternalTorque(sc.external_torque, r.duration_s, r.continuous), "");
  std::shared_ptr<const ProtocolPlan> plan;
  if (sc.protocol) {
    appendUnder(out, checkProtocolScenario(sc, &plan), "");
    if (!plan) return out;
  }
  try {
    // The exercise (or the protocol's plan) once; the approach check below runs over the same.
    const std::shared_ptr<const Trajectory> tr =
        plan ? plan->sharedReference()
             : std::shared_ptr<const Trajectory>(makeTrajectory(sc.trajectory));
    const double start_s = exerciseStart_s(r);
    const double duration = r.continuous ? std::numeric_limits<double>::infinity()
                                         : std::max(r.duration_s - start_s, 0.0);
    for (const auto& v : checkLimits(*tr, sc.profile.limits, duration, r.dt_s)) {
      out.push_back({"trajectory", v.message, ""});
    }
    if (r.start == StartMode::Approach) {
      // From the rest angle; the run starts from the angle measured there, which differs only
      // by the sensor's error. Times in run time; a breach at the junction is the exercise's.
      const auto run_tr = runTrajectoryOver(r, tr, sc.profile.patient.rest_angle_deg * kRadPerDeg);
      for (const auto& v : checkLimits(*run_tr, sc.profile.limits, start_s, r.dt_s)) {
        if (v.t_s < start_s - 1e-9) {
          out.push_back({"run.approach_s",
                         "the approach from the " +
                             formatNumber(sc.profile.patient.rest_angle_deg) +
                             " deg rest angle breaks a limit (lengthen it): " + v.message,
                         formatNumber(r.approach_s)});
        }
      }
    }
  } catch (const std::invalid_argument& e) {
    out.push_back({"trajectory", e.what(), ""});
  }
  return out;
}

std::string Fault::message() const {
  if (!std::isfinite(value))
    return fillTemplate(kAbortedNotFinite, {formatNumber(t_s), signal, formatNumber(value)});
  return fillTemplate(kAbortedBeyond,
                      {formatNumber(t_s), signal, formatNumber(value), formatNumber(limit)});
}

Simulation::Simulation(const Scenario& scenario)
    : Simulation(throwIfInvalid(scenario), ProbeTag{}) {
  bound_ = boundFromFirstSteps(scenario_);
}

const Scenario& Simulation::throwIfInvalid(const Scenario& scenario) {
  const auto problems = checkScenario(scenario);
  if (!problems.empty()) throw std::invalid_argument(joinProblems(problems, "; "));
  return scenario;
}

Simulation::Simulation(const Scenario& scenario, ProbeTag)
    : scenario_(withStartUp(scenario)),
      h_(scenario.run.dt_s),
      rate_Hz_(std::fabs(1.0 / h_ - std::round(1.0 / h_)) < 1e-9 ? std::round(1.0 / h_) : 0.0),
      substeps_(scenario.run.substeps),
      metrics_(scenario.run.dt_s, scenario.run.reach_tolerance, scenario.run.reach_hold_s),
      judge_(startupLimits(scenario), scenario.profile.drive.i_max_A, scenario.run.dt_s,
             scenario.run.start == StartMode::Approach) {
  // Checked by the caller: the public constructor, or the probe of a checked scenario (its
  // first steps are a shorter run of the same setup, so they pass the same checks).
  const RunSettings& run = scenario_.run;
  const double horizon_s =
      (run.continuous ? std::max(run.duration_s, kContinuousHorizon_s) : run.duration_s) + 2.0 * h_;
  derived_ = derivePlant(scenario_.profile);
  human_ = std::make_unique<HumanTorque>(scenario_.profile.human_torque, horizon_s);
  plant_ = std::make_unique<Plant>(derived_, human_.get());
  const ControllerParams& cp = scenario_.controller;
  Eigen::VectorXd psi0 = nominalEstimate(cp, derived_, human_->constantPart());
  if (cp.psi0 == InitialEstimate::Zero) psi0.setZero();
  controller_ = std::make_unique<Controller>(
      cp, ControlLawContext{h_, run.fractional, SoeSettings{run.soe_tolerance, horizon_s},
                            std::move(psi0), derived_, scenario_.profile.drive.i_max_A});
  state_ = {run.theta0_deg * kRadPerDeg, run.omega0_deg_s * kRadPerDeg};
  const Profile& pr = scenario_.profile;  // docs/model.md §9: only a non-ideal device is modelled
  if (!sensingIsIdeal(pr.sensing) || !driveIsIdeal(pr.drive))
    device_ = std::make_unique<Device>(pr.sensing, pr.drive, h_, substeps_, state_);
  planned_steps_ = static_cast<long long>(std::llround(run.duration_s / h_)) + 1;
  leg_ = legGeometry(pr);
  bound_.note = "not evaluated (a probe of the first steps)";
  // Start-up (docs/model.md §9.2): from the angle the device measures at t = 0 (the sensors
  // exist by now), the approach, then the exercise; with start = paper the exercise itself.
  start_angle_rad_ = measuredStartAngle_rad();
  if (scenario_.protocol) {
    plan_ = std::make_shared<const ProtocolPlan>(expandProtocol(*scenario_.protocol, pr));
    trajectory_ = runTrajectoryOver(run, plan_->sharedReference(), start_angle_rad_);
    startProtocol();
  } else {
    trajectory_ = makeRunTrajectory(scenario_, start_angle_rad_);
  }
}

double Simulation::measuredStartAngle_rad() const {
  // The encoder's count at t = 0 (its noise is not drawn here: the run's draws stay the same).
  if (device_ && !device_->sensingIdeal()) return device_->quantise(state_.theta_rad);
  return state_.theta_rad;
}

ReachingTimeBound Simulation::boundFromFirstSteps(const Scenario& scenario) {
  // The same scenario for two control steps: the surface the controller drives, computed by the
  // very code that drives it (no second formula for s to keep in step with the controller).
  Scenario first = scenario;
  first.run.continuous = false;
  first.run.duration_s = 2.0 * first.run.dt_s;
  // Changes scheduled after the probe's end play no part in its first steps.
  auto& changes = first.controller_changes;
  changes.erase(
      std::remove_if(changes.begin(), changes.end(),
                     [&](const ControllerChange& c) { return c.t_s > first.run.duration_s; }),
      changes.end());
  auto& pushes = first.external_torque;
  pushes.erase(std::upper_bound(pushes.begin(), pushes.end(), first.run.duration_s,
                                [](double t, const ExternalTorqueRow& r) { return t < r.t_s; }),
               pushes.end());
  const ControllerParams& cp = scenario.controller;
  const ReachingBoundUse& use = controlLaw(cp.type).reaching_bound;  // the law says how it applies
  ReachingTimeBound b;
  if (!use.applies) {
    b.note = fillTemplate(kNotApplicable, {std::string(use.note)});
    return b;
  }
  Simulation probe(first, ProbeTag{});
  const int rows = use.after_steps + 1;
  for (int n = 0; n < rows; ++n) {
    if (!probe.advance()) {
      b.note = fillTemplate(
          kNotApplicable,
          {probe.fault() ? fillTemplate(kFirstStepFailsWith, {probe.fault()->message()})
                         : std::string(kFirstStepFails)});
      return b;
    }
  }
  b.s_start = probe.sample().surface_rad_s;
  b.t_start_s = probe.sample().t_s;
  auto rounded = [](double v) { return formatNumber(std::round(v * 1e4) / 1e4 + 0.0); };
  const std::string at = formatNumber(b.t_start_s);
  if (std::fabs(b.s_start) <= scenario.run.reach_tolerance) {
    b.note = fillTemplate(
        kNotApplicable,
        {fillTemplate(kStartsOnSurface, {rounded(std::fabs(b.s_start)), at,
                                         formatNumber(scenario.run.reach_tolerance)})});
    return b;
  }
  b.bound_s = b.t_start_s + reachingTimeBound(cp, b.s_start);
  b.note = use.note.empty()
               ? fillTemplate(kBoundFrom, {rounded(b.s_start), at})
               : fillTemplate(kBoundFromNote, {rounded(b.s_start), at, std::string(use.note)});
  const double M = probe.plant().normalised_inertia;
  if (cp.regressor == RegressorKind::Paper && std::fabs(cp.Mbar - M) > 1e-3 * M) {
    b.note = fillTemplate(kMatchedModel,
                          {b.note, formatNumber(cp.Mbar), formatNumber(std::round(M * 1e4) / 1e4)});
  }
  return b;
}

ReachingTimeBound reachingTimeBound(const Scenario& scenario) {
  const auto problems = checkScenario(scenario);
  if (!problems.empty()) {
    ReachingTimeBound b;
    b.note = fillTemplate(kNotApplicable, {fillTemplate(kCannotRun, {problems.front().str()})});
    return b;
  }
  return Simulation::boundFromFirstSteps(scenario);
}

ReachingTimeBound reachingTimeBoundOfChecked(const Scenario& scenario) {
  return Simulation::boundFromFirstSteps(scenario);
}

RunMetrics Simulation::metrics() const {
  RunMetrics m = metrics_.snapshot(psiInForce(), bound_.bound_s);
  m.ts_bound_note = bound_.note;
  m.verdict = judge_.verdict(fault_.has_value() || stopped_ || finished());
  if (plan_) fillProtocolMetrics(m);
  return m;
}

const Eigen::VectorXd& Simulation::psiInForce() const {
  // After an emergency stop the controller is off: psi_hat is the one in force at the stop row.
  return stopped_ && stop_psi_.size() > 0 ? stop_psi_ : controller_->state().psi_hat;
}

double Simulation::timeOf(long long n) const {
  return rate_Hz_ > 0.0 ? static_cast<double>(n) / rate_Hz_ : static_cast<double>(n) * h_;
}

std::string Simulation::applyControllerParams(const ControllerParams& p) {
  const ControllerParams& now = controller_->params();
  // The fields that are not live (FieldTraits::live) wait for the next run: the first one said.
  if (const auto later = betweenRunsReasons(now, p); !later.empty()) return later.front();
  ControllerParams copy = p;
  const auto problems = checkFields(copy);
  if (!problems.empty()) return problems.front().str();
  return applyControllerChanges(diffControllerParams(now, p, time_s()));
}

std::string Simulation::applyControllerChanges(const std::vector<ControllerChange>& changes) {
  // The scheduled changes still to come keep their room: they were checked and cannot be refused.
  const std::size_t scheduled_left = scenario_.controller_changes.size() - next_scheduled_;
  if (applied_changes_.size() + scheduled_left + changes.size() > kMaxControllerChanges) {
    return "this run already holds " + std::to_string(applied_changes_.size() + scheduled_left) +
           " controller changes, the most a session can hold (" +
           std::to_string(kMaxControllerChanges) + ")";
  }
  return applyChanges(changes);
}

std::string Simulation::applyChanges(const std::vector<ControllerChange>& changes) {
  ControllerParams params = controller_->params();
  Profile profile = scenario_.profile;
  for (const ControllerChange& c : changes) {
    if (const std::string err = applyControllerChange(c, params, profile); !err.empty()) return err;
  }
  controller_->setGains(params);
  scenario_.controller = params;
  scenario_.profile.drive.i_max_A = profile.drive.i_max_A;
  controller_->setCurrentLimit(profile.drive.i_max_A);
  const double t = time_s();
  for (ControllerChange c : changes) {
    c.t_s = t;
    applied_changes_.push_back(std::move(c));
  }
  return {};
}

void Simulation::applyScheduledChanges(double t) {
  const auto& schedule = scenario_.controller_changes;
  if (next_scheduled_ >= schedule.size() || schedule[next_scheduled_].t_s > t) return;
  std::vector<ControllerChange> due;
  while (next_scheduled_ < schedule.size() && schedule[next_scheduled_].t_s <= t)
    due.push_back(schedule[next_scheduled_++]);
  // Checked by checkScenario() in the constructor (the count too), so this cannot be refused.
  applyChanges(due);
}

std::size_t Simulation::fractionalExponentials() const {
  const auto* soe = dynamic_cast<const SoeFractionalMemory*>(controller_->state().memory.get());
  return soe ? soe->exponentials() : 0;
}

bool Simulation::advance() {
  if (fault_ || stopped_ || finished()) return false;
  applyScheduledChanges(timeOf(n_));
  if (!computeRow(false)) return false;
  const double t = sample_.t_s;
  const double dt_s = h_ / static_cast<double>(substeps_);
  const double* lagged_A = device_ ? device_->substepCurrents() : nullptr;  // per substep
  const double tau_ext = sample_.external_torque_Nm;
  if (tau_ext == 0.0) {  // the plant without a push, bit for bit as before tau_ext existed
    state_ = lagged_A
                 ? plant_->integrate(t, state_, lagged_A, dt_s, substeps_, cos_theta_, sin_theta_)
                 : plant_->integrate(t, state_, sample_.current_A, dt_s, substeps_, cos_theta_,
                                     sin_theta_);
  } else {
    state_ = lagged_A ? plant_->integrate(t, state_, lagged_A, tau_ext, dt_s, substeps_, cos_theta_,
                                          sin_theta_)
                      : plant_->integrate(t, state_, sample_.current_A, tau_ext, dt_s, substeps_,
                                          cos_theta_, sin_theta_);
  }
  ++n_;
  const double t_next = timeOf(n_);
  if (!std::isfinite(state_.theta_rad) || std::fabs(state_.theta_rad) > kMaxAbsTheta_rad) {
    fault_ = Fault{t_next, signalSpec(Signal::Angle).column, state_.theta_rad, kMaxAbsTheta_rad};
  } else if (!std::isfinite(state_.omega_rad_s) ||
             std::fabs(state_.omega_rad_s) > kMaxAbsOmega_rad_s) {
    fault_ =
        Fault{t_next, signalSpec(Signal::Velocity).column, state_.omega_rad_s, kMaxAbsOmega_rad_s};
  }
  if (fault_) abortJudges(fault_->t_s, divergenceWords(*fault_));
  return true;  // row n is good even if the state at t_(n+1) is not
}

bool Simulation::emergencyStop() {
  if (n_ == 0 || fault_ || stopped_ || finished()) {
    stopped_ = stopped_ || (n_ == 0 && !fault_);
    return false;
  }
  stop_psi_ = controller_->state().psi_hat;  // in force at the stop row; not adapted after it
  stopped_ = true;
  if (!computeRow(true)) return false;
  ++n_;
  return true;
}

bool Simulation::computeRow(bool drive_off) {
  const double t = timeOf(n_);
  const Reference ref = trajectory_->sample(t);
  Sample& row = sample_;
  const Eigen::VectorXd& psi = controller_->state().psi_hat;
  row.psi.fill(0.0);
  for (Eigen::Index j = 0; j < psi.size(); ++j) row.psi[static_cast<std::size_t>(j)] = psi(j);
  // One sincos for the controller's regressor and the plant's gravity term (advance()).
  cos_theta_ = std::cos(state_.theta_rad);
  sin_theta_ = std::sin(state_.theta_rad);
  // The controller sees the sensor's reading, the plant keeps the truth (docs/model.md §9).
  PlantState measured = state_;
  double cos_measured = cos_theta_;
  const bool sensed = device_ && !device_->sensingIdeal();
  if (sensed) {
    measured = device_->measure(state_);
    cos_measured = cosNear(measured.theta_rad, state_.theta_rad, cos_theta_, sin_theta_);
  }
  const ControlOutput out = controller_->update(t, measured, ref, cos_measured);

  auto fail = [&](const char* signal, double value, double limit = 0.0) {
    fault_ = Fault{t, signal, value, limit};
    abortJudges(t, divergenceWords(*fault_));
    return false;
  };
  if (!std::isfinite(out.command_A))
    return fail(signalSpec(Signal::CurrentCommand).column, out.command_A);
  if (!std::isfinite(out.surface_rad_s))
    return fail(signalSpec(Signal::Surface).column, out.surface_rad_s);
  const Eigen::VectorXd& psi_next = controller_->state().psi_hat;
  for (Eigen::Index j = 0; !drive_off && j < psi_next.size(); ++j) {
    if (!std::isfinite(psi_next(j)) || std::fabs(psi_next(j)) > kMaxAbsPsi) {
      return fail(psiSignal(static_cast<std::size_t>(j)).column, psi_next(j), kMaxAbsPsi);
    }
  }
  // The hand does not let go when the drive stops: the stop row's tau_ext is computed as any
  // other's (docs/model.md §10).
  row.external_torque_Nm = externalTorqueAt(t, ref);
  const double i_max = scenario_.profile.drive.i_max_A;
  const double current = drive_off ? 0.0
                         : device_
                             ? device_->startPeriod(device_->driveReference(out.command_A), i_max)
                             : std::clamp(out.command_A, -i_max, i_max);
  row.t_s = t;
  row.theta_d_rad = ref.angle_rad;
  row.theta_rad = state_.theta_rad;
  row.omega_d_rad_s = ref.velocity_rad_s;
  row.omega_rad_s = state_.omega_rad_s;
  row.error_rad = sensed ? ref.angle_rad - state_.theta_rad : out.error_rad;  // the true error
  row.surface_rad_s = out.surface_rad_s;
  row.current_A = current;
  row.current_cmd_A = drive_off ? 0.0 : out.command_A;
  row.human_torque_Nm = plant_->humanTorque(t, state_);
  row.saturated = !drive_off && std::fabs(out.command_A) > i_max;
  row.stop_contact = plant_->inContactWithStop(state_);
  row.emergency_stop = drive_off;
  row.theta_meas_rad = measured.theta_rad;
  row.omega_meas_rad_s = measured.omega_rad_s;
  metrics_.add(t, row.error_rad, row.surface_rad_s, current, row.saturated, row.stop_contact);
  judge_.add(t, row.theta_rad, row.error_rad, current, row.saturated, row.stop_contact);
  if (plan_) feedParts(row);
  return true;
}

RunMetrics runToEnd(const Scenario& scenario, std::optional<Fault>* fault) {
  if (scenario.run.continuous) throw std::invalid_argument("runToEnd needs a fixed duration");
  Simulation sim(scenario);
  while (sim.advance()) {
  }
  if (fault) *fault = sim.fault();
  return sim.metrics();
}

}  // namespace kjosim
