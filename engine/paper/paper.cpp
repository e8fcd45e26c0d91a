#include "engine/paper/paper.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/control/fractional.h"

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

/// a is better than b (smaller) by more than kEqualWithin.
bool lower(double a, double b) {
  return a < b * (1.0 - kEqualWithin);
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
      return "holds";
    case ClaimVerdict::DoesNotHold:
      return "does not hold";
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
std::string judgeFractionalVsInteger(const RunMetrics& f, const RunMetrics& i) {
  const bool less_chatter = lower(f.chattering_index_A_per_s, i.chattering_index_A_per_s);
  const bool better_rms = lower(f.rms_error_rad, i.rms_error_rad);
  const bool equal_rms = !better_rms && !lower(i.rms_error_rad, f.rms_error_rad);
  std::string out = std::string(kFractionalChatteringClaim) + ": " +
                    verdictWords(less_chatter ? ClaimVerdict::Holds : ClaimVerdict::DoesNotHold) +
                    " on these runs (chattering index " + num(f.chattering_index_A_per_s) + " vs " +
                    num(i.chattering_index_A_per_s) + " A/s). ";
  out += std::string(kFractionalTrackingClaim) + ": " +
         verdictWords(better_rms ? ClaimVerdict::Holds : ClaimVerdict::DoesNotHold) +
         " on these runs (RMS error " + num(f.rms_error_rad, 5) + " vs " + num(i.rms_error_rad, 5) +
         " rad, " + deg(f.rms_error_rad, 4) + " vs " + deg(i.rms_error_rad, 4) +
         (equal_rms    ? ", equal within 1 %)."
          : better_rms ? ")."
                       : ", ITSMC lower).");
  return out;
}

std::string judgePseudoSignVsSign(const RunMetrics& p, const RunMetrics& s) {
  const bool less = lower(p.chattering_index_A_per_s, s.chattering_index_A_per_s);
  return std::string(kPseudoSignClaim) + ": " +
         verdictWords(less ? ClaimVerdict::Holds : ClaimVerdict::DoesNotHold) +
         " on these runs (chattering index " + num(p.chattering_index_A_per_s) + " vs " +
         num(s.chattering_index_A_per_s) +
         " A/s). It holds only when the session is short: χ(t) = 1/(1 + tⁿ) → 0 turns the "
         "pseudo-sign into sign(s).";
}

// ---------------------------------------------------------------------------------------------
SlidingModeErrorDynamics slidingModeErrorDynamics(double k, double alpha, double beta, double e0,
                                                  double h, double duration_s) {
  SlidingModeErrorDynamics out;
  ReferenceFractionalMemory memory(beta, h);
  const auto sig = [alpha](double e) { return std::copysign(std::pow(std::abs(e), alpha), e); };
  const long long steps = std::llround(duration_s / h);
  double e_int = e0, e_frac = e0;
  for (long long n = 0; n <= steps; ++n) {
    out.t_s.push_back(static_cast<double>(n) * h);
    out.integer_rad.push_back(e_int);
    out.fractional_rad.push_back(e_frac);
    memory.push(sig(e_frac));
    e_frac -= h * k * memory.integral();  // e' = -k I^(1-beta)[sig(e)^alpha]
    e_int -= h * k * sig(e_int);          // e' = -k sig(e)^alpha
  }
  return out;
}

double peakToPeak(const std::vector<double>& t, const std::vector<double>& e, double from) {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from) continue;
    lo = any ? std::min(lo, e[i]) : e[i];
    hi = any ? std::max(hi, e[i]) : e[i];
    any = true;
  }
  return hi - lo;
}

double chatteringLayer(const std::vector<double>& t, const std::vector<double>& e, double from) {
  double m = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from) m = std::max(m, std::abs(e[i]));
  return m;
}

