// Study presets (engine/study/study_presets.h): the list, and a preset applied to a profile gives
// only variations the study reader accepts for it, with the reader's reasons for the rest.
#include <catch2/catch.hpp>
#include <string>

#include "../support/identified_profile.h"
#include "../support/test_paths.h"
#include "engine/study/study_io.h"
#include "engine/study/study_presets.h"
#include "test_support.h"

using namespace kjosim;

namespace {

Profile bundled(const std::string& name) {
  Problems problems;
  auto p = loadProfile(kjosim::test::bundledProfilesDir() + "/" + name + ".json", problems);
  REQUIRE(p.has_value());
  return *p;
}

StudyRequest requestFor(const Profile& profile, const StudyPreset& preset) {
  StudyRequest r;
  r.base = test::defaultScenario();
  r.base.profile = profile;
  r.base.run.duration_s = 1.0;
  r.variations = presetVariations(preset, profile);
  r.spasm_seeds = preset.spasm_seeds;
  r.members = 20;
  return r;
}

bool uses(const PreparedStudy& s, const std::string& field) {
  for (const auto& v : s.used) {
    if (v.field == field) return true;
  }
  return false;
}

std::string skippedWhy(const PreparedStudy& s, const std::string& field) {
  for (const auto& k : s.skipped) {
    if (k.variation.field == field) return k.why;
  }
  return "";
}

Profile identifiedAdult() {
  return test_profiles::withIdentification(test::referenceAdult());
}

}  // namespace

TEST_CASE("the presets: typical uncertainty, day to day, identified, custom last; fields exist",
          "[study_presets]") {
  const auto& presets = studyPresets();
  REQUIRE(presets.size() == 4);
  CHECK(presets[0].token == "table-uncertainty");
  CHECK(presets[1].token == "day-to-day");
  CHECK(presets[2].token == "identified-uncertainty");
  CHECK(presets[2].variations.empty());  // the profile's intervals, not a list of its own
  CHECK(presets.back().token == "custom");
  CHECK(presets.back().variations.empty());
  CHECK(findStudyPreset("day-to-day") == &presets[1]);
  CHECK(findStudyPreset("nope") == nullptr);
  const Profile p = test::referenceAdult();
  for (const auto& preset : presets) {
    for (const auto& v : preset.variations) {
      INFO(v.field);
      CHECK(findProfileField(p, v.field).found);
      CHECK(v.percent > 0.0);
      CHECK(v.percent <= 100.0);
    }
  }
}

TEST_CASE("typical uncertainty on the reference adult is the bundled rehearsal's population",
          "[study_presets]") {
  Problems problems;
  ProfileDirs dirs{kjosim::test::bundledProfilesDir(), ""};
  const auto bundled_study =
      loadStudy(kjosim::test::bundledProfilesDir() + "/studies/seated-extension-rehearsal.json",
                dirs, problems);
  REQUIRE(bundled_study.has_value());
  StudyRequest r;
  r.base = bundled_study->base;
  r.variations = findStudyPreset("table-uncertainty")->variations;
  r.members = bundled_study->members;
  r.seed = bundled_study->seed;
  const PreparedStudy s = prepareStudy(r);
  REQUIRE(s.problems.empty());
  REQUIRE(s.study.has_value());
  REQUIRE(s.study->variations.size() == bundled_study->variations.size());
  for (std::size_t i = 0; i < s.study->variations.size(); ++i) {
    const auto& a = s.study->variations[i];
    const auto& b = bundled_study->variations[i];
    INFO(a.field);
    CHECK(a.field == b.field);
    CHECK(a.low == b.low);
    CHECK(a.high == b.high);
    CHECK(a.distribution == b.distribution);
  }
  CHECK(sampleStudy(*s.study).values == sampleStudy(*bundled_study).values);
  // The fields the reference adult derives are left out with the reader's reason.
  CHECK(skippedWhy(s, "patient.shank_mass_kg").find("derives") != std::string::npos);
  CHECK(skippedWhy(s, "overrides.inertia_kgm2").find("derives") != std::string::npos);
  CHECK_FALSE(s.spasm_seeds);
}

TEST_CASE("a value the profile gives is varied; a zero value or inactive mode is skipped",
          "[study_presets]") {
  Profile p = test::referenceAdult();
  p.patient.shank_mass_kg = 4.0;  // measured: no longer 0.061 x body mass
  p.patient.knee_coulomb_Nm = 0.0;
  const PreparedStudy s = prepareStudy(requestFor(p, *findStudyPreset("table-uncertainty")));
  REQUIRE(s.study.has_value());
  CHECK(uses(s, "patient.shank_mass_kg"));
  CHECK(skippedWhy(s, "patient.knee_coulomb_Nm").find("is 0") != std::string::npos);
  CHECK_FALSE(uses(s, "patient.knee_coulomb_Nm"));
  for (const auto& v : s.study->variations) CHECK(v.field != "patient.knee_coulomb_Nm");

  // Day to day on the spastic adult: spasticity varies, the tremor (another mode) does not.
  const PreparedStudy d =
      prepareStudy(requestFor(bundled("spastic-adult"), *findStudyPreset("day-to-day")));
  REQUIRE(d.study.has_value());
  CHECK(uses(d, "human_torque.spastic_gain_Nms_per_rad"));
  CHECK(uses(d, "human_torque.spastic_threshold_deg_s"));
  CHECK(skippedWhy(d, "human_torque.amplitude_Nm").find("sinusoid") != std::string::npos);
  CHECK_FALSE(d.spasm_seeds);
  CHECK(d.spasm_seeds_skipped.find("spasm") != std::string::npos);
}

