// Study files (`"kind": "study"`): parseStudy / loadStudy with their validation, and
// studyToJson. The files a study writes are in study_results_io.cpp.
#include <algorithm>
#include <filesystem>

#include "engine/io/io_internal.h"
#include "engine/io/protocol_io.h"
#include "engine/schema/phrase.h"
#include "engine/study/study_io.h"
#include "engine/study/study_words.h"

namespace kjosim {

namespace fs = std::filesystem;
using namespace io_detail;

void visitFields(FieldVisitor& v, Study& st) {
  v.require({"members"});
  v.text({"name", 80, "Shown in the summary and the GUI"}, st.name);
  v.text({"description", 2000, "What the study asks, in words"}, st.description);
  v.integer({"members", 1, kMaxStudyMembers,
             "Population size, member 0 included: member 0 is always the base scenario itself, "
             "unchanged"},
            st.members);
  long long seed = static_cast<long long>(std::min<std::uint64_t>(st.seed, kMaxStudySeed));
  v.integer({"seed", 0, kMaxStudySeed,
             "Seed of the population: the same file gives the same members on any machine"},
            seed);
  st.seed = static_cast<std::uint64_t>(seed);
  visitChoice(v, "sampling", kStudySamplingNames, st.sampling,
              "lhs: Latin hypercube (each variation's range cut into members - 1 equally likely "
              "strata, one member in each); random: plain Monte Carlo");
  v.flag({"spasm_seeds",
          "Give every member but 0 its own human_torque.seed (random spasm onsets); needs the "
          "base profile's human_torque.mode spasm and no listed spasm_onsets_s"},
         st.spasm_seeds);
  v.number({"envelope_bin_s", "s", 0.0, 86400.0, true, false,
            "Width of the envelope's time bins; at least the run's dt_s, at most its duration_s"},
           st.envelope_bin_s);
}

void visitFields(FieldVisitor& v, StudyVariation& var) {
  v.require({"field"});
  v.text({"field", 200,
          "Dotted path of a numeric profile field (patient.body_mass_kg, drive.km_Nm_per_A, ...)"},
         var.field);
  v.number({"percent", "%", 0.0, 100.0, true, false,
            "Vary the field by +- this share of its nominal value; or give \"range\": [low, high] "
            "in the field's unit instead (exactly one of the two; both ends within the field's "
            "rule)"},
           var.percent);
  visitChoice(v, "distribution", kStudyDistributionNames, var.distribution,
              "uniform over the range, or normal: centred on the nominal value (percent) or the "
              "middle of the range, truncated to the range");
  v.number({"sigmas", "", 0.5, 6.0, false, false,
            "normal only: the half-range is this many standard deviations"},
           var.sigmas);
}

void visitFields(FieldVisitor& v, StudyGridAxis& axis) {
  v.require({"name"});
  v.text({"name", 64,
          "A key of the session's controller object; with \"values\": a list of 1 to 100 "
          "numbers for a gain (each within its rule) or tokens for a choice (type, switching, "
          "regressor, psi0)"},
         axis.name);
}

namespace {

// --- reading --------------------------------------------------------------------------------

struct Reader {
  const std::string& file;
  Problems& problems;
  void add(const std::string& where, const std::string& what) {
    problems.push_back({file, where, what});
  }
  void wrongType(const std::string& where, const std::string& expected, const Json& got) {
    add(where, "must be " + expected + " (got " + typeName(got) + " " + shortJson(got) + ")");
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
  StudyVariation v;
  if (!readFields(j, rd.file, where, rd.problems, [&](FieldVisitor& fv) { visitFields(fv, v); },
                  {"range", "notes"}))
    return;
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
    if (ref.optional && !ref.has_value)
      return rd.add(where + ".percent", fillTemplate(study_words::kDerives, {v.field}));
    if (ref.value == 0.0)
      return rd.add(where + ".percent", fillTemplate(study_words::kNominalZero, {v.field}));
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
                    fillTemplate(study_words::kWouldSpan,
                                 {v.field, formatNumber(v.low), formatNumber(v.high) + unit, rule,
                                  formatNumber(x)}));
    }
  }
  if (j.contains("sigmas") && v.distribution != StudyDistribution::Normal)
    return rd.add(where + ".sigmas", "only applies to \"distribution\": \"normal\"");
  if (rd.problems.size() == before) out.push_back(std::move(v));
}

