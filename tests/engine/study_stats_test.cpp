// engine/study/study_stats.h: the nearest-rank percentile (summary.json's rule), ranks and
// Spearman's rho, and a metrics row back as RunMetrics.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "engine/study/study_stats.h"

using namespace kjosim;

TEST_CASE("nearest rank: the value of rank ceil(p/100 n), at least the first", "[study_stats]") {
  const std::vector<double> v = {
      5,  1,  4,  2,  3,  9,  8,  7,  6,  10, 11, 12,
      13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23};  // 1..23, shuffled at the front
  CHECK(nearestRankPercentile(v, 5) == 2.0);        // ceil(1.15) = 2 (rounding would give 1)
  CHECK(nearestRankPercentile(v, 50) == 12.0);      // ceil(11.5) = 12
  CHECK(nearestRankPercentile(v, 95) == 22.0);      // ceil(21.85) = 22
  CHECK(nearestRankPercentile(v, 0) == 1.0);
  CHECK(nearestRankPercentile(v, 100) == 23.0);
  CHECK(nearestRankPercentile({4.0}, 5) == 4.0);
}

TEST_CASE("average ranks and Spearman's rho", "[study_stats]") {
  CHECK(averageRanks({10, 30, 20, 20}) == std::vector<double>{1, 4, 2.5, 2.5});
  CHECK(rankCorrelation({1, 2, 3, 4}, {10, 20, 25, 100}) == Approx(1.0));
  CHECK(rankCorrelation({1, 2, 3, 4}, {4, 3, 2, 1}) == Approx(-1.0));
  CHECK(std::isnan(rankCorrelation({1, 2, 3}, {5, 5, 5})));  // constant: undefined
  CHECK(std::isnan(rankCorrelation({1, 2}, {1, 2})));        // too few pairs
}

TEST_CASE("a members.csv metrics row reads back as the RunMetrics it came from", "[study_stats]") {
  RunMetrics m;
  m.rms_error_rad = 0.01;
  m.max_error_rad = 0.2;
  m.rms_error_after_reach_rad = 0.003;
  m.reaching_time_s = 1.25;
  m.peak_current_A = 7.5;
  m.current_sq_integral_A2s = 12.0;
  m.saturation_time_s = 0.4;
  m.saturation_events = 3;
  m.stop_contact_time_s = 0.0;
  m.chattering_index_A_per_s = 4.5;
  m.steps = 20001;
  m.duration_s = 20.0;
  const MemberResult r = resultOf(0, m, std::nullopt);
  const RunMetrics back = runMetricsOf(r.metrics);
  CHECK(back.rms_error_rad == m.rms_error_rad);
  CHECK(back.max_error_rad == m.max_error_rad);
  CHECK(back.rms_error_after_reach_rad == m.rms_error_after_reach_rad);
  CHECK_FALSE(back.max_error_after_reach_rad.has_value());
  CHECK(back.reaching_time_s == m.reaching_time_s);
  CHECK_FALSE(back.ts_bound_s.has_value());
  CHECK(back.peak_current_A == m.peak_current_A);
  CHECK(back.current_sq_integral_A2s == m.current_sq_integral_A2s);
  CHECK(back.saturation_time_s == m.saturation_time_s);
  CHECK(back.saturation_events == m.saturation_events);
  CHECK(back.chattering_index_A_per_s == m.chattering_index_A_per_s);
  CHECK(back.steps == m.steps);
  CHECK(back.duration_s == m.duration_s);
}
