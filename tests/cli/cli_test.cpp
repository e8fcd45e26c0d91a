// kjosim-cli as a script would use it: the run contract, exit codes 0/2/3, one line per problem
// naming file, field and rule, no complete-looking file after a failure, identical bytes.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string out, err;
};

fs::path workDir() {
  static const fs::path dir = [] {
    char tmpl[] = "/tmp/kjosim-cli-test-XXXXXX";
    REQUIRE(mkdtemp(tmpl) != nullptr);
    return fs::path(tmpl);
  }();
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Runs kjosim-cli with args (a shell fragment) in the work folder, with a private user folder.
Result cli(const std::string& args) {
  const fs::path out = workDir() / "stdout.txt", err = workDir() / "stderr.txt";
  const std::string cmd = "cd '" + workDir().string() + "' && KJOSIM_USER_DIR='" +
                          (workDir() / "user").string() + "' '" KJOSIM_CLI "' " + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  return {WEXITSTATUS(status), slurp(out), slurp(err)};
}

void write(const std::string& name, const std::string& text) {
  std::ofstream(workDir() / name) << text;
}

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST_CASE("run: the default scenario, metrics on stdout and in --metrics, CSV", "[cli]") {
  const Result r = cli("run --out run.csv --metrics m.json");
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
  CHECK(nlohmann::json::parse(slurp(workDir() / "m.json")) == m);
  std::istringstream csv(slurp(workDir() / "run.csv"));
  std::string header;
  std::getline(csv, header);
  CHECK(header ==
        "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,"
        "current_cmd_A,psi_1,psi_2,psi_3,psi_4,tau_k_Nm,saturated,stop_contact,emergency_stop");
  std::string row;
  std::getline(csv, row);
  CHECK_THAT(row, Catch::StartsWith("0,0.7853981633974483,0,"));
  CHECK(lines(slurp(workDir() / "run.csv")) == 20002);
  CHECK_FALSE(fs::exists(workDir() / "run.csv.partial"));
}

TEST_CASE("run: two runs give identical bytes", "[cli]") {
  REQUIRE(cli("run --duration 5 --out a.csv --switching sign").code == 0);
  REQUIRE(cli("run --duration 5 --out b.csv --switching sign").code == 0);
  CHECK(slurp(workDir() / "a.csv") == slurp(workDir() / "b.csv"));
}

TEST_CASE("run: every option reaches the scenario", "[cli]") {
  Result r =
      cli("run --controller ismc --duration 2 --dt 0.0005 --substeps 4 --regressor extended "
          "--psi0 nominal --fractional reference --set rho=4 --set i_max=6 --out o.csv");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto m = nlohmann::json::parse(r.out);
  CHECK(m["steps"] == 4001);
  CHECK(m["final_psi"].size() == 5);
  CHECK(m["peak_current_A"].get<double>() <= 6.0);
  CHECK_THAT(slurp(workDir() / "o.csv"), Catch::Contains("psi_5"));
  r = cli("run --profile small-elderly --trajectory '" KJOSIM_TEST_PROFILES_DIR
          "/trajectories/slow-cpm.json' --duration 1");
  CHECK(r.code == 0);
  r = cli("run --profile '" KJOSIM_TEST_PROFILES_DIR
          "/large-adult.json' --trajectory '" KJOSIM_TEST_PROFILES_DIR
          "/trajectories/recorded-swing.csv' --duration 1");
  CHECK(r.code == 0);
}

TEST_CASE("run --session: the GUI's session file", "[cli]") {
  write("session.json", R"({"kind": "session", "version": 1, "profile": "paediatric",
    "trajectory": {"type": "waypoints", "waypoints": [[0, 40], [3, 80], [6, 40]], "repeat": true},
    "controller": {"type": "itsmc"}, "run": {"duration_s": 3}})");
  const Result r = cli("run --session session.json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(nlohmann::json::parse(r.out)["steps"] == 3001);
  // Flags override the session.
  CHECK(nlohmann::json::parse(cli("run --session session.json --duration 1").out)["steps"] == 1001);
}

TEST_CASE("Bad usage and invalid input: exit 2, one line per problem", "[cli]") {
  struct Case {
    std::string args, expected_line;
  };
  write("bad-profile.json",
        R"({"kind": "profile", "name": "x", "patient": {"body_mass_kg": -3, "height_m": 10},
    "orthosis": {}, "drive": {"km_Nm_per_A": 0, "i_max_A": 8}})");
  write("bad-traj.csv", "t_s,theta_deg\n0,10\n0.5,x\n");
  const std::vector<Case> cases = {
      {"run --bogus", "kjosim-cli: The following argument was not expected: --bogus"},
      {"frobnicate",
       "kjosim-cli: unknown command 'frobnicate' (commands: run, validate, profiles, schema, paper)"},
      {"run --controller pid", "--controller: must be ffoasmc|itsmc|ismc (got \"pid\")"},
      {"run --set rho", "--set rho: must be NAME=VALUE"},
      {"run --set zeta=1",
       "--set zeta: unknown parameter (known: rho k alpha Mbar lambda beta eta mu gamma chi_n phi "
       "i_max)"},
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
    const Result r = cli(c.args);
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(c.expected_line));
  }
  // All problems of a file at once, one line each.
  const Result r = cli("run --profile bad-profile.json");
  CHECK(lines(r.err) == 3);
  CHECK_THAT(r.err, Catch::Contains("patient.height_m: must be >= 0.8 and <= 2.3 m (got 10)"));
  CHECK_THAT(r.err, Catch::Contains("drive.km_Nm_per_A: must be > 0 and <= 100 N m/A (got 0)"));
}

