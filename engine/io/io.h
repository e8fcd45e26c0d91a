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

#include "engine/model/profile.h"
#include "engine/model/trajectory.h"
#include "engine/run/simulator.h"
#include "engine/schema/problem.h"

namespace kjosim {

constexpr std::size_t kMaxInputBytes = 10 * 1024 * 1024;  // larger files are refused

/// Reads a whole text file (size limit, UTF-8 check). Returns nullopt and adds a problem on
/// failure. Anything but a regular file (a FIFO, a device, a socket; a symbolic link to one) is
/// refused before it is opened, so a FIFO with no writer cannot make a reader hang.
std::optional<std::string> readTextFile(const std::string& path, Problems& problems);
/// The same with another size limit (a whole MiB count): a run recording read back for replay is
/// larger than any input file.
std::optional<std::string> readTextFile(const std::string& path, Problems& problems,
                                        std::size_t max_bytes);

/// "" if path names a regular file (directly or through symbolic links), else why it may not be
/// read: "cannot be read: no such file", "is a folder, not a file", "is not a regular file (a
/// FIFO); kjosim reads only regular files". For readers that open the file themselves (QFile).
std::string whyNotReadable(const std::string& path);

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
/// bundled: locateData().profiles (engine/io/data_location.h: $KJOSIM_PROFILES_DIR,
/// $KJOSIM_DATA_DIR, the build tree, the install prefix, in that order). user: $KJOSIM_USER_DIR,
/// else $XDG_DATA_HOME (or $HOME/.local/share) + "/KJOSim/kjosim/profiles", which is Qt's
/// QStandardPaths::AppDataLocation + "/profiles" under kOrganisationName / kApplicationName
/// (tests/ui/profile_store_test.cpp checks that equality). Reads the environment on each call.
ProfileDirs defaultProfileDirs();

std::optional<Profile> loadProfile(const std::string& path, Problems& problems);
/// A bundled or user profile by name, or a file path (anything with '/' or ending in .json).
std::optional<Profile> resolveProfile(const std::string& name_or_path, const ProfileDirs& dirs,
                                      Problems& problems, std::string* resolved_path = nullptr);
/// A trajectory JSON, CSV or OpenSim motion file (.mot/.sto: knee_angle_r, motion_io.h), by
/// extension.
std::optional<TrajectorySpec> loadTrajectory(const std::string& path, Problems& problems);

/// The bundled trajectories (profiles/trajectories/*.json of dirs.bundled) by file stem, sorted.
std::vector<std::string> bundledTrajectoryNames(const ProfileDirs& dirs);
/// A bundled trajectory by its name (the file stem, e.g. "slow-cpm"); unknown names are refused
/// with the list of known ones.
std::optional<TrajectorySpec> resolveBundledTrajectory(const std::string& name,
                                                       const ProfileDirs& dirs, Problems& problems,
                                                       std::string* resolved_path = nullptr);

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

/// Detects the kind of a JSON file from its "kind" field ("profile", "trajectory", "session",
/// "study", "protocol"...): the field as written, "" when there is none.
std::string detectKind(const std::string& text);

std::string profileToJson(const Profile& profile);
std::string trajectoryToJson(const TrajectorySpec& spec);
std::string sessionToJson(const Scenario& scenario);

/// How an output path is written (inspectWriteTarget): the rules of every writer of the project.
enum class WriteTarget {
  File,     // nothing there yet, or a regular file: a temporary file is renamed over it
  Stream,   // a character device (/dev/null, a terminal) or a FIFO, directly or through a
            // symbolic link the user named: written in place, never replaced
  Refused,  // a folder, a block device, a socket, or a symbolic link to a file or to nothing:
            // kjosim neither replaces a link nor writes through it to a file
};
/// Classifies path (lstat, then stat of a symbolic link). For Refused, *why says why
/// ("is a folder", "is a block device; ...").
WriteTarget inspectWriteTarget(const std::string& path, std::string* why = nullptr);

/// Writes a File target via a temporary file in the same folder (created exclusively by mkstemp),
/// fsync and rename: the one atomic writer of the project (the GUI's writeFileMakingDirs calls it
/// too). A Stream target is opened without creating or truncating anything (a FIFO with O_NONBLOCK:
/// no reader is an error, never a wait) and written in place; a Refused one is refused. The folder
/// must exist. Every write, the fsync and the close are checked (/dev/full fails with "no space
/// left on device"). Returns false with "path: reason" on failure; the old file, if any, is then
/// untouched and no temporary file is left. fail_after_bytes >= 0 is for tests: the write stops
/// there as if the disk were full.
bool writeFileAtomically(const std::string& path, const std::string& content, std::string* error,
                         long long fail_after_bytes = -1);

/// Where a report goes beside the file it describes: "t.json" -> "t.report.json", any other name
/// gains ".report.json" (the tuner's tuned.report.json, identify's identified.report.json).
std::string reportPathBeside(const std::string& path);

/// A file written in pieces by the rules of writeFileAtomically (for outputs too large to hold in
/// memory). Nothing appears under path before commit(); the destructor of an uncommitted writer
/// removes its temporary file. One thread owns a writer.
class FileWriter {
 public:
  explicit FileWriter(std::string path);
  ~FileWriter();
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;
  bool ok() const { return fd_ >= 0 && error_.empty(); }
  /// "path: reason" after a failure.
  const std::string& error() const { return error_; }
  bool write(const char* data, std::size_t size);
  bool write(const std::string& bytes) { return write(bytes.data(), bytes.size()); }
  /// fsync, close and rename into place (a Stream target: close). False with error() on failure.
  bool commit();

 private:
  void fail(const std::string& what);
  std::string path_;
  std::string temp_;  // "" for a Stream target
  int fd_ = -1;
  std::string error_;
};

/// Markdown table of every field of every file kind, generated from visitFields().
std::string schemaMarkdown();

}  // namespace kjosim
