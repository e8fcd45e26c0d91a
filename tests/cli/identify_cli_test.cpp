// `kjosim-cli identify` as a user runs it, on a recording made by the bundled identification
// session (kjosim-cli run): the identified profile reloads and validates, its overrides are the
// report's estimates, the record names the recording and its SHA-256; the same recording as a
// generic CSV (other column names, the angle in degrees) gives the same fit; --from/--to fit a
// window; bad files and options are refused with a message that names the line, the column or
// the option, exit 2 and nothing written; a planted link is never followed. And the chain of
// issue 26 as one test: identify -> study --preset identified-uncertainty -> tune --variations
// identified-uncertainty -> kjosim --report of the tuned session.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/process.h"
#include "../support/test_paths.h"
#include "engine/identify/recording.h"
#include "engine/io/io.h"

namespace fs = std::filesystem;

namespace {

using Json = nlohmann::json;
using Result = kjosim::test::ProcessResult;
using kjosim::test::slurp;

const kjosim::test::CliFolder work("kjosim-identify-test", kjosim::test::cliProgram(),
                                   kjosim::test::kBundledProfilesOnly);

/// rec.csv: the bundled identification session's run (44 s at 1 kHz, the typical device), made
/// once.
const fs::path& recording() {
  static const fs::path path = [] {
    const Result r = work.cli("run --session '" + kjosim::test::bundledProfilesDir() +
                              "/sessions/identification-typical.json' --out rec.csv");
    REQUIRE(r.code == 0);
    return work.dir() / "rec.csv";
  }();
  return path;
}

/// The columns of a CSV by name, as numbers.
std::map<std::string, std::vector<double>> columns(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; c < names.size() && std::getline(cells, cell, ','); ++c)
      out[names[c]].push_back(std::strtod(cell.c_str(), nullptr));
  }
  return out;
}

Json readJson(const fs::path& p) {
  return Json::parse(slurp(p));
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// Exit 2, `message` in stderr, and neither output nor its report written.
void checkRefused(const std::string& args, const std::string& message) {
  INFO(args);
  fs::remove(work.dir() / "refused.json");
  const Result r = work.cli("identify " + args + " --out refused.json");
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK(contains(r.err, message));
  CHECK(r.out.empty());
  CHECK_FALSE(fs::exists(work.dir() / "refused.json"));
  CHECK_FALSE(fs::exists(work.dir() / "refused.report.json"));
}

}  // namespace

