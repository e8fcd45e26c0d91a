// The fixed-step closed loop (docs/model.md §2.2): at every control period h the controller reads
// the state, computes a current command, the drive clips it to +-i_max, and the plant is integrated
// over the period by RK4 with the current held (zero-order hold), and so is the period's external
// torque (docs/model.md §10: the scenario's schedule plus the live inputs, recorded).
//
// A Scenario (profile -> trajectory -> controller -> run settings) is wired into a Simulation in
// one place, Simulation's constructor. A Simulation is owned and stepped by one thread; it does
// no I/O. Same scenario, same bits: there is no time, randomness or threading inside.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/control/controller.h"
#include "engine/control/controller_changes.h"
#include "engine/model/approach.h"
#include "engine/model/device.h"
#include "engine/model/external_torque.h"
#include "engine/model/human_torque.h"
#include "engine/model/plant.h"
#include "engine/model/profile.h"
#include "engine/model/protocol.h"
#include "engine/model/trajectory.h"
#include "engine/model/verdict.h"
#include "engine/run/metrics.h"
#include "engine/schema/schema.h"

namespace kjosim {

inline constexpr std::array<std::string_view, 2> kFractionalMethodNames = {"fast", "reference"};

struct RunSettings {
  double duration_s = 20.0;
  bool continuous = false;    // run until stopped (GUI); duration then only sizes buffers
  double dt_s = 1e-3;         // control period h
  long long substeps = 10;    // RK4 substeps per period
  double theta0_deg = 0.0;    // start = paper only
  double omega0_deg_s = 0.0;  // start = paper only
  // paper: theta(0) = theta0_deg and the exercise from t = 0 (the paper's scenario); approach:
  // theta(0) = the profile's patient.rest_angle_deg at rest, approach_s of minimum-jerk approach
  // to the exercise's first point, then the exercise shifted by approach_s (approach.h). The run
  // lasts duration_s in all (the approach included); its time axis starts at the approach.
  StartMode start = StartMode::Paper;
  double approach_s = 3.0;
  FractionalMethod fractional = FractionalMethod::Fast;
  double soe_tolerance = 1e-10;
  double reach_tolerance = 1e-3;  // |s| threshold of the measured reaching time
  double reach_hold_s = 0.5;      // |s| must stay below it this long
};

void visitFields(FieldVisitor& v, RunSettings& run);

/// When the exercise starts in run time: approach_s with start = approach, else 0 s. The
/// verdict's start-up then ends there (docs/model.md §9.2).
double exerciseStart_s(const RunSettings& run);

struct Scenario {
  Profile profile;
  TrajectorySpec trajectory;
  ControllerParams controller;
  RunSettings run;
  /// Changes applied during the run, in time order (see controller_changes.h); empty: none.
  std::vector<ControllerChange> controller_changes;
  /// The external torque's schedule (external_torque.h: zero-order hold, times strictly
  /// increasing); empty: none. (The initializer lets a brace-initialised Scenario that names
  /// the fields before it leave this one empty without a warning.)
  std::vector<ExternalTorqueRow> external_torque = {};
  /// A therapy protocol (protocol.h): when set, the run follows its expanded reference instead
  /// of `trajectory` (which then holds the first block's exercise, for what shows one), from the
  /// exercise start on, and run.duration_s is the approach plus the plan (fitRunToProtocol).
  std::optional<ProtocolSpec> protocol = {};
};

/// With a protocol: run.duration_s set to exerciseStart_s + the plan's duration, continuous off,
/// `trajectory` to the first block's exercise. Nothing without one, or when it cannot expand
/// (checkScenario then says why).
void fitRunToProtocol(Scenario& scenario);

/// The plan of the scenario's protocol, or null without one (or when it cannot expand).
std::shared_ptr<const ProtocolPlan> protocolPlanOf(const Scenario& scenario);

/// The templates (Phrase ids) of the abort reasons a Simulation tells its verdict (a divergence)
/// and of Fault::message().
const std::vector<std::string_view>& abortTemplates();
/// The templates the Ts bound's note is filled from (ReachingTimeBound::note), the laws' own
/// notes among them (ReachingBoundUse::note).
const std::vector<std::string_view>& boundTemplates();

/// Cross-checks of a scenario: trajectory limits for this profile over the run, parameter
/// combinations. One FieldProblem per broken rule, paths from the scenario's root
/// ("profile.patient.body_mass_kg", "run.duration_s", "controller_changes[1]",
/// "external_torque[0]", "trajectory").
/// Empty when the scenario may run.
FieldProblems checkScenario(const Scenario& scenario);

/// The reference the controller follows over a run, in run time (a protocol's plan instead of the
/// exercise when the scenario has one): the exercise itself with
/// start = paper; with start = approach the minimum-jerk approach from from_rad (the angle
/// measured at t = 0) followed by the exercise shifted by approach_s. Throws
/// std::invalid_argument (the rule broken) for an invalid trajectory spec.
std::unique_ptr<Trajectory> makeRunTrajectory(const Scenario& scenario, double from_rad);

/// The Lemma 1 bound (paper Eq. 37) on the reaching time, evaluated from the surface the
/// controller actually drives: for FFOASMC s(h) after the first control step, because
/// I^(1-beta)[g] rises like t^(1-beta) and has nearly reached its full weight k g(0) within that
/// step (s(0) = e'(0) would understate it); for ITSMC and ISMC s(0), which has no such jump.
/// Not applicable (bound_s absent) when that surface value is already within the reaching
/// tolerance: the run starts on the surface, Lemma 1 then promises only "reached at once",
/// which says nothing about staying there (see the measured reaching time).
struct ReachingTimeBound {
  std::optional<double> bound_s;  // time of the run by which |s| reaches 0, s (= t_start + Ts)
  double s_start = 0.0;           // the surface value it is evaluated from, rad/s
  double t_start_s = 0.0;         // the time of that value, s
  std::string note;               // plain words: what it is evaluated from, or why n/a
};

/// The bound for a scenario (validates it first: an invalid scenario gives "n/a" with its first
/// problem). Runs the first control step(s) of the scenario; cheap (no full-length buffers).
ReachingTimeBound reachingTimeBound(const Scenario& scenario);
/// The same bound for a scenario the caller has just checked (checkScenario() returned no
/// problems), without a second check: the GUI's scenario model checks once per edit and then
/// asks for the bound here. Calling it with an invalid scenario is undefined.
ReachingTimeBound reachingTimeBoundOfChecked(const Scenario& scenario);

/// One control step's values. What each is called, its unit, and whether it is a CSV column or a
/// chart channel is its row in kSignals (engine/run/signals.h), which reads it from here.
struct Sample {
  double t_s;
  double theta_d_rad;
  double theta_rad;
  double omega_d_rad_s;
  double omega_rad_s;
  double error_rad;
  double surface_rad_s;
  double current_A;           // delivered at t (after delay, current lag and saturation)
  double current_cmd_A;       // commanded f
  std::array<double, 5> psi;  // psi_hat used at t (psi[4] only with the extended regressor)
  double human_torque_Nm;
  bool saturated;
  bool stop_contact;
  bool emergency_stop;  // the row of Simulation::emergencyStop(): drive disabled, 0 A
  // What the controller read at t (docs/model.md §9); equal to theta_rad, omega_rad_s when the
  // profile's sensing is ideal. error_rad above is always the true error theta_d - theta.
  double theta_meas_rad;
  double omega_meas_rad_s;
  // tau_ext of row n (docs/model.md §10): the schedule's row in force plus the live inputs at
  // t_n, clipped to +-kMaxExternalTorque_Nm, held over the control period from t_n.
  double external_torque_Nm;
};

/// Why a run stopped early.
struct Fault {
  double t_s;
  std::string signal;  // the signal's CSV column (signals.h), e.g. "theta_rad", "current_cmd_A"
  double value;
  double limit;  // divergence limit on |value| (unused when value is not finite)
  std::string message() const;
};

class Simulation {
 public:
  /// Throws std::invalid_argument if checkScenario() reports problems.
  explicit Simulation(const Scenario& scenario);

