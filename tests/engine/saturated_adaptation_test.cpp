// Adaptation while the drive saturates (issue 14, part 5; docs/model.md §9): with
// adaptation_when_saturated = freeze, psi_hat does not move on a control period whose command the
// drive clipped (|f| > i_max); with continue (the paper) it adapts on every period. The
// expectations are independent of the law's code: psi_hat of consecutive rows, the saturated flag
// of the recording, and a second run of the same scenario.
#include <cmath>

#include "engine/control/control_law.h"
#include "engine/control/controller.h"
#include "test_support.h"

using namespace kjosim;

namespace {
struct Row {
  std::array<double, 5> psi;
  bool saturated;
  double current_A, command_A;
};

std::vector<Row> rowsOf(const Scenario& sc) {
  std::vector<Row> rows;
  test::runWith(sc, [&](const Sample& r) {
    rows.push_back({r.psi, r.saturated, r.current_A, r.current_cmd_A});
  });
  return rows;
}

/// A start that saturates for long: the paper's start (theta0 = 0, theta_d(0) = 45 deg) with a
/// 1.2 A drive, below the 1.5 A that holds the shank against gravity at 0 deg.
Scenario saturatingStart(SaturatedAdaptation mode) {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 6.0;
  sc.profile.drive.i_max_A = 1.2;
  sc.controller.adaptation_when_saturated = mode;
  return sc;
}
}  // namespace

TEST_CASE("freeze: psi_hat is constant over every saturated period, and moves otherwise",
          "[saturated_adaptation]") {
  const auto rows = rowsOf(saturatingStart(SaturatedAdaptation::Freeze));
  std::size_t saturated = 0, moved = 0, unsaturated = 0;
  for (std::size_t n = 0; n + 1 < rows.size(); ++n) {
    // Row n shows the psi_hat its command used; row n+1 the one after the update at t_n.
    if (rows[n].saturated) {
      ++saturated;
      CAPTURE(n);
      REQUIRE(rows[n + 1].psi == rows[n].psi);
      REQUIRE(std::fabs(rows[n].command_A) > 1.2);
    } else {
      ++unsaturated;
      moved += rows[n + 1].psi != rows[n].psi;
    }
  }
  CHECK(saturated > 100);  // the test means something: a long saturated start
  CHECK(moved == unsaturated);
}

TEST_CASE("continue (the paper): psi_hat adapts on the saturated periods too",
          "[saturated_adaptation]") {
  const auto rows = rowsOf(saturatingStart(SaturatedAdaptation::Continue));
  std::size_t saturated = 0, moved = 0;
  for (std::size_t n = 0; n + 1 < rows.size(); ++n) {
    if (!rows[n].saturated) continue;
    ++saturated;
    moved += rows[n + 1].psi != rows[n].psi;
  }
  CHECK(saturated > 100);
  CHECK(moved == saturated);
}

TEST_CASE("freeze is identical to continue when nothing saturates", "[saturated_adaptation]") {
  // Started on the reference (theta0 = theta_d(0) = 45 deg) with a 30 A drive: never clipped (the
  // largest command is 20.75 A, at t = 1 ms).
  Scenario sc = test::defaultScenario();
  sc.run.theta0_deg = 45.0;
  sc.profile.drive.i_max_A = 30.0;
  const auto a = rowsOf(sc);
  sc.controller.adaptation_when_saturated = SaturatedAdaptation::Freeze;
  const auto b = rowsOf(sc);
  REQUIRE(a.size() == b.size());
  for (std::size_t n = 0; n < a.size(); ++n) {
    REQUIRE_FALSE(a[n].saturated);
    REQUIRE(a[n].psi == b[n].psi);
    REQUIRE(a[n].current_A == b[n].current_A);
  }
}

TEST_CASE("freeze follows a live change of i_max", "[saturated_adaptation]") {
  // The 8 A drive saturates only for 8 ms at the start; from t = 5 s the limit drops to 0.5 A,
  // below what the sinusoid needs, so the drive clips often. Each clipped period is frozen
  // against the new limit (not the 8 A the law was built with).
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 8.0;
  sc.controller.adaptation_when_saturated = SaturatedAdaptation::Freeze;
  sc.controller_changes = {{5.0, "i_max", 0.5, {}}};
  const auto rows = rowsOf(sc);
  std::size_t late_saturated = 0;
  for (std::size_t n = 5000; n + 1 < rows.size(); ++n) {
    if (!rows[n].saturated) continue;
    ++late_saturated;
    REQUIRE(std::fabs(rows[n].current_A) == 0.5);
    REQUIRE(rows[n + 1].psi == rows[n].psi);
  }
  CHECK(late_saturated > 100);
}

TEST_CASE("one step of the law: a clipped command does not adapt under freeze",
          "[saturated_adaptation]") {
  ControllerParams p;
  p.type = ControllerType::Ismc;
  p.adaptation_when_saturated = SaturatedAdaptation::Freeze;
  const PlantState x{0.0, 0.0};
  const Reference r{0.8, 0.0, 0.0};  // e = 0.8 rad: command well above 1 A
  Eigen::VectorXd psi0 = Eigen::VectorXd::Zero(4);
  ControlLawContext context{1e-3, FractionalMethod::Fast, {}, psi0, {}, 1.0};
  Controller frozen(p, context);
  const double f = frozen.update(0.0, x, r).command_A;
  REQUIRE(std::fabs(f) > 1.0);
  CHECK(frozen.state().psi_hat == psi0);
  // The same step with a limit above the command adapts by h gamma / Mbar * s * Y.
  context.current_limit_A = 2.0 * std::fabs(f);
  Controller free(p, context);
  const ControlOutput out = free.update(0.0, x, r);
  CHECK(free.state().psi_hat(1) == Approx(1e-3 * p.gamma / p.Mbar * out.surface_rad_s * 1.0));
  // And a limit raised during the run lets the frozen law adapt again.
  frozen.setCurrentLimit(1e3);
  const Eigen::VectorXd before = frozen.state().psi_hat;
  frozen.update(1e-3, x, r);
  CHECK(frozen.state().psi_hat != before);
}
