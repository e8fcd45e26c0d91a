#include "kjosim/study_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace kjosim {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr int kFormatVersion = 1;

// --- copied from io.cpp's internal helpers (io.cpp is being split; do not depend on its
// internals): shortJson, typeName, editDistance and the duplicate-key check of parseJson. ------

std::string shortJson(const Json& j) {
  std::string s = j.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

std::string typeName(const Json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "true/false";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "text";
  if (j.is_array()) return "a list";
  return "an object";
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

std::optional<Json> parseJson(const std::string& text, const std::string& file,
                              Problems& problems) {
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  auto callback = [&](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) keys.emplace_back();
    if (event == Json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == Json::parse_event_t::key && !keys.empty() && duplicate.empty()) {
      const std::string k = parsed.get<std::string>();
      if (!keys.back().insert(k).second) duplicate = k;
    }
    return true;
  };
  try {
    Json j = Json::parse(text, callback);
    if (!duplicate.empty()) {
      problems.push_back({file, duplicate, "appears twice in the same object"});
      return std::nullopt;
    }
    if (!j.is_object()) {
      problems.push_back({file, "", "must be a JSON object { ... } (got " + typeName(j) + ")"});
      return std::nullopt;
    }
    return j;
  } catch (const Json::exception& e) {
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    problems.push_back({file, "", "is not valid JSON: " + what});
    return std::nullopt;
  }
}

// --- reading --------------------------------------------------------------------------------

/// Checks the keys of an object against a list, with "did you mean" for near misses.
void checkKeys(const Json& obj, const std::vector<std::string>& known, const std::string& file,
               const std::string& prefix, Problems& problems) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
    std::string best;
    std::size_t best_d = 3;
    for (const auto& k : known) {
      const std::size_t d = editDistance(k, it.key());
      if (d < best_d) best_d = d, best = k;
    }
    problems.push_back(
        {file, prefix + it.key(),
         best.empty() ? "unknown field" : "unknown field (did you mean \"" + best + "\"?)"});
  }
}

