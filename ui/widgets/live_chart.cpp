#include "ui/widgets/live_chart.h"

#include <QFontMetrics>
#include <QGraphicsItem>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QLegendMarker>
#include <QLocale>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QRubberBand>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace kjosim::ui {

/// Paints every visible trace of a LiveChart inside its plot area (no hit-test geometry).
class TraceLayer final : public QGraphicsItem {
 public:
  explicit TraceLayer(LiveChart* owner) : owner_(owner) {
    setZValue(1000.0);  // above the grid and reference lines; the plot area clips it
    setFlag(QGraphicsItem::ItemIgnoresParentOpacity);
  }
  QRectF boundingRect() const override { return owner_->chart()->plotArea(); }
  void plotAreaChanged() {
    prepareGeometryChange();
    update();
  }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
    const QRectF plot = owner_->chart()->plotArea();
    const double x0 = owner_->xMin(), x1 = owner_->xMax(), y0 = owner_->yMin(), y1 = owner_->yMax();
    if (plot.isEmpty() || !(x1 > x0) || !(y1 > y0)) return;
    const double sx = plot.width() / (x1 - x0), sy = plot.height() / (y1 - y0);
    painter->save();
    painter->setClipRect(plot);
    if (owner_->time_band_) paintBand(painter, plot, x0, sx);
    painter->setRenderHint(QPainter::Antialiasing, true);
    QPolygonF poly;
    for (int layer = 0; layer <= 1; ++layer) {
      for (const LiveChart::Trace& t : owner_->traces_) {
        if (t.layer != layer || !t.visible || t.points.size() < 2) continue;
        poly.resize(t.points.size());
        for (int i = 0; i < t.points.size(); ++i) {
          const QPointF& p = t.points[i];
          // Clamp far-off values so the raster engine never sees huge coordinates.
          const double y =
              std::clamp(plot.bottom() - (p.y() - y0) * sy, plot.top() - 1e4, plot.bottom() + 1e4);
          poly[i] = QPointF(plot.left() + (p.x() - x0) * sx, y);
        }
        // A 1 px cosmetic pen takes the raster engine's fast path (about 20x cheaper than a wider
        // pen, which goes through the general stroker); wider lines are drawn as parallel 1 px
        // passes half a pixel apart, which looks the same on screen.
        QPen thin = t.pen;
        thin.setWidthF(1.0);
        painter->setPen(thin);
        const int passes = std::max(1, static_cast<int>(std::lround(t.pen.widthF() / 0.75)));
        for (int k = 0; k < passes; ++k) {
          const double dy = passes == 1 ? 0.0 : (k - 0.5 * (passes - 1)) * 0.5;
          if (dy != 0.0) painter->translate(0.0, dy);
          painter->drawPolyline(poly);
          if (dy != 0.0) painter->translate(0.0, -dy);
        }
      }
    }
    painter->restore();
  }

 private:
  /// The band under the traces: a light fill over its time range, its word at the top left.
  void paintBand(QPainter* painter, const QRectF& plot, double x0, double sx) const {
    const double left = std::max(plot.left(), plot.left() + (owner_->time_band_->first - x0) * sx);
    const double right =
        std::min(plot.right(), plot.left() + (owner_->time_band_->second - x0) * sx);
    if (!(right > left)) return;
    const QRectF r(QPointF(left, plot.top()), QPointF(right, plot.bottom()));
    painter->fillRect(r, QColor(240, 228, 66, 60));  // palette::kYellow, light
    const QRectF word = owner_->bandLabelRect();
    if (word.isEmpty()) return;
    painter->setFont(owner_->bandLabelFont());
    painter->setPen(QColor(110, 100, 20));
    painter->drawText(word, Qt::AlignLeft | Qt::AlignTop, owner_->time_band_label_);
  }
  LiveChart* owner_;
};

namespace {
/// 1, 2, 2.5, 5 x 10^n at or above x.
double niceCeil(double x) {
  if (!(x > 0.0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= x * (1.0 - 1e-12)) return m * p;
  }
  return 10.0 * p;
}
}  // namespace

