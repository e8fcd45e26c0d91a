// The plant alone: Plant::integrate over the states and currents of the default run, one call
// per control period (10 RK4 substeps), as in the closed loop. Prints ns per control period,
// the best of N passes (the minimum is the figure least disturbed by a shared machine).
#include <cstdio>
#include <cstring>
#include <vector>

#include "bench_util.h"
#include "engine/io/io.h"
#include "engine/model/plant.h"
#include "engine/run/simulator.h"

using namespace kjosim;

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int passes = quick ? 5 : 40;
  Problems problems;
  Scenario sc;
  sc.profile = *resolveProfile("reference-adult", defaultProfileDirs(), problems);
  // The states the closed loop really visits (free swing, a few slow reversals).
  std::vector<Sample> rows;
  Simulation sim(sc);
  while (sim.advance()) rows.push_back(sim.sample());
  const Plant plant(derivePlant(sc.profile), nullptr);  // reference-adult: no human torque
  const double dt_s = sc.run.dt_s / static_cast<double>(sc.run.substeps);

  double best_ns = 1e300, sink = 0.0;
  for (int pass = 0; pass < passes; ++pass) {
    const double t0 = bench::nowSeconds();
    for (const Sample& r : rows) {
      const PlantState x =
          plant.integrate(r.t_s, {r.theta_rad, r.omega_rad_s}, r.current_A, dt_s, sc.run.substeps);
      sink += x.theta_rad;
    }
    const double ns = (bench::nowSeconds() - t0) * 1e9 / static_cast<double>(rows.size());
    best_ns = std::min(best_ns, ns);
  }
  std::printf(
      "Plant::integrate, default run (%zu control periods, %lld RK4 substeps each): %.1f ns per "
      "control period, best of %d passes (checksum %.6g)\n",
      rows.size(), sc.run.substeps, best_ns, passes, sink);
}