struct Reader {
  const std::string& file;
  Problems& problems;
  void add(const std::string& where, const std::string& what) {
    problems.push_back({file, where, what});
  }
  void wrongType(const std::string& where, const std::string& expected, const Json& got) {
    add(where, "must be " + expected + " (got " + typeName(got) + " " + shortJson(got) + ")");
  }
  bool integer(const Json& j, const std::string& where, long long lo, long long hi,
               long long& out) {
    if (!j.is_number_integer() && !j.is_number_unsigned()) {
      wrongType(where, "a whole number", j);
      return false;
    }
    const bool huge = j.is_number_unsigned() && j.get<unsigned long long>() > 9e18;
    const long long v = huge ? hi : j.get<long long>();
    if (huge || v < lo || v > hi) {
      add(where, "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                     " (got " + shortJson(j) + ")");
      return false;
    }
    out = v;
    return true;
  }
  bool number(const Json& j, const std::string& where, const NumberSpec& spec, double& out) {
    if (!j.is_number()) {
      wrongType(where, "a number", j);
      return false;
    }
    const double v = j.get<double>();
    const std::string rule = checkNumber(spec, v);
    if (!rule.empty()) {
      add(where, rule + " (got " + formatNumber(v) + ")");
      return false;
    }
    out = v;
    return true;
  }
  bool text(const Json& j, const std::string& where, std::size_t max, std::string& out) {
    if (!j.is_string()) {
      wrongType(where, "text", j);
      return false;
    }
    const auto& s = j.get_ref<const std::string&>();
    if (s.size() > max) {
      add(where, "must be at most " + std::to_string(max) + " characters (got " +
                     std::to_string(s.size()) + ")");
      return false;
    }
    out = s;
    return true;
  }
  template <std::size_t N, class Enum>
  bool choice(const Json& j, const std::string& where, const std::array<std::string_view, N>& names,
              Enum& out) {
    std::string list;
    for (auto n : names) list += (list.empty() ? "\"" : ", \"") + std::string(n) + "\"";
    if (!j.is_string()) {
      wrongType(where, "one of " + list, j);
      return false;
    }
    for (std::size_t i = 0; i < N; ++i) {
      if (names[i] == j.get<std::string>()) {
        out = static_cast<Enum>(i);
        return true;
      }
    }
    add(where, "must be one of " + list + " (got " + shortJson(j) + ")");
    return false;
  }
};

std::string closestPaths(const std::string& path, const std::vector<std::string>& paths) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  const std::string leaf =
      path.substr(path.rfind('.') == std::string::npos ? 0 : path.rfind('.') + 1);
  for (const auto& p : paths) {
    const std::string pleaf = p.substr(p.rfind('.') == std::string::npos ? 0 : p.rfind('.') + 1);
    scored.emplace_back(std::min(editDistance(p, path), editDistance(pleaf, leaf)), p);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string out;
  for (std::size_t i = 0; i < scored.size() && i < 3 && scored[i].first <= 4; ++i)
    out += (out.empty() ? "" : ", ") + scored[i].second;
  return out;
}

void readVariation(const Json& j, const std::string& where, const Profile& base, Reader& rd,
                   std::vector<StudyVariation>& out) {
  if (!j.is_object()) return rd.wrongType(where, "an object {\"field\": ..., ...}", j);
  const std::size_t before = rd.problems.size();
  checkKeys(j, {"field", "percent", "range", "distribution", "sigmas", "notes"}, rd.file,
            where + ".", rd.problems);
  StudyVariation v;
  auto f = j.find("field");
  if (f == j.end()) return rd.add(where + ".field", "is missing (required)");
  if (!rd.text(*f, where + ".field", 200, v.field)) return;
  const FieldRef ref = findProfileField(base, v.field);
  if (!ref.found) {
    const std::string near = closestPaths(v.field, profileFieldPaths());
    return rd.add(where + ".field", "is not a numeric profile field (got \"" + v.field + "\")" +
                                        (near.empty() ? "" : "; did you mean " + near + "?"));
  }
  for (const auto& o : out) {
    if (o.field == v.field) return rd.add(where + ".field", "varies " + v.field + " twice");
  }
  v.nominal = ref.value;
  const std::string unit = ref.spec.unit.empty() ? "" : " " + std::string(ref.spec.unit);
  const auto p = j.find("percent"), r = j.find("range");
  if ((p == j.end()) == (r == j.end()))
    return rd.add(where,
                  "give either \"percent\" (+- % of the nominal value) or \"range\" "
                  "[low, high], not both or neither");
  if (p != j.end()) {
    v.relative = true;
    if (!rd.number(*p, where + ".percent", {"percent", "%", 0.0, 100.0, true, false}, v.percent))
      return;
    if (ref.optional && !ref.has_value)
      return rd.add(where + ".percent",
                    "the base profile derives " + v.field +
                        " (no value of its own): give a range, or a value in the profile");
    if (ref.value == 0.0)
      return rd.add(where + ".percent", "the nominal value of " + v.field +
                                            " is 0: a percentage of it is 0; give "
                                            "a range");
    const double a = ref.value * (1.0 - v.percent / 100.0),
                 b = ref.value * (1.0 + v.percent / 100.0);
    v.low = std::min(a, b);
    v.high = std::max(a, b);
  } else {
    v.relative = false;
    if (!r->is_array() || r->size() != 2 || !(*r)[0].is_number() || !(*r)[1].is_number())
      return rd.wrongType(where + ".range", "[low, high] (two numbers)", *r);
    v.low = (*r)[0].get<double>();
    v.high = (*r)[1].get<double>();
    if (!(v.low < v.high))
      return rd.add(where + ".range", "low must be below high (got [" + formatNumber(v.low) + ", " +
                                          formatNumber(v.high) + "])");
  }
  for (double x : {v.low, v.high}) {
    if (const std::string rule = checkNumber(ref.spec, x); !rule.empty()) {
      return rd.add(where + (v.relative ? ".percent" : ".range"),
                    v.field + " would span " + formatNumber(v.low) + " to " + formatNumber(v.high) +
                        unit + ", but it " + rule + " (got " + formatNumber(x) + ")");
    }
  }
  if (auto d = j.find("distribution"); d != j.end()) {
    if (!rd.choice(*d, where + ".distribution", kStudyDistributionNames, v.distribution)) return;
  }
  if (auto s = j.find("sigmas"); s != j.end()) {
    if (v.distribution != StudyDistribution::Normal)
      return rd.add(where + ".sigmas", "only applies to \"distribution\": \"normal\"");
    if (!rd.number(*s, where + ".sigmas", {"sigmas", "", 0.5, 6.0, false, false}, v.sigmas)) return;
  }
  if (rd.problems.size() == before) out.push_back(std::move(v));
}

void readGridAxis(const Json& j, const std::string& where, Reader& rd,
                  std::vector<StudyGridAxis>& out) {
  if (!j.is_object()) return rd.wrongType(where, "an object {\"name\": ..., \"values\": [...]}", j);
  const std::size_t before = rd.problems.size();
  checkKeys(j, {"name", "values"}, rd.file, where + ".", rd.problems);
  StudyGridAxis axis;
  auto n = j.find("name");
  if (n == j.end()) return rd.add(where + ".name", "is missing (required)");
  if (!rd.text(*n, where + ".name", 64, axis.name)) return;
  const ControllerFieldRef ref = findControllerField(axis.name);
  if (!ref.found) {
    return rd.add(where + ".name", "is not a controller parameter (got \"" + axis.name +
                                       "\"): a key of the session's \"controller\" object");
  }
  for (const auto& o : out) {
    if (o.name == axis.name) return rd.add(where + ".name", axis.name + " is gridded twice");
  }
  axis.choice = ref.choice;
  auto vals = j.find("values");
  if (vals == j.end()) return rd.add(where + ".values", "is missing (required)");
  if (!vals->is_array() || vals->empty() || vals->size() > 100)
    return rd.add(where + ".values",
                  "must be a list of 1 to 100 values (got " + shortJson(*vals) + ")");
  for (std::size_t i = 0; i < vals->size(); ++i) {
    const Json& e = (*vals)[i];
    const std::string w = where + ".values[" + std::to_string(i) + "]";
    if (axis.choice) {
      if (!e.is_string() || std::find(ref.options.begin(), ref.options.end(),
                                      e.get<std::string>()) == ref.options.end()) {
        std::string list;
        for (const auto& o : ref.options) list += (list.empty() ? "\"" : ", \"") + o + "\"";
        rd.add(w, "must be one of " + list + " (got " + shortJson(e) + ")");
        continue;
      }
      axis.tokens.push_back(e.get<std::string>());
    } else {
      double v = 0.0;
      if (rd.number(e, w, ref.spec, v)) axis.values.push_back(v);
    }
  }
  if (rd.problems.size() == before) out.push_back(std::move(axis));
}

std::string joinWhere(const std::string& prefix, const std::string& where) {
  return where.empty() ? prefix : prefix + "." + where;
}

}  // namespace

