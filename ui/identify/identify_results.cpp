#include "ui/identify/identify_results.h"

#include <QCoreApplication>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/identify/trace_points.h"
#include "ui/widgets/live_chart.h"
#include "ui/widgets/phrase_text.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

/// The profile's value of each parameter, in the fit's order (J, B, A, tau_g).
std::array<double, 4> profileValues(const Profile& profile) {
  const PlantParameters d = derivePlant(profile);
  return {d.inertia_kgm2, d.viscous_Nms_per_rad, d.coulomb_Nm, d.gravity_Nm};
}

void fitYToPoints(LiveChart* chart, const QList<QPointF>& a, const QList<QPointF>& b,
                  bool symmetric) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const QList<QPointF>* points : {&a, &b}) {
    for (const QPointF& p : *points) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
  }
  if (std::isfinite(lo)) chart->fitY(lo, hi, symmetric, 0.1);
}

}  // namespace

QString identifyText(const std::string& english) {
  return engineText(english, identifyTemplates());
}

QString fitNumber(double v) {
  if (!std::isfinite(v)) return QString::fromUtf8("—");
  QString text = QLocale().toString(v, 'g', 4);  // the language's decimal mark ("0,3125")
  if (text.startsWith('-')) text.replace(0, 1, QString::fromUtf8("\u2212"));
  return text;
}

QString intervalText(double low, double high) {
  return fitNumber(low) + QString::fromUtf8(" … ") + fitNumber(high);
}

QString fitFiguresText(const PlantFit& fit) {
  QStringList left_out;
  for (int r = 0; r < static_cast<int>(LeftOut::Count); ++r) {
    const long long n = fit.left_out[static_cast<std::size_t>(r)];
    if (n > 0) {
      const Phrase count{leftOutCountTemplate(static_cast<LeftOut>(r)),
                         {numberArg(static_cast<double>(n), NumberStyle::Fixed, 0)}};
      left_out << localText(count, count.english());
    }
  }
  return QCoreApplication::translate(
             "IdentifyResults",
             "R² %1 · residual RMS %2 A · condition number %3 · cutoff %4 Hz (motion "
             "bandwidth %5 Hz) · window %6–%7 s\nSamples: %8 used of %9; left out: %10")
      .arg(QLocale().toString(fit.r_squared, 'f', 4), fitNumber(fit.residual_rms_A),
           fitNumber(fit.condition_number), fitNumber(fit.cutoff_Hz),
           fitNumber(fit.motion_bandwidth_Hz), fitNumber(fit.from_s), fitNumber(fit.to_s))
      .arg(fit.samples_used)
      .arg(fit.samples_total)
      .arg(left_out.isEmpty() ? QCoreApplication::translate("IdentifyResults", "none")
                              : left_out.join(", "));
}

