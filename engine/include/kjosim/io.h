// Loading and saving profiles, trajectories and sessions (JSON, via nlohmann::json) and
// trajectory CSV files, with validation that names the file, the field (or CSV line), the rule
// and the value. Problems are collected, not thrown: a caller prints all of them at once.
//
// Files are written atomically (temporary file in the same folder, then rename), so a failed
// write never leaves a half file under the real name. Functions are reentrant; no shared state.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kjosim/problem.h"
#include "kjosim/profile.h"
#include "kjosim/simulator.h"
#include "kjosim/trajectory.h"

namespace kjosim {

constexpr std::size_t kMaxInputBytes = 10 * 1024 * 1024;  // larger files are refused

/// Reads a whole text file (size limit, UTF-8 check). Returns nullopt and adds a problem on
/// failure.
std::optional<std::string> readTextFile(const std::string& path, Problems& problems);

std::optional<Profile> parseProfile(const std::string& text, const std::string& file,
                                    Problems& problems);
std::optional<TrajectorySpec> parseTrajectory(const std::string& text, const std::string& file,
                                              Problems& problems);
/// CSV with a header "t_s,theta_deg" or "t_s,theta_rad" (optionally more columns, ignored).
std::optional<TrajectorySpec> parseTrajectoryCsv(const std::string& text, const std::string& file,
                                                 Problems& problems);

/// The organisation and application names the GUI gives Qt. With them Qt's AppDataLocation is
/// <XDG data home>/KJOSim/kjosim, the folder above ProfileDirs::user.
inline constexpr char kOrganisationName[] = "KJOSim";
inline constexpr char kApplicationName[] = "kjosim";

/// Where bundled and user profiles are looked up.
struct ProfileDirs {
  std::string bundled;  // profiles/ of the source tree or the installed share folder
  std::string user;     // $KJOSIM_USER_DIR, else <XDG data home>/KJOSim/kjosim/profiles
};
/// The folders of the CLI and the GUI alike: the one place the user folder is computed.
/// bundled: locateData().profiles (kjosim/data_location.h: $KJOSIM_PROFILES_DIR,
/// $KJOSIM_DATA_DIR, the build tree, the install prefix, in that order). user: $KJOSIM_USER_DIR,
/// else $XDG_DATA_HOME (or $HOME/.local/share) + "/KJOSim/kjosim/profiles", which is Qt's
/// QStandardPaths::AppDataLocation + "/profiles" under kOrganisationName / kApplicationName
/// (tests/ui/profile_store_test.cpp checks that equality). Reads the environment on each call.
ProfileDirs defaultProfileDirs();

std::optional<Profile> loadProfile(const std::string& path, Problems& problems);
/// A bundled or user profile by name, or a file path (anything with '/' or ending in .json).
std::optional<Profile> resolveProfile(const std::string& name_or_path, const ProfileDirs& dirs,
                                      Problems& problems, std::string* resolved_path = nullptr);
/// A trajectory JSON or CSV file (by extension).
std::optional<TrajectorySpec> loadTrajectory(const std::string& path, Problems& problems);

struct ProfileEntry {
  std::string name;  // file stem
  std::string path;
  bool bundled;
  std::optional<Profile> profile;  // nullopt if the file is invalid
  std::string problem;             // first problem, if invalid
};
std::vector<ProfileEntry> listProfiles(const ProfileDirs& dirs);

/// A session: profile (bundled/user name, file or inline), trajectory (file or inline),
/// controller and run settings. Paths inside are relative to the session file.
std::optional<Scenario> loadSession(const std::string& path, const ProfileDirs& dirs,
                                    Problems& problems);
std::optional<Scenario> parseSession(const std::string& text, const std::string& file,
                                     const ProfileDirs& dirs, Problems& problems);

/// Detects the kind of a JSON file from its "kind" field ("profile", "trajectory", "session").
std::string detectKind(const std::string& text);

std::string profileToJson(const Profile& profile);
std::string trajectoryToJson(const TrajectorySpec& spec);
std::string sessionToJson(const Scenario& scenario);

/// Writes via a temporary file in the same folder, fsync and rename: the one atomic writer of the
/// project (the GUI's writeFileMakingDirs calls it too). The folder must exist. Returns false
/// with "path: reason" on failure; the old file, if any, is then untouched and no temporary file
/// is left. fail_after_bytes >= 0 is for tests: the write stops there as if the disk were full.
bool writeFileAtomically(const std::string& path, const std::string& content, std::string* error,
                         long long fail_after_bytes = -1);

/// Markdown table of every field of every file kind, generated from visitFields().
std::string schemaMarkdown();

}  // namespace kjosim
