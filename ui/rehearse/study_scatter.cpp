#include "ui/rehearse/study_scatter.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineSeries>
#include <QScatterSeries>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/study/study_stats.h"
#include "ui/rehearse/study_percentile_table.h"
#include "ui/widgets/chart_legend.h"
#include "ui/widgets/combo_fit.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/live_chart.h"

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

/// The metric column a verdict reason kind is about (verdict.h's ids), or npos for a kind no
/// column measures (an abort, a run that could not be built or ended within start-up).
std::size_t metricOfKind(const std::string& kind) {
  if (kind == "current_limit") return metricIndex("saturation_time_s");
  if (kind == "current") return metricIndex("peak_current_A");
  if (kind == "error") return metricIndex("max_error_after_reach_rad");
  if (kind == "chattering" || kind == "chattering_burst")
    return metricIndex("chattering_index_A_per_s");
  if (kind == "stop_contact") return metricIndex("stop_contact_time_s");
  return std::string::npos;
}

/// The check's name in words, for the caption.
QString checkWords(std::size_t k) {
  const std::string_view n = kStudyMetricNames[k];
  if (n == "saturation_time_s") return "time at the current limit";
  if (n == "peak_current_A") return "peak current";
  if (n == "max_error_after_reach_rad") return "tracking error";
  if (n == "chattering_index_A_per_s") return "chattering";
  if (n == "stop_contact_time_s") return "time at a mechanical stop";
  return studyMetricLabel(k);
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
  // The check the runs fail most often (what decides their verdict); a tie goes to the first of
  // failureMetrics().
  std::vector<long long> failing(kStudyMetricNames.size(), 0);
  for (const MemberResult* r : runs) {
    if (r->level == VerdictLevel::Ok) continue;
    if (const std::size_t k = metricOfKind(r->kind); k != std::string::npos) ++failing[k];
  }
  for (std::size_t k : failureMetrics()) {
    if (failing[k] > c.failing) c.failing = failing[k], c.metric = k, c.by_failure = true;
  }
  const bool some_fail = std::any_of(runs.begin(), runs.end(),
                                     [](const auto* r) { return r->level != VerdictLevel::Ok; });
  const bool some_pass = std::any_of(runs.begin(), runs.end(),
                                     [](const auto* r) { return r->level == VerdictLevel::Ok; });
  // A check whose whole-run value is the same for every run (peak current at i_max during the
  // start-up) cannot show anything: then the metric that separates best.
  if (c.by_failure) {
    double lo = INFINITY, hi = -INFINITY;
    for (const MemberResult* r : runs) {
      if (std::isnan(r->metrics[c.metric])) continue;
      lo = std::min(lo, r->metrics[c.metric]), hi = std::max(hi, r->metrics[c.metric]);
    }
    if (!(hi - lo > 1e-9 * std::max(1.0, std::fabs(hi)))) {
      c.flat_metric = c.metric;
      c.by_failure = false;
      c.metric = metricIndex("rms_error_rad");
    }
  }
  if (!c.by_failure && some_fail && some_pass) {
    // Failing for reasons no column measures (aborts): the metric that tells them apart best.
    double best = 0.5;
    for (std::size_t k : failureMetrics()) {
      const double auc = failureSeparation(runs, k);
      if (auc > best + 1e-12) best = auc, c.metric = k, c.separating = true;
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

double scatterLimit(const Study& st, std::size_t k) {
  const ClinicalLimits& L = st.base.profile.clinical;
  const std::string_view n = kStudyMetricNames[k];
  if (n == "saturation_time_s") return L.max_current_limit_time_s;
  if (n == "peak_current_A") return 0.01 * L.max_current_percent * st.base.profile.drive.i_max_A;
  if (n == "max_error_after_reach_rad") return L.max_error_deg;  // shown in degrees
  if (n == "chattering_index_A_per_s") return L.max_chattering_A_per_s;
  if (n == "stop_contact_time_s") return L.max_stop_contact_s;
  return std::numeric_limits<double>::quiet_NaN();
}

StudyScatter::StudyScatter(QWidget* parent) : QWidget(parent) {
  variation_box_ = new QComboBox(this);
  variation_box_->setObjectName("scatterVariation");
  variation_box_->setToolTip(tr("The varied value on the horizontal axis"));
  metric_box_ = new QComboBox(this);
  metric_box_->setObjectName("scatterMetric");
  metric_box_->setToolTip(tr("The metric on the vertical axis"));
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
  chart_ = new LiveChart(tr("Runs by their verdict"), QString(), this);
  const QColor colours[3] = {palette::kBlue, palette::kOrange, palette::kVermillion};
  const QString names[3] = {tr("OK"), tr("caution"), tr("not OK")};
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
      QToolTip::showText(QCursor::pos(), QString("%1 · x = %L2, y = %L3")
                                             .arg(dots_[l]->name())
                                             .arg(p.x(), 0, 'g', 4)
                                             .arg(p.y(), 0, 'g', 4));
    });
    dots_[l] = s;
  }
  limit_line_ = chart_->addHorizontalLine(0.0, tr("limit"), palette::kVermillion, true);
  legend_ = new ChartLegend(chart_->chart(), this);
  auto* form = new QFormLayout();
  form->setContentsMargins(4, 0, 4, 0);
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);  // not 1500 px wide
  form->addRow(tr("Varied value"), variation_box_);
  form->addRow(tr("Metric"), metric_box_);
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
  chart_->setSeriesVisible(limit_line_, false);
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
  if (choice.variation < 0)
    note_->setText(tr("This study varies no profile value: nothing to plot."));
  if (choice.variation >= 0) {
    long long ok = 0, ran = 0;
    for (const MemberResult& r : results) {
      if (!r.ran() || r.run / study.members != grid_point) continue;
      ++ran;
      ok += r.level == VerdictLevel::Ok ? 1 : 0;
    }
    const QString metric = studyMetricLabel(choice.metric);
    const QString variation = fieldLabel(
        QString::fromStdString(study.variations[static_cast<std::size_t>(choice.variation)].field));
    QString why;
    if (choice.by_failure) {
      why = tr("Shown first: %1, the check the runs fail most often here (the first "
               "reason of %2 of the %3 runs that are not fully OK, out of %4).")
                .arg(checkWords(choice.metric))
                .arg(choice.failing)
                .arg(ran - ok)
                .arg(ran);
      const std::string_view n = kStudyMetricNames[choice.metric];
      if (n == "chattering_index_A_per_s" || n == "peak_current_A" || n == "saturation_time_s")
        why +=
            tr(" The dots are over the whole run, start-up included; the verdict compares the "
               "line with the values after the start-up (and chattering per second too), so a "
               "dot below the line may still be a caution.");
      if (n == "max_error_after_reach_rad")
        why +=
            tr(" The dots are from the reaching time on; the verdict judges from the end of "
               "the start-up.");
    } else if (choice.separating) {
      why = tr("Shown first: %1, the metric that best tells the runs that are not OK from "
               "the OK ones.")
                .arg(metric);
      if (choice.flat_metric != std::string::npos)
        why += tr(" (The check failed most often, %1, has the same whole-run value in "
                  "every run: nothing to plot.)")
                   .arg(checkWords(choice.flat_metric));
    } else {
      why = ok == ran ? tr("Every run here is fully OK: shown first, the RMS error.")
                      : tr("Shown first: the RMS error (no measured check failed).");
    }
    note_->setText(why + tr(" Across: %1, the varied value most closely related "
                            "to it (rank correlation ρ = %L2).")
                             .arg(variation)
                             .arg(choice.correlation, 0, 'f', 2));
  }
}

