// Profile folders: where bundled and user profiles live, resolving a profile by name, listing.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "io_internal.h"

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

}  // namespace

ProfileDirs defaultProfileDirs() {
  ProfileDirs d;
  if (const char* b = std::getenv("KJOSIM_PROFILES_DIR"); b && *b) {
    d.bundled = b;
  } else {
#ifdef KJOSIM_BUNDLED_DIR
    d.bundled = KJOSIM_BUNDLED_DIR;
#endif
  }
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
