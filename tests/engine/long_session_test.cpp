// Long sessions (issue 14, part 4): the floor chi_min on chi(t) of the pseudo-sign (docs/model.md
// §2 "Switching functions", §9). The paper's chi(t) = 1/(1 + t^n) decays, so in a long session the
// pseudo-sign becomes the plain sign and the current chatters more and more; chi_min keeps a
// boundary layer. Chattering is measured as the verdict and the metrics do: the total variation of
// the applied current per second, here over a window of the run, from the rows themselves.
#include <cmath>

#include "engine/control/control_law.h"
#include "engine/control/controller.h"
#include "test_support.h"

using namespace kjosim;

namespace {
/// Total variation of current_A per second over the pairs of rows inside [from_s, to_s].
struct WindowedChattering {
  double from_s, to_s;
  double variation_A = 0.0;
  double last_t_s = -1.0, last_i_A = 0.0;
  void add(const Sample& row) {
    if (last_t_s >= from_s - 1e-9 && row.t_s <= to_s + 1e-9)
      variation_A += std::fabs(row.current_A - last_i_A);
    last_t_s = row.t_s;
    last_i_A = row.current_A;
  }
  double perSecond() const { return variation_A / (to_s - from_s); }
};

struct LongRun {
  double first20_A_per_s, last60_A_per_s;
};

/// The default scenario (reference-adult, the paper's sinusoid, FFOASMC, pseudo-sign) for 300 s.
LongRun run300s(double chi_min) {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 300.0;
  sc.controller.chi_min = chi_min;
  WindowedChattering first{0.0, 20.0}, last{240.0, 300.0};
  test::runWith(sc, [&](const Sample& row) {
    first.add(row);
    last.add(row);
  });
  return {first.perSecond(), last.perSecond()};
}
}  // namespace

TEST_CASE("chi_min = 0 is the paper's pseudo-sign, bit for bit", "[long_session]") {
  ControllerParams p;
  REQUIRE(p.chi_min == 0.0);  // the default: the paper
  for (double t : {0.0, 0.5, 3.0, 40.0, 299.999}) {
    for (double s : {-2.0, -1e-3, 0.0, 1e-6, 0.3}) {
      CAPTURE(t, s);
      CHECK(switchingValue(p, s, t) == s / (std::fabs(s) + 1.0 / (1.0 + t * t)));
    }
  }
}

TEST_CASE("chi_min floors chi(t): sw = s / (|s| + max(chi_min, 1/(1 + t^n)))", "[long_session]") {
  ControllerParams p;
  p.chi_min = 0.01;
  p.chi_n = 3.0;
  // Early, chi(t) is above the floor: unchanged.
  CHECK(switchingValue(p, 0.02, 1.0) == Approx(0.02 / (0.02 + 0.5)).epsilon(1e-15));
  // Late (t^3 = 1e6), chi(t) = 1e-6 is below the floor: the floor acts.
  CHECK(switchingValue(p, 0.02, 100.0) == Approx(0.02 / (0.02 + 0.01)).epsilon(1e-15));
  CHECK(switchingValue(p, -0.005, 100.0) == Approx(-0.005 / 0.015).epsilon(1e-15));
  // The other switching functions do not read it.
  p.switching = SwitchingFunction::Sat;
  CHECK(switchingValue(p, 0.005, 100.0) == Approx(0.5));
}

TEST_CASE("chi_min is a gain: --set, live changes and files reach it", "[long_session]") {
  ControllerParams p;
  CHECK(setNumberField(p, "chi_min", 0.01).empty());
  CHECK(p.chi_min == 0.01);
  CHECK_FALSE(setNumberField(p, "chi_min", -0.1).empty());  // range [0, 1] rad/s
  CHECK_FALSE(setNumberField(p, "chi_min", 2.0).empty());
  const auto& names = controllerChangeNames();
  CHECK(std::find(names.begin(), names.end(), "chi_min") != names.end());
  const auto& gains = controllerGainNames();
  CHECK(std::find(gains.begin(), gains.end(), "chi_min") != gains.end());
}

TEST_CASE("a live chi_min change applies from the next row", "[long_session]") {
  Scenario a = test::defaultScenario();
  a.run.duration_s = 30.0;
  Scenario b = a;
  b.controller_changes = {{15.0, "chi_min", 0.01, {}}};
  Scenario c = a;
  c.controller.chi_min = 0.01;
  std::vector<double> ia, ib, ic;
  test::runWith(a, [&](const Sample& r) { ia.push_back(r.current_A); });
  test::runWith(b, [&](const Sample& r) { ib.push_back(r.current_A); });
  test::runWith(c, [&](const Sample& r) { ic.push_back(r.current_A); });
  REQUIRE(ia.size() == ib.size());
  // Before t = 15 s the scheduled run is the paper's run; from the row at 15 s on it differs.
  for (std::size_t n = 0; n < 15000; ++n) REQUIRE(ia[n] == ib[n]);
  bool differs = false;
  for (std::size_t n = 15000; n < ia.size(); ++n) differs = differs || ia[n] != ib[n];
  CHECK(differs);
  CHECK(ib != ic);  // a floor from t = 0 changes the start too (chi(t) < 0.01 from t ~ 10 s)
}

TEST_CASE("300 s default scenario: chattering of the last 60 s against the first 20 s",
          "[long_session]") {
  // The paper's decaying chi: the chattering grows about 37x (3.0 A/s -> 112 A/s, issue 14).
  const LongRun paper = run300s(0.0);
  CAPTURE(paper.first20_A_per_s, paper.last60_A_per_s);
  CHECK(paper.first20_A_per_s == Approx(3.04).margin(0.05));
  CHECK(paper.last60_A_per_s > 10.0 * paper.first20_A_per_s);
  // With the floor: within 2x (measured 1.34 A/s and 0.72 A/s).
  const LongRun floored = run300s(0.01);
  CAPTURE(floored.first20_A_per_s, floored.last60_A_per_s);
  CHECK(floored.last60_A_per_s <= 2.0 * floored.first20_A_per_s);
  CHECK(floored.last60_A_per_s < paper.last60_A_per_s / 50.0);
}
