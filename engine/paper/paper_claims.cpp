// The paper's claims (kjosim::paper, engine/paper/paper.h): their words and the table of claims
// with one judging function each. The Compare buttons' judgements: compare_claims.cpp; the
// figures' data: paper.cpp.
#include "engine/paper/paper.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace kjosim::paper {

const char* const kFractionalChatteringClaim =
    "A fractional-order surface chatters less than the integer-order one";
const char* const kFractionalTrackingClaim = "FFOASMC tracks better than ITSMC";
const char* const kPseudoSignClaim = "The pseudo-sign s/(|s| + χ(t)) chatters less than sign(s)";

namespace {

constexpr double kDeg = 57.29577951308232;  // degrees per radian

std::string num(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}
std::string deg(double rad, int digits = 3) {
  return num(rad * kDeg, digits) + "°";
}

/// One run, summarised over the whole run and over a late window t >= late_from_s.
struct RunStats {
  RunMetrics metrics;
  double late_rms_error_rad = 0.0, late_max_error_rad = 0.0, late_max_abs_s = 0.0;
  double max_abs_psi = 0.0, peak_command_A = 0.0;
  std::vector<double> psi_at_half;  // psi_hat at duration / 2
};

RunStats runStats(const Scenario& sc, double late_from_s) {
  Simulation sim(sc);
  RunStats r;
  double sum_sq = 0.0;
  long long n = 0;
  const double half_s = sc.run.duration_s / 2;
  while (sim.advance()) {
    const Sample& x = sim.sample();
    for (std::size_t i = 0; i < sim.regressorSize(); ++i)
      r.max_abs_psi = std::max(r.max_abs_psi, std::abs(x.psi[i]));
    r.peak_command_A = std::max(r.peak_command_A, std::abs(x.current_cmd_A));
    if (r.psi_at_half.empty() && x.t_s >= half_s)
      r.psi_at_half.assign(x.psi.begin(), x.psi.begin() + sim.regressorSize());
    if (x.t_s < late_from_s) continue;
    sum_sq += x.error_rad * x.error_rad;
    ++n;
    r.late_max_error_rad = std::max(r.late_max_error_rad, std::abs(x.error_rad));
    r.late_max_abs_s = std::max(r.late_max_abs_s, std::abs(x.surface_rad_s));
  }
  if (sim.fault()) throw std::runtime_error("paper claims: " + sim.fault()->message());
  r.metrics = sim.metrics();
  r.late_rms_error_rad = n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
  return r;
}

std::string reachText(const RunMetrics& m) {
  return m.reaching_time_s ? "reached at " + num(*m.reaching_time_s) + " s" : "not reached";
}

ClaimCheck makeClaim(std::string id, std::string claim, std::string source) {
  ClaimCheck c;
  c.id = std::move(id);
  c.claim = std::move(claim);
  c.source = std::move(source);
  return c;
}

}  // namespace

std::string verdictWords(ClaimVerdict v) {
  switch (v) {
    case ClaimVerdict::Holds:
      return kHoldsWords;
    case ClaimVerdict::DoesNotHold:
      return kDoesNotHoldWords;
    case ClaimVerdict::HoldsOnlyWhen:
      return "holds only when";
  }
  return "";
}

std::string ClaimCheck::verdictText() const {
  return verdict == ClaimVerdict::HoldsOnlyWhen ? verdictWords(verdict) + " " + condition
                                                : verdictWords(verdict);
}