LiveChart::LiveChart(const QString& title, const QString& y_title, QWidget* parent)
    : QChartView(new QChart(), parent) {
  QChart* c = chart();
  c->setAnimationOptions(QChart::NoAnimation);
  c->setBackgroundRoundness(0);
  c->setMargins(QMargins(4, 2, 6, 2));
  c->layout()->setContentsMargins(0, 0, 0, 0);
  c->setTitle(title);
  // The time axis's labels in the language's format ("2,5" in German), as the y labels are.
  c->setLocale(QLocale());
  c->setLocalizeNumbers(true);
  QFont title_font = font();
  title_font.setBold(true);
  c->setTitleFont(title_font);
  c->legend()->setAlignment(Qt::AlignTop);
  QFont small = font();
  small.setPointSizeF(std::max(7.5, font().pointSizeF() - 1.0));
  c->legend()->setFont(small);
  c->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);

  x_axis_ = new QValueAxis(c);
  y_cat_ = new QCategoryAxis(c);
  y_cat_->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  y_axis_ = y_cat_;
  c->addAxis(x_axis_, Qt::AlignBottom);
  c->addAxis(y_axis_, Qt::AlignLeft);
  // After addAxis: adding applies the chart theme, which would replace these.
  x_axis_->setTitleText("t [s]");
  y_axis_->setTitleText(y_title);
  for (QValueAxis* a : {x_axis_, y_axis_}) {
    a->setLabelsFont(small);
    a->setTitleFont(small);
    // Width-0 (1 px cosmetic) pens: the raster engine's fast path, and QGraphicsLineItem then
    // skips stroking its outline for the bounding rect (grid lines move every frame).
    QPen grid(QColor(225, 228, 232));
    grid.setWidthF(0.0);
    a->setGridLinePen(grid);
    QPen line(QColor(160, 165, 170));
    line.setWidthF(0.0);
    a->setLinePen(line);
    a->setTickCount(5);
  }
  x_axis_->setLabelFormat("%.3g");  // the y labels are built by rebuildYTicks()
  x_axis_->setRange(0.0, 10.0);
  y_axis_->setRange(-1.0, 1.0);
  rebuildYTicks();
  // One white fill per frame (the view's), not three (widget, chart, plot area).
  c->setBackgroundVisible(false);
  setBackgroundBrush(Qt::white);
  // Repaint only what changed (the plot area and the time labels), not title and legend.
  setViewportUpdateMode(QGraphicsView::BoundingRectViewportUpdate);
  setOptimizationFlags(QGraphicsView::DontAdjustForAntialiasing);
  setAttribute(Qt::WA_OpaquePaintEvent);
  viewport()->setAttribute(Qt::WA_OpaquePaintEvent);
  // No antialiasing for the chart itself: grid, axes and reference lines are horizontal or
  // vertical (crisp without it) and repainted every frame; the trace layer antialiases the data.
  setRenderHint(QPainter::Antialiasing, false);
  setMouseTracking(true);
  // Three rows of charts with legends of up to four lines fit a 700 px screen; the legend's
  // lines are reserved first (ChartLegend::minimumSizeHint) and the plot gets the rest.
  setMinimumSize(240, 88);

  cursor_ = addSeries("cursor", QColor(120, 120, 120, 160), Qt::SolidLine, 1.0, false);
  band_ = new QRubberBand(QRubberBand::Rectangle, this);
  auto* layer = new TraceLayer(this);
  layer_ = layer;
  scene()->addItem(layer);
  connect(c, &QChart::plotAreaChanged, this, [this, layer](const QRectF& area) {
    layer->plotAreaChanged();
    if (std::fabs(area.height() - y_ticks_plot_px_) >= 1.0) {
      y_ticks_plot_px_ = area.height();
      rebuildYTicks();  // the tick spacing depends on the plot height
    }
  });
}

int LiveChart::addTrace(const QString& name, const QColor& color, Qt::PenStyle style, qreal width,
                        bool in_legend, int layer) {
  Trace t;
  t.layer = layer;
  t.legend = addSeries(name, color, style, width, in_legend);  // stays empty: legend only
  t.pen = t.legend->pen();
  traces_.append(t);
  return static_cast<int>(traces_.size()) - 1;
}

void LiveChart::setCompactTimeAxis(bool compact) {
  x_axis_->setTitleVisible(!compact);
  x_axis_->setLabelFormat(compact ? "%.3g s" : "%.3g");
}

void LiveChart::setTracePoints(int trace, QList<QPointF> points) {
  traces_[trace].points = std::move(points);
  layer_->update();
}

void LiveChart::setTraceVisible(int trace, bool visible) {
  traces_[trace].visible = visible;
  setSeriesVisible(traces_[trace].legend, visible);
  layer_->update();
}

