// The data lookup of engine/io/data_location.h: its documented order ($KJOSIM_PROFILES_DIR,
// $KJOSIM_DATA_DIR, the build tree's marker, the install prefix relative to the executable) on
// folders laid out as a build tree and as an installed prefix, and the real process's answer.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/test_paths.h"
#include "engine/io/data_location.h"
#include "engine/io/io.h"

namespace fs = std::filesystem;
using namespace kjosim;

namespace {

fs::path scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() /
                       ("kjosim-data-location-" + std::to_string(static_cast<long>(getpid())));
    fs::remove_all(d);
    // An installed prefix: <prefix>/bin/kjosim-cli and <prefix>/share/kjosim/profiles/.
    fs::create_directories(d / "prefix/bin");
    fs::create_directories(d / "prefix/share/kjosim/profiles");
    // A source tree and a build tree whose marker names it; the build tree also has a
    // share/kjosim (as after `cmake --install --prefix build/...`): the marker must win.
    fs::create_directories(d / "src/profiles");
    fs::create_directories(d / "build/app");
    fs::create_directories(d / "build/tests/engine");
    fs::create_directories(d / "build/share/kjosim/profiles");
    std::ofstream(d / "build" / kBuildTreeMarker) << (d / "src").string() << "\n";
    // A marker naming a folder without profiles/ is not a build tree.
    fs::create_directories(d / "stale/bin");
    fs::create_directories(d / "stale/share/kjosim/profiles");
    std::ofstream(d / "stale" / kBuildTreeMarker) << (d / "gone").string() << "\n";
    fs::create_directories(d / "empty/bin");
    return d;
  }();
  return dir;
}

std::string at(const char* relative) {
  return (scratch() / relative).string();
}

}  // namespace

TEST_CASE("data lookup: an installed prefix is found relative to the executable", "[data]") {
  const DataLocation loc = locateData({"", "", at("prefix/bin/kjosim-cli")});
  CHECK(loc.origin == DataOrigin::install_prefix);
  CHECK(loc.profiles == at("prefix/share/kjosim/profiles"));
  CHECK(loc.describe() == "installed: " + at("prefix/share/kjosim"));
}

TEST_CASE("data lookup: the build tree's marker, from any folder of the build", "[data]") {
  for (const char* exe : {"build/app/kjosim-cli", "build/tests/engine/io_test"}) {
    INFO(exe);
    const DataLocation loc = locateData({"", "", at(exe)});
    CHECK(loc.origin == DataOrigin::build_tree);
    CHECK(loc.profiles == at("src/profiles"));
    CHECK(loc.evidence == at("build/kjosim-build-tree.txt"));
  }
  // A marker whose source folder has no profiles/ is skipped; the prefix rule then applies.
  const DataLocation stale = locateData({"", "", at("stale/bin/kjosim")});
  CHECK(stale.origin == DataOrigin::install_prefix);
  CHECK(stale.profiles == at("stale/share/kjosim/profiles"));
}

TEST_CASE("data lookup: $KJOSIM_DATA_DIR wins over the build tree and the prefix", "[data]") {
  for (const char* exe : {"build/app/kjosim-cli", "prefix/bin/kjosim-cli", ""}) {
    INFO(exe);
    const DataLocation loc = locateData({"", at("elsewhere"), *exe ? at(exe) : ""});
    CHECK(loc.origin == DataOrigin::data_env);
    // Used even though it does not exist: an explicit choice is not silently replaced.
    CHECK(loc.profiles == at("elsewhere/profiles"));
  }
  // $KJOSIM_PROFILES_DIR (the profiles folder itself) wins over $KJOSIM_DATA_DIR.
  const DataLocation loc = locateData({at("mine"), at("elsewhere"), at("build/app/kjosim-cli")});
  CHECK(loc.origin == DataOrigin::profiles_env);
  CHECK(loc.profiles == at("mine"));
}

TEST_CASE("data lookup: nothing found says what was looked at", "[data]") {
  const DataLocation loc = locateData({"", "", at("empty/bin/kjosim")});
  CHECK(loc.origin == DataOrigin::not_found);
  CHECK(loc.profiles.empty());
  CHECK_THAT(loc.describe(), Catch::Contains(at("empty/share/kjosim/profiles")));
  CHECK(locateData({"", "", ""}).origin == DataOrigin::not_found);
}

TEST_CASE("data lookup: this test program finds the source tree through the marker", "[data]") {
  // ctest runs this binary from the build folder; without the variables the build tree rule
  // must find the very folder the tests read their fixtures from.
  unsetenv("KJOSIM_PROFILES_DIR");
  unsetenv("KJOSIM_DATA_DIR");
  const DataLocation loc = locateData();
  CHECK(loc.origin == DataOrigin::build_tree);
  CHECK(fs::equivalent(loc.profiles, kjosim::test::bundledProfilesDir()));
  CHECK(defaultProfileDirs().bundled == loc.profiles);
  setenv("KJOSIM_DATA_DIR", at("prefix/share/kjosim").c_str(), 1);
  CHECK(defaultProfileDirs().bundled == at("prefix/share/kjosim/profiles"));
  unsetenv("KJOSIM_DATA_DIR");
  fs::remove_all(scratch());
}
