// Protocols and OpenSim motion files from the command line: bad protocol files refused (exit 2,
// the message), `run --protocol` with its blocks in the metrics and its table on stderr, the CSV
// and .sto outputs, `--trajectory FILE.mot|.sto` with --column and --clip, and `study` and
// `tune` taking a protocol at a small budget. Short protocols (seconds, not minutes).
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

const kjosim::test::CliFolder work("kjosim-protocol-cli-test", kjosim::test::cliProgram(),
                                   kjosim::test::kBundledProfilesOnly);

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void write(const std::string& name, const std::string& text) {
  std::ofstream(work.dir() / name) << text;
}

/// A short protocol: two blocks, the second of two sets with a rest (about 40 s in all).
const char* const kShort = R"({
  "kind": "protocol", "name": "Short", "description": "A test session",
  "profile": "reference-adult", "run": {"start": "approach"},
  "blocks": [
    {"name": "Extension", "exercise": "seated-extension", "reps": 1},
    {"name": "Sine", "exercise": {"type": "sinusoid", "offset_deg": 50, "amplitude_deg": 20,
     "frequency_Hz": 0.2}, "sets": 2, "reps": 2, "rest_s": 2, "range_step_deg": 5}
  ]
})";

const char* const kMot =
    "walk\nversion=1\nnRows=5\nnColumns=3\ninDegrees=yes\nendheader\n"
    "time\tknee_angle_r\tknee_angle_l\n"
    "1.0\t-30\t-40\n1.5\t-40\t-45\n2.0\t-50\t-50\n2.5\t-40\t-45\n3.0\t-30\t-40\n";

std::string withBlock(const std::string& block) {
  return R"({"kind": "protocol", "name": "x", "profile": "reference-adult", "blocks": [)" + block +
         "]}";
}

}  // namespace

TEST_CASE("Bad protocol files: exit 2 with a clear message, from validate and from run",
          "[protocol-cli]") {
  REQUIRE(work.sh("mkfifo pipe.csv").code == 0);
  std::string many;
  for (int i = 0; i < 51; ++i) many += std::string(i ? "," : "") + R"({"exercise": "slow-cpm"})";
  write("base.json", R"({"kind": "session", "profile": "reference-adult",
                         "trajectory": {"type": "sinusoid"}})");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"kind\": \"protocol\",", "is not valid JSON"},
      {R"({"kind": "session", "profile": "reference-adult", "trajectory": {"type": "sinusoid"},
           "blocks": []})",
       "kind: must be \"protocol\""},  // a session given as a protocol
      {R"({"kind": "protocol", "profile": "reference-adult", "blocks": []})", "blocks"},
      {withBlock(many), "at most 50 blocks (got 51)"},
      {withBlock(R"({"exercise": "slow-cpm", "sets": 0})"), "blocks[0].sets"},
      {withBlock(R"({"exercise": "slow-cpm", "reps": 1001})"), "blocks[0].reps"},
      {withBlock(R"({"exercise": "slow-cpm", "rest_s": -5})"), "blocks[0].rest_s"},
      {withBlock(R"({"exercise": "slow-cpm", "rest": "sleep"})"),
       "blocks[0].rest: must be one of \"hold\", \"return_to_rest\""},
      {withBlock(R"({"exercise": "slow-cpm", "speed_last_percent": 0})"),
       "blocks[0].speed_last_percent"},
      {withBlock(R"({"exercise": "slow-cpm", "range_max_deg": 121})"), "blocks[0].range_max_deg"},
      {withBlock(R"({"exercise": "missing.csv"})"), "blocks[0].exercise: "},
      {withBlock(R"({"exercise": "pipe.csv"})"), "FIFO"},
      {withBlock(R"({"exercise": {"type": "sinusoid", "offset_deg": 60, "amplitude_deg": 50,
                                  "frequency_Hz": 3}})"),
       "deg/s"},
      {withBlock(R"({"exercise": {"type": "sinusoid", "amplitude_deg": 0}, "sets": 3,
                     "range_step_deg": 5})"),
       "blocks[0].range_step_deg"},
      {withBlock(R"({"exercise": "slow-cpm", "sets": 100, "reps": 1000})"), "blocks"},
      {withBlock(R"({"exercise": "slow-cpm", "sest": 3})"),
       "blocks[0].sest: unknown field (did you mean"},
      {R"({"kind": "protocol", "session": "base.json", "profile": "reference-adult",
           "blocks": [{"exercise": "slow-cpm"}]})",
       "give either a session or a profile as the base, not both"},
  };
  int n = 0;
  for (const auto& [text, expect] : cases) {
    const std::string name = "bad" + std::to_string(n++) + ".json";
    write(name, text);
    INFO(name << ": " << text);
    const Result v = work.cli("validate " + name);
    INFO(v.err);
    CHECK(v.code == 2);
    CHECK(contains(v.err, name));
    const Result r = work.cli("run --protocol " + name);
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(contains(r.err, expect));
    CHECK(r.out.empty());
  }
  CHECK(n >= 12);
}