void LiveChart::setTraceName(int trace, const QString& name) {
  if (traces_[trace].legend->name() != name) traces_[trace].legend->setName(name);
}

void LiveChart::setTracePen(int trace, const QColor& color, Qt::PenStyle style) {
  Trace& t = traces_[trace];
  if (t.pen.color() == color && t.pen.style() == style) return;
  t.pen.setColor(color);
  t.pen.setStyle(style);
  t.legend->setPen(t.pen);
  layer_->update();
}

int LiveChart::tracePointCount(int trace) const {
  return traces_[trace].visible ? static_cast<int>(traces_[trace].points.size()) : 0;
}

QLineSeries* LiveChart::addSeries(const QString& name, const QColor& color, Qt::PenStyle style,
                                  qreal width, bool in_legend) {
  auto* s = new QLineSeries(chart());
  s->setName(name);
  QPen pen(color);
  pen.setWidthF(width);
  pen.setStyle(style);
  pen.setCosmetic(true);
  s->setPen(pen);
  chart()->addSeries(s);
  s->attachAxis(x_axis_);
  s->attachAxis(y_axis_);
  s->setProperty("inLegend", in_legend);
  if (!in_legend) {
    for (QLegendMarker* m : chart()->legend()->markers(s)) m->setVisible(false);
  }
  return s;
}

void LiveChart::setSeriesVisible(QLineSeries* series, bool visible) {
  series->setVisible(visible);
  for (QLegendMarker* m : chart()->legend()->markers(series)) {
    m->setVisible(visible && series->property("inLegend").toBool());
  }
}

QLineSeries* LiveChart::addHorizontalLine(double y, const QString& name, const QColor& color,
                                          bool in_legend) {
  QLineSeries* s = addSeries(name, color, Qt::DotLine, 1.4, in_legend);
  horizontal_lines_.append({s, y});
  updateReferenceLines();
  return s;
}

void LiveChart::setHorizontalLine(QLineSeries* line, double y) {
  for (auto& h : horizontal_lines_) {
    if (h.first == line) h.second = y;
  }
  updateReferenceLines();
}

QLineSeries* LiveChart::addVerticalMarker(const QString& name, const QColor& color,
                                          Qt::PenStyle style) {
  QLineSeries* s = addSeries(name, color, style, 2.0, true);
  vertical_markers_.append({s, std::nullopt});
  setSeriesVisible(s, false);
  return s;
}

void LiveChart::setVerticalMarker(QLineSeries* marker, std::optional<double> t_s,
                                  const QString& name) {
  for (auto& v : vertical_markers_) {
    if (v.first == marker) v.second = t_s;
  }
  if (marker->name() != name) marker->setName(name);
  setSeriesVisible(marker, t_s.has_value());
  updateReferenceLines();
}

void LiveChart::setBand(std::optional<std::pair<double, double>> t_range_s, const QString& label) {
  if (time_band_ == t_range_s && time_band_label_ == label) return;
  time_band_ = t_range_s;
  time_band_label_ = label;
  if (layer_) layer_->update();
}

QFont LiveChart::bandLabelFont() const {
  QFont f = font();
  f.setPointSizeF(std::max(7.0, f.pointSizeF() - 1.0));
  return f;
}

QRectF LiveChart::bandLabelRect() const {
  if (!time_band_ || time_band_label_.isEmpty()) return {};
  const QRectF plot = chart()->plotArea();
  const double x0 = xMin(), x1 = xMax();
  if (plot.isEmpty() || !(x1 > x0)) return {};
  const double sx = plot.width() / (x1 - x0);
  const double left = std::max(plot.left(), plot.left() + (time_band_->first - x0) * sx);
  const double right = std::min(plot.right(), plot.left() + (time_band_->second - x0) * sx);
  const QFontMetricsF fm(bandLabelFont());
  const QRectF word(left + 3.0, plot.top() + 1.0, fm.horizontalAdvance(time_band_label_),
                    fm.height());
  // Drawn whole, past the band's edge when the band is narrower than the word (clipped to the
  // band it read "appr" at 1024 px); only a band off the plot or a plot too narrow drops it.
  return right > left && word.right() <= plot.right() ? word : QRectF();
}