  /// Computes row n at t_n = n h and integrates the plant to t_(n+1). Returns false (and
  /// leaves the last good row in sample()) when the run faults; see fault().
  bool advance();
  const Sample& sample() const { return sample_; }
  const std::optional<Fault>& fault() const { return fault_; }
  /// The metrics so far, with the verdict so far (final once the run has finished or faulted).
  RunMetrics metrics() const;

  /// Number of rows a fixed-duration run produces (t = 0, h, ..., duration).
  long long plannedSteps() const { return planned_steps_; }
  long long stepsDone() const { return n_; }
  double time_s() const { return timeOf(n_); }
  bool finished() const { return !scenario_.run.continuous && n_ >= planned_steps_; }

  /// Emergency stop: the run ends at the next control instant t = time_s(). The row there is
  /// computed like any other (the plant state reached under the last command, the reference,
  /// error and surface at t), except that the drive is disabled: current_A = current_cmd_A = 0,
  /// saturated = false, emergency_stop = true. It goes into sample() and the metrics; the plant
  /// is not integrated further and advance() returns false from then on. So the stop row's time
  /// is strictly after the last row's (one control period). Returns false, adding no row, when
  /// no step was computed yet (nothing was ever commanded), or the run already faulted, finished
  /// or stopped.
  bool emergencyStop();
  bool emergencyStopped() const { return stopped_; }

