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

#include "engine/run/metrics.h"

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
};

/// The metrics as display rows, in a fixed order.
QList<MetricRow> metricRows(const RunMetrics& metrics);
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

 private:
  void showStatus();
  QLabel* status_ = nullptr;
  QString status_words_;  // the run's state and controller ("Finished · FFOASMC, …")
  QString stale_note_;
  QLabel* time_ = nullptr;
  QLabel* judged_label_ = nullptr;  // the verdict's start-up (model.md §9.2)
  QLabel* judged_ = nullptr;
  QLabel* judged_values_ = nullptr;  // the verdict's summary: what it judges, with the limits
  QHash<QString, QLabel*> values_;
};

}  // namespace kjosim::ui