TEST_CASE("identify writes a profile that reloads, with the report's estimates as overrides",
          "[identify-cli]") {
  recording();
  const Result r = work.cli("identify rec.csv --profile reference-adult --out identified.json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  // The summary: the four estimates with intervals, R², what was left out.
  for (const char* part :
       {"  J = ", "  B = ", "  A = ", "  τg = ", "(95 %: ", "fit: R² 0.99",
        "samples: ", "left out: 3000 start-up", "wrote identified.json and identified.report.json"})
    CHECK(contains(r.out, part));

  const Result valid = work.cli("validate identified.json");
  CHECK(valid.code == 0);
  kjosim::Problems problems;
  const auto profile = kjosim::loadProfile((work.dir() / "identified.json").string(), problems);
  REQUIRE(profile.has_value());
  REQUIRE(profile->identification.has_value());
  CHECK(profile->identification->recording == "rec.csv");
  CHECK(profile->identification->recording_sha256 == kjosim::sha256Hex(slurp(recording())));
  CHECK(profile->name == "Reference adult (paper §5) (identified)");
  CHECK(contains(profile->description, "Identified from the recording rec.csv"));

  const Json report = readJson(work.dir() / "identified.report.json");
  CHECK(report["kind"] == "identify_report");
  CHECK(report["profile_file"] == "identified.json");
  CHECK(report["recording"]["file"] == "rec.csv");
  CHECK(report["recording"]["sha256"] == profile->identification->recording_sha256);
  CHECK(report["recording"]["columns"]["t"] == "t_s");
  CHECK(report["recording"]["columns"]["theta"] == "theta_meas_rad");  // what the device measured
  CHECK(report["recording"]["columns"]["current"] == "current_A");
  CHECK(report["recording"]["rows"] == 44001);
  const Json overrides = readJson(work.dir() / "identified.json")["overrides"];
  const kjosim::PlantParameters table = kjosim::derivePlant(*profile);  // the overrides
  REQUIRE(report["parameters"].size() == 4);
  for (const Json& p : report["parameters"]) {
    const std::string key =
        p["override"].get<std::string>().substr(std::string("overrides.").size());
    INFO(key);
    CHECK(overrides[key] == p["value"]);  // the same JSON number, bit for bit
    CHECK(p["low"].get<double>() < p["value"].get<double>());
    CHECK(p["value"].get<double>() < p["high"].get<double>());
    CHECK(p["std_error"].get<double>() > 0.0);
    // The fit recovers the table's plant the session simulated (docs/identification.md: J, tau_g
    // within 3 %, B 15 %, A 20 %): a sanity check here, the estimator's tests hold the figures.
    CHECK(std::abs(p["value"].get<double>() / p["base_value"].get<double>() - 1.0) < 0.2);
  }
  CHECK(table.inertia_kgm2 == report["parameters"][0]["value"].get<double>());
  CHECK(report["r_squared"].get<double>() > 0.99);
  CHECK(report["condition_number"].get<double>() >= 1.0);
  CHECK(report["cutoff_Hz"].get<double>() > report["motion_bandwidth_Hz"].get<double>());
  long long left_out = 0;
  for (const auto& [reason, n] : report["samples"]["left_out_by_reason"].items())
    left_out += n.get<long long>();
  CHECK(left_out == report["samples"]["left_out"].get<long long>());
  CHECK(report["samples"]["used"].get<long long>() + left_out == 44001);
  CHECK(report["samples"]["left_out_by_reason"]["start-up"] == 3000);
  CHECK(report["samples"]["left_out_by_reason"]["outside the window"] == 0);
}

TEST_CASE("identify reads any CSV by --columns and --theta-unit deg, and fits --from/--to",
          "[identify-cli]") {
  // The recording as another logger writes it: its own column names, the angle in degrees.
  const auto cols = columns(recording());
  {
    std::ofstream out(work.dir() / "logger.csv");
    out << "# exported by a device logger\ntime,knee,motor\n";
    char line[128];
    for (std::size_t k = 0; k < cols.at("t_s").size(); ++k) {
      std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g\n", cols.at("t_s")[k],
                    cols.at("theta_meas_rad")[k] * 180.0 / M_PI, cols.at("current_A")[k]);
      out << line;
    }
  }
  REQUIRE(work.cli("identify rec.csv --profile reference-adult --out a.json").code == 0);
  const Result r = work.cli(
      "identify logger.csv --profile reference-adult --columns t=time,theta=knee,current=motor "
      "--theta-unit deg --out b.json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const Json a = readJson(work.dir() / "a.report.json"), b = readJson(work.dir() / "b.report.json");
  CHECK(b["recording"]["columns"]["theta"] == "knee");
  CHECK(b["recording"]["columns"]["theta_unit"] == "deg");
  for (std::size_t k = 0; k < 4; ++k) {
    INFO(a["parameters"][k]["override"]);
    // Degrees through decimal text: the same fit to far below its own uncertainty.
    CHECK(b["parameters"][k]["value"].get<double>() ==
          Approx(a["parameters"][k]["value"].get<double>()).epsilon(1e-6));
  }
  // Read as radians (the default for a column not named *_deg), the angle makes no knee's motion.
  const Result wrong = work.cli(
      "identify logger.csv --profile reference-adult --columns t=time,theta=knee,current=motor "
      "--out wrong.json");
  CHECK(wrong.code == 2);
  CHECK(contains(wrong.err, "at a mechanical stop"));  // 30 rad and more: past 120 deg
  CHECK_FALSE(fs::exists(work.dir() / "wrong.json"));

  // A window: the samples before and after it are left out as such, no start-up then.
  const Result w =
      work.cli("identify rec.csv --profile reference-adult --from 10 --to 40 --out w.json");
  INFO(w.err);
  REQUIRE(w.code == 0);
  const Json wr = readJson(work.dir() / "w.report.json");
  CHECK(wr["window"]["from_s"] == 10.0);
  CHECK(wr["window"]["to_s"] == 40.0);
  CHECK(wr["samples"]["left_out_by_reason"]["outside the window"].get<long long>() > 13000);
  CHECK(wr["samples"]["left_out_by_reason"]["start-up"] == 0);
  const auto id = readJson(work.dir() / "w.json")["identification"];
  CHECK(id["from_s"] == 10.0);
  CHECK(id["to_s"] == 40.0);
}

TEST_CASE("identify refuses bad files and options: the line, the column or the option named",
          "[identify-cli]") {
  recording();
  const std::string base = " --profile reference-adult";
  work.write("nohdr.csv", "# a comment and nothing else\n");
  checkRefused("nohdr.csv" + base, "nohdr.csv: has no header line (expected column names");
  work.write("numbers.csv", "1,2,3\n4,5,6\n");
  checkRefused("numbers.csv" + base,
               "numbers.csv: line 1: the header has no column t_s, theta_rad, current_A (it has: "
               "1, 2, 3); name the columns with --columns t=COL,theta=COL,current=COL");
  std::string rows = "t_s,theta_rad\n";
  for (int k = 0; k < 200; ++k) rows += std::to_string(k * 0.01) + ",1\n";
  work.write("nocurrent.csv", rows);
  checkRefused("nocurrent.csv" + base, "nocurrent.csv: line 1: the header has no column current_A");
  checkRefused("rec.csv --columns current=motor_A" + base,
               "rec.csv: line 1: the header has no column motor_A");
  rows = "time,knee_deg,motor_A\n";
  for (int k = 0; k < 200; ++k)
    rows += std::to_string(k * 0.01) + "," + std::to_string(30 + k * 0.1) + "," +
            (k == 50 ? "abc" : "0.5") + "\n";
  work.write("text.csv", rows);
  checkRefused("text.csv --columns t=time,theta=knee_deg,current=motor_A" + base,
               "text.csv: line 52: column motor_A: not a finite number (got \"abc\")");
  rows = "t_s,theta_rad,current_A\n";
  for (int k = 0; k < 200; ++k) rows += std::to_string(k == 70 ? 0.5 : k * 0.01) + ",1,0.5\n";
  work.write("backwards.csv", rows);
  checkRefused("backwards.csv" + base,
               "backwards.csv: line 72: column t_s: time must increase (got 0.5 s after 0.69 s)");
  rows = "t_s,theta_rad,current_A\n";
  for (int k = 0; k < 20; ++k) rows += std::to_string(k * 0.01) + ",1,0.5\n";
  work.write("short.csv", rows);
  checkRefused("short.csv" + base,
               "short.csv: needs at least 100 data rows to identify from (got 20)");
  REQUIRE(::mkfifo((work.dir() / "fifo.csv").c_str(), 0600) == 0);
  checkRefused("fifo.csv" + base,
               "fifo.csv: is not a regular file (a FIFO); kjosim reads only regular files");
  fs::create_directories(work.dir() / "folder.csv");
  checkRefused("folder.csv" + base, "folder.csv: is a folder, not a file");
  checkRefused("missing.csv" + base, "missing.csv: ");
  checkRefused("rec.csv --columns x=foo" + base,
               "--columns: unknown key \"x\" in \"x=foo\" (the keys: t, theta, current)");
  checkRefused("rec.csv --columns theta" + base, "--columns: \"theta\" must be KEY=COLUMN");
  checkRefused("rec.csv --theta-unit grad" + base,
               "--theta-unit: must be rad or deg (got \"grad\")");
  checkRefused("rec.csv --profile nobody", "nobody: is not a bundled or user profile");
  checkRefused("rec.csv --from 30 --to 20" + base, "--to: must be after --from (got --from 30 s");
  checkRefused("rec.csv --cutoff-Hz 0" + base, "--cutoff-Hz: must be a frequency > 0 Hz (got 0)");
  // The excitation refusal: moving slowly one way, the recording cannot separate the parameters,
  // and the message says what motion is missing.
  rows = "t_s,theta_rad,current_A\n";
  char line[96];
  for (int k = 0; k <= 20000; ++k) {
    const double t = k * 1e-3, theta = (30.0 + 8.0 * t) * M_PI / 180.0;
    std::snprintf(line, sizeof line, "%.6f,%.9f,%.9f\n", t, theta,
                  (0.8 * 8.0 * M_PI / 180.0 + 0.5 - 11.99 * std::cos(theta)) / 8.0);
    rows += line;
  }
  work.write("one-way.csv", rows);
  checkRefused("one-way.csv" + base, "one-way.csv: cannot be identified: ");
  const Result r = work.cli("identify one-way.csv" + base + " --out refused.json");
  INFO(r.err);
  CHECK(contains(r.err,
                 "the recording cannot separate the four parameters: it moves only in "
                 "flexion"));
  CHECK(contains(r.err, "record both directions"));
}

TEST_CASE("identify never follows a planted link, and a device takes the profile without a report",
          "[identify-cli]") {
  recording();
  const std::string args = "identify rec.csv --profile reference-adult --out ";
  work.write("victim.json", "keep");
  fs::remove(work.dir() / "link.json");
  fs::create_symlink(work.dir() / "victim.json", work.dir() / "link.json");
  Result r = work.cli(args + "link.json");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "link.json: cannot be written: "));
  CHECK(slurp(work.dir() / "victim.json") == "keep");
  // A link planted where the report goes: refused before anything is written.
  fs::remove(work.dir() / "planted.report.json");
  fs::create_symlink(work.dir() / "victim.json", work.dir() / "planted.report.json");
  r = work.cli(args + "planted.json");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "planted.report.json: the report beside --out cannot be written: "));
  CHECK_FALSE(fs::exists(work.dir() / "planted.json"));
  CHECK(slurp(work.dir() / "victim.json") == "keep");
  r = work.cli(args + "/dev/null");
  CHECK(r.code == 0);
  CHECK(contains(r.out, "wrote /dev/null; no report: --out is a device or FIFO, not a file"));
  CHECK_FALSE(fs::exists("/dev/null.report.json"));
}

