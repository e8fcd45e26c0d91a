// kjosim-cli as a script would use it: the run contract, exit codes 0/2/3, one line per problem
// naming file, field and rule, no complete-looking file after a failure, identical bytes.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/simulator.h"
#include "engine/run/suggestions.h"

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;

namespace {

using Result = kjosim::test::ProcessResult;
using kjosim::test::slurp;

// kjosim-cli in the work folder, with a private user folder.
const kjosim::test::CliFolder work("kjosim-cli-test", kjosim::test::cliProgram(), "",
                                   kjosim::test::CliFolder::UserDir::Private);

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST_CASE("run: the default scenario, metrics on stdout and in --metrics, CSV", "[cli]") {
  const Result r = work.cli("run --out run.csv --metrics m.json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  const auto m = nlohmann::json::parse(r.out);
  CHECK(m["steps"] == 20001);
  CHECK(m["reaching_time_s"].is_null());
  CHECK(m["ts_bound_s"].get<double>() == Approx(4.7274).margin(1e-3));  // from s(h)
  // On average within the limits; chi(t) has decayed by 19 s and the current chatters there.
  CHECK(m["verdict"] == "caution");
  REQUIRE(m["verdict_reasons"].size() == 1);
  CHECK_THAT(m["verdict_reasons"][0].get<std::string>(),
             Catch::Contains("chattering burst") && Catch::Contains("second from 19.00 s"));
  CHECK(m["peak_current_A"].get<double>() == Approx(8.0));
  CHECK(m["final_psi"].size() == 4);
  CHECK(nlohmann::json::parse(slurp(work.dir() / "m.json")) == m);
  std::istringstream csv(slurp(work.dir() / "run.csv"));
  std::string header;
  std::getline(csv, header);
  CHECK(header ==
        "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,"
        "current_cmd_A,psi_1,psi_2,psi_3,psi_4,tau_k_Nm,saturated,stop_contact,emergency_stop,"
        "theta_meas_rad,omega_meas_rad_s,tau_ext_Nm");  // the measured signals (docs/model.md
                                                        // §9), then the external torque (§10)
  std::string row;
  std::getline(csv, row);
  CHECK_THAT(row, Catch::StartsWith("0,0.7853981633974483,0,"));
  CHECK(lines(slurp(work.dir() / "run.csv")) == 20002);
  CHECK_FALSE(fs::exists(work.dir() / "run.csv.partial"));
}

TEST_CASE("run: two runs give identical bytes", "[cli]") {
  REQUIRE(work.cli("run --duration 5 --out a.csv --switching sign").code == 0);
  REQUIRE(work.cli("run --duration 5 --out b.csv --switching sign").code == 0);
  CHECK(slurp(work.dir() / "a.csv") == slurp(work.dir() / "b.csv"));
}

namespace {

// The CSV and metrics of a scenario built in code, as kjosim-cli would write them.
struct InProcess {
  std::string csv;
  nlohmann::json metrics;
};
InProcess runInProcess(const kjosim::Scenario& sc) {
  kjosim::Simulation sim(sc);
  InProcess r{kjosim::csvHeader(sim.regressorSize()), {}};
  while (sim.advance()) kjosim::appendCsvRow(r.csv, sim.sample(), sim.regressorSize());
  REQUIRE_FALSE(sim.fault());
  r.metrics = nlohmann::json::parse(kjosim::metricsToJsonWithSuggestions(sim.metrics(), sc, 0.0));
  r.metrics.erase("wall_time_s");
  return r;
}

kjosim::Profile bundledProfile(const std::string& name) {
  kjosim::Problems problems;
  auto p = kjosim::loadProfile(kjosim::test::bundledProfilesDir() + "/" + name + ".json", problems);
  REQUIRE(p);
  return *p;
}

kjosim::TrajectorySpec bundledTrajectory(const std::string& file) {
  kjosim::Problems problems;
  auto t = kjosim::loadTrajectory(kjosim::test::bundledProfilesDir() + "/trajectories/" + file,
                                  problems);
  REQUIRE(t);
  return *t;
}

}  // namespace

TEST_CASE("run: every option and every --set name changes the field it names", "[cli]") {
  // For each option: the CLI's CSV and metrics must equal those of the same scenario built in
  // code with that one field set (so the option reaches that field and no other), and differ
  // from the scenario without it (so the field matters in this short run). 0.3 s keeps the 25
  // runs short; every field below changes some digit of the CSV within it.
  using namespace kjosim;
  Scenario base;
  base.profile = bundledProfile("reference-adult");
  base.run.duration_s = 0.3;
  struct Case {
    std::string args;
    std::function<void(Scenario&)> set;        // the field the option names
    std::function<void(Scenario&)> context{};  // needed for the field to matter (both sides)
  };
  const std::vector<Case> cases = {
      {"--controller itsmc", [](Scenario& s) { s.controller.type = ControllerType::Itsmc; }},
      {"--controller ismc", [](Scenario& s) { s.controller.type = ControllerType::Ismc; }},
      {"--controller sta", [](Scenario& s) { s.controller.type = ControllerType::Sta; }},
      {"--controller sta --set sta_k1=2", [](Scenario& s) { s.controller.sta_k1 = 2; },
       [](Scenario& s) { s.controller.type = ControllerType::Sta; }},
      {"--controller sta --set sta_k2=40", [](Scenario& s) { s.controller.sta_k2 = 40; },
       [](Scenario& s) { s.controller.type = ControllerType::Sta; }},
      {"--duration 0.25", [](Scenario& s) { s.run.duration_s = 0.25; }},
      {"--dt 0.0005", [](Scenario& s) { s.run.dt_s = 0.0005; }},
      {"--substeps 4", [](Scenario& s) { s.run.substeps = 4; }},
      {"--switching sign", [](Scenario& s) { s.controller.switching = SwitchingFunction::Sign; }},
      {"--switching sat", [](Scenario& s) { s.controller.switching = SwitchingFunction::Sat; }},
      {"--switching tanh", [](Scenario& s) { s.controller.switching = SwitchingFunction::Tanh; }},
      {"--regressor extended",
       [](Scenario& s) { s.controller.regressor = RegressorKind::Extended; }},
      {"--psi0 nominal", [](Scenario& s) { s.controller.psi0 = InitialEstimate::Nominal; }},
      {"--fractional reference",
       [](Scenario& s) { s.run.fractional = FractionalMethod::Reference; }},
      {"--profile small-elderly", [](Scenario& s) { s.profile = bundledProfile("small-elderly"); }},
      {"--profile '" + kjosim::test::bundledProfilesDir() + "/large-adult.json'",
       [](Scenario& s) { s.profile = bundledProfile("large-adult"); }},
      {"--trajectory '" + kjosim::test::bundledProfilesDir() + "/trajectories/slow-cpm.json'",
       [](Scenario& s) { s.trajectory = bundledTrajectory("slow-cpm.json"); }},
      {"--trajectory '" + kjosim::test::bundledProfilesDir() + "/trajectories/recorded-swing.csv'",
       [](Scenario& s) { s.trajectory = bundledTrajectory("recorded-swing.csv"); }},
      {"--set rho=4", [](Scenario& s) { s.controller.rho = 4; }},
      {"--set k=2", [](Scenario& s) { s.controller.k = 2; }},
      {"--set alpha=0.7", [](Scenario& s) { s.controller.alpha = 0.7; }},
      {"--set Mbar=4", [](Scenario& s) { s.controller.Mbar = 4; }},
      {"--set lambda=0.8", [](Scenario& s) { s.controller.lambda = 0.8; }},
      {"--set beta=0.9", [](Scenario& s) { s.controller.beta = 0.9; }},
      {"--set eta=0.3", [](Scenario& s) { s.controller.eta = 0.3; }},
      {"--set mu=2", [](Scenario& s) { s.controller.mu = 2; }},
      {"--set gamma=5", [](Scenario& s) { s.controller.gamma = 5; }},
      {"--set chi_n=3", [](Scenario& s) { s.controller.chi_n = 3; }},
      {"--switching tanh --set phi=0.05", [](Scenario& s) { s.controller.phi = 0.05; },
       [](Scenario& s) { s.controller.switching = SwitchingFunction::Tanh; }},
      {"--set i_max=6", [](Scenario& s) { s.profile.drive.i_max_A = 6; }},
      // The device settings of docs/model.md §9 (profile.drive / profile.sensing).
      {"--set current_bandwidth_Hz=500",
       [](Scenario& s) { s.profile.drive.current_bandwidth_Hz = 500; }},
      {"--set encoder_counts_per_rev=4096",
       [](Scenario& s) { s.profile.sensing.encoder_counts_per_rev = 4096; }},
      {"--set angle_noise_deg=0.02", [](Scenario& s) { s.profile.sensing.angle_noise_deg = 0.02; }},
      {"--set angle_noise_deg=0.02 --set noise_seed=5",
       [](Scenario& s) { s.profile.sensing.noise_seed = 5; },
       [](Scenario& s) { s.profile.sensing.angle_noise_deg = 0.02; }},
      {"--set velocity_filter_Hz=50",
       [](Scenario& s) { s.profile.sensing.velocity_filter_Hz = 50; }},
      {"--set delay_periods=1", [](Scenario& s) { s.profile.sensing.delay_periods = 1; }},
      // Dotted paths: the controller's under controller., the profile's as in its files.
      {"--set controller.k=2", [](Scenario& s) { s.controller.k = 2; }},
      {"--set orthosis.coulomb_Nm=1.5", [](Scenario& s) { s.profile.orthosis.coulomb_Nm = 1.5; }},
      {"--set patient.body_mass_kg=90", [](Scenario& s) { s.profile.patient.body_mass_kg = 90; }},
  };
  // Every --set name of the CLI's list has its case above.
  const char* const set_names[] = {"rho",
                                   "k",
                                   "alpha",
                                   "Mbar",
                                   "lambda",
                                   "beta",
                                   "eta",
                                   "mu",
                                   "gamma",
                                   "chi_n",
                                   "phi",
                                   "sta_k1",
                                   "sta_k2",
                                   "i_max",
                                   "current_bandwidth_Hz",
                                   "encoder_counts_per_rev",
                                   "angle_noise_deg",
                                   "noise_seed",
                                   "velocity_filter_Hz",
                                   "delay_periods"};
  for (const char* name : set_names) {
    CAPTURE(name);
    CHECK(std::any_of(cases.begin(), cases.end(), [&](const Case& c) {
      return c.args.find(std::string("--set ") + name + "=") != std::string::npos;
    }));
  }
  for (const Case& c : cases) {
    CAPTURE(c.args);
    Scenario without = base, with = base;
    if (c.context) c.context(without), c.context(with);
    c.set(with);
    const InProcess expected = runInProcess(with), unchanged = runInProcess(without);
    fs::remove(work.dir() / "opt.csv");
    const std::string duration =
        c.args.find("--duration") == std::string::npos ? "--duration 0.3 " : "";
    const Result r = work.cli("run " + duration + c.args + " --out opt.csv --metrics opt.json");
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    auto m = nlohmann::json::parse(r.out);
    m.erase("wall_time_s");
    CHECK(slurp(work.dir() / "opt.csv") == expected.csv);
    CHECK(m == expected.metrics);
    auto file_metrics = nlohmann::json::parse(slurp(work.dir() / "opt.json"));
    file_metrics.erase("wall_time_s");
    CHECK(file_metrics == m);  // --metrics writes the same object
    CHECK(expected.csv != unchanged.csv);
  }
}

TEST_CASE("run --session: the GUI's session file", "[cli]") {
  work.write("session.json", R"({"kind": "session", "version": 1, "profile": "paediatric",
    "trajectory": {"type": "waypoints", "waypoints": [[0, 40], [3, 80], [6, 40]], "repeat": true},
    "controller": {"type": "itsmc"}, "run": {"duration_s": 3}})");
  const Result r = work.cli("run --session session.json --out session.csv");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(nlohmann::json::parse(r.out)["steps"] == 3001);
  // The same scenario built in code, field by field from the session text above.
  kjosim::Scenario sc;
  sc.profile = bundledProfile("paediatric");
  sc.trajectory.type = kjosim::TrajectoryType::Waypoints;
  sc.trajectory.waypoints = {{0, 40}, {3, 80}, {6, 40}};
  sc.trajectory.repeat = true;
  sc.controller.type = kjosim::ControllerType::Itsmc;
  sc.run.duration_s = 3;
  CHECK(slurp(work.dir() / "session.csv") == runInProcess(sc).csv);
  // Flags override the session.
  REQUIRE(work.cli("run --session session.json --duration 1 --set rho=4 --out session.csv").code ==
          0);
  sc.run.duration_s = 1;
  sc.controller.rho = 4;
  CHECK(slurp(work.dir() / "session.csv") == runInProcess(sc).csv);
}

TEST_CASE("validate: hostile text is refused and never printed raw", "[cli]") {
  // ESC sequences, a bidi override, C1, NUL and newlines in names, ids, keys, a change's name
  // and a token: refused, and the messages quoting them escape each as \u{...}.
  work.write("hostile-p.json", R"({"kind": "profile", "name": "\u001b]0;owned\u0007x",
    "patient": {"id": "\u202eevil", "body_mass_kg": 70, "height_m": 1.7,
                "\u001b[2Jkey\u009b": 1}})");
  work.write("hostile-s.json", R"({"kind": "session", "profile": "reference-adult",
    "trajectory": {"type": "sinusoid", "name": "a\u0000b\nc"},
    "controller": {"switching": "\u001b[31msign"},
    "controller_changes": [[1, "k\u001b[0m\u202e", 1.5], [2, "switching", "\u009b1m"]]})");
  const Result r = work.cli("validate hostile-p.json hostile-s.json");
  CHECK(r.code == 2);
  const std::string all = r.out + r.err;
  INFO(all);
  for (const char c : all) CHECK((static_cast<unsigned char>(c) >= 0x20 || c == '\n'));
  CHECK(all.find("\x7f") == std::string::npos);
  CHECK(all.find("\xC2\x9B") == std::string::npos);      // C1 CSI
  CHECK(all.find("\xE2\x80\xAE") == std::string::npos);  // U+202E
  CHECK(all.find("hostile-p.json: patient.id: must not contain control or bidi-override "
                 "characters (U+202E at character 1)") != std::string::npos);
  CHECK(all.find("hostile-p.json: name: must not contain control or bidi-override characters "
                 "(U+001B at character 1)") != std::string::npos);
  CHECK(all.find("\\u{1B}[2Jkey\\u{9B}: unknown field") != std::string::npos);
  CHECK(all.find("hostile-s.json: trajectory.name: must not contain control or bidi-override "
                 "characters (U+0000 at character 2)") != std::string::npos);
}

