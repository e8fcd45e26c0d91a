// One test per row of docs/paper-claims.md: each measures the claim's figures again through the
// Simulation (not through the paper module) and asserts today's conclusion with a margin, then
// checks that the paper module's verdict says the same. A change of the engine that moves a
// conclusion fails here. The figure helpers of Figs. 3 and 4 are checked against closed forms.
#include <algorithm>
#include <cmath>
#include <map>

#include "../support/test_paths.h"
#include "engine/paper/paper.h"
#include "test_support.h"

using namespace kjosim;
using kjosim::paper::ClaimVerdict;

namespace {

constexpr double kDeg = 57.29577951308232;

const char* const kOtherPatients[] = {"small-elderly", "large-adult", "paediatric", "spastic-adult",
                                      "spasm-episodes"};

std::vector<paper::NamedProfile> otherPatients() {
  std::vector<paper::NamedProfile> out;
  for (const char* name : kOtherPatients) {
    Problems problems;
    auto p = loadProfile(kjosim::test::bundledProfilesDir() + "/" + name + ".json", problems);
    REQUIRE(p.has_value());
    out.emplace_back(name, *p);
  }
  return out;
}

/// The module's verdicts, computed once for all rows (about 1.5 s).
const paper::ClaimCheck& claim(const std::string& id) {
  static const std::vector<paper::ClaimCheck> claims =
      paper::checkPaperClaims(test::referenceAdult(), otherPatients());
  for (const auto& c : claims)
    if (c.id == id) return c;
  FAIL("no claim " << id);
  return claims.front();
}

struct Late {
  double rms_rad = 0, max_rad = 0, max_abs_psi = 0, peak_cmd_A = 0;
  std::vector<double> psi_half;
  RunMetrics m;
};

/// Runs sc; error statistics over t >= from_s, psi_hat at duration/2.
Late run(const Scenario& sc, double from_s) {
  Late r;
  double sq = 0;
  long long n = 0;
  r.m = test::runWith(sc, [&](const Sample& x) {
    for (int i = 0; i < 4; ++i) r.max_abs_psi = std::max(r.max_abs_psi, std::abs(x.psi[i]));
    r.peak_cmd_A = std::max(r.peak_cmd_A, std::abs(x.current_cmd_A));
    if (r.psi_half.empty() && x.t_s >= sc.run.duration_s / 2)
      r.psi_half.assign(x.psi.begin(), x.psi.begin() + 4);
    if (x.t_s < from_s) return;
    sq += x.error_rad * x.error_rad;
    ++n;
    r.max_rad = std::max(r.max_rad, std::abs(x.error_rad));
  });
  r.rms_rad = std::sqrt(sq / static_cast<double>(n));
  return r;
}

Scenario paperScenario() {
  return test::defaultScenario();
}
double profileM() {
  return derivePlant(test::referenceAdult()).normalised_inertia;
}

Scenario exactModel() {
  Scenario sc = paperScenario();
  sc.controller.Mbar = profileM();
  sc.controller.psi0 = InitialEstimate::Nominal;
  sc.controller.gamma = 0.0;
  return sc;
}

}  // namespace

TEST_CASE("claim: finite-time reaching within Ts holds only with an exact model",
          "[paper_claims]") {
  const Late paper = run(paperScenario(), 10.0);
  CHECK_FALSE(paper.m.reaching_time_s.has_value());  // |s| never stays within 1e-3
  Scenario matched = paperScenario();
  matched.controller.Mbar = profileM();
  CHECK_FALSE(run(matched, 10.0).m.reaching_time_s.has_value());
  const Late exact = run(exactModel(), 10.0);
  REQUIRE(exact.m.reaching_time_s.has_value());
  // Reached, and well inside the bound of Eq. 37 (today 2.0 s against 4.46 s).
  REQUIRE(exact.m.ts_bound_s);
  CHECK(*exact.m.reaching_time_s < 0.8 * *exact.m.ts_bound_s);
  CHECK(claim("finite_time_reaching").verdict == ClaimVerdict::HoldsOnlyWhen);
}

TEST_CASE("claim: the tracking error reaches zero only with an exact model", "[paper_claims]") {
  const Late paper = run(paperScenario(), 10.0);
  CHECK(paper.rms_rad * kDeg > 1.0);  // today 1.67 deg
  const Late exact = run(exactModel(), 10.0);
  CHECK(exact.max_rad * kDeg < 0.02);  // "zero" of the table; today 0.0094 deg
  CHECK(claim("tracking_error_to_zero").verdict == ClaimVerdict::HoldsOnlyWhen);
}

