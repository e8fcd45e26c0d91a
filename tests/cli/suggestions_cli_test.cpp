// `kjosim-cli run` metrics JSON: `verdict_suggestions` per reason (and per block of a protocol
// run), its edits usable with --set as they are written, and a rerun with one applied.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace {

using Result = kjosim::test::ProcessResult;
using nlohmann::json;

const kjosim::test::CliFolder work("kjosim-suggestions-cli-test", kjosim::test::cliProgram(),
                                   kjosim::test::kBundledProfilesOnly);

json runJson(const std::string& args) {
  const Result r = work.cli("run " + args);
  INFO(args << "\n" << r.err);
  REQUIRE(r.code == 0);
  return json::parse(r.out);
}

const json* suggestion(const json& reason, const std::string& id) {
  for (const json& s : reason["suggestions"]) {
    if (s["id"] == id) return &s;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("run: verdict_suggestions per reason, last, and [] when OK", "[cli][suggestions]") {
  // The default 20 s run: a chattering burst at 19 s as chi(t) decays.
  const Result r = work.cli("run");
  REQUIRE(r.code == 0);
  CHECK(r.out.find("\"verdict_reasons\":") < r.out.find("\"verdict_suggestions\":"));
  const json m = json::parse(r.out);
  REQUIRE(m["verdict_suggestions"].size() == m["verdict_reasons"].size());
  const json& reason = m["verdict_suggestions"][0];
  CHECK(reason["what"] == "chattering_burst");
  CHECK(reason["t_s"].get<double>() == Approx(19.0));
  CHECK_FALSE(reason.contains("where"));
  const json* chi = suggestion(reason, "chi_floor");
  REQUIRE(chi);
  CHECK((*chi)["words"] == "Keep a minimum boundary layer: \xCF\x87 floor 0.01 rad/s");
  CHECK_FALSE((*chi)["why"].get<std::string>().empty());
  CHECK((*chi)["edits"] == json::array({"controller.chi_min=0.01"}));
  CHECK((*chi)["action"].is_null());
  const json* tune = suggestion(reason, "tune_gains");
  REQUIRE(tune);
  CHECK((*tune)["edits"].empty());
  CHECK((*tune)["action"] == "tune");

  // Each edit as --set takes it: the burst is gone with either.
  for (const char* id : {"chi_floor", "smoother_switching"}) {
    const json* s = suggestion(reason, id);
    REQUIRE(s);
    std::string sets;
    for (const json& e : (*s)["edits"]) sets += " --set " + e.get<std::string>();
    const json after = runJson(sets.substr(1));
    INFO(id);
    CHECK(after["verdict"] == "ok");
    CHECK(after["verdict_suggestions"] == json::array());
  }
}

TEST_CASE("run --set: a table edit as JSON rows, a refused value", "[cli][suggestions]") {
  const std::string traj = " --trajectory '" + kjosim::test::bundledProfilesDir() +
                           "/trajectories/seated-extension.json' --duration 8";
  const json before = runJson(traj);
  REQUIRE(before["verdict_suggestions"].size() == 1);
  const json* slow = suggestion(before["verdict_suggestions"][0], "slow_down");
  REQUIRE(slow);
  REQUIRE((*slow)["edits"].size() == 1);
  const std::string edit = (*slow)["edits"][0];
  CHECK(edit.rfind("trajectory.waypoints=[[", 0) == 0);
  const json after = runJson(traj + " --set '" + edit + "'");
  CHECK(after["verdict"] == "ok");  // the 5.3 deg at the reversal is below 5 deg when slower
  const Result bad = work.cli("run --set controller.switching=smooth");
  CHECK(bad.code != 0);
  CHECK(bad.err.find("--set controller.switching: must be pseudo|sign|sat|tanh") !=
        std::string::npos);
}

TEST_CASE("run --protocol: each block's suggestions edit that block", "[cli][suggestions]") {
  std::ofstream(work.dir() / "wide.json") << R"({
  "kind": "protocol", "name": "Wide", "profile": "reference-adult",
  "controller": {"type": "pd"}, "run": {"start": "approach"},
  "blocks": [
    {"name": "Easy", "exercise": {"type": "sinusoid", "offset_deg": 45, "amplitude_deg": 30,
     "frequency_Hz": 0.2, "phase_deg": -90}, "reps": 1},
    {"name": "Wide", "exercise": {"type": "sinusoid", "offset_deg": 60, "amplitude_deg": 60,
     "frequency_Hz": 0.3, "phase_deg": -90}, "reps": 2}
  ]})";
  const json m = runJson("--protocol " + (work.dir() / "wide.json").string());
  REQUIRE(m["blocks"].size() == 2);
  const json& wide = m["blocks"][1];
  REQUIRE(wide.contains("verdict_suggestions"));
  REQUIRE(wide["verdict_suggestions"].size() == wide["verdict_reasons"].size());
  bool edited_block = false;
  for (const json& reason : wide["verdict_suggestions"]) {
    CHECK_FALSE(reason["where"].get<std::string>().empty());
    for (const json& s : reason["suggestions"]) {
      for (const json& e : s["edits"]) {
        const std::string edit = e;
        if (edit.rfind("protocol.", 0) == 0) {
          CHECK(edit.rfind("protocol.blocks[1].", 0) == 0);
          edited_block = true;
        }
      }
    }
  }
  CHECK(edited_block);
  // The session's own reasons carry theirs too, and a block edit reruns with --set.
  REQUIRE(m["verdict_suggestions"].size() == m["verdict_reasons"].size());
  const json again = runJson("--protocol " + (work.dir() / "wide.json").string() +
                             " --set protocol.blocks[1].range_max_deg=100");
  CHECK(again["duration_s"] == m["duration_s"]);
}
