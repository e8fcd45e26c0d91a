// `kjosim-cli study --emit slurm|parallel` and the refusals of `study-merge` (docs/cluster.md),
// run as a user runs them: the emitted scripts' #SBATCH lines and overrides, the Slurm scripts
// run task by task as Slurm runs them (SLURM_ARRAY_TASK_ID = the shard number) and merged to the
// unsharded study's bytes, the GNU Parallel script with a failing shard and --resume-failed,
// missing / duplicate / mismatched / corrupt shards refused by name, and a CLI without Qt.
// The real one-node Slurm cluster is tools/cluster-check.sh (a CI stage of tools/dev.sh test).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;

namespace {

using Result = kjosim::test::ProcessResult;
using kjosim::test::slurp;

const kjosim::test::CliFolder work("kjosim-emit-test", kjosim::test::cliProgram(),
                                   kjosim::test::kBundledProfilesOnly);

/// A short study: `members` members x the rho grid points of `duration_s` runs of the seated
/// extension.
std::string studyJson(const std::string& name = "emit test", long long members = 12,
                      double duration_s = 0.5, const std::string& rho_values = "[2, 4]") {
  return R"({"kind": "study", "name": ")" + name + R"(", "members": )" + std::to_string(members) +
         R"(, "seed": 3,
    "base": {"profile": "reference-adult",
             "trajectory": ")" +
         kjosim::test::bundledProfilesDir() + R"(/trajectories/seated-extension.json",
             "run": {"duration_s": )" +
         std::to_string(duration_s) + R"(, "theta0_deg": 90}},
    "variations": [{"field": "patient.body_mass_kg", "percent": 15, "distribution": "normal"},
                   {"field": "patient.knee_coulomb_Nm", "percent": 30}],
    "grid": [{"name": "rho", "values": )" +
         rho_values + R"(}], "envelope_bin_s": 0.05})";
}

const std::vector<std::string> kCompared = {"members.csv", "summary.json", "envelope.csv",
                                            "worst-session.json"};

void requireSameStudy(const fs::path& a, const fs::path& b) {
  for (const auto& f : kCompared) {
    INFO(f);
    REQUIRE(fs::exists(work.dir() / a / f));
    CHECK(slurp(work.dir() / a / f) == slurp(work.dir() / b / f));
  }
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("study --emit slurm: the array, the merge job, submit.sh and their #SBATCH lines",
          "[study-emit]") {
  work.write("s.json", studyJson());
  const Result r = work.cli(
      "study s.json --emit slurm --shards 4 --jobs 2 --out sl --sbatch partition=short "
      "--sbatch --time=02:00:00 --sbatch account=rehab --setup 'export KJOSIM_SITE=1'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(contains(r.out, "submit with: bash "));
  const std::string array = slurp(work.dir() / "sl" / "study.sbatch");
  const std::string merge = slurp(work.dir() / "sl" / "merge.sbatch");
  const std::string submit = slurp(work.dir() / "sl" / "submit.sh");
  CHECK(contains(array, "#SBATCH --array=1-4\n"));
  CHECK(contains(array, "#SBATCH --cpus-per-task=2\n"));
  CHECK(contains(array, "#SBATCH --time=02:00:00\n"));  // overridden: one --time line only
  CHECK_FALSE(contains(array, "#SBATCH --time=0-"));
  CHECK(contains(array, "#SBATCH --partition=short\n"));
  CHECK(contains(array, "#SBATCH --account=rehab\n"));
  CHECK(contains(
      array, "#SBATCH --output=" + (work.dir() / "sl").string() + "/logs/shard-%a-job%A.out\n"));
  CHECK(contains(array, "--shard \"${SLURM_ARRAY_TASK_ID}/4\""));
  CHECK(contains(array, "\nexport KJOSIM_SITE=1\n"));
  // The merge job shares the site's lines, not the array's time and cores.
  CHECK(contains(merge, "#SBATCH --partition=short\n"));
  CHECK(contains(merge, "#SBATCH --account=rehab\n"));
  CHECK(contains(merge, "#SBATCH --cpus-per-task=1\n"));
  CHECK(contains(merge, "#SBATCH --time=0-00:10:00\n"));
  CHECK(contains(merge, "study-merge \"${shards[@]}\""));
  CHECK(contains(submit, "--dependency=afterok:\"$array_id\""));
  CHECK(contains(submit, "echo \"array job: $array_id"));
  CHECK(contains(submit, "echo \"merge job: $merge_id"));
  CHECK((fs::status(work.dir() / "sl" / "submit.sh").permissions() & fs::perms::owner_exec) !=
        fs::perms::none);
  CHECK(fs::is_directory(work.dir() / "sl" / "logs"));  // Slurm does not make --output's folder
  for (const char* f : {"study.sbatch", "merge.sbatch", "submit.sh"}) {
    INFO(f);
    CHECK(work.sh(std::string("bash -n sl/") + f).code == 0);
  }
  // The time estimate: 10^5 members of 20 s (20 001 steps) in 10 shards on 1 core each:
  // 10^4 runs x 20 001 steps / 1e6 steps/s x 3 + 60 s = 660.03 s -> 12 minutes.
  work.write("big.json", studyJson("big", 100000, 20.0, "[2]"));
  REQUIRE(work.cli("study big.json --emit slurm --shards 10 --out big").code == 0);
  CHECK(contains(slurp(work.dir() / "big" / "study.sbatch"), "#SBATCH --time=0-00:12:00\n"));
  // On 4 cores each the estimate falls under the 5-minute floor.
  REQUIRE(work.cli("study big.json --emit slurm --shards 10 --jobs 4 --out big4").code == 0);
  CHECK(contains(slurp(work.dir() / "big4" / "study.sbatch"), "#SBATCH --time=0-00:05:00\n"));
}

TEST_CASE("study --emit slurm: the tasks run as Slurm runs them merge to the unsharded bytes",
          "[study-emit]") {
  work.write("s.json", studyJson());
  REQUIRE(work.cli("study s.json --out whole").code == 0);
  REQUIRE(work.cli("study s.json --emit slurm --shards 3 --out run").code == 0);
  for (int k = 1; k <= 3; ++k) {
    // What slurmd does for task K: runs the script with SLURM_ARRAY_TASK_ID=K in another
    // folder; no profile folder either: a task reads only the binary and study.json.
    const Result t = work.sh("cd / && SLURM_ARRAY_TASK_ID=" + std::to_string(k) +
                             " SLURM_CPUS_PER_TASK=1 KJOSIM_PROFILES_DIR=/nonexistent bash '" +
                             (work.dir() / "run").string() + "/study.sbatch'");
    INFO(t.err);
    REQUIRE(t.code == 0);
  }
  const Result m = work.sh("cd / && bash '" + (work.dir() / "run").string() + "/merge.sbatch'");
  INFO(m.err);
  REQUIRE(m.code == 0);
  requireSameStudy("run/merged", "whole");
  // The shards ran the emitted, self-contained study.json, which reads back to itself.
  CHECK(slurp(work.dir() / "run" / "study.json") == slurp(work.dir() / "whole" / "study.json"));
}

TEST_CASE("study --emit parallel: a failing shard halts, --resume-failed finishes the rest",
          "[study-emit]") {
  work.write("s.json", studyJson());
  REQUIRE(work.cli("study s.json --out whole").code == 0);
  const Result r = work.cli("study s.json --emit parallel --shards 4 --out par --hosts :");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(contains(r.out, "parallel --joblog \"$dir/parallel.joblog\" --halt now,fail=1"));
  CHECK(contains(r.out, "--sshlogin ':'"));
  CHECK(contains(r.out, "--shard {}/4 --jobs 1 --out \"$dir/shards/{}\" ::: $(seq 1 4)"));
  CHECK(work.sh("bash -n par/parallel.sh").code == 0);
  if (work.sh("command -v parallel").code != 0) {
    WARN(
        "GNU Parallel is not installed: the emitted script was not run (tools/cluster-check.sh "
        "installs it and runs it)");
    return;
  }
  std::ofstream(work.dir() / "par" / "shards" / "3");  // a file where shard 3's folder goes
  const Result failed = work.sh("bash par/parallel.sh");
  CHECK(failed.code != 0);
  CHECK_FALSE(fs::exists(work.dir() / "par" / "merged" / "summary.json"));
  fs::remove(work.dir() / "par" / "shards" / "3");
  const Result resumed = work.sh("bash par/parallel.sh --resume-failed");
  INFO(resumed.err);
  REQUIRE(resumed.code == 0);
  requireSameStudy("par/merged", "whole");
  // Every shard succeeded exactly once in the joblog (Seq, Host, ..., Exitval is column 7):
  // --resume-failed reran the failed and unfinished shards, not the finished ones.
  std::istringstream joblog(slurp(work.dir() / "par" / "parallel.joblog"));
  std::map<std::string, int> succeeded;
  std::string line;
  std::getline(joblog, line);
  while (std::getline(joblog, line)) {
    std::vector<std::string> cols;
    std::istringstream fields(line);
    for (std::string col; std::getline(fields, col, '\t');) cols.push_back(col);
    REQUIRE(cols.size() == 9);
    if (cols[6] == "0") ++succeeded[cols[0]];
  }
  CHECK(succeeded == std::map<std::string, int>{{"1", 1}, {"2", 1}, {"3", 1}, {"4", 1}});
}

TEST_CASE("study --emit: bad options are refused with exit 2", "[study-emit]") {
  work.write("s.json", studyJson());
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"--emit slurm --shards 0", "--shards: must be a number of shards from 1 to 24"},
      {"--emit slurm --shards 25", "--shards: must be a number of shards from 1 to 24"},
      {"--emit slurm",
       "--shards: must be a number of shards from 1 to 24 (the study's runs, at "
       "most 10000) (got 0)"},
      {"--emit pbs --shards 2", "--emit: pbs not in {slurm,parallel}"},
      {"--emit slurm --shards 2 --shard 1/2", "excludes"},
      {"--shards 2", "--shards requires --emit"},
      {"--emit slurm --shards 2 --hosts a,b", "--hosts: is for --emit parallel"},
      {"--emit parallel --shards 2 --sbatch time=1", "--sbatch: is for --emit slurm"},
      {"--emit slurm --shards 2 --sbatch =1", "--sbatch: must be KEY=VALUE"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const Result r = work.cli("study s.json --out bad-out " + c.args);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    CHECK_FALSE(fs::exists(work.dir() / "bad-out" / "study.sbatch"));
  }
}

TEST_CASE("study-merge refuses missing, duplicate, mismatched and corrupt shards, naming them",
          "[study-emit]") {
  work.write("s.json", studyJson());
  work.write("other.json", studyJson("another study"));
  REQUIRE(work.cli("study s.json --out whole").code == 0);
  for (int k = 1; k <= 4; ++k) {
    const std::string ks = std::to_string(k);
    REQUIRE(work.cli("study s.json --shard " + ks + "/4 --out m" + ks).code == 0);
  }
  REQUIRE(work.cli("study other.json --shard 2/4 --out other2").code == 0);
  REQUIRE(work.cli("study s.json --shard 2/3 --out third2").code == 0);
  REQUIRE(work.cli("study-merge m4 m2 m1 m3 --out merged").code == 0);
  requireSameStudy("merged", "whole");

  const auto refused = [](const std::string& dirs) {
    const Result r = work.cli("study-merge " + dirs + " --out refused");
    CHECK(r.code == 2);
    CHECK_FALSE(fs::exists(work.dir() / "refused" / "summary.json"));
    return r.err;
  };
  SECTION("missing shards are named") {
    const std::string err = refused("m1 m3");
    CHECK_THAT(err, Catch::Contains("shards 2/4, 4/4 are missing: 12 of 24 runs are in none of "
                                    "the folders (first: run 1)"));
  }
  SECTION("a shard given twice is named, with both folders") {
    const std::string err = refused("m1 m2 m3 m4 ./m2");
    CHECK_THAT(err, Catch::Contains("./m2: is shard 2/4 again (so is m2): run 1 appears twice"));
  }
  SECTION("a shard of another study, or of another split, is named") {
    CHECK_THAT(refused("m1 other2 m3 m4"),
               Catch::Contains("other2/study.json: is another study than m1/study.json "
                               "(\"another study\", not \"emit test\")"));
    CHECK_THAT(refused("m1 third2 m3 m4"),
               Catch::Contains("the folders are shards of different splits"));
  }
  SECTION("an unfinished shard (no summary.json) is named") {
    fs::remove(work.dir() / "m3" / "summary.json");
    CHECK_THAT(refused("m1 m2 m3 m4"),
               Catch::Contains("m3: is not a finished shard: summary.json is missing"));
  }
  SECTION("a garbled metric is found (strtod alone would read 0.0123x as 0.0123)") {
    std::string members = slurp(work.dir() / "m2" / "members.csv");
    // The first row's rms_error_rad (after run, member, grid, seed, 2 varied values, rho).
    std::size_t at = members.find('\n') + 1;
    for (int col = 0; col < 8; ++col) at = members.find(',', at) + 1;
    members.insert(members.find(',', at), "x");
    work.write("m2/members.csv", members);
    CHECK_THAT(refused("m1 m2 m3 m4"), Catch::Contains("m2/members.csv: is corrupt (shard 2/4)"));
  }
  SECTION("a cut file is found") {
    const std::string state = slurp(work.dir() / "m4" / "envelope-state.csv");
    work.write("m4/envelope-state.csv", state.substr(0, state.size() - 3));
    CHECK_THAT(refused("m1 m2 m3 m4"), Catch::Contains("m4/envelope-state.csv"));
    const std::string members = slurp(work.dir() / "m1" / "members.csv");
    work.write("m1/members.csv", members.substr(0, members.rfind('\n', members.size() - 2) + 1));
    CHECK_THAT(refused("m1 m2 m3 m4"),
               Catch::Contains("m1/members.csv: is corrupt (shard 1/4): it lacks 1 of the "
                               "shard's runs"));
  }
}

TEST_CASE("kjosim-cli links no Qt: a compute node needs no GUI libraries", "[study-emit]") {
  const Result r = work.sh("ldd '" + kjosim::test::cliProgram() + "'");
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK(contains(r.out, "libc.so"));  // ldd did list the libraries
  CHECK_FALSE(contains(r.out, "libQt"));
  CHECK_FALSE(contains(r.out, "libGL"));
}

/// The emitted Slurm scripts in `dir` hold no text of a hostile name (PWNED, " touch"): every
/// header line a comment with all six #SBATCH lines of the array, `bash -n` clean.
void requireCleanSlurmScripts(const std::string& dir) {
  for (const char* f : {"study.sbatch", "merge.sbatch", "submit.sh"}) {
    INFO(f);
    const std::string text = slurp(work.dir() / dir / f);
    // (The job name may keep "touch" as a word of letters; no command can come with it.)
    CHECK_FALSE(contains(text, " touch"));
    CHECK_FALSE(contains(text, "PWNED"));
    CHECK(work.sh("bash -n " + dir + "/" + f).code == 0);
  }
  const std::string array = slurp(work.dir() / dir / "study.sbatch");
  const std::string head = array.substr(0, array.find("\nset -euo pipefail\n"));
  std::istringstream lines(head);
  int sbatch_lines = 0;
  for (std::string line; std::getline(lines, line);) {
    INFO(line);
    CHECK(line.rfind('#', 0) == 0);
    if (line.rfind("#SBATCH ", 0) == 0) ++sbatch_lines;
    if (line.rfind("#SBATCH --job-name=", 0) == 0)
      CHECK(line.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789._-", 19) ==
            std::string::npos);
  }
  CHECK(sbatch_lines == 6);
}

TEST_CASE("study --emit: no text of the study file becomes a shell line (issue 22, item 1)",
          "[study-emit][hostile]") {
  // A collaborator's study whose name holds shell syntax: before the fix the name stood raw in
  // a `# Study "..."` comment of every script.
  work.write("n.json",
             studyJson(R"(x'; touch PWNED-q; ' \" $(touch PWNED-sub) `touch PWNED-bt` {=1=})"));
  const Result r = work.cli("study n.json --emit slurm --shards 2 --out inj");
  INFO(r.err);
  REQUIRE(r.code == 0);
  requireCleanSlurmScripts("inj");
  const Result t = work.sh("SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=1 bash inj/study.sbatch");
  INFO(t.err);
  CHECK(t.code == 0);
  for (const char* canary : {"PWNED-q", "PWNED-sub", "PWNED-bt"})
    CHECK_FALSE(fs::exists(work.dir() / canary));
  // The reported case: a newline in the name made `touch` a shell line and sbatch ignore every
  // #SBATCH line after it. The study file is refused (a name holds no control character), or,
  // if it is read, the scripts hold none of it.
  work.write("nl.json", studyJson(R"(x\ntouch PWNED-nl\n#\r\u2028)"));
  const Result nl = work.cli("study nl.json --emit slurm --shards 2 --out inj-nl");
  INFO(nl.err);
  if (nl.code == 0) {
    requireCleanSlurmScripts("inj-nl");
    CHECK(work.sh("SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=1 bash inj-nl/study.sbatch").code ==
          0);
  } else {
    CHECK(nl.code == 2);
    CHECK_FALSE(fs::exists(work.dir() / "inj-nl"));
  }
  CHECK_FALSE(fs::exists(work.dir() / "PWNED-nl"));
}

TEST_CASE("study --emit: paths and values a script cannot hold literally are refused first",
          "[study-emit][hostile]") {
  work.write("s.json", studyJson());
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      // GNU Parallel would run the Perl in {= =} when parallel.sh ran (item 2).
      {R"(--emit parallel --shards 2 --out './pp{=system("touch PWNED")=}')",
       "--out: holds '{' at character"},
      {"--emit parallel --shards 2 --out 'pp{}'", "GNU Parallel reads '{' and '}'"},
      {"--emit parallel --shards 2 --out pp --cli '/opt/k{}/kjosim-cli'", "--cli: holds '{'"},
      {"--emit parallel --shards 2 --out pp --hosts 'a{=1=}'", "--hosts: holds '{'"},
      {"--emit slurm --shards 2 --out \"$(printf 'nl\\nx')\"",
       "--out: holds a line feed (U+000A) at character"},
      {"--emit parallel --shards 2 --out \"$(printf 'cr\\rx')\"", "a carriage return (U+000D)"},
      {"--emit slurm --shards 2 --out \"$(printf 'bidi\\342\\200\\256x')\"",
       "a bidi control (U+202E)"},
      {"--emit slurm --shards 2 --out 'with space'",
       "an #SBATCH --output line cannot hold it (choose a folder without white space"},
      {"--emit slurm --shards 2 --out 'pct%j'", "--out: holds '%' at character"},
      // --sbatch KEY alone: only for sbatch's flags (item 11).
      {"--emit slurm --shards 2 --out sb --sbatch partition",
       "--partition needs a value: write --sbatch partition=VALUE"},
      {"--emit slurm --shards 2 --out sb --sbatch 'part ition=x'", "--sbatch: must be KEY=VALUE"},
      {"--emit slurm --shards 2 --out sb --sbatch \"$(printf 'comment=a\\rb')\"",
       "--sbatch: must be KEY=VALUE"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const Result r = work.cli("study s.json " + c.args);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.message));
  }
  // Refused before anything is written: no folder, no study.json, no script.
  for (const char* dir : {"pp{}", "with space", "pct%j", "sb"}) {
    INFO(dir);
    CHECK_FALSE(fs::exists(work.dir() / dir));
  }
  CHECK_FALSE(fs::exists(work.dir() / "PWNED"));
  // A flag of sbatch's goes without a value; a path with braces is fine for Slurm.
  const Result flag =
      work.cli("study s.json --emit slurm --shards 2 --out 'fl{a}g' --sbatch exclusive");
  INFO(flag.err);
  REQUIRE(flag.code == 0);
  CHECK(contains(slurp(work.dir() / "fl{a}g" / "study.sbatch"), "\n#SBATCH --exclusive\n"));
}