void LiveChart::updateReferenceLines() {
  const double x0 = x_axis_->min(), x1 = x_axis_->max();
  const double y0 = y_axis_->min(), y1 = y_axis_->max();
  for (const auto& h : horizontal_lines_)
    h.first->replace({QPointF(x0, h.second), QPointF(x1, h.second)});
  for (const auto& v : vertical_markers_) {
    if (v.second) v.first->replace({QPointF(*v.second, y0), QPointF(*v.second, y1)});
  }
  if (cursor_t_s_ && *cursor_t_s_ >= x0 && *cursor_t_s_ <= x1) {
    cursor_->replace({QPointF(*cursor_t_s_, y0), QPointF(*cursor_t_s_, y1)});
  } else if (cursor_->count() > 0) {
    cursor_->clear();
  }
}

void LiveChart::setXRange(double t0_s, double t1_s) {
  if (!(t1_s > t0_s)) t1_s = t0_s + 1.0;
  if (x_axis_->min() == t0_s && x_axis_->max() == t1_s) return;
  // Ticks at round times (0, 2, 4 s ...) that scroll with the data: readable, and the label
  // texts change only when a new tick appears.
  setNiceTicks(x_axis_, t1_s - t0_s);
  x_axis_->setRange(t0_s, t1_s);
  updateReferenceLines();
  if (layer_) layer_->update();
}

void LiveChart::setYRange(double lo, double hi) {
  if (!(hi > lo)) hi = lo + 1.0;
  if (y_axis_->min() == lo && y_axis_->max() == hi) return;
  if (!fixed_y_ticks_) {
    y_tick_anchor_ = 0.0;
    y_tick_interval_ = niceCeil((hi - lo) / 5.0);
  }
  y_axis_->setRange(lo, hi);
  rebuildYTicks();
  updateReferenceLines();
  if (layer_) layer_->update();
}

void LiveChart::setFixedYTicks(double anchor, double interval) {
  fixed_y_ticks_ = true;
  y_tick_anchor_ = anchor;
  y_tick_interval_ = interval;
  rebuildYTicks();
}

void LiveChart::rebuildYTicks() {
  for (const QString& label : y_cat_->categoriesLabels()) y_cat_->remove(label);
  const double lo = y_axis_->min(), hi = y_axis_->max();
  double step = y_tick_interval_;
  if (!(step > 0.0) || !(hi > lo)) return;
  // On a short plot (a 700 px screen) Qt Charts elides labels closer than their text height to
  // "...": take every 2nd (3rd, 5th) tick instead, keeping the anchor (0, 60, 120°).
  const double plot_px = chart()->plotArea().height();
  const double min_gap_px = 2.5 * QFontMetrics(y_axis_->labelsFont()).height();  // measured
  if (plot_px > 0.0) {
    for (double m : {2.0, 3.0, 5.0, 10.0}) {
      if (step / (hi - lo) * plot_px >= min_gap_px) break;
      step = y_tick_interval_ * m;
    }
  }
  const double k0 = std::ceil((lo - y_tick_anchor_) / step - 1e-9);
  const double k1 = std::floor((hi - y_tick_anchor_) / step + 1e-9);
  if (!(k1 - k0 < 50.0)) return;  // a degenerate range: no labels rather than thousands
  // The first category runs from the axis minimum to the lowest tick, so every tick has a label.
  y_cat_->setStartValue(lo);
  const int decimals =
      std::clamp(static_cast<int>(-std::floor(std::log10(y_tick_interval_) + 1e-9)), 0, 12);
  for (double k = k0; k <= k1; k += 1.0) {
    double v = y_tick_anchor_ + k * step;
    if (std::fabs(v) < 1e-9 * step) v = 0.0;  // an exact zero, not -0 or 1e-17
    // The decimals of the step (1, 2 or 5 x 10^n), trailing zeros dropped: -0.6 -0.4 -0.2 0 0.2.
    QString label = QString::number(v, 'f', decimals);
    if (label.contains('.')) {
      while (label.endsWith('0')) label.chop(1);
      if (label.endsWith('.')) label.chop(1);
    }
    if (label == "-0") label = "0";
    label.replace('.', QLocale().decimalPoint());  // "0,2" in German
    y_cat_->append(label, v);
  }
}

void LiveChart::setNiceTicks(QValueAxis* axis, double span) {
  const double interval = niceCeil(span / 5.0);
  if (axis->tickType() != QValueAxis::TicksDynamic) {
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
  }
  if (axis->tickInterval() != interval) axis->setTickInterval(interval);
}

