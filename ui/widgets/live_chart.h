// One chart of the run (QChartView): fixed axes set by the owner, no animations. Data lines are
// "traces": each gets its decimated points once per frame (setTracePoints, the replace() of this
// chart) and is painted by one light QGraphicsItem with drawPolyline. Not QLineSeries: Qt Charts
// 6.4 strokes a hit-test outline of the whole line on every replace (about 1 us per point, most
// of a core for five live charts); an empty QLineSeries per trace still provides its legend entry.
// Reference lines and markers (two points each) are ordinary QLineSeries.
// Mouse: left-drag zooms time, right-drag pans, the wheel zooms, double-click returns to the
// automatic view; right-click offers "Save as PNG". The chart only *requests* view changes
// (signals) so the owner can keep all charts on one time axis.
//
// UI thread only.
#pragma once

#include <QCategoryAxis>
#include <QChartView>
#include <QColor>
#include <QLineSeries>
#include <QValueAxis>
#include <optional>

class QRubberBand;
class QGraphicsItem;

namespace kjosim::ui {

/// Okabe & Ito's colour-blind-safe palette.
namespace palette {
inline const QColor kBlack{0, 0, 0};
inline const QColor kOrange{230, 159, 0};
inline const QColor kSkyBlue{86, 180, 233};
inline const QColor kGreen{0, 158, 115};
inline const QColor kYellow{240, 228, 66};
inline const QColor kBlue{0, 114, 178};
inline const QColor kVermillion{213, 94, 0};
inline const QColor kPurple{204, 121, 167};
inline const QColor kGrey{140, 140, 140};
}  // namespace palette

class LiveChart : public QChartView {
  Q_OBJECT

 public:
  LiveChart(const QString& title, const QString& y_title, QWidget* parent = nullptr);

  QLineSeries* addSeries(const QString& name, const QColor& color,
                         Qt::PenStyle style = Qt::SolidLine, qreal width = 1.8,
                         bool in_legend = true);
  /// A data line drawn by the trace layer; returns its id. Its legend entry is an empty series.
  /// Traces with a lower layer are painted first (comparison runs go under the main run).
  int addTrace(const QString& name, const QColor& color, Qt::PenStyle style = Qt::SolidLine,
               qreal width = 1.5, bool in_legend = true, int layer = 1);
  /// Hands a trace its points for this frame (value coordinates, time order).
  void setTracePoints(int trace, QList<QPointF> points);
  void setTraceVisible(int trace, bool visible);
  void setTraceName(int trace, const QString& name);
  /// Colour and dash of a trace (its legend entry follows).
  void setTracePen(int trace, const QColor& color, Qt::PenStyle style);
  int tracePointCount(int trace) const;
  /// The points a trace was last given (tests read what is drawn).
  const QList<QPointF>& tracePoints(int trace) const { return traces_[trace].points; }
  /// A horizontal reference line (limits); kept spanning the x range.
  QLineSeries* addHorizontalLine(double y, const QString& name, const QColor& color,
                                 bool in_legend = true);
  void setHorizontalLine(QLineSeries* line, double y);
  /// A vertical marker line (e.g. reaching time); hidden when t is nullopt.
  QLineSeries* addVerticalMarker(const QString& name, const QColor& color, Qt::PenStyle style);
  void setVerticalMarker(QLineSeries* marker, std::optional<double> t_s, const QString& name);
  void setSeriesVisible(QLineSeries* series, bool visible);
  /// A shaded time band [t0, t1] with a word at its top left (the device's approach), painted
  /// under the traces; nullopt removes it.
  void setBand(std::optional<std::pair<double, double>> t_range_s, const QString& label);
  std::optional<std::pair<double, double>> band() const { return time_band_; }
  QString bandLabel() const { return time_band_label_; }
  /// Where the band's word is drawn (chart coordinates), or an empty rect when it is not (no
  /// band on the plot): whole, past the band's edge if the band is narrower than the word
  /// (clipped to the band it read "appr"). The run event labels keep clear of it
  /// (chart_events.h).
  QRectF bandLabelRect() const;
  QFont bandLabelFont() const;

  void setXRange(double t0_s, double t1_s);
  void setYRange(double lo, double hi);
  /// Fixed y ticks (e.g. every 30° from 0) instead of round ticks fitted to the range.
  void setFixedYTicks(double anchor, double interval);
  /// Widens/narrows the y axis to hold [lo, hi] with a margin; changes only when the data leave
  /// the range or use less than a third of it (no jitter). symmetric: centred on 0.
  void fitY(double lo, double hi, bool symmetric, double min_span);
  double xMin() const { return x_axis_->min(); }
  double xMax() const { return x_axis_->max(); }
  double yMin() const { return y_axis_->min(); }
  double yMax() const { return y_axis_->max(); }
  /// Pixel columns of the plot area (decimation target).
  int plotColumns() const;
  void setCursorTime(std::optional<double> t_s);
  /// Drops the "t [s]" title row and writes the unit into the time labels ("5 s") instead:
  /// on a 700 px screen the title row of the upper charts was cut off. false: the title back.
  void setCompactTimeAxis(bool compact = true);

  /// The y tick labels, bottom to top.
  QStringList yTickLabels() const { return y_cat_->categoriesLabels(); }
  QValueAxis* xAxis() const { return x_axis_; }
  QValueAxis* yAxis() const { return y_axis_; }

 signals:
  void hovered(double t_s);
  void hoverLeft();
  void zoomRequested(double t0_s, double t1_s);
  void resetViewRequested();
  void exportRequested();

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  double timeAt(const QPointF& pos) const;
  static void setNiceTicks(QValueAxis* axis, double span);
  /// The y labels are categories placed on their values, k * interval computed by multiplication:
  /// QValueAxis sums the interval from the lowest tick and printed 0 as "-5.55e-17".
  void rebuildYTicks();
  bool fixed_y_ticks_ = false;
  double y_tick_anchor_ = 0.0, y_tick_interval_ = 0.5;
  double y_ticks_plot_px_ = 0.0;  // plot height the ticks were built for
  void updateReferenceLines();
  friend class TraceLayer;
  struct Trace {
    QLineSeries* legend;
    QPen pen;
    QList<QPointF> points;
    bool visible = true;
    int layer = 1;
  };
  QList<Trace> traces_;
  QGraphicsItem* layer_ = nullptr;
  std::optional<std::pair<double, double>> time_band_;
  QString time_band_label_;

  QValueAxis* x_axis_;
  QValueAxis* y_axis_;  // the QCategoryAxis below
  QCategoryAxis* y_cat_;
  QList<QPair<QLineSeries*, double>> horizontal_lines_;
  QList<QPair<QLineSeries*, std::optional<double>>> vertical_markers_;
  QLineSeries* cursor_ = nullptr;
  std::optional<double> cursor_t_s_;
  QRubberBand* band_ = nullptr;
  QPoint press_pos_;
  double pan_t0_s_ = 0.0, pan_t1_s_ = 0.0;
  bool zooming_ = false, panning_ = false, right_pressed_ = false;
};

}  // namespace kjosim::ui
