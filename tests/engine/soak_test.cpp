// Soak: one simulated hour at 1 kHz, as fast as the engine goes. Memory must not grow with the
// run (the fractional memory is O(K), metrics O(1), rows are streamed) and the metrics stay sane.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "kjosim/recorder.h"
#include "test_support.h"

using namespace kjosim;

namespace {
// Resident set size in KiB, from /proc/self/statm (pages).
double rssKiB() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1024.0;
}
}  // namespace

TEST_CASE("One simulated hour at 1 kHz: bounded memory, sane metrics", "[soak]") {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 3600.0;
  sc.controller.regressor = RegressorKind::Extended;  // the longest-lived state: 5 estimates
  Simulation sim(sc);
  std::string rows;  // each row formatted as for a recording, then dropped (no 900 MB file)
  double rss_early = 0.0, worst_late_error = 0.0, peak = 0.0;
  long long n = 0;
  while (sim.advance()) {
    rows.clear();
    appendCsvRow(rows, sim.sample(), sim.regressorSize());
    const Sample& r = sim.sample();
    REQUIRE(std::isfinite(r.s));
    peak = std::max(peak, std::fabs(r.current_A));
    if (r.t_s > 3000.0) worst_late_error = std::max(worst_late_error, std::fabs(r.error_rad));
    if (++n == 360000) rss_early = rssKiB();  // after 6 simulated minutes
  }
  REQUIRE_FALSE(sim.fault());
  const double rss_late = rssKiB();
  const RunMetrics m = sim.metrics();
  CAPTURE(rss_early, rss_late, worst_late_error, m.chattering_index_A_per_s);
  CHECK(m.steps == 3600001);
  CHECK(rss_late - rss_early < 1024.0);  // less than 1 MiB of growth over 54 simulated minutes
  CHECK(peak <= sc.profile.drive.i_max_A);
  CHECK(worst_late_error < 3.0 * M_PI / 180.0);  // tracks within 3 deg after 50 minutes
  for (Eigen::Index j = 0; j < m.final_psi.size(); ++j) CHECK(std::isfinite(m.final_psi(j)));
  CHECK(std::isfinite(m.chattering_index_A_per_s));
}
