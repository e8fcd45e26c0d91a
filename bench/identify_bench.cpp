// Identification speed and the cutoff's trade-off (issue 26, docs/identification.md): a 60 s
// recording at 1 kHz of the bundled identification session (reference adult, typical device),
// read from its CSV text and identified. Prints the median wall time of the CSV read (with its
// SHA-256) and of identifyPlant() alone, then, for cutoffs from 2 to 32 Hz, each parameter's
// error against derivePlant() and its 95 % interval's half-width (both in % of the true value).
// Figures, not pass/fail.
//   build/default/bench/identify_bench
#include <cmath>
#include <cstdio>

#include "bench_util.h"
#include "engine/identify/identify.h"
#include "engine/io/data_location.h"
#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/simulator.h"

using namespace kjosim;

int main() {
  Problems problems;
  const std::string session = locateData().profiles + "/sessions/identification-typical.json";
  auto sc = loadSession(session, defaultProfileDirs(), problems);
  if (!sc) {
    for (const Problem& p : problems) std::fprintf(stderr, "%s\n", p.str().c_str());
    return 1;
  }
  sc->run.duration_s = 60.0;
  Simulation sim(*sc);
  std::string csv = csvHeader(sim.regressorSize());
  while (sim.advance()) appendCsvRow(csv, sim.sample(), sim.regressorSize());
  std::optional<Recording> rec;
  const double read_s = bench::medianTime(5, [&] {
    Problems p;
    rec = parseRecordingCsv(csv, "rec.csv", {}, p);
    rec->sha256 = sha256Hex(csv);
  });
  const IdentifyOptions options = identifyOptionsFor(sc->profile);
  IdentifyOutcome out;
  const double fit_s = bench::medianTime(9, [&] { out = identifyPlant(*rec, options); });
  if (!out.fit) {
    std::fprintf(stderr, "refused: %s\n", out.refusal.c_str());
    return 1;
  }
  std::printf("Identifying a 60 s recording at 1 kHz (%zu rows, %.1f MiB of CSV)\n\n",
              rec->t_s.size(), static_cast<double>(csv.size()) / (1 << 20));
  std::printf("| step | median wall time |\n|---|---|\n");
  std::printf("| read the CSV and its SHA-256 (5 runs) | %.3f s |\n", read_s);
  std::printf("| identifyPlant (9 runs; 6 fits, 3 filter sets) | %.3f s |\n\n", fit_s);

  const PlantParameters truth = derivePlant(sc->profile);
  const double values[4] = {truth.inertia_kgm2, truth.viscous_Nms_per_rad, truth.coulomb_Nm,
                            truth.gravity_Nm};
  std::printf("Cutoff trade-off: error and 95 %% half-width, %% of the true value\n\n");
  std::printf("| cutoff | J err | J ± | B err | B ± | A err | A ± | τg err | τg ± | R² |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (double fc : {2.0, 4.0, out.fit->cutoff_Hz, 16.0, 32.0}) {
    IdentifyOptions o = options;
    o.cutoff_Hz = fc;
    const IdentifyOutcome r = identifyPlant(*rec, o);
    if (!r.fit) {
      std::printf("| %.1f Hz | refused: %s |\n", fc, r.refusal.c_str());
      continue;
    }
    std::printf("| %.1f Hz%s |", fc, fc == out.fit->cutoff_Hz ? " (chosen)" : "");
    for (int j = 0; j < 4; ++j) {
      const ParameterFit& p = r.fit->parameters[static_cast<std::size_t>(j)];
      std::printf(" %+.2f | %.2f |", 100.0 * (p.value - values[j]) / values[j],
                  100.0 * (p.high - p.value) / values[j]);
    }
    std::printf(" %.5f |\n", r.fit->r_squared);
  }
  return 0;
}
