// The scatter of a study: one point per run of a grid point, a varied profile value (x) against
// a metric (y), coloured by the run's verdict (OK blue, caution orange, not OK vermillion:
// the verdict banner's Okabe-Ito colours).
//
// What it shows first (chooseScatter(), documented in docs/gui.md "Study results"):
//  - the metric: the check the most runs fail (the kind of their verdict's first reason:
//    time at the current limit, peak current, tracking error after reaching, chattering, time
//    at a stop), with its limit as a line; when the failing runs fail for no measured check
//    (aborts) the metric with the largest rank separation (Mann-Whitney AUC) between failing
//    and OK runs; when every run is OK, the RMS error;
//  - the variation: the one with the largest |Spearman rank correlation| with that metric.
// Both can be changed in the two drop-downs above the chart.
//
// x is in percent of the nominal value for a ±percent variation, else in the field's unit.
//
// UI thread only (chooseScatter: any thread).
#pragma once

#include <QWidget>
#include <string>
#include <vector>

#include "engine/study/study.h"

class QComboBox;
class QLabel;
class QLineSeries;
class QScatterSeries;

namespace kjosim::ui {

class ChartLegend;
class LiveChart;

struct ScatterChoice {
  int variation = -1;       // index into Study::variations; -1: the study varies nothing
  std::size_t metric = 0;   // kStudyMetricNames index
  double correlation = 0;   // Spearman's rho of the variation with the metric (NaN: undefined)
  bool by_failure = false;  // the metric is the check the most runs fail (`failing` of them)
  long long failing = 0;    // runs whose first reason is that check
  bool separating = false;  // no check measured: the metric separating failing runs best
  // The check failed most often when its value is the same in every run (npos otherwise).
  std::size_t flat_metric = std::string::npos;
};
/// The metric's limit in display units (the profile's clinical limits: the verdict's), or NaN
/// for a metric the verdict does not judge.
double scatterLimit(const Study& study, std::size_t metric);
ScatterChoice chooseScatter(const Study& study, const StudySamples& samples,
                            const std::vector<MemberResult>& results, long long grid_point);
/// Spearman's rho of variation v with metric column k over the runs of a grid point.
double scatterCorrelation(const Study& study, const StudySamples& samples,
                          const std::vector<MemberResult>& results, long long grid_point, int v,
                          std::size_t metric);

class StudyScatter : public QWidget {
  Q_OBJECT

 public:
  explicit StudyScatter(QWidget* parent = nullptr);
  /// Keeps pointers to the data until the next call or clearScatter(); the owner keeps them.
  void showResults(const Study& study, const StudySamples& samples,
                   const std::vector<MemberResult>& results, long long grid_point);
  void clearScatter();

  /// What is shown (tests).
  int variation() const;
  std::size_t shownMetric() const;  // not metric(): QWidget::metric(PaintDeviceMetric) is virtual
  QComboBox* variationBox() const { return variation_box_; }
  QComboBox* metricBox() const { return metric_box_; }
  /// Points per verdict level (0 OK, 1 caution, 2 not OK), display units.
  QList<QPointF> points(int level) const;
  LiveChart* chart() const { return chart_; }
  QString note() const;
  /// The limit line shown (NaN: none, the metric is not judged).
  double limitShown() const;

 private:
  void redraw();
  const Study* study_ = nullptr;
  const StudySamples* samples_ = nullptr;
  const std::vector<MemberResult>* results_ = nullptr;
  long long grid_point_ = 0;
  QComboBox* variation_box_ = nullptr;
  QComboBox* metric_box_ = nullptr;
  QLabel* note_ = nullptr;
  LiveChart* chart_ = nullptr;
  ChartLegend* legend_ = nullptr;
  QScatterSeries* dots_[3] = {nullptr, nullptr, nullptr};
  QLineSeries* limit_line_ = nullptr;
  bool filling_ = false;
};

}  // namespace kjosim::ui
