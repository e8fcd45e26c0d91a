// Run metrics (SPEC §5) on synthetic signals with known answers.
#include "kjosim/metrics.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace kjosim;

TEST_CASE("Errors, currents, saturation and chattering on known signals", "[metrics]") {
  const double h = 0.01;
  MetricsAccumulator m(h, 1e-3, 0.5);
  // 101 rows over 1 s: error alternates +-0.1 (RMS 0.1), current is a square wave of +-2 A
  // switching every row (variation 4 A per row), saturated on the first 10 rows.
  for (int n = 0; n <= 100; ++n) {
    const double sign = n % 2 ? -1.0 : 1.0;
    m.add(n * h, 0.1 * sign, 0.5, 2.0 * sign, n < 10, n >= 50 && n < 60);
  }
  const RunMetrics r = m.snapshot(Eigen::VectorXd::Zero(4), 1.5);
  CHECK(r.steps == 101);
  CHECK(r.duration_s == Approx(1.0));
  CHECK(r.rms_error_rad == Approx(0.1));
  CHECK(r.max_error_rad == Approx(0.1));
  CHECK(r.peak_current_A == Approx(2.0));
  CHECK(r.current_sq_integral_A2s == Approx(4.0 * 1.0));  // 4 A^2 held over 1 s
  CHECK(r.chattering_index_A_per_s == Approx(100 * 4.0 / 1.0));
  CHECK(r.saturation_time_s == Approx(0.1));
  CHECK(r.saturation_events == 1);
  CHECK(r.stop_contact_time_s == Approx(0.1));
  CHECK(r.stop_contact_events == 1);
  CHECK_FALSE(r.reaching_time_s);  // |s| = 0.5 never below 1e-3
  CHECK(r.ts_bound_s == 1.5);
}

TEST_CASE("Reaching time: first entry below the tolerance that lasts the hold time", "[metrics]") {
  const double h = 0.01;
  MetricsAccumulator m(h, 1e-3, 0.5);
  auto s_of = [](double t) {
    if (t < 1.0) return 1.0;
    if (t < 1.3) return 1e-4;  // below, but only for 0.3 s: not reached
    if (t < 2.0) return 0.01;
    return 1e-4;  // from 2.0 s on, for good
  };
  for (int n = 0; n <= 400; ++n) {
    const double t = n * h;
    m.add(t, t < 2.0 ? 0.2 : 0.01, s_of(t), 0.0, false, false);
  }
  const RunMetrics r = m.snapshot(Eigen::VectorXd::Zero(4), 0.0);
  REQUIRE(r.reaching_time_s);
  CHECK(*r.reaching_time_s == Approx(2.0));
  CHECK(*r.rms_error_after_reach_rad == Approx(0.01));
  CHECK(*r.max_error_after_reach_rad == Approx(0.01));
  SECTION("not yet confirmed: a run that ends 0.3 s after entering") {
    MetricsAccumulator early(h, 1e-3, 0.5);
    for (int n = 0; n <= 230; ++n) early.add(n * h, 0.0, s_of(n * h), 0.0, false, false);
    CHECK_FALSE(early.snapshot(Eigen::VectorXd::Zero(4), 0.0).reaching_time_s);
  }
}

TEST_CASE("Metrics JSON has the CLI contract's keys in order", "[metrics]") {
  RunMetrics r;
  r.final_psi = Eigen::VectorXd::Constant(4, 0.5);
  const std::string json = metricsToJson(r, 0.25);
  const char* keys[] = {"rms_error_rad",
                        "max_error_rad",
                        "rms_error_after_reach_rad",
                        "reaching_time_s",
                        "ts_bound_s",
                        "peak_current_A",
                        "current_sq_integral_A2s",
                        "saturation_time_s",
                        "chattering_index_A_per_s",
                        "final_psi",
                        "steps",
                        "wall_time_s"};
  std::size_t pos = 0;
  for (const char* k : keys) {
    const std::size_t at = json.find(std::string("\"") + k + "\":");
    CAPTURE(k, json);
    REQUIRE(at != std::string::npos);
    CHECK(at >= pos);
    pos = at;
  }
  CHECK_THAT(json, Catch::Contains("\"reaching_time_s\":null"));
  CHECK_THAT(json, Catch::Contains("\"final_psi\":[0.5,0.5,0.5,0.5]"));
}
