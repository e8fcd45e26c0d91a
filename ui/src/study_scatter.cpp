#include "kjosim/ui/study_scatter.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QScatterSeries>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "kjosim/study_stats.h"
#include "kjosim/ui/chart_legend.h"
#include "kjosim/ui/combo_fit.h"
#include "kjosim/ui/labels.h"
#include "kjosim/ui/live_chart.h"
#include "kjosim/ui/study_percentile_table.h"

namespace kjosim::ui {

namespace {

std::size_t metricIndex(std::string_view name) {
  for (std::size_t k = 0; k < kStudyMetricNames.size(); ++k) {
    if (kStudyMetricNames[k] == name) return k;
  }
  return 0;
}

/// The judged metrics, in the order a tie is broken.
std::vector<std::size_t> failureMetrics() {
  std::vector<std::size_t> out;
  for (const char* n : {"peak_current_A", "saturation_time_s", "chattering_index_A_per_s",
                        "max_error_after_reach_rad", "stop_contact_time_s", "rms_error_rad"})
    out.push_back(metricIndex(n));
  return out;
}

std::vector<const MemberResult*> runsAt(const Study& st, const std::vector<MemberResult>& results,
                                        long long g) {
  std::vector<const MemberResult*> out;
  for (const MemberResult& r : results) {
    if (r.ran() && r.run / st.members == g) out.push_back(&r);
  }
  return out;
}

/// Mann-Whitney AUC: the chance that a failing run's value exceeds a passing run's (ties half).
double failureSeparation(const std::vector<const MemberResult*>& runs, std::size_t k) {
  std::vector<double> values;
  std::vector<bool> failing;
  for (const MemberResult* r : runs) {
    if (std::isnan(r->metrics[k])) continue;
    values.push_back(r->metrics[k]);
    failing.push_back(r->level != VerdictLevel::Ok);
  }
  const std::vector<double> rank = averageRanks(values);
  double rank_sum = 0.0, nf = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (failing[i]) rank_sum += rank[i], nf += 1.0;
  }
  const double np = static_cast<double>(values.size()) - nf;
  if (nf == 0.0 || np == 0.0) return 0.5;
  return (rank_sum - nf * (nf + 1.0) / 2.0) / (nf * np);
}

}  // namespace

double scatterCorrelation(const Study& st, const StudySamples& samples,
                          const std::vector<MemberResult>& results, long long g, int v,
                          std::size_t k) {
  std::vector<double> x, y;
  for (const MemberResult* r : runsAt(st, results, g)) {
    if (std::isnan(r->metrics[k])) continue;
    x.push_back(
        samples.values[static_cast<std::size_t>(r->run % st.members)][static_cast<std::size_t>(v)]);
    y.push_back(r->metrics[k]);
  }
  return rankCorrelation(x, y);
}

ScatterChoice chooseScatter(const Study& st, const StudySamples& samples,
                            const std::vector<MemberResult>& results, long long g) {
  ScatterChoice c;
  c.metric = metricIndex("rms_error_rad");
  const auto runs = runsAt(st, results, g);
  const bool some_fail = std::any_of(runs.begin(), runs.end(),
                                     [](const auto* r) { return r->level != VerdictLevel::Ok; });
  const bool some_pass = std::any_of(runs.begin(), runs.end(),
                                     [](const auto* r) { return r->level == VerdictLevel::Ok; });
  if (some_fail && some_pass) {
    double best = 0.5;
    for (std::size_t k : failureMetrics()) {
      const double auc = failureSeparation(runs, k);
      if (auc > best + 1e-12) best = auc, c.metric = k, c.by_failure = true;
    }
  }
  double best = -1.0;
  for (int v = 0; v < static_cast<int>(st.variations.size()); ++v) {
    const double rho = scatterCorrelation(st, samples, results, g, v, c.metric);
    const double a = std::isnan(rho) ? 0.0 : std::fabs(rho);
    if (a > best) best = a, c.variation = v, c.correlation = rho;
  }
  return c;
}