Decay2D decay2D(double order, double k1, double k2, const double a[2], const double b[2], double h,
                double duration_s) {
  Decay2D out;
  const double k[2] = {k1, k2};
  const double* start[2] = {a, b};
  SoeSettings soe;
  soe.horizon_s = duration_s + 2 * h;
  std::vector<std::unique_ptr<FractionalMemory>> mem;
  for (int j = 0; j < 4; ++j)
    mem.push_back(makeFractionalMemory(FractionalMethod::Fast, order, h, soe));
  const long long steps = std::llround(duration_s / h);
  for (long long n = 0; n <= steps; ++n) {
    const double t = static_cast<double>(n) * h;
    out.t_s.push_back(t);
    for (int s = 0; s < 2; ++s) {
      for (int c = 0; c < 2; ++c) {
        out.integer[s][c].push_back(start[s][c] * std::exp(-k[c] * t));
        FractionalMemory& m = *mem[static_cast<std::size_t>(2 * s + c)];
        double e = start[s][c];
        if (n > 0) {
          // D^order e(t_n) = local e_n + rest = -k e_n  (implicit L1 step)
          const AffineDerivative d = m.nextDerivative();
          e = -d.rest / (d.local + k[c]);
        }
        m.push(e);
        out.fractional[s][c].push_back(e);
      }
    }
  }
  return out;
}

