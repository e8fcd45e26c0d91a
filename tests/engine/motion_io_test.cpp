// OpenSim motion files (engine/io/motion_io.h): both header conventions, degrees and radians,
// the sign change, the time shift, clipping, and the malformed files refused with their reason.
#include "engine/io/motion_io.h"

#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/io/sto_recorder.h"
#include "test_support.h"

namespace {

using namespace kjosim;
namespace fs = std::filesystem;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The old .mot header (a name line, nRows, nColumns, inDegrees, free comment lines).
const char* const kOldMot =
    "Coordinates\n"
    "version=1\n"
    "nRows=3\n"
    "nColumns=4\n"
    "inDegrees=yes\n"
    "\n"
    "Units are S.I. units (second, meters, Newtons, ...)\n"
    "Angles are in degrees.\n"
    "\n"
    "endheader\n"
    "time\tpelvis_tilt\tknee_angle_r\tknee_angle_l\n"
    "0.50\t1.0\t-5.0\t-60.0\n"
    "0.60\t1.0\t-30.0\t-40.0\n"
    "0.70\t1.0\t-65.0\t-10.0\n";

// The OpenSim 4 .sto header, angles in radians, blanks between fields.
const char* const kSto4 =
    "version=1\n"
    "OpenSimVersion=4.4\n"
    "DataType=double\n"
    "nRows=2\n"
    "nColumns=2\n"
    "inDegrees=no\n"
    "endheader\n"
    "time  knee_angle_r\n"
    "0  -0.5\n"
    "1.25  -1.0\n";

std::optional<MotionImport> parse(const std::string& text, Problems& problems,
                                  MotionImportOptions options = {}) {
  return parseMotionFile(text, "walk.mot", options, problems);
}

std::string firstProblem(const std::string& text, MotionImportOptions options = {}) {
  Problems problems;
  const auto m = parse(text, problems, options);
  REQUIRE_FALSE(m);
  REQUIRE_FALSE(problems.empty());
  return problems.front().str();
}

}  // namespace

TEST_CASE("The old .mot header: degrees, flexion = -knee_angle_r, times from 0") {
  Problems problems;
  const auto m = parse(kOldMot, problems);
  REQUIRE(problems.empty());
  REQUIRE(m);
  CHECK(m->spec.type == TrajectoryType::Csv);
  REQUIRE(m->spec.samples.size() == 3);
  // Exact to a few ulps: a subtraction and one product each.
  CHECK(m->spec.samples[0][0] == 0.0);
  CHECK(m->spec.samples[1][0] == Approx(0.1).margin(1e-12));
  CHECK(m->spec.samples[2][0] == Approx(0.2).margin(1e-12));
  CHECK(m->spec.samples[0][1] == Approx(5.0 * kDeg).margin(1e-12));
  CHECK(m->spec.samples[2][1] == Approx(65.0 * kDeg).margin(1e-12));
  REQUIRE(m->notes.size() == 3);
  CHECK(m->notes[0].find("flexion = -knee_angle_r") != std::string::npos);
  CHECK(m->notes[1].find("degrees") != std::string::npos);
  CHECK(m->notes[2].find("shifted by -0.5 s") != std::string::npos);
  // A valid trajectory: it builds.
  CHECK_NOTHROW(makeTrajectory(m->spec));
}

TEST_CASE("The left knee by --column") {
  Problems problems;
  const auto m = parse(kOldMot, problems, {"knee_angle_l", false});
  REQUIRE(m);
  CHECK(m->spec.samples[0][1] == Approx(60.0 * kDeg).margin(1e-12));
  CHECK(m->spec.samples[2][1] == Approx(10.0 * kDeg).margin(1e-12));
}

TEST_CASE("The OpenSim 4 .sto header: radians") {
  Problems problems;
  const auto m = parseMotionFile(kSto4, "gait.sto", {}, problems);
  REQUIRE(problems.empty());
  REQUIRE(m);
  REQUIRE(m->spec.samples.size() == 2);
  CHECK(m->spec.samples[1][0] == 1.25);
  CHECK(m->spec.samples[0][1] == Approx(0.5).margin(1e-15));
  CHECK(m->spec.samples[1][1] == Approx(1.0).margin(1e-15));
  REQUIRE(m->notes.size() == 2);  // no time shift: the file starts at 0
  CHECK(m->notes[1].find("radians") != std::string::npos);
}

TEST_CASE("The knee columns of a header") {
  CHECK(motionKneeColumns(kOldMot) == std::vector<std::string>{"knee_angle_r", "knee_angle_l"});
  CHECK(motionKneeColumns("no header at all\n").empty());
}

