// kjosim-cli run --session applies a session's controller_changes: a run whose gains were changed
// live (as the GUI's engine thread does, between two steps) and the CLI run of the session that
// records those changes give byte-identical CSV files.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/simulator.h"

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;
using namespace kjosim;

using kjosim::test::slurp;

namespace {
const kjosim::test::CliFolder work("kjosim-cli-changes", kjosim::test::cliProgram(), "",
                                   kjosim::test::CliFolder::UserDir::Private);
}  // namespace

TEST_CASE("kjosim-cli run --session replays recorded live changes bit for bit", "[cli][changes]") {
  const fs::path& dir = work.dir();
  Problems problems;
  auto profile = loadProfile(kjosim::test::bundledProfilesDir() + "/spastic-adult.json", problems);
  REQUIRE(profile);
  Scenario sc;
  sc.profile = *profile;
  sc.controller.switching = SwitchingFunction::Tanh;
  sc.run.duration_s = 4.0;

  // The live run: changes at 0.9 s, 2.05 s and 3.3 s, applied between two steps.
  Simulation live(sc);
  std::string live_csv = csvHeader(live.regressorSize());
  while (live.advance()) {
    appendCsvRow(live_csv, live.sample(), live.regressorSize());
    const long long n = live.stepsDone();
    if (n == 900) REQUIRE(live.applyControllerChanges({{0, "k", 1.5, {}}}) == "");
    if (n == 2050)
      REQUIRE(live.applyControllerChanges({{0, "gamma", 5.0, {}}, {0, "phi", 0.02, {}}}) == "");
    if (n == 3300) REQUIRE(live.applyControllerChanges({{0, "switching", 0, "sat"}}) == "");
  }
  REQUIRE_FALSE(live.fault());
  Scenario session = sc;
  session.controller_changes = live.appliedChanges();
  std::string err;
  REQUIRE(writeFileAtomically((dir / "s.json").string(), sessionToJson(session), &err));

  const kjosim::test::ProcessResult r = work.cli("run --session s.json --out run.csv");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string cli_csv = slurp(dir / "run.csv");
  CHECK(cli_csv.size() == live_csv.size());
  CHECK(cli_csv == live_csv);

  // Without the changes the CLI run differs (the comparison is not vacuous).
  session.controller_changes.clear();
  REQUIRE(writeFileAtomically((dir / "plain.json").string(), sessionToJson(session), &err));
  REQUIRE(work.cli("run --session plain.json --out plain.csv").code == 0);
  CHECK(slurp(dir / "plain.csv") != live_csv);
  fs::remove_all(dir);
}
