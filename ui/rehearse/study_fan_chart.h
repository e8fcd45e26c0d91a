// A fan chart of a study: per envelope time bin (study.h, StudyEnvelope) the median and the
// 5-95 % band of one signal over the runs of one grid point, drawn over the nominal run (member
// 0, the base scenario itself). The chart is the app's LiveChart (same axes, fonts, grid, tick
// labels and wrapping legend as the run charts); the band is a QAreaSeries, the median and the
// nominal run are traces. Each band point sits at the middle of its bin (the bin's value is the
// peak each run saw in it, so a short spike is not averaged away).
//
// Angle error in degrees (as every chart of the app shows angles), current in A with the drive's
// ±i_max as reference lines, time in s. Drag zooms time, double-click shows the whole run.
//
// UI thread only.
#pragma once

#include <QList>
#include <QPointF>
#include <QWidget>

#include "engine/study/study.h"

class QAreaSeries;
class QLineSeries;

namespace kjosim::ui {

class ChartLegend;
class LiveChart;

class StudyFanChart : public QWidget {
  Q_OBJECT

 public:
  /// A row of the signal table that the envelope keeps (kEnvelopeSignals): Error or Current.
  using Signal = kjosim::Signal;
  explicit StudyFanChart(Signal signal, QWidget* parent = nullptr);

  /// The band and median of grid point `grid_point`; i_max_A: the drive's limit (current chart);
  /// startup_s: the error scale is fitted to the run after it (the start is drawn, clipped).
  void showEnvelope(const Study& study, const StudyEnvelope& envelope, long long grid_point,
                    double i_max_A, double startup_s);
  /// The nominal run's line (display units: ° or A), in time order. Empty: not (yet) known.
  void showNominal(QList<QPointF> points);
  void clearChart();
  void setTimeRange(double t0_s, double t1_s);

  // What is drawn (display units), for tests.
  QList<QPointF> bandLower() const { return lower_; }
  QList<QPointF> bandUpper() const { return upper_; }
  QList<QPointF> median() const { return median_; }
  QList<QPointF> nominal() const { return nominal_; }
  LiveChart* chart() const { return chart_; }
  ChartLegend* legend() const { return legend_; }

 signals:
  void zoomRequested(double t0_s, double t1_s);
  void resetViewRequested();

 private:
  void fitScale();
  Signal signal_;
  LiveChart* chart_ = nullptr;
  ChartLegend* legend_ = nullptr;
  QAreaSeries* band_ = nullptr;
  QLineSeries* band_lower_ = nullptr;
  QLineSeries* band_upper_ = nullptr;
  int median_trace_ = -1, nominal_trace_ = -1;
  QLineSeries* plus_limit_ = nullptr;
  QLineSeries* minus_limit_ = nullptr;
  QList<QPointF> lower_, upper_, median_, nominal_;
  double duration_s_ = 1.0, startup_s_ = 0.0, i_max_A_ = 8.0;
};

}  // namespace kjosim::ui
