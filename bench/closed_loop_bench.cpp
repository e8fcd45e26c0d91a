// The full closed loop on the default scenario (docs/model.md §5): control steps per second with
// and without CSV recording, every device realism part on vs the ideal loop (docs/model.md §9),
// per-step cost late vs early in a 1e6-step run, peak RSS.
//   build/default/bench/closed_loop_bench [--quick]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "bench_util.h"
#include "kjosim/io.h"
#include "kjosim/recorder.h"
#include "kjosim/simulator.h"

using namespace kjosim;

namespace {

Scenario defaultScenario() {
  Problems problems;
  Scenario sc;
  sc.profile = *resolveProfile("reference-adult", defaultProfileDirs(), problems);
  return sc;
}

double stepsPerSecond(const Scenario& sc, const std::string& csv_path) {
  Simulation sim(sc);
  std::optional<CsvRecorder> rec;
  if (!csv_path.empty()) rec.emplace(csv_path, sim.regressorSize());
  const double t0 = bench::nowSeconds();
  while (sim.advance()) {
    if (rec) rec->write(sim.sample());
  }
  const double elapsed = bench::nowSeconds() - t0;
  if (rec) rec->commit();
  return static_cast<double>(sim.stepsDone()) / elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int repeats = quick ? 1 : 5;
  const std::string csv = (std::filesystem::temp_directory_path() / "kjosim-bench.csv").string();
  std::printf(
      "Closed loop, default scenario (reference-adult, paper sinusoid, FFOASMC, fast path,\n"
      "10 RK4 substeps), median of %d runs\n\n",
      repeats);
  std::printf("| dt | simulated | recording | steps/s | x real time |\n|---|---|---|---|---|\n");
  for (double dt : {1e-3, 1e-4}) {
    Scenario sc = defaultScenario();
    sc.run.dt_s = dt;
    sc.run.duration_s = 20.0;
    for (bool record : {false, true}) {
      std::vector<double> rates;
      for (int r = 0; r < repeats; ++r) rates.push_back(stepsPerSecond(sc, record ? csv : ""));
      const double rate = bench::median(rates);
      std::printf("| %g ms | 20 s | %s | %.3g | %.0f |\n", dt * 1e3, record ? "CSV" : "none", rate,
                  rate * dt);
    }
  }
  // Device realism (docs/model.md §9): per-step cost with every sensing and drive part on vs the
  // ideal loop, min over repeats of a 100 s run at 1 ms (interleaved, so load hits both alike).
  {
    Scenario ideal = defaultScenario();
    ideal.run.duration_s = 100.0;
    Scenario real = ideal;
    real.profile.sensing.encoder_counts_per_rev = 4096;
    real.profile.sensing.angle_noise_deg = 0.02;
    real.profile.sensing.velocity_filter_Hz = 50;
    real.profile.sensing.delay_periods = 1;
    real.profile.drive.current_bandwidth_Hz = 500;
    double best_ideal = 0.0, best_real = 0.0;  // steps/s, the best run of each
    for (int r = 0; r < std::max(repeats, 3); ++r) {
      best_ideal = std::max(best_ideal, stepsPerSecond(ideal, ""));
      best_real = std::max(best_real, stepsPerSecond(real, ""));
    }
    std::printf(
        "\nDevice realism, 1 ms, 100 s, min of %d: ideal loop %.1f ns/step; every sensing and "
        "drive part on (4096 counts/rev, 0.02 deg noise, 50 Hz velocity filter, 1 period delay, "
        "500 Hz current loop) %.1f ns/step: %.3fx\n",
        std::max(repeats, 3), 1e9 / best_ideal, 1e9 / best_real, best_ideal / best_real);
  }
  // Cost per step must not grow with n: time the first and last 10 % of a 1e6-step run.
  Scenario sc = defaultScenario();
  sc.run.duration_s = 1000.0;  // 1e6 steps at 1 ms
  std::vector<double> ratios;
  for (int r = 0; r < repeats; ++r) {
    Simulation sim(sc);
    const long long n = sim.plannedSteps(), tenth = n / 10;
    double early = 0, late = 0;
    for (long long i = 0; i < n; ++i) {
      const bool first = i < tenth, last = i >= n - tenth;
      const double t0 = (first || last) ? bench::nowSeconds() : 0.0;
      sim.advance();
      if (first) early += bench::nowSeconds() - t0;
      if (last) late += bench::nowSeconds() - t0;
    }
    ratios.push_back(late / early);
  }
  std::printf("\nPer-step cost, last 10 %% / first 10 %% of a 1e6-step run: %.3f (median of %d)\n",
              bench::median(ratios), repeats);
  // Peak RSS after streaming a 1e6-step run to CSV (the history is never held in memory).
  {
    Simulation sim(sc);
    CsvRecorder rec(csv, sim.regressorSize());
    while (sim.advance()) rec.write(sim.sample());
    rec.commit();
    std::printf("1e6-step run streamed to CSV (%.0f MiB file): peak RSS of this process %.1f MiB\n",
                static_cast<double>(std::filesystem::file_size(csv)) / (1 << 20),
                bench::peakRssMiB());
  }
  std::filesystem::remove(csv);
  return 0;
}