std::optional<Study> parseStudy(const std::string& text, const std::string& file,
                                const ProfileDirs& dirs, Problems& problems) {
  const auto j = parseJson(text, file, problems);
  if (!j) return std::nullopt;
  Reader rd{file, problems};
  auto kind = j->find("kind");
  if (kind == j->end()) {
    rd.add("kind", "is missing (required): must be \"study\"");
    return std::nullopt;
  }
  if (!kind->is_string() || kind->get<std::string>() != "study") {
    rd.add("kind", "must be \"study\" (got " + shortJson(*kind) + ")");
    return std::nullopt;
  }
  const std::size_t before = problems.size();
  if (auto v = j->find("version");
      v != j->end() && (!v->is_number_integer() || v->get<long long>() != kFormatVersion))
    rd.add("version", "must be 1 (got " + shortJson(*v) + ")");
  checkKeys(*j,
            {"kind", "version", "notes", "name", "description", "base", "members", "seed",
             "sampling", "variations", "spasm_seeds", "grid", "envelope_bin_s"},
            file, "", problems);
  Study st;
  if (auto n = j->find("name"); n != j->end()) rd.text(*n, "name", 80, st.name);
  if (auto d = j->find("description"); d != j->end())
    rd.text(*d, "description", 2000, st.description);

  // The base scenario: a session file (relative to the study file) or an inline session.
  auto b = j->find("base");
  const fs::path folder = fs::path(file).parent_path();
  bool have_base = false;
  if (b == j->end()) {
    rd.add("base", "is missing (required): a session file or an inline session object");
  } else if (b->is_string()) {
    const std::string path = (folder / b->get<std::string>()).string();
    if (auto sc = loadSession(path, dirs, problems)) st.base = *sc, have_base = true;
  } else if (b->is_object()) {
    Json session = *b;
    if (!session.contains("kind")) session["kind"] = "session";
    Problems inner;
    if (auto sc = parseSession(session.dump(), file, dirs, inner)) st.base = *sc, have_base = true;
    for (auto& p : inner) {
      if (p.file == file) p.where = joinWhere("base", p.where);
      problems.push_back(std::move(p));
    }
  } else {
    rd.wrongType("base", "a session file path or an inline session object", *b);
  }
  if (have_base && st.base.run.continuous) {
    rd.add("base.run.continuous", "a study runs fixed-length runs (got true)");
    have_base = false;
  }

  if (auto m = j->find("members"); m != j->end()) {
    rd.integer(*m, "members", 1, kMaxStudyMembers, st.members);
  } else {
    rd.add("members", "is missing (required): how many variations, member 0 the nominal one");
  }
  if (auto s = j->find("seed"); s != j->end()) {
    long long seed = 1;
    if (rd.integer(*s, "seed", 0, 9007199254740991LL, seed))
      st.seed = static_cast<std::uint64_t>(seed);
  }
  if (auto s = j->find("sampling"); s != j->end())
    rd.choice(*s, "sampling", kStudySamplingNames, st.sampling);
  if (auto s = j->find("spasm_seeds"); s != j->end()) {
    if (!s->is_boolean()) {
      rd.wrongType("spasm_seeds", "true or false", *s);
    } else {
      st.spasm_seeds = s->get<bool>();
    }
  }
  if (!have_base) return std::nullopt;  // the rest is checked against the base

  if (st.spasm_seeds) {
    const HumanTorqueData& h = st.base.profile.human_torque;
    if (h.mode != HumanTorqueMode::Spasm) {
      rd.add("spasm_seeds",
             "needs the base profile's human_torque.mode \"spasm\" (got \"" +
                 std::string(kHumanTorqueModeNames[static_cast<std::size_t>(h.mode)]) + "\")");
    } else if (!h.spasm_onsets_s.empty()) {
      rd.add("spasm_seeds",
             "the base profile lists its spasm onsets (human_torque.spasm_onsets_s): "
             "seeds only vary random onsets");
    }
  }
  if (auto v = j->find("variations"); v != j->end()) {
    if (!v->is_array() || v->size() > kMaxStudyVariations) {
      rd.add("variations", "must be a list of at most " + std::to_string(kMaxStudyVariations) +
                               " variations (got " + shortJson(*v) + ")");
    } else {
      for (std::size_t i = 0; i < v->size(); ++i)
        readVariation((*v)[i], "variations[" + std::to_string(i) + "]", st.base.profile, rd,
                      st.variations);
    }
  }
  if (auto g = j->find("grid"); g != j->end()) {
    if (!g->is_array() || g->size() > 4) {
      rd.add("grid", "must be a list of at most 4 axes {\"name\": ..., \"values\": [...]} (got " +
                         shortJson(*g) + ")");
    } else {
      for (std::size_t i = 0; i < g->size(); ++i)
        readGridAxis((*g)[i], "grid[" + std::to_string(i) + "]", rd, st.grid);
    }
  }
  if (auto e = j->find("envelope_bin_s"); e != j->end()) {
    rd.number(*e, "envelope_bin_s",
              {"envelope_bin_s", "s", st.base.run.dt_s, st.base.run.duration_s, false, false},
              st.envelope_bin_s);
  }
  if (problems.size() != before) return std::nullopt;

  // Limits of the whole study.
  const double grid_points = [&] {
    double n = 1;
    for (const auto& a : st.grid) n *= static_cast<double>(a.size());
    return n;
  }();
  if (grid_points > kMaxStudyGridPoints) {
    rd.add("grid", "has " + formatNumber(grid_points) + " points; at most " +
                       std::to_string(kMaxStudyGridPoints));
    return std::nullopt;
  }
  const double runs = static_cast<double>(st.members) * grid_points;
  if (runs > kMaxStudyRuns) {
    rd.add("members", "members x grid points = " + formatNumber(runs) + " runs; at most " +
                          std::to_string(kMaxStudyRuns));
  }
  const double steps = runs * static_cast<double>(st.stepsPerRun());
  if (steps > kMaxStudySteps) {
    rd.add("members", "the study has " + formatNumber(steps) +
                          " control steps in all (runs x duration_s / dt_s); at most " +
                          formatNumber(kMaxStudySteps));
  }
  if (grid_points * static_cast<double>(st.envelopeBins()) > kMaxEnvelopeCells) {
    rd.add("envelope_bin_s",
           "grid points x time bins = " +
               formatNumber(grid_points * static_cast<double>(st.envelopeBins())) + "; at most " +
               std::to_string(kMaxEnvelopeCells) + " (use wider bins)");
  }
  if (problems.size() != before) return std::nullopt;
  // Every grid point must make a runnable scenario with the nominal profile.
  for (long long g = 0; g < st.gridPoints(); ++g) {
    Scenario sc = st.base;
    applyGridPoint(st, g, sc.controller);
    const auto issues = checkScenario(sc);
    if (!issues.empty()) {
      std::string settings;
      for (const auto& s : gridSettings(st, g)) settings += (settings.empty() ? "" : ", ") + s;
      rd.add("grid", "point " + std::to_string(g) + " (" + settings + "): " + issues.front().str());
      return std::nullopt;
    }
  }
  return st;
}

