// Preview of the desired knee angle θd for the trajectory designer: the 0–120° band, a mark at
// each limit violation, and waypoint handles the user drags (the panel moves the waypoint).
//
// UI thread only.
#pragma once

#include <QChartView>
#include <QList>
#include <QPointF>

#include "kjosim/trajectory.h"

class QAreaSeries;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace kjosim::ui {

/// θd preview with the allowed band, violation marks and draggable waypoint handles.
class TrajectoryPreview : public QChartView {
  Q_OBJECT

 public:
  explicit TrajectoryPreview(QWidget* parent = nullptr);
  /// Redraws θd of `trajectory` over [0, window_s]; marks at the violation times.
  void showTrajectory(const Trajectory* trajectory, double window_s, const QList<QPointF>& marks);
  /// Waypoint handles (t_s, angle_deg); empty hides them.
  void setHandles(const QList<QPointF>& handles);
  int markCount() const;
  QPointF handlePosition(int index) const;  // widget coordinates, for tests
  QPointF valueToWidget(const QPointF& value) const;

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
  int dragging_ = -1;
};

}  // namespace kjosim::ui
