#include "ui/report/report_identification.h"

#include <QLabel>
#include <cmath>
#include <memory>

#include "ui/identify/identify_results.h"
#include "ui/report/report_sections.h"
#include "ui/widgets/live_chart.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

constexpr double kFitChartHeight_mm = 62.0;
constexpr double kResidualChartHeight_mm = 48.0;

class IdentificationSectionPainter {
  Q_DECLARE_TR_FUNCTIONS(IdentificationSectionPainter)

 public:
  explicit IdentificationSectionPainter(const Profile& profile);
  void draw(ReportPainter& page) const;

 private:
  std::unique_ptr<LiveChart> makeChart(const QString& title) const;
  static void showForPaper(LiveChart* chart, int height_px);
  Profile profile_;
  const IdentificationRecord& record() const { return *profile_.identification; }
  std::unique_ptr<LiveChart> fit_chart_;
  std::unique_ptr<LiveChart> residual_chart_;
};

std::unique_ptr<LiveChart> IdentificationSectionPainter::makeChart(const QString& title) const {
  auto chart = std::make_unique<LiveChart>(title, "i [A]");
  // Laid out and "visible" without a window on screen, so render() paints it as shown.
  chart->setAttribute(Qt::WA_DontShowOnScreen);
  chart->setCompactTimeAxis();  // "20 s" under the ticks: the short residual chart has no row
  const std::vector<std::vector<double>>& trace = record().fit_trace;
  const double t0 = trace.empty() ? record().from_s : trace.front()[0];
  const double t1 = trace.empty() ? record().to_s : trace.back()[0];
  chart->setXRange(t0, std::max(t1, t0 + 1e-3));
  return chart;
}

void IdentificationSectionPainter::showForPaper(LiveChart* chart, int height_px) {
  // After its traces are added: the legend lays out the entries it has when shown.
  prepareForPaper(chart);
  chart->resize(800, height_px);
  chart->show();
}

IdentificationSectionPainter::IdentificationSectionPainter(const Profile& profile)
    : profile_(profile) {
  QList<QPointF> measured, predicted, residual;
  double lo = 0.0, hi = 0.0, r_lo = 0.0, r_hi = 0.0;
  for (const std::vector<double>& row : record().fit_trace) {
    if (row.size() < 3) continue;
    measured.append(QPointF(row[0], row[1]));
    predicted.append(QPointF(row[0], row[2]));
    residual.append(QPointF(row[0], row[1] - row[2]));
    lo = std::min({lo, row[1], row[2]});
    hi = std::max({hi, row[1], row[2]});
    r_lo = std::min(r_lo, row[1] - row[2]);
    r_hi = std::max(r_hi, row[1] - row[2]);
  }
  // The pens are named in a line above the chart: on paper a QLegend laid out off screen lost
  // its second entry.
  fit_chart_ = makeChart(tr("Current over the fitted window (filtered)"));
  const int m = fit_chart_->addTrace(tr("measured"), palette::kBlack, Qt::SolidLine, 1.2, false);
  const int p = fit_chart_->addTrace(tr("predicted by the fit"), palette::kVermillion, Qt::DashLine,
                                     1.2, false);
  fit_chart_->fitY(lo, hi, true, 0.1);
  fit_chart_->setTracePoints(m, measured);
  fit_chart_->setTracePoints(p, predicted);
  showForPaper(fit_chart_.get(), 280);
  residual_chart_ = makeChart(tr("Residual (measured − predicted)"));
  const int r =
      residual_chart_->addTrace(tr("residual"), palette::kBlue, Qt::SolidLine, 1.0, false);
  residual_chart_->fitY(r_lo, r_hi, true, 0.02);
  residual_chart_->setTracePoints(r, residual);
  showForPaper(residual_chart_.get(), 200);
}

