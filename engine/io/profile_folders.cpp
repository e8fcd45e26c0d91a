// Profile folders: where bundled and user profiles live, resolving a profile by name, listing.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "engine/io/data_location.h"
#include "engine/io/io_internal.h"

namespace kjosim {

namespace fs = std::filesystem;
using namespace io_detail;

namespace {

// The XDG base directory rule for data, as Qt's QStandardPaths::GenericDataLocation reads it.
std::string homeDataDir() {
  if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x) return x;
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.local/share";
  return ".";
}

std::string envOrEmpty(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

bool isDirectory(const fs::path& p) {
  std::error_code ec;  // unreadable or missing: not a candidate
  return fs::is_directory(p, ec);
}

// The source folder named by the build tree's marker file in `dir` ("" if none or unreadable).
std::string markerRoot(const fs::path& marker) {
  std::error_code ec;
  if (!fs::is_regular_file(marker, ec)) return "";
  std::ifstream in(marker);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

std::string DataLocation::describe() const {
  switch (origin) {
    case DataOrigin::profiles_env:
      return "from $KJOSIM_PROFILES_DIR";
    case DataOrigin::data_env:
      return "from $KJOSIM_DATA_DIR=" + evidence;
    case DataOrigin::build_tree:
      return "build tree: the source folder named in " + evidence;
    case DataOrigin::install_prefix:
      return "installed: " + evidence;
    case DataOrigin::not_found:
      break;
  }
  return "not found (" + evidence + ")";
}

DataLocation locateData(const DataLookupInput& in) {
  DataLocation loc;
  if (!in.profiles_dir_env.empty()) {
    loc.profiles = in.profiles_dir_env;
    loc.origin = DataOrigin::profiles_env;
    loc.evidence = in.profiles_dir_env;
    return loc;
  }
  if (!in.data_dir_env.empty()) {
    loc.profiles = (fs::path(in.data_dir_env) / "profiles").string();
    loc.origin = DataOrigin::data_env;
    loc.evidence = in.data_dir_env;
    return loc;
  }
  if (in.executable.empty()) {
    loc.evidence = "$KJOSIM_DATA_DIR unset and the executable's folder unknown";
    return loc;
  }
  const fs::path exe_dir = fs::path(in.executable).parent_path();
  // Build tree: app/, bench/ and tests/<room>/ are at most two folders below the build folder;
  // three levels leave room for a nested build folder and stop well before `/`.
  fs::path dir = exe_dir;
  for (int up = 0; up <= 3 && !dir.empty(); ++up) {
    const fs::path marker = dir / kBuildTreeMarker;
    const std::string root = markerRoot(marker);
    if (!root.empty() && isDirectory(fs::path(root) / "profiles")) {
      loc.profiles = (fs::path(root) / "profiles").string();
      loc.origin = DataOrigin::build_tree;
      loc.evidence = marker.string();
      return loc;
    }
    if (!dir.has_relative_path()) break;  // reached the file system's root
    dir = dir.parent_path();
  }
  // Install prefix: the relative path from GNUInstallDirs' bindir to datadir (CMake passes it;
  // "../share" for every usual prefix), then our own folder.
  const fs::path root = (exe_dir / KJOSIM_BINDIR_TO_DATADIR / "kjosim").lexically_normal();
  if (isDirectory(root / "profiles")) {
    loc.profiles = (root / "profiles").string();
    loc.origin = DataOrigin::install_prefix;
    loc.evidence = root.string();
    return loc;
  }
  loc.evidence = "no $KJOSIM_DATA_DIR, no " + std::string(kBuildTreeMarker) + " above " +
                 exe_dir.string() + ", no " + (root / "profiles").string();
  return loc;
}

std::string executablePath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);  // Linux; "" elsewhere
  return ec ? "" : p.string();
}

DataLocation locateData() {
  return locateData(
      {envOrEmpty("KJOSIM_PROFILES_DIR"), envOrEmpty("KJOSIM_DATA_DIR"), executablePath()});
}

ProfileDirs defaultProfileDirs() {
  ProfileDirs d;
  d.bundled = locateData().profiles;  // one lookup for CLI and GUI (engine/io/data_location.h)
  if (const char* u = std::getenv("KJOSIM_USER_DIR"); u && *u) {
    d.user = u;
  } else {
    // QStandardPaths::AppDataLocation of the GUI + "/profiles" (see io.h).
    d.user = homeDataDir() + "/" + kOrganisationName + "/" + kApplicationName + "/profiles";
  }
  return d;
}

std::optional<Profile> resolveProfile(const std::string& name, const ProfileDirs& dirs,
                                      Problems& problems, std::string* resolved) {
  const bool looks_like_path = name.find('/') != std::string::npos ||
                               (name.size() > 5 && name.substr(name.size() - 5) == ".json");
  std::string path;
  if (looks_like_path) {
    path = name;
  } else {
    for (const auto& dir : {dirs.user, dirs.bundled}) {
      if (dir.empty()) continue;
      const std::string candidate = dir + "/" + name + ".json";
      std::error_code ec;  // a name too long for a file name is just not a profile
      if (fs::is_regular_file(candidate, ec)) {
        path = candidate;
        break;
      }
    }
    if (path.empty()) {
      std::string known;
      for (const auto& e : listProfiles(dirs)) known += (known.empty() ? "" : ", ") + e.name;
      problems.push_back({name, "", "is not a bundled or user profile (known: " + known + ")"});
      return std::nullopt;
    }
  }
  if (resolved) *resolved = path;
  return loadProfile(path, problems);
}

std::vector<std::string> bundledTrajectoryNames(const ProfileDirs& dirs) {
  std::vector<std::string> names;
  std::error_code ec;
  const fs::path dir = fs::path(dirs.bundled) / "trajectories";
  if (dirs.bundled.empty() || !fs::is_directory(dir, ec)) return names;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    if (it->is_regular_file(type_ec) && it->path().extension() == ".json")
      names.push_back(it->path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<TrajectorySpec> resolveBundledTrajectory(const std::string& name,
                                                       const ProfileDirs& dirs, Problems& problems,
                                                       std::string* resolved) {
  const fs::path path = fs::path(dirs.bundled) / "trajectories" / (name + ".json");
  std::error_code ec;  // a name too long for a file name is just not a trajectory
  if (dirs.bundled.empty() || name.find('/') != std::string::npos ||
      !fs::is_regular_file(path, ec)) {
    std::string known;
    for (const auto& n : bundledTrajectoryNames(dirs)) known += (known.empty() ? "" : ", ") + n;
    problems.push_back({excerpt(name, 60), "",
                        "is not a bundled trajectory (known: " + known +
                            "); a file is named by a path with its extension"});
    return std::nullopt;
  }
  if (resolved) *resolved = path.string();
  return loadTrajectory(path.string(), problems);
}

std::vector<ProfileEntry> listProfiles(const ProfileDirs& dirs) {
  std::vector<ProfileEntry> out;
  for (int pass = 0; pass < 2; ++pass) {
    const std::string& dir = pass == 0 ? dirs.bundled : dirs.user;
    std::error_code ec;
    if (dir.empty() || !fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    // increment(ec) and is_regular_file(ec): the range-for forms throw on an I/O error.
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code type_ec;
      if (it->is_regular_file(type_ec) && it->path().extension() == ".json")
        files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      ProfileEntry e{f.stem().string(), f.string(), pass == 0, std::nullopt, {}};
      Problems problems;
      e.profile = loadProfile(f.string(), problems);
      if (!problems.empty()) e.problem = problems.front().str();
      out.push_back(std::move(e));
    }
  }
  return out;
}

}  // namespace kjosim