std::optional<Study> loadStudy(const std::string& path, const ProfileDirs& dirs,
                               Problems& problems) {
  const auto text = readTextFile(path, problems);
  if (!text) return std::nullopt;
  return parseStudy(*text, path, dirs, problems);
}

std::string studyToJson(const Study& st) {
  Json j = Json::object();
  j["kind"] = "study";
  j["version"] = kFormatVersion;
  j["name"] = st.name;
  j["description"] = st.description;
  j["base"] = Json::parse(sessionToJson(st.base));
  j["members"] = st.members;
  j["seed"] = st.seed;
  j["sampling"] = std::string(kStudySamplingNames[static_cast<std::size_t>(st.sampling)]);
  Json vars = Json::array();
  for (const auto& v : st.variations) {
    Json o = Json::object();
    o["field"] = v.field;
    if (v.relative) {
      o["percent"] = v.percent;
    } else {
      o["range"] = Json::array({v.low, v.high});
    }
    o["distribution"] =
        std::string(kStudyDistributionNames[static_cast<std::size_t>(v.distribution)]);
    if (v.distribution == StudyDistribution::Normal) o["sigmas"] = v.sigmas;
    vars.push_back(std::move(o));
  }
  j["variations"] = std::move(vars);
  j["spasm_seeds"] = st.spasm_seeds;
  Json grid = Json::array();
  for (const auto& a : st.grid) {
    Json o = Json::object();
    o["name"] = a.name;
    o["values"] = a.choice ? Json(a.tokens) : Json(a.values);
    grid.push_back(std::move(o));
  }
  j["grid"] = std::move(grid);
  j["envelope_bin_s"] = st.envelope_bin_s;
  return j.dump(2) + "\n";
}

