// Trajectory designer (docs/model.md §4): the type and its parameters (generated form), waypoints
// in a table and as draggable points on the preview, and a preview of θd over the run with the
// 0–120° band and a mark wherever a range, velocity or acceleration limit of the current profile
// is broken, with the message. Load/save JSON, import CSV, bundled examples.
//
// UI thread only.
#pragma once

#include <QChartView>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <optional>

#include "engine/io/io.h"
#include "engine/model/profile.h"
#include "engine/model/trajectory.h"
#include "ui/setup/trajectory_preview.h"

class QAreaSeries;
class QLabel;
class QLineSeries;
class QPushButton;
class QScatterSeries;
class QScrollArea;
class QTableWidget;
class QToolButton;
class QValueAxis;

namespace kjosim::ui {

class ChartLegend;
class FieldForm;

class TrajectoryPanel : public QWidget {
  Q_OBJECT

 public:
  TrajectoryPanel(const ProfileDirs& dirs, QWidget* parent = nullptr);

  TrajectorySpec spec() const;
  /// Field and table problems ("amplitude_deg: must be ...", "waypoints row 2: ...").
  QStringList problems() const;
  void setSpec(const TrajectorySpec& spec);
  /// Shows `spec` as an edit (undo/redo): the reset values stay those of the loaded exercise.
  void restoreSpec(const TrajectorySpec& spec);
  /// The limits and run length the preview checks against (profile limits, run duration).
  void setCheckContext(const MotionLimits& limits, double duration_s, bool continuous);
  /// How the run starts (the preview draws the run's time axis): the approach's duration with
  /// start = approach (nullopt: a paper start) and the rest angle it starts from.
  void setRunStart(std::optional<double> approach_s, double rest_angle_deg);
  /// Scenario problems about the trajectory, shown in the message box.
  /// The scenario-level problems of the exercise (checkScenario's "trajectory" ones, see
  /// problemsUnder), listed under the preview.
  void setExternalProblems(const FieldProblems& problems);
  void setEditable(bool editable);

  /// Limit violations found by the last preview ("angle 125.0 deg is above ... at t = ...").
  QStringList violationMessages() const { return violation_messages_; }
  TrajectoryPreview* preview() const { return preview_; }
  QTableWidget* waypointTable() const { return table_; }
  FieldForm* form() const { return form_; }

  /// File actions; "" or the problem.
  QString loadFile(const QString& path);
  QString saveFile(const QString& path);

 signals:
  void changed();
  /// An exercise file was opened or imported (for the recent files).
  void fileLoaded(const QString& path);
  void message(const QString& text);

 private:
  void onEdited();
  void onTableEdited();
  void onHandleMoved(int index, double t_s, double angle_deg);
  void rebuildTable(const std::vector<std::vector<double>>& waypoints);
  std::vector<std::vector<double>> tableWaypoints(QStringList* problems) const;
  void updateTypeRows();
  void updatePreview();

  ProfileDirs dirs_;
  FieldForm* form_ = nullptr;
  QWidget* waypoint_box_ = nullptr;
  QScrollArea* form_scroll_ = nullptr;  // the form and the waypoint table, over the preview
  QTableWidget* table_ = nullptr;
  QPushButton* add_row_ = nullptr;
  QPushButton* remove_row_ = nullptr;
  QLabel* csv_info_ = nullptr;
  QLabel* messages_ = nullptr;
  TrajectoryPreview* preview_ = nullptr;
  ChartLegend* preview_legend_ = nullptr;
  QToolButton* examples_ = nullptr;
  QPushButton* open_ = nullptr;
  QPushButton* save_ = nullptr;
  QPushButton* import_ = nullptr;
  TrajectorySpec base_;  // fields the form does not show (name, CSV samples)
  MotionLimits limits_;
  double duration_s_ = 20.0;
  bool continuous_ = false;
  std::optional<double> approach_s_;
  double rest_angle_deg_ = 90.0;
  QStringList external_problems_;
  QStringList violation_messages_;
  bool filling_table_ = false;
};

}  // namespace kjosim::ui
