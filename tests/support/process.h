// Test support for the tests that run the real executables (kjosim-cli, kjosim) as a script
// would: a private work folder per test executable, a shell command with its stdout, stderr and
// exit code captured. Catch2 REQUIREs inside, so call from a test case.
#pragma once

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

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

}  // namespace kjosim::test