void IdentificationSectionPainter::draw(ReportPainter& page) const {
  const IdentificationRecord& id = record();
  page.paragraph(
      tr("This profile's plant values J, B, A and τg were measured from a device recording of "
         "the knee angle and the motor current (a least-squares fit of the model, the patient "
         "relaxed; docs/identification.md), not taken from the population tables. The 95 % "
         "intervals allow for correlated residuals and for what the recording cannot decide "
         "(the current's timing within a sample, the filter's cutoff), not for what the model "
         "lacks (joint stiffness, backlash, a torque constant off its data sheet) or for a "
         "patient who was not relaxed."),
      8.5);
  page.keyValueTable({
      {tr("Recording"), qs(id.recording)},
      {tr("Identified on"), qs(id.date)},
      {tr("Window fitted"),
       fitNumber(id.from_s) + QString::fromUtf8(" – ") + fitNumber(id.to_s) + " s"},
      {tr("Torque constant used"), fitNumber(id.km_Nm_per_A) + " N m/A"},
  });
  page.monospace(tr("Recording fingerprint (SHA-256): %1").arg(qs(id.recording_sha256)), 7.5);

  Profile table = profile_;
  table.overrides = DerivedOverrides{};  // the values the population tables give
  const PlantParameters t = derivePlant(table);
  struct Row {
    const char* name;
    QString symbol;
    double table_value;
    const IdentifiedValue& v;
    const char* unit;
  };
  const Row rows[] = {
      {QT_TR_NOOP("Total inertia about the knee"), "J", t.inertia_kgm2, id.inertia_kgm2,
       "kg m\u00B2"},
      {QT_TR_NOOP("Viscous friction"), "B", t.viscous_Nms_per_rad, id.viscous_Nms_per_rad,
       "N m s/rad"},
      {QT_TR_NOOP("Coulomb friction"), "A", t.coulomb_Nm, id.coulomb_Nm, "N m"},
      {QT_TR_NOOP("Gravity torque amplitude"), QString::fromUtf8("τg"), t.gravity_Nm, id.gravity_Nm,
       "N m"},
  };
  std::vector<QStringList> cells;
  for (const Row& r : rows) {
    cells.push_back({tr(r.name), r.symbol, fitNumber(r.table_value), fitNumber(r.v.value),
                     intervalText(r.v.low, r.v.high), QString::fromUtf8(r.unit)});
  }
  page.subheading(tr("The estimates beside the table values"), 30.0);
  page.table({tr("Quantity"), tr("Symbol"), tr("Table value"), tr("Estimate"), tr("95 % interval"),
              tr("Unit")},
             cells, {0.27, 0.10, 0.14, 0.14, 0.21, 0.14});

  // The numbers as the dialog shows them (fitNumber(), ui/identify): in the language's format.
  page.subheading(tr("The fit"), 30.0);
  page.keyValueTable({
      {tr("R² of the predicted current"), reportFixed(id.r_squared, 4)},
      {tr("Residual RMS"), fitNumber(id.residual_rms_A) + " A"},
      {tr("Condition number (scaled columns)"), fitNumber(id.condition_number)},
      {tr("Filter cutoff (zero-phase low-pass)"), fitNumber(id.filter_cutoff_Hz) + " Hz"},
      {tr("Samples used"), QString::number(id.samples_used)},
      {tr("Samples left out"), tr("%1 (near zero speed, at a stop, saturated, start-up, outside "
                                  "the window, filter edges)")
                                   .arg(id.samples_left_out)},
  });
  if (id.fit_trace.empty()) {
    page.paragraph(tr("The record holds no fit trace: there is no chart to draw."), 8.5);
    return;
  }
  page.ensureSpace(kFitChartHeight_mm + 20.0);  // the words stay with their chart
  page.paragraph(tr("The current the model predicts with these estimates (vermillion, dashed) "
                    "over the measured one (black), and the residual under it, both in A after "
                    "the fit's zero-phase low-pass."),
                 8.5);
  page.drawWidget(fit_chart_.get(), kFitChartHeight_mm);
  page.drawWidget(residual_chart_.get(), kResidualChartHeight_mm);
}

}  // namespace

QString identificationSectionTitle() {
  return QCoreApplication::translate("IdentificationSectionPainter",
                                     "Identification of the plant from a recording");
}

std::optional<ReportSection> identificationReportSection(const Profile& profile) {
  if (!profile.identification) return std::nullopt;
  auto painter = std::make_shared<IdentificationSectionPainter>(profile);
  return ReportSection{identificationSectionTitle(),
                       [painter](ReportPainter& page) { painter->draw(page); }};
}

}  // namespace kjosim::ui
