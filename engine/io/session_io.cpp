// Sessions: a profile (name, file or inline), a trajectory (file or inline), the controller, the
// run settings, scheduled controller changes and the external torque, read from and written to
// JSON.
#include <filesystem>
#include <set>

#include "engine/io/io_internal.h"

namespace kjosim {

namespace fs = std::filesystem;
using namespace io_detail;

namespace {
/// Whether a session's list `key` is a list within its count cap (count_problem, "" within it);
/// else the problem is added. Checked before a row is read: a hostile file is refused whole, fast.
bool isListWithinCap(const Json& j, const char* key, const char* not_a_list,
                     std::string count_problem, const std::string& file, Problems& problems) {
  if (!j.is_array()) {
    problems.push_back({file, key, not_a_list});
    return false;
  }
  if (!count_problem.empty()) {
    problems.push_back({file, key, std::move(count_problem)});
    return false;
  }
  return true;
}

// `controller_changes`: [[t_s, "name", value], ...]; value is a number, or a token for
// "switching". Shape problems here; names, ranges and times in checkControllerChanges().
std::vector<ControllerChange> controllerChangesFromJson(const Json& j, const std::string& file,
                                                        Problems& problems) {
  std::vector<ControllerChange> out;
  if (!isListWithinCap(j, "controller_changes", "must be a list of [t_s, name, value]",
                       controllerChangeCountProblem(j.size()), file, problems))
    return out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Json& e = j[i];
    const std::string where = "controller_changes[" + std::to_string(i) + "]";
    if (!e.is_array() || e.size() != 3 || !e[0].is_number() || !e[1].is_string() ||
        !(e[2].is_number() || e[2].is_string())) {
      problems.push_back({file, where, "must be [t_s, name, value] (got " + e.dump() + ")"});
      continue;
    }
    ControllerChange c;
    c.t_s = e[0].get<double>();
    c.name = canonicalChangeName(e[1].get<std::string>());
    if (c.name == "switching") {
      if (!e[2].is_string()) {
        problems.push_back({file, where, "switching takes a token: pseudo|sign|sat|tanh"});
        continue;
      }
      c.token = e[2].get<std::string>();
    } else if (!e[2].is_number()) {
      problems.push_back({file, where, c.name + " must be a number (got " + e[2].dump() + ")"});
      continue;
    } else {
      c.value = e[2].get<double>();
    }
    out.push_back(std::move(c));
  }
  return out;
}

// `external_torque`: [[t_s, torque_Nm], ...]. Shape problems here; times and sizes in
// checkExternalTorque().
std::vector<ExternalTorqueRow> externalTorqueFromJson(const Json& j, const std::string& file,
                                                      Problems& problems) {
  std::vector<ExternalTorqueRow> out;
  if (!isListWithinCap(j, "external_torque", "must be a list of [t_s, torque_Nm] rows",
                       externalTorqueCountProblem(j.size()), file, problems))
    return out;
  out.reserve(j.size());
  std::size_t refused = 0;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Json& e = j[i];
    if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number()) {
      // A few named; a file of a million broken rows is not a million lines of messages.
      if (++refused <= 10) {
        problems.push_back(
            {file, "external_torque[" + std::to_string(i) + "]",
             "each row must be [t_s, torque_Nm], two numbers (got " + shortJson(e) + ")"});
      }
      continue;
    }
    out.push_back({e[0].get<double>(), e[1].get<double>()});
  }
  if (refused > 10) {
    problems.push_back({file, "external_torque",
                        std::to_string(refused - 10) + " more rows are not [t_s, torque_Nm]"});
  }
  return out;
}

}  // namespace

