// The GUI's default start angle θ(0) (issue 8 item 8). The engine starts every run at
// θ(0) = 0° unless told otherwise, so an exercise that starts at 90° (the seated ones) opened
// with a 90° error and a current spike at the limit. Rule: whenever the exercise changes, θ(0)
// follows the exercise's first angle θd(0) -- except for the paper's sinusoid (θ(0) = 0°, the
// paper's initial condition, so the default scenario stays the paper's) and except once the
// user (or a loaded session) has put another value into the θ(0) field.
//
// The run's start (docs/model.md §9.2) follows the exercise the same way: `approach` (the
// device moves the knee from the patient's rest angle to the exercise's first point, as a real
// orthosis does) for every exercise other than the paper's sinusoid, the bundled ones included;
// `paper` for the paper's sinusoid, so the default scenario stays the paper's. The change is an
// edit of the run form (one more step on the undo stack), and a start the user (or a loaded
// session) chose is never overwritten.
//
// UI thread only; a child of the trajectory panel.
#pragma once

#include <QObject>
#include <QString>
#include <optional>

#include "engine/model/approach.h"
#include "engine/model/trajectory.h"

namespace kjosim::ui {

class FieldForm;
class TrajectoryPanel;

class StartAngleDefault : public QObject {
  Q_OBJECT

 public:
  StartAngleDefault(TrajectoryPanel* trajectory, FieldForm* run_form);
  /// θ(0) in degrees this rule wants for `spec` (0 for the paper sinusoid); nullopt when the
  /// exercise is invalid.
  static std::optional<double> defaultTheta0_deg(const TrajectorySpec& spec);
  /// Whether the θ(0) field holds a value the rule did not put there.
  bool userSet() const;
  /// The start this rule wants for `spec`: paper for the paper's sinusoid, else approach.
  static StartMode defaultStart(const TrajectorySpec& spec);
  /// Whether the start field holds a value the rule did not put there.
  bool userSetStart() const;

 private:
  void follow();
  TrajectoryPanel* trajectory_;
  FieldForm* run_form_;
  QString last_auto_;        // the θ(0) text this rule last wrote (initially the form's)
  QString last_auto_start_;  // the start token this rule last wrote (initially the form's)
  bool user_start_ = false;  // the user picked a start in its combo box
};

}  // namespace kjosim::ui
