// kjosim-cli against hostile paths (issue 22, items 3, 4, 10): links planted at the names the
// recorder picks, a link as the output, devices (/dev/null, /dev/full) and FIFOs as outputs and
// inputs. Every command runs under `timeout`, so a hang is a failure (exit 124), not a stuck suite.
// Devices are private nodes made by mknod when running as root, so a regression cannot replace
// the machine's /dev/null; the one case on the real /dev/null runs only as root and checks it is
// still a character device afterwards.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;

namespace {

using Result = kjosim::test::ProcessResult;
using kjosim::test::slurp;

// kjosim-cli under a 60 s deadline (exit 124 if it hangs), with private folders.
const kjosim::test::CliFolder work("kjosim-hostile-paths-test", kjosim::test::cliProgram(),
                                   "KJOSIM_PROFILES_DIR='" + kjosim::test::bundledProfilesDir() +
                                       "' ",
                                   kjosim::test::CliFolder::UserDir::Private, "timeout 60");

bool isKind(const fs::path& p, mode_t kind) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && (st.st_mode & S_IFMT) == kind;
}

/// A private character device (1,minor: 3 = null, 7 = full) in the work folder as root, else the
/// system's (which an unprivileged regression cannot replace).
std::string device(const std::string& name, unsigned minor) {
  const fs::path p = work.dir() / name;
  if (::geteuid() == 0 && (fs::exists(fs::symlink_status(p)) ||
                           ::mknod(p.c_str(), S_IFCHR | 0666, makedev(1, minor)) == 0))
    return p.string();
  return "/dev/" + name;
}

const std::string kShortRun = "run --duration 0.2 ";
const std::string kAbortingRun =
    "run --set gamma=10000 --set Mbar=0.001 --set i_max=100 ";  // aborts at t = 0.084 s

}  // namespace

TEST_CASE("run --out: a link planted at FILE.partial is not followed", "[hostile]") {
  work.write("victim1.txt", "precious\n");
  fs::create_symlink("victim1.txt", work.dir() / "run.csv.partial");
  const Result r = work.cli(kShortRun + "--out run.csv");
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(slurp(work.dir() / "victim1.txt") == "precious\n");
  CHECK(isKind(work.dir() / "run.csv", S_IFREG));
  CHECK_THAT(slurp(work.dir() / "run.csv"), Catch::StartsWith("t_s,theta_d_rad"));
  CHECK_FALSE(fs::exists(fs::symlink_status(work.dir() / "run.csv.partial")));
}

TEST_CASE("run --out: a link planted at FILE.aborted is left alone; rows stay in FILE.partial",
          "[hostile]") {
  work.write("victim2.txt", "precious\n");
  fs::create_symlink("victim2.txt", work.dir() / "abort.csv.aborted");
  const Result r = work.cli(kAbortingRun + "--out abort.csv");
  CHECK(r.code == 3);
  CHECK_THAT(r.err, Catch::Contains("rows recorded up to then are in abort.csv.partial"));
  CHECK(slurp(work.dir() / "victim2.txt") == "precious\n");
  CHECK(isKind(work.dir() / "abort.csv.aborted", S_IFLNK));
  CHECK_THAT(slurp(work.dir() / "abort.csv.partial"), Catch::StartsWith("t_s,"));
}

TEST_CASE("run --out/--metrics: a link to a file is refused before the run", "[hostile]") {
  work.write("victim3.txt", "precious\n");
  fs::create_symlink("victim3.txt", work.dir() / "linked.csv");
  fs::create_symlink("victim3.txt", work.dir() / "linked.json");
  for (const char* args : {"--out linked.csv", "--metrics linked.json"}) {
    CAPTURE(args);
    const Result r = work.cli(kShortRun + args);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(": cannot be written: is a symbolic link"));
    CHECK(r.out.empty());  // refused before the run
  }
  CHECK(slurp(work.dir() / "victim3.txt") == "precious\n");
  CHECK(isKind(work.dir() / "linked.csv", S_IFLNK));
  CHECK(isKind(work.dir() / "linked.json", S_IFLNK));
}

