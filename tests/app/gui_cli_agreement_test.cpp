// `kjosim --session F --autostart --speed max --quit-after N` (the real GUI executable,
// offscreen) and `kjosim-cli run --session F` must report the same metrics for the same session:
// every key the CLI prints, except wall_time_s (the GUI prints 0: its wall time is paced), with
// exactly the same value. Both go through the same engine with the same inputs, so nothing but
// exact equality is legitimate; a difference means the GUI ran something else (issue 8 item 1:
// QGuiApplication took "--session FILE" out of argv, so the default scenario ran).
//
// The sessions are not written for the test: they are built from the bundled profiles and
// example exercises (profiles/, profiles/trajectories/, docs/screenshots/fast-return.json),
// varied in profile, exercise, controller, switching, duration, control period and substeps,
// by name/path and inline. A session the CLI refuses must not run in the GUI either.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Result = kjosim::test::ProcessResult;
using kjosim::test::slurp;

const fs::path& workDir() {
  static const fs::path dir = kjosim::test::makeWorkDir("kjosim-app-test");
  return dir;
}

/// Runs `exe args` in the work folder with a private user, settings and cache folder (the GUI
/// must neither read nor leave the developer's window state or recordings).
Result run(const std::string& exe, const std::string& args) {
  const fs::path home = workDir() / "home";
  return kjosim::test::runShell(
      workDir(), "KJOSIM_USER_DIR='" + (home / "user").string() + "' XDG_CONFIG_HOME='" +
                     (home / "config").string() + "' XDG_CACHE_HOME='" + (home / "cache").string() +
                     "' XDG_DATA_HOME='" + (home / "data").string() + "' '" + exe + "' " + args);
}

json readJson(const fs::path& p) {
  return json::parse(slurp(p));
}

/// The GUI's summary line (the last line of its stdout that starts with '{').
json guiSummary(const std::string& out) {
  std::string last;
  std::size_t start = 0;
  while (start < out.size()) {
    std::size_t end = out.find('\n', start);
    if (end == std::string::npos) end = out.size();
    const std::string line = out.substr(start, end - start);
    if (!line.empty() && line.front() == '{') last = line;
    start = end + 1;
  }
  REQUIRE_FALSE(last.empty());
  return json::parse(last);
}

/// Every metric key but the wall time, exactly equal, and no key on one side only.
void requireSameMetrics(const json& cli, const json& gui, const std::string& name) {
  INFO("session " << name << "\nCLI " << cli.dump() << "\nGUI " << gui.dump());
  REQUIRE(cli.is_object());
  REQUIRE(gui.is_object());
  for (const auto& [key, value] : cli.items()) {
    if (key == "wall_time_s") continue;
    INFO("metric " << key);
    REQUIRE(gui.contains(key));
    CHECK(gui.at(key) == value);
  }
  for (const auto& [key, value] : gui.items()) {
    INFO("metric only in the GUI: " << key);
    CHECK(cli.contains(key));
  }
}

struct Variant {
  std::string name;
  json session;
};