  /// Changes the controller's gains between steps. Only numbers that need no new state may
  /// change (rho k alpha Mbar lambda eta mu gamma chi_n phi, switching function); a change of
  /// type, beta, regressor or psi0 is refused: returns the reason, or "" when applied.
  std::string applyControllerParams(const ControllerParams& params);
  /// Applies live changes (their t_s is ignored) from the next row on, all or none: returns ""
  /// or the reason of the first refused one. Applied changes are recorded at time_s(). Refused
  /// when the run would then hold more than kMaxControllerChanges (applied, scheduled and these).
  std::string applyControllerChanges(const std::vector<ControllerChange>& changes);
  /// Every change applied so far (scheduled and live), with the time of the first row that used
  /// it. A session with these as `controller_changes` reproduces this run.
  const std::vector<ControllerChange>& appliedChanges() const { return applied_changes_; }

  /// Live external torque (docs/model.md §10), called between steps by the thread that steps the
  /// run: each acts from the next row on, its torque computed at every row from the state there,
  /// and added to the scheduled one. The drag: the pointer in the sagittal frame of
  /// leg_geometry.h, nullopt (or a point that is not finite) releases it.
  void setDragPointer(std::optional<SagittalPoint> pointer_m);
  /// A spasm of the profile's shape (spasmPulseTorque_Nm) starting at the next row; presses
  /// while others are still running add up (at most kMaxLiveSpasms at once; more are ignored).
  void startSpasm(bool flexor);
  /// Patient resists / helps with |size_Nm| while held; Effort::None lets go.
  void setEffort(Effort effort, double size_Nm);
  /// The drag's spring (defaults otherwise); one with a value that is not finite or < 0 is
  /// ignored.
  void setDragSpring(const DragSpring& spring);
  /// The tau_ext each row used, as rows {t_n, tau}: a row only when the value changes from the
  /// row before (a first row only when the first value is not 0; a release records its 0). A
  /// scenario with these as `external_torque` and no live input reproduces this run bit for bit.
  const std::vector<ExternalTorqueRow>& appliedExternalTorque() const { return applied_torque_; }
  /// True once the live inputs were released because the record would pass
  /// kMaxExternalTorqueRows (with room kept for the schedule's rows still to come and the
  /// release's row): the live setters are ignored from then on; the schedule still applies.
  bool externalTorqueRecordFull() const { return live_refused_; }

  /// A protocol run (Scenario::protocol): skips what the therapist asked to (skipAhead), from
  /// the next row on; the run then ends earlier (plannedSteps() shrinks). Returns "" when
  /// applied, else why not ("not a protocol run", "during the approach", "no rest to skip here",
  /// "the session has ended"). The per-block metrics follow the new plan.
  std::string skipProtocol(ProtocolSkip what);
  /// The plan in force (changed by skips), or null without a protocol.
  std::shared_ptr<const ProtocolPlan> protocolPlan() const { return plan_; }
  struct AppliedSkip {
    double t_s;  // run time of the first row of the new plan
    ProtocolSkip what;
  };
  const std::vector<AppliedSkip>& appliedSkips() const { return applied_skips_; }
  static constexpr std::size_t kMaxLiveSpasms = 8;

  const Scenario& scenario() const { return scenario_; }
  const PlantParameters& plant() const { return derived_; }
  std::size_t regressorSize() const { return controller_->regressorSize(); }
  std::optional<double> tsBound_s() const { return bound_.bound_s; }
  const ReachingTimeBound& reachingBound() const { return bound_; }
  std::size_t fractionalExponentials() const;

