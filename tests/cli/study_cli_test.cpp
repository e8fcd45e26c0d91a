// `kjosim-cli study` and `study-merge` as a user runs them: identical bytes at any --jobs,
// shards merged = the unsharded study, the worst run's session rerun alone with the same metrics
// bit for bit, bad study files refused (exit 2) with clear messages, a faulting run reported
// (exit 0), Ctrl-C a clean cancel that writes nothing.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;

namespace {

using Result = kjosim::test::ProcessResult;
using kjosim::test::slurp;

const std::string& kEnv = kjosim::test::kBundledProfilesOnly;
const kjosim::test::CliFolder work("kjosim-study-test", kjosim::test::cliProgram(), kEnv);

/// A short study (0.5 s runs) of 10 members x 2 grid points.
std::string studyJson(const std::string& extra_base = "",
                      const std::string& grid = R"([{"name": "rho", "values": [2, 4]}])",
                      double duration_s = 0.5) {
  return std::string(R"({"kind": "study", "name": "cli test", "members": 10, "seed": 5,
    "base": {"profile": "reference-adult",
             "trajectory": ")") +
         kjosim::test::bundledProfilesDir() + R"(/trajectories/seated-extension.json",
             "run": {"duration_s": )" +
         std::to_string(duration_s) + R"(, "theta0_deg": 90})" + extra_base + R"(},
    "variations": [{"field": "patient.body_mass_kg", "percent": 15, "distribution": "normal"},
                   {"field": "patient.knee_coulomb_Nm", "percent": 30},
                   {"field": "drive.km_Nm_per_A", "range": [7.6, 8.4]}],
    "grid": )" +
         grid + R"(, "envelope_bin_s": 0.05})";
}

const std::vector<std::string> kOutputs = {"members.csv", "summary.json", "envelope.csv",
                                           "worst-session.json", "study.json"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

/// members.csv as rows of name -> text.
std::vector<std::map<std::string, std::string>> readMembers(const fs::path& path) {
  std::istringstream in(slurp(path));
  std::string line;
  REQUIRE(std::getline(in, line));
  const auto header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto f = split(line);
    REQUIRE(f.size() == header.size());
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < f.size(); ++i) row[header[i]] = f[i];
    rows.push_back(row);
  }
  return rows;
}

/// The number after "key": in a one-line JSON object.
double jsonNumber(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  REQUIRE(at != std::string::npos);
  return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

}  // namespace

TEST_CASE("study: the same bytes at --jobs 1 and --jobs 2", "[study-cli]") {
  work.write("s.json", studyJson());
  const Result a = work.cli("study s.json --jobs 1 --out j1");
  INFO(a.err);
  REQUIRE(a.code == 0);
  CHECK(a.err.find('\r') == std::string::npos);  // no progress line: stderr is not a terminal
  CHECK_THAT(a.out, Catch::Contains("runs"));
  REQUIRE(work.cli("study s.json --jobs 2 --out j2").code == 0);
  for (const auto& f : kOutputs) {
    INFO(f);
    REQUIRE(fs::exists(work.dir() / "j1" / f));
    CHECK(slurp(work.dir() / "j1" / f) == slurp(work.dir() / "j2" / f));
  }
  const auto rows = readMembers(work.dir() / "j1" / "members.csv");
  REQUIRE(rows.size() == 20);
  CHECK(rows[0].at("member") == "0");
  CHECK(rows[0].at("patient.body_mass_kg") == "70");  // member 0: the nominal profile
  CHECK(rows[10].at("controller.rho") == "4");
  CHECK_THAT(slurp(work.dir() / "j1" / "summary.json"), Catch::Contains("\"complete\": true"));
  // The plain-words verdict on stdout is summary.json's "summary", word for word.
  const auto summary = nlohmann::json::parse(slurp(work.dir() / "j1" / "summary.json"));
  CHECK(a.out == summary.at("summary").get<std::string>() + "\n");
  // A grid: the line over all runs first, its counts per level.
  CHECK(std::regex_search(a.out, std::regex(R"(^(All 20|\d+ of 20) runs \(\d+ grid points)")));
}

TEST_CASE("study-merge: three shards = the unsharded study, byte for byte", "[study-cli]") {
  work.write("s.json", studyJson());
  REQUIRE(work.cli("study s.json --jobs 2 --out whole").code == 0);
  for (int k = 1; k <= 3; ++k) {
    const Result r = work.cli("study s.json --jobs 2 --shard " + std::to_string(k) +
                              "/3 --out shard" + std::to_string(k));
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK_THAT(slurp(work.dir() / ("shard" + std::to_string(k)) / "summary.json"),
               Catch::Contains("\"complete\": false"));
  }
  const Result m = work.cli("study-merge shard3 shard1 shard2 --out merged");
  INFO(m.err);
  REQUIRE(m.code == 0);
  for (const auto& f : kOutputs) {
    INFO(f);
    CHECK(slurp(work.dir() / "merged" / f) == slurp(work.dir() / "whole" / f));
  }
  // A missing shard is refused, naming the first missing run.
  const Result partial = work.cli("study-merge shard1 shard2 --out partial");
  CHECK(partial.code == 2);
  CHECK_THAT(partial.err, Catch::Contains("runs are in none of the folders (first: run 2)"));
  // So is a shard given twice, and a shard of another study.
  CHECK_THAT(work.cli("study-merge shard1 shard1 --out twice").err,
             Catch::Contains("appears twice"));
  work.write("other.json", studyJson("", R"([{"name": "rho", "values": [2, 5]}])"));
  REQUIRE(work.cli("study other.json --shard 2/3 --out other2").code == 0);
  CHECK_THAT(work.cli("study-merge shard1 other2 shard3 --out mixed").err,
             Catch::Contains("is another study than shard1/study.json"));
}

