// The live run metrics of SPEC §5 beside the charts, in display units (angles in degrees).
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

#include "kjosim/metrics.h"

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

class MetricsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MetricsPanel(QWidget* parent = nullptr);
  void showMetrics(const RunMetrics& metrics, double sim_time_s, const QString& status);
  void clear(const QString& status);
  /// Text shown for a metric key (tests compare it with a headless run).
  QString value(const QString& key) const;

 private:
  QLabel* status_ = nullptr;
  QLabel* time_ = nullptr;
  QHash<QString, QLabel*> values_;
};

}  // namespace kjosim::ui
