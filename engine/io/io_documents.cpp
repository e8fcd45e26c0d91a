// Profile and trajectory JSON documents: reading (with the cross-field checks a single field's
// range cannot express), loading from a file, and writing.
#include <filesystem>

#include "engine/io/io_internal.h"
#include "engine/io/motion_io.h"

namespace kjosim {

namespace fs = std::filesystem;
using namespace io_detail;

namespace {

void checkTrajectorySpec(const TrajectorySpec& s, const std::string& file,
                         const std::string& prefix, Problems& problems) {
  auto addp = [&](std::string where, std::string what) {
    problems.push_back({file, prefix.empty() ? where : prefix + "." + where, std::move(what)});
  };
  auto rowsIncreasing = [&](const std::vector<std::vector<double>>& rows, const char* key) {
    if (!rows.empty() && rows.front()[0] != 0.0) {
      addp(std::string(key) + "[0].t_s",
           "the first time must be 0 s (got " + formatNumber(rows.front()[0]) + ")");
    }
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (!(rows[i][0] > rows[i - 1][0])) {
        addp(std::string(key) + "[" + std::to_string(i) + "].t_s",
             "times must increase strictly (" + formatNumber(rows[i][0]) + " s after " +
                 formatNumber(rows[i - 1][0]) + " s)");
        return;
      }
    }
  };
  switch (s.type) {
    case TrajectoryType::Sinusoid: {
      const double lo = s.offset_deg - s.amplitude_deg, hi = s.offset_deg + s.amplitude_deg;
      if (lo < 0.0 || hi > 120.0) {
        addp("amplitude_deg", "offset +- amplitude spans " + formatNumber(lo) + " to " +
                                  formatNumber(hi) + " deg, outside the 0 to 120 deg range");
      }
      break;
    }
    case TrajectoryType::Waypoints:
      rowsIncreasing(s.waypoints, "waypoints");
      if (s.repeat && s.waypoints.size() >= 2 && s.waypoints.back()[1] != s.waypoints.front()[1]) {
        addp("repeat", "needs the last waypoint angle (" + formatNumber(s.waypoints.back()[1]) +
                           " deg) equal to the first (" + formatNumber(s.waypoints.front()[1]) +
                           " deg)");
      }
      break;
    case TrajectoryType::RampHold:
      break;
    case TrajectoryType::Csv:
      if (s.samples.size() < 2) {
        addp("samples", "a csv trajectory needs csv_file or at least 2 inline samples");
      }
      rowsIncreasing(s.samples, "samples");
      break;
    case TrajectoryType::Motion:
      if (s.samples.size() < 2) addp("motion_file", "is missing (required for type \"motion\")");
      break;
  }
}

/// The profile's "identification" object (identification.h): its fields by the schema walk, then
/// the rule a field's range cannot say, that each interval holds its estimate.
std::optional<IdentificationRecord> identificationFromJson(const Json& j, const std::string& file,
                                                           const std::string& path,
                                                           Problems& problems) {
  if (!j.is_object()) {
    problems.push_back({file, path,
                        "must be an object { ... } (got " + typeName(j) + " " + shortJson(j) +
                            "): the record kjosim-cli identify writes"});
    return std::nullopt;
  }
  IdentificationRecord r;
  if (!readInto(j, file, path, problems, r, {})) return std::nullopt;
  const std::size_t before = problems.size();
  const std::pair<const char*, const IdentifiedValue*> values[] = {
      {"inertia_kgm2", &r.inertia_kgm2},
      {"viscous_Nms_per_rad", &r.viscous_Nms_per_rad},
      {"coulomb_Nm", &r.coulomb_Nm},
      {"gravity_Nm", &r.gravity_Nm}};
  for (const auto& [key, v] : values) {
    if (!(v->low <= v->value && v->value <= v->high)) {
      problems.push_back({file, joinPath(path, key),
                          "the 95 % interval [low, high] must hold the value (got value " +
                              formatNumber(v->value) + ", interval [" + formatNumber(v->low) +
                              ", " + formatNumber(v->high) + "])"});
    }
  }
  if (!(r.from_s <= r.to_s)) {
    problems.push_back({file, joinPath(path, "to_s"),
                        "the window must end at or after its start (got from_s " +
                            formatNumber(r.from_s) + " s, to_s " + formatNumber(r.to_s) + " s)"});
  }
  if (problems.size() != before) return std::nullopt;
  return r;
}

// Keeps a saved trajectory readable: only the fields of its own type.
void pruneTrajectory(Json& j, TrajectoryType type) {
  static const std::vector<std::string> by_type[5] = {
      {"offset_deg", "amplitude_deg", "frequency_Hz", "phase_deg"},
      {"waypoints", "repeat"},
      {"start_deg", "target_deg", "ramp_s", "hold_s", "rest_s", "repetitions"},
      {"csv_file", "samples"},
      {"motion_file", "column", "clip"}};
  for (int t = 0; t < 5; ++t) {
    if (t == static_cast<int>(type)) continue;
    for (const auto& k : by_type[t]) j.erase(k);
  }
}

}  // namespace