TEST_CASE("study: worst-session.json and --export-member rerun with the same metrics",
          "[study-cli]") {
  work.write("s.json", studyJson());
  REQUIRE(work.cli("study s.json --out w").code == 0);
  const auto rows = readMembers(work.dir() / "w" / "members.csv");
  const std::string summary = slurp(work.dir() / "w" / "summary.json");
  const long long worst = static_cast<long long>(jsonNumber(summary, "run"));
  REQUIRE(work.cli("study s.json --export-member 13 --out w").code == 0);
  for (const auto& [run, session] : std::vector<std::pair<long long, std::string>>{
           {worst, "w/worst-session.json"}, {13, "w/member-13.json"}}) {
    INFO(session);
    const Result r = work.cli("run --session " + session);
    REQUIRE(r.code == 0);
    const auto& row = rows[static_cast<std::size_t>(run)];
    REQUIRE(row.at("run") == std::to_string(run));
    for (const char* key :
         {"rms_error_rad", "max_error_rad", "peak_current_A", "current_sq_integral_A2s",
          "saturation_time_s", "chattering_index_A_per_s", "steps"}) {
      INFO(key);
      CHECK(jsonNumber(r.out, key) == std::strtod(row.at(key).c_str(), nullptr));
    }
    CHECK_THAT(r.out, Catch::Contains("\"verdict\":\"" + row.at("verdict") + "\""));
  }
  const Result bad = work.cli("study s.json --export-member 20 --out w");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.err, Catch::Contains("--export-member: must be a run from 0 to 19 (got 20)"));
}

TEST_CASE("study: bad study files and options are refused with exit 2", "[study-cli]") {
  struct Case {
    std::string file_text, args, message;
  };
  const std::vector<Case> cases = {
      {R"({"kind": "study", "members": 3})", "", "bad.json: base: is missing (required)"},
      {R"({"kind": "profile"})", "", "bad.json: kind: must be \"study\" (got \"profile\")"},
      {R"({"kind": "study", "members": 3, "base": "nosuch.json"})", "",
       "bad.json: base: the session file nosuch.json (relative to this study file) is not "
       "usable:\nnosuch.json: cannot be read"},
      {"{\"kind\": \"study\",", "", "bad.json: is not valid JSON"},
      {studyJson().replace(studyJson().find("\"seed\""), 6, "\"sede\""), "",
       "bad.json: sede: unknown field (did you mean \"seed\"?)"},
      {studyJson(R"(, "controller": {"rho": -1})"), "", "bad.json: base.controller.rho: must be"},
      {studyJson("", R"([{"name": "rho", "values": []}])"), "",
       "bad.json: grid[0].values: must be a list of 1 to 100 values"},
      {studyJson(), "--shard 4/3", "--shard: must be K/N with 1 <= K <= N"},
      {studyJson(), "--shard x", "--shard: must be K/N, e.g. 1/4 (got \"x\")"},
  };
  for (const auto& c : cases) {
    INFO(c.message);
    work.write("bad.json", c.file_text);
    const Result r = work.cli("study bad.json --out bad-out " + c.args);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    CHECK_FALSE(fs::exists(work.dir() / "bad-out" / "summary.json"));
  }
  CHECK(work.cli("study nonexistent.json --out x").err.find("nonexistent.json: cannot be read") !=
        std::string::npos);
  CHECK(work.cli("study bad.json").code == 2);  // --out is required
}

TEST_CASE("study: a faulting run is reported, the study completes", "[study-cli]") {
  // Member 1 gets a 90-100 A drive (member 0 keeps the nominal 8 A): with gamma = 1e4 and
  // Mbar = 0.001 its estimate diverges.
  std::string text = studyJson(R"(, "controller": {"Mbar": 0.001})",
                               R"([{"name": "gamma", "values": [3, 10000]}])", 1.0);
  text.replace(text.find("\"members\": 10"), 13, "\"members\": 2 ");
  text.replace(text.find("{\"field\": \"drive.km_Nm_per_A\", \"range\": [7.6, 8.4]}"), 51,
               "{\"field\": \"drive.i_max_A\", \"range\": [90.0, 100.0]}");
  work.write("fault.json", text);
  const Result r = work.cli("study fault.json --out f");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto rows = readMembers(work.dir() / "f" / "members.csv");
  REQUIRE(rows.size() == 4);
  bool aborted = false;
  for (const auto& row : rows) {
    if (row.at("controller.gamma") == "10000" && !row.at("aborted_at_s").empty()) {
      aborted = true;
      CHECK(row.at("verdict") == "not_ok");
      CHECK_THAT(row.at("reasons"), Catch::Contains("diverged"));
    }
  }
  CHECK(aborted);
  CHECK_THAT(slurp(work.dir() / "f" / "summary.json"), Catch::Contains("\"verdict\": \"not_ok\""));
}

