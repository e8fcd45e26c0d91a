// Where a test finds the source tree and the programs it runs: looked up at run time from the
// test executable's own place in the build tree, not compiled in. A path in a -D flag is part of
// every compile command, so each new checkout (CI's fresh clone) would miss the compiler cache
// for every test source; these lookups keep the objects identical in every checkout.
//
// The build folder is the nearest folder at or above the executable's that holds the marker file
// CMake writes there (kjosim-build-tree.txt, its first line the source folder; see
// engine/io/data_location.h). A test executable moved out of its build tree has no marker: the
// lookup then ends the process with a message, since no test could run without its data.
// Plain functions, any thread; the result is computed once.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace kjosim::test {

struct BuildTree {
  std::filesystem::path build;   // the build folder (build/default, build/debug, …)
  std::filesystem::path source;  // the source folder it was configured from
};

inline const BuildTree& buildTree() {
  static const BuildTree tree = [] {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    for (fs::path dir = exe.parent_path(); !ec && !dir.empty(); dir = dir.parent_path()) {
      std::ifstream marker(dir / "kjosim-build-tree.txt");
      std::string source;
      if (marker && std::getline(marker, source) && !source.empty()) return BuildTree{dir, source};
      if (dir == dir.root_path()) break;
    }
    std::fprintf(stderr,
                 "%s: no kjosim-build-tree.txt in any folder above it: run the tests "
                 "from their build tree (ctest --test-dir build/default)\n",
                 exe.c_str());
    std::exit(2);
  }();
  return tree;
}

/// The source tree's folder ("/work/kjosim"), e.g. for docs and example files.
inline std::string sourceDir() {
  return buildTree().source.string();
}
/// The bundled profiles of the source tree (profiles/, with trajectories/ and studies/).
inline std::string bundledProfilesDir() {
  return (buildTree().source / "profiles").string();
}
/// The programs of this build tree.
inline std::string cliProgram() {
  return (buildTree().build / "app" / "kjosim-cli").string();
}
inline std::string guiProgram() {
  return (buildTree().build / "app" / "kjosim").string();
}
/// Where the build writes the man pages (kjosim.1, kjosim-cli.1).
inline std::string manDir() {
  return (buildTree().build / "app").string();
}

}  // namespace kjosim::test