namespace io_detail {

std::string joinPath(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : key.empty() ? prefix : prefix + "." + key;
}

std::string fileStem(const std::string& path) {
  return fs::path(path).stem().string();
}

std::optional<Profile> profileFromJson(const Json& j, const std::string& file,
                                       const std::string& prefix, Problems& problems) {
  Profile p;
  if (!readInto(j, file, prefix, problems, p, {"kind", "version", "notes", "identification"}))
    return std::nullopt;
  if (auto notes = j.find("notes"); notes != j.end() && !notes->is_object()) {
    problems.push_back({file, joinPath(prefix, "notes"),
                        "must be an object of explanations {\"field\": \"text\"}"});
    return std::nullopt;
  }
  if (auto id = j.find("identification"); id != j.end()) {
    p.identification =
        identificationFromJson(*id, file, joinPath(prefix, "identification"), problems);
    if (!p.identification) return std::nullopt;
  }
  const auto issues = checkConsistency(p);
  for (const FieldProblem& issue : issues) problems.push_back(inFile(issue, file, prefix));
  if (!issues.empty()) return std::nullopt;
  return p;
}

std::optional<TrajectorySpec> trajectoryFromJson(const Json& j, const std::string& file,
                                                 const std::string& prefix, Problems& problems) {
  TrajectorySpec s;
  s.waypoints.clear();
  if (!readInto(j, file, prefix, problems, s, {"kind", "version", "notes"})) return std::nullopt;
  if (!j.contains("name")) s.name = prefix.empty() ? fileStem(file) : kUnnamedTrajectory;
  if (s.type == TrajectoryType::Waypoints && !j.contains("waypoints")) {
    problems.push_back(
        {file, joinPath(prefix, "waypoints"), "is missing (required for type \"waypoints\")"});
    return std::nullopt;
  }
  if (s.type == TrajectoryType::Csv && !s.csv_file.empty() && !s.samples.empty()) {
    problems.push_back(
        {file, joinPath(prefix, "csv_file"), "give either csv_file or samples, not both"});
    return std::nullopt;
  }
  const std::size_t before = problems.size();
  // A file named here is read, and checked, by its own reader (loadTrajectoryFiles).
  if (!(s.type == TrajectoryType::Csv && !s.csv_file.empty()) &&
      !(s.type == TrajectoryType::Motion && !s.motion_file.empty())) {
    checkTrajectorySpec(s, file, prefix, problems);
  }
  if (problems.size() != before) return std::nullopt;
  return s;
}

Json profileObject(const Profile& profile) {
  Json j = toJsonObject(profile);
  // Last, and only when there is one: a table-based profile keeps its bytes.
  if (profile.identification) j["identification"] = toJsonObject(*profile.identification);
  return j;
}

bool loadTrajectoryFiles(TrajectorySpec& spec, const fs::path& base, Problems& problems) {
  if (spec.type == TrajectoryType::Csv && !spec.csv_file.empty()) {
    const fs::path csv = base / spec.csv_file;
    const auto csv_text = readTextFile(csv.string(), problems);
    if (!csv_text) return false;
    auto data = parseTrajectoryCsv(*csv_text, csv.string(), problems);
    if (!data) return false;
    spec.samples = std::move(data->samples);
  }
  if (spec.type == TrajectoryType::Motion && !spec.motion_file.empty()) {
    auto motion = loadMotionFile((base / spec.motion_file).string(),
                                 {spec.motion_column, spec.motion_clip}, problems);
    if (!motion) return false;
    spec.samples = std::move(motion->spec.samples);
  }
  return true;
}

Json trajectoryObject(const TrajectorySpec& spec) {
  // A saved motion trajectory is its samples, as a csv one: it stands on its own.
  TrajectorySpec saved = spec;
  if (saved.type == TrajectoryType::Motion) saved.type = TrajectoryType::Csv;
  Json j = toJsonObject(saved);
  pruneTrajectory(j, saved.type);
  if (saved.type == TrajectoryType::Csv) {
    // A saved CSV trajectory is self-contained.
    j.erase("csv_file");
  }
  return j;
}

}  // namespace io_detail

std::optional<Profile> parseProfile(const std::string& text, const std::string& file,
                                    Problems& problems) {
  const auto j = parseJson(text, file, problems);
  if (!j || !checkHeader(*j, "profile", file, problems)) return std::nullopt;
  return profileFromJson(*j, file, "", problems);
}

std::optional<TrajectorySpec> parseTrajectory(const std::string& text, const std::string& file,
                                              Problems& problems) {
  const auto j = parseJson(text, file, problems);
  if (!j || !checkHeader(*j, "trajectory", file, problems)) return std::nullopt;
  return trajectoryFromJson(*j, file, "", problems);
}

std::optional<Profile> loadProfile(const std::string& path, Problems& problems) {
  const auto text = readTextFile(path, problems);
  if (!text) return std::nullopt;
  return parseProfile(*text, path, problems);
}

std::optional<TrajectorySpec> loadTrajectory(const std::string& path, Problems& problems) {
  const auto text = readTextFile(path, problems);
  if (!text) return std::nullopt;
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".csv" || ext == ".CSV") return parseTrajectoryCsv(*text, path, problems);
  if (ext == ".mot" || ext == ".sto") {
    auto motion = parseMotionFile(*text, path, MotionImportOptions{}, problems);
    if (!motion) return std::nullopt;
    return std::move(motion->spec);
  }
  auto spec = parseTrajectory(*text, path, problems);
  if (spec && !loadTrajectoryFiles(*spec, fs::path(path).parent_path(), problems))
    return std::nullopt;
  return spec;
}

std::string profileToJson(const Profile& profile) {
  Json j = Json::object();
  j["kind"] = "profile";
  j["version"] = kFormatVersion;
  const Json body = profileObject(profile);
  for (const auto& [k, v] : body.items()) j[k] = v;
  return rowsOneALine(j.dump(2), "fit_trace") + "\n";
}

std::string trajectoryToJson(const TrajectorySpec& spec) {
  Json j = Json::object();
  j["kind"] = "trajectory";
  j["version"] = kFormatVersion;
  const Json body = trajectoryObject(spec);
  for (const auto& [k, v] : body.items()) j[k] = v;
  return j.dump(2) + "\n";
}

}  // namespace kjosim
