// Internals shared by the engine's file readers and writers (io_*.cpp, profile_folders.cpp,
// session_io.cpp, study_io.cpp, study_results_io.cpp): the JSON type, the format version, the
// message helpers, and the field walkers that read and write a config struct through its
// visitFields(). Private to the engine (not installed, no Qt).
// Pure functions; reentrant, any thread.
#pragma once

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "engine/io/io.h"

namespace kjosim::io_detail {

using Json = nlohmann::ordered_json;

constexpr int kFormatVersion = 1;

/// j.dump(), cut to 40 characters for messages.
std::string shortJson(const Json& j);
/// At most `max_chars` characters of `text` (UTF-8, never cut inside a character), with "..."
/// when cut: the most of a file's own text a message quotes.
std::string excerpt(std::string_view text, std::size_t max_chars);
/// `text` (a dump(2) of a document) with every array under `"key": [` written one row a line,
/// `[a, b, c]`, instead of a number a line: a profile's 400-row fit_trace stays 400 lines.
std::string rowsOneALine(std::string text, std::string_view key);
/// "a number", "text", "a list"... for "must be X (got Y)" messages.
std::string typeName(const Json& j);
/// Levenshtein distance, for "did you mean" suggestions.
std::size_t editDistance(std::string_view a, std::string_view b);
/// Parses a JSON object; reports invalid JSON, duplicate keys and a non-object root.
std::optional<Json> parseJson(const std::string& text, const std::string& file, Problems& problems);
/// Checks "kind" (required) and "version" (optional, must be kFormatVersion).
bool checkHeader(const Json& j, const std::string& kind, const std::string& file,
                 Problems& problems);

/// Reads the fields that `visit` names from j, collecting problems (unknown keys with "did you
/// mean", missing required keys, types, ranges). root_path prefixes the field paths.
bool readFields(const Json& j, const std::string& file, const std::string& root_path,
                Problems& problems, const std::function<void(FieldVisitor&)>& visit,
                std::initializer_list<std::string_view> extra_keys);
template <class T>
bool readInto(const Json& j, const std::string& file, const std::string& root_path,
              Problems& problems, T& target, std::initializer_list<std::string_view> extra_keys) {
  return readFields(
      j, file, root_path, problems, [&](FieldVisitor& v) { visitFields(v, target); }, extra_keys);
}

/// Writes the fields that `visit` names as a JSON object.
Json writeFields(const std::function<void(FieldVisitor&)>& visit);
template <class T>
Json toJsonObject(const T& value) {
  T copy = value;
  return writeFields([&](FieldVisitor& v) { visitFields(v, copy); });
}

/// "prefix.key", or either alone when the other is empty.
std::string joinPath(const std::string& prefix, const std::string& key);
std::string fileStem(const std::string& path);

/// The lines of CSV text a reader looks at, in order: a trailing CR stripped, blank lines and
/// `#` comments skipped, each split at its commas into fields trimmed of blanks and double
/// quotes. The readers of trajectory CSVs and device recordings share it.
class CsvLines {
 public:
  explicit CsvLines(const std::string& text) : in_(text) {}
  /// The next line that holds data or a header; false at the end.
  bool next();
  std::size_t lineNumber() const { return line_no_; }  // 1-based, counting every line
  const std::string& line() const { return line_; }
  const std::vector<std::string>& fields() const { return fields_; }

 private:
  std::istringstream in_;
  std::string line_;
  std::vector<std::string> fields_;
  std::size_t line_no_ = 0;
};

/// True, with `value` set, when the whole field is one finite number (std::from_chars: no sign
/// "+", no blanks, no "nan" or "inf").
bool finiteNumber(const std::string& field, double& value);

/// A CSV reader's problems by line: the first 20 are kept, the rest counted and told as one
/// "... and N more problems" by finish().
class LineProblems {
 public:
  LineProblems(std::string file, Problems& problems) : file_(std::move(file)), out_(problems) {}
  void add(std::size_t line, std::string what);
  void finish();

 private:
  static constexpr std::size_t kMaxReported = 20;
  std::string file_;
  Problems& out_;
  std::size_t count_ = 0;
};

/// A profile / trajectory object (a file's root, or a session's inline object under prefix).
std::optional<Profile> profileFromJson(const Json& j, const std::string& file,
                                       const std::string& prefix, Problems& problems);
std::optional<TrajectorySpec> trajectoryFromJson(const Json& j, const std::string& file,
                                                 const std::string& prefix, Problems& problems);
/// A session's or protocol's "profile" value: a bundled or user name, a path relative to `base`
/// (it holds a '/' or ends in .json), or an inline object.
std::optional<Profile> profileFromValue(const Json& p, const std::string& file,
                                        const std::filesystem::path& base, const ProfileDirs& dirs,
                                        Problems& problems);
/// A trajectory value at `path` of a file: a path relative to `base` (JSON, CSV or motion file),
/// or an inline object whose csv_file is read relative to `base`.
std::optional<TrajectorySpec> trajectoryFromValue(const Json& t, const std::string& file,
                                                  const std::string& path,
                                                  const std::filesystem::path& base,
                                                  Problems& problems);
/// The "controller" and "run" objects of a session or protocol object into sc (absent: kept).
void readControllerAndRun(const Json& j, const std::string& file, Scenario& sc, Problems& problems);
/// Reads the file a trajectory names (a csv type's csv_file, a motion type's motion_file with
/// its column and clip), relative to `base`, into its samples; false (problems added) when the
/// file cannot be used. Nothing to read: true.
bool loadTrajectoryFiles(TrajectorySpec& spec, const std::filesystem::path& base,
                         Problems& problems);
/// A profile as saved: its fields, then its "identification" object when it has one.
Json profileObject(const Profile& profile);
/// A trajectory as saved: only the fields of its type, a CSV trajectory self-contained.
Json trajectoryObject(const TrajectorySpec& spec);

}  // namespace kjosim::io_detail
