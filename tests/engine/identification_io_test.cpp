// The profile's "identification" object in files (engine/model/identification.h, engine/io): read
// and written beside the profile's fields, in a profile file and in a session's inline profile;
// a bad value inside it named by its field path; absent, the file keeps its bytes; the field
// index (the Patient form, --set, the study's fields) does not list it.
#include <catch2/catch.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/io/io.h"
#include "engine/study/study.h"
#include "test_support.h"

using namespace kjosim;

namespace {

IdentificationRecord sampleRecord() {
  IdentificationRecord r;
  r.recording = "identification.csv";
  r.recording_sha256 = std::string(64, 'a');
  r.date = "2026-12-24";
  r.from_s = 3.0;
  r.to_s = 60.0;
  r.km_Nm_per_A = 8.0;
  r.inertia_kgm2 = {0.41, 0.405, 0.415};
  r.viscous_Nms_per_rad = {0.81, 0.78, 0.84};
  r.coulomb_Nm = {0.52, 0.47, 0.57};
  r.gravity_Nm = {11.9, 11.85, 11.95};
  r.r_squared = 0.998;
  r.residual_rms_A = 0.012;
  r.condition_number = 4.5;
  r.filter_cutoff_Hz = 6.0;
  r.samples_used = 50000;
  r.samples_left_out = 7001;
  r.fit_trace = {{3.0, 0.5, 0.51}, {3.5, 0.7, 0.69}};
  return r;
}

Profile identified() {
  Profile p = test::referenceAdult();
  p.overrides.inertia_kgm2 = 0.41;
  p.identification = sampleRecord();
  return p;
}

/// Every field of the record, as the writer writes it: equal texts are equal records.
std::string recordText(const Profile& p) {
  return nlohmann::ordered_json::parse(profileToJson(p))["identification"].dump();
}

/// The profile file of identified() with `edit` applied to its "identification" object.
std::string editedProfile(const std::function<void(nlohmann::ordered_json&)>& edit) {
  auto j = nlohmann::ordered_json::parse(profileToJson(identified()));
  edit(j["identification"]);
  return j.dump(2);
}

std::string firstProblem(const std::string& text) {
  Problems problems;
  CHECK_FALSE(parseProfile(text, "p.json", problems).has_value());
  return problems.empty() ? std::string() : problems.front().str();
}

}  // namespace

TEST_CASE("a profile without an identification is written without the key", "[identification_io]") {
  const Profile p = test::referenceAdult();
  const std::string text = profileToJson(p);
  CHECK(text.find("identification") == std::string::npos);
  CHECK(sessionToJson(test::defaultScenario()).find("identification") == std::string::npos);
  Problems problems;
  const auto back = parseProfile(text, "p.json", problems);
  REQUIRE(back.has_value());
  CHECK_FALSE(back->identification.has_value());
}

TEST_CASE("the identification round-trips through a profile file and a session's inline profile",
          "[identification_io]") {
  const Profile p = identified();
  const std::string text = profileToJson(p);
  // Last in the file, after the profile's own fields.
  const auto j = nlohmann::ordered_json::parse(text);
  CHECK(std::prev(j.end()).key() == "identification");
  Problems problems;
  const auto back = parseProfile(text, "p.json", problems);
  INFO((problems.empty() ? "" : problems.front().str()));
  REQUIRE(back.has_value());
  REQUIRE(back->identification.has_value());
  CHECK(recordText(*back) == recordText(p));
  CHECK(back->identification->fit_trace == p.identification->fit_trace);
  CHECK(back->identification->inertia_kgm2.high == 0.415);
  CHECK(profileToJson(*back) == text);

  Scenario sc = test::defaultScenario();
  sc.profile = p;
  const auto session = parseSession(sessionToJson(sc), "s.json", ProfileDirs{}, problems);
  REQUIRE(session.has_value());
  REQUIRE(session->profile.identification.has_value());
  CHECK(recordText(session->profile) == recordText(p));
  CHECK(sessionToJson(*session) == sessionToJson(sc));
  // The fit's chart one row a line, in both files (400 rows, not 2000 lines of one number).
  CHECK_THAT(text, Catch::Contains(
                       "    \"fit_trace\": [\n      [3.0,0.5,0.51],\n      [3.5,0.7,0.69]\n    ]"));
  CHECK_THAT(
      sessionToJson(sc),
      Catch::Contains(
          "      \"fit_trace\": [\n        [3.0,0.5,0.51],\n        [3.5,0.7,0.69]\n      ]"));
}

TEST_CASE("a bad value inside the identification is named by its field path",
          "[identification_io]") {
  CHECK(firstProblem(editedProfile([](auto& id) { id["inertia_kgm2"]["value"] = "heavy"; })) ==
        "p.json: identification.inertia_kgm2.value: must be a number (got text \"heavy\")");
  CHECK(firstProblem(editedProfile([](auto& id) { id["coulomb_Nm"]["low"] = 5000; })) ==
        "p.json: identification.coulomb_Nm.low: must be >= -1000 and <= 1000 N m (got 5000)");
  CHECK(firstProblem(editedProfile([](auto& id) { id.erase("recording_sha256"); })) ==
        "p.json: identification.recording_sha256: is missing (required)");
  CHECK(firstProblem(editedProfile([](auto& id) { id["r_sqared"] = 1; })) ==
        "p.json: identification.r_sqared: unknown field (did you mean \"r_squared\"?)");
  CHECK(firstProblem(editedProfile([](auto& id) { id["gravity_Nm"]["high"] = 11.0; })) ==
        "p.json: identification.gravity_Nm: the 95 % interval [low, high] must hold the value "
        "(got value 11.9, interval [11.85, 11])");
  CHECK(firstProblem(editedProfile([](auto& id) { id["to_s"] = 1.0; })) ==
        "p.json: identification.to_s: the window must end at or after its start (got from_s 3 s, "
        "to_s 1 s)");
  CHECK(firstProblem(editedProfile([](auto& id) { id = 3; })) ==
        "p.json: identification: must be an object { ... } (got a number 3): the record "
        "kjosim-cli identify writes");

  // In a session's inline profile, under the session's "profile".
  Scenario sc = test::defaultScenario();
  sc.profile = identified();
  auto s = nlohmann::ordered_json::parse(sessionToJson(sc));
  s["profile"]["identification"]["viscous_Nms_per_rad"]["high"] = nullptr;
  Problems problems;
  CHECK_FALSE(parseSession(s.dump(), "s.json", ProfileDirs{}, problems).has_value());
  REQUIRE_FALSE(problems.empty());
  CHECK(problems.front().str() ==
        "s.json: profile.identification.viscous_Nms_per_rad.high: must be a number (got null "
        "null)");
}

TEST_CASE("the field index does not list the identification (a record, not a setting)",
          "[identification_io]") {
  for (const std::string& path : profileFieldPaths()) {
    INFO(path);
    CHECK(path.find("identification") == std::string::npos);
  }
  CHECK_FALSE(findProfileField(identified(), "identification.inertia_kgm2.value").found);
}