StudyScatter::StudyScatter(QWidget* parent) : QWidget(parent) {
  variation_box_ = new QComboBox(this);
  variation_box_->setObjectName("scatterVariation");
  variation_box_->setToolTip("The varied value on the horizontal axis");
  metric_box_ = new QComboBox(this);
  metric_box_->setObjectName("scatterMetric");
  metric_box_->setToolTip("The metric on the vertical axis");
  for (const StudyMetricRow& m : studyMetricRows())
    metric_box_->addItem(studyMetricLabel(m.metric), static_cast<qulonglong>(m.metric));
  fitComboPopup(metric_box_);
  for (QComboBox* box : {variation_box_, metric_box_}) {
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(24);
  }
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  note_->setObjectName("scatterNote");
  chart_ = new LiveChart(QString("Runs by their verdict"), QString(), this);
  const QColor colours[3] = {palette::kBlue, palette::kOrange, palette::kVermillion};
  const char* names[3] = {"OK", "caution", "not OK"};
  for (int l = 0; l < 3; ++l) {
    auto* s = new QScatterSeries(this);
    s->setName(names[l]);
    s->setColor(colours[l]);
    s->setBorderColor(colours[l].darker(120));
    s->setMarkerSize(l == 0 ? 7.0 : 8.5);
    s->setMarkerShape(l == 0 ? QScatterSeries::MarkerShapeCircle
                             : QScatterSeries::MarkerShapeRectangle);
    chart_->chart()->addSeries(s);
    s->attachAxis(chart_->xAxis());
    s->attachAxis(chart_->yAxis());
    s->setProperty("inLegend", true);
    connect(s, &QScatterSeries::hovered, this, [this, l](const QPointF& p, bool state) {
      if (!state) return QToolTip::hideText();
      QToolTip::showText(QCursor::pos(), QString("%1 · x = %2, y = %3")
                                             .arg(dots_[l]->name())
                                             .arg(p.x(), 0, 'g', 4)
                                             .arg(p.y(), 0, 'g', 4));
    });
    dots_[l] = s;
  }
  legend_ = new ChartLegend(chart_->chart(), this);
  auto* form = new QFormLayout();
  form->setContentsMargins(4, 0, 4, 0);
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);  // not 1500 px wide
  form->addRow("Varied value", variation_box_);
  form->addRow("Metric", metric_box_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addLayout(form);
  layout->addWidget(note_);
  layout->addWidget(legend_);
  layout->addWidget(chart_, 1);
  connect(variation_box_, &QComboBox::currentIndexChanged, this, [this] {
    if (!filling_) redraw();
  });
  connect(metric_box_, &QComboBox::currentIndexChanged, this, [this] {
    if (!filling_) redraw();
  });
  connect(chart_, &LiveChart::zoomRequested, chart_, &LiveChart::setXRange);
  connect(chart_, &LiveChart::resetViewRequested, this, [this] { redraw(); });
  clearScatter();
}

void StudyScatter::clearScatter() {
  study_ = nullptr;
  samples_ = nullptr;
  results_ = nullptr;
  filling_ = true;
  variation_box_->clear();
  filling_ = false;
  for (auto* s : dots_) s->clear();
  note_->setText(QString());
  legend_->refresh();
}

