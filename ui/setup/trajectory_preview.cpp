#include "ui/setup/trajectory_preview.h"

#include <QAreaSeries>
#include <QLineSeries>
#include <QLocale>
#include <QMouseEvent>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/widgets/labels.h"
#include "ui/widgets/live_chart.h"

namespace kjosim::ui {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;
}  // namespace

// ---------------------------------------------------------------------------------------------
PreviewAxes stylePreviewChart(QChart* c, const QFont& font, const QString& title) {
  c->setAnimationOptions(QChart::NoAnimation);
  c->setBackgroundRoundness(0);
  c->setMargins(QMargins(4, 2, 6, 2));
  c->setTitle(title);
  c->setLocale(QLocale());  // the axes' labels in the language's format ("2,5" in German)
  c->setLocalizeNumbers(true);
  QFont bold = font;
  bold.setBold(true);
  c->setTitleFont(bold);
  QFont small = font;
  small.setPointSizeF(std::max(7.5, font.pointSizeF() - 1.0));
  c->legend()->setFont(small);
  c->legend()->setAlignment(Qt::AlignTop);
  c->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);
  PreviewAxes axes{new QValueAxis(c), new QValueAxis(c)};
  axes.x->setTitleText("t [s]");
  axes.y->setTitleText(QString::fromUtf8("θd [°]"));
  axes.y->setRange(-10.0, 130.0);
  axes.y->setTickType(QValueAxis::TicksDynamic);
  axes.y->setTickAnchor(0.0);
  axes.y->setTickInterval(30.0);
  for (QValueAxis* a : {axes.x, axes.y}) {
    a->setLabelsFont(small);
    a->setTitleFont(small);
    a->setGridLineColor(QColor(225, 228, 232));
    a->setLabelFormat("%.3g");
  }
  c->addAxis(axes.x, Qt::AlignBottom);
  c->addAxis(axes.y, Qt::AlignLeft);
  return axes;
}

TrajectoryPreview::TrajectoryPreview(QWidget* parent) : QChartView(new QChart(), parent) {
  QChart* c = chart();
  const PreviewAxes axes = stylePreviewChart(c, font(), tr("Preview of θd over the run"));
  x_axis_ = axes.x;
  y_axis_ = axes.y;

  band_low_ = new QLineSeries(c);
  band_high_ = new QLineSeries(c);
  band_ = new QAreaSeries(band_high_, band_low_);
  band_->setName(tr("allowed 0–120°"));
  band_->setBrush(QColor(0, 158, 115, 30));
  band_->setPen(QPen(QColor(0, 158, 115, 110), 1.0));
  approach_low_ = new QLineSeries(c);
  approach_high_ = new QLineSeries(c);
  approach_ = new QAreaSeries(approach_high_, approach_low_);
  approach_->setName(tr("approach (start-up, not the exercise)"));
  approach_->setBrush(QColor(240, 228, 66, 70));  // the run charts' approach band
  approach_->setPen(Qt::NoPen);
  approach_->setVisible(false);
  theta_ = new QLineSeries(c);
  theta_->setName(QString::fromUtf8("θd"));
  QPen pen(palette::kBlue);
  pen.setWidthF(2.0);
  pen.setCosmetic(true);
  theta_->setPen(pen);
  marks_ = new QScatterSeries(c);
  marks_->setName(tr("limit broken"));
  marks_->setColor(palette::kVermillion);
  marks_->setBorderColor(palette::kVermillion);
  marks_->setMarkerSize(7.0);
  handles_ = new QScatterSeries(c);
  handles_->setName(tr("waypoint (drag)"));
  handles_->setColor(Qt::white);
  handles_->setBorderColor(palette::kBlue);
  handles_->setMarkerSize(13.0);
  QPen handle_pen(palette::kBlue);
  handle_pen.setWidthF(2.5);
  handles_->setPen(handle_pen);
  for (QAbstractSeries* s :
       std::initializer_list<QAbstractSeries*>{band_, approach_, theta_, marks_, handles_}) {
    s->setProperty("inLegend", s == band_ || s == theta_);
    c->addSeries(s);
    s->attachAxis(x_axis_);
    s->attachAxis(y_axis_);
  }
  setRenderHint(QPainter::Antialiasing, true);
  setMouseTracking(true);
  setMinimumHeight(130);  // with the waypoint table (three rows) above, it fits a 700 px screen
}