// ---------------------------------------------------------------------------------------------
// The table of claims: one function per claim, each judging on the runs made once beforehand.
namespace {

/// The paper's scenario and its variants, each run once, shared by the claim functions.
struct ClaimRuns {
  const Profile* reference_adult = nullptr;
  const std::vector<NamedProfile>* other_patients = nullptr;
  Scenario paper;
  double M = 0.0;       // the profile's J/km, A s^2/rad
  double late_s = 0.0;  // the late window starts here (half the run)
  std::string Mtext, exact_flags;
  RunStats base, itsmc, ismc, sign, sign_itsmc, sat, sat_itsmc, matched, matched_itsmc, exact;
  RunStats long_pseudo, long_sign, long_extended;  // 200 s, late window 190-200 s
  RunStats sta, sta_sinusoid_gains;                // super-twisting (beyond the paper)
};

/// The gains of STA that just track the paper's sinusoid (docs/model.md §2.1): k2 = 3 A/s no
/// longer does (late RMS error 5°).
constexpr double kStaSinusoidK1 = 0.5;  // A/(rad/s)^0.5
constexpr double kStaSinusoidK2 = 4.0;  // A/s

ClaimRuns runClaimScenarios(const Profile& reference_adult,
                            const std::vector<NamedProfile>& other_patients) {
  ClaimRuns r;
  r.reference_adult = &reference_adult;
  r.other_patients = &other_patients;
  r.paper.profile = reference_adult;
  const Scenario& paper = r.paper;
  const double M = r.M = derivePlant(reference_adult).normalised_inertia;
  const double late_s = r.late_s = paper.run.duration_s / 2;
  auto variant = [&](auto&& change) {
    Scenario sc = paper;
    change(sc);
    return sc;
  };
  r.base = runStats(paper, late_s);
  r.itsmc =
      runStats(variant([](Scenario& s) { s.controller.type = ControllerType::Itsmc; }), late_s);
  r.ismc = runStats(variant([](Scenario& s) { s.controller.type = ControllerType::Ismc; }), late_s);
  r.sign = runStats(variant([](Scenario& s) { s.controller.switching = SwitchingFunction::Sign; }),
                    late_s);
  r.sign_itsmc = runStats(variant([](Scenario& s) {
                            s.controller.switching = SwitchingFunction::Sign;
                            s.controller.type = ControllerType::Itsmc;
                          }),
                          late_s);
  r.sat = runStats(variant([](Scenario& s) { s.controller.switching = SwitchingFunction::Sat; }),
                   late_s);
  r.sat_itsmc = runStats(variant([](Scenario& s) {
                           s.controller.switching = SwitchingFunction::Sat;
                           s.controller.type = ControllerType::Itsmc;
                         }),
                         late_s);
  r.matched = runStats(variant([&](Scenario& s) { s.controller.Mbar = M; }), late_s);
  r.matched_itsmc = runStats(variant([&](Scenario& s) {
                               s.controller.Mbar = M;
                               s.controller.type = ControllerType::Itsmc;
                             }),
                             late_s);
  r.exact = runStats(variant([&](Scenario& s) {
                       s.controller.Mbar = M;
                       s.controller.psi0 = InitialEstimate::Nominal;
                       s.controller.gamma = 0.0;
                     }),
                     late_s);
  r.long_pseudo = runStats(variant([](Scenario& s) { s.run.duration_s = 200.0; }), 190.0);
  r.long_sign = runStats(variant([](Scenario& s) {
                           s.run.duration_s = 200.0;
                           s.controller.switching = SwitchingFunction::Sign;
                         }),
                         190.0);
  r.long_extended = runStats(variant([](Scenario& s) {
                               s.run.duration_s = 200.0;
                               s.controller.regressor = RegressorKind::Extended;
                             }),
                             190.0);
  r.sta = runStats(variant([](Scenario& s) { s.controller.type = ControllerType::Sta; }), late_s);
  r.sta_sinusoid_gains = runStats(variant([](Scenario& s) {
                                    s.controller.type = ControllerType::Sta;
                                    s.controller.sta_k1 = kStaSinusoidK1;
                                    s.controller.sta_k2 = kStaSinusoidK2;
                                  }),
                                  late_s);
  r.Mtext = num(M, 4);
  r.exact_flags = "--set Mbar=" + r.Mtext + " --psi0 nominal --set gamma=0";  // the exact model
  return r;
}

/// Fills c.measured, c.verdict, c.condition and c.command; false leaves the claim out.
using ClaimFunction = bool (*)(const ClaimRuns& runs, ClaimCheck& c);

const char* const kExactModel = "the model is exact (M̄ = M and ψ̂ = ψ with adaptation off)";

// 1. Finite-time reaching within Eq. 37's Ts.
bool finiteTimeReaching(const ClaimRuns& r, ClaimCheck& c) {
  const RunStats &base = r.base, &exact = r.exact, &matched = r.matched;
  const bool paper_ok = base.metrics.reaching_time_s && base.metrics.ts_bound_s &&
                        *base.metrics.reaching_time_s <= *base.metrics.ts_bound_s;
  const bool exact_ok = exact.metrics.reaching_time_s && exact.metrics.ts_bound_s &&
                        *exact.metrics.reaching_time_s <= *exact.metrics.ts_bound_s;
  c.measured = "paper scenario (M̄ = 5, M = J/km = " + r.Mtext + "): " + reachText(base.metrics) +
               ", |s| up to " + num(base.late_max_abs_s) + " rad/s after 10 s, Ts = " +
               (base.metrics.ts_bound_s ? num(*base.metrics.ts_bound_s) : std::string("n/a")) +
               " s; M̄ = M with adaptation: " + reachText(matched.metrics) + " (|s| up to " +
               num(matched.late_max_abs_s) +
               " rad/s); exact model (M̄ = M, ψ̂ = ψ, Γ = 0): " + reachText(exact.metrics);
  c.verdict = paper_ok   ? ClaimVerdict::Holds
              : exact_ok ? ClaimVerdict::HoldsOnlyWhen
                         : ClaimVerdict::DoesNotHold;
  c.condition = kExactModel;
  c.command = "kjosim-cli run; kjosim-cli run " + r.exact_flags;
  return true;
}

// 2. Tracking error to zero.
bool trackingErrorToZero(const ClaimRuns& r, ClaimCheck& c) {
  // "Zero": max |e| below 0.02°, twice what the 1 ms sampling leaves with an exact model.
  const double zero_rad = 0.02 / kDeg;
  const RunStats &base = r.base, &exact = r.exact, &matched = r.matched;
  c.measured = "RMS / max |e| over t ≥ 10 s: paper scenario " + deg(base.late_rms_error_rad) +
               " / " + deg(base.late_max_error_rad) + "; M̄ = M " + deg(matched.late_rms_error_rad) +
               " / " + deg(matched.late_max_error_rad) + "; exact model " +
               deg(exact.late_rms_error_rad) + " / " + deg(exact.late_max_error_rad) +
               " (zero taken as max |e| < 0.02°)";
  c.verdict = base.late_max_error_rad < zero_rad    ? ClaimVerdict::Holds
              : exact.late_max_error_rad < zero_rad ? ClaimVerdict::HoldsOnlyWhen
                                                    : ClaimVerdict::DoesNotHold;
  c.condition = kExactModel;
  c.command = "kjosim-cli run --out run.csv; kjosim-cli run " + r.exact_flags + " --out run.csv";
  return true;
}

// 3. M̄ arbitrary.
bool arbitraryMbar(const ClaimRuns& r, ClaimCheck& c) {
  c.measured = "RMS |e| over t ≥ 10 s: M̄ = 5 " + deg(r.base.late_rms_error_rad) + ", M̄ = M " +
               deg(r.matched.late_rms_error_rad) +
               ": the paper's regressor has no (M − M̄) θ̈ column; the extended regressor "
               "(beyond the paper) brings M̄ = 5 to " +
               deg(r.long_extended.late_rms_error_rad) + " after 190–200 s";
  c.verdict = r.base.late_rms_error_rad < 2 * r.matched.late_rms_error_rad
                  ? ClaimVerdict::Holds
                  : ClaimVerdict::DoesNotHold;
  c.command =
      "kjosim-cli run --out run.csv; kjosim-cli run --set Mbar=" + r.Mtext + " --out run.csv";
  return true;
}

constexpr double kPsiScale = 1.5;  // largest |ψᵢ| of the true parameters (τg/km), A
const char* const kLongRunCommand = "kjosim-cli run --duration 200 --out run.csv";

// 4. Bounded estimates.
bool boundedEstimates(const ClaimRuns& r, ClaimCheck& c) {
  c.measured = "max |ψ̂ᵢ| " + num(r.base.max_abs_psi) + " over 20 s, " +
               num(r.long_pseudo.max_abs_psi) + " over 200 s (true ψ = [0.10, −1.50, 0.063, 0])";
  c.verdict =
      r.long_pseudo.max_abs_psi < 10 * kPsiScale ? ClaimVerdict::Holds : ClaimVerdict::DoesNotHold;
  c.command = kLongRunCommand;
  return true;
}

// 5. Estimates converging to limited values.
bool estimatesConverge(const ClaimRuns& r, ClaimCheck& c) {
  const RunStats& long_pseudo = r.long_pseudo;
  double moved = 0.0;
  for (std::size_t i = 0; i < long_pseudo.psi_at_half.size(); ++i)
    moved = std::max(moved, std::abs(long_pseudo.metrics.final_psi[static_cast<Eigen::Index>(i)] -
                                     long_pseudo.psi_at_half[i]));
  c.measured = "over 200 s ψ̂ still moves: max |ψ̂ᵢ(200 s) − ψ̂ᵢ(100 s)| = " + num(moved) +
               "; ψ̂₂ = " + num(long_pseudo.psi_at_half[1]) + " at 100 s, " +
               num(long_pseudo.metrics.final_psi[1]) + " at 200 s (true −1.50)";
  c.verdict = moved < 0.01 * kPsiScale ? ClaimVerdict::Holds : ClaimVerdict::DoesNotHold;
  c.command = kLongRunCommand;
  return true;
}

double chattering(const RunStats& r) {
  return r.metrics.chattering_index_A_per_s;
}

// 6. Fractional surface chatters less (plant).
bool fractionalChattering(const ClaimRuns& r, ClaimCheck& c) {
  const bool paper_ok = clearlyLower(chattering(r.base), chattering(r.itsmc));
  const bool matched_ok = clearlyLower(chattering(r.matched), chattering(r.matched_itsmc));
  const bool sign_ok = clearlyLower(chattering(r.sign), chattering(r.sign_itsmc));
  const bool sat_ok = clearlyLower(chattering(r.sat), chattering(r.sat_itsmc));
  c.measured = "chattering index FFOASMC vs ITSMC: " + num(chattering(r.base)) + " vs " +
               num(chattering(r.itsmc)) + " A/s (pseudo-sign); " + num(chattering(r.sign)) +
               " vs " + num(chattering(r.sign_itsmc)) + " A/s (sign); " + num(chattering(r.sat)) +
               " vs " + num(chattering(r.sat_itsmc)) + " A/s (sat, φ = 0.01); M̄ = M " +
               num(chattering(r.matched)) + " vs " + num(chattering(r.matched_itsmc)) +
               " A/s (pseudo-sign)";
  c.verdict = paper_ok && matched_ok && sign_ok && sat_ok ? ClaimVerdict::Holds
              : paper_ok && sign_ok                       ? ClaimVerdict::HoldsOnlyWhen
                                                          : ClaimVerdict::DoesNotHold;
  c.condition =
      "the switching term is sign(s) or the paper's pseudo-sign: with a sat boundary "
      "layer ITSMC chatters less";
  c.command = "kjosim-cli run [--switching sign|sat]; the same with --controller itsmc";
  return true;
}

// 7. Remark 3 / Fig. 3: narrower chattering layer on the sliding surface.
bool slidingModeLayer(const ClaimRuns&, ClaimCheck& c) {
  const FigureParams fp;
  const SlidingModeErrorDynamics f3 = slidingModeErrorDynamics(
      fp.fig3_k, fp.fig3_alpha, fp.fig3_beta, fp.fig3_e0_rad, fp.fig3_step_s, fp.fig3_duration_s);
  const double from = fp.fig3_layer_from_s;
  const double layer_int = chatteringLayer(f3.t_s, f3.integer_rad, from);
  const double layer_frac = chatteringLayer(f3.t_s, f3.fractional_rad, from);
  c.measured = "from e(0) = π/4 at h = 1 ms, over " + num(from) + "–" + num(fp.fig3_duration_s) +
               " s: max |e| integer " + num(layer_int) + " rad, fractional " + num(layer_frac) +
               " rad; peak-to-peak " + num(peakToPeak(f3.t_s, f3.integer_rad, from)) + " vs " +
               num(peakToPeak(f3.t_s, f3.fractional_rad, from)) +
               " rad (the fractional band is offset and still drifting in); both scale with h";
  // "Narrower" needs a visible margin: 10 %.
  c.verdict = layer_frac < 0.9 * layer_int ? ClaimVerdict::Holds : ClaimVerdict::DoesNotHold;
  c.command = "kjosim-cli paper --out paper  (fig3_sliding_mode_error.csv)";
  return true;
}

// 8. Remark 4 / Fig. 4: decay t^-alpha vs e^-kt.
bool fractionalDecay(const ClaimRuns&, ClaimCheck& c) {
  const FigureParams fp;
  const Decay2D f4 = decay2D(fp.fig4_order, fp.fig4_k1, fp.fig4_k2, fp.fig4_start_a,
                             fp.fig4_start_b, fp.fig4_step_s, fp.fig4_duration_s);
  const double slope = logLogSlope(f4.t_s, f4.fractional[0][0], 5.0, fp.fig4_duration_s);
  const double frac_end = f4.fractional[0][0].back(), int_end = f4.integer[0][0].back();
  c.measured = "D^0.7 e = −e: slope of ln|e| vs ln t over 5–20 s " + num(slope) +
               " (t^(−α): −0.7); at 20 s e is " + num(frac_end) + " of its start, against " +
               num(int_end) +
               " for e' = −e: the fractional error is the slower one, and the "
               "figure does not measure a chattering layer";
  c.verdict = std::abs(slope + fp.fig4_order) < 0.1 ? ClaimVerdict::HoldsOnlyWhen
                                                    : ClaimVerdict::DoesNotHold;
  c.condition =
      "read as the decay law alone (the fractional error decays slower, which does "
      "not by itself narrow a chattering layer)";
  c.command = "kjosim-cli paper --out paper  (fig4_decay_2d.csv)";
  return true;
}

// 9. Pseudo-sign vs sign.
bool pseudoSignChattering(const ClaimRuns& r, ClaimCheck& c) {
  const bool short_ok = clearlyLower(2 * chattering(r.base), chattering(r.sign));
  const bool long_ok = clearlyLower(2 * chattering(r.long_pseudo), chattering(r.long_sign));
  c.measured = "chattering index pseudo-sign vs sign: " + num(chattering(r.base)) + " vs " +
               num(chattering(r.sign)) + " A/s over 20 s; " + num(chattering(r.long_pseudo)) +
               " vs " + num(chattering(r.long_sign)) + " A/s over 200 s (χ(200 s) = 2.5e-5)";
  c.verdict = short_ok && long_ok ? ClaimVerdict::Holds
              : short_ok          ? ClaimVerdict::HoldsOnlyWhen
                                  : ClaimVerdict::DoesNotHold;
  c.condition = "the session is short (χ(t) = 1/(1 + t²) → 0 turns it into sign(s))";
  c.command = "kjosim-cli run; kjosim-cli run --switching sign; add --duration 200";
  return true;
}

// 10. Better than ITSMC and ISMC.
bool betterThanInteger(const ClaimRuns& r, ClaimCheck& c) {
  const RunMetrics &base = r.base.metrics, &itsmc = r.itsmc.metrics, &ismc = r.ismc.metrics;
  const bool rms_vs_itsmc = clearlyLower(base.rms_error_rad, itsmc.rms_error_rad);
  const bool rms_vs_ismc = clearlyLower(base.rms_error_rad, ismc.rms_error_rad);
  const bool chat_vs_itsmc = clearlyLower(chattering(r.base), chattering(r.itsmc));
  const bool chat_vs_ismc = clearlyLower(chattering(r.base), chattering(r.ismc));
  c.measured = "RMS error FFOASMC / ITSMC / ISMC: " + num(base.rms_error_rad, 5) + " / " +
               num(itsmc.rms_error_rad, 5) + " / " + num(ismc.rms_error_rad, 5) +
               " rad; chattering index " + num(chattering(r.base)) + " / " +
               num(chattering(r.itsmc)) + " / " + num(chattering(r.ismc)) + " A/s";
  const bool all = rms_vs_itsmc && rms_vs_ismc && chat_vs_itsmc && chat_vs_ismc;
  const bool some = rms_vs_ismc && chat_vs_ismc && chat_vs_itsmc;
  c.verdict = all    ? ClaimVerdict::Holds
              : some ? ClaimVerdict::HoldsOnlyWhen
                     : ClaimVerdict::DoesNotHold;
  c.condition = std::string("compared with ISMC, or on chattering alone: “") +
                kFractionalTrackingClaim +
                "” does not hold (RMS error equal within 1 %, ITSMC's slightly lower)";
  c.command = "kjosim-cli run; kjosim-cli run --controller itsmc; kjosim-cli run --controller ismc";
  return true;
}

// Beyond the paper: the standard chattering-free alternative, super-twisting.
bool lessThanSuperTwisting(const ClaimRuns& r, ClaimCheck& c) {
  const bool vs_default = clearlyLower(chattering(r.base), chattering(r.sta));
  const bool vs_sinusoid = clearlyLower(chattering(r.base), chattering(r.sta_sinusoid_gains));
  c.measured = "chattering index FFOASMC vs STA: " + num(chattering(r.base)) + " vs " +
               num(chattering(r.sta)) +
               " A/s (STA's defaults k1 = 1, k2 = 20, sized for the "
               "seated extension too), " +
               num(chattering(r.sta_sinusoid_gains)) + " A/s (k1 = " + num(kStaSinusoidK1) +
               ", k2 = " + num(kStaSinusoidK2) +
               ", just enough for this sinusoid); RMS |e| over t ≥ 10 s: FFOASMC " +
               deg(r.base.late_rms_error_rad) + ", STA " + deg(r.sta.late_rms_error_rad) + " / " +
               deg(r.sta_sinusoid_gains.late_rms_error_rad) + "; STA's peak command " +
               num(r.sta.peak_command_A) + " A, saturated for " +
               num(r.sta.metrics.saturation_time_s) + " s";
  c.verdict = vs_default && vs_sinusoid ? ClaimVerdict::Holds
              : vs_default              ? ClaimVerdict::HoldsOnlyWhen
                                        : ClaimVerdict::DoesNotHold;
  c.condition =
      "STA's gains are sized for more than this sinusoid (its defaults): with k2 just above "
      "what the sinusoid needs STA chatters less; STA tracks far better with both";
  c.command =
      "kjosim-cli run; kjosim-cli run --controller sta; kjosim-cli run --controller sta "
      "--set sta_k1=" +
      num(kStaSinusoidK1) + " sta_k2=" + num(kStaSinusoidK2);
  return true;
}

// 11. Bounded input current.
bool boundedCurrent(const ClaimRuns& r, ClaimCheck& c) {
  const RunStats& base = r.base;
  const double i_max = r.reference_adult->drive.i_max_A;
  c.measured = "peak commanded f " + num(base.peak_command_A) + " A at start-up, applied " +
               num(base.metrics.peak_current_A) + " A = i_max, saturated for " +
               num(base.metrics.saturation_time_s) + " s";
  c.verdict = base.peak_command_A <= i_max ? ClaimVerdict::Holds : ClaimVerdict::HoldsOnlyWhen;
  c.condition = "the drive clips the command at ±i_max";
  c.command = "kjosim-cli run --out run.csv";
  return true;
}

// 12. Stability under unknown parameters and disturbances (the other bundled patients).
bool robustToPatients(const ClaimRuns& r, ClaimCheck& c) {
  const std::vector<NamedProfile>& other_patients = *r.other_patients;
  if (other_patients.empty()) return false;
  double worst_rad = r.base.late_max_error_rad;
  std::string worst = "reference-adult";
  std::string faults;
  for (const auto& [name, profile] : other_patients) {
    Scenario sc = r.paper;
    sc.profile = profile;
    try {
      const RunStats run = runStats(sc, r.late_s);
      if (run.late_max_error_rad > worst_rad) {
        worst_rad = run.late_max_error_rad;
        worst = name;
      }
    } catch (const std::exception& e) {
      faults += (faults.empty() ? "" : "; ") + name + ": " + e.what();
    }
  }
  c.measured = "the paper's controller and exercise on " +
               std::to_string(other_patients.size() + 1) +
               " bundled patients (other plants, spasticity, spasms): " +
               (faults.empty() ? "no run faults" : "faults: " + faults) +
               "; max |e| over t ≥ 10 s at most " + deg(worst_rad) + " (" + worst +
               "); the error stays bounded but does not converge (rows 1–2)";
  // Bounded: no fault, and no patient's late error beyond twice the reference patient's.
  c.verdict = faults.empty() && worst_rad < 2 * r.base.late_max_error_rad
                  ? ClaimVerdict::HoldsOnlyWhen
                  : ClaimVerdict::DoesNotHold;
  c.condition =
      "stable is read as bounded (no fault, every patient's error within twice the "
      "reference patient's), not as finite-time convergence";
  c.command = "kjosim-cli run --profile spasm-episodes (and each name of kjosim-cli profiles)";
  return true;
}

/// One row: the claim, where the paper makes it, and the function that judges it.
struct ClaimRow {
  const char* id;
  const char* claim;
  const char* source;
  ClaimFunction judge;
};

/// Every claim, in the order of docs/paper-claims.md.
const std::vector<ClaimRow>& claimTable() {
  static const std::vector<ClaimRow> rows = {
      {"finite_time_reaching",
       "The sliding surface s reaches zero in finite time, within the Ts of Eq. 37",
       "Theorem 1, Eq. 37, Fig. 6a", finiteTimeReaching},
      {"tracking_error_to_zero", "The tracking error converges to zero in finite time (Tθ̃ + Ts)",
       "Theorem 1, Lemma 2, Figs. 5 and 6b", trackingErrorToZero},
      {"arbitrary_Mbar", "M̄ may be any positive constant (the result does not depend on it)",
       "§4.1, Theorem 1", arbitraryMbar},
      {"bounded_estimates", "The adaptive estimates ψ̂ stay bounded", "Theorem 1, Fig. 8",
       boundedEstimates},
      {"estimates_converge", "The adaptive estimates ψ̂ converge to limited values", "§5, Fig. 8",
       estimatesConverge},
      {"fractional_chattering", kFractionalChatteringClaim, "§1, Remarks 2–4, §6",
       fractionalChattering},
      {"sliding_mode_layer",
       "On the sliding surface the fractional error dynamics chatter in a narrower "
       "layer than the integer-order ones (k = 0.7, α = 0.01, β = 0.99)",
       "Remark 3, Fig. 3", slidingModeLayer},
      {"fractional_decay",
       "A fractional-order error decays like t^(−α), an integer-order one like "
       "e^(−kt) (so the fractional chattering layer is smaller)",
       "Remark 4, Fig. 4", fractionalDecay},
      {"pseudo_sign_chattering", kPseudoSignClaim, "Remark 1, Figs. 6 and 7, §6",
       pseudoSignChattering},
      {"better_than_integer", "FFOASMC performs better than the integer-order ITSMC and ISMC",
       "Abstract, §1, §5", betterThanInteger},
      {"less_than_super_twisting",
       "FFOASMC chatters less than the super-twisting algorithm (STA), the standard "
       "chattering-free second-order sliding mode",
       "§1, §6 (chattering); STA is not in the paper: our baseline", lessThanSuperTwisting},
      {"bounded_current", "The motor current stays bounded", "Fig. 9", boundedCurrent},
      {"robust_to_patients",
       "The closed loop stays stable with unknown parameters and "
       "disturbances (other patients, human knee torque)",
       "Abstract, §3, §6", robustToPatients},
  };
  return rows;
}

}  // namespace

