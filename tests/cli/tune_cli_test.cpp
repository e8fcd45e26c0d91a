// `kjosim-cli tune` as a user runs it: the tuned session (run again by `kjosim-cli run`) and its
// report beside it, the same bytes at --jobs 1 and 2, bad input refused (exit 2, nothing
// written) with clear messages, an impossible target (exit 4, the best set written), Ctrl-C a
// clean cancel that writes nothing (exit 130). Short sessions (4 s) and small budgets.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;

namespace {

using Result = kjosim::test::ProcessResult;
using kjosim::test::slurp;

const std::string& kEnv = kjosim::test::kBundledProfilesOnly;
const kjosim::test::CliFolder work("kjosim-tune-test", kjosim::test::cliProgram(), kEnv);

/// A 4 s session of the reference adult on the paper sinusoid (the paper's gains).
void writeShortSession() {
  std::ofstream(work.dir() / "short.json")
      << R"({"kind": "session", "profile": "reference-adult", "trajectory": ")" +
             kjosim::test::bundledProfilesDir() +
             R"(/trajectories/paper-sinusoid.json", "run": {"duration_s": 4}})";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("tune: writes a tuned session that run reads, and its report; same bytes at any --jobs",
          "[tune-cli]") {
  writeShortSession();
  const std::string common = "tune --session short.json --budget 40 --long-session 8 ";
  const Result a = work.cli(common + "--jobs 1 --out a.json");
  INFO(a.err);
  INFO(a.out);
  REQUIRE(a.code == 0);
  CHECK(contains(a.out, "Tuned: RMS error after start-up"));
  CHECK(contains(a.out, "wrote a.json and a.report.json"));
  CHECK(a.err.empty());  // no progress line: stderr is not a terminal
  const Result b = work.cli(common + "--jobs 2 --out b.json");
  REQUIRE(b.code == 0);
  CHECK(slurp(work.dir() / "a.json") == slurp(work.dir() / "b.json"));

  const auto session = nlohmann::json::parse(slurp(work.dir() / "a.json"));
  CHECK(session["kind"] == "session");
  const auto report = nlohmann::json::parse(slurp(work.dir() / "a.report.json"));
  CHECK(report["kind"] == "tune_report");
  CHECK(report["session_file"] == "a.json");
  CHECK(report["target_met"] == true);
  CHECK(report["seed"] == 1);
  CHECK(report["variations"] == "table-uncertainty");
  CHECK(report["box"].size() == 8);
  CHECK(report["after"]["controller"] == session["controller"]);
  CHECK(report["constraints"].size() == 20);  // 5 limits x (nominal, robust, variations, long)
  for (const auto& c : report["constraints"]) CHECK(c["ok"] == true);
  // Everything but the wall time is the same at both thread counts.
  auto b_report = nlohmann::json::parse(slurp(work.dir() / "b.report.json"));
  auto a_report = report;
  a_report.erase("wall_s");
  b_report.erase("wall_s");
  b_report["session_file"] = "a.json";
  CHECK(a_report == b_report);

  // kjosim-cli run on the tuned session: the tuner's nominal figures are that run's.
  const Result run = work.cli("run --session a.json");
  REQUIRE(run.code == 0);
  const auto metrics = nlohmann::json::parse(run.out);
  CHECK(metrics["verdict"] == "ok");
  CHECK(report["after"]["figures"]["verdict"] == "ok");
}

TEST_CASE("tune: bad input is refused with exit 2 and nothing written", "[tune-cli]") {
  writeShortSession();
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--budget 0", "the budget must be at least 1 candidate (got 0)"},
      {"--param rhoo=1:10", "parameter \"rhoo\": unknown (did you mean \"rho\"?)"},
      {"--param rho=10:1", "parameter \"rho\": the low bound must be below the high bound"},
      {"--param rho=1", "--param rho=1: must be KEY=LOW:HIGH with two numbers"},
      {"--param eta=0:1", "parameter \"eta\": a log-scaled bound must be > 0"},
      {"--fix Mbar --fix rho --fix k --fix gamma --fix eta --fix mu --fix lambda --fix beta",
       "nothing to tune: the box of parameters is empty"},
      {"--fix Kp", "--fix Kp: not in the box"},
      {"--target-deg 0", "the target RMS error must be > 0 deg"},
      {"--variations yesterday", "unknown variation set \"yesterday\""},
      {"--controller fuzzy", "--controller: must be"},
  };
  for (const Case& c : cases) {
    const Result r = work.cli("tune --session short.json " + c.args + " --out bad.json");
    INFO(c.args);
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(contains(r.err, c.message));
    CHECK_FALSE(fs::exists(work.dir() / "bad.json"));
    CHECK_FALSE(fs::exists(work.dir() / "bad.report.json"));
  }
  const Result no_dir = work.cli("tune --session short.json --out nowhere/t.json");
  CHECK(no_dir.code == 2);
  CHECK(contains(no_dir.err, "folder nowhere does not exist"));
  // Issue 22, item 11: the report's path a folder was found only after the session had been
  // written; both are checked before tuning now.
  fs::create_directories(work.dir() / "dirrep.report.json");
  const Result report_dir = work.cli("tune --session short.json --budget 2 --out dirrep.json");
  CHECK(report_dir.code == 2);
  CHECK(contains(report_dir.err, "its report dirrep.report.json would go where a folder is"));
  CHECK_FALSE(fs::exists(work.dir() / "dirrep.json"));
  const Result no_out = work.cli("tune --session short.json");
  CHECK(no_out.code == 2);
  CHECK(contains(no_out.err, "--out is required"));
  // The help names the exit codes.
  const Result help = work.cli("tune --help");
  CHECK(help.code == 0);
  CHECK(contains(help.out, "Exit 0 tuned; 4 target or a check missed"));
}

