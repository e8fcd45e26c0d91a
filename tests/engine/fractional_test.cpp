// Fractional operators against exact values (docs/model.md §3), measured convergence orders,
// fractional relaxation (Mittag-Leffler), and the fast path against the full-memory reference.
#include "engine/control/fractional.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

using namespace kjosim;

namespace {

struct OperatorValues {
  double integral, derivative;
};

OperatorValues atOne(FractionalMethod method, double beta, int n,
                     const std::function<double(double)>& g) {
  const double h = 1.0 / n;
  auto mem = makeFractionalMemory(method, beta, h, SoeSettings{1e-12, 2.0});
  for (int i = 0; i <= n; ++i) mem->push(g(i * h));
  return {mem->integral(), mem->derivative()};
}

// Exact Caputo derivative and RL integral (order 1 - beta) of t^p at t = 1.
double exactD(double beta, double p) {
  return std::tgamma(p + 1) / std::tgamma(p + 1 - beta);
}
double exactI(double beta, double p) {
  return std::tgamma(p + 1) / std::tgamma(p + 2 - beta);
}

}  // namespace

TEST_CASE("Exact values of docs/model.md §3 at t = 1 (beta = 0.99)", "[fractional]") {
  // Linear g is reproduced exactly by both schemes (piecewise-linear interpolation), so these
  // hold to rounding on a coarse grid; t^2 needs a fine grid (error O(h^(2-beta))).
  for (auto method : {FractionalMethod::Reference, FractionalMethod::Fast}) {
    const double tol = method == FractionalMethod::Reference ? 1e-13 : 1e-10;
    const auto lin = atOne(method, 0.99, 100, [](double t) { return t; });
    CHECK(lin.derivative == Approx(1.005706528500385).margin(tol));
    CHECK(lin.integral == Approx(0.9957490381191931).margin(tol));
    const auto one = atOne(method, 0.99, 100, [](double) { return 1.0; });
    CHECK(one.integral == Approx(1.005706528500385).margin(tol));
    CHECK(one.derivative == Approx(0.0).margin(tol));
    const auto sq = atOne(method, 0.99, 20000, [](double t) { return t * t; });
    CHECK(sq.derivative == Approx(1.991498076238386).margin(2e-4));  // L1: ~ 0.9 h^1.01
    CHECK(sq.integral == Approx(0.9907950628051673).margin(1e-9));   // trapezoid: O(h^2)
  }
}

TEST_CASE("Exact values for beta in {0.3, 0.5, 0.9, 0.99}", "[fractional]") {
  for (double beta : {0.3, 0.5, 0.9, 0.99}) {
    CAPTURE(beta);
    for (auto method : {FractionalMethod::Reference, FractionalMethod::Fast}) {
      const auto lin = atOne(method, beta, 64, [](double t) { return t; });
      CHECK(lin.derivative == Approx(exactD(beta, 1)).margin(1e-10));
      CHECK(lin.integral == Approx(exactI(beta, 1)).margin(1e-10));
      const auto cube = atOne(method, beta, 4096, [](double t) { return t * t * t; });
      CHECK(cube.derivative == Approx(exactD(beta, 3)).margin(3e-3));
      CHECK(cube.integral == Approx(exactI(beta, 3)).margin(1e-6));
    }
  }
}

TEST_CASE("Measured convergence orders within 0.25 of theory", "[fractional]") {
  // Theory: product trapezoid for I^(1-beta) is order 2; L1 for D^beta is order 2 - beta.
  for (double beta : {0.3, 0.5, 0.9, 0.99}) {
    CAPTURE(beta);
    auto g = [](double t) { return t * t * t + 0.5 * t * t; };
    const double dx = exactD(beta, 3) + 0.5 * exactD(beta, 2);
    const double ix = exactI(beta, 3) + 0.5 * exactI(beta, 2);
    double prev_d = 0, prev_i = 0;
    std::vector<double> order_d, order_i;
    for (int n : {256, 512, 1024, 2048}) {
      const auto v = atOne(FractionalMethod::Reference, beta, n, g);
      const double ed = std::fabs(v.derivative - dx), ei = std::fabs(v.integral - ix);
      if (prev_d > 0) {
        order_d.push_back(std::log2(prev_d / ed));
        order_i.push_back(std::log2(prev_i / ei));
      }
      prev_d = ed;
      prev_i = ei;
    }
    CAPTURE(order_d, order_i);
    CHECK(order_d.back() == Approx(2.0 - beta).margin(0.25));
    CHECK(order_i.back() == Approx(2.0).margin(0.25));
  }
}