TEST_CASE("Samples outside 0-120 deg: refused naming the worst, or clipped with a note") {
  const std::string text =
      "name\nnRows=3\ninDegrees=yes\nendheader\ntime\tknee_angle_r\n0\t2.5\n0.1\t-20\n"
      "0.2\t-125\n";
  const std::string why = firstProblem(text);
  CHECK(why.find("2 samples leave the 0 to 120 deg range") != std::string::npos);
  CHECK(why.find("knee_angle_r = -125.00 deg at time 0.2 s") != std::string::npos);
  CHECK(why.find("--clip") != std::string::npos);
  Problems problems;
  const auto m = parse(text, problems, {"knee_angle_r", true});
  REQUIRE(m);
  CHECK(m->spec.samples[0][1] == 0.0);
  CHECK(m->spec.samples[2][1] == Approx(120.0 * kDeg).margin(1e-12));
  CHECK(m->notes.back().find("2 of 3 samples clipped") != std::string::npos);
}

TEST_CASE("Malformed motion files are refused with their reason") {
  const std::string head = "x\ninDegrees=yes\nendheader\n";
  CHECK(firstProblem("time\tknee_angle_r\n0\t-5\n1\t-6\n").find("no endheader") !=
        std::string::npos);
  CHECK(firstProblem("x\nendheader\ntime\tknee_angle_r\n0\t-5\n1\t-6\n").find("inDegrees") !=
        std::string::npos);
  CHECK(firstProblem("x\ninDegrees=maybe\nendheader\n").find("inDegrees must be yes or no") !=
        std::string::npos);
  CHECK(firstProblem(head + "t\tknee_angle_r\n0\t-5\n")
            .find("first column after endheader "
                  "must be time") != std::string::npos);
  CHECK(firstProblem(head + "time\thip_flexion_r\tknee_angle_l\n0\t1\t-5\n1\t1\t-6\n")
            .find("has no column knee_angle_r (knee columns found: knee_angle_l)") !=
        std::string::npos);
  CHECK(firstProblem(head + "time\tknee_angle_r\n0\t-5\n1\n")
            .find("has 1 fields, the column "
                  "line has 2") != std::string::npos);
  CHECK(firstProblem(head + "time\tknee_angle_r\n0\t-5\n0\t-6\n").find("time must increase") !=
        std::string::npos);
  CHECK(firstProblem(head + "time\tknee_angle_r\n0\t-5\n1\tnan\n").find("not a finite number") !=
        std::string::npos);
  CHECK(firstProblem("x\nnRows=5\ninDegrees=yes\nendheader\ntime\tknee_angle_r\n0\t-5\n1\t-6\n")
            .find("nRows=5 but the file has 2 rows") != std::string::npos);
  CHECK(firstProblem("x\nnColumns=3\ninDegrees=yes\nendheader\ntime\tknee_angle_r\n0\t-5\n")
            .find("nColumns=3") != std::string::npos);
  CHECK(firstProblem(head + "time\tknee_angle_r\n0\t-5\n").find("at least 2 data rows") !=
        std::string::npos);
  CHECK(firstProblem(std::string(kMaxInputBytes + 1, ' ')).find("larger than 10 MiB") !=
        std::string::npos);
}

TEST_CASE("loadMotionFile refuses a FIFO, and loadTrajectory reads .mot and .sto by extension") {
  char tmpl[] = "/tmp/kjosim-motion-test-XXXXXX";
  REQUIRE(mkdtemp(tmpl) != nullptr);
  const fs::path dir(tmpl);
  const fs::path fifo = dir / "pipe.mot";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  Problems problems;
  CHECK_FALSE(loadMotionFile(fifo.string(), {}, problems));
  REQUIRE_FALSE(problems.empty());
  CHECK(problems.front().str().find("FIFO") != std::string::npos);
  for (const char* name : {"walk.mot", "walk.sto"}) {
    std::ofstream((dir / name).string()) << kOldMot;
    Problems p;
    const auto spec = loadTrajectory((dir / name).string(), p);
    REQUIRE(p.empty());
    REQUIRE(spec);
    CHECK(spec->samples.size() == 3);
  }
  fs::remove_all(dir);
}

