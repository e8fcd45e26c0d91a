#include "engine/study/study_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace kjosim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::optional<double> present(double v) {
  return std::isnan(v) ? std::nullopt : std::optional<double>(v);
}

}  // namespace

std::vector<double> averageRanks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double mean = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = mean;
    i = j + 1;
  }
  return rank;
}

double nearestRankPercentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto rank = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size()))));
  return v[std::min(rank, v.size()) - 1];
}

MetricPercentiles metricPercentiles(const Study& study, const std::vector<MemberResult>& results,
                                    std::size_t metric, long long grid_point) {
  std::vector<double> v;
  for (const MemberResult& r : results) {
    if (!r.ran() || (grid_point >= 0 && r.run / study.members != grid_point)) continue;
    if (!std::isnan(r.metrics[metric])) v.push_back(r.metrics[metric]);
  }
  MetricPercentiles out;
  out.count = v.size();
  if (v.empty()) {
    out.p5 = out.p50 = out.p95 = out.max = kNaN;
    return out;
  }
  out.p5 = nearestRankPercentile(v, 5);
  out.p50 = nearestRankPercentile(v, 50);
  out.p95 = nearestRankPercentile(v, 95);
  out.max = *std::max_element(v.begin(), v.end());
  return out;
}

RunMetrics runMetricsOf(const std::array<double, kStudyMetricNames.size()>& m) {
  // The order of kStudyMetricNames (and of resultOf()).
  RunMetrics r;
  r.rms_error_rad = m[0];
  r.max_error_rad = m[1];
  r.rms_error_after_reach_rad = present(m[2]);
  r.max_error_after_reach_rad = present(m[3]);
  r.reaching_time_s = present(m[4]);
  r.ts_bound_s = present(m[5]);
  r.peak_current_A = m[6];
  r.current_sq_integral_A2s = m[7];
  r.saturation_time_s = m[8];
  r.saturation_events = std::isnan(m[9]) ? 0 : static_cast<long long>(m[9]);
  r.stop_contact_time_s = m[10];
  r.stop_contact_events = std::isnan(m[11]) ? 0 : static_cast<long long>(m[11]);
  r.chattering_index_A_per_s = m[12];
  r.steps = std::isnan(m[13]) ? 0 : static_cast<long long>(m[13]);
  r.duration_s = m[14];
  return r;
}

double rankCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 3) return kNaN;
  const std::vector<double> rx = averageRanks({x.begin(), x.begin() + static_cast<long>(n)});
  const std::vector<double> ry = averageRanks({y.begin(), y.begin() + static_cast<long>(n)});
  const double mean = 0.5 * static_cast<double>(n + 1);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  if (!(sxx > 0.0) || !(syy > 0.0)) return kNaN;
  return sxy / std::sqrt(sxx * syy);
}

}  // namespace kjosim
