// Identification speed and the cutoff's trade-off (issue 26, docs/identification.md): a 60 s
// recording at 1 kHz of the bundled identification session (reference adult, typical device),
// read from its CSV text and identified. Prints the median wall time of the CSV read (with its
// SHA-256) and of identifyPlant() alone, then, for cutoffs from 2 to 32 Hz, each parameter's
// error against derivePlant() and its 95 % interval's half-width (both in % of the true value).
// With --accuracy instead: every bundled profile's identification session (relaxed, noise seed
// 1) with each parameter's error and interval, the coverage of the intervals over 50 noise draws
// for three profiles, and the spastic and spasm profiles recorded not relaxed (their R², B, A
// and warnings): the figures of docs/identification.md §6-8. Figures, not pass/fail.
//   build/default/bench/identify_bench [--accuracy]
#include <cmath>
#include <cstdio>
#include <cstring>

#include "bench_util.h"
#include "engine/identify/identify.h"
#include "engine/io/data_location.h"
#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/simulator.h"

using namespace kjosim;

namespace {

// The session's exercise and device on a bundled profile, noise seed `seed`; relaxed unless
// `own_torque` (its spasticity or spasms on).
Scenario sessionFor(const Scenario& session, const char* name, long long seed, bool own_torque) {
  Problems problems;
  Scenario sc = session;
  sc.profile = *resolveProfile(name, defaultProfileDirs(), problems);
  sc.profile.sensing = session.profile.sensing;
  sc.profile.sensing.noise_seed = seed;
  sc.profile.drive.current_bandwidth_Hz = session.profile.drive.current_bandwidth_Hz;
  if (!own_torque) sc.profile.human_torque = HumanTorqueData{};
  return sc;
}

Recording recordingOf(const Scenario& sc) {
  Simulation sim(sc);
  Recording rec;
  while (sim.advance()) {
    const Sample& r = sim.sample();
    rec.t_s.push_back(r.t_s);
    rec.theta_rad.push_back(r.theta_meas_rad);
    rec.current_A.push_back(r.current_A);
  }
  return rec;
}

std::array<double, 4> truthOf(const Profile& p) {
  const PlantParameters d = derivePlant(p);
  return {d.inertia_kgm2, d.viscous_Nms_per_rad, d.coulomb_Nm, d.gravity_Nm};
}

int accuracy(const Scenario& session) {
  const char* names[] = {"reference-adult", "large-adult",   "paediatric",
                         "small-elderly",   "spastic-adult", "spasm-episodes"};
  std::printf(
      "Every bundled profile, relaxed, typical device, seed 1: error %% (95 %% interval "
      "holds the truth?)\n\n| profile | J | B | A | τg | R² |\n|---|---|---|---|---|---|\n");
  for (const char* name : names) {
    const Scenario sc = sessionFor(session, name, 1, false);
    const IdentifyOutcome out = identifyPlant(recordingOf(sc), identifyOptionsFor(sc.profile));
    if (!out.fit) return std::printf("| %s | refused: %s |\n", name, out.refusal.c_str()), 1;
    const std::array<double, 4> t = truthOf(sc.profile);
    std::printf("| %s |", name);
    for (std::size_t j = 0; j < 4; ++j) {
      const ParameterFit& p = out.fit->parameters[j];
      std::printf(" %+.2f %s |", 100.0 * (p.value - t[j]) / t[j],
                  p.low <= t[j] && t[j] <= p.high ? "yes" : "NO");
    }
    std::printf(" %.5f |\n", out.fit->r_squared);
  }
  std::printf(
      "\nCoverage over noise seeds 1-50: draws whose interval holds the truth, mean "
      "half-width %%\n\n| profile | J | B | A | τg |\n|---|---|---|---|---|\n");
  for (const char* name : {"reference-adult", "paediatric", "small-elderly"}) {
    std::array<int, 4> covered{};
    std::array<double, 4> half{};
    for (int seed = 1; seed <= 50; ++seed) {
      const Scenario sc = sessionFor(session, name, seed, false);
      const IdentifyOutcome out = identifyPlant(recordingOf(sc), identifyOptionsFor(sc.profile));
      if (!out.fit) return std::printf("| %s | seed %d refused |\n", name, seed), 1;
      const std::array<double, 4> t = truthOf(sc.profile);
      for (std::size_t j = 0; j < 4; ++j) {
        const ParameterFit& p = out.fit->parameters[j];
        covered[j] += p.low <= t[j] && t[j] <= p.high;
        half[j] += 100.0 * (p.high - p.value) / t[j] / 50.0;
      }
    }
    std::printf("| %s |", name);
    for (std::size_t j = 0; j < 4; ++j) std::printf(" %d (±%.3f) |", covered[j], half[j]);
    std::printf("\n");
  }
  std::printf("\nNot relaxed (the profile's own torque on), seed 1\n\n");
  for (const char* name : {"spastic-adult", "paediatric", "spasm-episodes"}) {
    const Scenario sc = sessionFor(session, name, 1, true);
    const IdentifyOutcome out = identifyPlant(recordingOf(sc), identifyOptionsFor(sc.profile));
    if (!out.fit) {
      std::printf("- %s: refused: %s\n", name, out.refusal.c_str());
      continue;
    }
    const std::array<double, 4> t = truthOf(sc.profile);
    const auto& p = out.fit->parameters;
    std::printf("- %s: B %.3f (%+.0f %%), A %.3f (%+.0f %%), R² %.4f\n", name, p[1].value,
                100.0 * (p[1].value - t[1]) / t[1], p[2].value, 100.0 * (p[2].value - t[2]) / t[2],
                out.fit->r_squared);
    for (const std::string& w : out.fit->warnings) std::printf("  warning: %s\n", w.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Problems problems;
  const std::string session = locateData().profiles + "/sessions/identification-typical.json";
  auto sc = loadSession(session, defaultProfileDirs(), problems);
  if (!sc) {
    for (const Problem& p : problems) std::fprintf(stderr, "%s\n", p.str().c_str());
    return 1;
  }
  if (argc > 1 && std::strcmp(argv[1], "--accuracy") == 0) return accuracy(*sc);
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