 private:
  /// t_n = n h, computed as n / rate when 1/h is a whole number so that t prints exactly.
  double timeOf(long long n) const;
  /// Computes row n into sample_ (the controller runs); with drive_off the current is 0 A.
  /// Returns false and sets fault_ when the row cannot be computed.
  bool computeRow(bool drive_off);
  void applyScheduledChanges(double t_s);
  /// Row n's tau_ext at t_s (the schedule's row in force plus the live inputs at the state and
  /// reference there, clipped), recorded in applied_torque_ when it changes.
  double externalTorqueAt(double t_s, const Reference& ref);
  bool liveInputActive() const {
    return drag_pointer_.has_value() || !spasm_starts_.empty() || effort_ != Effort::None;
  }
  /// applyControllerChanges() without the cap (the scheduled ones, counted at the start).
  std::string applyChanges(const std::vector<ControllerChange>& changes);
  /// The knee angle the device measures at t = 0, which the approach starts from: the one place
  /// the start-up reads the angle (the encoder's count when sensing is on, without noise).
  double measuredStartAngle_rad() const;
  Scenario scenario_;
  PlantParameters derived_;
  std::unique_ptr<HumanTorque> human_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Trajectory> trajectory_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Device> device_;  // null when sensing and drive are ideal (docs/model.md §9)
  PlantState state_;
  double h_;
  double rate_Hz_;  // 1/h if it is a whole number, else 0
  long long substeps_;
  long long n_ = 0;
  long long planned_steps_;
  ReachingTimeBound bound_;
  Sample sample_{};
  std::optional<Fault> fault_;
  MetricsAccumulator metrics_;
  std::size_t next_scheduled_ = 0;  // index into scenario_.controller_changes
  std::vector<ControllerChange> applied_changes_;
  bool stopped_ = false;
  // External torque (docs/model.md §10).
  std::size_t next_torque_row_ = 0;  // index into scenario_.external_torque
  double scheduled_torque_Nm_ = 0.0;
  std::vector<ExternalTorqueRow> applied_torque_;
  double recorded_torque_Nm_ = 0.0;  // the value of the last row of applied_torque_, or 0
  LegGeometry leg_;
  DragSpring drag_spring_;
  std::optional<SagittalPoint> drag_pointer_;
  struct LiveSpasm {
    double start_s;
    bool flexor;
  };
  std::vector<LiveSpasm> spasm_starts_;
  Effort effort_ = Effort::None;
  double effort_size_Nm_ = 0.0;
  double effort_direction_ = 1.0;  // effortTorque_Nm's held sign
  bool live_refused_ = false;
  double cos_theta_ = 1.0, sin_theta_ = 0.0;  // of the state at the last computed row
  Eigen::VectorXd stop_psi_;  // psi_hat in force at the stop row (the controller is off after it)

  VerdictJudge judge_;

  // Protocol runs (simulator_protocol.cpp): the plan, and the metrics and judge of the block and
  // the set in progress; finished parts are kept as BlockMetrics.
  std::shared_ptr<const ProtocolPlan> plan_;
  std::vector<AppliedSkip> applied_skips_;
  struct PartRun {
    MetricsAccumulator metrics;
    VerdictJudge judge;
    double t_begin_s, t_end_s;  // run time
  };
  std::optional<PartRun> block_run_, set_run_;  // the block and the set in progress
  int block_ = -1, set_ = -1;                   // their indices in the plan (-1: none yet)
  int last_block_ = -1;              // the last block with rows to come (holds the run's end)
  std::vector<BlockMetrics> parts_;  // one per block of the plan: windows, finished parts' metrics
  double protocol_start_s_ = 0.0;    // run time of protocol time 0
  double start_angle_rad_ = 0.0;     // the angle the run's approach starts from
  void startProtocol();
  void copyPartWindows();
  PartRun newPart(const PartMetrics& window) const;
  RunMetrics partMetrics(const PartRun& part, const Eigen::VectorXd& psi, bool ended) const;
  /// The estimate a row used (its psi columns).
  Eigen::VectorXd rowPsi(const Sample& row) const;
  /// The estimate in force now (the stop row's after an emergency stop).
  const Eigen::VectorXd& psiInForce() const;
  void feedParts(const Sample& row);
  /// An abort (divergence) told to the run's judge and to the parts in progress.
  void abortJudges(double t_s, const Phrase& what);
  void closeSet(const Eigen::VectorXd& psi);
  void closeParts(const Eigen::VectorXd& psi);
  void fillProtocolMetrics(RunMetrics& m) const;

  struct ProbeTag {};  // without a bound of its own (the probe of the first steps)
  Simulation(const Scenario& scenario, ProbeTag);  // `scenario` already checked
  /// `scenario`, or std::invalid_argument with every problem of checkScenario().
  static const Scenario& throwIfInvalid(const Scenario& scenario);
  /// The bound of a scenario that checkScenario() accepted.
  static ReachingTimeBound boundFromFirstSteps(const Scenario& scenario);
  friend ReachingTimeBound reachingTimeBound(const Scenario& scenario);
  friend ReachingTimeBound reachingTimeBoundOfChecked(const Scenario& scenario);
};

/// Runs a scenario to its end without recording (tests, benchmarks).
RunMetrics runToEnd(const Scenario& scenario, std::optional<Fault>* fault = nullptr);

}  // namespace kjosim
