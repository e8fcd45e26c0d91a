// Why a rehearsal leaves a variation out (PreparedStudy::skipped, spasm_seeds_skipped) and the
// reader's problems those reasons come from, as templates (engine/schema/phrase.h) filled with
// fillTemplate: the English is what the CLI prints, and the GUI finds the template again
// (phraseFromText over studyTemplates()) to write the reason in its language. Constants; any
// thread.
#pragma once

namespace kjosim::study_words {

inline constexpr const char* kDerives =
    "the base profile derives %1 (no value of its own): give a range, or a value in the profile";
inline constexpr const char* kNominalZero =
    "the nominal value of %1 is 0: a percentage of it is 0; give a range";
// %3 the high end with its unit, %4 the field's rule ("must be >= 10 and <= 250 kg").
inline constexpr const char* kWouldSpan = "%1 would span %2 to %3, but it %4 (got %5)";
inline constexpr const char* kActsOnlyWhen =
    "acts only when the patient's own torque is \"%1\" (this profile: \"%2\")";
inline constexpr const char* kSeedsNeedSpasm =
    "needs the base profile's human_torque.mode \"spasm\" (got \"%1\")";
inline constexpr const char* kSeedsOnsetsListed =
    "the base profile lists its spasm onsets (human_torque.spasm_onsets_s): seeds only vary "
    "random onsets";

}  // namespace kjosim::study_words