TEST_CASE("Run aborted: exit 3, time and signal, no complete-looking CSV", "[cli]") {
  fs::remove(workDir() / "abort.csv");
  const Result r = cli(
      "run --set gamma=10000 --set Mbar=0.001 --set i_max=100 --out abort.csv --metrics am.json");
  CHECK(r.code == 3);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::StartsWith("kjosim-cli: run aborted at t = 0.084 s: psi_2 = "));
  CHECK_THAT(r.err,
             Catch::Contains("rows recorded up to then are in abort.csv.aborted (not abort.csv)"));
  CHECK_FALSE(fs::exists(workDir() / "abort.csv"));
  CHECK_FALSE(fs::exists(workDir() / "am.json"));
  CHECK(lines(slurp(workDir() / "abort.csv.aborted")) == 1 + 84);
}

TEST_CASE("validate and profiles", "[cli]") {
  Result r =
      cli("validate '" KJOSIM_TEST_PROFILES_DIR "/reference-adult.json' '" KJOSIM_TEST_PROFILES_DIR
          "/trajectories/paper-sinusoid.json' '" KJOSIM_TEST_PROFILES_DIR
          "/trajectories/recorded-swing.csv'");
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(lines(r.out) == 3);
  CHECK_THAT(r.out,
             Catch::Contains("reference-adult.json: ok (profile \"Reference adult (paper §5)\")"));
  write("fast.json", R"({"kind": "trajectory", "type": "sinusoid", "frequency_Hz": 2})");
  write("nokind.json", R"({"name": "x"})");
  write("session-bad.json",
        R"({"kind": "session", "profile": "reference-adult", "trajectory": "fast.json"})");
  r = cli(
      "validate fast.json nokind.json session-bad.json bad-profile.json '" KJOSIM_TEST_PROFILES_DIR
      "/paediatric.json'");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("paediatric.json: ok"));
  CHECK_THAT(r.err, Catch::Contains("fast.json: velocity 377.0 deg/s exceeds the 180 deg/s limit "
                                    "at t = 0.000 s (default limits"));
  CHECK_THAT(r.err, Catch::Contains("nokind.json: kind: is missing (required): must be "
                                    "\"profile\", \"trajectory\" or \"session\""));
  CHECK_THAT(r.err,
             Catch::Contains(
                 "session-bad.json: trajectory: velocity 377.0 deg/s exceeds the 180 deg/s limit"));
  r = cli("profiles");
  CHECK(r.code == 0);
  for (const char* name :
       {"reference-adult", "small-elderly", "large-adult", "paediatric", "spastic-adult"}) {
    CHECK_THAT(r.out, Catch::Contains(name));
  }
  fs::create_directories(workDir() / "user");
  write("user/my-patient.json", slurp(fs::path(KJOSIM_TEST_PROFILES_DIR) / "small-elderly.json"));
  write("user/broken.json", "{");
  r = cli("profiles");
  CHECK_THAT(r.out, Catch::Contains("my-patient             user"));
  CHECK_THAT(r.out, Catch::Contains("broken                 user     invalid:"));
  CHECK(cli("run --profile my-patient --duration 1").code == 0);
  CHECK(cli("--help").code == 0);
  const std::string schema = cli("schema").out;
  CHECK_THAT(schema, Catch::Contains("| `patient.body_mass_kg` |"));
  // docs/schema.md is this output; regenerate it with `kjosim-cli schema > docs/schema.md`.
  CHECK(schema == slurp(fs::path(KJOSIM_TEST_PROFILES_DIR) / ".." / "docs" / "schema.md"));
}

TEST_CASE("run: the verdict and its reasons close the metrics JSON", "[cli]") {
  const Result ok = cli("run --duration 5");
  REQUIRE(ok.code == 0);
  // The contract's keys keep their order; the verdict comes after all of them.
  CHECK(ok.out.find("\"duration_s\":") < ok.out.find("\"ts_bound_note\":"));
  CHECK(ok.out.find("\"ts_bound_note\":") < ok.out.find("\"verdict\":\"ok\""));
  CHECK(ok.out.find("\"verdict\":") < ok.out.find("\"verdict_reasons\":[]"));
  // The plain sign chatters (paper Fig. 7): not OK, said with the time it began.
  const Result sign = cli("run --duration 5 --switching sign");
  REQUIRE(sign.code == 0);
  const auto m = nlohmann::json::parse(sign.out);
  CHECK(m["verdict"] == "not_ok");
  REQUIRE(m["verdict_reasons"].size() == 1);
  CHECK_THAT(m["verdict_reasons"][0].get<std::string>(),
             Catch::StartsWith("Current chattering ") &&
                 Catch::Contains("first above it in the second from 2.000 s"));
}