TEST_CASE("study: Ctrl-C cancels cleanly and writes nothing", "[study-cli]") {
  // Runs of 3600 s (3.6e6 steps, over a second each even on a fast machine): the signal comes
  // 0.7 s after the start, before any run can finish, whatever the machine's speed.
  work.write("long.json", studyJson("", "[]", 3600.0));
  const Result r =
      kjosim::test::runShell(work.dir(), "{ " + kEnv + "'" + kjosim::test::cliProgram() +
                                             "' study long.json --jobs 2 --out cancelled & "
                                             "pid=$!; sleep 0.7; kill -INT $pid; wait $pid; }");
  CHECK(r.code == 130);
  CHECK_THAT(r.err, Catch::Contains("study cancelled after 0 runs; nothing written"));
  CHECK_FALSE(fs::exists(work.dir() / "cancelled" / "members.csv"));
  CHECK_FALSE(fs::exists(work.dir() / "cancelled" / "summary.json"));
}

TEST_CASE("study: validate checks study files; the progress line shows on a terminal",
          "[study-cli]") {
  work.write("s.json", studyJson());
  const Result ok = work.cli("validate s.json");
  CHECK(ok.code == 0);
  CHECK_THAT(ok.out, Catch::Contains("s.json: ok (study \"cli test\", 20 runs)"));
  work.write("bad.json", R"({"kind": "study", "members": 3})");
  const Result bad = work.cli("validate bad.json");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.err, Catch::Contains("bad.json: base: is missing (required)"));
  work.write("kindless.json", R"({"members": 3})");
  CHECK_THAT(work.cli("validate kindless.json").err,
             Catch::Contains("kind: is missing (required): must be \"profile\", \"trajectory\", "
                             "\"session\", \"protocol\" or \"study\""));
  // Not a terminal: no progress line (every other test here runs without one).
  const Result quiet = work.cli("study s.json --out quiet");
  CHECK(quiet.code == 0);
  CHECK(quiet.err.find("runs/s") == std::string::npos);
  // script(1) gives the command a pseudo-terminal: stderr is then a terminal.
  if (std::system("command -v script >/dev/null 2>&1") != 0) return;
  const Result tty = kjosim::test::runShell(work.dir(), "script -qec \"" + kEnv + "'" +
                                                            kjosim::test::cliProgram() +
                                                            "' study s.json --out tty\" /dev/null");
  CHECK(tty.code == 0);
  CHECK_THAT(tty.out, Catch::Contains("study: 20/20 runs, "));
  CHECK_THAT(tty.out, Catch::Contains(" s left"));
}

TEST_CASE("study: kjosim-cli schema lists the study fields from the table the reader checks",
          "[study-cli]") {
  const Result schema = work.cli("schema");
  REQUIRE(schema.code == 0);
  const std::string& doc = schema.out;
  CHECK_THAT(doc, Catch::Contains("## Study (`\"kind\": \"study\"`)"));
  CHECK_THAT(doc,
             Catch::Contains("| `members` | whole number |  | 1 to 100000; **required** | 100 |"));
  CHECK_THAT(doc, Catch::Contains("| `sampling` | choice |  | one of lhs, random | lhs |"));
  CHECK_THAT(doc, Catch::Contains("| `percent` | number | % | > 0 and <= 100 % | 0 |"));
  CHECK_THAT(doc, Catch::Contains("| `sigmas` | number |  | >= 0.5 and <= 6 | 2 |"));
  CHECK_THAT(doc, Catch::Contains("| `name` | text |  | at most 64 characters; **required** |"));
  // The rules the table shows are the ones a file is refused by.
  std::string text = studyJson();
  text.replace(text.find("\"members\": 10"), 13, "\"members\": 100001");
  work.write("many.json", text);
  CHECK_THAT(work.cli("validate many.json").err,
             Catch::Contains("many.json: members: must be a whole number from 1 to 100000 (got "
                             "100001)"));
  text = studyJson();
  text.replace(text.find("\"sampling\"") == std::string::npos ? text.find("\"seed\"")
                                                              : text.find("\"sampling\""),
               6, "\"sampling\": \"sobol\", \"seed\"");
  work.write("sobol.json", text);
  CHECK_THAT(work.cli("validate sobol.json").err,
             Catch::Contains("sobol.json: sampling: must be one of \"lhs\", \"random\" (got "
                             "\"sobol\")"));
}