std::vector<ClaimCheck> checkPaperClaims(const Profile& reference_adult,
                                         const std::vector<NamedProfile>& other_patients) {
  const ClaimRuns runs = runClaimScenarios(reference_adult, other_patients);
  std::vector<ClaimCheck> out;
  for (const ClaimRow& row : claimTable()) {
    ClaimCheck c = makeClaim(row.id, row.claim, row.source);
    if (row.judge(runs, c)) out.push_back(std::move(c));
  }
  return out;
}

std::string claimsMarkdown(const std::vector<ClaimCheck>& claims) {
  std::string md =
      "| claim of the paper | where | what the simulator measures | verdict | command |\n"
      "|---|---|---|---|---|\n";
  // A '|' inside a cell (as in |s|) must be escaped in a Markdown table.
  const auto cell = [](std::string text) {
    for (std::size_t i = 0; (i = text.find('|', i)) != std::string::npos; i += 2)
      text.insert(i, "\\");
    return text;
  };
  for (const ClaimCheck& c : claims) {
    md += "| " + cell(c.claim) + " | " + cell(c.source) + " | " + cell(c.measured) + " | **" +
          cell(c.verdictText()) + "** | `" + cell(c.command) + "` |\n";
  }
  return md;
}

}  // namespace kjosim::paper