TEST_CASE("claim: the result depends on Mbar (it is not arbitrary)", "[paper_claims]") {
  Scenario matched = paperScenario();
  matched.controller.Mbar = profileM();
  const double ratio = run(paperScenario(), 10.0).rms_rad / run(matched, 10.0).rms_rad;
  CHECK(ratio > 10.0);  // today 18.6
  CHECK(claim("arbitrary_Mbar").verdict == ClaimVerdict::DoesNotHold);
}

TEST_CASE("claim: the estimates stay bounded but do not settle within 200 s", "[paper_claims]") {
  Scenario sc = paperScenario();
  sc.run.duration_s = 200.0;
  const Late r = run(sc, 190.0);
  CHECK(std::isfinite(r.max_abs_psi));
  CHECK(r.max_abs_psi < 10 * 1.5);  // the table's bound; today 1.86
  double moved = 0;
  for (int i = 0; i < 4; ++i)
    moved = std::max(moved, std::abs(r.m.final_psi[i] - r.psi_half[static_cast<std::size_t>(i)]));
  CHECK(moved > 0.1);  // still moving between 100 s and 200 s; today 0.62
  CHECK(claim("bounded_estimates").verdict == ClaimVerdict::Holds);
  CHECK(claim("estimates_converge").verdict == ClaimVerdict::DoesNotHold);
}

TEST_CASE("claim: the fractional surface chatters less only with sign-like switching",
          "[paper_claims]") {
  auto chattering = [](ControllerType type, SwitchingFunction sw, double Mbar) {
    Scenario sc = paperScenario();
    sc.controller.type = type;
    sc.controller.switching = sw;
    sc.controller.Mbar = Mbar;
    return run(sc, 10.0).m.chattering_index_A_per_s;
  };
  const auto F = ControllerType::Ffoasmc, I = ControllerType::Itsmc;
  const auto pseudo = SwitchingFunction::PseudoSign, sign = SwitchingFunction::Sign,
             sat = SwitchingFunction::Sat;
  // Pseudo-sign and sign: FFOASMC lower (today 3.04 vs 4.53 and 82.3 vs 94.8 A/s).
  CHECK(chattering(F, pseudo, 5.0) < 0.8 * chattering(I, pseudo, 5.0));
  CHECK(chattering(F, sign, 5.0) < 0.95 * chattering(I, sign, 5.0));
  CHECK(chattering(F, pseudo, profileM()) < 0.95 * chattering(I, pseudo, profileM()));
  // With a sat boundary layer ITSMC is the lower one (today 0.904 vs 1.38 A/s).
  CHECK(chattering(I, sat, 5.0) < 0.8 * chattering(F, sat, 5.0));
  CHECK(claim("fractional_chattering").verdict == ClaimVerdict::HoldsOnlyWhen);
}

TEST_CASE("claim: on the sliding surface the fractional layer is not narrower (Fig. 3)",
          "[paper_claims]") {
  const paper::FigureParams fp;
  const auto d = paper::slidingModeErrorDynamics(
      fp.fig3_k, fp.fig3_alpha, fp.fig3_beta, fp.fig3_e0_rad, fp.fig3_step_s, fp.fig3_duration_s);
  // Independent check of the integer branch: e' = -k |e|^a sgn e reaches 0 at
  // t* = e0^(1-a) / (k (1-a)) = 1.1296 s; explicit Euler crosses within a few steps of it.
  const double t_star =
      std::pow(fp.fig3_e0_rad, 1 - fp.fig3_alpha) / (fp.fig3_k * (1 - fp.fig3_alpha));
  std::size_t cross = 0;
  while (d.integer_rad[cross] > 0) ++cross;
  CHECK(std::abs(d.t_s[cross] - t_star) < 3 * fp.fig3_step_s);
  // Both then chatter in a band of the order k h.
  const double li = paper::chatteringLayer(d.t_s, d.integer_rad, fp.fig3_layer_from_s);
  const double lf = paper::chatteringLayer(d.t_s, d.fractional_rad, fp.fig3_layer_from_s);
  CHECK(li < fp.fig3_k * fp.fig3_step_s);
  CHECK(lf > 0.9 * li);  // not narrower by the table's 10 %; today 1.05x
  CHECK(claim("sliding_mode_layer").verdict == ClaimVerdict::DoesNotHold);
}

