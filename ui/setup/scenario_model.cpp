#include "ui/setup/scenario_model.h"

#include <algorithm>

namespace kjosim::ui {

namespace {

/// The forms' problems, then the engine's, except those of a section (profile, controller, run,
/// trajectory) that already has a form problem: a field that does not parse makes the engine
/// check its last good value, which would only confuse.
QStringList merged(const QStringList& field_problems, const FieldProblems& engine_problems) {
  QStringList all = field_problems;
  for (const FieldProblem& problem : engine_problems) {
    const QString p = QString::fromStdString(problem.str());
    const QString section = QString::fromStdString(problem.section());
    const bool section_has_field_problem =
        std::any_of(field_problems.begin(), field_problems.end(),
                    [&](const QString& f) { return f.startsWith(section + "."); });
    if (!all.contains(p) && !section_has_field_problem) all << p;
  }
  return all;
}

/// The engine's problems by the panel that shows them, each relative to its panel's object.
ScenarioModel::InlineProblems splitByPanel(const FieldProblems& engine_problems) {
  return {problemsUnder(engine_problems, "profile"), problemsUnder(engine_problems, "controller"),
          problemsUnder(engine_problems, "run"), problemsUnder(engine_problems, "trajectory"),
          problemsUnder(engine_problems, "protocol")};
}

}  // namespace

ScenarioModel::ScenarioModel(QObject* parent) : QObject(parent) {
  bound_.note = "n/a: shown once the scenario is valid";
}

void ScenarioModel::setProfile(const Profile& profile, const QStringList& field_problems) {
  edited_.profile = profile;
  profile_field_problems_.clear();
  for (const QString& p : field_problems) profile_field_problems_ << "profile." + p;
  changed();
}

void ScenarioModel::setTrajectory(const TrajectorySpec& spec, const QStringList& field_problems) {
  edited_.trajectory = spec;
  trajectory_field_problems_.clear();
  for (const QString& p : field_problems) trajectory_field_problems_ << "trajectory." + p;
  changed();
}

void ScenarioModel::setController(const ControllerParams& params, const RunSettings& run,
                                  const QStringList& field_problems) {
  edited_.controller = params;
  const double duration_s = edited_.run.duration_s;  // the run controls' own
  const bool continuous = edited_.run.continuous;
  edited_.run = run;
  edited_.run.duration_s = duration_s;
  edited_.run.continuous = continuous;
  controller_field_problems_ = field_problems;
  changed();
}

void ScenarioModel::setRunLength(double duration_s, bool continuous) {
  edited_.run.duration_s = duration_s;
  edited_.run.continuous = continuous;
  changed();
}

void ScenarioModel::setSchedule(const std::vector<ControllerChange>& changes) {
  edited_.controller_changes = changes;
  changed();
}

void ScenarioModel::setProtocol(const std::optional<ProtocolSpec>& protocol) {
  edited_.protocol = protocol;
  changed();
}

void ScenarioModel::beginBatch() {
  ++batch_depth_;
}

void ScenarioModel::endBatch() {
  if (--batch_depth_ == 0 && dirty_) recompute();
}

void ScenarioModel::changed() {
  dirty_ = true;
  if (batch_depth_ == 0 && !recomputing_) recompute();
}

void ScenarioModel::recompute() {
  dirty_ = false;
  // Forms in panel order: profile, trajectory, controller / run (what the banner lists first).
  QStringList field_problems = profile_field_problems_;
  field_problems << trajectory_field_problems_ << controller_field_problems_;
  ++counts_.checks;
  scenario_ = edited_;
  fitRunToProtocol(scenario_);  // nothing without a protocol
  const FieldProblems engine_problems = checkScenario(scenario_);
  problems_ = merged(field_problems, engine_problems);
  inline_ = splitByPanel(engine_problems);
  if (problems_.isEmpty()) {
    ++counts_.bounds;
    bound_ = reachingTimeBoundOfChecked(scenario_);  // runs the first control steps
  } else {
    bound_ = {{}, 0.0, 0.0, "n/a: shown once the scenario is valid"};
  }
  ++counts_.updates;
  recomputing_ = true;
  emit problemsChanged();
  emit boundChanged();
  emit scenarioChanged();
  recomputing_ = false;
  if (dirty_) recompute();
}

}  // namespace kjosim::ui
