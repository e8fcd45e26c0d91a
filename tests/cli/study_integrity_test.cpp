// Hostile and failing cases of `kjosim-cli study` and `study-merge` (issue 22, items 5, 6 and
// the study parts of 11; docs/studies.md, docs/cluster.md): a study folder is written whole or
// not at all (an injected write failure leaves the old study byte-identical, or nothing), a
// folder that is not a study's is never replaced, a cut or edited shard file is refused by
// name, --out of a merge cannot be an input, and the bad --export-member, --shard and grid
// values are refused.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;

namespace {

using Result = kjosim::test::ProcessResult;
using kjosim::test::slurp;

const kjosim::test::CliFolder work("kjosim-integrity-test", kjosim::test::cliProgram(),
                                   kjosim::test::kBundledProfilesOnly);

/// 10 members x 2 rho values of 0.5 s runs: 20 runs, 10 bins, so envelope-state.csv has
/// about 60 lines.
std::string studyJson(long long seed = 5, const std::string& grid = R"([{"name": "rho",
    "values": [2, 4]}])") {
  return R"({"kind": "study", "name": "integrity test", "members": 10, "seed": )" +
         std::to_string(seed) + R"(,
    "base": {"profile": "reference-adult",
             "trajectory": ")" +
         kjosim::test::bundledProfilesDir() + R"(/trajectories/seated-extension.json",
             "run": {"duration_s": 0.5, "theta0_deg": 90}},
    "variations": [{"field": "patient.body_mass_kg", "percent": 15},
                   {"field": "patient.knee_coulomb_Nm", "percent": 30}],
    "grid": )" +
         grid + R"(, "envelope_bin_s": 0.05})";
}

/// Every file of a folder by name, with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(work.dir() / dir))
    out[e.path().filename().string()] = slurp(e.path());
  return out;
}

/// Names in the work folder that start with ".NAME." (the temporaries of a folder write).
std::vector<std::string> leftovers(const std::string& name) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(work.dir())) {
    const std::string f = e.path().filename().string();
    if (f.rfind("." + name + ".", 0) == 0) out.push_back(f);
  }
  return out;
}

std::string lines(const std::string& text, std::size_t from, std::size_t count) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < from; ++i) at = text.find('\n', at) + 1;
  std::size_t end = at;
  for (std::size_t i = 0; i < count; ++i) end = text.find('\n', end) + 1;
  return text.substr(at, end - at);
}

}  // namespace

TEST_CASE("a failed write over a complete study leaves it byte-identical", "[study-integrity]") {
  work.write("a.json", studyJson(5));
  work.write("b.json", studyJson(6));  // another population: every file would differ
  REQUIRE(work.cli("study a.json --out old").code == 0);
  const auto before = snapshot("old");
  REQUIRE(before.count("summary.json"));
  REQUIRE(before.count("manifest.json"));
  // Part-way (members.csv, the second file), the last study file and the manifest itself.
  for (const std::string fault : {"members.csv:100", "summary.json:10", "manifest.json:5"}) {
    INFO(fault);
    const Result r = work.cli("study b.json --out old", "KJOSIM_TEST_FAIL_WRITE=" + fault);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("old: cannot be written (" +
                                      fault.substr(0, fault.find(':')) + ": write failed"));
    CHECK_THAT(r.err, Catch::Contains("nothing was changed"));
    CHECK(snapshot("old") == before);
    CHECK(leftovers("old").empty());
  }
  // Without the fault the new study replaces the old one whole.
  REQUIRE(work.cli("study b.json --out old").code == 0);
  CHECK(snapshot("old").at("members.csv") != before.at("members.csv"));
  CHECK(leftovers("old").empty());
}

TEST_CASE("a failed write into a new folder, or of a merge, leaves nothing", "[study-integrity]") {
  work.write("a.json", studyJson(5));
  const Result r = work.cli("study a.json --out fresh", "KJOSIM_TEST_FAIL_WRITE=envelope.csv:50");
  CHECK(r.code == 2);
  CHECK_FALSE(fs::exists(work.dir() / "fresh"));
  CHECK(leftovers("fresh").empty());

  for (int k = 1; k <= 2; ++k) {
    const std::string ks = std::to_string(k);
    REQUIRE(work.cli("study a.json --shard " + ks + "/2 --out s" + ks).code == 0);
  }
  const Result m =
      work.cli("study-merge s1 s2 --out merged", "KJOSIM_TEST_FAIL_WRITE=summary.json:10");
  CHECK(m.code == 2);
  CHECK_FALSE(fs::exists(work.dir() / "merged"));
  CHECK(leftovers("merged").empty());
  REQUIRE(work.cli("study-merge s1 s2 --out merged").code == 0);
  CHECK(fs::exists(work.dir() / "merged" / "manifest.json"));
}