TEST_CASE("the chain: identify, rehearse over the identified intervals, tune, report",
          "[identify-cli]") {
  recording();
  REQUIRE(work.cli("identify rec.csv --profile reference-adult --out chain.json").code == 0);
  const Json id = readJson(work.dir() / "chain.json")["identification"];
  // A short exercise of the identified patient (4 s of the paper sinusoid).
  work.write("chain-session.json",
             R"({"kind": "session", "profile": "chain.json", "trajectory": ")" +
                 kjosim::test::bundledProfilesDir() +
                 R"(/trajectories/paper-sinusoid.json", "run": {"duration_s": 4}})");

  Result r = work.cli(
      "study --session chain-session.json --preset identified-uncertainty --members 8 --jobs 2 "
      "--out chain-study");
  INFO(r.err);
  REQUIRE(r.code == 0);
  for (const char* f : {"study.json", "members.csv", "summary.json", "envelope.csv"})
    CHECK(fs::exists(work.dir() / "chain-study" / f));
  // The members vary the four overrides within the identified intervals; member 0 the estimates.
  const auto members = columns(work.dir() / "chain-study" / "members.csv");
  for (const char* key : {"inertia_kgm2", "viscous_Nms_per_rad", "coulomb_Nm", "gravity_Nm"}) {
    INFO(key);
    const auto& values = members.at(std::string("overrides.") + key);
    REQUIRE(values.size() == 8);
    CHECK(values[0] == Approx(id[key]["value"].get<double>()).epsilon(1e-12));
    for (double v : values) {
      CHECK(v >= id[key]["low"].get<double>() - 1e-12);
      CHECK(v <= id[key]["high"].get<double>() + 1e-12);
    }
  }

  r = work.cli(
      "tune --session chain-session.json --variations identified-uncertainty --budget 6 --jobs 2 "
      "--long-session 0 --out chain-tuned.json");
  INFO(r.err);
  INFO(r.out);
  REQUIRE((r.code == 0 || r.code == 4));  // a tiny budget may miss the target: still written
  const Json tuned = readJson(work.dir() / "chain-tuned.json");
  const Json tune_report = readJson(work.dir() / "chain-tuned.report.json");
  CHECK(tune_report["variations"] == "identified-uncertainty");
  CHECK(tune_report["variation_fields"].size() == 4);
  // The tuned session's profile still carries the identification (inline).
  CHECK(tuned["profile"]["identification"] == id);
  CHECK(tuned["profile"]["overrides"]["inertia_kgm2"] == id["inertia_kgm2"]["value"]);
  CHECK(work.cli("validate chain-tuned.json").code == 0);

  // The report of the tuned session, with the rehearsal and the tuning: the GUI program, batch.
  const Result report = kjosim::test::runShell(
      work.dir(), "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM " +
                      kjosim::test::kBundledProfilesOnly + "XDG_CONFIG_HOME='" +
                      (work.dir() / "home").string() + "' '" + kjosim::test::guiProgram() +
                      "' --session chain-tuned.json --report chain.pdf --study chain-study "
                      "--tune-report chain-tuned.report.json");
  INFO(report.err);
  REQUIRE(report.code == 0);
  REQUIRE(fs::exists(work.dir() / "chain.pdf"));
  const Result text = kjosim::test::runShell(work.dir(), "pdftotext chain.pdf -");
  REQUIRE(text.code == 0);
  CHECK(contains(text.out, "(identified)"));  // the identified profile's name
}
