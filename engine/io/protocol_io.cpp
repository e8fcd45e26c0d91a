// Protocol files: the base (a session, or a profile with controller and run settings, read by the
// session's own readers), the blocks through visitFields(ProtocolBlock), each exercise resolved
// (a bundled name, a file beside the protocol, or inline); then checkProtocol() and the fitted
// scenario's checkScenario().
#include "engine/io/protocol_io.h"

#include <filesystem>

#include "engine/io/io_internal.h"

namespace kjosim {

namespace fs = std::filesystem;
using namespace io_detail;

namespace {

/// A path (it holds a '/' or ends in a file extension the readers know), not a bundled name.
bool looksLikePath(const std::string& ref) {
  if (ref.find('/') != std::string::npos) return true;
  const std::string ext = fs::path(ref).extension().string();
  return ext == ".json" || ext == ".csv" || ext == ".CSV" || ext == ".mot" || ext == ".sto";
}

/// A block's exercise: a bundled trajectory name, a file relative to the protocol (its problems
/// told under the block's path, as "blocks[2].exercise: walk.mot: line 7: ..."), or inline.
std::optional<TrajectorySpec> exerciseFromJson(const Json& e, const std::string& file,
                                               const std::string& path, const fs::path& base,
                                               const ProfileDirs& dirs, Problems& problems,
                                               std::string& ref) {
  if (e.is_object()) return trajectoryFromValue(e, file, path, base, problems);
  if (!e.is_string() || e.get_ref<const std::string&>().empty()) {
    problems.push_back({file, path,
                        "must be a bundled trajectory name, a file path or a trajectory object "
                        "(got " +
                            typeName(e) + " " + shortJson(e) + ")"});
    return std::nullopt;
  }
  ref = e.get<std::string>();
  Problems inner;
  auto spec = looksLikePath(ref) ? trajectoryFromValue(e, file, path, base, inner)
                                 : resolveBundledTrajectory(ref, dirs, inner);
  for (const Problem& p : inner) problems.push_back({file, path, p.str()});
  return spec;
}

/// The base: a session file, or a profile with optional controller and run objects.
void readBase(const Json& j, const std::string& file, const fs::path& base, const ProfileDirs& dirs,
              Scenario& sc, Problems& problems) {
  const auto session = j.find("session");
  const auto profile = j.find("profile");
  if (session != j.end() && profile != j.end()) {
    problems.push_back({file, "session",
                        "give either a session or a profile as the base, not both (the session "
                        "holds its own profile)"});
    return;
  }
  if (session == j.end() && profile == j.end()) {
    problems.push_back({file, "profile",
                        "is missing (required): the base is a profile (\"profile\") or a session "
                        "file (\"session\")"});
    return;
  }
  if (profile != j.end()) {
    if (auto p = profileFromValue(*profile, file, base, dirs, problems)) sc.profile = *p;
    readControllerAndRun(j, file, sc, problems);
    return;
  }
  if (!session->is_string()) {
    problems.push_back({file, "session",
                        "must be the path of a session file (got " + typeName(*session) + " " +
                            shortJson(*session) + ")"});
    return;
  }
  for (const char* key : {"controller", "run"}) {
    if (j.contains(key)) {
      problems.push_back(
          {file, key, "comes from the session; change it there, or give a profile as the base"});
    }
  }
  Problems inner;
  auto loaded = loadSession((base / session->get<std::string>()).string(), dirs, inner);
  for (const Problem& p : inner) problems.push_back({file, "session", p.str()});
  if (!loaded) return;
  if (!loaded->controller_changes.empty() || !loaded->external_torque.empty()) {
    problems.push_back({file, "session",
                        "a base session may not schedule controller_changes or external_torque "
                        "(their times are of one exercise, not of the protocol)"});
    return;
  }
  sc = std::move(*loaded);
}

}  // namespace

std::optional<Scenario> parseProtocol(const std::string& text, const std::string& file,
                                      const ProfileDirs& dirs, Problems& problems) {
  const auto j = parseJson(text, file, problems);
  if (!j || !checkHeader(*j, "protocol", file, problems)) return std::nullopt;
  const std::size_t before = problems.size();
  const fs::path base = fs::path(file).parent_path();
  ProtocolSpec spec;
  readInto(*j, file, "", problems, spec,
           {"kind", "version", "notes", "session", "profile", "controller", "run", "blocks"});
  Scenario sc;
  readBase(*j, file, base, dirs, sc, problems);
  const auto blocks = j->find("blocks");
  if (blocks == j->end()) {
    problems.push_back({file, "blocks", "is missing (required): the list of the session's blocks"});
  } else if (!blocks->is_array()) {
    problems.push_back({file, "blocks",
                        "must be a list of blocks [{...}, ...] (got " + typeName(*blocks) + " " +
                            shortJson(*blocks) + ")"});
  } else if (blocks->size() > static_cast<std::size_t>(kMaxProtocolBlocks)) {
    // Refused before a block is read: a hostile file is refused whole, fast.
    problems.push_back({file, "blocks",
                        "a protocol has at most " + std::to_string(kMaxProtocolBlocks) +
                            " blocks (got " + std::to_string(blocks->size()) + ")"});
  } else {
    for (std::size_t i = 0; i < blocks->size(); ++i) {
      const Json& b = (*blocks)[i];
      const std::string path = "blocks[" + std::to_string(i) + "]";
      ProtocolBlock block;
      if (!b.is_object()) {
        problems.push_back({file, path,
                            "must be a block object {\"exercise\": ..., \"sets\": ...} (got " +
                                typeName(b) + " " + shortJson(b) + ")"});
        continue;
      }
      readInto(b, file, path, problems, block, {"exercise"});
      if (auto e = b.find("exercise"); e == b.end()) {
        problems.push_back({file, path + ".exercise",
                            "is missing (required): a bundled trajectory name, a file path or a "
                            "trajectory object"});
      } else if (auto ex = exerciseFromJson(*e, file, path + ".exercise", base, dirs, problems,
                                            block.exercise_ref)) {
        block.exercise = std::move(*ex);
      }
      spec.blocks.push_back(std::move(block));
    }
  }
  if (problems.size() != before) return std::nullopt;
  for (const FieldProblem& p : checkProtocol(spec, sc.profile)) {
    problems.push_back(inFile(p, file, ""));
  }
  if (problems.size() != before) return std::nullopt;
  sc.protocol = std::move(spec);
  fitRunToProtocol(sc);
  for (const FieldProblem& p : checkScenario(sc)) problems.push_back(inFile(p, file, ""));
  if (problems.size() != before) return std::nullopt;
  return sc;
}

std::optional<Scenario> loadProtocol(const std::string& path, const ProfileDirs& dirs,
                                     Problems& problems) {
  const auto text = readTextFile(path, problems);
  if (!text) return std::nullopt;
  return parseProtocol(*text, path, dirs, problems);
}

std::string protocolToJson(const Scenario& sc) {
  Json j = Json::object();
  j["kind"] = "protocol";
  j["version"] = kFormatVersion;
  const ProtocolSpec spec = sc.protocol.value_or(ProtocolSpec{});
  const Json head = toJsonObject(spec);
  for (const auto& [k, v] : head.items()) j[k] = v;
  j["profile"] = profileObject(sc.profile);
  j["controller"] = toJsonObject(sc.controller);
  j["run"] = toJsonObject(sc.run);
  Json blocks = Json::array();
  for (const ProtocolBlock& b : spec.blocks) {
    Json o = toJsonObject(b);
    if (b.exercise_ref.empty()) {
      o["exercise"] = trajectoryObject(b.exercise);
    } else {
      o["exercise"] = b.exercise_ref;
    }
    blocks.push_back(std::move(o));
  }
  j["blocks"] = std::move(blocks);
  // Tables one row a line, as a session writes them.
  return rowsOneALine(rowsOneALine(rowsOneALine(j.dump(2), "fit_trace"), "samples"), "waypoints") +
         "\n";
}

std::string selfContainedProtocolJson(const Scenario& scenario) {
  Scenario copy = scenario;
  if (copy.protocol) {
    for (ProtocolBlock& b : copy.protocol->blocks) b.exercise_ref.clear();
  }
  return protocolToJson(copy);
}

}  // namespace kjosim
