// Study files (`"kind": "study"`): parseStudy / loadStudy with their validation, and
// studyToJson. The files a study writes are in study_results_io.cpp.
#include <algorithm>
#include <filesystem>

#include "io_internal.h"
#include "kjosim/study_io.h"

namespace kjosim {

namespace fs = std::filesystem;
using namespace io_detail;

namespace {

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

}  // namespace kjosim