TEST_CASE("run --protocol: the blocks in the metrics, the table on stderr, the CSV streamed",
          "[protocol-cli]") {
  write("short.json", kShort);
  REQUIRE(work.cli("validate short.json").code == 0);
  const Result r = work.cli("run --protocol short.json --metrics m.json --out run.csv");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto m = nlohmann::json::parse(slurp(work.dir() / "m.json"));
  CHECK(nlohmann::json::parse(r.out) == m);
  REQUIRE(m["blocks"].size() == 2);
  CHECK(m["blocks"][0]["name"] == "Extension");
  CHECK(m["blocks"][1]["name"] == "Sine");
  CHECK(m["blocks"][1]["sets"].size() == 2);
  CHECK(m["blocks"][0]["ran"] == true);
  CHECK(m["blocks"][0]["t_end_s"].get<double>() <= m["blocks"][1]["t_begin_s"].get<double>());
  for (const auto& b : m["blocks"]) {
    CHECK(b.contains("verdict"));
    CHECK(b.contains("rms_error_deg"));
    for (const auto& reason : b["verdict_reasons"]) CHECK(reason.contains("where"));
  }
  for (const auto& reason : m["verdict_reasons"]) CHECK(reason.contains("where"));
  CHECK(contains(r.err, "block"));
  CHECK(contains(r.err, "1 Extension"));
  CHECK(contains(r.err, "session"));
  // Every step in the CSV: the header and steps rows.
  std::ifstream csv(work.dir() / "run.csv");
  long long lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  CHECK(lines == m["steps"].get<long long>() + 1);
  // --duration cannot go with a protocol (the plan says how long).
  const Result d = work.cli("run --protocol short.json --duration 5");
  CHECK(d.code == 2);
  CHECK(contains(d.err, "--duration: cannot be combined with --protocol"));
  const Result s = work.cli("run --protocol short.json --profile reference-adult");
  CHECK(s.code == 2);
  CHECK(contains(s.err, "--profile: cannot be combined with --protocol"));
  // A plain run keeps its reasons as text and has no blocks.
  const auto plain = nlohmann::json::parse(work.cli("run --duration 2").out);
  CHECK_FALSE(plain.contains("blocks"));
}

