// The study presets (docs/studies.md, "Presets") and prepareStudy(): a request read back by the
// study file reader, so its rules are applied once, in study_io.cpp.
#include "engine/study/study_presets.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/io/io.h"
#include "engine/schema/phrase.h"
#include "engine/study/study_io.h"
#include "engine/study/study_words.h"

namespace kjosim {

namespace {

using Json = nlohmann::json;
constexpr StudyDistribution kNormal = StudyDistribution::Normal;
constexpr StudyDistribution kUniform = StudyDistribution::Uniform;
constexpr const char* kFile = "rehearsal";

std::vector<StudyPreset> makePresets() {
  // Table-based: the segment values come from Winter's anthropometric tables as fractions of
  // body mass and height (docs/model.md §1.1), off by 10-20 % for a real person. Body mass and
  // height first, in the order of profiles/studies/seated-extension-rehearsal.json, so the
  // preset on the reference adult is that study's population. A profile that gives the shank
  // or the plant directly (measured, or from another estimate) has those varied instead; a
  // field the profile derives is skipped by the reader (a percentage of an estimate it makes).
  StudyPreset table{"table-uncertainty",
                    "Typical uncertainty of a table-based profile",
                    "Body-segment values as estimated from Winter's tables (body mass ±15 %, "
                    "height ±5 %), joint and orthosis friction ±30 %, orthosis inertia ±10 %, "
                    "torque constant ±5 %.",
                    {
                        {"patient.body_mass_kg", 15, kNormal, 2},
                        {"patient.height_m", 5, kNormal, 2},
                        {"patient.knee_viscous_Nms_per_rad", 30, kUniform, 2},
                        {"patient.knee_coulomb_Nm", 30, kUniform, 2},
                        {"orthosis.inertia_kgm2", 10, kUniform, 2},
                        {"orthosis.viscous_Nms_per_rad", 30, kUniform, 2},
                        {"orthosis.coulomb_Nm", 30, kUniform, 2},
                        {"drive.km_Nm_per_A", 5, kUniform, 2},
                        {"patient.shank_mass_kg", 10, kNormal, 2},
                        {"patient.shank_length_m", 5, kNormal, 2},
                        {"patient.shank_com_ratio", 5, kNormal, 2},
                        {"patient.shank_inertia_kgm2", 10, kNormal, 2},
                        {"overrides.inertia_kgm2", 15, kNormal, 2},
                        {"overrides.gravity_Nm", 15, kNormal, 2},
                        {"overrides.viscous_Nms_per_rad", 30, kUniform, 2},
                        {"overrides.coulomb_Nm", 30, kUniform, 2},
                    },
                    false};
  // Day to day: the body is the same, its tone and the fit of the orthosis are not.
  StudyPreset day{"day-to-day",
                  "Day-to-day friction and spasticity",
                  "The same body on another day: joint and orthosis friction ±30 %, spastic "
                  "resistance ±30 % and its threshold ±20 %, tremor, steady and spasm torque "
                  "±30 %, and other spasm onsets (when the patient has random spasms).",
                  {
                      {"patient.knee_viscous_Nms_per_rad", 30, kUniform, 2},
                      {"patient.knee_coulomb_Nm", 30, kUniform, 2},
                      {"orthosis.viscous_Nms_per_rad", 30, kUniform, 2},
                      {"orthosis.coulomb_Nm", 30, kUniform, 2},
                      {"human_torque.spastic_gain_Nms_per_rad", 30, kUniform, 2},
                      {"human_torque.spastic_threshold_deg_s", 20, kUniform, 2},
                      {"human_torque.amplitude_Nm", 30, kUniform, 2},
                      {"human_torque.constant_Nm", 30, kUniform, 2},
                      {"human_torque.spasm_amplitude_Nm", 30, kUniform, 2},
                  },
                  true};
  // Identified: the plant values were fitted to this patient's own recording (kjosim-cli
  // identify); what is left unknown is the fit's own uncertainty, its 95 % intervals.
  StudyPreset identified{"identified-uncertainty",
                         "Identified uncertainty (from the device recording)",
                         "The plant values fitted to this patient's recording: inertia, viscous "
                         "and solid friction and gravity torque, each within its identified 95 % "
                         "interval (normal, the interval as ±1.96 σ).",
                         {},
                         false,
                         true};
  StudyPreset custom{"custom", "Custom", "The fields you tick, each by its own ± %.", {}, false};
  return {table, day, identified, custom};
}

Json variationJson(const PresetVariation& v) {
  Json o = Json::object();
  o["field"] = v.field;
  if (v.range) {
    o["range"] = Json::array({(*v.range)[0], (*v.range)[1]});
  } else {
    o["percent"] = v.percent;
  }
  if (v.distribution == kNormal) {
    o["distribution"] = "normal";
    o["sigmas"] = v.sigmas;
  }
  return o;
}

std::string studyJsonWith(const StudyRequest& r, const std::vector<PresetVariation>& variations,
                          bool spasm_seeds) {
  Json j = Json::object();
  j["kind"] = "study";
  j["version"] = 1;
  j["name"] = r.name.size() > 80 ? r.name.substr(0, 80) : r.name;
  const auto [base_key, base_json] = studyBaseJson(r.base);
  Json base = Json::parse(base_json);
  base.erase("kind");
  base.erase("version");
  j[base_key] = std::move(base);
  j["members"] = r.members;
  j["seed"] = r.seed;
  j["sampling"] = "lhs";
  Json vars = Json::array();
  for (const auto& v : variations) vars.push_back(variationJson(v));
  j["variations"] = std::move(vars);
  j["spasm_seeds"] = spasm_seeds;
  return j.dump(2) + "\n";
}

/// "" when the field acts in the profile's human-torque mode (or in every mode).
std::string inactiveBecause(const Profile& profile, const std::string& path) {
  const FieldRef ref = findProfileField(profile, path);
  if (!ref.found || ref.spec.only_for.empty()) return "";
  const std::string_view mode =
      kHumanTorqueModeNames[static_cast<std::size_t>(profile.human_torque.mode)];
  if (ref.spec.only_for == mode) return "";
  return fillTemplate(study_words::kActsOnlyWhen,
                      {std::string(ref.spec.only_for), std::string(mode)});
}

/// The variation index of a reader problem ("variations[3].percent" -> 3), or -1.
long long variationIndex(const std::string& where) {
  const std::string head = "variations[";
  if (where.compare(0, head.size(), head) != 0) return -1;
  const std::size_t close = where.find(']', head.size());
  if (close == std::string::npos) return -1;
  try {
    return std::stoll(where.substr(head.size(), close - head.size()));
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

const std::vector<std::string_view>& studyTemplates() {
  using namespace study_words;
  static const std::vector<std::string_view> all = {
      kDerives, kNominalZero, kWouldSpan, kActsOnlyWhen, kSeedsNeedSpasm, kSeedsOnsetsListed};
  return all;
}

const std::vector<StudyPreset>& studyPresets() {
  static const std::vector<StudyPreset> presets = makePresets();
  return presets;
}

const StudyPreset* findStudyPreset(std::string_view token) {
  for (const auto& p : studyPresets()) {
    if (p.token == token) return &p;
  }
  return nullptr;
}

std::string presetRefusal(const StudyPreset& preset, const Profile& profile) {
  if (!preset.from_identification || profile.identification) return "";
  return "the preset \"" + std::string(preset.token) + "\" needs a profile identified from a " +
         "device recording, and \"" + profile.name +
         "\" has none (its plant values come from tables): identify it first with kjosim-cli " +
         "identify RECORDING.csv --profile BASE --out FILE.json, or choose another preset";
}

std::vector<PresetVariation> presetVariations(const StudyPreset& preset, const Profile& profile) {
  if (!preset.from_identification) return preset.variations;
  if (!profile.identification) return {};
  const IdentificationRecord& id = *profile.identification;
  // An interval is the estimator's 95 % band about its estimate: a normal with the band as +-1.96
  // sigma puts most members near the estimate and reaches the band's ends (docs/studies.md).
  constexpr double kSigmasOf95 = 1.959963984540054;
  const std::pair<const char*, const IdentifiedValue*> fields[] = {
      {"overrides.inertia_kgm2", &id.inertia_kgm2},
      {"overrides.viscous_Nms_per_rad", &id.viscous_Nms_per_rad},
      {"overrides.coulomb_Nm", &id.coulomb_Nm},
      {"overrides.gravity_Nm", &id.gravity_Nm}};
  std::vector<PresetVariation> out;
  for (const auto& [path, value] : fields) {
    // An interval may reach past the field's own range (friction below 0 when it is small and
    // poorly determined): the part inside it is sampled, as no member may break the range.
    const FieldRef ref = findProfileField(profile, path);
    double low = value->low, high = value->high;
    if (ref.found) {
      const double min = ref.spec.min_open ? std::nextafter(ref.spec.min, HUGE_VAL) : ref.spec.min;
      const double max = ref.spec.max_open ? std::nextafter(ref.spec.max, -HUGE_VAL) : ref.spec.max;
      low = std::clamp(low, min, max);
      high = std::clamp(high, min, max);
    }
    PresetVariation v;
    v.field = path;
    v.distribution = kNormal;
    v.sigmas = kSigmasOf95;
    v.range = std::array<double, 2>{low, high};
    out.push_back(v);
  }
  return out;
}

std::string studyRequestJson(const StudyRequest& request) {
  return studyJsonWith(request, request.variations, request.spasm_seeds);
}

PreparedStudy prepareStudy(const StudyRequest& request) {
  PreparedStudy out;
  // Fields that do not act in this profile's mode first: the reader would accept them.
  std::vector<PresetVariation> candidates;
  for (const auto& v : request.variations) {
    if (const std::string why = inactiveBecause(request.base.profile, v.field); !why.empty()) {
      out.skipped.push_back({v, why});
    } else {
      candidates.push_back(v);
    }
  }
  // First reading: which variations (and the seeds) the reader refuses for this profile.
  const ProfileDirs no_dirs;  // the base is inline: no profile is looked up by name
  Problems first;
  parseStudy(studyJsonWith(request, candidates, request.spasm_seeds), kFile, no_dirs, first);
  std::vector<std::string> why(candidates.size());
  bool seeds_ok = request.spasm_seeds;
  for (const auto& p : first) {
    const long long i = variationIndex(p.where);
    if (i >= 0 && i < static_cast<long long>(candidates.size())) {
      auto& w = why[static_cast<std::size_t>(i)];
      if (w.empty()) w = p.what;
    } else if (p.where == "spasm_seeds") {
      seeds_ok = false;
      out.spasm_seeds_skipped = p.what;
    }
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (why[i].empty()) {
      out.used.push_back(candidates[i]);
    } else {
      out.skipped.push_back({candidates[i], why[i]});
    }
  }
  out.spasm_seeds = seeds_ok;
  // Second reading, of what is left: the study, or what keeps it from running.
  out.study = parseStudy(studyJsonWith(request, out.used, seeds_ok), kFile, no_dirs, out.problems);
  if (!out.problems.empty()) out.study.reset();
  return out;
}

}  // namespace kjosim