TEST_CASE("a new study replaces the old folder whole: no stale member-ID.json",
          "[study-integrity]") {
  work.write("a.json", studyJson(5));
  REQUIRE(work.cli("study a.json --out st").code == 0);
  REQUIRE(work.cli("study a.json --export-member 17 --out st").code == 0);
  REQUIRE(fs::exists(work.dir() / "st" / "member-17.json"));
  REQUIRE(work.cli("study a.json --out st").code == 0);
  CHECK_FALSE(fs::exists(work.dir() / "st" / "member-17.json"));
  std::set<std::string> names;
  for (const auto& [name, text] : snapshot("st")) names.insert(name);
  CHECK(names == std::set<std::string>{"envelope-state.csv", "envelope.csv", "manifest.json",
                                       "members.csv", "study.json", "summary.json",
                                       "worst-session.json"});
}

TEST_CASE("a folder that is not a study folder is never replaced", "[study-integrity]") {
  work.write("a.json", studyJson(5));
  fs::create_directory(work.dir() / "home");
  work.write("home/notes.txt", "my notes\n");
  const Result r = work.cli("study a.json --out home");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("home: is not a kjosim study folder: it holds notes.txt"));
  CHECK(slurp(work.dir() / "home" / "notes.txt") == "my notes\n");
  CHECK_FALSE(fs::exists(work.dir() / "home" / "summary.json"));
  // A subfolder makes it not a study folder either; so does a link in its place.
  fs::create_directories(work.dir() / "withsub" / "data");
  CHECK_THAT(work.cli("study a.json --out withsub").err,
             Catch::Contains("withsub: is not a kjosim study folder: it holds data/"));
  fs::create_directory(work.dir() / "real");
  fs::create_directory_symlink("real", work.dir() / "link");
  CHECK_THAT(work.cli("study a.json --out link").err, Catch::Contains("link: is a symbolic link"));
  CHECK(fs::is_empty(work.dir() / "real"));
  // The merge is refused the same way, and an empty folder is fine.
  REQUIRE(work.cli("study a.json --out whole").code == 0);
  CHECK_THAT(work.cli("study-merge whole --out home").err,
             Catch::Contains("home: is not a kjosim study folder"));
  // A missing parent is found before the study runs, not after.
  CHECK_THAT(work.cli("study a.json --out nosuch/out").err,
             Catch::Contains("nosuch/out: cannot be made: its folder"));
  fs::create_directory(work.dir() / "empty");
  CHECK(work.cli("study a.json --out empty").code == 0);
  CHECK(fs::exists(work.dir() / "empty" / "summary.json"));
}