void TrajectoryPreview::showTrajectory(const Trajectory* trajectory, double window_s,
                                       const QList<QPointF>& marks) {
  window_s = std::max(window_s, 1e-3);
  x_axis_->setRange(0.0, window_s);
  band_low_->replace({QPointF(0.0, 0.0), QPointF(window_s, 0.0)});
  band_high_->replace({QPointF(0.0, 120.0), QPointF(window_s, 120.0)});
  QList<QPointF> pts;
  double lo = 0.0, hi = 120.0;
  if (trajectory) {
    constexpr int kPoints = 1500;
    pts.reserve(kPoints + 1);
    for (int i = 0; i <= kPoints; ++i) {
      const double t = window_s * i / kPoints;
      const double a = trajectory->sample(t).angle_rad * kRadToDeg;
      pts.append(QPointF(t, a));
      if (std::isfinite(a)) {
        lo = std::min(lo, a);
        hi = std::max(hi, a);
      }
    }
  }
  theta_->replace(pts);
  QList<QPointF> shifted;
  for (const QPointF& m : marks) shifted.append(QPointF(m.x() + shift_s_, m.y()));
  marks_->replace(shifted);
  marks_->setProperty("inLegend", !marks.isEmpty());  // no "limit broken" entry without marks
  const double y0 = std::floor(std::min(-10.0, lo - 5.0) / 10.0) * 10.0;
  const double y1 = std::ceil(std::max(130.0, hi + 5.0) / 10.0) * 10.0;
  y_axis_->setRange(y0, y1);
  approach_low_->replace({QPointF(0.0, y0), QPointF(shift_s_, y0)});
  approach_high_->replace({QPointF(0.0, y1), QPointF(shift_s_, y1)});
}

void TrajectoryPreview::setApproach(std::optional<double> approach_s) {
  shift_s_ = approach_s.value_or(0.0);
  approach_->setVisible(shift_s_ > 0.0);
  approach_->setProperty("inLegend", shift_s_ > 0.0);
  chart()->setTitle(shift_s_ > 0.0 ? tr("Preview of θd over the run (start-up approach shaded)")
                                   : tr("Preview of θd over the run"));
}

void TrajectoryPreview::setHandles(const QList<QPointF>& handles) {
  QList<QPointF> shifted;
  for (const QPointF& h : handles) shifted.append(QPointF(h.x() + shift_s_, h.y()));
  handles_->replace(shifted);
  handles_->setVisible(!handles.isEmpty());
  handles_->setProperty("inLegend", !handles.isEmpty());
}

int TrajectoryPreview::markCount() const {
  return static_cast<int>(marks_->count());
}

QPointF TrajectoryPreview::valueToWidget(const QPointF& value) const {
  const QPointF in_chart =
      chart()->mapToPosition(QPointF(value.x() + shift_s_, value.y()), handles_);
  return mapFromScene(chart()->mapToScene(in_chart));
}

QPointF TrajectoryPreview::widgetToValue(const QPointF& pos) const {
  const QPointF in_chart = chart()->mapFromScene(mapToScene(pos.toPoint()));
  return chart()->mapToValue(in_chart, handles_);
}

QPointF TrajectoryPreview::handlePosition(int index) const {
  if (index < 0 || index >= handles_->count()) return {};
  return mapFromScene(chart()->mapToScene(chart()->mapToPosition(handles_->at(index), handles_)));
}

void TrajectoryPreview::mousePressEvent(QMouseEvent* event) {
  dragging_ = -1;
  if (event->button() == Qt::LeftButton && handles_->isVisible()) {
    double best = 14.0;  // px: how close a press must be to grab a handle
    for (int i = 0; i < handles_->count(); ++i) {
      const QPointF p = handlePosition(i);
      const double d = std::hypot(p.x() - event->position().x(), p.y() - event->position().y());
      if (d < best) {
        best = d;
        dragging_ = i;
      }
    }
  }
  if (dragging_ >= 0) {
    setCursor(Qt::ClosedHandCursor);
    press_pos_ = event->position();
    const QPointF h = handles_->at(dragging_);
    press_value_ = QPointF(h.x() - shift_s_, h.y());
  }
  event->accept();
}

void TrajectoryPreview::mouseMoveEvent(QMouseEvent* event) {
  if (dragging_ >= 0) {
    // Snapped to the lines through where the drag started: within kSnap_px of the start's
    // time (or angle) the waypoint keeps it, so one dragged straight up keeps its time though
    // no hand moves exactly straight; further away the drag is free.
    constexpr double kSnap_px = 6.0;
    const QPointF d = event->position() - press_pos_;
    const QPointF v = widgetToValue(event->position());
    const double t = std::abs(d.x()) <= kSnap_px ? press_value_.x() : v.x() - shift_s_;
    const double a = std::abs(d.y()) <= kSnap_px ? press_value_.y() : v.y();
    emit handleMoved(dragging_, t, a);
  } else if (handles_->isVisible()) {
    bool near = false;
    for (int i = 0; i < handles_->count() && !near; ++i) {
      const QPointF p = handlePosition(i);
      near = std::hypot(p.x() - event->position().x(), p.y() - event->position().y()) < 14.0;
    }
    setCursor(near ? Qt::OpenHandCursor : Qt::ArrowCursor);
  }
  event->accept();
}

void TrajectoryPreview::mouseReleaseEvent(QMouseEvent* event) {
  dragging_ = -1;
  setCursor(Qt::ArrowCursor);
  event->accept();
}

}  // namespace kjosim::ui
