// Run events drawn on a chart: a thin vertical line per controller change applied during the run
// (the new value in its tooltip, a short label at the top of the plot) and a labelled red line
// at the emergency stop ("STOP"). The lines are QGraphicsItems in the chart's scene, clipped to
// the plot area and repositioned whenever the time axis or the plot area changes; they are not
// series, so they stay out of the legend and cost nothing per frame while the axis is unchanged.
//
// UI thread only.
#pragma once

#include <QColor>
#include <QList>
#include <QRectF>
#include <QString>
#include <vector>

class QGraphicsItem;

namespace kjosim::ui {

class LiveChart;

struct ChartEvent {
  enum class Kind { Change, Stop };
  Kind kind = Kind::Change;
  double t_s = 0.0;
  QString label;    // at the top of the line: "k 1.5", "STOP"
  QString tooltip;  // on hover: "k = 1.5 from t = 4.979 s"
  bool operator==(const ChartEvent& o) const {
    return kind == o.kind && t_s == o.t_s && label == o.label && tooltip == o.tooltip;
  }
};

class ChartEventMarkers {
 public:
  explicit ChartEventMarkers(LiveChart* chart);
  ~ChartEventMarkers();
  ChartEventMarkers(const ChartEventMarkers&) = delete;
  ChartEventMarkers& operator=(const ChartEventMarkers&) = delete;

  void setEvents(const QList<ChartEvent>& events);
  const QList<ChartEvent>& events() const { return events_; }
  /// Puts every line at its time on the current axis (call after the x range changed).
  void reposition();
  /// The line items, in the order of events() (tests: position, tooltip, visibility).
  const std::vector<QGraphicsItem*>& items() const { return items_; }
  /// Each event's label box in chart coordinates, in the order of events(); an empty rect for
  /// a line off the axis or whose label was dropped (it would have overlapped another).
  QList<QRectF> labelRects() const;

 private:
  LiveChart* chart_;
  QList<ChartEvent> events_;
  std::vector<QGraphicsItem*> items_;
};

}  // namespace kjosim::ui
