// The live run metrics of docs/model.md §5 beside the charts, in display units (angles in degrees).
// metricRows() is the single formatting of a RunMetrics, shared with the comparison table so
// both always agree with each other and with a headless run.
//
// UI thread only.
#pragma once

#include <QHash>
#include <QList>
#include <QString>
#include <QWidget>
#include <limits>
#include <vector>

#include "engine/run/metrics.h"
#include "ui/run/chart_table.h"

class QFontMetrics;
class QLabel;

namespace kjosim::ui {

struct MetricRow {
  QString key;    // stable id, e.g. "rms_error"
  QString label;  // "RMS error"
  QString value;  // "0.412 °"
  QString help;   // tooltip: what it measures
  // For marking the better run in the comparison table: the value compared (NaN: not
  // comparable, e.g. the Ts bound, which is a promise, not a performance) and its direction.
  double number = std::numeric_limits<double>::quiet_NaN();
  bool lower_is_better = true;
  QString plain = {};    // the therapist's name: "Motor buzz (chattering)"
  QString meaning = {};  // what it means for the patient (the panel's tooltips add it to `help`)
};

/// The metrics as display rows, in a fixed order; every row has its plain name and meaning.
QList<MetricRow> metricRows(const RunMetrics& metrics);
/// The clinical view's rows: the errors in degrees, the motor's peak effort in % of the drive's
/// limit i_max_A, the time at that limit, the buzz and the time against a stop, each named in
/// plain words (MetricRow::plain) with what it means for the patient first in its tooltip.
QList<MetricRow> clinicalMetricRows(const RunMetrics& metrics, double i_max_A);
/// Where the verdict judges from (the one source: verdict.startup_end_s), as the metrics panel
/// and the report print it: "Judged from (end of the approach)" / "Judged from (after
/// start-up)", "3.000 s".
MetricRow judgedFromRow(const Verdict& verdict);

class MetricsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MetricsPanel(QWidget* parent = nullptr);
  void showMetrics(const RunMetrics& metrics, double sim_time_s, const QString& status);
  void clear(const QString& status);
  /// Text shown for a metric key (tests compare it with a headless run).
  QString value(const QString& key) const;
  /// The clinical view's text for a clinicalMetricRows() key ("peak_effort": "45 %").
  QString clinicalValue(const QString& key) const;
  /// The drive's current limit the clinical rows give the motor's effort against.
  void setCurrentLimit_A(double i_max_A) { i_max_A_ = i_max_A; }
  /// The clinical view shows clinicalMetricRows() (plain words); the engineering view what the
  /// verdict judges and every metric of metricRows(). Both stay filled.
  void setChartView(ChartView view);
  ChartView chartView() const { return view_; }
  /// Only the simulated time (every frame: the same time as the tool bar's readout).
  void showTime(double sim_time_s);
  /// The "Simulated time" value shown ("3.210 s").
  QString timeText() const;
  /// What the verdict leaves out, as the row shows it: its name ("Judged from (end of the
  /// approach)" or "Judged from (after start-up)") and its time ("3.000 s").
  QString judgedFromLabel() const;
  QString judgedFromText() const;
  /// The judged values first, under "What the verdict judges" (the verdict's summary: max
  /// |error|, peak current, time at the current limit, chattering after the start-up, with their
  /// limits); the whole run's rows follow under "Whole run (... not judged)".
  QString judgedValuesText() const;
  /// A note after the status, e.g. "previous setup — press Start" while the tabs show another
  /// setup than the run's ("" clears it; previous_run_mark.h).
  void setStaleNote(const QString& note);
  /// The status line as shown, as plain text ("Live metrics · Finished · …").
  QString statusText() const;
  /// The value labels (tests check that no value is cut).
  QList<QLabel*> valueLabels() const { return values_.values(); }
  /// Width of the value column: the widest value a day-long run prints, in this font.
  static int valueWidth_px(const QFontMetrics& fm);
  /// Width of the clinical view's value column: its rows' widest values, narrower.
  static int clinicalValueWidth_px(const QFontMetrics& fm);

 private:
  void showStatus();
  void setTips(const QList<MetricRow>& rows, const QHash<QString, QLabel*>& values);
  QLabel* status_ = nullptr;
  ChartView view_ = ChartView::Engineering;
  double i_max_A_ = 0.0;
  std::vector<QWidget*> engineering_widgets_, clinical_widgets_;
  QHash<QString, QLabel*> clinical_values_;
  QHash<const QLabel*, QLabel*> tips_;  // value label -> its name label (same tooltip)
  QString status_words_;  // the run's state and controller ("Finished · FFOASMC, …")
  QString stale_note_;
  QLabel* time_ = nullptr;
  QLabel* judged_label_ = nullptr;  // the verdict's start-up (model.md §9.2)
  QLabel* judged_ = nullptr;
  QLabel* judged_values_ = nullptr;  // the verdict's summary: what it judges, with the limits
  QHash<QString, QLabel*> values_;
};

}  // namespace kjosim::ui
