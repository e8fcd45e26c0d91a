// Population studies (issue 11): the bundled 200-member rehearsal of the seated extension
// (profiles/studies/seated-extension-rehearsal.json: 20 s at dt 1 ms, 4·10⁶ steps) at --jobs 1
// and 2 in one run (scaling), its per-core throughput against a lone Simulation of the same
// member 0 scenario and of closed_loop_bench's default scenario (and the same population on that
// scenario), and peak RSS. Wall and CPU
// time both: on a shared machine CPU time is the steadier throughput figure, wall time the
// only scaling figure.
//   build/default/bench/study_bench [--quick] [--members N]
//   build/default/bench/study_bench --rss MEMBERS DURATION_S   (memory of a large short study)
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_util.h"
#include "engine/io/io.h"
#include "engine/study/study.h"
#include "engine/study/study_io.h"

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

/// CPU seconds (user + system) of this process so far: on a shared machine the figure that
/// other jobs disturb least (wall time also counts the time the scheduler gave to others).
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Timing {
  double wall_s = 0.0, cpu_s = 0.0;
};

template <class F>
Timing timed(F&& f) {
  const double w0 = bench::nowSeconds(), c0 = cpuSeconds();
  f();
  return {bench::nowSeconds() - w0, cpuSeconds() - c0};
}

/// Every run of the study as a lone Simulation, one after the other on this thread (no
/// envelope, no results): the work of the study without the study's machinery.
Timing loneRuns(const Study& st, long long& steps) {
  const StudySamples samples = sampleStudy(st);
  steps = 0;
  return timed([&] {
    for (long long r = 0; r < st.runs(); ++r) {
      Simulation sim(memberScenario(st, samples, r));
      while (sim.advance()) {
      }
      steps += sim.stepsDone();
    }
  });
}

double loneStepsPerCpuSecond(const Scenario& sc) {
  long long steps = 0;
  const Timing t = timed([&] {
    Simulation sim(sc);
    while (sim.advance()) {
    }
    steps = sim.stepsDone();
  });
  return static_cast<double>(steps) / t.cpu_s;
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
  std::printf(
      "| jobs | wall s | CPU s | runs/s | steps/s (wall) | steps per CPU s |\n"
      "|---|---|---|---|---|---|\n");
  Timing t[3];
  std::string csv1;
  for (unsigned jobs : {1u, 2u}) {
    StudyRunOptions o;
    o.jobs = jobs;
    StudyRunResult r;
    t[jobs] = timed([&] { r = runStudy(st, o); });
    const std::string csv = membersCsv(st, sampleStudy(st), r.results);
    if (jobs == 1) csv1 = csv;
    if (jobs == 2 && csv != csv1) std::printf("members.csv differs between jobs 1 and 2!\n");
    std::printf("| %u | %.3f | %.3f | %.1f | %.3g | %.3g |\n", jobs, t[jobs].wall_s, t[jobs].cpu_s,
                static_cast<double>(st.runs()) / t[jobs].wall_s, steps / t[jobs].wall_s,
                steps / t[jobs].cpu_s);
  }
  std::printf("\nScaling jobs 2 / jobs 1 (wall): %.2fx\n", t[1].wall_s / t[2].wall_s);
  long long lone_steps = 0;
  const Timing lone = loneRuns(st, lone_steps);
  std::printf(
      "The same %lld runs as lone Simulations on one thread: %.3f s wall, %.3f s CPU, %.3g steps "
      "per CPU s; the study at jobs 1: %.0f %% of that throughput (per CPU s)\n",
      st.runs(), lone.wall_s, lone.cpu_s, static_cast<double>(lone_steps) / lone.cpu_s,
      100.0 * lone.cpu_s / t[1].cpu_s);
  {
    const StudySamples samples = sampleStudy(st);
    const Timing setup = timed([&] {
      for (long long r = 0; r < st.runs(); ++r) Simulation sim(memberScenario(st, samples, r));
    });
    std::printf(
        "Setting up the %lld runs alone (scenario, checks, Ts bound, kernel; no step): %.3f s CPU, "
        "%.2f ms per run\n",
        st.runs(), setup.cpu_s, 1e3 * setup.cpu_s / static_cast<double>(st.runs()));
  }
  Scenario def;
  Problems problems;
  def.profile = *resolveProfile("reference-adult", defaultProfileDirs(), problems);
  const StudySamples s = sampleStudy(st);
  std::printf("Lone Simulation, member 0 (seated extension): %.3g steps per CPU s\n",
              loneStepsPerCpuSecond(memberScenario(st, s, 0)));
  const double lone_default = loneStepsPerCpuSecond(def);
  std::printf("Lone Simulation, closed_loop_bench's default scenario: %.3g steps per CPU s\n",
              lone_default);
  {
    // The same population on closed_loop_bench's own scenario (the paper's sinusoid, 20 s): the
    // per-core comparison with that bench on equal work. The seated extension costs more per step
    // (its holds keep |omega| small, where the friction's tanh runs in every RK4 stage).
    Study on_default = st;
    on_default.base.trajectory = def.trajectory;
    on_default.base.run = def.run;
    on_default.base.run.duration_s = st.base.run.duration_s;
    StudyRunOptions o;
    o.jobs = 1;
    const Timing td = timed([&] { runStudy(on_default, o); });
    const double steps_default =
        static_cast<double>(on_default.runs()) * static_cast<double>(on_default.stepsPerRun());
    std::printf(
        "The same population on that default scenario at jobs 1: %.3f s CPU, %.3g steps per CPU "
        "s, %.0f %% of the lone default Simulation\n",
        td.cpu_s, steps_default / td.cpu_s, 100.0 * steps_default / td.cpu_s / lone_default);
  }
  std::printf("Peak RSS of this process: %.1f MiB\n", bench::peakRssMiB());
  return 0;
}
