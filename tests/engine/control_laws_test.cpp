// The table of control laws (engine/control/control_law.h): each row, the names every reader takes
// from it, and the laws' tokens through a session file.
#include "engine/control/control_law.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "../support/test_paths.h"
#include "engine/control/controller_changes.h"
#include "engine/model/plant.h"
#include "test_support.h"

using namespace kjosim;

namespace {
using Keys = std::vector<std::string_view>;

/// Every key of visitFields(ControllerParams), in order.
std::vector<std::string> controllerKeys() {
  struct Walk final : NumericFieldVisitor {
    std::vector<std::string> keys;
    void number(const NumberSpec& s, double&) override { keys.emplace_back(s.key); }
    void optionalNumber(const NumberSpec& s, std::optional<double>&) override {
      keys.emplace_back(s.key);
    }
    void integer(const IntegerSpec& s, long long&) override { keys.emplace_back(s.key); }
    void choice(const ChoiceSpec& s, std::string&) override { keys.emplace_back(s.key); }
  } walk;
  ControllerParams p;
  visitFields(walk, p);
  return walk.keys;
}

const Keys kSlidingSettings = {"switching", "regressor", "psi0", "adaptation_when_saturated",
                               "sign_smoothing_rad_s"};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
  return out;
}
}  // namespace

TEST_CASE("the table: one row per ControllerType, each key a ControllerParams field",
          "[control_laws]") {
  const auto keys = controllerKeys();
  std::set<std::string_view> tokens, labels;
  for (std::size_t i = 0; i < controlLaws().size(); ++i) {
    const ControlLawInfo& law = controlLaws()[i];
    CAPTURE(law.token);
    CHECK(static_cast<std::size_t>(law.type) == i);
    CHECK(&controlLaw(law.type) == &law);
    CHECK(findControlLaw(law.token) == &law);
    CHECK(tokens.insert(law.token).second);
    CHECK(labels.insert(law.label).second);
    CHECK_FALSE(law.description.empty());
    CHECK(law.choice_label.substr(0, law.label.size()) == law.label);
    REQUIRE(law.make != nullptr);
    for (auto list : {law.gains, law.settings}) {
      for (std::string_view key : list) {
        CAPTURE(key);
        CHECK(std::find(keys.begin(), keys.end(), key) != keys.end());
        CHECK(key != "type");
      }
    }
  }
  CHECK(findControlLaw("bogus") == nullptr);
}

TEST_CASE("the sliding-mode laws' rows", "[control_laws]") {
  const ControlLawInfo& f = controlLaw(ControllerType::Ffoasmc);
  CHECK(f.token == "ffoasmc");
  CHECK(f.label == "FFOASMC");
  CHECK(f.gains == Keys{"rho", "k", "alpha", "Mbar", "lambda", "beta", "eta", "mu", "gamma",
                        "chi_n", "chi_min", "phi"});
  CHECK(f.settings == kSlidingSettings);
  CHECK(f.reaching_bound.applies);
  CHECK(f.reaching_bound.after_steps == 1);  // s(h): I^(1-beta)[g] has risen by then

  const ControlLawInfo& i = controlLaw(ControllerType::Itsmc);
  CHECK(i.token == "itsmc");
  CHECK(i.label == "ITSMC");
  CHECK(i.gains == Keys{"rho", "k", "alpha", "Mbar", "lambda", "eta", "mu", "gamma", "chi_n",
                        "chi_min", "phi"});
  CHECK(i.settings == Keys{"switching", "regressor", "psi0", "adaptation_when_saturated",
                           "sign_smoothing_rad_s", "itsmc_error_floor_rad"});
  CHECK(i.reaching_bound.applies);
  CHECK(i.reaching_bound.after_steps == 0);

  const ControlLawInfo& l = controlLaw(ControllerType::Ismc);
  CHECK(l.token == "ismc");
  CHECK(l.label == "ISMC");
  CHECK(l.gains ==
        Keys{"rho", "k", "Mbar", "lambda", "eta", "mu", "gamma", "chi_n", "chi_min", "phi"});
  CHECK(l.settings == kSlidingSettings);
  CHECK(l.reaching_bound.applies);
  CHECK(l.reaching_bound.after_steps == 0);
  CHECK_FALSE(l.uses("alpha"));
  CHECK_FALSE(l.uses("beta"));
}