void readGridAxis(const Json& j, const std::string& where, Reader& rd,
                  std::vector<StudyGridAxis>& out) {
  if (!j.is_object()) return rd.wrongType(where, "an object {\"name\": ..., \"values\": [...]}", j);
  const std::size_t before = rd.problems.size();
  StudyGridAxis axis;
  if (!readFields(j, rd.file, where, rd.problems, [&](FieldVisitor& fv) { visitFields(fv, axis); },
                  {"values"}))
    return;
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
  if (!vals->is_array() || vals->empty() || vals->size() > kMaxStudyGridValues)
    return rd.add(where + ".values", "must be a list of 1 to " +
                                         std::to_string(kMaxStudyGridValues) + " values (got " +
                                         shortJson(*vals) + ")");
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
      // A repeated value would run the same grid points twice and count them twice.
      if (std::find(axis.tokens.begin(), axis.tokens.end(), e.get<std::string>()) !=
          axis.tokens.end()) {
        rd.add(w, "value \"" + e.get<std::string>() + "\" of " + axis.name + " appears twice");
        continue;
      }
      axis.tokens.push_back(e.get<std::string>());
    } else {
      double v = 0.0;
      if (!rd.number(e, w, ref.spec, v)) continue;
      if (std::find(axis.values.begin(), axis.values.end(), v) != axis.values.end()) {
        rd.add(w, "value " + formatNumber(v) + " of " + axis.name + " appears twice");
        continue;
      }
      axis.values.push_back(v);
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
  Study st;
  readFields(*j, file, "", problems, [&](FieldVisitor& v) { visitFields(v, st); },
             {"kind", "version", "notes", "base", "protocol", "variations", "grid"});
  // The base scenario: a session file (relative to the study file) or an inline session; or a
  // protocol file or object under "protocol" (the whole therapy session rehearsed).
  auto b = j->find("base");
  const auto protocol = j->find("protocol");
  const fs::path folder = fs::path(file).parent_path();
  bool have_base = false;
  if (b != j->end() && protocol != j->end()) {
    rd.add("protocol", "give either base (a session) or protocol, not both");
  } else if (protocol != j->end()) {
    Problems inner;
    std::optional<Scenario> sc;
    if (protocol->is_string()) {
      sc = loadProtocol((folder / protocol->get<std::string>()).string(), dirs, inner);
    } else if (protocol->is_object()) {
      Json p = *protocol;
      if (!p.contains("kind")) p["kind"] = "protocol";
      sc = parseProtocol(p.dump(), file, dirs, inner);
    } else {
      rd.wrongType("protocol", "a protocol file path or an inline protocol object", *protocol);
    }
    if (sc) st.base = std::move(*sc), have_base = true;
    for (auto& p : inner) {
      if (p.file == file) p.where = joinWhere("protocol", p.where);
      problems.push_back(std::move(p));
    }
  } else if (b == j->end()) {
    rd.add("base", "is missing (required): a session file or an inline session object");
  } else if (b->is_string()) {
    const std::string path = (folder / b->get<std::string>()).string();
    const std::size_t at = problems.size();
    if (auto sc = loadSession(path, dirs, problems)) {
      st.base = *sc, have_base = true;
    } else {  // say which field led there: the session's own problems follow
      problems.insert(problems.begin() + static_cast<std::ptrdiff_t>(at),
                      {file, "base",
                       "the session file " + path +
                           " (relative to this study file) is not "
                           "usable:"});
    }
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

  if (!have_base) return std::nullopt;  // the rest is checked against the base

  if (st.spasm_seeds) {
    const HumanTorqueData& h = st.base.profile.human_torque;
    if (h.mode != HumanTorqueMode::Spasm) {
      rd.add("spasm_seeds",
             fillTemplate(study_words::kSeedsNeedSpasm,
                          {std::string(kHumanTorqueModeNames[static_cast<std::size_t>(h.mode)])}));
    } else if (!h.spasm_onsets_s.empty()) {
      rd.add("spasm_seeds", study_words::kSeedsOnsetsListed);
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
    if (!g->is_array() || g->size() > kMaxStudyGridAxes) {
      rd.add("grid", "must be a list of at most " + std::to_string(kMaxStudyGridAxes) +
                         " axes {\"name\": ..., \"values\": [...]} (got " + shortJson(*g) + ")");
    } else {
      for (std::size_t i = 0; i < g->size(); ++i)
        readGridAxis((*g)[i], "grid[" + std::to_string(i) + "]", rd, st.grid);
    }
  }
  if (auto e = j->find("envelope_bin_s"); e != j->end() && problems.size() == before) {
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

std::pair<std::string, std::string> studyBaseJson(const Scenario& base) {
  Json j;
  if (base.protocol) {
    j = Json::parse(selfContainedProtocolJson(base));
  } else {
    j = Json::parse(sessionToJson(base));
  }
  return {base.protocol ? "protocol" : "base", j.dump(2)};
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
  const Json fields = toJsonObject(st);  // the table's fields, in its order
  for (auto it = fields.begin(); it != fields.end(); ++it) j[it.key()] = *it;
  const auto [base_key, base_json] = studyBaseJson(st.base);
  j[base_key] = Json::parse(base_json);
  Json vars = Json::array();
  for (const auto& v : st.variations) {
    Json o = toJsonObject(v);
    if (!v.relative) {
      o.erase("percent");
      o["range"] = Json::array({v.low, v.high});
    }
    if (v.distribution != StudyDistribution::Normal) o.erase("sigmas");
    vars.push_back(std::move(o));
  }
  j["variations"] = std::move(vars);
  Json grid = Json::array();
  for (const auto& a : st.grid) {
    Json o = toJsonObject(a);
    o["values"] = a.choice ? Json(a.tokens) : Json(a.values);
    grid.push_back(std::move(o));
  }
  j["grid"] = std::move(grid);
  return j.dump(2) + "\n";
}

}  // namespace kjosim
