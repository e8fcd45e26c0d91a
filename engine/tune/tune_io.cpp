// tuned.report.json (engine/tune/tune_io.h, docs/tuning.md "The report").
#include "engine/tune/tune_io.h"

#include <cmath>
#include <limits>

#include "engine/control/control_law.h"
#include "engine/io/io.h"
#include "engine/io/io_internal.h"
#include "engine/run/device_presets.h"

namespace kjosim {

namespace {

using io_detail::Json;
constexpr const char* kKind = "tune_report";

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json figuresJson(const TuneRunFigures& f) {
  Json j = Json::object();
  j["ran"] = f.ran;
  j["aborted"] = f.aborted;
  j["rms_error_deg"] = number(f.rms_error_deg);
  j["max_error_deg"] = number(f.max_error_deg);
  j["peak_current_A"] = number(f.peak_current_A);
  j["chattering_A_per_s"] = number(f.chattering_A_per_s);
  j["verdict"] = std::string(verdictToken(f.verdict));
  j["verdict_summary"] = f.verdict_summary;
  return j;
}

/// Reads the report's own (non-schema) fields with messages naming the key.
class Reader {
 public:
  Reader(const std::string& file, Problems& problems) : file_(file), problems_(problems) {}
  const Json* get(const Json& j, const std::string& path, const char* key) {
    auto it = j.find(key);
    if (it == j.end()) {
      fail(path, key, "is missing (required)");
      return nullptr;
    }
    return &*it;
  }
  double num(const Json& j, const std::string& path, const char* key) {
    const Json* v = get(j, path, key);
    if (!v) return 0.0;
    if (v->is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v->is_number()) {
      fail(path, key, "must be a number (got " + io_detail::typeName(*v) + ")");
      return 0.0;
    }
    return v->get<double>();
  }
  long long integer(const Json& j, const std::string& path, const char* key) {
    const Json* v = get(j, path, key);
    if (!v) return 0;
    if (!v->is_number_integer()) {
      fail(path, key, "must be a whole number (got " + io_detail::typeName(*v) + ")");
      return 0;
    }
    return v->get<long long>();
  }
  bool flag(const Json& j, const std::string& path, const char* key) {
    const Json* v = get(j, path, key);
    if (!v) return false;
    if (!v->is_boolean()) {
      fail(path, key, "must be true or false (got " + io_detail::typeName(*v) + ")");
      return false;
    }
    return v->get<bool>();
  }
  std::string text(const Json& j, const std::string& path, const char* key) {
    const Json* v = get(j, path, key);
    if (!v) return "";
    if (!v->is_string()) {
      fail(path, key, "must be text (got " + io_detail::typeName(*v) + ")");
      return "";
    }
    return checkedText(v->get_ref<const std::string&>(), path, key);
  }
  /// The report's texts reach the PDF and the terminal: the rule of every text field, with no
  /// length of its own (messages and summaries are the program's, only the characters matter).
  std::string checkedText(const std::string& s, const std::string& path, const std::string& key) {
    if (const std::string rule = checkText({key, s.size()}, s); !rule.empty()) {
      fail(path, key, rule);
      return "";
    }
    return s;
  }
  const Json* array(const Json& j, const std::string& path, const char* key) {
    const Json* v = get(j, path, key);
    if (v && !v->is_array()) {
      fail(path, key, "must be a list (got " + io_detail::typeName(*v) + ")");
      return nullptr;
    }
    return v;
  }
  const Json* object(const Json& j, const std::string& path, const char* key) {
    const Json* v = get(j, path, key);
    if (v && !v->is_object()) {
      fail(path, key, "must be an object (got " + io_detail::typeName(*v) + ")");
      return nullptr;
    }
    return v;
  }
  void fail(const std::string& path, const std::string& key, const std::string& what) {
    problems_.push_back({file_, io_detail::joinPath(path, key), what});
  }
  const std::string& file() const { return file_; }
  Problems& problems() { return problems_; }

