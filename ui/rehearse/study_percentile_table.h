// The study's metric percentiles as a table: one row per metric the metrics panel shows, columns
// metric / p5 / median / p95 / max over every run of the study (the metric's name wraps, so the
// table fits the ~400 px side pane; "(180 of 200 runs)" is added when not every run has a value).
// The numbers are summary.json's (the engine's metricPercentiles(), nearest rank) and each cell is
// printed by metricRows(), the metrics panel's one formatter, so a cell reads exactly as the
// panel prints that value for a single run.
//
// Also here: which metrics-panel row shows which members.csv metric column, and a metric in its
// display unit (angles in degrees), shared with the scatter.
//
// UI thread only (the free functions: any thread).
#pragma once

#include <QString>
#include <QTableWidget>
#include <array>
#include <vector>

#include "engine/study/study.h"

namespace kjosim::ui {

/// A members.csv metric column (kStudyMetricNames index) and the metricRows() key printing it.
struct StudyMetricRow {
  std::size_t metric;
  QString row_key;
};
/// In metricRows() order; the columns the metrics panel does not show are left out.
const std::vector<StudyMetricRow>& studyMetricRows();
/// The metricRows() label of a metric column ("RMS error"); the column name if it has none.
QString studyMetricLabel(std::size_t metric);
/// The display unit of a metric column ("°" for *_rad, "A", "s", "A/s", "A²·s", "" for counts).
QString studyMetricUnit(std::size_t metric);
/// A metric value in its display unit (rad -> degrees, as the charts and the panel show angles).
double studyMetricDisplayValue(std::size_t metric, double value);

class StudyPercentileTable : public QTableWidget {
  Q_OBJECT

 public:
  explicit StudyPercentileTable(QWidget* parent = nullptr);
  /// Percentiles over every run of the study (as summary.json).
  void showResults(const Study& study, const std::vector<MemberResult>& results);
  void clearResults();
  /// Row of a metric column, -1 if not shown (tests).
  int rowOf(std::size_t metric) const;

  /// Columns.
  enum Column { Metric, P5, P50, P95, Max };
  /// Each number cell also holds the engine's value (SI, as in summary.json) in this role; the
  /// Metric cell holds the number of runs with a value.
  static constexpr int kValueRole = Qt::UserRole + 1;

 private:
  /// The metric names; counts (per metric column) and runs add "(n of N runs)" where n < N.
  void setLabels(const std::array<std::size_t, kStudyMetricNames.size()>* counts, long long runs);
};

}  // namespace kjosim::ui