// --- members.csv ----------------------------------------------------------------------------

namespace {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string num(double v) {
  return std::isnan(v) ? std::string() : formatNumber(v);
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(std::move(cur));
  return out;
}

std::string membersHeader(const Study& st) {
  std::string h = "run,member,grid,seed";
  for (const auto& v : st.variations) h += "," + v.field;
  for (const auto& a : st.grid) h += ",controller." + a.name;
  for (auto m : kStudyMetricNames) h += "," + std::string(m);
  return h + ",verdict,first_t_s,reasons";
}

/// The columns of a run that follow from the study alone (run .. grid values).
std::string rowPrefix(const Study& st, const StudySamples& samples, long long run) {
  const long long m = run % st.members, g = run / st.members;
  std::string row = std::to_string(run) + "," + std::to_string(m) + "," + std::to_string(g) + "," +
                    std::to_string(samples.seeds[static_cast<std::size_t>(m)]);
  for (double v : samples.values[static_cast<std::size_t>(m)]) row += "," + formatNumber(v);
  for (const auto& s : gridSettings(st, g)) row += "," + csvField(s.substr(s.find('=') + 1));
  return row;
}

}  // namespace

std::string membersCsv(const Study& st, const StudySamples& samples,
                       const std::vector<MemberResult>& results) {
  std::string out = membersHeader(st) + "\n";
  for (const auto& r : results) {
    if (!r.ran()) continue;
    out += rowPrefix(st, samples, r.run);
    for (double v : r.metrics) out += "," + num(v);
    out += "," + std::string(verdictToken(r.level)) + "," + formatNumber(r.first_t_s) + "," +
           csvField(r.reasons) + "\n";
  }
  return out;
}