void LiveChart::fitY(double lo, double hi, bool symmetric, double min_span) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return;
  if (symmetric) {
    const double m = std::max({std::fabs(lo), std::fabs(hi), 0.5 * min_span});
    const double cur = y_axis_->max();
    const bool fits = m <= cur && m >= cur / 3.0 && y_axis_->min() == -cur;
    if (fits) return;
    const double top = niceCeil(m * 1.1);
    setYRange(-top, top);
    return;
  }
  const double span = std::max(hi - lo, min_span);
  const double cur_lo = y_axis_->min(), cur_hi = y_axis_->max();
  if (lo >= cur_lo && hi <= cur_hi && span >= (cur_hi - cur_lo) / 3.0) return;
  const double step = niceCeil(span * 1.2 / 4.0);
  const double mid = 0.5 * (lo + hi);
  double a = std::floor((mid - 2.0 * step) / step) * step;
  double b = a + 4.0 * step;
  while (b < hi) {
    a += step;
    b += step;
  }
  while (a > lo) {
    a -= step;
    b -= step;
  }
  if (b < hi) b += step;
  setYRange(a, b);
}

int LiveChart::plotColumns() const {
  return std::max(50, static_cast<int>(chart()->plotArea().width()));
}

void LiveChart::setCursorTime(std::optional<double> t_s) {
  cursor_t_s_ = t_s;
  updateReferenceLines();
}

double LiveChart::timeAt(const QPointF& pos) const {
  const QPointF scene = mapToScene(pos.toPoint());
  const QPointF in_chart = chart()->mapFromScene(scene);
  return chart()->mapToValue(in_chart, chart()->series().first()).x();
}

void LiveChart::mousePressEvent(QMouseEvent* event) {
  press_pos_ = event->pos();
  if (event->button() == Qt::LeftButton) {
    zooming_ = true;
    band_->setGeometry(QRect(press_pos_, QSize()));
    band_->show();
  } else if (event->button() == Qt::RightButton) {
    right_pressed_ = true;
    panning_ = false;
    pan_t0_s_ = x_axis_->min();
    pan_t1_s_ = x_axis_->max();
  }
  event->accept();
}

void LiveChart::mouseMoveEvent(QMouseEvent* event) {
  const QRectF plot = chart()->plotArea();
  if (zooming_) {
    const int top = static_cast<int>(plot.top()), height = static_cast<int>(plot.height());
    band_->setGeometry(QRect(QPoint(std::min(press_pos_.x(), event->pos().x()), top),
                             QSize(std::abs(event->pos().x() - press_pos_.x()), height)));
  } else if (right_pressed_) {
    const int dx = event->pos().x() - press_pos_.x();
    if (std::abs(dx) > 3) panning_ = true;
    if (panning_ && plot.width() > 0) {
      const double dt = -dx / plot.width() * (pan_t1_s_ - pan_t0_s_);
      emit zoomRequested(pan_t0_s_ + dt, pan_t1_s_ + dt);
    }
  }
  const QPointF in_chart = chart()->mapFromScene(mapToScene(event->pos()));
  if (plot.contains(in_chart)) {
    emit hovered(timeAt(event->pos()));
  } else {
    emit hoverLeft();
  }
  event->accept();
}

void LiveChart::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && zooming_) {
    zooming_ = false;
    band_->hide();
    if (std::abs(event->pos().x() - press_pos_.x()) > 5) {
      const double a = timeAt(press_pos_), b = timeAt(event->pos());
      emit zoomRequested(std::min(a, b), std::max(a, b));
    }
  } else if (event->button() == Qt::RightButton && right_pressed_) {
    right_pressed_ = false;
    if (!panning_) {
      QMenu menu(this);
      menu.addAction(tr("Save chart as PNG…"), this, &LiveChart::exportRequested);
      menu.addAction(tr("Reset view"), this, &LiveChart::resetViewRequested);
      menu.exec(event->globalPosition().toPoint());
    }
    panning_ = false;
  }
  event->accept();
}

void LiveChart::mouseDoubleClickEvent(QMouseEvent* event) {
  emit resetViewRequested();
  event->accept();
}

void LiveChart::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0) return;
  const double factor = std::pow(0.8, steps);
  const double t = timeAt(event->position());
  const double t0 = x_axis_->min(), t1 = x_axis_->max();
  emit zoomRequested(t - (t - t0) * factor, t + (t1 - t) * factor);
  event->accept();
}

void LiveChart::leaveEvent(QEvent* event) {
  emit hoverLeft();
  QChartView::leaveEvent(event);
}

}  // namespace kjosim::ui
