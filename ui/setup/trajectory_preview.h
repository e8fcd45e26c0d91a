// Preview of the desired knee angle θd for the trajectory designer: the 0–120° band, a mark at
// each limit violation, and waypoint handles the user drags (the panel moves the waypoint).
// Its time axis is the run's: with a start-up approach the exercise begins at the approach's end
// (shaded "approach"); handles and marks are given and reported in exercise time. A drag snaps
// to the lines through its start, so a waypoint dragged straight up keeps its time.
//
// UI thread only.
#pragma once

#include <QChartView>
#include <QList>
#include <QPointF>
#include <optional>

#include "engine/model/trajectory.h"

class QAreaSeries;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace kjosim::ui {

/// The look of a θd preview (this one's, the protocol's): no animation, a bold title, small axis
/// fonts, t [s] under it and θd [°] over -10..130° with a tick every 30°, both added to `chart`.
struct PreviewAxes {
  QValueAxis* x;
  QValueAxis* y;
};
PreviewAxes stylePreviewChart(QChart* chart, const QFont& font, const QString& title);

/// θd preview with the allowed band, violation marks and draggable waypoint handles.
class TrajectoryPreview : public QChartView {
  Q_OBJECT

 public:
  explicit TrajectoryPreview(QWidget* parent = nullptr);
  /// Redraws θd of `trajectory` (the run's reference, run time) over [0, window_s]; marks at the
  /// violation times (exercise time).
  void showTrajectory(const Trajectory* trajectory, double window_s, const QList<QPointF>& marks);
  /// The exercise starts at `approach_s` of the run (shaded), or at 0 (nullopt: a paper start).
  /// Call before showTrajectory().
  void setApproach(std::optional<double> approach_s);
  double exerciseStart_s() const { return shift_s_; }
  /// Waypoint handles (t_s, angle_deg); empty hides them.
  void setHandles(const QList<QPointF>& handles);
  int markCount() const;
  QPointF handlePosition(int index) const;            // widget coordinates, for tests
  QPointF valueToWidget(const QPointF& value) const;  // (t_s, angle_deg) in exercise time

 signals:
  /// A handle was dragged to (t_s, angle_deg).
  void handleMoved(int index, double t_s, double angle_deg);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  QPointF widgetToValue(const QPointF& pos) const;
  QLineSeries* theta_ = nullptr;
  QLineSeries* band_low_ = nullptr;
  QLineSeries* band_high_ = nullptr;
  QAreaSeries* band_ = nullptr;
  QScatterSeries* marks_ = nullptr;
  QScatterSeries* handles_ = nullptr;
  QValueAxis* x_axis_ = nullptr;
  QValueAxis* y_axis_ = nullptr;
  QLineSeries* approach_low_ = nullptr;
  QLineSeries* approach_high_ = nullptr;
  QAreaSeries* approach_ = nullptr;
  double shift_s_ = 0.0;  // exercise time 0 in run time
  int dragging_ = -1;
  QPointF press_pos_;    // where the drag started (widget)
  QPointF press_value_;  // the handle's (t_s, angle_deg) then, exercise time
};

}  // namespace kjosim::ui