bool parseMembersCsv(const std::string& text, const std::string& file, const Study& st,
                     std::vector<MemberResult>& results, Problems& problems) {
  const StudySamples samples = sampleStudy(st);
  std::istringstream in(text);
  std::string line;
  std::size_t line_no = 1;
  if (!std::getline(in, line) || line != membersHeader(st)) {
    problems.push_back({file, "line 1", "header does not match the study's columns"});
    return false;
  }
  const std::size_t prefix_cols = 4 + st.variations.size() + st.grid.size();
  const std::size_t cols = prefix_cols + kStudyMetricNames.size() + 3;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = "line " + std::to_string(line_no);
    const auto f = splitCsvLine(line);
    long long run = -1;
    if (f.size() != cols ||
        std::from_chars(f[0].data(), f[0].data() + f[0].size(), run).ec != std::errc() || run < 0 ||
        run >= st.runs()) {
      problems.push_back({file, where, "is not a row of this study"});
      return false;
    }
    std::string prefix;
    for (std::size_t i = 0; i < prefix_cols; ++i) prefix += (i ? "," : "") + csvField(f[i]);
    if (prefix != rowPrefix(st, samples, run)) {
      problems.push_back(
          {file, where,
           "run " + std::to_string(run) + " has other varied values than the study samples"});
      return false;
    }
    MemberResult& r = results[static_cast<std::size_t>(run)];
    if (r.ran()) {
      problems.push_back({file, where, "run " + std::to_string(run) + " appears twice"});
      return false;
    }
    r.run = run;
    for (std::size_t k = 0; k < kStudyMetricNames.size(); ++k) {
      const std::string& cell = f[prefix_cols + k];
      r.metrics[k] = cell.empty() ? std::numeric_limits<double>::quiet_NaN()
                                  : std::strtod(cell.c_str(), nullptr);
    }
    const std::string& token = f[prefix_cols + kStudyMetricNames.size()];
    bool known = false;
    for (std::size_t l = 0; l < kVerdictTokens.size(); ++l) {
      if (kVerdictTokens[l] == token) r.level = static_cast<VerdictLevel>(l), known = true;
    }
    if (!known) {
      problems.push_back(
          {file, where, "verdict must be ok, caution or not_ok (got " + token + ")"});
      return false;
    }
    r.first_t_s = std::strtod(f[prefix_cols + kStudyMetricNames.size() + 1].c_str(), nullptr);
    r.reasons = f[prefix_cols + kStudyMetricNames.size() + 2];
  }
  return true;
}

// --- summary.json ---------------------------------------------------------------------------

namespace {

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto rank = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size()))));
  return v[std::min(rank, v.size()) - 1];
}

Json levelCounts(const std::vector<const MemberResult*>& rows) {
  long long n[3] = {0, 0, 0};
  for (const auto* r : rows) ++n[static_cast<int>(r->level)];
  const long long total = n[0] + n[1] + n[2];
  Json o = Json::object();
  o["runs"] = total;
  o["ok"] = n[0];
  o["caution"] = n[1];
  o["not_ok"] = n[2];
  o["pass_rate"] = total ? static_cast<double>(n[0]) / static_cast<double>(total) : 0.0;
  const VerdictLevel level = n[2]   ? VerdictLevel::NotOk
                             : n[1] ? VerdictLevel::Caution
                                    : VerdictLevel::Ok;
  o["verdict"] = std::string(verdictToken(level));
  return o;
}

Json settingsObject(const Study& st, long long g) {
  Json o = Json::object();
  for (const auto& s : gridSettings(st, g)) {
    const auto eq = s.find('=');
    const std::string key = s.substr(0, eq), val = s.substr(eq + 1);
    const bool choice = std::any_of(st.grid.begin(), st.grid.end(),
                                    [&](const auto& a) { return a.name == key && a.choice; });
    o[key] = choice ? Json(val) : Json(std::strtod(val.c_str(), nullptr));
  }
  return o;
}

}  // namespace