TEST_CASE("claim: fractional decay is t^-alpha, slower than the exponential (Fig. 4)",
          "[paper_claims]") {
  const paper::FigureParams fp;
  const auto d = paper::decay2D(fp.fig4_order, 1.0, 2.0, fp.fig4_start_a, fp.fig4_start_b,
                                fp.fig4_step_s, fp.fig4_duration_s);
  // Independent reference: D^0.7 y = -y, y(0) = 1 is E_0.7(-t^0.7); E_0.7(-1) = 0.39961...
  const std::size_t at_1s = 1000;
  REQUIRE(d.t_s[at_1s] == Approx(1.0));
  CHECK(d.fractional[0][0][at_1s] == Approx(0.3996119781155994).margin(2e-3));
  CHECK(d.integer[0][0][at_1s] == Approx(std::exp(-1.0)).epsilon(1e-12));
  CHECK(d.integer[1][1][at_1s] == Approx(0.5 * std::exp(-2.0)).epsilon(1e-12));
  const double slope = paper::logLogSlope(d.t_s, d.fractional[0][0], 5.0, fp.fig4_duration_s);
  CHECK(slope < -0.6);
  CHECK(slope > -0.9);  // t^(-0.7); today -0.78 over 5-20 s
  CHECK(d.fractional[0][0].back() > 1e3 * d.integer[0][0].back());  // slower, by far
  CHECK(claim("fractional_decay").verdict == ClaimVerdict::HoldsOnlyWhen);
}

TEST_CASE("claim: the pseudo-sign chatters less than sign(s) only in short sessions",
          "[paper_claims]") {
  Scenario sign = paperScenario();
  sign.controller.switching = SwitchingFunction::Sign;
  const double short_ratio = run(sign, 10.0).m.chattering_index_A_per_s /
                             run(paperScenario(), 10.0).m.chattering_index_A_per_s;
  CHECK(short_ratio > 10.0);  // today 27x over 20 s
  Scenario long_pseudo = paperScenario(), long_sign = sign;
  long_pseudo.run.duration_s = long_sign.run.duration_s = 200.0;
  const double long_ratio = run(long_sign, 190.0).m.chattering_index_A_per_s /
                            run(long_pseudo, 190.0).m.chattering_index_A_per_s;
  CHECK(long_ratio < 2.0);  // today 1.37x over 200 s: chi(t) has decayed
  CHECK(claim("pseudo_sign_chattering").verdict == ClaimVerdict::HoldsOnlyWhen);
}

TEST_CASE("claim: FFOASMC beats ISMC, and ITSMC only in chattering", "[paper_claims]") {
  Scenario itsmc = paperScenario(), ismc = paperScenario();
  itsmc.controller.type = ControllerType::Itsmc;
  ismc.controller.type = ControllerType::Ismc;
  const RunMetrics f = run(paperScenario(), 10.0).m, i = run(itsmc, 10.0).m, l = run(ismc, 10.0).m;
  // Against ITSMC the RMS error is not lower by the table's 1 % (today 0.11314 vs 0.11296 rad).
  CHECK(f.rms_error_rad > 0.99 * i.rms_error_rad);
  CHECK(f.rms_error_rad < 1.01 * i.rms_error_rad);
  CHECK(f.rms_error_rad < 0.95 * l.rms_error_rad);                        // ISMC 0.128 rad
  CHECK(f.chattering_index_A_per_s < 0.95 * l.chattering_index_A_per_s);  // 3.04 vs 3.39 A/s
  CHECK(f.chattering_index_A_per_s < 0.8 * i.chattering_index_A_per_s);   // 3.04 vs 4.53 A/s
  CHECK(claim("better_than_integer").verdict == ClaimVerdict::HoldsOnlyWhen);
}

TEST_CASE("claim: FFOASMC chatters less than super-twisting only at STA's default gains",
          "[paper_claims]") {
  Scenario sta = paperScenario(), sta_sinusoid = paperScenario();
  sta.controller.type = sta_sinusoid.controller.type = ControllerType::Sta;
  sta_sinusoid.controller.sta_k1 = 0.5;  // A/(rad/s)^0.5
  sta_sinusoid.controller.sta_k2 = 4.0;  // A/s: just enough for this sinusoid
  const Late f = run(paperScenario(), 10.0), s = run(sta, 10.0), l = run(sta_sinusoid, 10.0);
  // Today 3.04 A/s against 16.2 A/s (defaults k1 = 1, k2 = 20) and 2.44 A/s (k1 = 0.5, k2 = 4).
  CHECK(f.m.chattering_index_A_per_s < 0.5 * s.m.chattering_index_A_per_s);
  CHECK(l.m.chattering_index_A_per_s < 0.95 * f.m.chattering_index_A_per_s);
  // STA tracks far better at both (today 0.0027 and 0.0023 deg RMS after 10 s, FFOASMC 1.67).
  CHECK(s.rms_rad < 0.01 * f.rms_rad);
  CHECK(l.rms_rad < 0.01 * f.rms_rad);
  CHECK(s.m.saturation_time_s == 0.0);
  const paper::ClaimCheck& c = claim("less_than_super_twisting");
  CHECK(c.verdict == ClaimVerdict::HoldsOnlyWhen);
  CHECK_THAT(c.command, Catch::Contains("--controller sta --set sta_k1=0.5 sta_k2=4"));
}

