// Where the bundled data (profiles, trajectories, example studies) lives: the one lookup the CLI,
// the GUI, the benchmarks and defaultProfileDirs() share, so a build tree, an installed package
// and a relocated install all find their data the same way. docs/packaging.md has the rules.
//
// The data root is a folder holding `profiles/` (with `profiles/trajectories/` and
// `profiles/studies/` inside, as in the source tree). It is looked up in this order; the first
// rule that applies wins:
//   1. $KJOSIM_PROFILES_DIR, the profiles folder itself (kept for tests and older scripts);
//   2. $KJOSIM_DATA_DIR, a data root (a packager's or user's explicit choice wins over anything
//      found on disk, and is used even if it has no profiles/: the CLI then says so);
//   3. the build tree: a file kjosim-build-tree.txt (written by CMake into the build folder) in
//      the executable's folder or up to three folders above it, naming the source folder;
//   4. the install prefix: <executable's folder>/../share/kjosim (GNUInstallDirs' bindir to
//      datadir, so /usr/bin/kjosim-cli reads /usr/share/kjosim).
// No path of the build machine is compiled in. Plain functions: reentrant, any thread; the
// environment and /proc/self/exe are read on each call of locateData().
#pragma once

#include <string>

namespace kjosim {

/// Which rule of the order above found the data.
enum class DataOrigin { profiles_env, data_env, build_tree, install_prefix, not_found };

struct DataLocation {
  std::string profiles;  // the bundled profiles folder ("" when not_found)
  DataOrigin origin = DataOrigin::not_found;
  std::string evidence;  // what the rule looked at: the variable, marker file or prefix folder
  /// One line for people, e.g. "installed: /usr/bin/../share/kjosim".
  std::string describe() const;
};

/// The inputs of the lookup, so the order can be tested without touching the environment.
struct DataLookupInput {
  std::string profiles_dir_env;  // $KJOSIM_PROFILES_DIR ("" = unset)
  std::string data_dir_env;      // $KJOSIM_DATA_DIR ("" = unset)
  std::string executable;        // absolute path of the running program ("" = unknown)
};

/// The name of the marker file CMake writes into the build folder (its first line: the source
/// folder, the build tree's data root).
inline constexpr char kBuildTreeMarker[] = "kjosim-build-tree.txt";

DataLocation locateData(const DataLookupInput& input);
/// locateData() with the environment and this process's executable (/proc/self/exe).
DataLocation locateData();
/// The absolute path of the running executable, "" if the system does not say.
std::string executablePath();

}  // namespace kjosim
