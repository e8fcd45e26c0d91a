// Test support for the tests that run the real executables (kjosim-cli, kjosim) as a script
// would: a private work folder per test executable, a shell command with its stdout, stderr and
// exit code captured, and CliFolder, the prologue of every CLI test (the folder, the program
// and the variables it runs with). Catch2 REQUIREs inside, so call from a test case, on the
// test's one thread.
#pragma once

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include "test_paths.h"

namespace kjosim::test {

struct ProcessResult {
  int code;
  std::string out, err;
};

/// The whole file as bytes ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

/// A fresh folder /tmp/<prefix>-XXXXXX, made once per executable and kept for inspection.
inline std::filesystem::path makeWorkDir(const std::string& prefix) {
  std::string tmpl = "/tmp/" + prefix + "-XXXXXX";
  REQUIRE(mkdtemp(tmpl.data()) != nullptr);
  return std::filesystem::path(tmpl);
}

/// Runs `command` (a shell fragment) in `dir`, no standard input; stdout and stderr go through
/// files in `dir` so that any amount of output is captured.
inline ProcessResult runShell(const std::filesystem::path& dir, const std::string& command) {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = "cd '" + dir.string() + "' && " + command + " >'" + out.string() +
                          "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  return {WEXITSTATUS(status), slurp(out), slurp(err)};
}

/// What most CLI tests run with: the bundled profiles of the source tree and no user folder, so
/// nothing of the machine's own profiles is read (ends with a space: a command follows).
inline const std::string kBundledProfilesOnly =
    "KJOSIM_PROFILES_DIR='" + bundledProfilesDir() + "' KJOSIM_USER_DIR=/nonexistent ";

/// One test executable's work folder and its program run inside it as a script would: the
/// folder /tmp/<prefix>-XXXXXX is made at the first use and kept for inspection.
class CliFolder {
 public:
  enum class UserDir {
    AsEnvSays,  // the variables given (or the machine's) say where the user folder is
    Private,    // KJOSIM_USER_DIR=<folder>/user: a user folder of the test's own
  };
  /// `program`: the executable's path (cliProgram()); `env`: variable assignments before every
  /// command, ending with a space ("" for none); `launcher`: before the program, e.g.
  /// "timeout 60" (exit 124 on a hang).
  CliFolder(std::string prefix, std::string program, std::string env = "",
            UserDir user = UserDir::AsEnvSays, std::string launcher = "")
      : prefix_(std::move(prefix)),
        program_(std::move(program)),
        env_(std::move(env)),
        user_(user),
        launcher_(std::move(launcher)) {}

  const std::filesystem::path& dir() const {
    if (dir_.empty()) dir_ = makeWorkDir(prefix_);
    return dir_;
  }
  /// `command` (a shell fragment) in the folder, after the folder's variables.
  ProcessResult sh(const std::string& command) const {
    std::string env = env_;
    if (user_ == UserDir::Private) env += "KJOSIM_USER_DIR='" + (dir() / "user").string() + "' ";
    return runShell(dir(), env + command);
  }
  /// The program with `args` (a shell fragment); `env`: more variables for this call only.
  ProcessResult cli(const std::string& args, const std::string& env = "") const {
    return sh(env + " " + launcher_ + " '" + program_ + "' " + args);
  }
  /// `text` as the file `name` of the folder.
  void write(const std::filesystem::path& name, const std::string& text) const {
    std::ofstream(dir() / name) << text;
  }

 private:
  std::string prefix_, program_, env_;
  UserDir user_;
  std::string launcher_;
  mutable std::filesystem::path dir_;  // made at the first dir()
};

}  // namespace kjosim::test
