// Population studies (issue 11): the bundled 200-member rehearsal of the seated extension
// (profiles/studies/seated-extension-rehearsal.json: 20 s at dt 1 ms, 4·10⁶ steps) at --jobs 1
// and 2 in one run (scaling), its per-core throughput against a lone Simulation of the same
// member 0 scenario and of closed_loop_bench's default scenario, and peak RSS.
//   build/default/bench/study_bench [--quick] [--members N]
//   build/default/bench/study_bench --rss MEMBERS DURATION_S   (memory of a large short study)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_util.h"
#include "kjosim/io.h"
#include "kjosim/study.h"
#include "kjosim/study_io.h"

using namespace kjosim;

namespace {

Study rehearsal() {
  Problems problems;
  const ProfileDirs dirs = defaultProfileDirs();
  auto st = loadStudy(dirs.bundled + "/studies/seated-extension-rehearsal.json", dirs, problems);
  if (!st) {
    for (const auto& p : problems) std::fprintf(stderr, "%s\n", p.str().c_str());
    std::exit(2);
  }
  return *st;
}

double loneStepsPerSecond(const Scenario& sc) {
  Simulation sim(sc);
  const double t0 = bench::nowSeconds();
  while (sim.advance()) {
  }
  return static_cast<double>(sim.stepsDone()) / (bench::nowSeconds() - t0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--rss") == 0) {
    Study st = rehearsal();
    st.members = std::atoll(argv[2]);
    st.base.run.duration_s = std::atof(argv[3]);
    StudyRunOptions o;
    const double t0 = bench::nowSeconds();
    const StudyRunResult r = runStudy(st, o);
    const double wall = bench::nowSeconds() - t0;
    const StudySamples s = sampleStudy(st);
    const std::size_t csv = membersCsv(st, s, r.results).size();
    std::printf("%lld members x %g s: %.2f s wall, members.csv %.1f MiB, peak RSS %.1f MiB\n",
                st.members, st.base.run.duration_s, wall, static_cast<double>(csv) / (1 << 20),
                bench::peakRssMiB());
    return 0;
  }
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  Study st = rehearsal();
  if (argc == 3 && std::strcmp(argv[1], "--members") == 0) st.members = std::atoll(argv[2]);
  if (quick) st.members = 20;
  const double steps = static_cast<double>(st.runs()) * static_cast<double>(st.stepsPerRun());
  std::printf("Study: %s\n%lld runs x %lld steps = %.3g steps (dt %g ms, %g s)\n\n",
              st.name.c_str(), st.runs(), st.stepsPerRun(), steps, st.base.run.dt_s * 1e3,
              st.base.run.duration_s);
  std::printf("| jobs | wall s | runs/s | steps/s | steps/s per job |\n|---|---|---|---|---|\n");
  double wall[3] = {0, 0, 0};
  std::string csv1;
  for (unsigned jobs : {1u, 2u}) {
    StudyRunOptions o;
    o.jobs = jobs;
    const double t0 = bench::nowSeconds();
    const StudyRunResult r = runStudy(st, o);
    wall[jobs] = bench::nowSeconds() - t0;
    const std::string csv = membersCsv(st, sampleStudy(st), r.results);
    if (jobs == 1) csv1 = csv;
    if (jobs == 2 && csv != csv1) std::printf("members.csv differs between jobs 1 and 2!\n");
    std::printf("| %u | %.3f | %.1f | %.3g | %.3g |\n", jobs, wall[jobs],
                static_cast<double>(st.runs()) / wall[jobs], steps / wall[jobs],
                steps / wall[jobs] / jobs);
  }
  std::printf("\nScaling jobs 2 / jobs 1: %.2fx\n", wall[1] / wall[2]);
  const StudySamples s = sampleStudy(st);
  const double lone = loneStepsPerSecond(memberScenario(st, s, 0));
  Scenario def;
  Problems problems;
  def.profile = *resolveProfile("reference-adult", defaultProfileDirs(), problems);
  const double lone_default = loneStepsPerSecond(def);
  std::printf(
      "Lone Simulation, member 0 (seated extension): %.3g steps/s; study at jobs 1: %.0f %% of "
      "it\n",
      lone, 100.0 * steps / wall[1] / lone);
  std::printf("Lone Simulation, closed_loop_bench's default scenario: %.3g steps/s\n",
              lone_default);
  std::printf("Peak RSS of this process: %.1f MiB\n", bench::peakRssMiB());
  return 0;
}
