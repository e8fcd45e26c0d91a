// Named variation presets of a study (issue 11): what varies, and by how much, when a therapist
// rehearses an exercise ("typical uncertainty of a table-based profile", "day-to-day friction and
// spasticity", "custom"). The one list of them, as data: the GUI's Rehearse tab reads it, and so
// will the gain tuner. docs/studies.md ("Presets") says why each field and percentage.
//
// prepareStudy() turns a preset (or a custom list) applied to a scenario into a Study exactly as
// a study file with those variations would be read: it writes that file's text and reads it back
// with parseStudy(), so every rule (a derived or zero value cannot be varied by a percentage, both
// ends must keep the field's own range, spasm seeds need random spasm onsets, the member and step
// limits) is the reader's own. A variation the reader refuses for this profile is left out and
// reported with the reader's reason; so is a field that does not act in the profile's human-torque
// mode (e.g. the tremor amplitude of a relaxed patient).
//
// Pure functions and constant data; any thread.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/schema/problem.h"
#include "engine/study/study.h"

namespace kjosim {

/// One varied field of a preset: nominal x (1 +- percent / 100), or over `range` when it is set.
struct PresetVariation {
  std::string field;      // dotted profile path, "patient.body_mass_kg"
  double percent = 10.0;  // 0 < percent <= 100 (the reader's rule)
  StudyDistribution distribution = StudyDistribution::Uniform;
  double sigmas = 2.0;  // normal only: the band (+-percent or the range) is this many sigmas
  // [low, high] in the field's unit instead of the percentage (the study file's "range"): the
  // identified preset's 95 % intervals.
  std::optional<std::array<double, 2>> range = std::nullopt;
};

struct StudyPreset {
  std::string_view token;        // "table-uncertainty", "day-to-day", "identified-uncertainty"
  std::string_view label;        // what the chooser shows
  std::string_view description;  // one or two plain sentences: what varies and why
  std::vector<PresetVariation> variations;  // every field it may vary, in sampling order
  bool spasm_seeds = false;  // random spasm onsets per member, when the profile has them
  // Its variations are the profile's identified intervals (presetVariations), not a list of its
  // own: it applies only to a profile that carries an identification (presetRefusal).
  bool from_identification = false;
};

/// The presets, "custom" (no variations of its own) last.
const std::vector<StudyPreset>& studyPresets();
/// Every template a skipped variation's reason is made of (study_words.h; the GUI lists them
/// for translation).
const std::vector<std::string_view>& studyTemplates();
/// nullptr if no preset has that token.
const StudyPreset* findStudyPreset(std::string_view token);

/// "" when `preset` can vary `profile`, else why not, as the user reads it (the identified preset
/// on a profile without an identification). The CLI's study and tune and the Rehearse tab ask it.
std::string presetRefusal(const StudyPreset& preset, const Profile& profile);
inline bool presetApplies(const StudyPreset& preset, const Profile& profile) {
  return presetRefusal(preset, profile).empty();
}
/// What `preset` varies for `profile`: its own list, or for the identified preset the four
/// overrides (J, B, A, tau_g), each normal over its 95 % interval taken as +-1.96 sigma and
/// clipped to the field's own range (docs/studies.md); empty when presetRefusal is not "".
std::vector<PresetVariation> presetVariations(const StudyPreset& preset, const Profile& profile);

/// What the user asks for: a base scenario and what to vary over how many members.
struct StudyRequest {
  Scenario base;
  std::vector<PresetVariation> variations;
  bool spasm_seeds = false;
  long long members = 200;  // including member 0, the nominal scenario
  std::uint64_t seed = 1;
  std::string name = "Rehearsal";  // cut to the reader's 80 characters
};

struct SkippedVariation {
  PresetVariation variation;
  std::string why;  // the reader's rule, or the mode the field acts in
};

struct PreparedStudy {
  std::optional<Study> study;  // set when nothing in `problems`
  std::vector<PresetVariation> used;
  std::vector<SkippedVariation> skipped;
  bool spasm_seeds = false;         // used
  std::string spasm_seeds_skipped;  // why not, when asked for and refused ("" otherwise)
  Problems problems;                // what keeps the study from running (base, members, limits)
};

/// The study file (`"kind": "study"`, the base session inline) of a request, every variation in
/// it as asked. `file` names it in problems.
std::string studyRequestJson(const StudyRequest& request);
/// The request as the study reader takes it, leaving out the variations (and the spasm seeds) it
/// refuses for this base profile or that do not act in its human-torque mode.
PreparedStudy prepareStudy(const StudyRequest& request);

}  // namespace kjosim