TEST_CASE("the names the CLI and the live changes list come from the table, in file order",
          "[control_laws]") {
  CHECK(joined(controllerGainNames()) ==
        "rho k alpha Mbar lambda beta eta mu gamma chi_n chi_min phi Kp Kd sta_k1 sta_k2");
  // The live-change names: the gains but beta, the drive's limit, the other numbers, the token
  // (the order of the "known:" list in messages).
  CHECK(joined(controllerChangeNames()) ==
        "rho k alpha Mbar lambda eta mu gamma chi_n chi_min phi Kp Kd sta_k1 sta_k2 i_max "
        "itsmc_error_floor_rad "
        "sign_smoothing_rad_s switching");
  CHECK(controlLawTokens("|") == "ffoasmc|itsmc|ismc|pd|sta");
}

TEST_CASE("the table holds each law's tuning box and overlay colour", "[control_laws]") {
  std::set<std::string_view> words;
  for (const ControlLawInfo& law : controlLaws()) {
    CAPTURE(law.token);
    REQUIRE_FALSE(law.tune_box.empty());
    for (const GainBounds& b : law.tune_box) {
      CAPTURE(b.key);
      CHECK(std::find(law.gains.begin(), law.gains.end(), b.key) != law.gains.end());
      CHECK(b.low > 0.0);
      CHECK(b.high > b.low);
    }
    CHECK_FALSE(law.chart.words.empty());
    words.insert(law.chart.words);
  }
  // The box the tuner searched before the table held it, in the same order.
  std::string box;
  for (const GainBounds& b : controlLaw(ControllerType::Ffoasmc).tune_box)
    box += (box.empty() ? "" : " ") + std::string(b.key);
  CHECK(box == "Mbar rho k gamma eta mu lambda beta");
  CHECK(controlLaw(ControllerType::Itsmc).chart.words == "reddish purple");
  CHECK(controlLaw(ControllerType::Ismc).chart.words == "sky blue");
  // FFOASMC and PD share vermillion; every other law has a colour of its own.
  CHECK(words.size() == controlLaws().size() - 1);
}