double logLogSlope(const std::vector<double>& t, const std::vector<double>& e, double from,
                   double to) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  double n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from || t[i] > to || e[i] <= 0.0) continue;
    const double x = std::log(t[i]), y = std::log(e[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    n += 1;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// ---------------------------------------------------------------------------------------------
std::vector<ClaimCheck> checkPaperClaims(const Profile& reference_adult,
                                         const std::vector<NamedProfile>& other_patients) {
  Scenario paper;
  paper.profile = reference_adult;
  const double M = derivePlant(reference_adult).normalised_inertia;
  const double late_s = paper.run.duration_s / 2;
  auto variant = [&](auto&& change) {
    Scenario sc = paper;
    change(sc);
    return sc;
  };
  const RunStats base = runStats(paper, late_s);
  const RunStats itsmc =
      runStats(variant([](Scenario& s) { s.controller.type = ControllerType::Itsmc; }), late_s);
  const RunStats ismc =
      runStats(variant([](Scenario& s) { s.controller.type = ControllerType::Ismc; }), late_s);
  const RunStats sign = runStats(
      variant([](Scenario& s) { s.controller.switching = SwitchingFunction::Sign; }), late_s);
  const RunStats sign_itsmc = runStats(variant([](Scenario& s) {
                                         s.controller.switching = SwitchingFunction::Sign;
                                         s.controller.type = ControllerType::Itsmc;
                                       }),
                                       late_s);
  const RunStats sat = runStats(
      variant([](Scenario& s) { s.controller.switching = SwitchingFunction::Sat; }), late_s);
  const RunStats sat_itsmc = runStats(variant([](Scenario& s) {
                                        s.controller.switching = SwitchingFunction::Sat;
                                        s.controller.type = ControllerType::Itsmc;
                                      }),
                                      late_s);
  const RunStats matched = runStats(variant([&](Scenario& s) { s.controller.Mbar = M; }), late_s);
  const RunStats matched_itsmc = runStats(variant([&](Scenario& s) {
                                            s.controller.Mbar = M;
                                            s.controller.type = ControllerType::Itsmc;
                                          }),
                                          late_s);
  const RunStats exact = runStats(variant([&](Scenario& s) {
                                    s.controller.Mbar = M;
                                    s.controller.psi0 = InitialEstimate::Nominal;
                                    s.controller.gamma = 0.0;
                                  }),
                                  late_s);
  const RunStats long_pseudo =
      runStats(variant([](Scenario& s) { s.run.duration_s = 200.0; }), 190.0);
  const RunStats long_sign = runStats(variant([](Scenario& s) {
                                        s.run.duration_s = 200.0;
                                        s.controller.switching = SwitchingFunction::Sign;
                                      }),
                                      190.0);
  const RunStats long_extended = runStats(variant([](Scenario& s) {
                                            s.run.duration_s = 200.0;
                                            s.controller.regressor = RegressorKind::Extended;
                                          }),
                                          190.0);
  const std::string Mtext = num(M, 4);
  const std::string exact_flags =
      "--set Mbar=" + Mtext + " --psi0 nominal --set gamma=0";  // the model known exactly
  std::vector<ClaimCheck> out;

  // 1. Finite-time reaching within Eq. 37's Ts.
  {
    ClaimCheck c =
        makeClaim("finite_time_reaching",
                  "The sliding surface s reaches zero in finite time, within the Ts of Eq. 37",
                  "Theorem 1, Eq. 37, Fig. 6a");
    const bool paper_ok = base.metrics.reaching_time_s && base.metrics.ts_bound_s &&
                          *base.metrics.reaching_time_s <= *base.metrics.ts_bound_s;
    const bool exact_ok = exact.metrics.reaching_time_s && exact.metrics.ts_bound_s &&
                          *exact.metrics.reaching_time_s <= *exact.metrics.ts_bound_s;
    c.measured = "paper scenario (M̄ = 5, M = J/km = " + Mtext + "): " + reachText(base.metrics) +
                 ", |s| up to " + num(base.late_max_abs_s) + " rad/s after 10 s, Ts = " +
                 (base.metrics.ts_bound_s ? num(*base.metrics.ts_bound_s) : std::string("n/a")) +
                 " s; M̄ = M with adaptation: " + reachText(matched.metrics) + " (|s| up to " +
                 num(matched.late_max_abs_s) +
                 " rad/s); exact model (M̄ = M, ψ̂ = ψ, Γ = 0): " + reachText(exact.metrics);
    c.verdict = paper_ok   ? ClaimVerdict::Holds
                : exact_ok ? ClaimVerdict::HoldsOnlyWhen
                           : ClaimVerdict::DoesNotHold;
    c.condition = "the model is exact (M̄ = M and ψ̂ = ψ with adaptation off)";
    c.command = "kjosim-cli run; kjosim-cli run " + exact_flags;
    out.push_back(c);
  }
  // 2. Tracking error to zero.
  // "Zero": max |e| below 0.02°, twice what the 1 ms sampling leaves with an exact model.
  const double zero_rad = 0.02 / kDeg;
  {
    ClaimCheck c = makeClaim("tracking_error_to_zero",
                             "The tracking error converges to zero in finite time (Tθ̃ + Ts)",
                             "Theorem 1, Lemma 2, Figs. 5 and 6b");
    c.measured = "RMS / max |e| over t ≥ 10 s: paper scenario " + deg(base.late_rms_error_rad) +
                 " / " + deg(base.late_max_error_rad) + "; M̄ = M " +
                 deg(matched.late_rms_error_rad) + " / " + deg(matched.late_max_error_rad) +
                 "; exact model " + deg(exact.late_rms_error_rad) + " / " +
                 deg(exact.late_max_error_rad) + " (zero taken as max |e| < 0.02°)";
    c.verdict = base.late_max_error_rad < zero_rad    ? ClaimVerdict::Holds
                : exact.late_max_error_rad < zero_rad ? ClaimVerdict::HoldsOnlyWhen
                                                      : ClaimVerdict::DoesNotHold;
    c.condition = "the model is exact (M̄ = M and ψ̂ = ψ with adaptation off)";
    c.command = "kjosim-cli run --out run.csv; kjosim-cli run " + exact_flags + " --out run.csv";
    out.push_back(c);
  }
  // 3. M̄ arbitrary.
  {
    ClaimCheck c = makeClaim("arbitrary_Mbar",
                             "M̄ may be any positive constant (the result does not depend on it)",
                             "§4.1, Theorem 1");
    c.measured = "RMS |e| over t ≥ 10 s: M̄ = 5 " + deg(base.late_rms_error_rad) + ", M̄ = M " +
                 deg(matched.late_rms_error_rad) +
                 ": the paper's regressor has no (M − M̄) θ̈ column; the extended regressor "
                 "(beyond the paper) brings M̄ = 5 to " +
                 deg(long_extended.late_rms_error_rad) + " after 190–200 s";
    c.verdict = base.late_rms_error_rad < 2 * matched.late_rms_error_rad
                    ? ClaimVerdict::Holds
                    : ClaimVerdict::DoesNotHold;
    c.command =
        "kjosim-cli run --out run.csv; kjosim-cli run --set Mbar=" + Mtext + " --out run.csv";
    out.push_back(c);
  }
  // 4. Bounded estimates; 5. converging to limited values.
  {
    ClaimCheck c = makeClaim("bounded_estimates", "The adaptive estimates ψ̂ stay bounded",
                             "Theorem 1, Fig. 8");
    const double psi_scale = 1.5;  // largest |ψᵢ| of the true parameters (τg/km)
    c.measured = "max |ψ̂ᵢ| " + num(base.max_abs_psi) + " over 20 s, " +
                 num(long_pseudo.max_abs_psi) + " over 200 s (true ψ = [0.10, −1.50, 0.063, 0])";
    c.verdict =
        long_pseudo.max_abs_psi < 10 * psi_scale ? ClaimVerdict::Holds : ClaimVerdict::DoesNotHold;
    c.command = "kjosim-cli run --duration 200 --out run.csv";
    out.push_back(c);

    ClaimCheck d = makeClaim("estimates_converge",
                             "The adaptive estimates ψ̂ converge to limited values", "§5, Fig. 8");
    double moved = 0.0;
    for (std::size_t i = 0; i < long_pseudo.psi_at_half.size(); ++i)
      moved = std::max(moved, std::abs(long_pseudo.metrics.final_psi[static_cast<Eigen::Index>(i)] -
                                       long_pseudo.psi_at_half[i]));
    d.measured = "over 200 s ψ̂ still moves: max |ψ̂ᵢ(200 s) − ψ̂ᵢ(100 s)| = " + num(moved) +
                 "; ψ̂₂ = " + num(long_pseudo.psi_at_half[1]) + " at 100 s, " +
                 num(long_pseudo.metrics.final_psi[1]) + " at 200 s (true −1.50)";
    d.verdict = moved < 0.01 * psi_scale ? ClaimVerdict::Holds : ClaimVerdict::DoesNotHold;
    d.command = c.command;
    out.push_back(d);
  }
  // 6. Fractional surface chatters less (plant).
  {
    ClaimCheck c =
        makeClaim("fractional_chattering", kFractionalChatteringClaim, "§1, Remarks 2–4, §6");
    const bool paper_ok =
        lower(base.metrics.chattering_index_A_per_s, itsmc.metrics.chattering_index_A_per_s);
    const bool matched_ok = lower(matched.metrics.chattering_index_A_per_s,
                                  matched_itsmc.metrics.chattering_index_A_per_s);
    const bool sign_ok =
        lower(sign.metrics.chattering_index_A_per_s, sign_itsmc.metrics.chattering_index_A_per_s);
    const bool sat_ok =
        lower(sat.metrics.chattering_index_A_per_s, sat_itsmc.metrics.chattering_index_A_per_s);
    c.measured =
        "chattering index FFOASMC vs ITSMC: " + num(base.metrics.chattering_index_A_per_s) +
        " vs " + num(itsmc.metrics.chattering_index_A_per_s) + " A/s (pseudo-sign); " +
        num(sign.metrics.chattering_index_A_per_s) + " vs " +
        num(sign_itsmc.metrics.chattering_index_A_per_s) + " A/s (sign); " +
        num(sat.metrics.chattering_index_A_per_s) + " vs " +
        num(sat_itsmc.metrics.chattering_index_A_per_s) + " A/s (sat, φ = 0.01); M̄ = M " +
        num(matched.metrics.chattering_index_A_per_s) + " vs " +
        num(matched_itsmc.metrics.chattering_index_A_per_s) + " A/s (pseudo-sign)";
    c.verdict = paper_ok && matched_ok && sign_ok && sat_ok ? ClaimVerdict::Holds
                : paper_ok && sign_ok                       ? ClaimVerdict::HoldsOnlyWhen
                                                            : ClaimVerdict::DoesNotHold;
    c.condition =
        "the switching term is sign(s) or the paper's pseudo-sign: with a sat boundary "
        "layer ITSMC chatters less";
    c.command = "kjosim-cli run [--switching sign|sat]; the same with --controller itsmc";
    out.push_back(c);
  }
  // 7. Remark 3 / Fig. 3: narrower chattering layer on the sliding surface.
  {
    const FigureParams fp;
    const SlidingModeErrorDynamics f3 = slidingModeErrorDynamics(
        fp.fig3_k, fp.fig3_alpha, fp.fig3_beta, fp.fig3_e0_rad, fp.fig3_step_s, fp.fig3_duration_s);
    const double from = fp.fig3_layer_from_s;
    const double layer_int = chatteringLayer(f3.t_s, f3.integer_rad, from);
    const double layer_frac = chatteringLayer(f3.t_s, f3.fractional_rad, from);
    ClaimCheck c =
        makeClaim("sliding_mode_layer",
                  "On the sliding surface the fractional error dynamics chatter in a narrower "
                  "layer than the integer-order ones (k = 0.7, α = 0.01, β = 0.99)",
                  "Remark 3, Fig. 3");
    c.measured = "from e(0) = π/4 at h = 1 ms, over " + num(from) + "–" + num(fp.fig3_duration_s) +
                 " s: max |e| integer " + num(layer_int) + " rad, fractional " + num(layer_frac) +
                 " rad; peak-to-peak " + num(peakToPeak(f3.t_s, f3.integer_rad, from)) + " vs " +
                 num(peakToPeak(f3.t_s, f3.fractional_rad, from)) +
                 " rad (the fractional band is offset and still drifting in); both scale with h";
    // "Narrower" needs a visible margin: 10 %.
    c.verdict = layer_frac < 0.9 * layer_int ? ClaimVerdict::Holds : ClaimVerdict::DoesNotHold;
    c.command = "kjosim-cli paper --out paper  (fig3_sliding_mode_error.csv)";
    out.push_back(c);
  }
  // 8. Remark 4 / Fig. 4: decay t^-alpha vs e^-kt.
  {
    const FigureParams fp;
    const Decay2D f4 = decay2D(fp.fig4_order, fp.fig4_k1, fp.fig4_k2, fp.fig4_start_a,
                               fp.fig4_start_b, fp.fig4_step_s, fp.fig4_duration_s);
    const double slope = logLogSlope(f4.t_s, f4.fractional[0][0], 5.0, fp.fig4_duration_s);
    const double frac_end = f4.fractional[0][0].back(), int_end = f4.integer[0][0].back();
    ClaimCheck c =
        makeClaim("fractional_decay",
                  "A fractional-order error decays like t^(−α), an integer-order one like "
                  "e^(−kt) (so the fractional chattering layer is smaller)",
                  "Remark 4, Fig. 4");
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
    out.push_back(c);
  }
  // 9. Pseudo-sign vs sign.
  {
    ClaimCheck c =
        makeClaim("pseudo_sign_chattering", kPseudoSignClaim, "Remark 1, Figs. 6 and 7, §6");
    const bool short_ok =
        lower(2 * base.metrics.chattering_index_A_per_s, sign.metrics.chattering_index_A_per_s);
    const bool long_ok = lower(2 * long_pseudo.metrics.chattering_index_A_per_s,
                               long_sign.metrics.chattering_index_A_per_s);
    c.measured =
        "chattering index pseudo-sign vs sign: " + num(base.metrics.chattering_index_A_per_s) +
        " vs " + num(sign.metrics.chattering_index_A_per_s) + " A/s over 20 s; " +
        num(long_pseudo.metrics.chattering_index_A_per_s) + " vs " +
        num(long_sign.metrics.chattering_index_A_per_s) + " A/s over 200 s (χ(200 s) = 2.5e-5)";
    c.verdict = short_ok && long_ok ? ClaimVerdict::Holds
                : short_ok          ? ClaimVerdict::HoldsOnlyWhen
                                    : ClaimVerdict::DoesNotHold;
    c.condition = "the session is short (χ(t) = 1/(1 + t²) → 0 turns it into sign(s))";
    c.command = "kjosim-cli run; kjosim-cli run --switching sign; add --duration 200";
    out.push_back(c);
  }
  // 10. Better than ITSMC and ISMC.
  {
    ClaimCheck c = makeClaim("better_than_integer",
                             "FFOASMC performs better than the integer-order ITSMC and ISMC",
                             "Abstract, §1, §5");
    const bool rms_vs_itsmc = lower(base.metrics.rms_error_rad, itsmc.metrics.rms_error_rad);
    const bool rms_vs_ismc = lower(base.metrics.rms_error_rad, ismc.metrics.rms_error_rad);
    const bool chat_vs_itsmc =
        lower(base.metrics.chattering_index_A_per_s, itsmc.metrics.chattering_index_A_per_s);
    const bool chat_vs_ismc =
        lower(base.metrics.chattering_index_A_per_s, ismc.metrics.chattering_index_A_per_s);
    c.measured = "RMS error FFOASMC / ITSMC / ISMC: " + num(base.metrics.rms_error_rad, 5) + " / " +
                 num(itsmc.metrics.rms_error_rad, 5) + " / " + num(ismc.metrics.rms_error_rad, 5) +
                 " rad; chattering index " + num(base.metrics.chattering_index_A_per_s) + " / " +
                 num(itsmc.metrics.chattering_index_A_per_s) + " / " +
                 num(ismc.metrics.chattering_index_A_per_s) + " A/s";
    const bool all = rms_vs_itsmc && rms_vs_ismc && chat_vs_itsmc && chat_vs_ismc;
    const bool some = rms_vs_ismc && chat_vs_ismc && chat_vs_itsmc;
    c.verdict = all    ? ClaimVerdict::Holds
                : some ? ClaimVerdict::HoldsOnlyWhen
                       : ClaimVerdict::DoesNotHold;
    c.condition = std::string("compared with ISMC, or on chattering alone: “") +
                  kFractionalTrackingClaim +
                  "” does not hold (RMS error equal within 1 %, ITSMC's slightly lower)";
    c.command =
        "kjosim-cli run; kjosim-cli run --controller itsmc; kjosim-cli run --controller ismc";
    out.push_back(c);
  }
  // 11. Bounded input current.
  {
    ClaimCheck c = makeClaim("bounded_current", "The motor current stays bounded", "Fig. 9");
    const double i_max = reference_adult.drive.i_max_A;
    c.measured = "peak commanded f " + num(base.peak_command_A) + " A at start-up, applied " +
                 num(base.metrics.peak_current_A) + " A = i_max, saturated for " +
                 num(base.metrics.saturation_time_s) + " s";
    c.verdict = base.peak_command_A <= i_max ? ClaimVerdict::Holds : ClaimVerdict::HoldsOnlyWhen;
    c.condition = "the drive clips the command at ±i_max";
    c.command = "kjosim-cli run --out run.csv";
    out.push_back(c);
  }
  // 12. Stability under unknown parameters and disturbances (the other bundled patients).
  if (!other_patients.empty()) {
    ClaimCheck c = makeClaim("robust_to_patients",
                             "The closed loop stays stable with unknown parameters and "
                             "disturbances (other patients, human knee torque)",
                             "Abstract, §3, §6");
    double worst_rad = base.late_max_error_rad;
    std::string worst = "reference-adult";
    std::string faults;
    for (const auto& [name, profile] : other_patients) {
      Scenario sc = paper;
      sc.profile = profile;
      try {
        const RunStats r = runStats(sc, late_s);
        if (r.late_max_error_rad > worst_rad) {
          worst_rad = r.late_max_error_rad;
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
    c.verdict = faults.empty() && worst_rad < 2 * base.late_max_error_rad
                    ? ClaimVerdict::HoldsOnlyWhen
                    : ClaimVerdict::DoesNotHold;
    c.condition =
        "stable is read as bounded (no fault, every patient's error within twice the "
        "reference patient's), not as finite-time convergence";
    c.command = "kjosim-cli run --profile spasm-episodes (and each name of kjosim-cli profiles)";
    out.push_back(c);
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
