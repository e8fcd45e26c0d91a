// The full closed loop on the default scenario (docs/model.md §5): control steps per second with
// and without CSV recording, every device realism part on vs the ideal loop (docs/model.md §9),
// the cost of the external torque (§10: a scheduled push, a live drag's dragTorque_Nm per row),
// per-step cost late vs early in a 1e6-step run, peak RSS.
//   build/default/bench/closed_loop_bench [--quick | --device (the device realism table only) |
//                                          --push (the external torque table only)]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iterator>
#include <vector>

#include "bench_util.h"
#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/simulator.h"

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

/// Process CPU time, s: on a shared machine a run that waits for a core would otherwise count the
/// wait (the ratios are what matter, and every variant runs the same way).
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Steps per CPU second of a run of sc; between steps, live(sim) (the engine thread's commands).
template <class Live>
double cpuRate(const Scenario& sc, Live live) {
  Simulation sim(sc);
  const double a = cpuSeconds();
  while (sim.advance()) live(sim);
  return static_cast<double>(sim.stepsDone()) / (cpuSeconds() - a);
}

/// The external torque's cost (docs/model.md §10), 100 s at 1 ms, best of `runs` interleaved: the
/// loop without a push, with a scheduled one (the plant's tau_ext path), with a live drag whose
/// pointer follows 10 cm ahead of the ankle, moved every 16 periods as a mouse would
/// (dragTorque_Nm and a record row every period, as the GUI's drag), and dragTorque_Nm alone.
void externalTorqueTable(const Scenario& base, int runs) {
  Scenario pushed = base;
  pushed.external_torque = {{0.0, 3.0}};
  const LegGeometry leg = legGeometry(base.profile);
  auto none = [](Simulation&) {};
  auto drag = [&leg](Simulation& sim) {
    if (sim.stepsDone() % 16 != 1) return;  // the pointer moves at a mouse's ~60 Hz
    const double theta = sim.sample().theta_rad;
    const SagittalPoint a = anklePoint(leg, theta);
    sim.setDragPointer(SagittalPoint{a.x_m - 0.1 * std::sin(theta), a.y_m - 0.1 * std::cos(theta)});
  };
  double plain = 0.0, scheduled = 0.0, dragged = 0.0;
  for (int r = 0; r < runs; ++r) {
    plain = std::max(plain, cpuRate(base, none));
    scheduled = std::max(scheduled, cpuRate(pushed, none));
    dragged = std::max(dragged, cpuRate(base, drag));
  }
  const DragSpring spring;
  double best_ns = 1e9, sink = 0.0;
  for (int r = 0; r < runs; ++r) {
    constexpr int kCalls = 1000000;
    const double a = cpuSeconds();
    for (int i = 0; i < kCalls; ++i) {
      const double theta = 1e-6 * i;
      sink += dragTorque_Nm(spring, leg, {0.1, -0.4}, theta, 0.5);
    }
    best_ns = std::min(best_ns, 1e9 * (cpuSeconds() - a) / kCalls);
  }
  std::printf(
      "\nExternal torque (docs/model.md §10), 1 ms, 100 s, best of %d runs each, CPU time\n\n",
      runs);
  std::printf("| external torque | CPU ns/step | x no push | x real time |\n|---|---|---|---|\n");
  const struct {
    const char* name;
    double rate;
  } rows[] = {{"none", plain}, {"scheduled 3 N m", scheduled}, {"live drag, every row", dragged}};
  for (const auto& row : rows) {
    std::printf("| %s | %.1f | %.3f | %.0f |\n", row.name, 1e9 / row.rate, plain / row.rate,
                row.rate * 1e-3);
  }
  std::printf("dragTorque_Nm alone: %.1f ns a call (checksum %.3g)\n", best_ns, sink);
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const bool device_only = argc > 1 && std::strcmp(argv[1], "--device") == 0;
  const bool push_only = argc > 1 && std::strcmp(argv[1], "--push") == 0;
  const int repeats = quick ? 1 : 5;
  if (push_only) {
    Scenario sc = defaultScenario();
    sc.run.duration_s = 100.0;
    externalTorqueTable(sc, 5);
    return 0;
  }
  const std::string csv = (std::filesystem::temp_directory_path() / "kjosim-bench.csv").string();
  if (!device_only) {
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
        std::printf("| %g ms | 20 s | %s | %.3g | %.0f |\n", dt * 1e3, record ? "CSV" : "none",
                    rate, rate * dt);
      }
    }
  }
  // Device realism (docs/model.md §9): per-step cost of each sensing and drive part and of all
  // together vs the ideal loop, 100 s at 1 ms, the best of 10 runs of each, interleaved so that
  // load from other processes hits every variant alike.
  {
    struct Variant {
      const char* name;
      void (*set)(Profile&);
    };
    const Variant variants[] = {
        {"ideal loop", [](Profile&) {}},
        {"encoder 4096 counts/rev", [](Profile& p) { p.sensing.encoder_counts_per_rev = 4096; }},
        {"noise 0.02 deg", [](Profile& p) { p.sensing.angle_noise_deg = 0.02; }},
        {"velocity filter 50 Hz", [](Profile& p) { p.sensing.velocity_filter_Hz = 50; }},
        {"delay 1 period", [](Profile& p) { p.sensing.delay_periods = 1; }},
        {"current loop 500 Hz", [](Profile& p) { p.drive.current_bandwidth_Hz = 500; }},
        {"every realism part on",
         [](Profile& p) {
           p.sensing.encoder_counts_per_rev = 4096;
           p.sensing.angle_noise_deg = 0.02;
           p.sensing.velocity_filter_Hz = 50;
           p.sensing.delay_periods = 1;
           p.drive.current_bandwidth_Hz = 500;
         }},
    };
    constexpr int kVariants = static_cast<int>(std::size(variants));
    std::vector<Scenario> scenarios;
    for (const Variant& v : variants) {
      Scenario sc = defaultScenario();
      sc.run.duration_s = 100.0;
      v.set(sc.profile);
      scenarios.push_back(sc);
    }
    std::vector<double> best(kVariants, 0.0);  // steps per CPU second, the best run of each
    const int runs = quick ? 3 : 10;
    for (int r = 0; r < runs; ++r) {
      for (int i = 0; i < kVariants; ++i)
        best[static_cast<std::size_t>(i)] =
            std::max(best[static_cast<std::size_t>(i)], cpuRate(scenarios[i], [](Simulation&) {}));
    }
    std::printf(
        "\nDevice realism (docs/model.md §9), 1 ms, 100 s, best of %d runs each, CPU time\n\n",
        runs);
    std::printf("| device | CPU ns/step | x ideal |\n|---|---|---|\n");
    for (int i = 0; i < kVariants; ++i) {
      std::printf("| %s | %.1f | %.3f |\n", variants[i].name,
                  1e9 / best[static_cast<std::size_t>(i)],
                  best[0] / best[static_cast<std::size_t>(i)]);
    }
  }
  if (device_only) return 0;
  {
    Scenario pushes = defaultScenario();
    pushes.run.duration_s = 100.0;
    externalTorqueTable(pushes, quick ? 3 : 5);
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
