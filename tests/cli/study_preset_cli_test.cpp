// `kjosim-cli study --preset` (a scenario rehearsed over a study preset, as the Rehearse tab does)
// and the identified preset's refusals: for a profile without an identification in `study` and in
// `tune --variations`, exit 2 and nothing written; with one, the members vary the four overrides
// within the identified intervals, member 0 the estimates. Short runs (1 s), few members.
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/identified_profile.h"
#include "../support/process.h"
#include "../support/test_paths.h"
#include "engine/io/io.h"

namespace fs = std::filesystem;

namespace {

using Result = kjosim::test::ProcessResult;
using kjosim::test::slurp;

const kjosim::test::CliFolder work("kjosim-study-preset-test", kjosim::test::cliProgram(),
                                   kjosim::test::kBundledProfilesOnly);

/// short.json: 1 s of `profile` on the seated extension.
void writeSession(const std::string& profile) {
  work.write("short.json",
             R"({"kind": "session", "profile": ")" + profile + R"(", "trajectory": ")" +
                 kjosim::test::bundledProfilesDir() +
                 R"(/trajectories/seated-extension.json", "run": {"duration_s": 1}})");
}

/// The rows of members.csv as name -> value, one map per member (numeric columns only).
std::vector<std::map<std::string, double>> members(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  std::vector<std::map<std::string, double>> out;
  while (std::getline(in, line)) {
    std::map<std::string, double> row;
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; c < header.size() && std::getline(cells, cell, ','); ++c) {
      try {
        row[header[c]] = std::stod(cell);
      } catch (const std::exception&) {
      }
    }
    out.push_back(row);
  }
  return out;
}

}  // namespace

TEST_CASE("study --preset rehearses a session over a preset, as the Rehearse tab does",
          "[study-preset-cli]") {
  writeSession("reference-adult");
  const Result r =
      work.cli("study --session short.json --preset table-uncertainty --members 4 --out table");
  INFO(r.err);
  REQUIRE(r.code == 0);
  // The fields the reference adult derives are named as not varied, with the reader's reason.
  CHECK_THAT(r.out, Catch::Contains("not varied: patient.shank_mass_kg: "));
  const auto study = nlohmann::json::parse(slurp(work.dir() / "table" / "study.json"));
  CHECK(study["name"] == "Rehearsal: Typical uncertainty of a table-based profile");
  CHECK(study["members"] == 4);
  CHECK(study["variations"].size() == 8);
  CHECK(members(work.dir() / "table" / "members.csv").size() == 4);
}

TEST_CASE("identified uncertainty varies an identified profile's overrides within its intervals",
          "[study-preset-cli]") {
  kjosim::Problems problems;
  const auto adult =
      kjosim::loadProfile(kjosim::test::bundledProfilesDir() + "/reference-adult.json", problems);
  REQUIRE(adult.has_value());
  const kjosim::Profile p = kjosim::test_profiles::withIdentification(*adult);
  work.write("identified.json", kjosim::profileToJson(p));
  writeSession("identified.json");
  const Result r = work.cli(
      "study --session short.json --preset identified-uncertainty --members 6 --seed 3 --out id");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("not varied") == std::string::npos);
  const auto rows = members(work.dir() / "id" / "members.csv");
  REQUIRE(rows.size() == 6);
  const kjosim::IdentificationRecord& id = *p.identification;
  const std::pair<std::string, kjosim::IdentifiedValue> fields[] = {
      {"overrides.inertia_kgm2", id.inertia_kgm2},
      {"overrides.viscous_Nms_per_rad", id.viscous_Nms_per_rad},
      {"overrides.coulomb_Nm", id.coulomb_Nm},
      {"overrides.gravity_Nm", id.gravity_Nm}};
  for (const auto& [field, v] : fields) {
    INFO(field);
    REQUIRE(rows[0].count(field) == 1);
    CHECK(rows[0].at(field) == Approx(v.value).epsilon(1e-12));  // member 0: the estimates
    bool varied = false;
    for (const auto& row : rows) {
      CHECK(row.at(field) >= v.low - 1e-12);
      CHECK(row.at(field) <= v.high + 1e-12);
      varied = varied || row.at(field) != rows[0].at(field);
    }
    CHECK(varied);
  }
  // The members' sessions carry the identification on (worst-session.json).
  const auto worst = nlohmann::json::parse(slurp(work.dir() / "id" / "worst-session.json"));
  CHECK(worst["profile"]["identification"]["recording"] == "identification.csv");
}

TEST_CASE("identified uncertainty is refused for a table-based profile; bad preset usage",
          "[study-preset-cli]") {
  writeSession("reference-adult");
  Result r = work.cli("study --session short.json --preset identified-uncertainty --out refused");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--preset: the preset \"identified-uncertainty\" needs a "
                                    "profile identified from a device recording"));
  CHECK_THAT(r.err, Catch::Contains("has none (its plant values come from tables)"));
  CHECK_FALSE(fs::exists(work.dir() / "refused"));

  r = work.cli(
      "tune --session short.json --variations identified-uncertainty --budget 2 "
      "--out tuned.json");
  CHECK(r.code == 2);
  CHECK_THAT(r.err,
             Catch::Contains("kjosim-cli tune: the preset \"identified-uncertainty\" needs"));
  CHECK_FALSE(fs::exists(work.dir() / "tuned.json"));
  CHECK_FALSE(fs::exists(work.dir() / "tuned.report.json"));

  r = work.cli("study --preset nope --out refused");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--preset: must be one of table-uncertainty, day-to-day, "
                                    "identified-uncertainty (got \"nope\")"));
  r = work.cli("study short.json --preset day-to-day --out refused");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("cannot be combined with a study FILE"));
  r = work.cli("study --out refused");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("needs a study FILE, or --preset"));
  r = work.cli("study short.json --members 3 --out refused");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("go with --preset"));
  CHECK_FALSE(fs::exists(work.dir() / "refused"));
}
