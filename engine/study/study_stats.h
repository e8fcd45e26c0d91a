// Statistics over a study's results (study.h) that the GUI shows beside the CLI's files: the
// percentile rule of summary.json, a metrics row back as RunMetrics (so the GUI formats it with
// the one formatter it has), and the rank correlation used to pick what matters most.
//
// Plain functions of plain data: any thread.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/run/metrics.h"
#include "engine/study/study.h"

namespace kjosim {

/// Nearest-rank percentile (p in [0, 100]) of values (not empty): the value of rank
/// max(1, ceil(p/100 n)) in ascending order. The rule of summary.json (study_io.h).
double nearestRankPercentile(std::vector<double> values, double percent);

/// p5/p50/p95/max of one metric column (kStudyMetricNames index) over the runs that ran,
/// absent (NaN) values left out, as summary.json's "metrics" object. grid_point >= 0: only the
/// runs at that grid point. count = 0: no value; the numbers are then NaN.
struct MetricPercentiles {
  std::size_t count = 0;
  double p5 = 0.0, p50 = 0.0, p95 = 0.0, max = 0.0;
};
MetricPercentiles metricPercentiles(const Study& study, const std::vector<MemberResult>& results,
                                    std::size_t metric, long long grid_point = -1);

/// A members.csv metrics row (MemberResult::metrics) as RunMetrics: the inverse of resultOf()
/// for the metric fields (NaN -> absent); verdict, notes and final_psi are left empty.
RunMetrics runMetricsOf(const std::array<double, kStudyMetricNames.size()>& metrics);

/// Ranks 1..n of values in ascending order, ties given the mean of their ranks.
std::vector<double> averageRanks(const std::vector<double>& values);

/// Spearman's rank correlation of x and y (same length; average ranks for ties): in [-1, 1],
/// NaN when fewer than 3 pairs or either is constant.
double rankCorrelation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace kjosim