IdentifyResults::IdentifyResults(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(6);
  refusal_ = new QLabel(this);
  refusal_->setObjectName("fitRefusal");
  refusal_->setWordWrap(true);
  refusal_->setTextFormat(Qt::PlainText);
  refusal_->setStyleSheet("color: #aa3c00; font-weight: bold;");
  layout->addWidget(refusal_);

  table_ = new QTableWidget(4, 5, this);
  table_->setObjectName("fitTable");
  table_->setHorizontalHeaderLabels(
      {"", tr("This profile"), tr("Estimate"), tr("95 % interval"), tr("Unit")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->setFocusPolicy(Qt::NoFocus);
  table_->setWordWrap(false);  // a wrapped interval read as three numbers
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  layout->addWidget(table_);

  figures_ = new QLabel(this);
  figures_->setObjectName("fitFigures");
  figures_->setWordWrap(true);
  figures_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(figures_);
  warnings_ = new QLabel(this);
  warnings_->setObjectName("fitWarnings");
  warnings_->setWordWrap(true);
  warnings_->setStyleSheet("color: #8a6d00;");
  layout->addWidget(warnings_);

  fit_chart_ = new LiveChart(tr("Current: measured and predicted (filtered)"), "i [A]", this);
  fit_chart_->setObjectName("fitChart");
  fit_chart_->setMinimumHeight(160);
  measured_ = fit_chart_->addTrace(tr("measured"), palette::kBlack, Qt::SolidLine, 1.2);
  predicted_ =
      fit_chart_->addTrace(tr("predicted by the fit"), palette::kVermillion, Qt::DashLine, 1.2);
  residual_chart_ = new LiveChart(tr("Residual (measured − predicted)"), "i [A]", this);
  residual_chart_->setObjectName("residualChart");
  residual_chart_->setMinimumHeight(110);
  residual_ = residual_chart_->addTrace(tr("residual"), palette::kBlue, Qt::SolidLine, 1.0, false);
  // "20 s" under the ticks, no title row: the residual chart is too short for both.
  for (LiveChart* c : {fit_chart_, residual_chart_}) c->setCompactTimeAxis();
  layout->addWidget(fit_chart_, 3);
  layout->addWidget(residual_chart_, 2);
  clear();
}

void IdentifyResults::clear() {
  refusal_->clear();
  refusal_->hide();
  table_->clearContents();
  table_->setEnabled(false);
  figures_->setText(tr("Press Fit to identify the plant from the window of the recording."));
  warnings_->hide();
  for (LiveChart* c : {fit_chart_, residual_chart_}) c->setEnabled(false);
  fit_chart_->setTracePoints(measured_, {});
  fit_chart_->setTracePoints(predicted_, {});
  residual_chart_->setTracePoints(residual_, {});
}

void IdentifyResults::showOutcome(const IdentifyOutcome& outcome, const Profile& profile) {
  clear();
  if (!outcome.fit) {
    refusal_->setText(outcome.refusal == "cancelled"
                          ? tr("The fit was cancelled.")
                          : tr("No fit: %1").arg(identifyText(outcome.refusal)));
    refusal_->show();
    figures_->clear();
    return;
  }
  const PlantFit& fit = *outcome.fit;
  const std::array<double, 4> current = profileValues(profile);
  table_->setEnabled(true);
  for (int r = 0; r < 4; ++r) {
    const ParameterFit& p = fit.parameters[static_cast<std::size_t>(r)];
    const QStringList cells = {QString::fromUtf8(p.symbol),
                               fitNumber(current[static_cast<std::size_t>(r)]), fitNumber(p.value),
                               intervalText(p.low, p.high), QString::fromUtf8(p.unit)};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setTextAlignment(c == 0 || c == 4 ? Qt::AlignLeft | Qt::AlignVCenter
                                              : Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  }
  table_->resizeRowsToContents();
  int height = table_->horizontalHeader()->height() + 2 * table_->frameWidth();
  for (int r = 0; r < 4; ++r) height += table_->rowHeight(r);
  table_->setFixedHeight(height + (table_->horizontalScrollBar()->isVisible()
                                       ? table_->horizontalScrollBar()->height()
                                       : 0));
  figures_->setText(fitFiguresText(fit));
  QStringList warnings;
  for (const std::string& w : fit.warnings) warnings << QString::fromUtf8("⚠ ") + identifyText(w);
  warnings_->setText(warnings.join('\n'));
  warnings_->setVisible(!warnings.isEmpty());

  // The residual where the fit used the row (its prediction is NaN elsewhere).
  std::vector<double> residual(fit.t_s.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < residual.size() && k < fit.predicted_A.size(); ++k)
    residual[k] = fit.measured_A[k] - fit.predicted_A[k];
  const double t0 = fit.from_s, t1 = std::max(fit.to_s, fit.from_s + 1e-3);
  for (LiveChart* c : {fit_chart_, residual_chart_}) {
    c->setEnabled(true);
    c->setXRange(t0, t1);
  }
  const int columns = std::max(fit_chart_->plotColumns(), 400);
  const QList<QPointF> measured = tracePoints(fit.t_s, fit.measured_A, t0, t1, columns);
  const QList<QPointF> predicted = tracePoints(fit.t_s, fit.predicted_A, t0, t1, columns);
  const QList<QPointF> res = tracePoints(fit.t_s, residual, t0, t1, columns);
  fitYToPoints(fit_chart_, measured, predicted, true);
  fitYToPoints(residual_chart_, res, {}, true);
  fit_chart_->setTracePoints(measured_, measured);
  fit_chart_->setTracePoints(predicted_, predicted);
  residual_chart_->setTracePoints(residual_, res);
}

}  // namespace kjosim::ui