TEST_CASE("run --out/--metrics on a character device: written in place, never replaced",
          "[hostile]") {
  const std::string null = device("null", 3);
  const Result r = work.cli(kShortRun + "--out " + null + " --metrics " + null);
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("\"steps\":201"));
  CHECK(isKind(null, S_IFCHR));
  CHECK_FALSE(fs::exists(fs::symlink_status(null + ".partial")));
}

TEST_CASE("run --out/--metrics on /dev/full: exit 2, no space left on device", "[hostile]") {
  const std::string full = device("full", 7);
  for (const std::string& args : {"--out " + full, "--metrics " + full}) {
    CAPTURE(args);
    const Result r = work.cli(kShortRun + args);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("No space left on device"));
    CHECK(isKind(full, S_IFCHR));
  }
}

TEST_CASE("run --out on a FIFO with no reader: refused at once, still a FIFO", "[hostile]") {
  const fs::path fifo = work.dir() / "out.fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  for (const char* args : {"--out out.fifo", "--metrics out.fifo"}) {
    CAPTURE(args);
    const Result r = work.cli(kShortRun + args);
    CHECK(r.code == 2);  // 124: it hung
    CHECK_THAT(r.err, Catch::Contains("out.fifo: cannot be written: is a FIFO with no reader") ||
                          Catch::Contains("out.fifo: is a FIFO with no reader"));
    CHECK(isKind(fifo, S_IFIFO));
  }
}

TEST_CASE("tune --out on a device: the session goes there, no report beside it", "[hostile]") {
  std::ofstream(work.dir() / "short.json")
      << R"({"kind": "session", "profile": "reference-adult", "trajectory": ")" +
             kjosim::test::bundledProfilesDir() +
             R"(/trajectories/paper-sinusoid.json", "run": {"duration_s": 2}})";
  const std::string null = device("null", 3);
  const Result r = work.cli("tune --session short.json --budget 4 --long-session 4 --out " + null);
  INFO(r.err);
  CHECK((r.code == 0 || r.code == 4));
  CHECK_THAT(r.out, Catch::Contains("no report: --out is a device or FIFO, not a file"));
  CHECK(isKind(null, S_IFCHR));
  CHECK_FALSE(fs::exists(fs::symlink_status(null + ".report.json")));
}

TEST_CASE("validate, run --session and study on a FIFO with no writer: exit 2 at once",
          "[hostile]") {
  const fs::path fifo = work.dir() / "x.json";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const std::string expected =
      "x.json: is not a regular file (a FIFO); kjosim reads only regular files";
  for (const char* args : {"validate x.json", "run --session x.json", "study x.json --out st",
                           "tune --session x.json --out t.json"}) {
    CAPTURE(args);
    const Result r = work.cli(args);
    CHECK(r.code == 2);  // 124: it hung
    CHECK_THAT(r.err, Catch::Contains(expected));
  }
}

TEST_CASE("run and tune --out /dev/null as root: /dev/null stays a character device",
          "[hostile][devnull]") {
  if (::geteuid() != 0 || !isKind("/dev/null", S_IFCHR)) {
    WARN("not root or no /dev/null: skipped");
    return;
  }
  const Result r = work.cli(kShortRun + "--out /dev/null --metrics /dev/null");
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(isKind("/dev/null", S_IFCHR));
  CHECK_FALSE(fs::exists(fs::symlink_status("/dev/null.partial")));
  std::ofstream(work.dir() / "short2.json")
      << R"({"kind": "session", "profile": "reference-adult", "trajectory": ")" +
             kjosim::test::bundledProfilesDir() +
             R"(/trajectories/paper-sinusoid.json", "run": {"duration_s": 2}})";
  const Result t =
      work.cli("tune --session short2.json --budget 4 --long-session 4 --out /dev/null");
  INFO(t.err);
  CHECK((t.code == 0 || t.code == 4));
  CHECK(isKind("/dev/null", S_IFCHR));
  CHECK_FALSE(fs::exists(fs::symlink_status("/dev/null.report.json")));
}
