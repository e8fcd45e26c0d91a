// Fractional operators alone: reference (full memory) vs fast (sum of exponentials) path.
// Prints ns/step for both operators together, the error against the exact values of docs/model.md
// §3 (g(t) = t, which both schemes reproduce exactly, so what remains is the kernel approximation
// and rounding), and the number of exponentials K.
//   build/default/bench/fractional_bench [--quick]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

#include "bench_util.h"
#include "engine/control/fractional.h"
#include "engine/io/io.h"
#include "engine/run/simulator.h"

using namespace kjosim;

namespace {

struct Result {
  double ns_per_step, err_i, err_d;
  std::size_t k;
};

Result run(FractionalMethod method, double beta, long long n, double h, double tol) {
  auto mem = makeFractionalMemory(method, beta, h, SoeSettings{tol, n * h + 2 * h});
  volatile double sink = 0.0;
  const double t0 = bench::nowSeconds();
  for (long long i = 0; i <= n; ++i) {
    mem->push(static_cast<double>(i) * h);
    // The controller reads both operators at every step.
    sink = sink + mem->integral() + mem->derivative();
  }
  const double elapsed = bench::nowSeconds() - t0;
  const double t = n * h;
  const double exact_i = std::pow(t, 2 - beta) / std::tgamma(3 - beta);
  const double exact_d = std::pow(t, 1 - beta) / std::tgamma(2 - beta);
  const auto* soe = dynamic_cast<const SoeFractionalMemory*>(mem.get());
  return {elapsed / static_cast<double>(n + 1) * 1e9, std::fabs(mem->integral() - exact_i) / t,
          std::fabs(mem->derivative() - exact_d), soe ? soe->exponentials() : 0};
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const double h = 1e-3;
  std::printf(
      "Fractional operators, both together per step (push + I^(1-beta) + D^beta), h = 1 ms\n");
  std::printf("errors: g(t) = t against the exact values at t_N; I relative to max|g| = t_N\n\n");
  std::printf("| beta | N | path | tolerance | K | ns/step (median of 5) | error I | error D |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (double beta : {0.99, 0.5}) {
    std::map<long long, double> reference_ns_at;
    for (long long n : {10000LL, 100000LL, 1000000LL}) {
      for (double tol : {1e-10, 1e-6}) {
        std::vector<double> times;
        Result r{};
        for (int rep = 0; rep < (quick ? 1 : 5); ++rep) {
          r = run(FractionalMethod::Fast, beta, n, h, tol);
          times.push_back(r.ns_per_step);
        }
        std::printf("| %.2f | %lld | fast | %.0e | %zu | %.1f | %.1e | %.1e |\n", beta, n, tol, r.k,
                    bench::median(times), r.err_i, r.err_d);
      }
      if (n <= (quick ? 10000 : 100000)) {
        const Result r = run(FractionalMethod::Reference, beta, n, h, 1e-10);
        reference_ns_at[n] = r.ns_per_step;
        std::printf("| %.2f | %lld | reference | - | - | %.1f | %.1e | %.1e |\n", beta, n,
                    r.ns_per_step, r.err_i, r.err_d);
      } else {
        // O(n) per step: the mean cost grows like N, so extrapolate from the largest N run.
        const auto last = reference_ns_at.rbegin();
        const double ns = last->second * static_cast<double>(n) / static_cast<double>(last->first);
        std::printf(
            "| %.2f | %lld | reference | - | - | not run (O(N^2) total): ~%.0f, %.0f min | - | - "
            "|\n",
            beta, n, ns, ns * static_cast<double>(n) * 1e-9 / 60.0);
      }
    }
  }
  // The default scenario's own signal g = sig(e)^alpha (20 s at 1 ms), through both paths.
  {
    Problems problems;
    Scenario sc;
    sc.profile = *resolveProfile("reference-adult", defaultProfileDirs(), problems);
    const ControllerParams& p = sc.controller;
    Simulation sim(sc);
    ReferenceFractionalMemory ref(p.beta, sc.run.dt_s);
    SoeFractionalMemory fast(p.beta, sc.run.dt_s,
                             {sc.run.soe_tolerance, sc.run.duration_s + 2 * sc.run.dt_s});
    double max_g = 0.0, worst_i = 0.0, worst_d = 0.0;
    while (sim.advance()) {
      const double e = sim.sample().error_rad;
      const double g = std::copysign(std::pow(std::fabs(e), p.alpha), e);
      max_g = std::max(max_g, std::fabs(g));
      ref.push(g);
      fast.push(g);
      worst_i = std::max(worst_i, std::fabs(ref.integral() - fast.integral()));
      worst_d = std::max(worst_d, std::fabs(ref.derivative() - fast.derivative()));
    }
    std::printf(
        "\nDefault scenario, g = sig(e)^alpha over %lld steps, K = %zu: max |fast - reference| "
        "/ max |g| = %.1e (I^(1-beta)), %.1e (D^beta); required <= 1e-8\n",
        sim.stepsDone(), fast.exponentials(), worst_i / max_g, worst_d / max_g);
  }
  return 0;
}
