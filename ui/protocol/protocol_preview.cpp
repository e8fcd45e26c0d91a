#include "ui/protocol/protocol_preview.h"

#include <QAreaSeries>
#include <QLineSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "ui/setup/trajectory_preview.h"
#include "ui/widgets/live_chart.h"

namespace kjosim::ui {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;
constexpr int kColumns = 800;          // min/max pairs over the width
constexpr int kSamplesPerColumn = 24;  // samples of the reference per column
}  // namespace

ProtocolPreview::ProtocolPreview(QWidget* parent) : QChartView(new QChart(), parent) {
  QChart* c = chart();
  const PreviewAxes axes = stylePreviewChart(c, font(), tr("Preview of θd over the session"));
  x_axis_ = axes.x;
  y_axis_ = axes.y;
  x_axis_->setLabelFormat("%.4g");
  c->legend()->hide();
  band_low_ = new QLineSeries(c);
  band_high_ = new QLineSeries(c);
  auto* band = new QAreaSeries(band_high_, band_low_);
  band->setBrush(QColor(0, 158, 115, 30));
  band->setPen(QPen(QColor(0, 158, 115, 110), 1.0));
  bounds_ = new QLineSeries(c);
  QPen bound_pen(QColor(90, 96, 104));
  bound_pen.setStyle(Qt::DashLine);
  bound_pen.setCosmetic(true);
  bounds_->setPen(bound_pen);
  theta_ = new QLineSeries(c);
  QPen pen(palette::kBlue);
  pen.setWidthF(1.5);
  pen.setCosmetic(true);
  theta_->setPen(pen);
  for (QAbstractSeries* s : std::initializer_list<QAbstractSeries*>{band, bounds_, theta_}) {
    c->addSeries(s);
    s->attachAxis(x_axis_);
    s->attachAxis(y_axis_);
  }
  setRenderHint(QPainter::Antialiasing, true);
  setMinimumHeight(130);
  setPlan(nullptr);
}

void ProtocolPreview::setPlan(std::shared_ptr<const ProtocolPlan> plan, double t0_s, double t1_s) {
  const double end_s = plan ? plan->duration_s() : 60.0;
  if (t1_s <= t0_s) t1_s = end_s;
  const bool minutes = t1_s - t0_s >= kMinutesFrom_s;
  const double unit = minutes ? 60.0 : 1.0;
  x_axis_->setTitleText(minutes ? tr("t in the session [min]") : tr("t in the session [s]"));
  x_axis_->setRange(t0_s / unit, std::max(t1_s, t0_s + 1e-3) / unit);
  x_axis_->applyNiceNumbers();  // ticks at whole minutes or seconds
  band_low_->replace({QPointF(t0_s / unit, 0.0), QPointF(t1_s / unit, 0.0)});
  band_high_->replace({QPointF(t0_s / unit, 120.0), QPointF(t1_s / unit, 120.0)});
  QList<QPointF> pts, bounds;
  if (plan) {
    // Min and max of each column, in the order they occur (the line then keeps its shape).
    const double column_s = (t1_s - t0_s) / kColumns;
    pts.reserve(2 * kColumns + 2);
    for (int col = 0; col < kColumns; ++col) {
      double lo = 1e300, hi = -1e300, t_lo = 0.0, t_hi = 0.0;
      for (int k = 0; k <= kSamplesPerColumn; ++k) {
        const double t = t0_s + column_s * (col + static_cast<double>(k) / kSamplesPerColumn);
        const double a = plan->reference().sample(t).angle_rad * kRadToDeg;
        if (!std::isfinite(a)) continue;
        if (a < lo) lo = a, t_lo = t;
        if (a > hi) hi = a, t_hi = t;
      }
      if (lo > hi) continue;
      if (t_lo <= t_hi) {
        pts.append(QPointF(t_lo / unit, lo));
        if (hi != lo) pts.append(QPointF(t_hi / unit, hi));
      } else {
        pts.append(QPointF(t_hi / unit, hi));
        pts.append(QPointF(t_lo / unit, lo));
      }
    }
    // Block boundaries: vertical lines joined along the axis (one series).
    for (const ProtocolBlockPlan& b : plan->blocks()) {
      if (b.t_begin_s <= t0_s || b.t_begin_s >= t1_s) continue;
      bounds.append({QPointF(b.t_begin_s / unit, -10.0), QPointF(b.t_begin_s / unit, 130.0),
                     QPointF(b.t_begin_s / unit, -10.0)});
    }
  }
  theta_->replace(pts);
  bounds_->replace(bounds);
}

int ProtocolPreview::pointCount() const {
  return static_cast<int>(theta_->count());
}

QString ProtocolPreview::timeAxisTitle() const {
  return x_axis_->titleText();
}

}  // namespace kjosim::ui