std::string studyVerdictWords(const Study& st, const std::vector<MemberResult>& results) {
  long long n[3] = {0, 0, 0}, total = 0;
  for (const auto& r : results) {
    if (r.ran()) ++n[static_cast<int>(r.level)], ++total;
  }
  if (total == 0) return "No run was made.";
  std::string s = (n[0] == total ? "OK in all " : "OK in " + std::to_string(n[0]) + " of ") +
                  std::to_string(total) + " runs";
  if (n[1]) s += "; caution in " + std::to_string(n[1]);
  if (n[2]) s += "; not OK in " + std::to_string(n[2]);
  const long long w = worstRun(results);
  if (w >= 0 && results[static_cast<std::size_t>(w)].level != VerdictLevel::Ok) {
    const MemberResult& r = results[static_cast<std::size_t>(w)];
    std::string first = r.reasons.substr(0, r.reasons.find(" | "));
    s += ". Worst: " +
         (st.grid.empty()
              ? "member " + std::to_string(w)
              : "run " + std::to_string(w) + " (member " + std::to_string(w % st.members) +
                    ", grid point " + std::to_string(w / st.members) + ")") +
         ": " + first;
  }
  return s + ".";
}

std::string summaryJson(const Study& st, const StudySamples& samples,
                        const std::vector<MemberResult>& results, const std::string& shard) {
  std::vector<const MemberResult*> rows;
  for (const auto& r : results) {
    if (r.ran()) rows.push_back(&r);
  }
  Json j = Json::object();
  j["kind"] = "study-summary";
  j["version"] = kFormatVersion;
  j["study"] = st.name;
  j["complete"] = shard.empty() && static_cast<long long>(rows.size()) == st.runs();
  if (!shard.empty()) j["shard"] = shard;
  j["members"] = st.members;
  j["grid_points"] = st.gridPoints();
  const Json counts = levelCounts(rows);
  j["verdict"] = counts["verdict"];
  j["summary"] = studyVerdictWords(st, results);
  for (const char* k : {"runs", "ok", "caution", "not_ok", "pass_rate"}) j[k] = counts[k];
  Json grid = Json::array();
  for (long long g = 0; g < st.gridPoints(); ++g) {
    std::vector<const MemberResult*> at;
    for (const auto* r : rows) {
      if (r->run / st.members == g) at.push_back(r);
    }
    Json o = Json::object();
    o["grid"] = g;
    o["settings"] = settingsObject(st, g);
    const Json c = levelCounts(at);
    for (auto it = c.begin(); it != c.end(); ++it) o[it.key()] = *it;
    grid.push_back(std::move(o));
  }
  j["grid"] = std::move(grid);
  Json metrics = Json::object();
  for (std::size_t k = 0; k < kStudyMetricNames.size(); ++k) {
    std::vector<double> v;
    for (const auto* r : rows) {
      if (!std::isnan(r->metrics[k])) v.push_back(r->metrics[k]);
    }
    Json o = Json::object();
    o["count"] = v.size();
    if (!v.empty()) {
      o["p5"] = percentile(v, 5);
      o["p50"] = percentile(v, 50);
      o["p95"] = percentile(v, 95);
      o["max"] = *std::max_element(v.begin(), v.end());
    }
    metrics[std::string(kStudyMetricNames[k])] = std::move(o);
  }
  j["metrics"] = std::move(metrics);
  const long long w = worstRun(results);
  if (w >= 0) {
    const MemberResult& r = results[static_cast<std::size_t>(w)];
    const auto m = static_cast<std::size_t>(w % st.members);
    Json o = Json::object();
    o["run"] = w;
    o["member"] = static_cast<long long>(m);
    o["grid"] = w / st.members;
    o["settings"] = settingsObject(st, w / st.members);
    Json varied = Json::object();
    for (std::size_t d = 0; d < st.variations.size(); ++d)
      varied[st.variations[d].field] = samples.values[m][d];
    o["varied"] = std::move(varied);
    o["seed"] = samples.seeds[m];
    o["verdict"] = std::string(verdictToken(r.level));
    o["first_t_s"] = r.first_t_s;
    o["why"] = r.reasons;
    o["session"] = "worst-session.json";
    j["worst"] = std::move(o);
  }
  return j.dump(2) + "\n";
}

// --- envelope -------------------------------------------------------------------------------

namespace {
/// t of step n as Simulation prints it (n / rate when 1/dt is a whole number).
double stepTime(const Study& st, long long n) {
  const double h = st.base.run.dt_s;
  const double rate = std::fabs(1.0 / h - std::round(1.0 / h)) < 1e-9 ? std::round(1.0 / h) : 0.0;
  return rate > 0.0 ? static_cast<double>(n) / rate : static_cast<double>(n) * h;
}
}  // namespace