TEST_CASE("every law's token round-trips through a session file", "[control_laws]") {
  for (const ControlLawInfo& law : controlLaws()) {
    CAPTURE(law.token);
    Scenario sc = test::defaultScenario();
    sc.controller.type = law.type;
    const std::string json = sessionToJson(sc);
    CHECK(json.find("\"type\": \"" + std::string(law.token) + "\"") != std::string::npos);
    Problems problems;
    const auto back = parseSession(json, "session.json", {}, problems);
    REQUIRE(problems.empty());
    REQUIRE(back.has_value());
    CHECK(back->controller.type == law.type);
  }
  // An unknown token is refused with the table's list.
  Scenario sc = test::defaultScenario();
  std::string json = sessionToJson(sc);
  const std::string from = "\"type\": \"ffoasmc\"";
  json.replace(json.find(from), from.size(), "\"type\": \"nope\"");
  Problems problems;
  CHECK_FALSE(parseSession(json, "session.json", {}, problems).has_value());
  REQUIRE_FALSE(problems.empty());
  CHECK(problems.front().str().find("ffoasmc") != std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// PD + gravity compensation: i = (Kp e + Kd e' - tau_g cos(theta)) / km (control_law_pd.cpp).

TEST_CASE("the PD row: its own two gains, no sliding-mode field, no Lemma 1 bound",
          "[control_laws]") {
  const ControlLawInfo& pd = controlLaw(ControllerType::Pd);
  CHECK(pd.token == "pd");
  CHECK(pd.label == "PD + gravity comp.");
  CHECK(pd.gains == Keys{"Kp", "Kd"});
  CHECK(pd.settings.empty());
  for (const char* sliding : {"rho", "k", "Mbar", "gamma", "switching", "regressor", "psi0"})
    CHECK_FALSE(pd.uses(sliding));
  CHECK_FALSE(pd.reaching_bound.applies);
  CHECK(pd.visit_own_fields != nullptr);
  // Its fields in the file and the schema, after the shared ones, with their units and rules.
  ControllerParams p;
  CHECK(p.Kp == 60.0);
  CHECK(p.Kd == 6.0);
  CHECK(setNumberField(p, "Kp", 75.0).empty());
  CHECK(p.Kp == 75.0);
  CHECK_FALSE(setNumberField(p, "Kd", 0.0).empty());  // Kd > 0: s = e' + (Kp/Kd) e
  const auto keys = controllerKeys();
  const auto kp = std::find(keys.begin(), keys.end(), "Kp");
  REQUIRE(kp + 1 < keys.end());
  CHECK(kp[1] == "Kd");
  CHECK(kp > std::find(keys.begin(), keys.end(), "sign_smoothing_rad_s"));  // the last shared one
}

TEST_CASE("PD + gravity comp. against a hand computation of i", "[control_laws]") {
  const Profile profile = test::referenceAdult();
  const PlantParameters plant = derivePlant(profile);
  ControllerParams p;
  p.type = ControllerType::Pd;
  p.Kp = 50.0;
  p.Kd = 4.0;
  // The psi0 handed in (5 entries here) is not the PD's: it keeps its own fixed estimate.
  Controller c(
      p, ControlLawContext{1e-3, FractionalMethod::Fast, {}, Eigen::VectorXd::Ones(5), plant});
  REQUIRE(c.regressorSize() == 4);
  // reference-adult: tau_g = (m1 k1 l1 + m3 k2 l3) g, km = 8 N m/A (docs/model.md §1.1).
  const double m1 = 0.061 * 70.0, l1 = 0.246 * 1.70;
  const double tau_g = (m1 * 0.606 * l1 + 0.8 * 0.5 * 0.35) * 9.81, km = 8.0;
  REQUIRE(plant.gravity_Nm == Approx(tau_g).epsilon(1e-12));
  struct Case {
    double theta, omega, theta_d, omega_d;
  };
  for (const Case k : {Case{0.0, 0.0, M_PI / 4, 0.0}, Case{0.5, 0.2, 0.8, 0.3},
                       Case{1.2, -0.4, 1.0, 0.1}, Case{2.0, 1.5, 2.0, 1.5}}) {
    CAPTURE(k.theta, k.omega, k.theta_d, k.omega_d);
    const double e = k.theta_d - k.theta, de = k.omega_d - k.omega;
    const double i = (50.0 * e + 4.0 * de - tau_g * std::cos(k.theta)) / km;
    const ControlOutput out = c.update(0.1, {k.theta, k.omega}, {k.theta_d, k.omega_d, 7.0});
    CHECK(out.command_A == Approx(i).epsilon(1e-12));
    CHECK(out.error_rad == e);
    CHECK(out.surface_rad_s == Approx(de + 50.0 / 4.0 * e).margin(1e-15));
    CHECK(out.regressor_accel == 7.0);  // no feed-forward of theta_d''
  }
  // The estimate it shows is the one it uses, and it never adapts.
  CHECK(c.state().psi_hat(0) == 0.0);
  CHECK(c.state().psi_hat(1) == Approx(-tau_g / km).epsilon(1e-12));
  CHECK(c.state().psi_hat(2) == 0.0);
  CHECK(c.state().psi_hat(3) == 0.0);
  CHECK(c.state().memory == nullptr);
}

TEST_CASE("PD + gravity comp. holds the shank still on the reference (the sign of tau_g)",
          "[control_laws]") {
  // At rest on the reference the command must cancel gravity: theta'' = 0 in the true plant.
  const Profile profile = test::referenceAdult();
  const Plant plant(derivePlant(profile), nullptr);
  ControllerParams p;
  p.type = ControllerType::Pd;
  Controller c(
      p, ControlLawContext{
             1e-3, FractionalMethod::Fast, {}, Eigen::VectorXd::Zero(4), derivePlant(profile)});
  for (double deg : {0.0, 30.0, 60.0, 110.0}) {
    CAPTURE(deg);
    const PlantState x{deg * M_PI / 180.0, 0.0};
    const double i = c.update(0.0, x, {x.theta_rad, 0.0, 0.0}).command_A;
    CHECK(std::fabs(plant.derivatives(0.0, x, i).omega_rad_s) < 1e-12);
  }
}

TEST_CASE("PD + gravity comp. tracks the default sinusoid on reference-adult", "[control_laws]") {
  Scenario sc = test::defaultScenario();  // 20 s, theta(0) = 0, 45 deg below the reference
  sc.controller.type = ControllerType::Pd;
  double sum_sq = 0.0, worst = 0.0;
  long long n = 0;
  const RunMetrics m = test::runWith(sc, [&](const Sample& r) {
    if (r.t_s < 2.0) return;  // the start-up from 45 deg of error
    sum_sq += r.error_rad * r.error_rad;
    worst = std::max(worst, std::fabs(r.error_rad));
    ++n;
  });
  const double late_rms = std::sqrt(sum_sq / static_cast<double>(n));
  // Measured with Kp = 60, Kd = 6: 0.0132 rad RMS and 0.0165 rad max after 2 s, 0.056 rad RMS
  // over the whole run, 4.79 A peak (docs/engine.md "Control laws"). Bounds with ~50 % margin.
  CHECK(late_rms < 0.02);
  CHECK(worst < 0.025);
  CHECK(m.rms_error_rad < 0.07);
  CHECK(m.peak_current_A < 6.0);
  CHECK(m.saturation_time_s == 0.0);
  CHECK_FALSE(m.ts_bound_s.has_value());  // Lemma 1 does not apply
  CHECK(m.ts_bound_note.find("n/a: Lemma 1 holds for the sliding-mode laws") == 0);
  CHECK(m.verdict.level == VerdictLevel::Ok);
}

// ---------------------------------------------------------------------------------------------
// STA, super-twisting: f = Mbar (theta_d'' + k e') + k1 sig(s)^(1/2) + v, v' = k2 sgn(s),
// s = e' + k e (control_law_sta.cpp, docs/model.md §2.1).

namespace {
ControllerParams staParams() {
  ControllerParams p;
  p.type = ControllerType::Sta;
  p.k = 2.0;
  p.Mbar = 0.5;
  p.sta_k1 = 3.0;
  p.sta_k2 = 40.0;
  return p;
}
ControlLawContext staContext() {
  return {1e-3,
          FractionalMethod::Fast,
          {},
          Eigen::VectorXd::Zero(4),
          derivePlant(test::referenceAdult())};
}
}  // namespace

TEST_CASE("the STA row: ISMC's surface gains and its own two, no Lemma 1 bound", "[control_laws]") {
  const ControlLawInfo& sta = controlLaw(ControllerType::Sta);
  CHECK(sta.token == "sta");
  CHECK(sta.label == "STA");
  CHECK(sta.gains == Keys{"k", "Mbar", "sta_k1", "sta_k2"});
  CHECK(sta.settings.empty());  // no switching function, regressor or adaptation
  CHECK_FALSE(sta.uses("switching"));
  CHECK_FALSE(sta.reaching_bound.applies);
  ControllerParams p;
  CHECK(p.sta_k1 == 1.0);
  CHECK(p.sta_k2 == 20.0);
  CHECK(setNumberField(p, "sta_k2", 35.0).empty());
  CHECK(p.sta_k2 == 35.0);
  CHECK_FALSE(setNumberField(p, "sta_k1", 0.0).empty());  // k1 > 0
}

TEST_CASE("STA against a hand computation: the continuous term, then v integrating h k2 sgn(s)",
          "[control_laws]") {
  Controller c(staParams(), staContext());
  REQUIRE(c.regressorSize() == 4);
  const double h = 1e-3;
  // e = 0.3 rad, e' = 0.2 rad/s: s = 0.2 + 2 * 0.3 = 0.8 rad/s; feed-forward 0.5 (1.5 + 2 * 0.2).
  const PlantState x{0.2, 0.1};
  const Reference r{0.5, 0.3, 1.5};
  const double s = 0.8, ff = 0.5 * (1.5 + 2.0 * 0.2), cont = 3.0 * std::sqrt(s);
  for (int n = 0; n < 5; ++n) {
    CAPTURE(n);
    const ControlOutput out = c.update(n * h, x, r);
    CHECK(out.surface_rad_s == Approx(s).epsilon(1e-12));
    CHECK(out.error_rad == Approx(0.3).epsilon(1e-12));
    CHECK(out.regressor_accel == Approx(1.5 + 2.0 * 0.2).epsilon(1e-12));
    // v(n) = n h k2: the integral grows by 0.04 A a period while s > 0.
    CHECK(out.command_A == Approx(ff + cont + n * h * 40.0).epsilon(1e-12));
  }
  // s < 0 (the error turned): the continuous term turns at once, v now falls by h k2.
  const PlantState y{0.8, 0.3};  // e = -0.3, e' = 0: s = -0.6
  const double v5 = 5 * h * 40.0;
  CHECK(c.update(5 * h, y, r).command_A ==
        Approx(0.5 * 1.5 - 3.0 * std::sqrt(0.6) + v5).epsilon(1e-12));
  CHECK(c.update(6 * h, y, r).command_A ==
        Approx(0.5 * 1.5 - 3.0 * std::sqrt(0.6) + v5 - h * 40.0).epsilon(1e-12));
  CHECK(c.state().psi_hat.isZero());  // no estimate, never adapted
  CHECK(c.state().memory == nullptr);
}

TEST_CASE("STA: a live gain change keeps v, a new controller starts from v = 0", "[control_laws]") {
  const double h = 1e-3;
  const PlantState x{0.2, 0.1};
  const Reference r{0.5, 0.3, 1.5};
  const double ff = 0.5 * (1.5 + 2.0 * 0.2), cont = 3.0 * std::sqrt(0.8);
  Controller c(staParams(), staContext());
  for (int n = 0; n < 10; ++n) c.update(n * h, x, r);  // v = 10 h k2 = 0.4 A
  ControllerParams doubled = staParams();
  doubled.sta_k2 = 80.0;
  c.setGains(doubled);
  // v is kept (no step in the current); it grows at the new rate from here.
  CHECK(c.update(10 * h, x, r).command_A == Approx(ff + cont + 0.4).epsilon(1e-12));
  CHECK(c.update(11 * h, x, r).command_A == Approx(ff + cont + 0.4 + h * 80.0).epsilon(1e-12));
  // The integral belongs to the law: a new run's controller starts from v(0) = 0.
  Controller fresh(staParams(), staContext());
  CHECK(fresh.update(0.0, x, r).command_A == Approx(ff + cont).epsilon(1e-12));
}

namespace {
struct LateRun {
  RunMetrics m;
  double late_rms_rad = 0.0, late_max_step_A = 0.0;
};
/// Runs sc; the RMS error and the largest change of the command from one period to the next,
/// both over t >= from_s.
LateRun runLate(const Scenario& sc, double from_s) {
  LateRun out;
  double sum_sq = 0.0, last_A = 0.0;
  long long n = 0;
  out.m = test::runWith(sc, [&](const Sample& x) {
    if (x.t_s >= from_s) {
      sum_sq += x.error_rad * x.error_rad;
      ++n;
      out.late_max_step_A = std::max(out.late_max_step_A, std::fabs(x.current_cmd_A - last_A));
    }
    last_A = x.current_cmd_A;
  });
  out.late_rms_rad = std::sqrt(sum_sq / static_cast<double>(n));
  return out;
}
}  // namespace

TEST_CASE("STA tracks the paper's sinusoid and the seated extension without saturating",
          "[control_laws]") {
  Scenario sinusoid = test::defaultScenario();  // 20 s from theta(0) = 0, 45 deg of error
  sinusoid.controller.type = ControllerType::Sta;
  Scenario seated = sinusoid;
  Problems problems;
  const auto tr = loadTrajectory(
      kjosim::test::bundledProfilesDir() + "/trajectories/seated-extension.json", problems);
  REQUIRE(tr.has_value());
  seated.trajectory = *tr;
  // Measured with the defaults k1 = 1, k2 = 20: RMS error after 10 s 0.0027 deg (sinusoid) and
  // 0.0069 deg (seated extension), peak command 5.3 A and 1.5 A (docs/model.md §2.1).
  for (const Scenario& sc : {sinusoid, seated}) {
    CAPTURE(sc.trajectory.name);
    const LateRun r = runLate(sc, 10.0);
    CHECK(r.late_rms_rad * 57.29577951308232 < 0.05);
    CHECK(r.m.saturation_time_s == 0.0);
    CHECK(r.m.peak_current_A < 6.0);
    REQUIRE(r.m.reaching_time_s.has_value());
    CHECK(*r.m.reaching_time_s < 5.0);
    CHECK_FALSE(r.m.ts_bound_s.has_value());  // Lemma 1 does not apply
  }
}

TEST_CASE("STA's current is continuous: it chatters far less than ISMC with sign(s)",
          "[control_laws]") {
  Scenario sta = test::defaultScenario(), ismc_sign = test::defaultScenario();
  sta.controller.type = ControllerType::Sta;
  ismc_sign.controller.type = ControllerType::Ismc;
  ismc_sign.controller.switching = SwitchingFunction::Sign;
  const LateRun s = runLate(sta, 10.0), i = runLate(ismc_sign, 10.0);
  // Today 16 A/s against 91 A/s over the run; after 10 s the largest step of the command from
  // one period to the next is about h k2 for STA, the jump 2 Mbar eta = 1 A for sign(s).
  CHECK(s.m.chattering_index_A_per_s < 0.3 * i.m.chattering_index_A_per_s);
  CHECK(s.late_max_step_A < 0.1);
  CHECK(i.late_max_step_A > 0.5);
}