TEST_CASE("Bad usage and invalid input: exit 2, one line per problem", "[cli]") {
  struct Case {
    std::string args, expected_line;
  };
  work.write("bad-profile.json",
             R"({"kind": "profile", "name": "x", "patient": {"body_mass_kg": -3, "height_m": 10},
    "orthosis": {}, "drive": {"km_Nm_per_A": 0, "i_max_A": 8}})");
  work.write("bad-traj.csv", "t_s,theta_deg\n0,10\n0.5,x\n");
  const std::vector<Case> cases = {
      {"run --bogus", "kjosim-cli: The following argument was not expected: --bogus"},
      {"frobnicate",
       "kjosim-cli: unknown command 'frobnicate' (commands: run, validate, profiles, schema, "
       "paper, study, study-merge, tune, identify)"},
      {"run --controller pid", "--controller: must be ffoasmc|itsmc|ismc|pd|sta (got \"pid\")"},
      {"run --set rho", "--set rho: must be NAME=VALUE"},
      {"run --set zeta=1",
       "--set zeta: unknown parameter. NAME is a path below, or its last part where no other "
       "field has it:\n  controller.   rho k alpha Mbar"},
      {"run --set coulomb_Nm=1",
       "--set coulomb_Nm: is ambiguous: name orthosis.coulomb_Nm or overrides.coulomb_Nm"},
      {"run --set delay_periods=2",
       "--set delay_periods: must be a whole number from 0 to 1 (got 2)"},
      {"run --set rho=abc", "--set rho: value must be a number (got \"abc\")"},
      {"run --set rho=-2", "--set rho: must be > 0 and <= 1000 1/s (got -2)"},
      {"run --set i_max=0", "--set i_max: must be > 0 and <= 100 A (got 0)"},
      {"run --dt 1", "--dt: must be >= 5e-05 and <= 0.01 s (got 1)"},
      {"run --substeps 0", "--substeps: must be a whole number from 1 to 1000 (got 0)"},
      {"run --profile nobody",
       "nobody: is not a bundled or user profile (known: large-adult, paediatric, reference-adult"},
      {"run --profile bad-profile.json",
       "bad-profile.json: patient.body_mass_kg: must be >= 10 and <= 250 kg (got -3)"},
      {"run --trajectory bad-traj.csv",
       "bad-traj.csv: line 3: angle: not a finite number (got \"x\")"},
      {"run --trajectory missing.json", "missing.json: cannot be read: no such file"},
      {"run --out no/such/dir/run.csv",
       "no/such/dir/run.csv: cannot be written: folder no/such/dir does not exist"},
      {"validate", "kjosim-cli: FILE is required"},
      // Longer than a file name may be (a fuzzing find: std::filesystem threw and it aborted).
      {"run --profile " + std::string(300, 'c'),
       std::string(300, 'c') + ": is not a bundled or user profile (known: large-adult"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    const Result r = work.cli(c.args);
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(c.expected_line));
  }
  // All problems of a file at once, one line each.
  const Result r = work.cli("run --profile bad-profile.json");
  CHECK(lines(r.err) == 3);
  CHECK_THAT(r.err, Catch::Contains("patient.height_m: must be >= 0.8 and <= 2.3 m (got 10)"));
  CHECK_THAT(r.err, Catch::Contains("drive.km_Nm_per_A: must be > 0 and <= 100 N m/A (got 0)"));
}

