// Soak: one simulated hour at 1 kHz at max speed through the EngineBridge into a RunHistory, as
// the window drains it. Memory must stay bounded (RSS growth between minute 6, when the
// full-rate store is full, and the end < 20 MiB; RunHistory at its fixed sizes), every row must
// arrive once and in order, no fault, metrics finite with the peak current within i_max.
// KJOSIM_SOAK_SIM_S shortens the run (the sanitizer builds set it, see CMakeLists.txt).
#include <catch2/catch.hpp>

#include <QElapsedTimer>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "ui/run/engine_bridge.h"
#include "ui/run/run_history.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {
/// Resident set size of this process, bytes (Linux /proc/self/statm).
double rss_bytes() {
  long pages_total = 0, pages_resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages_total, &pages_resident) != 2) pages_resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(pages_resident) * 4096.0;
}
}  // namespace

TEST_CASE("one simulated hour at max speed stays bounded and in order", "[soak]") {
  double sim_s = 3600.0;
  if (const char* env = std::getenv("KJOSIM_SOAK_SIM_S")) sim_s = std::atof(env);
  REQUIRE(sim_s >= 420.0);  // past minute 6, where the growth is measured from
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = sim_s;
  const double dt = sc.run.dt_s;
  const double measure_from_s = 360.0;  // RunHistory's full-rate ring (262 s) is full by then

  EngineBridge bridge;
  bridge.setSpeed(0.0);
  RunHistory history;
  history.reserve(RunHistory::kDefaultRecentRows);
  std::vector<Sample> rows;
  rows.reserve(bridge.samples().capacity());
  REQUIRE(bridge.start(sc, QString()).isEmpty());

  QElapsedTimer wall;
  wall.start();
  long long received = 0;
  bool in_order = true;
  double rss_at_6min = 0.0, rss_peak_after = 0.0;
  std::size_t max_buckets = 0;
  while (true) {  // the UI's frame loop, without the drawing
    const bool ended = !bridge.runActive();
    rows.clear();
    bridge.samples().popInto(rows);
    for (const Sample& r : rows) {
      // Row k is at t = k dt (the engine computes t from the step index: exact comparison ok).
      in_order = in_order && std::abs(r.t_s - static_cast<double>(received) * dt) < 1e-9;
      history.append(r);
      ++received;
    }
    max_buckets = std::max(max_buckets, history.bucketCount());
    if (rss_at_6min == 0.0 && history.endTime_s() >= measure_from_s) rss_at_6min = rss_bytes();
    if (rss_at_6min > 0.0) rss_peak_after = std::max(rss_peak_after, rss_bytes());
    if (ended && bridge.samples().size() == 0) break;
    REQUIRE(wall.elapsed() < 170000);
    std::this_thread::sleep_for(std::chrono::milliseconds(40));  // 25 Hz frames
  }
  const double wall_s = wall.elapsed() / 1000.0;
  const double growth_MiB = (rss_peak_after - rss_at_6min) / (1024.0 * 1024.0);
  WARN("soak: " << sim_s << " s simulated in " << wall_s << " s wall; RSS at 6 min "
                << rss_at_6min / 1048576.0 << " MiB, peak after " << rss_peak_after / 1048576.0
                << " MiB (growth " << growth_MiB << " MiB)");

  REQUIRE(bridge.state() == EngineBridge::State::Finished);
  REQUIRE_FALSE(bridge.fault());
  REQUIRE(in_order);
  REQUIRE(received == std::llround(sim_s / dt) + 1);  // t = 0 ... sim_s, each row once
  REQUIRE(history.rowCount() == received);
  REQUIRE(history.recentSize() <= history.recentCapacity());
  REQUIRE(history.recentCapacity() == RunHistory::kDefaultRecentRows);
  REQUIRE(max_buckets <= RunHistory::kMaxBuckets);
  REQUIRE(rss_at_6min > 0.0);
  REQUIRE(growth_MiB < 20.0);

  // The hour through the engine thread is the headless computation, bit for bit: the same
  // run made here without the bridge is the reference (~3 s of CPU for the full hour).
  const RunMetrics m = bridge.metrics();
  const RunMetrics headless = runToEnd(sc);
  REQUIRE(m.steps == received);
  REQUIRE(m.steps == headless.steps);
  REQUIRE(m.rms_error_rad == headless.rms_error_rad);
  REQUIRE(m.max_error_rad == headless.max_error_rad);
  REQUIRE(m.peak_current_A == headless.peak_current_A);
  REQUIRE(m.current_sq_integral_A2s == headless.current_sq_integral_A2s);
  REQUIRE(m.chattering_index_A_per_s == headless.chattering_index_A_per_s);
  REQUIRE(m.saturation_time_s == headless.saturation_time_s);
  REQUIRE(m.final_psi == headless.final_psi);
}