TEST_CASE("Relaxation D^a y = -y follows the Mittag-Leffler function", "[fractional]") {
  // Implicit L1: D_(n+1) = local y_(n+1) + rest = -y_(n+1). Exact y(1) = E_a(-1) (docs/model.md
  // §3).
  const std::pair<double, double> cases[] = {{0.5, 0.4275835761558070},
                                             {0.7, 0.3996119781155994},
                                             {0.9, 0.3760660214246419},
                                             {0.99, 0.3685483180603396}};
  for (auto [alpha, exact] : cases) {
    CAPTURE(alpha);
    double previous_error = 1.0;
    for (int n : {1000, 4000, 16000}) {
      SoeFractionalMemory mem(alpha, 1.0 / n, {1e-12, 2.0});
      mem.push(1.0);
      double y = 1.0;
      for (int i = 1; i <= n; ++i) {
        const AffineDerivative d = mem.nextDerivative();
        y = -d.rest / (d.local + 1.0);
        mem.push(y);
      }
      const double error = std::fabs(y - exact);
      CAPTURE(n, y, error);
      CHECK(error < previous_error);  // converges as h -> 0
      previous_error = error;
      if (n == 16000) CHECK(error < 2e-4);
      // The affine prediction matches what push() then computes.
      CHECK(mem.derivative() == Approx(-y).margin(1e-9));
    }
  }
}

TEST_CASE("Fast path agrees with the reference path within 1e-8 over 1e5 steps", "[fractional]") {
  const int steps = 100000;
  const double h = 1e-3;
  for (double beta : {0.99, 0.5}) {
    CAPTURE(beta);
    ReferenceFractionalMemory ref(beta, h);
    SoeFractionalMemory fast(beta, h, {1e-10, steps * h + 1.0});
    // A signal like sig(e)^alpha of a tracking error: smooth, sign changes, a kink at 0.
    auto g = [](double t) {
      const double e = 0.8 * std::sin(2 * M_PI * 0.16 * t) + 0.3 * std::cos(3.1 * t);
      return std::copysign(std::pow(std::fabs(e), 0.8), e);
    };
    double max_g = 0.0, worst_i = 0.0, worst_d = 0.0;
    for (int n = 0; n <= steps; ++n) {
      const double v = g(n * h);
      max_g = std::max(max_g, std::fabs(v));
      ref.push(v);
      fast.push(v);
      if (n % 997 == 0 || n > steps - 20) {  // the reference is O(n) per query
        worst_i = std::max(worst_i, std::fabs(ref.integral() - fast.integral()));
        worst_d = std::max(worst_d, std::fabs(ref.derivative() - fast.derivative()));
      }
    }
    CAPTURE(worst_i, worst_d, fast.exponentials());
    CHECK(worst_i <= 1e-8 * max_g);
    CHECK(worst_d <= 1e-8 * max_g);
  }
}

TEST_CASE("Sum-of-exponentials fit meets its tolerance", "[fractional]") {
  for (double beta : {0.3, 0.5, 0.9, 0.99}) {
    for (double tol : {1e-6, 1e-10}) {
      const double h = 1e-3, horizon = 3600.0;
      const auto soe = fitPowerKernel(beta, h, horizon, tol);
      CAPTURE(beta, tol, soe.rate.size());
      CHECK(soe.max_relative_error <= tol);
      // Independent check on points the fit did not sample.
      for (double t : {1.3e-3, 0.0771, 3.3, 97.0, 3599.0}) {
        double approx = 0.0;
        for (std::size_t l = 0; l < soe.rate.size(); ++l)
          approx += soe.weight[l] * std::exp(-soe.rate[l] * t);
        CHECK(std::fabs(approx / (std::pow(t, -beta) / std::tgamma(1 - beta)) - 1.0) <= tol);
      }
    }
  }
  CHECK_THROWS_AS(fitPowerKernel(1.0, 1e-3, 10.0, 1e-10), std::invalid_argument);
  CHECK_THROWS_AS(fitPowerKernel(0.5, 1e-3, 1e-4, 1e-10), std::invalid_argument);
  CHECK_THROWS_AS(fitPowerKernel(0.5, 1e-3, 10.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(SoeFractionalMemory(0.0, 1e-3), std::invalid_argument);
}