 private:
  std::string file_;
  Problems& problems_;
};

TuneRunFigures figuresFrom(const Json& j, const std::string& path, Reader& r) {
  TuneRunFigures f;
  f.ran = r.flag(j, path, "ran");
  f.aborted = r.flag(j, path, "aborted");
  f.rms_error_deg = r.num(j, path, "rms_error_deg");
  f.max_error_deg = r.num(j, path, "max_error_deg");
  f.peak_current_A = r.num(j, path, "peak_current_A");
  f.chattering_A_per_s = r.num(j, path, "chattering_A_per_s");
  const std::string v = r.text(j, path, "verdict");
  bool known = false;
  for (std::size_t i = 0; i < kVerdictTokens.size(); ++i) {
    if (kVerdictTokens[i] == v) {
      f.verdict = static_cast<VerdictLevel>(i);
      known = true;
    }
  }
  if (!known) r.fail(path, "verdict", "must be ok, caution or not_ok (got \"" + v + "\")");
  f.verdict_summary = r.text(j, path, "verdict_summary");
  return f;
}

}  // namespace

std::string tuneReportPathFor(const std::string& session_path) {
  return reportPathBeside(session_path);
}

std::string tuneReportJson(const TuneResult& r, const Scenario& base,
                           const std::string& session_file) {
  Json j = Json::object();
  j["kind"] = kKind;
  j["version"] = io_detail::kFormatVersion;
  j["session_file"] = session_file;
  j["profile"] = base.profile.name;
  j["trajectory"] = base.trajectory.name;
  if (base.protocol) {  // a protocol's report only: other reports keep their bytes
    j["protocol"] = base.protocol->name;
    j["judged_by"] =
        "the worst block: every run's figures and verdict are those of its block with the worst "
        "verdict, of those the highest RMS error";
  }
  j["controller"] = std::string(controlLaw(base.controller.type).token);
  // The device the candidates were judged on: the preset the base scenario matches ("custom"
  // when none) and every field a preset sets, as the base holds it.
  Json device = Json::object();
  const DevicePreset* preset = matchingDevicePreset(base);
  device["preset"] = preset ? std::string(preset->token) : std::string("custom");
  Json settings = Json::object();
  for (const DeviceSetting& d : devicePresets().back().settings)
    settings[d.path] = scenarioFieldText(base, d.path).value_or("");
  device["settings"] = std::move(settings);
  j["device"] = std::move(device);
  j["message"] = r.message;
  j["target_met"] = r.target_met;
  j["passes"] = r.passes;
  j["cancelled"] = r.cancelled;
  j["stopped_because"] = r.stopped_because;
  j["target_rms_deg"] = r.target_rms_deg;
  j["budget"] = r.budget;
  j["seed"] = r.seed;
  j["candidates"] = r.candidates;
  j["runs"] = r.runs;
  j["wall_s"] = r.wall_s;
  j["variations"] = r.variations;
  j["variation_fields"] = r.variation_fields;
  Json box = Json::array();
  for (const TuneParameter& p : r.box) {
    Json b = Json::object();
    b["key"] = p.key;
    b["low"] = p.low;
    b["high"] = p.high;
    b["scale"] = p.log_scale ? "log" : "linear";
    box.push_back(std::move(b));
  }
  j["box"] = std::move(box);
  for (const char* side : {"before", "after"}) {
    const bool before = side[0] == 'b';
    Json s = Json::object();
    s["controller"] = io_detail::toJsonObject(before ? r.before : r.after);
    s["figures"] = figuresJson(before ? r.before_figures : r.after_figures);
    j[side] = std::move(s);
  }
  Json cons = Json::array();
  for (const TuneConstraint& c : r.constraints) {
    Json o = Json::object();
    o["name"] = c.name;
    o["stage"] = c.stage;
    o["value"] = number(c.value);
    o["limit"] = number(c.limit);
    o["margin"] = number(c.margin);
    o["ok"] = c.ok;
    o["unit"] = c.unit;
    cons.push_back(std::move(o));
  }
  j["constraints"] = std::move(cons);
  j["switching_note"] = r.switching_note;
  return j.dump(2) + "\n";
}

std::optional<TuneReport> parseTuneReport(const std::string& text, const std::string& file,
                                          Problems& problems) {
  const std::size_t before_count = problems.size();
  auto parsed = io_detail::parseJson(text, file, problems);
  if (!parsed) return std::nullopt;
  const Json& j = *parsed;
  if (!io_detail::checkHeader(j, kKind, file, problems)) return std::nullopt;
  Reader rd(file, problems);
  TuneReport rep;
  TuneResult& r = rep.result;
  rep.session_file = rd.text(j, "", "session_file");
  rep.profile_name = rd.text(j, "", "profile");
  rep.trajectory_name = rd.text(j, "", "trajectory");
  rep.controller = rd.text(j, "", "controller");
  if (const auto d = j.find("device"); d != j.end() && d->is_object()) {
    // Reports before the device option have no "device": the ideal loop.
    rep.device = rd.text(*d, "device", "preset");
    if (const auto s = d->find("settings"); s != d->end() && s->is_object())
      for (auto it = s->begin(); it != s->end(); ++it)
        if (it->is_string())
          rep.device_settings.emplace_back(
              it.key(), rd.checkedText(it->get<std::string>(), "device.settings", it.key()));
  }
  const ControlLawInfo* law = findControlLaw(rep.controller);
  if (!law && problems.size() == before_count)
    rd.fail("", "controller",
            "must be " + controlLawTokens("|") + " (got \"" + rep.controller + "\")");
  r.message = rd.text(j, "", "message");
  r.target_met = rd.flag(j, "", "target_met");
  r.passes = rd.flag(j, "", "passes");
  r.cancelled = rd.flag(j, "", "cancelled");
  r.stopped_because = rd.text(j, "", "stopped_because");
  r.target_rms_deg = rd.num(j, "", "target_rms_deg");
  r.budget = rd.integer(j, "", "budget");
  const long long seed = rd.integer(j, "", "seed");
  r.seed = static_cast<std::uint64_t>(seed);
  r.candidates = rd.integer(j, "", "candidates");
  r.runs = rd.integer(j, "", "runs");
  r.wall_s = rd.num(j, "", "wall_s");
  r.variations = rd.text(j, "", "variations");
  if (const Json* f = rd.array(j, "", "variation_fields")) {
    for (const Json& x : *f) {
      if (x.is_string())
        r.variation_fields.push_back(rd.checkedText(x.get<std::string>(), "", "variation_fields"));
      else
        rd.fail("", "variation_fields", "must be a list of field paths");
    }
  }
  if (const Json* box = rd.array(j, "", "box")) {
    for (std::size_t i = 0; i < box->size(); ++i) {
      const std::string path = "box[" + std::to_string(i) + "]";
      const Json& b = (*box)[i];
      if (!b.is_object()) {
        rd.fail("", path, "must be an object");
        continue;
      }
      TuneParameter p;
      p.key = rd.text(b, path, "key");
      p.low = rd.num(b, path, "low");
      p.high = rd.num(b, path, "high");
      const std::string scale = rd.text(b, path, "scale");
      if (scale != "log" && scale != "linear")
        rd.fail(path, "scale", "must be log or linear (got \"" + scale + "\")");
      p.log_scale = scale == "log";
      r.box.push_back(p);
    }
  }
  for (const char* side : {"before", "after"}) {
    const bool before = side[0] == 'b';
    const Json* s = rd.object(j, "", side);
    if (!s) continue;
    if (const Json* c = rd.object(*s, side, "controller")) {
      ControllerParams& p = before ? r.before : r.after;
      io_detail::readInto(*c, file, std::string(side) + ".controller", problems, p, {});
    }
    if (const Json* f = rd.object(*s, side, "figures")) {
      (before ? r.before_figures : r.after_figures) =
          figuresFrom(*f, std::string(side) + ".figures", rd);
    }
  }
  if (const Json* cons = rd.array(j, "", "constraints")) {
    for (std::size_t i = 0; i < cons->size(); ++i) {
      const std::string path = "constraints[" + std::to_string(i) + "]";
      const Json& o = (*cons)[i];
      if (!o.is_object()) {
        rd.fail("", path, "must be an object");
        continue;
      }
      TuneConstraint c;
      c.name = rd.text(o, path, "name");
      c.stage = rd.text(o, path, "stage");
      c.value = rd.num(o, path, "value");
      c.limit = rd.num(o, path, "limit");
      c.margin = rd.num(o, path, "margin");
      c.ok = rd.flag(o, path, "ok");
      c.unit = rd.text(o, path, "unit");
      r.constraints.push_back(c);
    }
  }
  r.switching_note = rd.text(j, "", "switching_note");
  if (problems.size() != before_count) return std::nullopt;
  return rep;
}

std::optional<TuneReport> readTuneReport(const std::string& path, Problems& problems) {
  auto text = readTextFile(path, problems);
  if (!text) return std::nullopt;
  return parseTuneReport(*text, path, problems);
}

}  // namespace kjosim