TEST_CASE("day to day with random spasms draws seeds; listed onsets are refused by the reader",
          "[study_presets]") {
  Profile p = bundled("spasm-episodes");
  PreparedStudy s = prepareStudy(requestFor(p, *findStudyPreset("day-to-day")));
  REQUIRE(s.study.has_value());
  CHECK(s.spasm_seeds);
  CHECK(s.study->spasm_seeds);
  CHECK(uses(s, "human_torque.spasm_amplitude_Nm"));
  const StudySamples samples = sampleStudy(*s.study);
  CHECK(samples.seeds[1] != samples.seeds[2]);

  p.human_torque.spasm_onsets_s = {{2.0}, {5.0}};
  s = prepareStudy(requestFor(p, *findStudyPreset("day-to-day")));
  REQUIRE(s.study.has_value());
  CHECK_FALSE(s.study->spasm_seeds);
  CHECK(s.spasm_seeds_skipped.find("lists its spasm onsets") != std::string::npos);
}

TEST_CASE("what keeps a study from running is a problem, not a skipped variation",
          "[study_presets]") {
  StudyRequest r = requestFor(test::referenceAdult(), *findStudyPreset("table-uncertainty"));
  r.base.run.continuous = true;
  PreparedStudy s = prepareStudy(r);
  CHECK_FALSE(s.study.has_value());
  REQUIRE_FALSE(s.problems.empty());
  CHECK(s.problems.front().where == "base.run.continuous");

  r = requestFor(test::referenceAdult(), *findStudyPreset("custom"));
  r.variations = {{"patient.body_mass_kg", 0.0}, {"patient.height_m", 10.0}};
  r.members = kMaxStudyMembers + 1;
  s = prepareStudy(r);
  CHECK_FALSE(s.study.has_value());
  CHECK(skippedWhy(s, "patient.body_mass_kg").find("must be > 0") != std::string::npos);
  CHECK(uses(s, "patient.height_m"));
  REQUIRE_FALSE(s.problems.empty());
  CHECK(s.problems.front().where == "members");

  // The request's file reads back as a study file with every variation as asked.
  r.members = 5;
  Problems problems;
  r.variations = {{"patient.height_m", 10.0}};
  const auto st = parseStudy(studyRequestJson(r), "x", ProfileDirs{}, problems);
  CHECK(problems.empty());
  REQUIRE(st.has_value());
  CHECK(st->variations.size() == 1);
}

TEST_CASE("identified uncertainty varies the four overrides over their identified intervals",
          "[study_presets]") {
  const StudyPreset& preset = *findStudyPreset("identified-uncertainty");
  const Profile p = identifiedAdult();
  CHECK(presetApplies(preset, p));
  const PreparedStudy s = prepareStudy(requestFor(p, preset));
  REQUIRE(s.problems.empty());
  REQUIRE(s.study.has_value());
  CHECK(s.skipped.empty());
  const IdentificationRecord& id = *p.identification;
  const std::pair<std::string, IdentifiedValue> expected[] = {
      {"overrides.inertia_kgm2", id.inertia_kgm2},
      {"overrides.viscous_Nms_per_rad", id.viscous_Nms_per_rad},
      {"overrides.coulomb_Nm", id.coulomb_Nm},
      {"overrides.gravity_Nm", id.gravity_Nm}};
  REQUIRE(s.study->variations.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    const StudyVariation& v = s.study->variations[i];
    INFO(v.field);
    CHECK(v.field == expected[i].first);
    CHECK_FALSE(v.relative);
    // The bounds are the interval, bit for bit (a JSON number round-trips exactly).
    CHECK(v.low == expected[i].second.low);
    CHECK(v.high == expected[i].second.high);
    CHECK(v.nominal == expected[i].second.value);  // member 0: the estimates
    CHECK(v.distribution == StudyDistribution::Normal);
    CHECK(v.sigmas == Approx(1.96).epsilon(1e-3));  // the interval as +-1.96 sigma
  }
  const StudySamples samples = sampleStudy(*s.study);
  for (std::size_t m = 1; m < samples.values.size(); ++m) {
    for (std::size_t d = 0; d < 4; ++d) {
      CHECK(samples.values[m][d] >= s.study->variations[d].low);
      CHECK(samples.values[m][d] <= s.study->variations[d].high);
    }
  }

  // An interval past the field's own range is clipped to it: no member has negative friction.
  Profile wide = p;
  wide.identification->coulomb_Nm = {0.05, -0.2, 0.3};
  wide.overrides.coulomb_Nm = 0.05;
  const auto vars = presetVariations(preset, wide);
  REQUIRE(vars.size() == 4);
  REQUIRE(vars[2].range.has_value());
  CHECK((*vars[2].range)[0] == 0.0);
  CHECK((*vars[2].range)[1] == 0.3);
  CHECK(prepareStudy(requestFor(wide, preset)).skipped.empty());
}

TEST_CASE("identified uncertainty is refused for a profile without an identification",
          "[study_presets]") {
  const StudyPreset& preset = *findStudyPreset("identified-uncertainty");
  const Profile p = test::referenceAdult();
  CHECK_FALSE(presetApplies(preset, p));
  const std::string why = presetRefusal(preset, p);
  CHECK_THAT(why, Catch::Contains("\"" + p.name + "\" has none"));
  CHECK_THAT(why, Catch::Contains("kjosim-cli identify"));
  CHECK(presetVariations(preset, p).empty());
  // The other presets apply to every profile.
  for (const StudyPreset& other : studyPresets()) {
    if (&other != &preset) CHECK(presetApplies(other, p));
  }
}