namespace io_detail {

std::optional<Profile> profileFromValue(const Json& p, const std::string& file,
                                        const fs::path& base, const ProfileDirs& dirs,
                                        Problems& problems) {
  if (p.is_string()) {
    std::string name = p.get<std::string>();
    if (name.find('/') != std::string::npos ||
        (name.size() > 5 && name.substr(name.size() - 5) == ".json")) {
      name = (base / name).string();
    }
    return resolveProfile(name, dirs, problems);
  }
  if (p.is_object()) return profileFromJson(p, file, "profile", problems);
  problems.push_back({file, "profile", "must be a profile name, a file path or an object"});
  return std::nullopt;
}

std::optional<TrajectorySpec> trajectoryFromValue(const Json& t, const std::string& file,
                                                  const std::string& path, const fs::path& base,
                                                  Problems& problems) {
  if (t.is_string()) return loadTrajectory((base / t.get<std::string>()).string(), problems);
  if (!t.is_object()) {
    problems.push_back({file, path, "must be a file path or an object"});
    return std::nullopt;
  }
  auto tr = trajectoryFromJson(t, file, path, problems);
  if (tr && !loadTrajectoryFiles(*tr, base, problems)) return std::nullopt;
  return tr;
}

void readControllerAndRun(const Json& j, const std::string& file, Scenario& sc,
                          Problems& problems) {
  for (const char* key : {"controller", "run"}) {
    auto c = j.find(key);
    if (c == j.end()) continue;
    if (!c->is_object()) {
      problems.push_back({file, key, "must be an object { ... }"});
      continue;
    }
    if (std::string(key) == "controller") {
      readInto(*c, file, key, problems, sc.controller, {});
    } else {
      readInto(*c, file, key, problems, sc.run, {});
    }
  }
}

}  // namespace io_detail

std::optional<Scenario> parseSession(const std::string& text, const std::string& file,
                                     const ProfileDirs& dirs, Problems& problems) {
  const auto j = parseJson(text, file, problems);
  if (!j || !checkHeader(*j, "session", file, problems)) return std::nullopt;
  const std::size_t before = problems.size();
  const fs::path base = fs::path(file).parent_path();
  Scenario sc;
  for (auto it = j->begin(); it != j->end(); ++it) {
    static const std::set<std::string> known = {
        "kind",           "version",    "notes", "profile",
        "trajectory",     "controller", "run",   "controller_changes",
        "external_torque"};
    if (!known.count(it.key())) problems.push_back({file, excerpt(it.key(), 60), "unknown field"});
  }
  if (auto p = j->find("profile"); p == j->end()) {
    problems.push_back({file, "profile", "is missing (required)"});
  } else if (auto prof = profileFromValue(*p, file, base, dirs, problems)) {
    sc.profile = *prof;
  }
  if (auto t = j->find("trajectory"); t == j->end()) {
    problems.push_back({file, "trajectory", "is missing (required)"});
  } else if (auto tr = trajectoryFromValue(*t, file, "trajectory", base, problems)) {
    sc.trajectory = *tr;
  }
  readControllerAndRun(*j, file, sc, problems);
  if (auto c = j->find("controller_changes"); c != j->end())
    sc.controller_changes = controllerChangesFromJson(*c, file, problems);
  if (auto e = j->find("external_torque"); e != j->end())
    sc.external_torque = externalTorqueFromJson(*e, file, problems);
  if (problems.size() != before) return std::nullopt;
  for (const FieldProblem& p : checkScenario(sc)) problems.push_back(inFile(p, file, ""));
  if (problems.size() != before) return std::nullopt;
  return sc;
}

std::optional<Scenario> loadSession(const std::string& path, const ProfileDirs& dirs,
                                    Problems& problems) {
  const auto text = readTextFile(path, problems);
  if (!text) return std::nullopt;
  return parseSession(*text, path, dirs, problems);
}

std::string sessionToJson(const Scenario& sc) {
  Json j = Json::object();
  j["kind"] = "session";
  j["version"] = kFormatVersion;
  j["profile"] = profileObject(sc.profile);
  j["trajectory"] = trajectoryObject(sc.trajectory);
  j["controller"] = toJsonObject(sc.controller);
  j["run"] = toJsonObject(sc.run);
  if (!sc.controller_changes.empty()) {
    Json changes = Json::array();
    for (const ControllerChange& c : sc.controller_changes) {
      changes.push_back(c.name == "switching" ? Json::array({c.t_s, c.name, c.token})
                                              : Json::array({c.t_s, c.name, c.value}));
    }
    j["controller_changes"] = std::move(changes);
  }
  if (!sc.external_torque.empty()) {  // last, absent when empty (older sessions keep their bytes)
    Json rows = Json::array();
    for (const ExternalTorqueRow& r : sc.external_torque) rows.push_back({r.t_s, r.torque_Nm});
    j["external_torque"] = std::move(rows);
  }
  // Tables one row a line: a pretty-printed row takes four lines, and a session must hold
  // kMaxExternalTorqueRows within the readers' 10 MiB.
  return rowsOneALine(rowsOneALine(j.dump(2), "fit_trace"), "external_torque") + "\n";
}

}  // namespace kjosim