TEST_CASE("run --trajectory FILE.mot|.sto imports the knee column; --out run.sto reads back",
          "[protocol-cli]") {
  write("walk.mot", kMot);
  const Result r = work.cli("run --trajectory walk.mot --duration 3 --out run.sto");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(contains(r.err, "Knee flexion = -knee_angle_r"));
  CHECK(contains(r.err, "shifted by -1 s"));
  const std::string sto = slurp(work.dir() / "run.sto");
  CHECK(contains(sto,
                 "version=1\nnRows=3001\nnColumns=4\ninDegrees=yes\nendheader\n"
                 "time\tknee_angle_r\tknee_angle_r_desired\tmotor_current_A\n"));
  // The export reads back as a trajectory (its desired column: the imported curve again).
  const Result back =
      work.cli("run --trajectory run.sto --column knee_angle_r_desired --duration 1");
  INFO(back.err);
  CHECK(back.code == 0);
  CHECK(work.cli("run --trajectory walk.mot --column knee_angle_l --duration 1").code == 0);
  const Result missing = work.cli("run --trajectory walk.mot --column hip_flexion_r");
  CHECK(missing.code == 2);
  CHECK(contains(missing.err,
                 "has no column hip_flexion_r (knee columns found: knee_angle_r, "
                 "knee_angle_l)"));
  const Result clip_without = work.cli("run --clip --duration 1");
  CHECK(clip_without.code == 2);
  CHECK(contains(clip_without.err, "--clip: applies to an OpenSim motion file"));
  write("over.sto", "x\ninDegrees=yes\nendheader\ntime\tknee_angle_r\n0\t-30\n1\t5\n2\t-30\n");
  const Result over = work.cli("run --trajectory over.sto --duration 2");
  CHECK(over.code == 2);
  CHECK(contains(over.err, "leaves the 0 to 120 deg range"));
  const Result clipped = work.cli("run --trajectory over.sto --clip --duration 2");
  INFO(clipped.err);
  CHECK(clipped.code == 0);
  CHECK(contains(clipped.err, "clipped into 0 to 120 deg"));
  CHECK(work.cli("validate walk.mot").code == 0);
}

TEST_CASE("study and tune take a protocol as the scenario", "[protocol-cli]") {
  write("short.json", kShort);
  const Result st =
      work.cli("study --preset table-uncertainty --protocol short.json --members 3 --out st");
  INFO(st.err);
  INFO(st.out);
  REQUIRE(st.code == 0);
  const auto worst = nlohmann::json::parse(slurp(work.dir() / "st" / "worst-session.json"));
  CHECK(worst["kind"] == "protocol");
  CHECK(worst["blocks"].size() == 2);
  write("study.json", R"({"kind": "study", "name": "p", "protocol": "short.json", "members": 2,
    "variations": [{"field": "patient.body_mass_kg", "percent": 10}]})");
  const Result sf = work.cli("study study.json --out sf");
  INFO(sf.err);
  CHECK(sf.code == 0);
  const Result both = work.cli(
      "study --preset table-uncertainty --protocol short.json "
      "--session short.json --members 2 --out x");
  CHECK(both.code == 2);

  const Result t = work.cli(
      "tune --protocol short.json --budget 4 --variations none --long-session 0 --out tuned.json");
  INFO(t.err);
  INFO(t.out);
  CHECK((t.code == 0 || t.code == 4));
  const auto tuned = nlohmann::json::parse(slurp(work.dir() / "tuned.json"));
  CHECK(tuned["kind"] == "protocol");
  const auto report = nlohmann::json::parse(slurp(work.dir() / "tuned.report.json"));
  CHECK(contains(report["judged_by"].get<std::string>(), "the worst block"));
  // The tuned protocol runs.
  CHECK(work.cli("run --protocol tuned.json").code == 0);
}

TEST_CASE("The bundled protocols validate", "[protocol-cli]") {
  const fs::path dir = fs::path(kjosim::test::bundledProfilesDir()) / "protocols";
  int n = 0;
  for (const auto& f : fs::directory_iterator(dir)) {
    if (f.path().extension() != ".json") continue;
    const Result v = work.cli("validate '" + f.path().string() + "'");
    INFO(v.err);
    CHECK(v.code == 0);
    CHECK(contains(v.out, ": ok (protocol"));
    ++n;
  }
  CHECK(n >= 3);
}
