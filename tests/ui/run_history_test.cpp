// RunHistory: decimation keeps every column's extremes, and memory stays bounded over a run of
// an hour at 1 ms (3.6 million rows).
#include <catch2/catch.hpp>

#include <cmath>

#include "ui/run/run_history.h"

using kjosim::Sample;
using kjosim::Signal;
using kjosim::ui::channelIndex;
using kjosim::ui::RunHistory;

namespace {
Sample rowAt(double t, double current) {
  Sample s{};
  s.t_s = t;
  s.theta_rad = std::sin(t);
  s.current_A = current;
  return s;
}
}  // namespace

TEST_CASE("decimation keeps the min and max of every pixel column", "[run_history]") {
  RunHistory h;
  for (int i = 0; i <= 20000; ++i) {
    const double t = i * 1e-3;
    double current = std::sin(2.0 * t);
    if (i == 12345) current = 7.5;   // one-sample spike
    if (i == 4321) current = -6.25;  // and a dip
    h.append(rowAt(t, current));
  }
  const auto pts = h.decimate(Signal::Current, 0.0, 20.0, 400);
  REQUIRE(pts.size() <= 2 * 400 + 4);
  REQUIRE(pts.size() >= 400);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < pts.size(); ++i) {
    lo = std::min(lo, pts[i].y());
    hi = std::max(hi, pts[i].y());
    if (i > 0) REQUIRE(pts[i].x() >= pts[i - 1].x());  // time order for the line series
  }
  REQUIRE(hi == Approx(7.5));  // float storage: exact for these values
  REQUIRE(lo == Approx(-6.25));

  // A narrow zoom gets the raw rows.
  const auto raw = h.decimate(Signal::Current, 10.0, 10.1, 400);
  REQUIRE(raw.size() >= 100);
  REQUIRE(raw.size() <= 104);

  const auto v = h.valueAt(12.345);
  REQUIRE(v);
  REQUIRE(v->exact);
  REQUIRE(v->values[channelIndex(Signal::Current)] == Approx(7.5));
  REQUIRE(v->values[channelIndex(Signal::Angle)] ==
          Approx(std::sin(12.345) * 57.29577951308232).epsilon(1e-6));
}

TEST_CASE("memory stays bounded over an hour of rows", "[run_history]") {
  RunHistory h;
  constexpr long long kRows = 3'600'000;  // one hour at 1 ms
  for (long long i = 0; i < kRows; ++i) {
    const double t = static_cast<double>(i) * 1e-3;
    h.append(rowAt(t, (i == 1'000'000) ? 9.0 : 0.5 * std::sin(t)));
  }
  REQUIRE(h.rowCount() == kRows);
  REQUIRE(h.recentSize() <= h.recentCapacity());
  REQUIRE(h.recentCapacity() == RunHistory::kDefaultRecentRows);
  REQUIRE(h.bucketCount() <= RunHistory::kMaxBuckets);
  REQUIRE(h.bucketWidth_s() > 0.5);  // merged as the run grew
  REQUIRE(h.bucketWidth_s() < 2.0);

  // The whole hour still draws, from the overview, and keeps the spike at t = 1000 s.
  const auto whole = h.decimate(Signal::Current, 0.0, 3600.0, 800);
  REQUIRE(whole.size() <= 2 * 800 + 4);
  const double column_s = 3600.0 / 800;  // the line starts and ends within one pixel column
  REQUIRE(whole.front().x() <= column_s);
  REQUIRE(whole.back().x() >= 3600.0 - column_s);
  double hi = -1e9;
  for (const auto& p : whole) hi = std::max(hi, p.y());
  REQUIRE(hi == Approx(9.0));
  // Old times read back approximately (overview), recent ones exactly.
  const auto old = h.valueAt(500.0);
  REQUIRE(old);
  REQUIRE_FALSE(old->exact);
  const auto recent = h.valueAt(3599.0);
  REQUIRE(recent);
  REQUIRE(recent->exact);
  REQUIRE(recent->t_s == Approx(3599.0));
}
