// `kjosim-cli profiles` says where the bundled profiles came from: the folder and the rule of
// engine/io/data_location.h that found it (build tree, $KJOSIM_DATA_DIR, $KJOSIM_PROFILES_DIR), and
// a run reads its profile from that folder.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;

namespace {

// Without the data variables of the environment the test runs in: each case sets its own.
const kjosim::test::CliFolder work("kjosim-profiles-source-test", kjosim::test::cliProgram(),
                                   "env -u KJOSIM_PROFILES_DIR -u KJOSIM_DATA_DIR ");

kjosim::test::ProcessResult profiles(const std::string& env) {
  return work.cli("profiles", env + " KJOSIM_USER_DIR=/nonexistent");
}

}  // namespace

TEST_CASE("profiles: the build tree's profiles, found through the marker", "[cli][data]") {
  const auto r = profiles("");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("reference-adult        bundled"));
  CHECK_THAT(r.out,
             Catch::Contains("\nbundled: " + fs::path(kjosim::test::bundledProfilesDir()).string() +
                             " (build tree: the source folder named in "));
  CHECK_THAT(r.out, Catch::Contains("kjosim-build-tree.txt)\n"));
}

TEST_CASE("profiles: $KJOSIM_DATA_DIR and $KJOSIM_PROFILES_DIR say so", "[cli][data]") {
  const fs::path data = work.dir() / "data";
  fs::create_directories(data / "profiles");
  fs::copy_file(fs::path(kjosim::test::bundledProfilesDir()) / "paediatric.json",
                data / "profiles" / "only-child.json", fs::copy_options::overwrite_existing);
  auto r = profiles("KJOSIM_DATA_DIR='" + data.string() + "'");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("only-child             bundled"));
  CHECK_THAT(r.out, !Catch::Contains("reference-adult"));
  CHECK_THAT(r.out, Catch::Contains("\nbundled: " + (data / "profiles").string() +
                                    " (from $KJOSIM_DATA_DIR=" + data.string() + ")\n"));
  r = profiles("KJOSIM_PROFILES_DIR='" + (data / "profiles").string() + "' KJOSIM_DATA_DIR=/x");
  CHECK_THAT(r.out, Catch::Contains(" (from $KJOSIM_PROFILES_DIR)\n"));
  // A set but empty data folder: nothing listed, and the footer names it (no silent fallback).
  r = profiles("KJOSIM_DATA_DIR=/nonexistent-kjosim-data");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, !Catch::Contains(" bundled "));
  CHECK_THAT(r.out, Catch::Contains("bundled: /nonexistent-kjosim-data/profiles"));
}
