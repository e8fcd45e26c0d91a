// kjosim-cli and a session's external_torque: `run --session` applies the rows (a run pushed live,
// as the GUI's engine thread does between two steps, and the CLI run of the session holding its
// record give the same CSV bytes, tau_ext_Nm included, and the same metrics), and `validate`
// names each broken rule of a bad file in words.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/signals.h"
#include "engine/run/simulator.h"
#include "engine/run/suggestions.h"

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;
using namespace kjosim;

using kjosim::test::slurp;

namespace {
const kjosim::test::CliFolder work("kjosim-cli-external-torque", kjosim::test::cliProgram(), "",
                                   kjosim::test::CliFolder::UserDir::Private);

/// The values of one column of a CSV text, by its header name.
std::vector<double> column(const std::string& csv, const std::string& name) {
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> header;
  std::istringstream cells(line);
  for (std::string c; std::getline(cells, c, ',');) header.push_back(c);
  const auto at = std::find(header.begin(), header.end(), name) - header.begin();
  REQUIRE(static_cast<std::size_t>(at) < header.size());
  std::vector<double> out;
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    std::string c;
    for (long k = 0; k <= at; ++k) std::getline(row, c, ',');
    out.push_back(std::stod(c));
  }
  return out;
}

std::string withoutWallTime(const std::string& metrics) {
  return std::regex_replace(metrics, std::regex("\"wall_time_s\":[^,}]*,?"), "");
}

std::string session(const std::string& rows) {
  return "{\"kind\": \"session\", \"profile\": \"reference-adult\", \"trajectory\": {\"type\": "
         "\"sinusoid\"}, \"run\": {\"duration_s\": 2}, \"external_torque\": " +
         rows + "}\n";
}
}  // namespace

TEST_CASE("kjosim-cli run --session replays a live push bit for bit, tau_ext_Nm in the CSV",
          "[cli][external_torque]") {
  const fs::path& dir = work.dir();
  Scenario sc;
  Problems problems;
  sc.profile = *loadProfile(kjosim::test::bundledProfilesDir() + "/reference-adult.json", problems);
  REQUIRE(problems.empty());
  sc.run.duration_s = 3.0;

  Simulation live(sc);
  const LegGeometry leg = legGeometry(sc.profile);
  std::string live_csv = csvHeader(live.regressorSize());
  while (live.advance()) {
    appendCsvRow(live_csv, live.sample(), live.regressorSize());
    const long long n = live.stepsDone();
    if (n >= 400 && n < 800) {  // a drag 20 cm ahead of the ankle in flexion, following the leg
      const double theta = live.sample().theta_rad;
      const SagittalPoint a = anklePoint(leg, theta);
      live.setDragPointer(
          SagittalPoint{a.x_m - 0.2 * std::sin(theta), a.y_m - 0.2 * std::cos(theta)});
    }
    if (n == 800) live.setDragPointer(std::nullopt);
    if (n == 1200) live.startSpasm(false);
    if (n == 2000) live.setEffort(Effort::Helps, 3.0);
    if (n == 2500) live.setEffort(Effort::None, 0.0);
  }
  REQUIRE_FALSE(live.fault());
  Scenario saved = sc;
  saved.external_torque = live.appliedExternalTorque();
  std::string err;
  REQUIRE(writeFileAtomically((dir / "pushed.json").string(), sessionToJson(saved), &err));

  const kjosim::test::ProcessResult r = work.cli("run --session pushed.json --out run.csv");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string cli_csv = slurp(dir / "run.csv");
  CHECK(cli_csv == live_csv);
  CHECK(withoutWallTime(r.out) ==
        withoutWallTime(metricsToJsonWithSuggestions(live.metrics(), saved, 0.0) + "\n"));

  // tau_ext_Nm read back: the drag flexes, the extensor spasm extends, the help, then nothing.
  const std::vector<double> tau = column(cli_csv, signalSpec(Signal::ExternalTorque).column);
  REQUIRE(tau.size() == 3001);
  CHECK(tau[399] == 0.0);
  CHECK(tau[450] > 0.0);
  CHECK(tau[800] == 0.0);
  CHECK(tau[1300] < 0.0);
  CHECK(std::fabs(tau[2200]) == 3.0);
  CHECK(tau[2500] == 0.0);

  // Without the pushes the CLI run differs (the comparison is not vacuous).
  REQUIRE(writeFileAtomically((dir / "plain.json").string(), sessionToJson(sc), &err));
  REQUIRE(work.cli("run --session plain.json --out plain.csv").code == 0);
  const std::vector<double> none = column(slurp(dir / "plain.csv"), "tau_ext_Nm");
  CHECK(std::all_of(none.begin(), none.end(), [](double v) { return v == 0.0; }));
  CHECK(slurp(dir / "plain.csv") != live_csv);
}

TEST_CASE("kjosim-cli validate says what is wrong with a session's external_torque",
          "[cli][external_torque]") {
  const fs::path& dir = work.dir();
  auto messages = [&](const std::string& name, const std::string& text) {
    std::string err;
    REQUIRE(writeFileAtomically((dir / name).string(), text, &err));
    const kjosim::test::ProcessResult r = work.cli("validate " + name);
    CHECK(r.code == 2);
    return r.err;
  };
  CHECK_THAT(messages("nan.json", session("[[0.5, NaN]]")),
             Catch::Contains("nan.json: is not valid JSON"));
  CHECK_THAT(
      messages("order.json", session("[[1, 5], [0.5, 0]]")),
      Catch::Contains("order.json: external_torque[1]: t_s must be later than the "
                      "previous row's (each row holds until the next) (got 0.5 s after 1 s)"));
  CHECK_THAT(messages("late.json", session("[[2.5, 5]]")),
             Catch::Contains("late.json: external_torque[0]: t_s must be within the run, 0 to 2 s "
                             "(got 2.5 s)"));
  CHECK_THAT(messages("big.json", session("[[1, 500]]")),
             Catch::Contains("big.json: external_torque[0]: torque_Nm must be a finite number "
                             "from -150 to 150 N m (got 500 N m)"));
  CHECK_THAT(messages("text.json", session("[[1, \"five\"]]")),
             Catch::Contains("text.json: external_torque[0]: each row must be [t_s, torque_Nm], "
                             "two numbers (got [1,\"five\"])"));
  CHECK_THAT(messages("object.json", session("{\"t_s\": 1}")),
             Catch::Contains("object.json: external_torque: must be a list of [t_s, torque_Nm]"));
  // One row over the count cap: refused whole, in one line.
  std::string over = "[";
  for (std::size_t i = 0; i <= kMaxExternalTorqueRows; ++i) over += i ? ",[0,0]" : "[0,0]";
  const std::string over_err = messages("over.json", session(over + "]"));
  CHECK(over_err ==
        "over.json: external_torque: 200001 rows; a session holds at most 200000 (200 "
        "s of a drag recorded at 1 kHz)\n");
  // 3 million rows do not fit the 10 MiB a file may hold: refused before parsing.
  std::string huge = "[";
  for (int i = 0; i < 3000000; ++i) huge += i ? ",[0,0]" : "[0,0]";
  CHECK_THAT(
      messages("huge.json", session(huge + "]")),
      Catch::Contains("huge.json: is larger than 10 MiB; input files are limited to 10 MiB"));
  CHECK(work.cli("validate " + std::string("ok.json"), "").code != 0);  // absent: not ok
  std::string err;
  REQUIRE(writeFileAtomically((dir / "ok.json").string(), session("[[0.5, 5], [1, 0]]"), &err));
  CHECK(work.cli("validate ok.json").code == 0);
}
