// The claims of Azizi et al. (Mathematics 2023, 11(21), 4511) checked on this simulator, and the
// data of the paper's Figures 3 to 9.
//
// checkPaperClaims() runs the paper's scenario (reference-adult, the paper's sinusoid, its gains,
// 20 s at 1 ms) and the variants each claim needs (ITSMC, ISMC, sign(s), M̄ = M, an exact model,
// 200 s sessions, the super-twisting baseline), and judges every claim, one function a claim in a
// table (engine/paper/paper_claims.cpp): holds, does not hold, or holds only when a condition is
// met. The words of each claim and verdict are written once here; docs/paper-claims.md, the
// CLI (`kjosim-cli paper`) and the GUI's Compare buttons all print them from here.
//
// Pure functions, no I/O, no shared state: any thread may call them.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/run/simulator.h"
#include "engine/schema/phrase.h"

namespace kjosim::paper {

enum class ClaimVerdict { Holds, DoesNotHold, HoldsOnlyWhen };

/// "holds", "does not hold", "holds only when".
std::string verdictWords(ClaimVerdict verdict);
/// verdictWords' words for Holds and DoesNotHold (also templates of the Compare checks' phrases).
inline constexpr const char* kHoldsWords = "holds";
inline constexpr const char* kDoesNotHoldWords = "does not hold";

struct ClaimCheck {
  std::string id;        // stable key, e.g. "pseudo_sign_chattering"
  std::string claim;     // what the paper claims, in our words
  std::string source;    // where the paper says it, e.g. "Remark 1, Figs. 6 and 7"
  std::string measured;  // what the simulator measures, with the figures
  ClaimVerdict verdict = ClaimVerdict::DoesNotHold;
  std::string condition;  // with HoldsOnlyWhen: when it holds
  std::string command;    // kjosim-cli commands that show it
  /// "holds", "does not hold" or "holds only when <condition>".
  std::string verdictText() const;
};

/// A profile and the name it is listed under (e.g. "spastic-adult").
using NamedProfile = std::pair<std::string, Profile>;

/// Runs every scenario the claims need (about 1.5 s of CPU) and judges each claim.
/// `reference_adult` is the bundled profile of the paper's plant; `other_patients` (the other
/// bundled profiles: other plants, spasticity, spasms) are the disturbances of the robustness
/// claim, which is left out when the list is empty.
std::vector<ClaimCheck> checkPaperClaims(const Profile& reference_adult,
                                         const std::vector<NamedProfile>& other_patients = {});

/// The claims as one Markdown table (claim | measured | verdict | command).
std::string claimsMarkdown(const std::vector<ClaimCheck>& claims);

// --- The two claims the GUI's Compare buttons check, judged on any pair of runs -------------
/// The claim sentences, shared with the table above.
extern const char* const kFractionalChatteringClaim;
extern const char* const kFractionalTrackingClaim;
extern const char* const kPseudoSignClaim;

/// Fractional (FFOASMC) against integer order (ITSMC), same everything else: one sentence per
/// claim with its verdict on these two runs and the figures, as a phrase (the GUI writes it in
/// its language) and in English.
Phrase fractionalVsIntegerPhrase(const RunMetrics& ffoasmc, const RunMetrics& itsmc);
std::string judgeFractionalVsInteger(const RunMetrics& ffoasmc, const RunMetrics& itsmc);
/// Pseudo-sign against sign(s), same everything else.
Phrase pseudoSignVsSignPhrase(const RunMetrics& pseudo_sign, const RunMetrics& sign);
std::string judgePseudoSignVsSign(const RunMetrics& pseudo_sign, const RunMetrics& sign);
/// Every template the two phrases above can be made of (the GUI lists them for translation).
const std::vector<std::string_view>& claimTemplates();

/// Relative margin below which two figures count as equal ("better" needs more than 1 %).
inline constexpr double kEqualWithin = 0.01;
/// `a` is lower (better) than `b` by more than kEqualWithin.
inline bool clearlyLower(double a, double b) {
  return a < b * (1.0 - kEqualWithin);
}

// --- Figure data -----------------------------------------------------------------------------
/// Fig. 3 (Remark 3): the error on the sliding surface, integer order e' = -k sig(e)^alpha
/// against fractional order e' = -k I^(1-beta)[sig(e)^alpha], explicit Euler at step h from
/// e(0) = e0 (the fractional integral by the engine's reference operator).
struct SlidingModeErrorDynamics {
  std::vector<double> t_s, integer_rad, fractional_rad;
};
SlidingModeErrorDynamics slidingModeErrorDynamics(double k, double alpha, double beta,
                                                  double e0_rad, double step_s, double duration_s);
/// max |e| over t >= from_s: the width of the chattering layer around e = 0.
double chatteringLayer(const std::vector<double>& t_s, const std::vector<double>& e, double from_s);

/// max e - min e over t >= from_s.
double peakToPeak(const std::vector<double>& t_s, const std::vector<double>& e, double from_s);

/// Fig. 4 (Remark 4): e in R^2 from two starts, integer order e' = -K e (exact exponential)
/// against Caputo fractional order D^order e = -K e (implicit L1 scheme), K = diag(k1, k2).
struct Decay2D {
  std::vector<double> t_s;
  // [start][component]: e1, e2 for start A and start B.
  std::vector<double> integer[2][2], fractional[2][2];
};
Decay2D decay2D(double order, double k1, double k2, const double start_a[2],
                const double start_b[2], double step_s, double duration_s);
/// Least-squares slope of ln|e| against ln t over [from_s, to_s] (e > 0 there).
double logLogSlope(const std::vector<double>& t_s, const std::vector<double>& e, double from_s,
                   double to_s);

/// The parameters of Figs. 3 and 4 (the paper gives k, alpha and beta for Fig. 3 only).
struct FigureParams {
  double fig3_k = 0.7, fig3_alpha = 0.01, fig3_beta = 0.99;
  double fig3_e0_rad = 0.7853981633974483;  // pi/4, the paper scenario's e(0)
  double fig3_step_s = 1e-3, fig3_duration_s = 10.0;
  double fig3_layer_from_s = 9.0;  // the layer: the last second (integer order arrives at 1.13 s)
  double fig4_order = 0.7, fig4_k1 = 1.0, fig4_k2 = 2.0;
  double fig4_start_a[2] = {1.0, 1.0}, fig4_start_b[2] = {-1.0, 0.5};
  double fig4_step_s = 1e-3, fig4_duration_s = 20.0;
};

}  // namespace kjosim::paper