std::string envelopeCsv(const Study& st, const StudyEnvelope& env) {
  std::string out = "grid,t_s,count";
  for (auto s : kEnvelopeSignals) {
    for (const char* q : {"min", "p5", "p50", "p95", "max"}) out += "," + std::string(s) + "_" + q;
  }
  out += "\n";
  const long long spb = st.stepsPerBin();
  for (long long g = 0; g < env.gridPoints(); ++g) {
    for (long long b = 0; b < env.bins(); ++b) {
      out += std::to_string(g) + "," + formatNumber(stepTime(st, b * spb)) + "," +
             std::to_string(env.at(g, b, 0).count());
      for (std::size_t k = 0; k < kEnvelopeSignals.size(); ++k) {
        const EnvelopeStats& e = env.at(g, b, k);
        const bool any = e.count() > 0;
        out += "," + (any ? formatNumber(e.min()) : "");
        for (double q : {0.05, 0.5, 0.95}) out += "," + (any ? formatNumber(e.quantile(q)) : "");
        out += "," + (any ? formatNumber(e.max()) : "");
      }
      out += "\n";
    }
  }
  return out;
}

std::string envelopeStateCsv(const StudyEnvelope& env) {
  std::string out = "grid,bin,signal,count,min,max,cells\n";
  for (long long g = 0; g < env.gridPoints(); ++g) {
    for (long long b = 0; b < env.bins(); ++b) {
      for (std::size_t k = 0; k < kEnvelopeSignals.size(); ++k) {
        const EnvelopeStats& e = env.at(g, b, k);
        if (e.count() == 0) continue;
        out += std::to_string(g) + "," + std::to_string(b) + "," + std::to_string(k) + "," +
               std::to_string(e.count()) + "," + formatNumber(e.min()) + "," +
               formatNumber(e.max()) + ",";
        bool first = true;
        for (std::size_t c = 0; c < e.cells().size(); ++c) {
          if (e.cells()[c] == 0) continue;
          out += (first ? "" : " ") + std::to_string(c) + ":" + std::to_string(e.cells()[c]);
          first = false;
        }
        out += "\n";
      }
    }
  }
  return out;
}

bool parseEnvelopeState(const std::string& text, const std::string& file, StudyEnvelope& env,
                        Problems& problems) {
  std::istringstream in(text);
  std::string line;
  std::size_t line_no = 1;
  if (!std::getline(in, line) || line != "grid,bin,signal,count,min,max,cells") {
    problems.push_back({file, "line 1", "is not an envelope state (header)"});
    return false;
  }
  while (std::getline(in, line)) {
    ++line_no;
    const auto f = splitCsvLine(line);
    long long g = -1, b = -1, k = -1, count = 0;
    auto bad = [&] {
      problems.push_back({file, "line " + std::to_string(line_no), "is not an envelope row"});
      return false;
    };
    if (f.size() != 7) return bad();
    auto toInt = [](const std::string& s, long long& v) {
      return std::from_chars(s.data(), s.data() + s.size(), v).ec == std::errc();
    };
    if (!toInt(f[0], g) || !toInt(f[1], b) || !toInt(f[2], k) || !toInt(f[3], count) || g < 0 ||
        g >= env.gridPoints() || b < 0 || b >= env.bins() || k < 0 || k >= 3 || count <= 0)
      return bad();
    std::vector<std::uint32_t> cells(EnvelopeStats::kCells, 0);
    std::istringstream cs(f[6]);
    long long sum = 0;
    for (std::string pair; cs >> pair;) {
      const auto colon = pair.find(':');
      long long c = -1, n = 0;
      if (colon == std::string::npos || !toInt(pair.substr(0, colon), c) ||
          !toInt(pair.substr(colon + 1), n) || c < 0 || c >= EnvelopeStats::kCells || n <= 0)
        return bad();
      cells[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(n);
      sum += n;
    }
    if (sum != count) return bad();
    EnvelopeStats part;
    part.restore(count, std::strtod(f[4].c_str(), nullptr), std::strtod(f[5].c_str(), nullptr),
                 std::move(cells));
    env.at(g, b, static_cast<std::size_t>(k)).merge(part);
  }
  return true;
}

std::string memberSessionJson(const Study& st, const StudySamples& samples, long long run) {
  return sessionToJson(memberScenario(st, samples, run));
}

}  // namespace kjosim