std::vector<Variant> variants() {
  const fs::path src = kjosim::test::sourceDir();
  const fs::path tr = src / "profiles" / "trajectories";
  std::vector<std::string> trajectories;
  for (const char* f : {"slow-cpm.json", "seated-extension.json", "flexion-hold.json",
                        "recorded-swing.json", "recorded-swing.csv", "paper-sinusoid.json"})
    trajectories.push_back((tr / f).string());
  trajectories.push_back((src / "docs" / "screenshots" / "fast-return.json").string());
  const std::vector<std::string> profiles = {"spastic-adult", "paediatric",     "large-adult",
                                             "small-elderly", "spasm-episodes", "reference-adult"};
  const std::vector<std::pair<std::string, std::string>> controllers = {
      {"itsmc", "tanh"}, {"ismc", "sat"},     {"ffoasmc", "pseudo"}, {"ffoasmc", "sign"},
      {"itsmc", "sat"},  {"ffoasmc", "tanh"}, {"ismc", "pseudo"}};
  const double durations_s[] = {3.0, 4.5, 2.0, 5.0, 3.5, 2.5, 4.0};
  const double dts_s[] = {2e-3, 1e-3, 5e-4, 1e-3, 2e-3, 1e-3, 1e-3};
  const long long substeps[] = {5, 20, 10, 4, 8, 10, 12};

  std::vector<Variant> out;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    json s = {{"kind", "session"}, {"version", 1}};
    s["profile"] = profiles[i % profiles.size()];
    s["trajectory"] = trajectories[i];
    s["controller"] = {{"type", controllers[i].first}, {"switching", controllers[i].second}};
    s["run"] = {{"duration_s", durations_s[i]}, {"dt_s", dts_s[i]}, {"substeps", substeps[i]}};
    out.push_back({"by-name-" + std::to_string(i), s});
  }
  // Inline copies of bundled files, edited: the profile drop-down cannot name them.
  {
    json profile = readJson(src / "profiles" / "small-elderly.json");
    profile.erase("kind");
    profile.erase("version");
    profile["patient"]["body_mass_kg"] = 63.5;
    json trajectory = readJson(tr / "seated-extension.json");
    trajectory.erase("kind");
    trajectory.erase("version");
    json s = {
        {"kind", "session"}, {"version", 1}, {"profile", profile}, {"trajectory", trajectory}};
    s["controller"] = {{"type", "ffoasmc"}, {"rho", 2.75}, {"lambda", 0.35}, {"psi0", "nominal"}};
    s["run"] = {{"duration_s", 4.0}, {"theta0_deg", 90.0}, {"substeps", 6}};
    out.push_back({"inline-profile-trajectory", s});
  }
  {
    // The fast return breaks the default limits; with the limits raised it is a valid session.
    json profile = readJson(src / "profiles" / "large-adult.json");
    profile.erase("kind");
    profile.erase("version");
    profile["limits"]["max_velocity_deg_s"] = 400.0;
    profile["limits"]["max_acceleration_deg_s2"] = 5000.0;
    json s = {{"kind", "session"},
              {"version", 1},
              {"profile", profile},
              {"trajectory", (src / "docs" / "screenshots" / "fast-return.json").string()}};
    s["controller"] = {{"type", "ffoasmc"}, {"switching", "tanh"}, {"k", 2.5}};
    s["run"] = {{"duration_s", 5.0}, {"dt_s", 1e-3}, {"substeps", 10}, {"theta0_deg", 30.0}};
    out.push_back({"fast-return-raised-limits", s});
  }
  {
    json s = {{"kind", "session"},
              {"version", 1},
              {"profile", (src / "profiles" / "spasm-episodes.json").string()},
              {"trajectory", (tr / "flexion-hold.json").string()}};
    s["controller"] = {{"type", "ffoasmc"}, {"regressor", "extended"}, {"switching", "sat"}};
    s["run"] = {{"duration_s", 3.0}, {"fractional", "reference"}, {"theta0_deg", 12.5}};
    out.push_back({"profile-file-extended-regressor", s});
  }
  return out;
}

}  // namespace

TEST_CASE("kjosim --session runs the session's scenario: GUI metrics == CLI metrics", "[app]") {
  int valid = 0;
  for (const Variant& v : variants()) {
    const fs::path file = workDir() / (v.name + ".json");
    std::ofstream(file) << v.session.dump(2);
    const Result cli = run(kjosim::test::cliProgram(), "run --session '" + file.string() + "'");
    // The deadline is generous; --quit-at-end prints as soon as the run has ended.
    const Result gui =
        run(kjosim::test::guiProgram(), "--session '" + file.string() +
                                            "' --autostart --speed max --quit-after 120 "
                                            "--quit-at-end");
    INFO("session " << v.name << "\n"
                    << v.session.dump() << "\nCLI stderr: " << cli.err
                    << "\nGUI stderr: " << gui.err);
    if (cli.code != 0) {
      // Refused by the CLI (e.g. the exercise breaks the profile's limits): the GUI must not
      // run it either, and must say why, with the CLI's words.
      CHECK(cli.code == 2);
      const std::string first_problem = cli.err.substr(0, cli.err.find('\n'));
      CHECK(gui.err.find(first_problem) != std::string::npos);
      if (gui.code == 0) CHECK(guiSummary(gui.out).at("state") == "Idle");
      continue;
    }
    REQUIRE(gui.code == 0);
    const json summary = guiSummary(gui.out);
    ++valid;
    CHECK(summary.at("state") == "Finished");
    requireSameMetrics(json::parse(cli.out), summary.at("metrics"), v.name);
  }
  CHECK(valid >= 6);  // most variants are runnable sessions, not refusals
}