TEST_CASE("Run aborted: exit 3, time and signal, no complete-looking CSV", "[cli]") {
  fs::remove(work.dir() / "abort.csv");
  const Result r = work.cli(
      "run --set gamma=10000 --set Mbar=0.001 --set i_max=100 --out abort.csv --metrics am.json");
  CHECK(r.code == 3);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::StartsWith("kjosim-cli: run aborted at t = 0.084 s: psi_2 = "));
  CHECK_THAT(r.err,
             Catch::Contains("rows recorded up to then are in abort.csv.aborted (not abort.csv)"));
  CHECK_FALSE(fs::exists(work.dir() / "abort.csv"));
  CHECK_FALSE(fs::exists(work.dir() / "am.json"));
  CHECK(lines(slurp(work.dir() / "abort.csv.aborted")) == 1 + 84);
}

TEST_CASE("validate and profiles", "[cli]") {
  Result r =
      work.cli("validate '" + kjosim::test::bundledProfilesDir() + "/reference-adult.json' '" +
               kjosim::test::bundledProfilesDir() + "/trajectories/paper-sinusoid.json' '" +
               kjosim::test::bundledProfilesDir() + "/trajectories/recorded-swing.csv'");
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(lines(r.out) == 3);
  CHECK_THAT(r.out,
             Catch::Contains("reference-adult.json: ok (profile \"Reference adult (paper §5)\")"));
  work.write("fast.json", R"({"kind": "trajectory", "type": "sinusoid", "frequency_Hz": 2})");
  work.write("nokind.json", R"({"name": "x"})");
  work.write("session-bad.json",
             R"({"kind": "session", "profile": "reference-adult", "trajectory": "fast.json"})");
  r = work.cli("validate fast.json nokind.json session-bad.json bad-profile.json '" +
               kjosim::test::bundledProfilesDir() + "/paediatric.json'");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("paediatric.json: ok"));
  CHECK_THAT(r.err, Catch::Contains("fast.json: velocity 377.0 deg/s exceeds the 180 deg/s limit "
                                    "at t = 0.000 s (default limits"));
  CHECK_THAT(r.err, Catch::Contains("nokind.json: kind: is missing (required): must be "
                                    "\"profile\", \"trajectory\", \"session\", \"protocol\" "
                                    "or \"study\""));
  CHECK_THAT(r.err,
             Catch::Contains(
                 "session-bad.json: trajectory: velocity 377.0 deg/s exceeds the 180 deg/s limit"));
  r = work.cli("profiles");
  CHECK(r.code == 0);
  for (const char* name :
       {"reference-adult", "small-elderly", "large-adult", "paediatric", "spastic-adult"}) {
    CHECK_THAT(r.out, Catch::Contains(name));
  }
  fs::create_directories(work.dir() / "user");
  work.write("user/my-patient.json",
             slurp(fs::path(kjosim::test::bundledProfilesDir()) / "small-elderly.json"));
  work.write("user/broken.json", "{");
  r = work.cli("profiles");
  CHECK_THAT(r.out, Catch::Contains("my-patient             user"));
  CHECK_THAT(r.out, Catch::Contains("broken                 user     invalid:"));
  CHECK(work.cli("run --profile my-patient --duration 1").code == 0);
  CHECK(work.cli("--help").code == 0);
  const std::string schema = work.cli("schema").out;
  CHECK_THAT(schema, Catch::Contains("| `patient.body_mass_kg` |"));
  // docs/schema.md is this output; regenerate it with `kjosim-cli schema > docs/schema.md`.
  CHECK(schema ==
        slurp(fs::path(kjosim::test::bundledProfilesDir()) / ".." / "docs" / "schema.md"));
}

TEST_CASE("run: the verdict and its reasons close the metrics JSON", "[cli]") {
  const Result ok = work.cli("run --duration 5");
  REQUIRE(ok.code == 0);
  // The contract's keys keep their order; the verdict comes after all of them.
  CHECK(ok.out.find("\"duration_s\":") < ok.out.find("\"ts_bound_note\":"));
  CHECK(ok.out.find("\"ts_bound_note\":") < ok.out.find("\"verdict\":\"ok\""));
  CHECK(ok.out.find("\"verdict\":") < ok.out.find("\"verdict_reasons\":[]"));
  // The plain sign chatters (paper Fig. 7): not OK, said with the time it began.
  const Result sign = work.cli("run --duration 5 --switching sign");
  REQUIRE(sign.code == 0);
  const auto m = nlohmann::json::parse(sign.out);
  CHECK(m["verdict"] == "not_ok");
  REQUIRE(m["verdict_reasons"].size() == 1);
  CHECK_THAT(m["verdict_reasons"][0].get<std::string>(),
             Catch::StartsWith("Current chattering ") &&
                 Catch::Contains("first above it in the second from 2.000 s"));
}
