// Run metrics (docs/model.md §5) on synthetic signals with known answers.
#include "engine/run/metrics.h"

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

TEST_CASE("RMS is not mean |e|, the current integral is a left (held) sum", "[metrics]") {
  // Signals chosen so that the candidate formulas give different answers (hand computation):
  //   e = 0.3 -0.1 0 0.2 -0.4 0.1 0 0 -0.1 0.1 0       (11 rows, h = 0.1 s, t = 0 ... 1 s)
  //     sum e^2 = 0.09+0.01+0.04+0.16+0.01+0.01+0.01 = 0.33: RMS = sqrt(0.33/11) = sqrt(0.03)
  //     = 0.17320508; mean |e| = 1.3/11 = 0.118; max |e| = 0.4 (the negative one; max e = 0.3)
  //   i = 0 1 3 -4 -2 0 2 2 1 0 -5 A
  //     each row's current is held over the next period (ZOH), so int i^2 dt is the LEFT sum
  //     (0+1+9+16+4+0+4+4+1+0) * 0.1 = 3.9 A^2 s; the right sum would be 6.4, trapezoid 5.15
  //     total variation 1+2+7+2+2+2+0+1+1+5 = 23 A over 1 s: 23 A/s (net change 5, range 8)
  //     peak |i| = 5 (the last, negative row; max i = 3)
  //   saturated rows 2, 3 and 10: held over [0.2, 0.4] s -> 0.2 s (row 10 ends the run), 2 entries
  //   stop contact rows 5, 6, 7: 0.3 s, 1 entry
  const double e[] = {0.3, -0.1, 0.0, 0.2, -0.4, 0.1, 0.0, 0.0, -0.1, 0.1, 0.0};
  const double i[] = {0, 1, 3, -4, -2, 0, 2, 2, 1, 0, -5};
  const double h = 0.1;
  MetricsAccumulator m(h, 1e-3, 0.5);
  for (int n = 0; n <= 10; ++n) {
    m.add(n * h, e[n], 1.0, i[n], n == 2 || n == 3 || n == 10, n >= 5 && n <= 7);
  }
  const RunMetrics r = m.snapshot(Eigen::VectorXd::Zero(4), 0.0);
  CHECK(r.steps == 11);
  CHECK(r.duration_s == Approx(1.0));
  CHECK(r.rms_error_rad == Approx(0.17320508075688773).epsilon(1e-12));
  CHECK(r.max_error_rad == Approx(0.4).epsilon(1e-12));
  CHECK(r.current_sq_integral_A2s == Approx(3.9).epsilon(1e-12));
  CHECK(r.chattering_index_A_per_s == Approx(23.0).epsilon(1e-12));
  CHECK(r.peak_current_A == Approx(5.0).epsilon(1e-12));
  CHECK(r.saturation_time_s == Approx(0.2).epsilon(1e-12));
  CHECK(r.saturation_events == 2);
  CHECK(r.stop_contact_time_s == Approx(0.3).epsilon(1e-12));
  CHECK(r.stop_contact_events == 1);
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
    // After 2.0 s the error alternates 0.01 / -0.03 (rows 200 ... 400: 101 even, 100 odd), so
    // RMS after reach = sqrt((101 * 1e-4 + 100 * 9e-4) / 201) = 0.022316... (mean |e| would be
    // 0.01995, the max of e 0.01, of |e| 0.03).
    m.add(t, t < 2.0 ? 0.2 : (n % 2 == 0 ? 0.01 : -0.03), s_of(t), 0.0, false, false);
  }
  const RunMetrics r = m.snapshot(Eigen::VectorXd::Zero(4), 0.0);
  REQUIRE(r.reaching_time_s);
  CHECK(*r.reaching_time_s == Approx(2.0));
  CHECK(*r.rms_error_after_reach_rad == Approx(std::sqrt(0.1001 / 201.0)).epsilon(1e-12));
  CHECK(*r.max_error_after_reach_rad == Approx(0.03).epsilon(1e-12));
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