TEST_CASE("kjosim --session F --autostart --quit-after N, literally, on a short session", "[app]") {
  // The command of the issue, no --quit-at-end: N is far above what 2 simulated seconds at max
  // speed take even on a loaded machine, and the state says the run had ended.
  json s = {{"kind", "session"}, {"version", 1}, {"profile", "paediatric"}};
  s["trajectory"] =
      (fs::path(kjosim::test::sourceDir()) / "profiles" / "trajectories" / "seated-extension.json")
          .string();
  s["controller"] = {{"type", "itsmc"}, {"switching", "tanh"}, {"k", 1.5}};
  s["run"] = {{"duration_s", 2.0}, {"dt_s", 2e-3}, {"theta0_deg", 90.0}};
  const fs::path file = workDir() / "literal.json";
  std::ofstream(file) << s.dump(2);
  const Result cli = run(kjosim::test::cliProgram(), "run --session '" + file.string() + "'");
  REQUIRE(cli.code == 0);
  const Result gui =
      run(kjosim::test::guiProgram(),
          "--session '" + file.string() + "' --autostart --speed max --quit-after 8");
  INFO("GUI stderr: " << gui.err);
  REQUIRE(gui.code == 0);
  const json summary = guiSummary(gui.out);
  REQUIRE(summary.at("state") == "Finished");
  requireSameMetrics(json::parse(cli.out), summary.at("metrics"), "literal");
  // The short forms reach the GUI too.
  const Result gui_eq =
      run(kjosim::test::guiProgram(), "--session='" + file.string() +
                                          "' --autostart --speed max --quit-after 60 "
                                          "--quit-at-end");
  REQUIRE(gui_eq.code == 0);
  requireSameMetrics(json::parse(cli.out), guiSummary(gui_eq.out).at("metrics"), "--session=");
}

TEST_CASE("kjosim --session with a missing file fails like the CLI", "[app]") {
  const Result gui =
      run(kjosim::test::guiProgram(), "--session does-not-exist.json --quit-after 5");
  CHECK(gui.code == 2);
  CHECK(gui.err.find("does-not-exist.json") != std::string::npos);
  const Result empty = run(kjosim::test::guiProgram(), "--session= --quit-after 5");
  CHECK(empty.code == 2);
}

TEST_CASE("the process exits promptly once the window has closed", "[app]") {
  // Issue 8 item 15 ("lingers 1.2-1.7 s after the window closes"). Measured from the summary
  // line, printed just before close(), to the end of the process: the engine thread of a
  // running 1x run is stopped and joined, the window and its buffers are freed, the recording
  // is removed. Typically 50-300 ms on the loaded 2-core machine; 1 s would be a wait somewhere.
  for (const char* args : {"--autostart --continuous --speed 1 --quit-after 3",
                           "--autostart --speed max --duration 300 --quit-after 4"}) {
    const fs::path home = workDir() / "home";
    const std::string cmd = "cd '" + workDir().string() + "' && XDG_CONFIG_HOME='" +
                            (home / "config").string() + "' XDG_CACHE_HOME='" +
                            (home / "cache").string() + "' '" + kjosim::test::guiProgram() + "' " +
                            args + " 2>/dev/null";
    FILE* p = popen(cmd.c_str(), "r");
    REQUIRE(p != nullptr);
    char line[8192];
    const bool got = std::fgets(line, sizeof line, p) != nullptr;
    const auto printed = std::chrono::steady_clock::now();
    const int status = pclose(p);
    const double close_to_exit_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - printed)
            .count();
    REQUIRE(got);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    WARN(args << ": close to exit " << close_to_exit_ms << " ms");
    CHECK(close_to_exit_ms < 1000.0);
  }
}
