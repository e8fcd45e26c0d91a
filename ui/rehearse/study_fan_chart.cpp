#include "ui/rehearse/study_fan_chart.h"

#include <QAreaSeries>
#include <QLegendMarker>
#include <QLineSeries>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/widgets/chart_legend.h"
#include "ui/widgets/live_chart.h"

namespace kjosim::ui {

namespace {
// The plot, its tick labels and the time-axis title: the app's charts may shrink to 88 px (three
// rows on a 700 px screen), but in the scrolled side pane that squeezed the error chart until
// its time labels read "…" at 1024x700.
constexpr int kMinChartHeight_px = 180;

QString utf8(const char* s) {
  return QString::fromUtf8(s);
}
}  // namespace

StudyFanChart::StudyFanChart(Signal signal, QWidget* parent) : QWidget(parent), signal_(signal) {
  const bool error = signal == Signal::Error;
  chart_ = new LiveChart(error ? tr("Tracking error  e = θd − θ") : tr("Motor current i"),
                         error ? utf8("e [°]") : QString("i [A]"), this);
  chart_->setMinimumHeight(kMinChartHeight_px);
  QChart* c = chart_->chart();
  // The band first, so the lines are painted over it (the trace layer is above every series).
  band_lower_ = new QLineSeries(this);
  band_upper_ = new QLineSeries(this);
  band_ = new QAreaSeries(band_upper_, band_lower_);
  band_->setName(tr("5–95 % of runs"));
  QColor fill = palette::kSkyBlue;
  fill.setAlpha(110);
  band_->setBrush(fill);
  QPen edge(palette::kSkyBlue);
  edge.setWidthF(0.0);
  band_->setPen(edge);
  c->addSeries(band_);
  band_->attachAxis(chart_->xAxis());
  band_->attachAxis(chart_->yAxis());
  band_->setProperty("inLegend", true);
  median_trace_ = chart_->addTrace(tr("median"), palette::kBlue, Qt::SolidLine, 2.0);
  // Under the median (layer 0) and a little transparent: a chattering nominal current is a
  // dense block of min/max strokes that would otherwise hide the band and the median.
  nominal_trace_ = chart_->addTrace(tr("nominal run (member 0)"), QColor(0, 0, 0, 170),
                                    Qt::DashLine, 1.0, true, 0);
  if (!error) {
    plus_limit_ = chart_->addHorizontalLine(8.0, utf8("±i_max = 8 A"), palette::kVermillion, true);
    minus_limit_ = chart_->addHorizontalLine(-8.0, "", palette::kVermillion, false);
  }
  legend_ = new ChartLegend(c, this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(legend_);
  layout->addWidget(chart_, 1);
  connect(chart_, &LiveChart::zoomRequested, this, &StudyFanChart::zoomRequested);
  connect(chart_, &LiveChart::resetViewRequested, this, &StudyFanChart::resetViewRequested);
  clearChart();
}

void StudyFanChart::clearChart() {
  lower_.clear();
  upper_.clear();
  median_.clear();
  nominal_.clear();
  band_lower_->clear();
  band_upper_->clear();
  chart_->setTracePoints(median_trace_, {});
  chart_->setTracePoints(nominal_trace_, {});
  chart_->setXRange(0.0, 1.0);
  if (signal_ == Signal::Error) chart_->setYRange(-1.0, 1.0);
}

void StudyFanChart::showEnvelope(const Study& study, const StudyEnvelope& envelope,
                                 long long grid_point, double i_max_A, double startup_s) {
  const auto place = std::find(kEnvelopeSignals.begin(), kEnvelopeSignals.end(), signal_);
  if (place == kEnvelopeSignals.end()) return;  // not a signal the envelope keeps
  const auto signal = static_cast<std::size_t>(place - kEnvelopeSignals.begin());
  const double scale = signalSpec(signal_).display_per_unit;  // SI to the unit on screen
  const double bin_s = static_cast<double>(study.stepsPerBin()) * study.base.run.dt_s;
  duration_s_ = study.base.run.duration_s;
  startup_s_ = startup_s;
  i_max_A_ = i_max_A;
  lower_.clear();
  upper_.clear();
  median_.clear();
  if (grid_point >= 0 && grid_point < envelope.gridPoints()) {
    for (long long b = 0; b < envelope.bins(); ++b) {
      const EnvelopeStats& e = envelope.at(grid_point, b, signal);
      if (e.count() == 0) continue;  // no run reached this bin (all aborted before it)
      const double t0 = static_cast<double>(b) * bin_s;
      const double t = std::min(t0 + 0.5 * bin_s, 0.5 * (t0 + duration_s_));
      lower_.append({t, e.quantile(0.05) * scale});
      median_.append({t, e.quantile(0.5) * scale});
      upper_.append({t, e.quantile(0.95) * scale});
    }
  }
  band_lower_->replace(lower_);
  band_upper_->replace(upper_);
  chart_->setTracePoints(median_trace_, median_);
  if (plus_limit_) {
    chart_->setHorizontalLine(plus_limit_, i_max_A);
    chart_->setHorizontalLine(minus_limit_, -i_max_A);
    plus_limit_->setName(utf8("±i_max = %L1 A").arg(i_max_A, 0, 'g', 4));
  }
  chart_->setXRange(0.0, duration_s_);
  fitScale();
  legend_->refresh();
}

void StudyFanChart::showNominal(QList<QPointF> points) {
  nominal_ = std::move(points);
  chart_->setTracePoints(nominal_trace_, nominal_);
  fitScale();
}

void StudyFanChart::setTimeRange(double t0_s, double t1_s) {
  chart_->setXRange(std::max(0.0, t0_s), std::min(duration_s_, t1_s));
}

void StudyFanChart::fitScale() {
  if (signal_ == Signal::Current) {
    // As the run's current chart: +-ceil(1.15 i_max), the limit lines always in view.
    const double top = std::ceil(1.15 * i_max_A_);
    chart_->setYRange(-top, top);
    return;
  }
  // As the run's error chart with "Error scale after start-up": the approach (e(0) may be tens
  // of degrees) would flatten the band of the exercise itself.
  double m = 0.0;
  for (const QList<QPointF>* l : {&lower_, &upper_, &nominal_}) {
    for (const QPointF& p : *l) {
      if (p.x() >= startup_s_ && std::isfinite(p.y())) m = std::max(m, std::fabs(p.y()));
    }
  }
  chart_->fitY(-m, m, true, 1.0);
}

}  // namespace kjosim::ui