double StudyScatter::limitShown() const {
  return limit_line_->isVisible() && !limit_line_->points().isEmpty()
             ? limit_line_->points().front().y()
             : std::numeric_limits<double>::quiet_NaN();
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
  const QString names[3] = {tr("OK"), tr("caution"), tr("not OK")};
  for (int l = 0; l < 3; ++l) {
    dots_[l]->replace(pts[l]);
    counts[l] = static_cast<int>(pts[l].size());
    dots_[l]->setName(QString("%1 (%2)").arg(names[l]).arg(counts[l]));
    dots_[l]->setVisible(counts[l] > 0);
  }
  // Axis titles with units: percent of nominal or the field's unit; the metric's display unit.
  const FieldRef ref = findProfileField(study_->base.profile, var.field);
  const QString unit = var.relative ? tr("% of nominal") : prettyUnit(ref.spec.unit);
  chart_->xAxis()->setTitleText(fieldLabel(QString::fromStdString(var.field)) +
                                (unit.isEmpty() ? QString() : " [" + unit + "]"));
  const QString y_unit = studyMetricUnit(k);
  chart_->yAxis()->setTitleText(studyMetricLabel(k) +
                                (y_unit.isEmpty() ? QString() : " [" + y_unit + "]"));
  // The verdict's limit of this metric, kept in view.
  const double limit = scatterLimit(*study_, k);
  chart_->setSeriesVisible(limit_line_, std::isfinite(limit));
  if (std::isfinite(limit)) {
    chart_->setHorizontalLine(limit_line_, limit);
    limit_line_->setName(tr("limit %L1%2")
                             .arg(limit, 0, 'g', 4)
                             .arg(y_unit.isEmpty()
                                      ? QString()
                                      : (y_unit == QString::fromUtf8("°") ? "" : " ") + y_unit));
    if (std::isfinite(y_hi)) y_hi = std::max(y_hi, limit), y_lo = std::min(y_lo, limit);
  }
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
