// The files a study writes and study-merge reads back: members.csv, summary.json,
// envelope.csv, envelope-state.csv, the worst run's session. The study file itself is read and
// written in study_io.cpp.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "engine/io/io_internal.h"
#include "engine/io/protocol_io.h"
#include "engine/study/study_io.h"
#include "engine/study/study_stats.h"

namespace kjosim {

using namespace io_detail;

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
  return h + ",verdict,first_t_s,first_reason,reasons";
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
           r.kind + "," + csvField(r.reasons) + "\n";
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
  const std::size_t cols = prefix_cols + kStudyMetricNames.size() + 4;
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
    r.kind = f[prefix_cols + kStudyMetricNames.size() + 2];
    r.reasons = f[prefix_cols + kStudyMetricNames.size() + 3];
  }
  return true;
}

// --- summary.json ---------------------------------------------------------------------------

namespace {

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
  j["summary"] = studyVerdictWords(st, samples, results);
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
    // The one nearest-rank rule (study_stats.h), which the GUI's percentile table shows too.
    const MetricPercentiles m = metricPercentiles(st, results, k);
    Json o = Json::object();
    o["count"] = m.count;
    if (m.count > 0) {
      o["p5"] = m.p5;
      o["p50"] = m.p50;
      o["p95"] = m.p95;
      o["max"] = m.max;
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
    for (const char* q : {"min", "p5", "p50", "p95", "max"})
      out += "," + std::string(signalSpec(s).column) + "_" + q;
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
  const Scenario sc = memberScenario(st, samples, run);
  // A protocol study's member is a protocol file (its base and blocks), read back by run
  // --protocol.
  return sc.protocol ? selfContainedProtocolJson(sc) : sessionToJson(sc);
}

}  // namespace kjosim
