// The Compare tab's two claim checks (kjosim::paper, engine/paper/paper.h): a claim of the
// paper-claims table judged on the two runs shown, as a phrase (the GUI writes it in its
// language) and in English. The table itself: paper_claims.cpp.
#include <utility>

#include "engine/paper/paper.h"

namespace kjosim::paper {

namespace {

constexpr double kDeg = 57.29577951308232;  // degrees per radian

// The sentences of the two Compare checks (Phrase ids), listed by claimTemplates().
constexpr const char* kTwoSentences = "%1 %2";
constexpr const char* kChatterOnRuns = "%1: %2 on these runs (chattering index %3 vs %4 A/s).";
constexpr const char* kTrackOnRuns = "%1: %2 on these runs (RMS error %3 vs %4 rad, %5 vs %6).";
constexpr const char* kTrackOnRunsEqual =
    "%1: %2 on these runs (RMS error %3 vs %4 rad, %5 vs %6, equal within 1 %).";
constexpr const char* kTrackOnRunsItsmcLower =
    "%1: %2 on these runs (RMS error %3 vs %4 rad, %5 vs %6, ITSMC lower).";
constexpr const char* kPseudoSignOnRuns =
    "%1: %2 on these runs (chattering index %3 vs %4 A/s). It holds only when the session is "
    "short: χ(t) = 1/(1 + tⁿ) → 0 turns the pseudo-sign into sign(s).";

PhraseArg words(const char* id) {
  return phraseArg(Phrase{id, {}});
}
PhraseArg holdsArg(bool holds) {
  return words(holds ? kHoldsWords : kDoesNotHoldWords);
}
PhraseArg sig(double v, int digits = 3, std::string unit = {}) {
  return numberArg(v, NumberStyle::Significant, digits, std::move(unit));
}

}  // namespace

const std::vector<std::string_view>& claimTemplates() {
  static const std::vector<std::string_view> all = {kFractionalChatteringClaim,
                                                    kFractionalTrackingClaim,
                                                    kPseudoSignClaim,
                                                    kHoldsWords,
                                                    kDoesNotHoldWords,
                                                    kTwoSentences,
                                                    kChatterOnRuns,
                                                    kTrackOnRuns,
                                                    kTrackOnRunsEqual,
                                                    kTrackOnRunsItsmcLower,
                                                    kPseudoSignOnRuns};
  return all;
}

Phrase fractionalVsIntegerPhrase(const RunMetrics& f, const RunMetrics& i) {
  const bool less_chatter = clearlyLower(f.chattering_index_A_per_s, i.chattering_index_A_per_s);
  const bool better_rms = clearlyLower(f.rms_error_rad, i.rms_error_rad);
  const bool equal_rms = !better_rms && !clearlyLower(i.rms_error_rad, f.rms_error_rad);
  Phrase chatter{kChatterOnRuns,
                 {words(kFractionalChatteringClaim), holdsArg(less_chatter),
                  sig(f.chattering_index_A_per_s), sig(i.chattering_index_A_per_s)}};
  Phrase track{equal_rms    ? kTrackOnRunsEqual
               : better_rms ? kTrackOnRuns
                            : kTrackOnRunsItsmcLower,
               {words(kFractionalTrackingClaim), holdsArg(better_rms), sig(f.rms_error_rad, 5),
                sig(i.rms_error_rad, 5), sig(f.rms_error_rad * kDeg, 4, "°"),
                sig(i.rms_error_rad * kDeg, 4, "°")}};
  return {kTwoSentences, {phraseArg(std::move(chatter)), phraseArg(std::move(track))}};
}

Phrase pseudoSignVsSignPhrase(const RunMetrics& p, const RunMetrics& s) {
  const bool less = clearlyLower(p.chattering_index_A_per_s, s.chattering_index_A_per_s);
  return {kPseudoSignOnRuns,
          {words(kPseudoSignClaim), holdsArg(less), sig(p.chattering_index_A_per_s),
           sig(s.chattering_index_A_per_s)}};
}

std::string judgeFractionalVsInteger(const RunMetrics& f, const RunMetrics& i) {
  return fractionalVsIntegerPhrase(f, i).english();
}

std::string judgePseudoSignVsSign(const RunMetrics& p, const RunMetrics& s) {
  return pseudoSignVsSignPhrase(p, s).english();
}

}  // namespace kjosim::paper