void StudyScatter::showResults(const Study& study, const StudySamples& samples,
                               const std::vector<MemberResult>& results, long long grid_point) {
  study_ = &study;
  samples_ = &samples;
  results_ = &results;
  grid_point_ = grid_point;
  const ScatterChoice choice = chooseScatter(study, samples, results, grid_point);
  filling_ = true;
  variation_box_->clear();
  for (const StudyVariation& v : study.variations)
    variation_box_->addItem(fieldLabel(QString::fromStdString(v.field)));
  fitComboPopup(variation_box_);
  variation_box_->setCurrentIndex(choice.variation);
  metric_box_->setCurrentIndex(
      std::max(0, metric_box_->findData(static_cast<qulonglong>(choice.metric))));
  filling_ = false;
  redraw();
  if (choice.variation < 0) note_->setText("This study varies no profile value: nothing to plot.");
  if (choice.variation >= 0) {
    long long ok = 0, ran = 0;
    for (const MemberResult& r : results) {
      if (!r.ran() || r.run / study.members != grid_point) continue;
      ++ran;
      ok += r.level == VerdictLevel::Ok ? 1 : 0;
    }
    const QString why =
        choice.by_failure ? QString(
                                "the metric that best separates the runs that are not OK "
                                "from the OK ones")
        : ok == ran ? QString("every run here is OK, so the RMS error")
                    : QString("no run here is OK, so nothing separates them: the RMS error");
    note_->setText(
        QString::fromUtf8("Shown first: %1 vs %2 — %3; of the varied values it has "
                          "the strongest rank correlation with it (ρ = %4).")
            .arg(fieldLabel(QString::fromStdString(
                     study.variations[static_cast<std::size_t>(choice.variation)].field)),
                 studyMetricLabel(choice.metric), why)
            .arg(choice.correlation, 0, 'f', 2));
  }
}

int StudyScatter::variation() const {
  return variation_box_->currentIndex();
}

std::size_t StudyScatter::shownMetric() const {
  return static_cast<std::size_t>(metric_box_->currentData().toULongLong());
}

QList<QPointF> StudyScatter::points(int level) const {
  return dots_[level]->points();
}

QString StudyScatter::note() const {
  return note_->text();
}

void StudyScatter::redraw() {
  for (auto* s : dots_) s->clear();
  const int v = variation();
  if (!study_ || v < 0) {
    legend_->refresh();
    return;
  }
  const StudyVariation& var = study_->variations[static_cast<std::size_t>(v)];
  const std::size_t k = shownMetric();
  QList<QPointF> pts[3];
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const MemberResult& r : *results_) {
    if (!r.ran() || r.run / study_->members != grid_point_ || std::isnan(r.metrics[k])) continue;
    const double value = samples_->values[static_cast<std::size_t>(r.run % study_->members)]
                                         [static_cast<std::size_t>(v)];
    const double x =
        var.relative && var.nominal != 0.0 ? (value / var.nominal - 1.0) * 100.0 : value;
    const double y = studyMetricDisplayValue(k, r.metrics[k]);
    pts[static_cast<int>(r.level)].append({x, y});
    x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
    y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  }
  int counts[3];
  const char* names[3] = {"OK", "caution", "not OK"};
  for (int l = 0; l < 3; ++l) {
    dots_[l]->replace(pts[l]);
    counts[l] = static_cast<int>(pts[l].size());
    dots_[l]->setName(QString("%1 (%2)").arg(names[l]).arg(counts[l]));
    dots_[l]->setVisible(counts[l] > 0);
  }
  // Axis titles with units: percent of nominal or the field's unit; the metric's display unit.
  const FieldRef ref = findProfileField(study_->base.profile, var.field);
  const QString unit = var.relative ? QString("% of nominal") : prettyUnit(ref.spec.unit);
  chart_->xAxis()->setTitleText(fieldLabel(QString::fromStdString(var.field)) +
                                (unit.isEmpty() ? QString() : " [" + unit + "]"));
  const QString y_unit = studyMetricUnit(k);
  chart_->yAxis()->setTitleText(studyMetricLabel(k) +
                                (y_unit.isEmpty() ? QString() : " [" + y_unit + "]"));
  if (std::isfinite(x_lo)) {
    const double pad_x = std::max(1e-9, 0.05 * (x_hi - x_lo));
    chart_->setXRange(x_lo - pad_x, x_hi + pad_x);
    const double span = y_hi - y_lo;
    const double pad_y = span > 0 ? 0.08 * span : std::max(0.5, 0.1 * std::fabs(y_hi));
    chart_->setYRange(std::max(y_lo >= 0 ? 0.0 : -INFINITY, y_lo - pad_y), y_hi + pad_y);
  }
  legend_->refresh();
}

}  // namespace kjosim::ui
