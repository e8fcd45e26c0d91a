// The setup panels as views of the ScenarioModel: when a panel changes, only that panel is read
// and written into the model; when the model's problems or bound change, the panels show them
// inline (and the exercise preview checks against the profile's limits and the run length).
// show() puts a whole scenario (a session, a recovered setup) into the panels with one check.
//
// UI thread only.
#pragma once

#include <QObject>
#include <QString>

#include "engine/run/simulator.h"

class QCheckBox;
class QDoubleSpinBox;

namespace kjosim::ui {

class ControllerPanel;
class ProfilePanel;
class ScenarioModel;
class TrajectoryPanel;

class ScenarioViews : public QObject {
  Q_OBJECT

 public:
  struct Panels {
    ProfilePanel* profile = nullptr;
    TrajectoryPanel* trajectory = nullptr;
    ControllerPanel* controller = nullptr;
    QDoubleSpinBox* duration = nullptr;  // the run controls' length of a fixed run
    QCheckBox* continuous = nullptr;
  };
  ScenarioViews(ScenarioModel* model, const Panels& panels, QObject* parent = nullptr);

  /// Reads every panel into the model (one check): at start-up and after undo / redo.
  void pullAll();
  /// Shows `scenario` in the panels (the profile with `origin` as where it came from); `step`
  /// names the user's action for Edit > Undo ("Open worst case").
  void show(const Scenario& scenario, const QString& origin, const QString& step = {});

 signals:
  /// Before show() writes the panels (edits typed before are their own step) and after it.
  void aboutToShow();
  void shown(const QString& step);

 private:
  void pullProfile();
  void pullTrajectory();
  void pullController();
  void pullRunLength();
  void showProblems();

  ScenarioModel* model_;
  Panels p_;
};

}  // namespace kjosim::ui
