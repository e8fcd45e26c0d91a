// Soak: one simulated hour at 1 kHz, as fast as the engine goes. Memory must not grow with the
// run (the fractional memory is O(K), metrics O(1), rows are streamed) and the metrics stay sane.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "engine/io/recorder.h"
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
  // The extended regressor (docs/model.md §2, beyond the paper) estimates psi_5 = M - Mbar, the
  // term the paper's regressor leaves out. Over the hour it keeps learning, so the tracking error
  // and the distance of psi_5 from its true value must keep falling: minute 59-60 is compared with
  // minute 9-10 of the same run (the reference), with the factors stated below.
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 3600.0;
  sc.controller.regressor = RegressorKind::Extended;  // the longest-lived state: 5 estimates
  const PlantParameters d = derivePlant(sc.profile);
  const double psi5_true = d.normalised_inertia - sc.controller.Mbar;  // 0.0567 - 5 = -4.943
  Simulation sim(sc);
  std::string rows;  // each row formatted as for a recording, then dropped (no 900 MB file)
  double rss_early = 0.0, early_error = 0.0, late_error = 0.0, psi5_gap_early = 0.0;
  long long n = 0;
  while (sim.advance()) {
    rows.clear();
    appendCsvRow(rows, sim.sample(), sim.regressorSize());
    const Sample& r = sim.sample();
    REQUIRE(std::isfinite(r.surface_rad_s));
    if (r.t_s >= 540.0 && r.t_s <= 600.0)
      early_error = std::max(early_error, std::fabs(r.error_rad));
    if (r.t_s >= 3540.0) late_error = std::max(late_error, std::fabs(r.error_rad));
    if (++n == 360000) rss_early = rssKiB();  // after 6 simulated minutes
    if (n == 600001) psi5_gap_early = std::fabs(r.psi[4] - psi5_true);
  }
  REQUIRE_FALSE(sim.fault());
  const double rss_late = rssKiB();
  const RunMetrics m = sim.metrics();
  const double psi5_gap_late = std::fabs(m.final_psi(4) - psi5_true);
  CAPTURE(rss_early, rss_late, early_error, late_error, psi5_gap_early, psi5_gap_late,
          m.chattering_index_A_per_s);
  CHECK(m.steps == 3600001);
  CHECK(rss_late - rss_early < 1024.0);  // less than 1 MiB of growth over 54 simulated minutes
  // Measured: 0.160 deg at minute 10, 0.015 deg at minute 60 (about 10x lower).
  CHECK(late_error < 0.25 * early_error);
  CHECK(late_error < 0.05 * M_PI / 180.0);
  // psi_5 moves toward M - Mbar (measured gap 1.66 at 10 min); bounded, and closer at the end.
  CHECK(psi5_gap_late < psi5_gap_early);
  REQUIRE(m.final_psi.size() == 5);
  for (Eigen::Index j = 0; j < m.final_psi.size(); ++j) CHECK(std::fabs(m.final_psi(j)) < 100.0);
  CHECK(std::isfinite(m.chattering_index_A_per_s));
}