TEST_CASE("A run exported as .sto reads back with the motion reader as the run's angles") {
  char tmpl[] = "/tmp/kjosim-sto-test-XXXXXX";
  REQUIRE(mkdtemp(tmpl) != nullptr);
  const fs::path dir(tmpl);
  const std::string path = (dir / "run.sto").string();
  Scenario sc = test::shortDefaultScenario(0.5);
  Simulation sim(sc);
  std::vector<Sample> rows;
  {
    StoRecorder sto(path, sim.plannedSteps(), "kjosim run");
    REQUIRE(sto.ok());
    while (sim.advance()) {
      sto.write(sim.sample());
      rows.push_back(sim.sample());
    }
    REQUIRE(sto.commit());
  }
  for (const char* column : {"knee_angle_r", "knee_angle_r_desired"}) {
    Problems problems;
    const auto m = loadMotionFile(path, {column, false}, problems);
    for (const Problem& p : problems) UNSCOPED_INFO(p.str());
    REQUIRE(m);
    REQUIRE(m->spec.samples.size() == rows.size());
    for (std::size_t i = 0; i < rows.size(); i += 97) {
      const double want =
          std::string(column) == "knee_angle_r" ? rows[i].theta_rad : rows[i].theta_d_rad;
      CHECK(m->spec.samples[i][0] == rows[i].t_s);
      // Degrees and back: a few ulps of the angle.
      CHECK(m->spec.samples[i][1] == Approx(want).epsilon(1e-14));
    }
  }
  // A run that writes fewer rows than the header announced leaves nothing behind.
  const std::string short_path = (dir / "short.sto").string();
  {
    StoRecorder sto(short_path, 10, "kjosim run");
    sto.write(rows.front());
    CHECK_FALSE(sto.commit());
    CHECK(sto.error().find("the header says 10") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(short_path));
  fs::remove_all(dir);
}

TEST_CASE("A trajectory of type motion names its file and column, beside it or in a session") {
  char tmpl[] = "/tmp/kjosim-motion-type-XXXXXX";
  REQUIRE(mkdtemp(tmpl) != nullptr);
  const fs::path dir(tmpl);
  std::ofstream((dir / "walk.mot").string()) << kOldMot;
  std::ofstream((dir / "left.json").string())
      << R"({"kind": "trajectory", "type": "motion", "motion_file": "walk.mot",
             "column": "knee_angle_l"})";
  Problems problems;
  const auto spec = loadTrajectory((dir / "left.json").string(), problems);
  for (const Problem& p : problems) UNSCOPED_INFO(p.str());
  REQUIRE(spec);
  CHECK(spec->type == TrajectoryType::Motion);
  REQUIRE(spec->samples.size() == 3);
  CHECK(spec->samples[0][1] == Approx(60.0 * kDeg).margin(1e-12));
  CHECK_NOTHROW(makeTrajectory(*spec));
  // Saved, it stands on its own: the csv type with the samples.
  const std::string saved = trajectoryToJson(*spec);
  CHECK(saved.find("\"type\": \"csv\"") != std::string::npos);
  CHECK(saved.find("motion_file") == std::string::npos);
  // Inline in a session, the file is relative to the session (a slow curve: within the limits).
  std::ofstream((dir / "slow.mot").string())
      << "slow\ninDegrees=yes\nendheader\ntime\tknee_angle_r\n0\t-5\n3\t-30\n6\t-5\n";
  std::ofstream((dir / "s.json").string())
      << R"({"kind": "session", "profile": "reference-adult", "trajectory": {"type": "motion",
             "motion_file": "slow.mot"}})";
  const auto sc =
      loadSession((dir / "s.json").string(), {test::bundledProfilesDir(), ""}, problems);
  for (const Problem& p : problems) UNSCOPED_INFO(p.str());
  REQUIRE(sc);
  CHECK(sc->trajectory.samples[0][1] == Approx(5.0 * kDeg).margin(1e-12));
  // The named column missing: the knee columns are listed.
  std::ofstream((dir / "bad.json").string())
      << R"({"kind": "trajectory", "type": "motion", "motion_file": "walk.mot", "column": "x"})";
  Problems bad;
  CHECK_FALSE(loadTrajectory((dir / "bad.json").string(), bad));
  REQUIRE_FALSE(bad.empty());
  CHECK(bad.front().str().find("knee columns found: knee_angle_r, knee_angle_l") !=
        std::string::npos);
  Problems none;
  CHECK_FALSE(parseTrajectory(R"({"kind": "trajectory", "type": "motion"})", "m.json", none));
  REQUIRE_FALSE(none.empty());
  CHECK(none.front().str().find("motion_file: is missing") != std::string::npos);
  fs::remove_all(dir);
}