TEST_CASE("claim: the current is bounded because the drive clips it", "[paper_claims]") {
  const Profile p = test::referenceAdult();
  const Late r = run(paperScenario(), 10.0);
  CHECK(r.peak_cmd_A > 2 * p.drive.i_max_A);  // today 33 A at t = 1 ms
  CHECK(r.m.peak_current_A <= p.drive.i_max_A);
  CHECK(r.m.saturation_time_s > 0.0);
  CHECK(claim("bounded_current").verdict == ClaimVerdict::HoldsOnlyWhen);
}

TEST_CASE("claim: stable under other patients and their knee torque, as bounded error only",
          "[paper_claims]") {
  const double reference_rad = run(paperScenario(), 10.0).max_rad;
  for (const auto& [name, profile] : otherPatients()) {
    INFO(name);
    Scenario sc = paperScenario();
    sc.profile = profile;
    const Late r = run(sc, 10.0);          // fails the test on a fault
    CHECK(r.max_rad < 2 * reference_rad);  // today at most 1.15x (large-adult)
    CHECK(r.max_rad * kDeg > 1.0);         // bounded, not converging: today 2.5-3.4 deg
  }
  CHECK(claim("robust_to_patients").verdict == ClaimVerdict::HoldsOnlyWhen);
}

TEST_CASE("paper claims: every row has a claim, a source, figures and a command",
          "[paper_claims]") {
  REQUIRE(paper::checkPaperClaims(test::referenceAdult()).size() == 12);  // no patients: no row
  const auto claims = paper::checkPaperClaims(test::referenceAdult(), otherPatients());
  REQUIRE(claims.size() == 13);
  for (const auto& c : claims) {
    INFO(c.id);
    CHECK_FALSE(c.claim.empty());
    CHECK_FALSE(c.source.empty());
    CHECK(c.measured.find_first_of("0123456789") != std::string::npos);
    CHECK_THAT(c.command, Catch::StartsWith("kjosim-cli "));
    if (c.verdict == ClaimVerdict::HoldsOnlyWhen) CHECK_FALSE(c.condition.empty());
  }
  // A '|' in a cell would split the Markdown table: every row has exactly 6 unescaped bars.
  const std::string md = paper::claimsMarkdown(claims);
  std::size_t start = 0, rows = 0;
  for (std::size_t end; (end = md.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string line = md.substr(start, end - start);
    int bars = 0;
    for (std::size_t i = 0; i < line.size(); ++i)
      if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++bars;
    CHECK(bars == 6);
    ++rows;
  }
  CHECK(rows == claims.size() + 2);
}

TEST_CASE("the Compare buttons' judgements use the table's words", "[paper_claims]") {
  RunMetrics f, i;
  f.chattering_index_A_per_s = 3.0;
  i.chattering_index_A_per_s = 4.5;
  f.rms_error_rad = 0.11314;
  i.rms_error_rad = 0.11296;
  const std::string text = paper::judgeFractionalVsInteger(f, i);
  CHECK_THAT(text, Catch::Contains(std::string(paper::kFractionalChatteringClaim) + ": holds"));
  CHECK_THAT(text,
             Catch::Contains(std::string(paper::kFractionalTrackingClaim) + ": does not hold"));
  CHECK_THAT(text, Catch::Contains("equal within 1 %"));
  f.rms_error_rad = 0.09;  // clearly better now
  CHECK_THAT(paper::judgeFractionalVsInteger(f, i),
             Catch::Contains(std::string(paper::kFractionalTrackingClaim) + ": holds"));
  RunMetrics p, s;
  p.chattering_index_A_per_s = 3.0;
  s.chattering_index_A_per_s = 82.0;
  CHECK_THAT(paper::judgePseudoSignVsSign(p, s),
             Catch::Contains(std::string(paper::kPseudoSignClaim) + ": holds on these runs"));
  p.chattering_index_A_per_s = 82.0;
  CHECK_THAT(paper::judgePseudoSignVsSign(p, s),
             Catch::Contains(std::string(paper::kPseudoSignClaim) + ": does not hold"));
}
