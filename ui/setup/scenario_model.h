// The scenario the setup panels describe, in one object: the Scenario itself, every problem that
// keeps Start disabled, the inline problems per panel and the Ts bound (Lemma 1). The panels
// write their part in (setProfile, setTrajectory, ...); each write is checked once
// (checkScenario) and, when the scenario is valid, its bound computed once
// (reachingTimeBoundOfChecked); then the views hear problemsChanged() and boundChanged(). A batch
// (beginBatch / endBatch, or Batch) writes several parts with one check at its end. With a
// protocol (the Protocol tab's), scenario() is what a run of it runs: fitRunToProtocol() of what
// the panels wrote (edited()).
//
// Widget-free; UI thread only (it is a QObject living there and is not locked).
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "engine/run/simulator.h"

namespace kjosim::ui {

class ScenarioModel : public QObject {
  Q_OBJECT

 public:
  /// Work done since construction (the tests count it: one edit is one check, one bound).
  struct Counts {
    long long checks = 0;   // checkScenario() runs
    long long bounds = 0;   // reachingTimeBound probes (only for a valid scenario)
    long long updates = 0;  // problemsChanged() emitted
  };
  /// Scenario problems shown inline by the panels, their prefix removed ("patient.x: ...").
  struct InlineProblems {
    FieldProblems profile;     // the engine's "profile." problems, paths relative to the profile
    FieldProblems controller;  // "controller."
    FieldProblems run;         // "run."
    FieldProblems trajectory;  // "trajectory"
    FieldProblems protocol;    // "protocol"
  };

  explicit ScenarioModel(QObject* parent = nullptr);

  /// What Start runs: edited(), fitted to its protocol when it has one.
  const Scenario& scenario() const { return scenario_; }
  /// What the panels wrote (the run length of the run controls, the Exercise tab's exercise).
  const Scenario& edited() const { return edited_; }
  /// Everything that keeps Start disabled, one line each ("profile.patient.height_m: ...").
  const QStringList& problems() const { return problems_; }
  bool valid() const { return problems_.isEmpty(); }
  const InlineProblems& inlineProblems() const { return inline_; }
  /// The bound of the valid scenario, or "n/a" with the reason.
  const ReachingTimeBound& bound() const { return bound_; }
  const Counts& counts() const { return counts_; }

  // --- what the panels write (each with the form's own problems, as the panel lists them) ---
  /// `field_problems` without prefix ("patient.body_mass_kg: ...").
  void setProfile(const Profile& profile, const QStringList& field_problems);
  /// `field_problems` without prefix ("amplitude_deg: ...", "waypoints row 2: ...").
  void setTrajectory(const TrajectorySpec& spec, const QStringList& field_problems);
  /// The controller panel's gains and run settings; `field_problems` with their prefix
  /// ("controller.rho: ...", "run.dt_s: ...").
  void setController(const ControllerParams& params, const RunSettings& run,
                     const QStringList& field_problems);
  /// The run controls: the length of the run.
  void setRunLength(double duration_s, bool continuous);
  /// The controller changes of a loaded session (replayed with every Start).
  void setSchedule(const std::vector<ControllerChange>& changes);
  /// The protocol run instead of the exercise (nullopt: the exercise).
  void setProtocol(const std::optional<ProtocolSpec>& protocol);

  /// Writes between beginBatch() and endBatch() are checked once, at the outermost endBatch().
  void beginBatch();
  void endBatch();
  class Batch {
   public:
    explicit Batch(ScenarioModel* m) : m_(m) { m_->beginBatch(); }
    ~Batch() { m_->endBatch(); }
    Batch(const Batch&) = delete;
    Batch& operator=(const Batch&) = delete;

   private:
    ScenarioModel* m_;
  };

 signals:
  /// The scenario changed (any part); its problems and bound are already up to date.
  void scenarioChanged();
  /// problems() and inlineProblems() were recomputed.
  void problemsChanged();
  void boundChanged();

 private:
  void changed();
  void recompute();

  Scenario edited_;    // the panels' parts
  Scenario scenario_;  // edited_, fitted to its protocol (recompute())
  QStringList profile_field_problems_;
  QStringList trajectory_field_problems_;
  QStringList controller_field_problems_;
  QStringList problems_;
  InlineProblems inline_;
  ReachingTimeBound bound_;
  Counts counts_;
  int batch_depth_ = 0;
  bool dirty_ = false;
  bool recomputing_ = false;  // a view writing back while it is told: checked right after
};

}  // namespace kjosim::ui