TEST_CASE("tune: an impossible target exits 4 with the best set written and a clear message",
          "[tune-cli]") {
  writeShortSession();
  const Result r = work.cli(
      "tune --session short.json --budget 5 --target-deg 0.000001 --long-session 0 --variations "
      "none --out best.json");
  INFO(r.err);
  CHECK(r.code == 4);
  CHECK((contains(r.out, "Target not met") || contains(r.out, "No set found")));
  REQUIRE(fs::exists(work.dir() / "best.json"));
  const auto report = nlohmann::json::parse(slurp(work.dir() / "best.report.json"));
  CHECK(report["target_met"] == false);
  CHECK(report["stopped_because"] == "budget");
  CHECK(report["candidates"] == 5);
  CHECK(work.cli("run --session best.json").code == 0);
}

TEST_CASE("tune: Ctrl-C cancels cleanly, exit 130, nothing written", "[tune-cli]") {
  writeShortSession();
  const Result r = kjosim::test::runShell(
      work.dir(), "{ " + kEnv + "'" + kjosim::test::cliProgram() +
                      "' tune --session short.json --budget 100000 --target-deg 0.000001 "
                      "--out cancelled.json & pid=$!; sleep 1; kill -INT $pid; wait $pid; }");
  INFO(r.err);
  CHECK(r.code == 130);
  CHECK(contains(r.err, "tuning cancelled after"));
  CHECK(contains(r.err, "nothing written to cancelled.json"));
  CHECK_FALSE(fs::exists(work.dir() / "cancelled.json"));
  CHECK_FALSE(fs::exists(work.dir() / "cancelled.report.json"));
}

TEST_CASE("tune --device: tunes on the device's loop, the tuned session carries the device",
          "[tune-cli]") {
  // 8 s: the typical device's 3 s approach, then 5 s of the exercise judged.
  std::ofstream(work.dir() / "short8.json")
      << R"({"kind": "session", "profile": "reference-adult", "trajectory": ")" +
             kjosim::test::bundledProfilesDir() +
             R"(/trajectories/paper-sinusoid.json", "run": {"duration_s": 8}})";
  const Result r = work.cli(
      "tune --session short8.json --device typical --budget 3 --long-session 0 --variations none "
      "--out dev.json");
  INFO(r.err);
  INFO(r.out);
  REQUIRE((r.code == 0 || r.code == 4));  // written either way; the figures say which
  const auto session = nlohmann::json::parse(slurp(work.dir() / "dev.json"));
  CHECK(session["profile"]["sensing"]["encoder_counts_per_rev"] == 4096.0);
  CHECK(session["profile"]["sensing"]["angle_noise_deg"] == 0.02);
  CHECK(session["profile"]["drive"]["current_bandwidth_Hz"] == 500.0);
  CHECK(session["run"]["start"] == "approach");
  CHECK(session["controller"]["chi_min"] == 0.01);
  CHECK(session["controller"]["adaptation_when_saturated"] == "freeze");
  const auto report = nlohmann::json::parse(slurp(work.dir() / "dev.report.json"));
  CHECK(report["device"]["preset"] == "typical");
  CHECK(report["device"]["settings"]["profile.sensing.velocity_filter_Hz"] == "50");
  // The candidates were judged on the device: the paper's gains chatter there (thousands of
  // A/s from the encoder and the noise), as `run --device typical` says.
  CHECK(report["before"]["figures"]["chattering_A_per_s"].get<double>() > 100.0);

  // The session alone reproduces the tuned run: the same metrics as with --device typical on
  // top (nothing of the device is missing from the file), and the tuner's verdict.
  auto plain = nlohmann::json::parse(work.cli("run --session dev.json").out);
  auto again = nlohmann::json::parse(work.cli("run --session dev.json --device typical").out);
  plain.erase("wall_time_s");
  again.erase("wall_time_s");
  CHECK(plain == again);
  CHECK(plain["verdict"] == report["after"]["figures"]["verdict"]);
  CHECK(plain["start"] == "approach");
  // On the ideal loop (no --device) the same gains give another run: the device is in the file.
  auto ideal = nlohmann::json::parse(work.cli("run --session dev.json --device ideal").out);
  CHECK(ideal["chattering_index_A_per_s"] != plain["chattering_index_A_per_s"]);

  // --device ideal keeps the paper's loop: no device fields set in the tuned session.
  const Result i = work.cli(
      "tune --session short.json --device ideal --budget 2 --long-session 0 --variations none "
      "--out ideal.json");
  REQUIRE((i.code == 0 || i.code == 4));
  const auto ideal_report = nlohmann::json::parse(slurp(work.dir() / "ideal.report.json"));
  CHECK(ideal_report["device"]["preset"] == "ideal");
  CHECK(nlohmann::json::parse(slurp(work.dir() / "ideal.json"))["run"]["start"] == "paper");
}

TEST_CASE("tune --device: bad device options are refused with exit 2 and nothing written",
          "[tune-cli]") {
  writeShortSession();
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--device real", "--device: must be ideal|typical (got \"real\")"},
      {"--device-parts encoder", "--device-parts: needs --device"},
      {"--device typical --device-parts encodr", "--device typical"},
  };
  for (const Case& c : cases) {
    const Result r = work.cli("tune --session short.json " + c.args + " --out baddev.json");
    INFO(c.args);
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(contains(r.err, c.message));
    CHECK_FALSE(fs::exists(work.dir() / "baddev.json"));
  }
  const Result help = work.cli("tune --help");
  CHECK(contains(help.out, "--device"));
  CHECK(contains(help.out, "--device-parts"));
}
