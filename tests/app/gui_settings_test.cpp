// The real kjosim executable (offscreen) run as the tests and scripts run it: a run that quits
// by itself (--quit-at-end, --quit-after) leaves the settings file as it found it, byte for
// byte, whatever its options (--speed max, --tab, --session S: no new speed, tab or recent
// file), and with KJOSIM_USER_DIR set the settings are that folder's kjosim.conf: nothing is
// read from or written to the user's config folder (XDG_CONFIG_HOME here).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;
using kjosim::test::ProcessResult;
using kjosim::test::slurp;

namespace {

const fs::path& workDir() {
  static const fs::path dir = kjosim::test::makeWorkDir("kjosim-settings-test");
  return dir;
}

fs::path userDir() {
  return workDir() / "user";
}
fs::path configDir() {
  return workDir() / "config";
}

ProcessResult gui(const std::string& args) {
  return kjosim::test::runShell(
      workDir(), "QT_QPA_PLATFORM=offscreen KJOSIM_PROFILES_DIR='" + kjosim::test::sourceDir() +
                     "/profiles' KJOSIM_USER_DIR='" + userDir().string() + "' XDG_CONFIG_HOME='" +
                     configDir().string() + "' XDG_CACHE_HOME='" + (workDir() / "cache").string() +
                     "' XDG_DATA_HOME='" + (workDir() / "data").string() + "' '" +
                     kjosim::test::guiProgram() + "' " + args);
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// Every file under `dir` (none when it does not exist).
long long filesUnder(const fs::path& dir) {
  if (!fs::exists(dir)) return 0;
  long long n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

}  // namespace

TEST_CASE("a scripted run leaves the settings as it found them, in KJOSIM_USER_DIR",
          "[gui_settings]") {
  fs::create_directories(userDir());
  const fs::path session = workDir() / "S.json";
  write(session, R"({"kind": "session", "version": 1, "profile": "reference-adult",
    "trajectory": ")" +
                     kjosim::test::sourceDir() + R"(/profiles/trajectories/paper-sinusoid.json",
    "run": {"duration_s": 1.0}})");
  const fs::path other = workDir() / "other.json";
  write(other, slurp(session));
  const fs::path settings = userDir() / "kjosim.conf";

  SECTION("no settings file: none is made, here or in the config folder") {
    const ProcessResult r =
        gui("--session '" + session.string() + "' --autostart --speed max --quit-at-end");
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK_FALSE(fs::exists(settings));
    CHECK(filesUnder(configDir()) == 0);
  }
  SECTION("a user's settings: the same bytes after two scripted runs") {
    // As the window writes them after an interactive session: speed 1x (index 2), the
    // Controller tab, another session most recent.
    const std::string before =
        "[recent]\nsessions=" + other.string() + "\n\n[run]\nspeed_index=2\n\n[window]\ntab=2\n";
    write(settings, before);
    ProcessResult r =
        gui("--session '" + session.string() + "' --autostart --speed max --quit-at-end");
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK(r.out.find("\"state\":\"Finished\"") != std::string::npos);
    CHECK(slurp(settings) == before);
    r = gui("--session '" + session.string() + "' --tab rehearse --speed 10 --quit-after 0.5");
    REQUIRE(r.code == 0);
    CHECK(slurp(settings) == before);
    CHECK(filesUnder(configDir()) == 0);
  }
}
