// kjosim-cli run --session applies a session's controller_changes: a run whose gains were changed
// live (as the GUI's engine thread does, between two steps) and the CLI run of the session that
// records those changes give byte-identical CSV files.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/simulator.h"

namespace fs = std::filesystem;
using namespace kjosim;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}
}  // namespace

TEST_CASE("kjosim-cli run --session replays recorded live changes bit for bit", "[cli][changes]") {
  char tmpl[] = "/tmp/kjosim-cli-changes-XXXXXX";
  REQUIRE(mkdtemp(tmpl) != nullptr);
  const fs::path dir(tmpl);
  Problems problems;
  auto profile =
      loadProfile(std::string(KJOSIM_TEST_PROFILES_DIR) + "/spastic-adult.json", problems);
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

  const std::string cmd =
      "cd '" + dir.string() + "' && KJOSIM_USER_DIR='" + (dir / "user").string() +
      "' '" KJOSIM_CLI "' run --session s.json --out run.csv >out.txt 2>err.txt";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  INFO(slurp(dir / "err.txt"));
  REQUIRE(WEXITSTATUS(status) == 0);
  const std::string cli_csv = slurp(dir / "run.csv");
  CHECK(cli_csv.size() == live_csv.size());
  CHECK(cli_csv == live_csv);

  // Without the changes the CLI run differs (the comparison is not vacuous).
  session.controller_changes.clear();
  REQUIRE(writeFileAtomically((dir / "plain.json").string(), sessionToJson(session), &err));
  const std::string plain =
      "cd '" + dir.string() + "' && KJOSIM_USER_DIR='" + (dir / "user").string() +
      "' '" KJOSIM_CLI "' run --session plain.json --out plain.csv >/dev/null 2>&1";
  REQUIRE(std::system(plain.c_str()) == 0);
  CHECK(slurp(dir / "plain.csv") != live_csv);
  fs::remove_all(dir);
}