TEST_CASE("study-merge refuses a cut or edited shard file, naming it and the shard",
          "[study-integrity]") {
  work.write("a.json", studyJson(5));
  for (int k = 1; k <= 4; ++k) {
    const std::string ks = std::to_string(k);
    REQUIRE(work.cli("study a.json --shard " + ks + "/4 --out p" + ks).code == 0);
  }
  REQUIRE(work.cli("study-merge p1 p2 p3 p4 --out ok").code == 0);
  const std::string state = slurp(work.dir() / "p4" / "envelope-state.csv");
  const auto total = std::count(state.begin(), state.end(), '\n');
  REQUIRE(total > 21);
  const auto refused = [](const std::string& out) {
    const Result r = work.cli("study-merge p1 p2 p3 p4 --out " + out);
    CHECK(r.code == 2);
    CHECK_FALSE(fs::exists(work.dir() / out));
    return r.err;
  };
  SECTION("head -n 20 of envelope-state.csv (it still reads as a valid envelope)") {
    work.write("p4/envelope-state.csv", lines(state, 0, 20));
    CHECK_THAT(refused("cut"),
               Catch::Contains("p4/envelope-state.csv: has 20 lines but the shard "
                               "wrote " +
                               std::to_string(total) + " (cut or edited file); rerun shard 4/4"));
  }
  SECTION("one line deleted") {
    work.write("p4/envelope-state.csv", lines(state, 0, 5) + lines(state, 6, total - 6));
    CHECK_THAT(refused("deleted"),
               Catch::Contains("p4/envelope-state.csv: has " + std::to_string(total - 1) +
                               " lines but the shard wrote " + std::to_string(total)));
  }
  SECTION("a count moved to the next cell: same lines and bytes, still a valid envelope") {
    // The last cell "C:N" of a row becomes "C+1:N" (same digits): the row still sums to its
    // count and reads back to the same text, so only the checksum can tell.
    std::string edited = state;
    bool done = false;
    for (std::size_t at = state.find('\n') + 1; !done && at < state.size();) {
      const std::size_t end = state.find('\n', at);
      std::size_t cell = state.rfind(',', end) + 1;
      if (const std::size_t space = state.rfind(' ', end);
          space != std::string::npos && space >= at && space + 1 > cell)
        cell = space + 1;
      const std::size_t colon = state.find(':', cell);
      if (state[colon - 1] < '9' && std::stoi(state.substr(cell, colon - cell)) < 200) {
        edited[colon - 1] = static_cast<char>(state[colon - 1] + 1);
        done = true;
      }
      at = end + 1;
    }
    REQUIRE(done);
    work.write("p4/envelope-state.csv", edited);
    CHECK_THAT(refused("edited"),
               Catch::Contains("p4/envelope-state.csv: is not the file the shard wrote: its "
                               "checksum (FNV-1a 64) differs (edited file); rerun shard 4/4"));
  }
  SECTION("a shard without its manifest (written last) is unfinished") {
    fs::remove(work.dir() / "p2" / "manifest.json");
    CHECK_THAT(refused("nomanifest"),
               Catch::Contains("p2: is not a finished shard: manifest.json is missing"));
  }
  SECTION("a cut envelope.csv, which the merge does not read, is found too") {
    const std::string env = slurp(work.dir() / "p3" / "envelope.csv");
    work.write("p3/envelope.csv", lines(env, 0, 3));
    CHECK_THAT(refused("envcut"), Catch::Contains("p3/envelope.csv: has 3 lines but the shard"));
  }
}

TEST_CASE("study-merge --out may not be, be inside or hold an input folder", "[study-integrity]") {
  work.write("a.json", studyJson(5));
  for (int k = 1; k <= 2; ++k) {
    const std::string ks = std::to_string(k);
    REQUIRE(work.cli("study a.json --shard " + ks + "/2 --out q" + ks).code == 0);
  }
  const auto before = snapshot("q1");
  for (const auto& [out, what] : std::vector<std::pair<std::string, std::string>>{
           {"q1", "q1 is the input folder q1"},
           {"./q1/", "./q1/ is the input folder q1"},
           {"q1/merged", "q1/merged is inside the input folder q1"},
           {"../" + work.dir().filename().string(),
            "../" + work.dir().filename().string() + " holds the input folder q1"}}) {
    INFO(out);
    const Result r = work.cli("study-merge q1 q2 --out " + out);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("--out: " + what));
    CHECK(snapshot("q1") == before);
  }
}

TEST_CASE("--export-member, --shard and grid values out of their rules are refused",
          "[study-integrity]") {
  work.write("a.json", studyJson(5));
  struct Case {
    std::string args, message;
  };
  for (const auto& c : std::vector<Case>{
           {"--export-member -1", "--export-member: must be a run from 0 to 19 (got -1)"},
           {"--export-member 20", "--export-member: must be a run from 0 to 19 (got 20)"},
           {"--export-member 3 --shard 1/2", "--export-member: cannot be combined with --shard"},
           {"--shard 21/21", "--shard: N must be at most the study's 20 runs"},
           {"--shard 2/21", "--shard: N must be at most the study's 20 runs"},
       }) {
    INFO(c.args);
    const Result r = work.cli("study a.json --out refused " + c.args);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    CHECK_FALSE(fs::exists(work.dir() / "refused"));
  }
  work.write("dup.json", studyJson(5, R"([{"name": "rho", "values": [1, 1]}])"));
  Result r = work.cli("study dup.json --out refused");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("dup.json: grid[0].values[1]: value 1 of rho appears twice"));
  work.write("dup2.json",
             studyJson(5, R"([{"name": "switching", "values": ["sat", "pseudo", "sat"]}])"));
  r = work.cli("validate dup2.json");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("grid[0].values[2]: value \"sat\" of switching appears twice"));
}
